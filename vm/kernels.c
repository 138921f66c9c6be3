/* kernels.c: the builtin functions of the shading language, one kernel per
 * row of stdlib/builtins.def, bound by expanding that table (vm_kernels is
 * indexed by row, so there is no second list of builtins).
 *
 * Every kernel is one counted loop over the call's lanes written once with
 * KLOOP: the body stores with PUT, which blends the new value into the
 * destination under the lane mask; when all lanes are on KLOOP runs the same
 * body with a constant all-ones mask, and the blend folds away (the
 * unmasked twin). The math is made robust where it is fragile: sqrt of a
 * negative is 0, acos clamps, normalize of zero is zero, pow of a negative
 * base to a fractional power is 0, a rotation about a zero-length axis
 * returns its input with one warning. The file is arranged math, geometry,
 * random, ray tracing, printf, then the table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "kernels.h"

#define KLOOP(c, i, ...)                                                      \
    do {                                                                      \
        const int32_t *restrict m_ = (c)->mask;                               \
        if ((c)->all_on) {                                                    \
            VM_FOR(i, (c)->n, { const int32_t on_ = -1; __VA_ARGS__; });      \
        } else {                                                              \
            VM_FOR(i, (c)->n, { const int32_t on_ = m_[i]; __VA_ARGS__; });   \
        }                                                                     \
    } while (0)

#define PUT(d, i, v) ((d)[i] = vm_blend((d)[i], (v), on_))

/* Component k of slab a. */
#define CMP(a, k) ((a).p + (size_t)(k) * (size_t)(a).cs)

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

/* ---- math ------------------------------------------------------------ */

#define K_UNARY(name, expr)                                                   \
    static void name(VmCall *c)                                               \
    {                                                                         \
        float *restrict d = c->res.p;                                         \
        const float *restrict a = c->args[0].p;                               \
        KLOOP(c, i, { float x = a[i]; PUT(d, i, (expr)); });                  \
    }

#define K_BINARY(name, expr)                                                  \
    static void name(VmCall *c)                                               \
    {                                                                         \
        float *restrict d = c->res.p;                                         \
        const float *restrict a = c->args[0].p, *restrict b = c->args[1].p;   \
        KLOOP(c, i, { float x = a[i], y = b[i]; PUT(d, i, (expr)); });        \
    }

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

K_UNARY(k_sqrt, safe_sqrt(x))
K_UNARY(k_cos, safe_cos(x))
K_UNARY(k_sin, safe_sin(x))
K_UNARY(k_acos, safe_acos(x))
K_BINARY(k_pow, safe_pow(x, y))
K_BINARY(k_min_f, fmin_(x, y))
K_BINARY(k_max_f, fmax_(x, y))

static void k_clamp_f(VmCall *c)
{
    float *restrict d = c->res.p;
    const float *restrict a = c->args[0].p, *restrict lo = c->args[1].p, *restrict hi = c->args[2].p;
    KLOOP(c, i, { PUT(d, i, fmin_(fmax_(a[i], lo[i]), hi[i])); });
}

static void k_mix_f(VmCall *c)
{
    float *restrict d = c->res.p;
    const float *restrict a = c->args[0].p, *restrict b = c->args[1].p, *restrict t = c->args[2].p;
    KLOOP(c, i, { PUT(d, i, a[i] * (1.0f - t[i]) + b[i] * t[i]); });
}

/* Triple kernels applied per component with a float kernel body. */
#define K_TRIPLE2(name, expr)                                                 \
    static void name(VmCall *c)                                               \
    {                                                                         \
        for (int k = 0; k < 3; k++) {                                         \
            float *restrict d = CMP(c->res, k);                               \
            const float *restrict a = CMP(c->args[0], k);                     \
            const float *restrict b = CMP(c->args[1], k);                     \
            KLOOP(c, i, { float x = a[i], y = b[i]; PUT(d, i, (expr)); });    \
        }                                                                     \
    }

K_TRIPLE2(k_min_t, fmin_(x, y))
K_TRIPLE2(k_max_t, fmax_(x, y))

static void k_clamp_t(VmCall *c)
{
    for (int k = 0; k < 3; k++) {
        float *restrict d = CMP(c->res, k);
        const float *restrict a = CMP(c->args[0], k), *restrict lo = CMP(c->args[1], k),
                              *restrict hi = CMP(c->args[2], k);
        KLOOP(c, i, { PUT(d, i, fmin_(fmax_(a[i], lo[i]), hi[i])); });
    }
}

static void k_mix_tf(VmCall *c)
{
    const float *restrict t = c->args[2].p;
    for (int k = 0; k < 3; k++) {
        float *restrict d = CMP(c->res, k);
        const float *restrict a = CMP(c->args[0], k), *restrict b = CMP(c->args[1], k);
        KLOOP(c, i, { PUT(d, i, a[i] * (1.0f - t[i]) + b[i] * t[i]); });
    }
}

static void k_mix_tt(VmCall *c)
{
    for (int k = 0; k < 3; k++) {
        float *restrict d = CMP(c->res, k);
        const float *restrict a = CMP(c->args[0], k), *restrict b = CMP(c->args[1], k),
                              *restrict t = CMP(c->args[2], k);
        KLOOP(c, i, { PUT(d, i, a[i] * (1.0f - t[i]) + b[i] * t[i]); });
    }
}

/* ---- geometry -------------------------------------------------------- */

static void k_length(VmCall *c)
{
    float *restrict d = c->res.p;
    const float *restrict x = CMP(c->args[0], 0), *restrict y = CMP(c->args[0], 1),
                          *restrict z = CMP(c->args[0], 2);
    KLOOP(c, i, { PUT(d, i, sqrtf(x[i] * x[i] + y[i] * y[i] + z[i] * z[i])); });
}

static void k_normalize(VmCall *c)
{
    float *restrict dx = CMP(c->res, 0), *restrict dy = CMP(c->res, 1), *restrict dz = CMP(c->res, 2);
    const float *restrict x = CMP(c->args[0], 0), *restrict y = CMP(c->args[0], 1),
                          *restrict z = CMP(c->args[0], 2);
    KLOOP(c, i, {
        float l = sqrtf(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
        int32_t ok = vm_lane(l > 0.0f);
        float inv = vm_blend(0.0f, 1.0f / vm_blend(1.0f, l, ok), ok);
        PUT(dx, i, x[i] * inv);
        PUT(dy, i, y[i] * inv);
        PUT(dz, i, z[i] * inv);
    });
}

/* faceforward(N, I): N turned to face against I, using N itself as the
 * reference: N when I . N < 0, else -N. */
static void k_faceforward(VmCall *c)
{
    float *restrict dx = CMP(c->res, 0), *restrict dy = CMP(c->res, 1), *restrict dz = CMP(c->res, 2);
    const float *restrict nx = CMP(c->args[0], 0), *restrict ny = CMP(c->args[0], 1),
                          *restrict nz = CMP(c->args[0], 2);
    const float *restrict ix = CMP(c->args[1], 0), *restrict iy = CMP(c->args[1], 1),
                          *restrict iz = CMP(c->args[1], 2);
    KLOOP(c, i, {
        float d = ix[i] * nx[i] + iy[i] * ny[i] + iz[i] * nz[i];
        float s = vm_blend(-1.0f, 1.0f, vm_lane(d < 0.0f));
        PUT(dx, i, s * nx[i]);
        PUT(dy, i, s * ny[i]);
        PUT(dz, i, s * nz[i]);
    });
}

/* reflect(I, N) = I - 2 (I . N) N */
static void k_reflect(VmCall *c)
{
    float *restrict dx = CMP(c->res, 0), *restrict dy = CMP(c->res, 1), *restrict dz = CMP(c->res, 2);
    const float *restrict ix = CMP(c->args[0], 0), *restrict iy = CMP(c->args[0], 1),
                          *restrict iz = CMP(c->args[0], 2);
    const float *restrict nx = CMP(c->args[1], 0), *restrict ny = CMP(c->args[1], 1),
                          *restrict nz = CMP(c->args[1], 2);
    KLOOP(c, i, {
        float d2 = 2.0f * (ix[i] * nx[i] + iy[i] * ny[i] + iz[i] * nz[i]);
        PUT(dx, i, ix[i] - d2 * nx[i]);
        PUT(dy, i, iy[i] - d2 * ny[i]);
        PUT(dz, i, iz[i] - d2 * nz[i]);
    });
}

/* rotate(Q, angle, P0, P1): Q turned by angle radians about the axis
 * through P0 towards P1, right-handed (looking from P1 back to P0 a positive
 * angle turns counter-clockwise), by Rodrigues' formula. A point is turned
 * about the axis line; a vector or normal (rows v(vfpp), n(nfpp)) is a
 * direction and is turned about the axis direction only. An axis shorter
 * than 1e-12 of the points' size leaves Q unchanged and warns once. */
static void k_rotate(VmCall *c)
{
    int is_point = sl_builtins[c->row].sig[0] == 'p';
    float *restrict dx = CMP(c->res, 0), *restrict dy = CMP(c->res, 1), *restrict dz = CMP(c->res, 2);
    const float *restrict qx = CMP(c->args[0], 0), *restrict qy = CMP(c->args[0], 1),
                          *restrict qz = CMP(c->args[0], 2);
    const float *restrict ang = c->args[1].p;
    const float *restrict ax0 = CMP(c->args[2], 0), *restrict ay0 = CMP(c->args[2], 1),
                          *restrict az0 = CMP(c->args[2], 2);
    const float *restrict ax1 = CMP(c->args[3], 0), *restrict ay1 = CMP(c->args[3], 1),
                          *restrict az1 = CMP(c->args[3], 2);
    const float pt = is_point ? 1.0f : 0.0f;
    int32_t degenerate = 0;
    KLOOP(c, i, {
        float ax = ax1[i] - ax0[i], ay = ay1[i] - ay0[i], az = az1[i] - az0[i];
        float len2 = ax * ax + ay * ay + az * az;
        float size2 = ax0[i] * ax0[i] + ay0[i] * ay0[i] + az0[i] * az0[i] +
                      ax1[i] * ax1[i] + ay1[i] * ay1[i] + az1[i] * az1[i];
        int32_t ok = vm_lane(len2 > 1e-24f * size2 && len2 > 0.0f);
        degenerate |= ~ok & on_;
        float inv = vm_blend(0.0f, 1.0f / sqrtf(vm_blend(1.0f, len2, ok)), ok);
        ax *= inv;
        ay *= inv;
        az *= inv;
        float ox = pt * ax0[i], oy = pt * ay0[i], oz = pt * az0[i];
        float px = qx[i] - ox, py = qy[i] - oy, pz = qz[i] - oz;
        float a = ang[i];
        float co = safe_cos(a), si = safe_sin(a);
        float dt = (ax * px + ay * py + az * pz) * (1.0f - co);
        float rx = px * co + (ay * pz - az * py) * si + ax * dt + ox;
        float ry = py * co + (az * px - ax * pz) * si + ay * dt + oy;
        float rz = pz * co + (ax * py - ay * px) * si + az * dt + oz;
        PUT(dx, i, vm_blend(qx[i], rx, ok));
        PUT(dy, i, vm_blend(qy[i], ry, ok));
        PUT(dz, i, vm_blend(qz[i], rz, ok));
    });
    if (degenerate)
        vm_call_warn_once(c, "rotate: axis from P0 to P1 has zero length; Q returned unchanged");
}

/* comp(v, i): component i of v, i clamped to 0..2 (NaN reads 0). */
static void k_comp(VmCall *c)
{
    float *restrict d = c->res.p;
    const float *restrict x = CMP(c->args[0], 0), *restrict y = CMP(c->args[0], 1),
                          *restrict z = CMP(c->args[0], 2);
    const float *restrict ix = c->args[1].p;
    KLOOP(c, i, {
        float k = ix[i];
        float v = vm_blend(x[i], vm_blend(y[i], z[i], vm_lane(k >= 2.0f)), vm_lane(k >= 1.0f));
        PUT(d, i, v);
    });
}

#define K_COMPONENT(name, k)                                                  \
    static void name(VmCall *c)                                               \
    {                                                                         \
        float *restrict d = c->res.p;                                         \
        const float *restrict a = CMP(c->args[0], k);                         \
        KLOOP(c, i, { PUT(d, i, a[i]); });                                    \
    }

K_COMPONENT(k_xcomp, 0)
K_COMPONENT(k_ycomp, 1)
K_COMPONENT(k_zcomp, 2)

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
    h = mix32(h ^ (c->pc * 0x85ebca6bu));
    h = mix32(h ^ (c->count * 0xc2b2ae35u));
    return mix32(h ^ (comp * 0x27d4eb2fu + 0x165667b1u));
}

static void random_fill(VmCall *c, float *restrict d, uint32_t comp)
{
    uint32_t base = random_stream(c, comp);
    KLOOP(c, i, {
        uint32_t h = mix32(base ^ mix32((uint32_t)i * 0x9e3779b9u + 0x7f4a7c15u));
        PUT(d, i, (float)(h >> 8) * (1.0f / 16777216.0f));
    });
}

static void k_random_f(VmCall *c) { random_fill(c, c->res.p, 0); }

static void k_random_t(VmCall *c)
{
    for (int k = 0; k < 3; k++)
        random_fill(c, CMP(c->res, k), (uint32_t)k);
}

/* ---- ray tracing ----------------------------------------------------- */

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
 * ("%" [-+ #0] width [.prec] conv). */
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
        while (*q && strchr("-+ #0", *q))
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
