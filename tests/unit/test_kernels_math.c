/* test_kernels_math.c: the defined results of the math kernels at their
 * fragile points (exact values), NaN passed through where it is not
 * mapped to a defined value (sqrt and tan map it to 0), and the warnings
 * of spline and filterstep for unknown names; filterstep without an end
 * filtering over the change of its argument across the grid. The
 * kernels' agreement with a reference over random inputs and masks is
 * test_kernels_diff.c. */
#include <float.h>
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "kcall.h"

TEST(log_of_zero_is_finite)
{
    float l0 = kc_f("log f(f)", 1, 0.0f, 0, 0);
    CHECK(isfinite(l0) && l0 == logf(FLT_TRUE_MIN));
    CHECK(kc_f("log f(f)", 1, -5.0f, 0, 0) == l0);
    CHECK(kc_f("log f(f)", 1, -0.0f, 0, 0) == l0);
    CHECK_NEAR(kc_f("log f(ff)", 2, 0.0f, 2.0f, 0), -149.0, 1e-3);
    CHECK(kc_f("log f(ff)", 2, 8.0f, 1.0f, 0) == 0.0f);          /* base 1: division by zero */
    CHECK_NEAR(kc_f("log f(ff)", 2, 8.0f, 2.0f, 0), 3.0, 1e-6);
    CHECK(isfinite(kc_f("log f(f)", 1, INFINITY, 0, 0)));
}

TEST(pow_exp_saturate)
{
    CHECK(kc_f("pow f(ff)", 2, -2.0f, 0.5f, 0) == 0.0f);
    CHECK(kc_f("pow f(ff)", 2, -8.0f, 1.0f / 3.0f, 0) == 0.0f);
    CHECK(kc_f("pow f(ff)", 2, -2.0f, 2.0f, 0) == 4.0f);
    CHECK(kc_f("pow f(ff)", 2, 10.0f, 100.0f, 0) == FLT_MAX);
    CHECK(kc_f("pow f(ff)", 2, -10.0f, 101.0f, 0) == -FLT_MAX);
    CHECK(kc_f("pow f(ff)", 2, 0.0f, -2.0f, 0) == 0.0f);
    float e = kc_f("exp f(f)", 1, 1000.0f, 0, 0);
    CHECK(isfinite(e) && e > 3e38f);
    CHECK(kc_f("exp f(f)", 1, -INFINITY, 0, 0) == 0.0f);
    CHECK(kc_f("exp f(f)", 1, 0.0f, 0, 0) == 1.0f);
}

/* The table's pow, written out case by case: what the kernel must give for
 * every pair of fragile values (the kernel tests only powf's result first,
 * so this checks that no case slips through a finite result). */
static float pow_by_the_table(float x, float y)
{
    if (x < 0.0f && y != floorf(y))
        return 0.0f;
    if (x == 0.0f && y < 0.0f)
        return 0.0f;
    float r = powf(x, y);
    return isnan(r) ? r : r < -FLT_MAX ? -FLT_MAX : r > FLT_MAX ? FLT_MAX : r;
}

TEST(pow_fragile_pairs_follow_the_table)
{
    static const float v[] = {-INFINITY, -FLT_MAX, -10.0f, -2.0f, -1.0f, -0.5f, -0.0f, 0.0f,
                              FLT_TRUE_MIN, 0.5f, 1.0f, 2.0f, 3.0f, 101.0f, FLT_MAX, INFINITY, NAN};
    const int n = (int)(sizeof v / sizeof *v);
    int bad = 0;
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) {
            float got = kc_f("pow f(ff)", 2, v[a], v[b], 0), want = pow_by_the_table(v[a], v[b]);
            if (isnan(want) ? !isnan(got) : memcmp(&got, &want, sizeof got) != 0) {
                if (bad++ < 5)
                    fprintf(stderr, "pow(%g, %g) = %g, the table gives %g\n", (double)v[a],
                            (double)v[b], (double)got, (double)want);
            }
        }
    CHECK(bad == 0);
}

TEST(roots_and_inverse_trig_clamp)
{
    CHECK(kc_f("sqrt f(f)", 1, -1e-12f, 0, 0) == 0.0f);
    CHECK(kc_f("inversesqrt f(f)", 1, 0.0f, 0, 0) == 0.0f);
    CHECK(kc_f("inversesqrt f(f)", 1, -1.0f, 0, 0) == 0.0f);
    CHECK(kc_f("inversesqrt f(f)", 1, 0.25f, 0, 0) == 2.0f);
    CHECK(kc_f("asin f(f)", 1, 1.0000001f, 0, 0) == asinf(1.0f));
    CHECK(kc_f("asin f(f)", 1, -1.5f, 0, 0) == -asinf(1.0f));
    CHECK(kc_f("acos f(f)", 1, -1.0000001f, 0, 0) == acosf(-1.0f));
    CHECK(kc_f("tan f(f)", 1, INFINITY, 0, 0) == 0.0f);
    CHECK(kc_f("atan f(ff)", 2, 0.0f, 0.0f, 0) == 0.0f);
    CHECK_NEAR(kc_f("atan f(f)", 1, INFINITY, 0, 0), M_PI / 2, 1e-6);
}

TEST(mod_and_rounding)
{
    CHECK(kc_f("mod f(ff)", 2, 3.0f, 0.0f, 0) == 0.0f);
    CHECK(kc_f("mod f(ff)", 2, INFINITY, 2.0f, 0) == 0.0f);
    CHECK(kc_f("mod f(ff)", 2, -2.5f, 4.0f, 0) == 1.5f);
    CHECK(kc_f("mod f(ff)", 2, 2.5f, -4.0f, 0) == -1.5f);
    float m = kc_f("mod f(ff)", 2, -1e-10f, 1.0f, 0);
    CHECK(m >= 0.0f && m < 1.0f);                 /* never b itself */
    float z = kc_f("mod f(ff)", 2, -4.0f, 2.0f, 0);
    CHECK(z == 0.0f && !signbit(z));
    CHECK(kc_f("round f(f)", 1, -2.5f, 0, 0) == -3.0f);
    CHECK(kc_f("floor f(f)", 1, -0.5f, 0, 0) == -1.0f);
    CHECK(kc_f("ceil f(f)", 1, -0.5f, 0, 0) == 0.0f);
    CHECK(kc_f("sign f(f)", 1, -0.0f, 0, 0) == 0.0f);
    CHECK(kc_f("abs f(f)", 1, -0.0f, 0, 0) == 0.0f);
}

TEST(steps_at_their_edges)
{
    CHECK(kc_f("step f(ff)", 2, 1.0f, 1.0f, 0) == 1.0f);
    CHECK(kc_f("smoothstep f(fff)", 3, 2.0f, 2.0f, 1.999f) == 0.0f);
    CHECK(kc_f("smoothstep f(fff)", 3, 2.0f, 2.0f, 2.0f) == 1.0f);
    CHECK(kc_f("smoothstep f(fff)", 3, 0.0f, 1.0f, 0.25f) == 0.15625f);
    CHECK(kc_f("filterstep f(fff*)", 3, 0.5f, 0.5f, 0.5f) == 1.0f);    /* empty: step */
    CHECK(kc_f("filterstep f(fff*)", 3, 0.6f, 0.5f, 0.5f) == 0.0f);
    CHECK(kc_f("filterstep f(fff*)", 3, 0.5f, 1.0f, 0.0f) == 0.5f);    /* s1 > s2 */
    /* every filter: 1 at or below the interval, 0 above it, odd about its centre */
    static const char *f[] = {"box", "triangle", "gaussian", "catmull-rom"};
    for (int k = 0; k < 4; k++) {
        float r[3];
        KArg a[5] = {KF(-0.5f), KF(0), KF(1), KS("filter"), KS(f[k])};
        CHECK(kc_run("filterstep f(fff*)", a, 5, r) == 0 && r[0] == 1.0f);
        a[0] = KF(1.0f);
        CHECK(kc_run("filterstep f(fff*)", a, 5, r) == 0 && r[0] == 0.0f);
        float lo, hi;
        a[0] = KF(0.3f);
        kc_run("filterstep f(fff*)", a, 5, r);
        lo = r[0];
        a[0] = KF(0.7f);
        kc_run("filterstep f(fff*)", a, 5, r);
        hi = r[0];
        CHECK_NEAR(lo + hi, 1.0, 1e-6);
    }
}

TEST(unknown_names_warn)
{
    float r[3];
    KArg a[7] = {KS("nurbs"), KF(0.0f), KF(0), KF(1), KF(2), KF(3)};
    CHECK(kc_run("spline f(sfffff*)", a, 6, r) == 1 && r[0] == 1.0f);   /* as catmull-rom */
    KArg b[5] = {KF(0.5f), KF(0), KF(1), KS("filter"), KS("mitchell")};
    CHECK(kc_run("filterstep f(fff*)", b, 5, r) == 1);
    KArg c[4] = {KF(0.5f), KF(0), KF(1), KS("width")};
    CHECK(kc_run("filterstep f(fff*)", c, 4, r) == 1);
    KArg d[5] = {KF(0.5f), KF(0), KF(1), KS("blur"), KF(1)};
    CHECK(kc_run("filterstep f(fff*)", d, 5, r) == 1);
}

TEST(spline_bases_interpolate_their_knots)
{
    float r[3];
    /* bezier through its end points, hermite with tangents */
    KArg bz[6] = {KS("bezier"), KF(1.0f), KF(0), KF(5), KF(-5), KF(2)};
    CHECK(kc_run("spline f(sfffff*)", bz, 6, r) == 0 && r[0] == 2.0f);
    KArg he[6] = {KS("hermite"), KF(0.5f), KF(0), KF(0), KF(1), KF(0)};
    CHECK(kc_run("spline f(sfffff*)", he, 6, r) == 0 && r[0] == 0.5f);
    /* a colour spline given a float knot promotes it */
    KArg cc[5] = {KF(0.0f), KT(0, 0, 0), KF(4), KT(1, 2, 3), KT(0, 0, 0)};
    CHECK(kc_run("spline c(fcccc*)", cc, 5, r) == 0 && r[0] == 4.0f && r[1] == 4.0f && r[2] == 4.0f);
    /* catmull-rom over 6 knots: t = 1/3 is the second inner knot */
    KArg cr[7] = {KF(1.0f / 3.0f), KF(0), KF(10), KF(20), KF(30), KF(40), KF(50)};
    CHECK(kc_run("spline f(fffff*)", cr, 7, r) == 0);
    CHECK_NEAR(r[0], 20.0, 1e-4);
}

TEST(nan_passes_through)
{
    static const char *one[] = {"exp f(f)", "log f(f)", "inversesqrt f(f)", "sign f(f)",
                                "abs f(f)", "floor f(f)", "asin f(f)", "acos f(f)"};
    for (size_t k = 0; k < sizeof one / sizeof *one; k++)
        CHECK(isnan(kc_f(one[k], 1, NAN, 0, 0)));
    CHECK(isnan(kc_f("mod f(ff)", 2, NAN, 1.0f, 0)));
    CHECK(isnan(kc_f("smoothstep f(fff)", 3, 0.0f, 1.0f, NAN)));
    CHECK(isnan(kc_f("filterstep f(fff*)", 3, NAN, 0.0f, 1.0f)));
}

/* filterstep(edge, s): the interval is the change of s across the grid
 * (a row of 8 points, s = 0.1 i, du = 0.1: width 0.1) */
TEST(filterstep_over_the_grid)
{
    enum { NP = 8, ST = 16 };
    _Alignas(64) float s[ST], du[ST], dv[ST], e[ST], res[ST];
    _Alignas(64) int32_t mask[ST];
    _Alignas(64) float scratch[VM_KERNEL_SCRATCH * ST];
    for (int i = 0; i < ST; i++) {
        s[i] = 0.1f * (float)i;
        du[i] = 0.1f;
        dv[i] = 0.0f;
        e[i] = 0.52f;
        res[i] = -1.0f;
        mask[i] = i != 2 ? -1 : 0;
    }
    VmGrid g = {0};
    g.n = NP;
    g.stride = ST;
    g.nu = NP;
    g.nv = 1;
    g.g[GL_du] = du;
    g.g[GL_dv] = dv;
    VmSlab args[4] = {{e, ST, 1, 1, NULL}, {s, ST, 1, 1, NULL}, {NULL, 1, 0, 0, "filter"},
                      {NULL, 1, 0, 0, "box"}};
    int warned = 0;
    VmServices svc = {0};
    VmCall c = {.n = NP, .stride = ST, .mask = mask, .all_on = 0, .args = args, .nargs = 4,
                .row = sl_builtin_find_key("filterstep f(ff*)"), .warned = &warned, .grid = &g,
                .svc = &svc, .scratch = scratch};
    c.res = (VmSlab){res, ST, 1, 1, NULL};
    CHECK(c.row >= 0);
    vm_kernels[c.row](&c);
    CHECK(res[4] == 0.0f);                         /* [0.35, 0.45] below the edge */
    CHECK_NEAR(res[5], 0.3, 1e-5);                 /* [0.45, 0.55]: 0.03 of 0.1 above */
    CHECK(res[6] == 1.0f);
    CHECK(res[2] == -1.0f);                        /* inactive lane untouched */
    /* a uniform call has no derivative: step */
    float r = kc_f("filterstep f(ff*)", 2, 0.5f, 0.5f, 0);
    CHECK(r == 1.0f);
}

int main(void)
{
    RUN(log_of_zero_is_finite);
    RUN(pow_exp_saturate);
    RUN(pow_fragile_pairs_follow_the_table);
    RUN(roots_and_inverse_trig_clamp);
    RUN(mod_and_rounding);
    RUN(steps_at_their_edges);
    RUN(unknown_names_warn);
    RUN(spline_bases_interpolate_their_knots);
    RUN(nan_passes_through);
    RUN(filterstep_over_the_grid);
    CHECK_EXIT();
}
