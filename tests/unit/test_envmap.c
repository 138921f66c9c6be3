/* test_envmap.c: the convolved environment maps of render/envmap.c
 * against closed forms: the diffuse light of a linear sky L = 1 + z is
 * E(n)/pi = 1 + 2/3 n.z everywhere (the poles too), a sun smaller than a
 * texel lights like a point light of its power in its own direction (a
 * cell of the reduced map keeps the direction of its light), the
 * table wraps in longitude without a seam, and the lat-long coordinates
 * go both ways; a blur is the smooth lobe of its stated width about the
 * lookup direction, normalised, and continuous from level to level; a
 * glossy lookup is its Phong lobe integrated over every texel. */
#include <stdint.h>
#include <stdlib.h>
#include "check.h"
#include "../../render/envmap.h"
#include "../../base/base.h"

/* A w x h x nch map of f(direction) at the texel centres. */
static float *make_map(int w, int h, int nch, float (*f)(const double d[3], int c))
{
    float *px = sl_malloc((size_t)w * (size_t)h * (size_t)nch * sizeof(float));
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double d[3];
            envmap_direction((x + 0.5) / w, (y + 0.5) / h, d);
            for (int c = 0; c < nch; c++)
                px[((size_t)y * (size_t)w + (size_t)x) * (size_t)nch + (size_t)c] = f(d, c);
        }
    return px;
}

static float linear_sky(const double d[3], int c) { return (float)((1 + d[2]) * (c + 1)); }

/* A seeded direction on the sphere, uniform in solid angle. */
static void random_dir(uint32_t *h, float d[3])
{
    *h = *h * 1664525u + 1013904223u;
    double z = 2.0 * (*h >> 8) / 16777216.0 - 1;
    *h = *h * 1664525u + 1013904223u;
    double phi = 2 * M_PI * (*h >> 8) / 16777216.0, r = sqrt(1 - z * z);
    d[0] = (float)(r * cos(phi)), d[1] = (float)(r * sin(phi)), d[2] = (float)z;
}

TEST(linear_sky_closed_form)
{
    float *L = make_map(128, 64, 3, linear_sky);
    Envmap *e = envmap_build(ENVMAP_IRRADIANCE, 0, L, 128, 64, 3);
    CHECK(e && e->nch == 3);
    uint32_t h = 7;
    double worst = 0;
    for (int k = 0; e && k < 4000; k++) {
        float d[3], v[4];
        random_dir(&h, d);
        /* every hundredth at a pole or next to one */
        if (k % 100 == 0)
            d[0] = d[1] = 0.001f * (float)(k % 7), d[2] = k % 200 ? -1.0f : 1.0f;
        envmap_lookup(e, d, v);
        double z = d[2] / sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; c++) {
            double err = fabs(v[c] / (c + 1) - (1 + 2.0 / 3.0 * z));
            worst = err > worst ? err : worst;
        }
    }
    CHECK_NEAR(worst, 0, 1e-3);
    envmap_free(e);
    sl_free(L);
}

/* One texel of 1000 on a black map of 1024 x 512 (four times finer than
 * the cells it is reduced to), the one towards (0.48, -0.36, 0.8);
 * sun_dir is set to its centre. */
static double sun_dir[3];

static float *sun_map(double *power)
{
    float *L = sl_calloc(1024 * 512, sizeof(float));
    float sd[3] = {0.48f, -0.36f, 0.8f}, s, t;
    envmap_st(sd, &s, &t);
    int x = (int)(s * 1024), y = (int)(t * 512);
    envmap_direction((x + 0.5) / 1024, (y + 0.5) / 512, sun_dir);
    L[y * 1024 + x] = 1000;
    *power = 1000 * (cos(M_PI * y / 512) - cos(M_PI * (y + 1) / 512)) * 2 * M_PI / 1024;
    return L;
}

TEST(sun_is_a_point_light)
{
    double power;
    float *L = sun_map(&power);
    Envmap *e = envmap_build(ENVMAP_IRRADIANCE, 0, L, 1024, 512, 1);
    double num = 0, den = 0, sd = 0;
    uint32_t h = 11;
    for (int k = 0; e && k < 20000; k++) {
        float d[3], v[4];
        random_dir(&h, d);
        envmap_lookup(e, d, v);
        double c = d[0] * sun_dir[0] + d[1] * sun_dir[1] + d[2] * sun_dir[2];
        double truth = power / M_PI * (c > 0 ? c : 0);
        num += (v[0] - truth) * (v[0] - truth);
        den += truth * truth;
    }
    CHECK(e && den > 0);
    CHECK_NEAR(sqrt(num / den), 0, 3e-3);
    /* at the sun's own direction: its whole power */
    float toward[3] = {(float)sun_dir[0], (float)sun_dir[1], (float)sun_dir[2]}, v[4];
    if (e) {
        envmap_lookup(e, toward, v);
        sd = v[0];
    }
    CHECK_NEAR(sd / (power / M_PI), 1, 3e-3);
    envmap_free(e);
    sl_free(L);
}

TEST(no_seam_in_longitude)
{
    float *L = make_map(64, 32, 1, linear_sky);
    for (int i = 0; i < 64 * 32; i++)
        L[i] += (float)(i % 64 == 5) * 20;   /* a bright meridian near s = 0 */
    Envmap *e = envmap_build(ENVMAP_IRRADIANCE, 0, L, 64, 32, 1);
    double jump = 0;
    for (int k = 0; e && k < 50; k++) {
        double t = (k + 0.5) / 50, a[3], b[3];
        envmap_direction(1e-6, t, a);
        envmap_direction(1 - 1e-6, t, b);
        float fa[3] = {(float)a[0], (float)a[1], (float)a[2]}, fb[3] = {(float)b[0], (float)b[1], (float)b[2]};
        float va[4], vb[4];
        envmap_lookup(e, fa, va);
        envmap_lookup(e, fb, vb);
        jump = fabs(va[0] - vb[0]) > jump ? fabs(va[0] - vb[0]) : jump;
    }
    CHECK(e != NULL);
    CHECK_NEAR(jump, 0, 1e-3);
    envmap_free(e);
    sl_free(L);
}

TEST(coordinates_round_trip)
{
    for (int k = 0; k < 100; k++) {
        double s = (k * 37 % 100 + 0.5) / 100, t = (k + 0.5) / 100, d[3];
        envmap_direction(s, t, d);
        float fd[3] = {(float)(3 * d[0]), (float)(3 * d[1]), (float)(3 * d[2])}, s2, t2;
        envmap_st(fd, &s2, &t2);
        CHECK_NEAR(s2, s, 1e-5);
        CHECK_NEAR(t2, t, 1e-5);
    }
    float zero[3] = {0, 0, 0}, s, t;
    envmap_st(zero, &s, &t);
    CHECK(s == 0 && t == 0);
}

TEST(bad_sizes)
{
    float px[4] = {1, 1, 1, 1};
    CHECK(envmap_build(ENVMAP_IRRADIANCE, 0, NULL, 1, 1, 1) == NULL);
    CHECK(envmap_build(ENVMAP_IRRADIANCE, 0, px, 0, 1, 1) == NULL);
    CHECK(envmap_build(ENVMAP_IRRADIANCE, 0, px, 1, 1, 5) == NULL);
    /* a 1 x 1 map of 1: a constant light gives its own value */
    Envmap *e = envmap_build(ENVMAP_IRRADIANCE, 0, px, 1, 1, 1);
    float d[3] = {0.3f, 0.1f, -0.9f}, v[4];
    CHECK(e != NULL);
    if (e) {
        envmap_lookup(e, d, v);
        CHECK_NEAR(v[0], 1, 0.01);
    }
    envmap_free(e);
}

static float one(const double d[3], int c) { return 0.5f + 0.25f * (float)c + 0.0f * (float)d[0]; }

/* A blurred constant map is that constant, for every width and direction
 * (the lobe is normalised over the cells it covers, the poles too). */
TEST(blur_keeps_a_constant)
{
    float *L = make_map(96, 48, 2, one);
    for (int k = 4; k < ENVMAP_LEVELS; k += 6) {
        Envmap *e = envmap_build(ENVMAP_BLUR, 2 * (float)M_PI * envmap_level(ENVMAP_BLUR, k), L, 96, 48, 2);
        CHECK(e != NULL);
        uint32_t h = 3;
        double worst = 0;
        for (int i = 0; e && i < 500; i++) {
            float d[3], v[4];
            random_dir(&h, d);
            if (i < 2)
                d[0] = d[1] = 0, d[2] = i ? 1.0f : -1.0f;
            envmap_lookup(e, d, v);
            worst = fmax(worst, fmax(fabs(v[0] - 0.5), fabs(v[1] - 0.75)));
        }
        CHECK_NEAR(worst, 0, 1e-4);
        envmap_free(e);
    }
    sl_free(L);
}

/* The width: a blur b is a lobe (1 - u)^2, u = (1 - cos a) / (1 - cos r),
 * of radius r = pi b (its diameter b times the map's width, 360 degrees)
 * about the lookup direction. A one-texel light blurred by it
 * is that lobe times the light's power over the lobe's integral,
 * 2 pi (1 - cos r) / 3: at the light, half way out in every azimuth (the
 * same on every side: centred on the direction, not on a texel), and
 * nothing past the radius (beyond the table's interpolation, r / 6). */
TEST(blur_width_is_the_lobe)
{
    double power;
    float *L = sun_map(&power);
    double b = 0.1, r = M_PI * b, peak = power * 3 / (2 * M_PI * (1 - cos(r)));
    Envmap *e = envmap_build(ENVMAP_BLUR, (float)(2 * M_PI * b), L, 1024, 512, 1);
    CHECK(e != NULL);
    /* two axes perpendicular to the light */
    double a1[3] = {-sun_dir[1], sun_dir[0], 0}, a2[3];
    double l1 = sqrt(a1[0] * a1[0] + a1[1] * a1[1]);
    for (int k = 0; k < 3; k++)
        a1[k] /= l1;
    a2[0] = sun_dir[1] * a1[2] - sun_dir[2] * a1[1];
    a2[1] = sun_dir[2] * a1[0] - sun_dir[0] * a1[2];
    a2[2] = sun_dir[0] * a1[1] - sun_dir[1] * a1[0];
    float v[4], at[3] = {(float)sun_dir[0], (float)sun_dir[1], (float)sun_dir[2]};
    if (e) {
        envmap_lookup(e, at, v);
        CHECK_NEAR(v[0] / peak, 1, 0.03);
        double u = (1 - cos(0.5 * r)) / (1 - cos(r)), half = peak * (1 - u) * (1 - u);
        for (int az = 0; az < 8; az++) {
            double ca = cos(az * M_PI / 4), sa = sin(az * M_PI / 4);
            for (int far = 0; far < 2; far++) {
                double a = far ? 1.17 * r : 0.5 * r, d[3];
                for (int k = 0; k < 3; k++)
                    d[k] = cos(a) * sun_dir[k] + sin(a) * (ca * a1[k] + sa * a2[k]);
                float fd[3] = {(float)d[0], (float)d[1], (float)d[2]};
                envmap_lookup(e, fd, v);
                if (far)
                    CHECK(v[0] == 0);
                else
                    CHECK_NEAR(v[0] / half, 1, 0.05);
            }
        }
    }
    envmap_free(e);
    sl_free(L);
}

/* Between two levels the weight of the upper one runs from 0 to 1, so a
 * lookup changes continuously with the blur or roughness, the levels
 * included; the last level is 1. */
TEST(levels_are_continuous)
{
    for (int kind = ENVMAP_BLUR; kind <= ENVMAP_GLOSSY; kind++) {
        float f;
        CHECK(envmap_bracket(kind, 0, &f) == 0 && f == 0);
        CHECK(envmap_bracket(kind, ENVMAP_LEVEL_MIN, &f) == 0 && f == 0);
        CHECK_NEAR(envmap_level(kind, 0), ENVMAP_LEVEL_MIN, 1e-6);
        CHECK(envmap_level(kind, ENVMAP_LEVELS - 1) == 1);
        for (int k = 1; envmap_level(kind, k) < 1; k++) {
            float b = envmap_level(kind, k), fb, fa;
            int kb = envmap_bracket(kind, b * 0.99999f, &fb), ka = envmap_bracket(kind, b * 1.00001f, &fa);
            CHECK(kb == k - 1 && ka == k && fb > 0.999f && fa < 0.001f);
            CHECK(envmap_level(kind, k) > envmap_level(kind, k - 1));
        }
        int k = envmap_bracket(kind, 0.3f, &f);
        CHECK(envmap_level(kind, k) <= 0.3f && envmap_level(kind, k + 1) > 0.3f && f > 0 && f < 1);
        k = envmap_bracket(kind, 1, &f);
        CHECK(envmap_level(kind, k + 1) == 1 && f == 1);
    }
}

/* A sky with structure: L = 1 + z, a checker of 0.5 in 8 x 4 squares, a
 * bright texel-sized sun. */
static float busy_sky(const double d[3], int c)
{
    double phi = atan2(d[1], d[0]), th = acos(d[2]);
    int q = (int)floor(phi / (M_PI / 4) + 8) + (int)floor(th / (M_PI / 4));
    double sun = d[0] * 0.6 + d[1] * 0.0 + d[2] * 0.8 > cos(0.03) ? 300 : 0;
    return (float)(1 + d[2] + 0.5 * (q & 1) + sun) * (c ? 0.5f : 1.0f);
}

/* The glossy lobe against the lobe integrated over every texel:
 * sum of L c^n dOmega over the sum of c^n dOmega, n = 2 / m^2 - 2, over
 * 100 random directions, at three roughnesses of the levels. */
TEST(glossy_is_the_integrated_lobe)
{
    int w = 256, h = 128;
    float *L = make_map(w, h, 2, busy_sky);
    for (int lv = 6; lv < ENVMAP_LEVELS; lv += 8) {
        double m = envmap_level(ENVMAP_GLOSSY, lv), n = 2 / (m * m) - 2, num = 0, den = 0;
        Envmap *e = envmap_build(ENVMAP_GLOSSY, (float)m, L, w, h, 2);
        CHECK(e != NULL);
        uint32_t hs = 5;
        for (int i = 0; e && i < 100; i++) {
            float r[3], v[4];
            random_dir(&hs, r);
            envmap_lookup(e, r, v);
            double acc[2] = {0, 0}, norm = 0;
            for (int y = 0; y < h; y++) {
                double dw = (cos(M_PI * y / h) - cos(M_PI * (y + 1) / h)) * 2 * M_PI / w;
                for (int x = 0; x < w; x++) {
                    double d[3];
                    envmap_direction((x + 0.5) / w, (y + 0.5) / h, d);
                    double c = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
                    if (c <= 0)
                        continue;
                    double k = pow(c, n) * dw;
                    for (int ch = 0; ch < 2; ch++)
                        acc[ch] += k * L[((size_t)y * w + x) * 2 + ch];
                    norm += k;
                }
            }
            for (int ch = 0; ch < 2; ch++) {
                double t = acc[ch] / norm;
                num += (v[ch] - t) * (v[ch] - t);
                den += t * t;
            }
        }
        CHECK(den > 0);
        CHECK_NEAR(sqrt(num / den), 0, 0.01);
        if (getenv("ENVMAP_VERBOSE") || !(sqrt(num / den) < 0.01))
            printf("  roughness %g: relative RMS %g\n", m, sqrt(num / den));
        envmap_free(e);
    }
    sl_free(L);
}

int main(void)
{
    RUN(linear_sky_closed_form);
    RUN(sun_is_a_point_light);
    RUN(no_seam_in_longitude);
    RUN(coordinates_round_trip);
    RUN(bad_sizes);
    RUN(blur_keeps_a_constant);
    RUN(blur_width_is_the_lobe);
    RUN(levels_are_continuous);
    RUN(glossy_is_the_integrated_lobe);
    return check_total_failed_ ? 1 : 0;
}
