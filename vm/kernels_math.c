/* kernels_math.c: the math family of builtins: trigonometry, powers and
 * logarithms, rounding, min/max/clamp/mix, step, smoothstep, filterstep
 * and spline.
 *
 * Results are defined where the math is fragile, and NaN leaves a kernel
 * only when NaN came in:
 *   sin cos tan of an infinite angle       0
 *   asin acos of |x| > 1                   x clamped to [-1, 1]
 *   sqrt of x <= 0                         0
 *   inversesqrt of x <= 0                  0 (division by zero is 0)
 *   pow of a negative base, fractional y   0
 *   pow(0, y < 0)                          0; overflow saturates at FLT_MAX
 *   exp                                    saturates at FLT_MAX (x > 88.72)
 *   log of x <= 0                          log of the smallest positive
 *                                          float, SL_LOG_ZERO = -103.28
 *                                          (so log(0, 2) = -149): finite
 *   log(x, base) with log(base) == 0       0
 *   mod(a, 0), mod of a non-finite a       0; otherwise a - b floor(a/b)
 *                                          (the sign of b), kept in [0, b)
 *   smoothstep(e0, e1, x) with e0 == e1    step(e0, x)
 *   clamp(a, lo, hi) with lo > hi          lo where a < lo, else hi
 *                                          (RISpec's order of tests)
 *   filterstep over an empty interval      step(edge, centre of [s1, s2])
 *   (or "width" 0)                         the form without s2 filters
 *                                          over the change of s1 on the
 *                                          grid; results are clamped to
 *                                          [0, 1] (the Catmull-Rom kernel's
 *                                          negative lobes would overshoot
 *                                          by up to 4%)
 * The file is arranged: the elementary functions, min/max/clamp/mix, the
 * steps and filterstep, then spline. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "kernels_lanes.h"

#define SL_LOG_ZERO (-103.278929903f)   /* logf(FLT_TRUE_MIN) */

/* ---- elementary functions --------------------------------------------- */

/* The cases of the table above, taken only where powf's own result is not
 * finite: every one of them makes powf return NaN or an infinity (a
 * negative finite base to a fractional power is NaN, -inf to one is +inf,
 * 0 to a negative power is an infinity), so a finite result is the answer
 * as it is, and the common case costs one test. */
static float pow_special(float x, float y, float r)
{
    if (x < 0.0f && y != floorf(y))
        return 0.0f;
    if (x == 0.0f && y < 0.0f)
        return 0.0f;
    return isnan(r) ? r : fmin_(fmax_(r, -FLT_MAX), FLT_MAX);
}

static inline float safe_pow(float x, float y)
{
    float r = powf(x, y);
    return __builtin_expect(fabsf(r) <= FLT_MAX, 1) ? r : pow_special(x, y, r);
}

static inline float clamp11(float x) { return x < -1.0f ? -1.0f : x > 1.0f ? 1.0f : x; }
static inline float safe_acos(float x) { return acosf(clamp11(x)); }
static inline float safe_asin(float x) { return asinf(clamp11(x)); }
static inline float safe_tan(float x) { return isfinite(x) ? tanf(x) : 0.0f; }
/* Below log(2^-150) expf's result is +0, which libm reaches through its
 * slow underflow path (errno and flags): a density falling off as exp(-400 r)
 * spends most of a ray march there. */
static inline float safe_exp(float x)
{
    if (isnan(x))
        return x;
    return x < -0x1.9fe368p6f ? 0.0f : expf(fmin_(x, 88.72f));
}

static inline float safe_log(float x)
{
    if (isnan(x))
        return x;
    return x > 0.0f ? logf(fmin_(x, FLT_MAX)) : SL_LOG_ZERO;
}

static inline float safe_logb(float x, float b)
{
    float lb = safe_log(b);
    return lb == 0.0f ? 0.0f : safe_log(x) / lb;
}

static inline float safe_invsqrt(float x) { return x > 0.0f ? 1.0f / sqrtf(x) : isnan(x) ? x : 0.0f; }

static inline float safe_mod(float a, float b)
{
    if (isnan(a) || isnan(b))
        return a + b;
    if (b == 0.0f || !isfinite(a) || !isfinite(b))
        return 0.0f;
    float r = fmodf(a, b);
    if (r != 0.0f && (r < 0.0f) != (b < 0.0f))
        r += b;
    return r == b || r == 0.0f ? 0.0f : r;
}

static inline float sign_(float x) { return isnan(x) ? x : (float)((x > 0.0f) - (x < 0.0f)); }

KERNEL(k_sqrt, PUT(o0, i, safe_sqrt(i0[i])))
KERNEL_ON(k_cos, PUT_ON(o0, i, safe_cos(i0[i])))
KERNEL_ON(k_sin, PUT_ON(o0, i, safe_sin(i0[i])))
KERNEL_ON(k_acos, PUT_ON(o0, i, safe_acos(i0[i])))
KERNEL_ON(k_pow, PUT_ON(o0, i, safe_pow(i0[i], i1[i])))
KERNEL_ON(k_tan, PUT_ON(o0, i, safe_tan(i0[i])))
KERNEL_ON(k_asin, PUT_ON(o0, i, safe_asin(i0[i])))
KERNEL_ON(k_atan, PUT_ON(o0, i, atanf(i0[i])))
KERNEL_ON(k_atan2, PUT_ON(o0, i, atan2f(i0[i], i1[i])))
KERNEL(k_radians, PUT(o0, i, i0[i] * (float)(M_PI / 180.0)))
KERNEL(k_degrees, PUT(o0, i, i0[i] * (float)(180.0 / M_PI)))
KERNEL_ON(k_exp, PUT_ON(o0, i, safe_exp(i0[i])))
KERNEL_ON(k_log, PUT_ON(o0, i, safe_log(i0[i])))
KERNEL_ON(k_logb, PUT_ON(o0, i, safe_logb(i0[i], i1[i])))
KERNEL(k_inversesqrt, PUT(o0, i, safe_invsqrt(i0[i])))
KERNEL(k_abs, PUT(o0, i, fabsf(i0[i])))
KERNEL(k_sign, PUT(o0, i, sign_(i0[i])))
KERNEL(k_floor, PUT(o0, i, floorf(i0[i])))
KERNEL(k_ceil, PUT(o0, i, ceilf(i0[i])))
KERNEL(k_round, PUT(o0, i, roundf(i0[i])))
KERNEL(k_mod, PUT(o0, i, safe_mod(i0[i], i1[i])))

/* ---- min, max, clamp, mix ----------------------------------------------- */

/* RISpec's wording, tested in its order: lo where a < lo (or a is NaN),
 * else hi where a > hi, else a; so with lo > hi a value below lo is lo */
static inline float clamp_(float a, float lo, float hi)
{
    return !(a >= lo) ? lo : a > hi ? hi : a;
}

KERNEL(k_min_f, PUT(o0, i, fmin_(i0[i], i1[i])))
KERNEL(k_max_f, PUT(o0, i, fmax_(i0[i], i1[i])))
KERNEL(k_clamp_f, PUT(o0, i, clamp_(i0[i], i1[i], i2[i])))
KERNEL(k_mix_f, PUT(o0, i, i0[i] * (1.0f - i2[i]) + i1[i] * i2[i]))

/* triples: a = i0..i2, b = i3..i5, c = i6..i8 */
KERNEL(k_min_t, PUT(o0, i, fmin_(i0[i], i3[i])); PUT(o1, i, fmin_(i1[i], i4[i]));
       PUT(o2, i, fmin_(i2[i], i5[i])))
KERNEL(k_max_t, PUT(o0, i, fmax_(i0[i], i3[i])); PUT(o1, i, fmax_(i1[i], i4[i]));
       PUT(o2, i, fmax_(i2[i], i5[i])))
KERNEL(k_clamp_t, PUT(o0, i, clamp_(i0[i], i3[i], i6[i]));
       PUT(o1, i, clamp_(i1[i], i4[i], i7[i])); PUT(o2, i, clamp_(i2[i], i5[i], i8[i])))
/* mix(a, b, float t): t = i6 */
KERNEL(k_mix_tf, float t = i6[i]; PUT(o0, i, i0[i] * (1.0f - t) + i3[i] * t);
       PUT(o1, i, i1[i] * (1.0f - t) + i4[i] * t); PUT(o2, i, i2[i] * (1.0f - t) + i5[i] * t))
KERNEL(k_mix_tt, PUT(o0, i, i0[i] * (1.0f - i6[i]) + i3[i] * i6[i]);
       PUT(o1, i, i1[i] * (1.0f - i7[i]) + i4[i] * i7[i]);
       PUT(o2, i, i2[i] * (1.0f - i8[i]) + i5[i] * i8[i]))

/* min(a, b, c, ...) and max of three or more values, componentwise for
 * triples: a running fold over the arguments, one plain lane loop per
 * argument and component. A variadic argument of another kind (the table
 * leaves it unchecked) contributes its first components; a string is
 * skipped. */
static void fold_minmax(VmCall *c, int is_max)
{
    int n = c->n, st = c->stride, nc = c->res.ncomp;
    float *restrict acc = c->scratch;
    for (int k = 0; k < nc; k++) {
        const float *restrict a0 = CMP(c->args[0], k);
        float *restrict a = acc + k * st;
        VM_FOR(i, n, a[i] = a0[i]);
        for (int j = 1; j < c->nargs; j++) {
            int vc = c->args[j].ncomp;
            if (!vc)
                continue;
            const float *restrict v = CMP(c->args[j], k < vc ? k : vc - 1);
            if (is_max)
                VM_FOR(i, n, a[i] = fmax_(a[i], v[i]));
            else
                VM_FOR(i, n, a[i] = fmin_(a[i], v[i]));
        }
        float *restrict r = CMP(c->res, k);
        KLOOP(c, i, PUT(r, i, a[i]));
    }
}

void k_min_n(VmCall *c) { fold_minmax(c, 0); }
void k_max_n(VmCall *c) { fold_minmax(c, 1); }

/* ---- steps ------------------------------------------------------------ */

/* step(min, x): 0 when x < min, else 1 */
KERNEL(k_step, PUT(o0, i, vm_blend(1.0f, 0.0f, vm_lane(i1[i] < i0[i]))))

/* smoothstep(min, max, x): 0 below min, 1 from max on, Hermite between.
 * The division only happens where min <= x < max, so never by zero. */
static inline float smoothstep_(float a, float b, float x)
{
    if (isnan(x))
        return x;
    if (x < a)
        return 0.0f;
    if (x >= b)
        return 1.0f;
    float t = (0.5f * x - 0.5f * a) / (0.5f * b - 0.5f * a);   /* halves: no overflow */
    return t * t * (3.0f - 2.0f * t);
}

KERNEL(k_smoothstep, PUT(o0, i, smoothstep_(i0[i], i1[i], i2[i])))

/* filterstep(edge, s1, s2, ["filter", name], ["width", w]): step(edge, x)
 * convolved with a filter whose support is [s1, s2] (widened by w about
 * its centre), i.e. 1 - F(z) with F the filter's integral over [-1, z] on
 * the support mapped to [-1, 1]. The filters of RISpec 3.2: "catmull-rom"
 * (the default), "box", "triangle", "gaussian" (exp(-2 z^2) on the support
 * mapped to [-1, 1], as RiGaussianFilter). */
enum { FS_CATMULLROM, FS_BOX, FS_TRIANGLE, FS_GAUSSIAN };

/* The integral from 0 to r of the Catmull-Rom filter (support |r| < 2). */
static inline float catrom_integral(float r)
{
    if (r < 1.0f)
        return r * (1.0f + r * r * (-2.5f / 3.0f + 0.375f * r));
    float g1 = 0.375f - 2.5f / 3.0f + 1.0f, h1 = -0.125f + 2.5f / 3.0f - 2.0f + 2.0f;
    float h = r * (2.0f + r * (-2.0f + r * (2.5f / 3.0f - 0.125f * r)));
    return g1 + h - h1;
}

static inline float filter_cdf(int filter, float z)
{
    if (z <= -1.0f)
        return 0.0f;
    if (z >= 1.0f)
        return 1.0f;
    float a = fabsf(z), s = z < 0.0f ? -1.0f : 1.0f;
    switch (filter) {
    case FS_BOX:
        return 0.5f * (z + 1.0f);
    case FS_TRIANGLE:
        return 0.5f + s * (a - 0.5f * a * a);
    case FS_GAUSSIAN: {
        const float k = 1.41421356f, norm = 0.954499736f;   /* erf(sqrt 2) */
        return 0.5f + 0.5f * s * erff(k * a) / norm;
    }
    default:
        return 0.5f + s * catrom_integral(2.0f * a);
    }
}

static inline float filterstep_(int filter, float edge, float s1, float s2, float w)
{
    if (isnan(edge) || isnan(s1) || isnan(s2) || isnan(w))
        return edge + s1 + s2 + w;
    float lo = fmin_(s1, s2), hi = fmax_(s1, s2);
    float c = 0.5f * lo + 0.5f * hi, h = (0.5f * hi - 0.5f * lo) * fabsf(w);
    if (!(h > 0.0f) || !isfinite(h))
        return c >= edge ? 1.0f : 0.0f;
    return clamp01(1.0f - filter_cdf(filter, (edge - c) / h));
}

/* Runs filterstep over the lanes: edge from args[0], the interval's ends
 * from lo and hi, the parameter list from args[first] on. */
static void filterstep_run(VmCall *c, const float *restrict lo, const float *restrict hi, int first)
{
    int filter = FS_CATMULLROM;
    const VmSlab *width = NULL;
    for (int a = first; a + 1 < c->nargs; a += 2) {
        const char *name = c->args[a].s;
        const VmSlab *v = &c->args[a + 1];
        if (name && (!strcmp(name, "width") || !strcmp(name, "swidth")) && v->ncomp == 1) {
            width = v;
        } else if (name && !strcmp(name, "filter") && v->s) {
            filter = !strcmp(v->s, "box") ? FS_BOX : !strcmp(v->s, "triangle") ? FS_TRIANGLE
                   : !strcmp(v->s, "gaussian") ? FS_GAUSSIAN : FS_CATMULLROM;
            if (filter == FS_CATMULLROM && strcmp(v->s, "catmull-rom"))
                vm_call_warn_once(c, "filterstep: unknown filter; using \"catmull-rom\"");
        } else {
            vm_call_warn_once(c, "filterstep: unknown or ill-typed parameter ignored");
        }
    }
    if ((c->nargs - first) % 2)
        vm_call_warn_once(c, "filterstep: parameter without a value ignored");
    float *restrict r = c->res.p;
    const float *restrict e = c->args[0].p;
    const float *restrict w = width ? width->p : NULL;
    KLOOP(c, i, PUT(r, i, filterstep_(filter, e[i], lo[i], hi[i], w ? w[i] : 1.0f)));
}

void k_filterstep(VmCall *c) { filterstep_run(c, c->args[1].p, c->args[2].p, 3); }

/* filterstep(edge, s, ...): over [s - w/2, s + w/2], w the change of s
 * across the micropolygon, |Du(s)| du + |Dv(s)| dv, from the grid's
 * derivatives (k_Du, k_Dv: 0 for a uniform s or a grid without topology,
 * where the result is step(edge, s)). Scratch: Du, Dv, then the ends. */
void k_filterstep_d(VmCall *c)
{
    int st = c->stride, n = c->n;
    float *restrict ds = c->scratch, *restrict dt = c->scratch + st;
    float *restrict lo = c->scratch + 2 * st, *restrict hi = c->scratch + 3 * st;
    VmCall part = *c;
    part.args = &c->args[1];
    part.nargs = 1;
    part.res = (VmSlab){ds, st, 1, 1, NULL};
    part.scratch = c->scratch + 4 * st;
    k_Du(&part);
    part.res.p = dt;
    k_Dv(&part);
    const float *restrict x = c->args[1].p;
    const float *du = c->grid ? c->grid->g[GL_du] : NULL, *dv = c->grid ? c->grid->g[GL_dv] : NULL;
    for (int i = 0; i < n; i++) {
        float hu = du && c->n > 1 ? du[i] : 0.0f, hv = dv && c->n > 1 ? dv[i] : 0.0f;
        float w = c->mask[i] ? fabsf(ds[i] * hu) + fabsf(dt[i] * hv) : 0.0f;
        w = isfinite(w) ? w : 0.0f;
        lo[i] = x[i] - 0.5f * w;
        hi[i] = x[i] + 0.5f * w;
    }
    filterstep_run(c, lo, hi, 2);
}

/* ---- spline ------------------------------------------------------------ */

/* spline([basis,] t, v0, v1, ..., vk-1): the cubic spline of the basis
 * through the control values, t in [0, 1] (clamped; NaN reads 0) spread
 * evenly over its segments. A basis is a 4x4 matrix M (rows: the weights
 * of u^3, u^2, u, 1 for the 4 control values of a segment) and a step
 * between segments, as RiBasis: "catmull-rom" (the default) and
 * "b-spline" step 1, "bezier" step 3, "hermite" step 2 (value, tangent
 * pairs), "linear" step 1 (straight lines through v1 .. vk-2: the end
 * values are ignored as the interpolating cubic ignores them). A call has
 * (k - 4) / step + 1 segments; values that complete no segment are
 * ignored.
 *
 * The kernel never gathers: it computes each lane's segment and its four
 * weights once, then walks the control values, adding value j times the
 * weight it has in that lane's segment (0 outside it). Each pass is a
 * plain loop over the lanes; a spline of k values costs k passes.
 * Scratch: base, the 4 weights, 3 sums, u. A value
 * of another kind than the result (the table leaves the variadic part
 * unchecked) contributes its first components; a string contributes 0. */
typedef struct {
    const char *name;
    float m[4][4];
    int step;
} SplineBasis;

static const SplineBasis spline_bases[] = {
    {"catmull-rom", {{-0.5f, 1.5f, -1.5f, 0.5f}, {1.0f, -2.5f, 2.0f, -0.5f},
                     {-0.5f, 0.0f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}}, 1},
    {"b-spline", {{-1.0f / 6, 3.0f / 6, -3.0f / 6, 1.0f / 6}, {3.0f / 6, -6.0f / 6, 3.0f / 6, 0.0f},
                  {-3.0f / 6, 0.0f, 3.0f / 6, 0.0f}, {1.0f / 6, 4.0f / 6, 1.0f / 6, 0.0f}}, 1},
    {"bezier", {{-1.0f, 3.0f, -3.0f, 1.0f}, {3.0f, -6.0f, 3.0f, 0.0f},
                {-3.0f, 3.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, 3},
    {"hermite", {{2.0f, 1.0f, -2.0f, 1.0f}, {-3.0f, -2.0f, 3.0f, -1.0f},
                 {0.0f, 1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, 2},
    {"linear", {{0.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 0.0f},
                {0.0f, -1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}}, 1},
};

void k_spline(VmCall *c)
{
    const SplineBasis *b = &spline_bases[0];
    int first = 0;
    if (c->args[0].ncomp == 0) {
        const char *name = c->args[0].s ? c->args[0].s : "";
        int found = 0;
        for (size_t k = 0; k < sizeof spline_bases / sizeof spline_bases[0]; k++)
            if (!strcmp(name, spline_bases[k].name) ||
                (k == 1 && !strcmp(name, "bspline")) || (k == 0 && !strcmp(name, "catrom"))) {
                b = &spline_bases[k];
                found = 1;
            }
        if (!found)
            vm_call_warn_once(c, "spline: unknown basis; using \"catmull-rom\"");
        first = 1;
    }
    int nv = c->nargs - first - 1, nseg = (nv - 4) / b->step + 1, nc = c->res.ncomp;
    const VmSlab *vals = &c->args[first + 1];
    const float *restrict t = c->args[first].p;
    int n = c->n, st = c->stride;
    float *restrict base = c->scratch, *restrict w = c->scratch + st, *restrict acc = c->scratch + 5 * st;
    float fseg = (float)nseg;
    float step = (float)b->step, *restrict u = c->scratch + 8 * st;
    VM_FOR(i, n, {
        float x = clamp01(t[i]) * fseg;
        float s = fmin_((float)(int32_t)x, fseg - 1.0f);   /* x >= 0: truncation is floor */
        u[i] = x - s;
        base[i] = s * step;
    });
    for (int k = 0; k < 4; k++) {
        float m0 = b->m[0][k], m1 = b->m[1][k], m2 = b->m[2][k], m3 = b->m[3][k];
        float *restrict wk = w + k * st;
        VM_FOR(i, n, wk[i] = ((m0 * u[i] + m1) * u[i] + m2) * u[i] + m3);
    }
    for (int k = 0; k < nc; k++) {
        float *restrict a = acc + k * st;
        VM_FOR(i, n, a[i] = 0.0f);
    }
    for (int j = 0; j < nv; j++) {
        int vc = vals[j].ncomp;
        if (vc == 0)
            continue;
        float fj = (float)j;
        for (int k = 0; k < nc; k++) {
            const float *restrict v = CMP(vals[j], k < vc ? k : vc - 1);
            float *restrict a = acc + k * st;
            const float *restrict w0 = w, *restrict w1 = w + st, *restrict w2 = w + 2 * st;
            const float *restrict w3 = w + 3 * st;
            VM_FOR(i, n, {
                float d = fj - base[i];
                float wt = vm_blend(0.0f, w0[i], vm_lane(d == 0.0f));
                wt = vm_blend(wt, w1[i], vm_lane(d == 1.0f));
                wt = vm_blend(wt, w2[i], vm_lane(d == 2.0f));
                wt = vm_blend(wt, w3[i], vm_lane(d == 3.0f));
                a[i] += wt * v[i];
            });
        }
    }
    for (int k = 0; k < nc; k++) {
        float *restrict r = CMP(c->res, k);
        const float *restrict a = acc + k * st;
        KLOOP(c, i, PUT(r, i, a[i]));
    }
}
