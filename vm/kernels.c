/* kernels.c: the builtin functions of the shading language, one kernel per
 * row of stdlib/builtins.def, bound by expanding that table (vm_kernels is
 * indexed by row, so there is no second list of builtins).
 *
 * A kernel's lane loop is written once, with KERNEL, as a body over flat
 * component slabs: o0..o2 are the components of the result and then of the
 * output arguments, i0..i9 those of the input arguments in order (x y z
 * for a triple). KERNEL generates three lane functions from the body: an
 * unmasked one for a call with all lanes on, a masked twin whose stores
 * (PUT) blend under the lane mask, and a plain one for a uniform call (one
 * lane, unaligned). The lane functions take every slab as a restrict,
 * 64-byte aligned parameter, which is what lets gcc's vectoriser take the
 * loops at -O2. The math is made robust where it is fragile: sqrt of a
 * negative is 0, acos clamps, normalize of zero is zero, pow of a negative
 * base to a fractional power is 0, a rotation about a zero-length axis
 * returns its input with one warning. The file is arranged: the lane
 * machinery, math, geometry, random, ray tracing, printf, then the table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "kernels.h"

/* Component k of slab a. */
#define CMP(a, k) ((a).p + (size_t)(k) * (size_t)(a).cs)

#define PUT(d, i, v) ((d)[i] = vm_blend((d)[i], (v), on_))

static inline float fmin_(float a, float b) { return a < b ? a : b; }
static inline float fmax_(float a, float b) { return a > b ? a : b; }

void vm_call_diag(VmCall *c, VmDiagLevel level, const char *msg)
{
    const char *file = NULL;
    uint32_t line = 0;
    slo_line_of(c->slo, c->pc, &file, &line);
    if (c->svc && c->svc->diag)
        c->svc->diag(c->host, level, file, (int)line, msg);
    else
        fprintf(stderr, "%s:%u: %s: %s\n", file ? file : "?", (unsigned)line,
                level == VM_DIAG_ERROR ? "error" : "warning", msg);
}

void vm_call_warn_once(VmCall *c, const char *msg)
{
    if (*c->warned)
        return;
    *c->warned = 1;
    vm_call_diag(c, VM_DIAG_WARNING, msg);
}

/* ---- the lane machinery --------------------------------------------- */

#define LANE_PARAMS                                                           \
    float *restrict o0_, float *restrict o1_, float *restrict o2_,            \
        const float *restrict i0_, const float *restrict i1_,                 \
        const float *restrict i2_, const float *restrict i3_,                 \
        const float *restrict i4_, const float *restrict i5_,                 \
        const float *restrict i6_, const float *restrict i7_,                 \
        const float *restrict i8_, const float *restrict i9_,                 \
        const int32_t *restrict m_, int n, float k0, uint32_t u0

#define LANE_SLABS(AL)                                                        \
    float *o0 = AL(o0_), *o1 = AL(o1_), *o2 = AL(o2_);                        \
    const float *i0 = AL(i0_), *i1 = AL(i1_), *i2 = AL(i2_), *i3 = AL(i3_);   \
    const float *i4 = AL(i4_), *i5 = AL(i5_), *i6 = AL(i6_), *i7 = AL(i7_);   \
    const float *i8 = AL(i8_), *i9 = AL(i9_);                                 \
    (void)o0; (void)o1; (void)o2; (void)i0; (void)i1; (void)i2; (void)i3;     \
    (void)i4; (void)i5; (void)i6; (void)i7; (void)i8; (void)i9;               \
    (void)k0; (void)u0

#define AS_IS(p) (p)

typedef int32_t (*LaneFn)(LANE_PARAMS);

/* The body may OR lane flags into acc_ (returned to the kernel). */
#define KERNEL_LANES(name, ...)                                               \
    static int32_t name##_lanes(LANE_PARAMS)                                  \
    {                                                                         \
        LANE_SLABS(VM_ALIGNED);                                               \
        const int32_t *m = VM_ALIGNED(m_);                                    \
        int32_t acc_ = 0;                                                     \
        VM_FOR(i, n, const int32_t on_ = m[i]; __VA_ARGS__);                  \
        return acc_;                                                          \
    }                                                                         \
    static int32_t name##_lanes_on(LANE_PARAMS)                               \
    {                                                                         \
        LANE_SLABS(VM_ALIGNED);                                               \
        int32_t acc_ = 0;                                                     \
        VM_FOR(i, n, const int32_t on_ = -1; __VA_ARGS__);                    \
        return acc_;                                                          \
    }                                                                         \
    static int32_t name##_lanes_one(LANE_PARAMS)                              \
    {                                                                         \
        LANE_SLABS(AS_IS);                                                    \
        int32_t acc_ = 0;                                                     \
        for (int i = 0; i < n; i++) {                                         \
            const int32_t on_ = -1;                                           \
            __VA_ARGS__;                                                      \
        }                                                                     \
        return acc_;                                                          \
    }

#define KERNEL(name, ...)                                                     \
    KERNEL_LANES(name, __VA_ARGS__)                                           \
    static void name(VmCall *c) { run_lanes(c, name##_lanes_on, name##_lanes, name##_lanes_one, 0.0f, 0); }

/* Splits the call's slabs into output and input components and runs the
 * right lane function; returns the body's OR of flags. */
static int32_t run_lanes(VmCall *c, LaneFn on, LaneFn masked, LaneFn one, float k0, uint32_t u0)
{
    float *o[3] = {0};
    const float *in[10] = {0};
    int no = 0, ni = 0;
    SlSignature sig;
    sl_builtin_signature(c->row, &sig);
    for (int k = 0; k < c->res.ncomp && no < 3; k++)
        o[no++] = CMP(c->res, k);
    for (int a = 0; a < c->nargs && a < sig.nargs; a++)
        for (int k = 0; k < c->args[a].ncomp; k++) {
            if (sig.is_output[a] && no < 3)
                o[no++] = CMP(c->args[a], k);
            else if (!sig.is_output[a] && ni < 10)
                in[ni++] = CMP(c->args[a], k);
        }
    LaneFn f = c->stride == 1 ? one : c->all_on ? on : masked;
    return f(o[0], o[1], o[2], in[0], in[1], in[2], in[3], in[4], in[5], in[6], in[7], in[8],
             in[9], c->mask, c->n, k0, u0);
}

/* ---- math ------------------------------------------------------------ */

static inline float safe_sqrt(float x) { return sqrtf(vm_blend(0.0f, x, vm_lane(x > 0.0f))); }

static inline float safe_pow(float x, float y)
{
    if (x < 0.0f && y != floorf(y))
        return 0.0f;
    if (x == 0.0f && y < 0.0f)
        return 0.0f;
    return powf(x, y);
}

static inline float safe_acos(float x) { return acosf(x < -1.0f ? -1.0f : x > 1.0f ? 1.0f : x); }
static inline float safe_cos(float x) { return isfinite(x) ? cosf(x) : 0.0f; }
static inline float safe_sin(float x) { return isfinite(x) ? sinf(x) : 0.0f; }

KERNEL(k_sqrt, PUT(o0, i, safe_sqrt(i0[i])))
KERNEL(k_cos, PUT(o0, i, safe_cos(i0[i])))
KERNEL(k_sin, PUT(o0, i, safe_sin(i0[i])))
KERNEL(k_acos, PUT(o0, i, safe_acos(i0[i])))
KERNEL(k_pow, PUT(o0, i, safe_pow(i0[i], i1[i])))
KERNEL(k_min_f, PUT(o0, i, fmin_(i0[i], i1[i])))
KERNEL(k_max_f, PUT(o0, i, fmax_(i0[i], i1[i])))
KERNEL(k_clamp_f, PUT(o0, i, fmin_(fmax_(i0[i], i1[i]), i2[i])))
KERNEL(k_mix_f, PUT(o0, i, i0[i] * (1.0f - i2[i]) + i1[i] * i2[i]))

/* triples: a = i0..i2, b = i3..i5, c = i6..i8 */
KERNEL(k_min_t, PUT(o0, i, fmin_(i0[i], i3[i])); PUT(o1, i, fmin_(i1[i], i4[i]));
       PUT(o2, i, fmin_(i2[i], i5[i])))
KERNEL(k_max_t, PUT(o0, i, fmax_(i0[i], i3[i])); PUT(o1, i, fmax_(i1[i], i4[i]));
       PUT(o2, i, fmax_(i2[i], i5[i])))
KERNEL(k_clamp_t, PUT(o0, i, fmin_(fmax_(i0[i], i3[i]), i6[i]));
       PUT(o1, i, fmin_(fmax_(i1[i], i4[i]), i7[i]));
       PUT(o2, i, fmin_(fmax_(i2[i], i5[i]), i8[i])))
/* mix(a, b, float t): t = i6 */
KERNEL(k_mix_tf, float t = i6[i]; PUT(o0, i, i0[i] * (1.0f - t) + i3[i] * t);
       PUT(o1, i, i1[i] * (1.0f - t) + i4[i] * t); PUT(o2, i, i2[i] * (1.0f - t) + i5[i] * t))
KERNEL(k_mix_tt, PUT(o0, i, i0[i] * (1.0f - i6[i]) + i3[i] * i6[i]);
       PUT(o1, i, i1[i] * (1.0f - i7[i]) + i4[i] * i7[i]);
       PUT(o2, i, i2[i] * (1.0f - i8[i]) + i5[i] * i8[i]))

/* ---- geometry -------------------------------------------------------- */

KERNEL(k_length, PUT(o0, i, sqrtf(i0[i] * i0[i] + i1[i] * i1[i] + i2[i] * i2[i])))

KERNEL(k_normalize,
       float x = i0[i]; float y = i1[i]; float z = i2[i];
       float l = sqrtf(x * x + y * y + z * z);
       int32_t ok = vm_lane(l > 0.0f);
       float inv = vm_blend(0.0f, 1.0f / vm_blend(1.0f, l, ok), ok);
       PUT(o0, i, x * inv); PUT(o1, i, y * inv); PUT(o2, i, z * inv))

/* faceforward(N, I): N turned to face against I, using N itself as the
 * reference: N when I . N < 0, else -N.  N = i0..i2, I = i3..i5 */
KERNEL(k_faceforward,
       float d = i3[i] * i0[i] + i4[i] * i1[i] + i5[i] * i2[i];
       float s = vm_blend(-1.0f, 1.0f, vm_lane(d < 0.0f));
       PUT(o0, i, s * i0[i]); PUT(o1, i, s * i1[i]); PUT(o2, i, s * i2[i]))

/* reflect(I, N) = I - 2 (I . N) N.  I = i0..i2, N = i3..i5 */
KERNEL(k_reflect,
       float d2 = 2.0f * (i0[i] * i3[i] + i1[i] * i4[i] + i2[i] * i5[i]);
       PUT(o0, i, i0[i] - d2 * i3[i]); PUT(o1, i, i1[i] - d2 * i4[i]);
       PUT(o2, i, i2[i] - d2 * i5[i]))

/* rotate(Q, angle, P0, P1): Q turned by angle radians about the axis
 * through P0 towards P1, right-handed (looking from P1 back to P0 a positive
 * angle turns counter-clockwise), by Rodrigues' formula. A point is turned
 * about the axis line; a vector or normal (rows v(vfpp), n(nfpp)) is a
 * direction and is turned about the axis direction only (k0 = 0). An axis
 * shorter than 1e-12 of the points' size leaves Q unchanged and warns once.
 * Q = i0..i2, angle = i3, P0 = i4..i6, P1 = i7..i9. */
KERNEL_LANES(k_rotate,
    float ax = i7[i] - i4[i]; float ay = i8[i] - i5[i]; float az = i9[i] - i6[i];
    float len2 = ax * ax + ay * ay + az * az;
    float size2 = i4[i] * i4[i] + i5[i] * i5[i] + i6[i] * i6[i] +
                  i7[i] * i7[i] + i8[i] * i8[i] + i9[i] * i9[i];
    int32_t ok = vm_lane(len2 > 1e-24f * size2) & vm_lane(len2 > 0.0f);
    acc_ |= ~ok & on_;
    float inv = vm_blend(0.0f, 1.0f / sqrtf(vm_blend(1.0f, len2, ok)), ok);
    ax *= inv; ay *= inv; az *= inv;
    float ox = k0 * i4[i]; float oy = k0 * i5[i]; float oz = k0 * i6[i];
    float px = i0[i] - ox; float py = i1[i] - oy; float pz = i2[i] - oz;
    float co = safe_cos(i3[i]); float si = safe_sin(i3[i]);
    float dt = (ax * px + ay * py + az * pz) * (1.0f - co);
    float rx = px * co + (ay * pz - az * py) * si + ax * dt + ox;
    float ry = py * co + (az * px - ax * pz) * si + ay * dt + oy;
    float rz = pz * co + (ax * py - ay * px) * si + az * dt + oz;
    PUT(o0, i, vm_blend(i0[i], rx, ok));
    PUT(o1, i, vm_blend(i1[i], ry, ok));
    PUT(o2, i, vm_blend(i2[i], rz, ok)))

static void k_rotate(VmCall *c)
{
    float is_point = sl_builtins[c->row].sig[0] == 'p' ? 1.0f : 0.0f;
    if (run_lanes(c, k_rotate_lanes_on, k_rotate_lanes, k_rotate_lanes_one, is_point, 0))
        vm_call_warn_once(c, "rotate: axis from P0 to P1 has zero length; Q returned unchanged");
}

/* comp(v, i): component i of v, i clamped to 0..2 (NaN reads 0). */
KERNEL(k_comp,
       float k = i3[i];
       PUT(o0, i, vm_blend(i0[i], vm_blend(i1[i], i2[i], vm_lane(k >= 2.0f)), vm_lane(k >= 1.0f))))

KERNEL(k_xcomp, PUT(o0, i, i0[i]))
KERNEL(k_ycomp, PUT(o0, i, i1[i]))
KERNEL(k_zcomp, PUT(o0, i, i2[i]))

/* ---- random ---------------------------------------------------------- */

/* A 32-bit avalanche mixer (two multiply-xorshift rounds). */
static inline uint32_t mix32(uint32_t h)
{
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

/* The stream of one call site's one execution: depends on the grid's seed,
 * the site, how often the site ran before in this vm_run and the component;
 * each lane then mixes in its point index. Never thread or time. */
static uint32_t random_stream(const VmCall *c, uint32_t comp)
{
    uint32_t h = mix32(c->grid->seed ^ 0x9e3779b9u);
    h = mix32(h ^ (c->stream * 0x85ebca6bu));
    h = mix32(h ^ (c->count * 0xc2b2ae35u));
    return mix32(h ^ (comp * 0x27d4eb2fu + 0x165667b1u));
}

/* u0: the stream; o0: the values in [0, 1) */
KERNEL_LANES(k_random_lanes_f,
    uint32_t h = mix32(u0 ^ mix32((uint32_t)i * 0x9e3779b9u + 0x7f4a7c15u));
    PUT(o0, i, (float)(h >> 8) * (1.0f / 16777216.0f)))

static void random_fill(VmCall *c, float *d, uint32_t comp)
{
    VmCall one = *c;
    one.res.p = d;
    one.res.ncomp = 1;
    run_lanes(&one, k_random_lanes_f_lanes_on, k_random_lanes_f_lanes, k_random_lanes_f_lanes_one,
              0.0f, random_stream(c, comp));
}

static void k_random_f(VmCall *c) { random_fill(c, c->res.p, 0); }

static void k_random_t(VmCall *c)
{
    for (int k = 0; k < 3; k++)
        random_fill(c, CMP(c->res, k), (uint32_t)k);
}

/* ---- ray tracing ----------------------------------------------------- */

/* The lane loop of the two special kernels below, masked and unmasked. */
#define KLOOP(c, i, ...)                                                      \
    do {                                                                      \
        const int32_t *m_ = (c)->mask;                                        \
        if ((c)->all_on) {                                                    \
            VM_FOR(i, (c)->n, const int32_t on_ = -1; __VA_ARGS__);           \
        } else {                                                              \
            VM_FOR(i, (c)->n, const int32_t on_ = m_[i]; __VA_ARGS__);        \
        }                                                                     \
    } while (0)

/* rayhittest(P, dir, out Ph, out Nh): one batched service call for the
 * grid's active lanes. The hits land in scratch prefilled with the miss
 * values (dist VM_RAY_MISS, Ph = P, Nh = 0), then blend into the result and
 * outputs, so inactive lanes stay untouched whatever the service does. */
static void k_rayhittest(VmCall *c)
{
    int n = c->n, st = c->stride;
    float *restrict tmp = c->scratch;
    float *restrict td = tmp, *restrict tph = tmp + st, *restrict tnh = tmp + 4 * st;
    int active = 0;
    for (int k = 0; k < 3; k++) {
        const float *restrict p = CMP(c->args[0], k);
        VM_FOR(i, n, { tph[k * st + i] = p[i]; tnh[k * st + i] = 0.0f; });
    }
    VM_FOR(i, n, { td[i] = VM_RAY_MISS; });
    for (int i = 0; i < n; i++) {
        c->bytes[i] = c->mask[i] != 0;
        active += c->bytes[i];
    }
    if (active && c->svc && c->svc->rayhittest) {
        VmRayBatch rays = {n, c->bytes, {0}, {0}, c->grid->raylevel};
        VmRayHits hits = {td, {tph, tph + st, tph + 2 * st}, {tnh, tnh + st, tnh + 2 * st}};
        for (int k = 0; k < 3; k++) {
            rays.org[k] = CMP(c->args[0], k);
            rays.dir[k] = CMP(c->args[1], k);
        }
        c->svc->rayhittest(c->host, &rays, &hits);
    } else if (active) {
        vm_call_warn_once(c, "rayhittest: the renderer offers no ray tracing; every ray misses");
    }
    float *restrict d = c->res.p;
    KLOOP(c, i, { PUT(d, i, td[i]); });
    for (int k = 0; k < 3; k++) {
        float *restrict ph = CMP(c->args[2], k), *restrict nh = CMP(c->args[3], k);
        const float *restrict sp = tph + k * st, *restrict sn = tnh + k * st;
        KLOOP(c, i, { PUT(ph, i, sp[i]); PUT(nh, i, sn[i]); });
    }
}

/* ---- printf ---------------------------------------------------------- */

static void text_add(VmText *t, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        SL_PUSH(*t, s[i]);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
/* One value with a conversion spec whose flags were checked by the caller
 * ("%" [-+ 0] width [.prec] conv). */
static void text_num(VmText *t, const char *spec, char conv, float v)
{
    char buf[512];
    int len;
    if (conv == 'd' || conv == 'i') {
        double x = isfinite(v) ? (double)v : 0.0;
        long long q = x > 9e18 ? (long long)9e18 : x < -9e18 ? (long long)-9e18 : (long long)x;
        len = snprintf(buf, sizeof buf, spec, q);
    } else {
        len = snprintf(buf, sizeof buf, spec, (double)v);
    }
    if (len > 0)
        text_add(t, buf, (size_t)len < sizeof buf ? (size_t)len : sizeof buf - 1);
}
#pragma GCC diagnostic pop

/* Formats one point's line. RSL conversions: %f %g %e on floats, %d as an
 * integer, %s strings, %c %p %v %n triples as three numbers separated by
 * spaces, %m a matrix as 16; a triple given to %f prints its three
 * components the same way. Unknown or unmatched specs print literally. */
static void format_point(VmCall *c, int lane, const char *fmt)
{
    VmText *t = c->text;
    int ai = 1;
    for (const char *p = fmt; *p;) {
        if (*p != '%') {
            const char *q = strchr(p, '%');
            size_t len = q ? (size_t)(q - p) : strlen(p);
            text_add(t, p, len);
            p += len;
            continue;
        }
        if (p[1] == '%') {
            text_add(t, "%", 1);
            p += 2;
            continue;
        }
        const char *q = p + 1;
        while (*q && strchr("-+ 0", *q))
            q++;
        while (*q >= '0' && *q <= '9')
            q++;
        if (*q == '.')
            for (q++; *q >= '0' && *q <= '9'; q++) {
            }
        char conv = *q;
        size_t speclen = (size_t)(q - p);
        if (!conv || !strchr("fgedicpvnsm", conv) || speclen > 20 || ai >= c->nargs) {
            size_t len = conv ? speclen + 1 : speclen;
            text_add(t, p, len);
            p += len;
            continue;
        }
        const VmSlab *a = &c->args[ai++];
        p = q + 1;
        if (a->s || !a->p) {
            text_add(t, a->s ? a->s : "", a->s ? strlen(a->s) : 0);
            continue;
        }
        char spec[32];
        char numconv = strchr("cpvnsm", conv) ? 'g' : conv;
        memcpy(spec, q - speclen, speclen);
        if (numconv == 'd' || numconv == 'i') {
            spec[speclen] = 'l';
            spec[speclen + 1] = 'l';
            spec[speclen + 2] = 'd';
            spec[speclen + 3] = 0;
        } else {
            spec[speclen] = numconv;
            spec[speclen + 1] = 0;
        }
        for (int k = 0; k < a->ncomp; k++) {
            if (k)
                text_add(t, " ", 1);
            text_num(t, spec, numconv, CMP(*a, k)[lane]);
        }
    }
}

static void k_printf(VmCall *c)
{
    const char *fmt = c->args[0].s ? c->args[0].s : "";
    c->text->len = 0;
    for (int i = 0; i < c->n; i++)
        if (c->mask[i])
            format_point(c, i, fmt);
    if (!c->text->len)
        return;
    SL_PUSH(*c->text, 0);
    if (c->svc && c->svc->print)
        c->svc->print(c->host, c->text->data);
    else
        fputs(c->text->data, stdout);
}

/* ---- the table --------------------------------------------------------- */

const VmKernel vm_kernels[] = {
#define B(name, sig, kernel, flags) kernel,
#include "../stdlib/builtins.def"
#undef B
};
const int vm_kernel_count = (int)(sizeof vm_kernels / sizeof vm_kernels[0]);
