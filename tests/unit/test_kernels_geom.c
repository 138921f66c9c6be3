/* test_kernels_geom.c: the geometry kernels at their defined points:
 * refract under total internal reflection, fresnel at normal and grazing
 * incidence, under total internal reflection and with degenerate
 * vectors, ptlined of a zero-length segment, faceforward with a reference
 * normal, the set*comp family's index handling. Random inputs and masks:
 * test_kernels_diff.c. */
#include <float.h>
#include "check.h"
#include "kcall.h"

static void fres(KArg I, KArg N, float eta, float *kr, float *kt)
{
    KArg a[5] = {I, N, KF(eta), KF(-1), KF(-1)};
    kc_run("fresnel x(vvfofof)", a, 5, NULL);
    *kr = a[3].v[0];
    *kt = a[4].v[0];
}

TEST(refract_and_total_internal_reflection)
{
    float r[3];
    KArg a[3] = {KT(0, -1, 0), KT(0, 1, 0), KF(0.5f)};
    kc_run("refract v(vvf)", a, 3, r);
    CHECK(r[0] == 0.0f && r[1] == -1.0f && r[2] == 0.0f);
    float s = sqrtf(0.5f);
    KArg b[3] = {KT(s, -s, 0), KT(0, 1, 0), KF(1.5f)};     /* 45 degrees, glass to air */
    kc_run("refract v(vvf)", b, 3, r);
    CHECK(r[0] == 0.0f && r[1] == 0.0f && r[2] == 0.0f);
    KArg c[3] = {KT(s, -s, 0), KT(0, 1, 0), KF(1.0f / 1.5f)};
    kc_run("refract v(vvf)", c, 3, r);
    CHECK_NEAR(r[0], s / 1.5, 1e-6);                       /* Snell: sin t = sin i / 1.5 */
    CHECK_NEAR(r[0] * r[0] + r[1] * r[1], 1.0, 1e-6);
}

TEST(fresnel_defined_everywhere)
{
    float kr, kt;
    fres(KT(0, -1, 0), KT(0, 1, 0), 1.0f / 1.5f, &kr, &kt);
    CHECK_NEAR(kr, 0.04, 1e-6);                            /* ((n1 - n2) / (n1 + n2))^2 */
    CHECK(kr + kt == 1.0f);
    fres(KT(0, -2, 0), KT(0, 3, 0), 1.0f / 1.5f, &kr, &kt);   /* unnormalised: the same */
    CHECK_NEAR(kr, 0.04, 1e-6);
    fres(KT(0, 1, 0), KT(0, 1, 0), 1.0f / 1.5f, &kr, &kt);    /* back-facing N: |I.N| */
    CHECK_NEAR(kr, 0.04, 1e-6);
    fres(KT(1, -0.1f, 0), KT(0, 1, 0), 1.5f, &kr, &kt);       /* total internal reflection */
    CHECK(kr == 1.0f && kt == 0.0f);
    fres(KT(1, 0, 0), KT(0, 1, 0), 1.0f, &kr, &kt);           /* grazing, eta 1: 0 / 0 */
    CHECK(kr == 1.0f && kt == 0.0f);
    fres(KT(1, -1e-4f, 0), KT(0, 1, 0), 1.0f / 1.5f, &kr, &kt);
    CHECK(kr > 0.99f && kr <= 1.0f);
    fres(KT(0, 0, 0), KT(0, 1, 0), 1.0f / 1.5f, &kr, &kt);    /* zero I: grazing */
    CHECK(kr == 1.0f && isfinite(kt));
    fres(KT(0, -1, 0), KT(0, 0, 0), 0.0f, &kr, &kt);
    CHECK(isfinite(kr) && kr >= 0.0f && kr <= 1.0f && kr + kt == 1.0f);
    fres(KT(0, -1, 0), KT(0, 1, 0), -1.0f / 1.5f, &kr, &kt);  /* |eta| */
    CHECK_NEAR(kr, 0.04, 1e-6);
}

TEST(ptlined_and_faceforward)
{
    float r[3];
    KArg a[3] = {KT(1, 1, 1), KT(1, 1, 1), KT(1, 4, 5)};
    kc_run("ptlined f(ppp)", a, 3, r);
    CHECK(r[0] == 5.0f);
    KArg b[3] = {KT(0, 0, 0), KT(4, 0, 0), KT(6, 3, 0)};   /* past the end: to P1 */
    kc_run("ptlined f(ppp)", b, 3, r);
    CHECK_NEAR(r[0], sqrt(13.0), 1e-6);
    KArg c[3] = {KT(0, 0, 1), KT(1, 0, 0), KT(0, 1, 0)};   /* I . Nref == 0: -N */
    kc_run("faceforward n(nvv)", c, 3, r);
    CHECK(r[2] == -1.0f);
    KArg d[3] = {KT(0, 0, 1), KT(1, 0, 0), KT(-1, 0, 0)};
    kc_run("faceforward v(vvv)", d, 3, r);
    CHECK(r[2] == 1.0f);
}

TEST(setcomp_family)
{
    static const float idx[] = {-5.0f, 0.0f, 0.7f, 1.0f, 2.0f, 99.0f, NAN};
    static const int want[] = {0, 0, 0, 1, 2, 2, 0};
    for (int k = 0; k < 7; k++) {
        KArg a[3] = {KT(1, 2, 3), KF(idx[k]), KF(9)};
        kc_run("setcomp x(ocff)", a, 3, NULL);
        for (int c = 0; c < 3; c++)
            CHECK(a[0].v[c] == (c == want[k] ? 9.0f : (float)(c + 1)));
    }
    static const char *keys[] = {"setxcomp x(opf)", "setycomp x(opf)", "setzcomp x(opf)"};
    for (int k = 0; k < 3; k++) {
        KArg a[2] = {KT(1, 2, 3), KF(-4)};
        kc_run(keys[k], a, 2, NULL);
        for (int c = 0; c < 3; c++)
            CHECK(a[0].v[c] == (c == k ? -4.0f : (float)(c + 1)));
    }
}

int main(void)
{
    RUN(refract_and_total_internal_reflection);
    RUN(fresnel_defined_everywhere);
    RUN(ptlined_and_faceforward);
    RUN(setcomp_family);
    CHECK_EXIT();
}
