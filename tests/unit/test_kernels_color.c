/* test_kernels_color.c: ctransform: known values in every space, round
 * trips through every pair of spaces, the defined results for grey,
 * black and hue wrap, and the warning for an unknown space. Random inputs
 * and masks against a double reference: test_kernels_diff.c. */
#include "check.h"
#include "kcall.h"

static const char *spaces[] = {"rgb", "hsv", "hsl", "xyz", "xyY", "YIQ"};

static void to(const char *space, float r, float g, float b, float *out)
{
    KArg a[2] = {KS(space), KT(r, g, b)};
    kc_run("ctransform c(sc)", a, 2, out);
}

static void between(const char *from, const char *space, const float *c, float *out)
{
    KArg a[3] = {KS(from), KS(space), KT(c[0], c[1], c[2])};
    kc_run("ctransform c(ssc)", a, 3, out);
}

TEST(known_values)
{
    float o[3];
    to("hsv", 1, 0, 0, o);
    CHECK(o[0] == 0.0f && o[1] == 1.0f && o[2] == 1.0f);
    to("hsv", 0, 0, 1, o);
    CHECK_NEAR(o[0], 2.0 / 3, 1e-6);
    to("hsv", 0.5f, 0.5f, 0.5f, o);                   /* grey: hue 0, saturation 0 */
    CHECK(o[0] == 0.0f && o[1] == 0.0f && o[2] == 0.5f);
    to("hsl", 0, 1, 0, o);
    CHECK_NEAR(o[0], 1.0 / 3, 1e-6);
    CHECK(o[1] == 1.0f && o[2] == 0.5f);
    to("hsl", 1, 1, 1, o);
    CHECK(o[1] == 0.0f && o[2] == 1.0f);
    to("xyz", 1, 1, 1, o);
    CHECK_NEAR(o[0], 0.950456, 1e-6);
    CHECK_NEAR(o[1], 1.0, 1e-6);
    CHECK_NEAR(o[2], 1.088754, 1e-6);
    to("xyY", 1, 1, 1, o);
    CHECK_NEAR(o[0], 0.3127, 1e-4);
    CHECK_NEAR(o[1], 0.3290, 1e-4);
    to("xyY", 0, 0, 0, o);                            /* black: the white's chromaticity */
    CHECK_NEAR(o[0], 0.3127, 1e-4);
    CHECK(o[2] == 0.0f);
    to("YIQ", 1, 1, 1, o);
    CHECK_NEAR(o[0], 1.0, 1e-6);
    CHECK_NEAR(o[1], 0.0, 1e-6);
    CHECK_NEAR(o[2], 0.0, 1e-6);
    float hsv[3] = {1.25f, 1, 1}, w[3];                /* hue wraps */
    between("hsv", "rgb", hsv, o);
    hsv[0] = 0.25f;
    between("hsv", "rgb", hsv, w);
    CHECK(o[0] == w[0] && o[1] == w[1] && o[2] == w[2]);
    CHECK_NEAR(w[0], 0.5, 1e-6);
    float xyy[3] = {0.3f, 0.0f, 0.5f};                 /* y = 0: black */
    between("xyY", "rgb", xyy, o);
    CHECK(o[0] == 0.0f && o[1] == 0.0f && o[2] == 0.0f);
}

TEST(round_trips)
{
    uint32_t s = 5;
    for (int n = 0; n < 300; n++) {
        float c[3];
        for (int k = 0; k < 3; k++) {
            s = s * 1664525u + 1013904223u;
            c[k] = 0.02f + 0.96f * (float)(s >> 8) / 16777216.0f;
        }
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) {
                float x[3], y[3], z[3];
                to(spaces[a], c[0], c[1], c[2], x);
                between(spaces[a], spaces[b], x, y);
                between(spaces[b], "rgb", y, z);
                for (int k = 0; k < 3; k++)
                    CHECK_NEAR(z[k], c[k], 2e-5);
            }
    }
}

TEST(unknown_space_warns)
{
    float o[3];
    KArg a[2] = {KS("cmyk"), KT(0.1f, 0.2f, 0.3f)};
    CHECK(kc_run("ctransform c(sc)", a, 2, o) == 1);
    CHECK(o[0] == 0.1f && o[1] == 0.2f && o[2] == 0.3f);
    KArg b[3] = {KS("hsv"), KS(NULL), KT(0.1f, 0.2f, 0.3f)};
    CHECK(kc_run("ctransform c(ssc)", b, 3, o) == 1);
    KArg c[3] = {KS("XYZ"), KS("yiq"), KT(0.1f, 0.2f, 0.3f)};   /* aliases */
    CHECK(kc_run("ctransform c(ssc)", c, 3, o) == 0);
}

int main(void)
{
    RUN(known_values);
    RUN(round_trips);
    RUN(unknown_space_warns);
    CHECK_EXIT();
}
