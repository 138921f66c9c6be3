/* kernels_noise.c: the noise family of builtins: noise (gradient noise),
 * pnoise (the same, periodic) and cellnoise, over 1 to 4 dimensions
 * (float x; x, y; point P; P, t) with float or triple results.
 *
 * Gradient noise: each integer lattice point carries a pseudo-random
 * gradient picked by an integer hash of its coordinates (one multiply-
 * xorshift avalanche of a linear mix, no permutation table); the value at
 * a point is the blend, with the quintic fade 6t^5 - 15t^4 + 10t^3 per
 * axis, of the 2^d corner gradients dotted with the offsets to the point.
 * Gradients: 1-d, a slope in [-1, 1]; 2-d, one of 8 unit directions at 45
 * degree steps; 3-d, one of the 12 cube-edge directions (+-1, +-1, 0);
 * 4-d, one of the 32 directions with one zero and three +-1 components.
 * The signed value is scaled by a per-dimension factor that gives it the
 * spread of the classic RenderMan noise (below), then mapped to [0, 1] as
 * 0.5 + 0.5 n and clamped there: the mean is 0.5 and the value is exactly
 * 0.5 at every lattice point. Each component of a triple
 * result is a separate noise (the hash seed differs per component).
 *
 * pnoise(x..., period...) wraps each lattice coordinate modulo its period
 * rounded to an integer, so pnoise(x + period) = pnoise(x) for integer
 * periods; a period that is not an integer warns once per call site, one
 * that rounds below 1 leaves its axis unwrapped.
 * cellnoise is the hash of the cell's lattice point, constant over each
 * integer cell, in [0, 1) (24 bits).
 *
 * Coordinates are clamped to +-2^30 before the lattice is found (NaN reads
 * as -2^30), so every input gives a finite value in range. All integer
 * arithmetic is unsigned 32-bit, so the values are the same bits on every
 * platform with IEEE float. The file is arranged: hashing, the gradient
 * noise of each dimension, cellnoise, then the kernels. */
#include <math.h>
#include <string.h>
#include "kernels_lanes.h"

#define NOISE_LIMIT 1073741824.0f   /* 2^30 */

/* ---- hashing ------------------------------------------------------------ */


static inline uint32_t hash4(uint32_t seed, int32_t x, int32_t y, int32_t z, int32_t w)
{
    return vm_mix32(seed + (uint32_t)x * 0x8da6b343u + (uint32_t)y * 0xd8163841u +
                     (uint32_t)z * 0xcb1ab31fu + (uint32_t)w * 0x165667b1u);
}

/* The lattice cell of x: its floor as an integer, and x's offset in it. */
static inline int32_t cell_of(float x, float *frac)
{
    x = fmin_(fmax_(x, -NOISE_LIMIT), NOISE_LIMIT);
    int32_t i = (int32_t)x;
    i -= (float)i > x;
    *frac = x - (float)i;
    return i;
}

/* i modulo the period p (p < 1: no wrap). */
static inline int32_t wrap(int32_t i, int32_t p)
{
    if (p < 1)
        return i;
    int32_t r = i % p;
    return r < 0 ? r + p : r;
}

/* A period RISpec does not allow: not an integer (it is rounded). */
static inline int32_t fractional(float p)
{
    return vm_lane(p >= 0.5f && p <= NOISE_LIMIT && p != floorf(p));
}

static inline int32_t period_of(float p)
{
    if (!(p >= 0.5f))
        return 0;
    return p > NOISE_LIMIT ? (int32_t)NOISE_LIMIT : (int32_t)(p + 0.5f);
}

static inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
static inline float lerp_(float a, float b, float t) { return a + (b - a) * t; }

/* ---- gradient noise, signed, about [-1, 1] ------------------------------- */

/* The scales give each dimension the spread of the noise other RenderMan
 * renderers make (Pixie's and Aqsis's agree within 0.008 in every
 * dimension; Aqsis's scales were fitted to PRMan's): the standard
 * deviation of the [0, 1] value over many points is 0.117 (1-d), 0.123
 * (2-d), 0.127 (3-d) and 0.129 (4-d), and the mean of |2 noise - 1| 0.175,
 * 0.200, 0.207 and 0.209 (test_kernels_noise.c has the peers' figures).
 * The extremes of the raw values are 0.5 (1-d) and sqrt(1/2) (2-d) in
 * theory, and observed over 2x10^6 samples 0.99 (3-d) and 1.20 (4-d), so
 * the scaled ones are about 0.83, 0.81, 0.93 and 1.06 (a rare 4-d extreme
 * clamps). */
#define NOISE_SCALE1 1.66f
#define NOISE_SCALE2 1.147f
#define NOISE_SCALE3 0.94f
#define NOISE_SCALE4 0.88f

static const float grad2[8][2] = {
    {1.0f, 0.0f}, {0.70710678f, 0.70710678f}, {0.0f, 1.0f}, {-0.70710678f, 0.70710678f},
    {-1.0f, 0.0f}, {-0.70710678f, -0.70710678f}, {0.0f, -1.0f}, {0.70710678f, -0.70710678f},
};

/* The 3-d gradient of hash h dotted with (x, y, z), without a table (so
 * the lane loop vectorises): the top 4 bits pick one of the 12 edge
 * directions, 12..15 repeating 0, 1, 9, 11. Directions 0..3 are
 * (+-1, +-1, 0), 4..7 (+-1, 0, +-1), 8..11 (0, +-1, +-1); bit 0 is the
 * sign of the first non-zero component, bit 1 of the second. */
static inline float grad3_dot(uint32_t h, float x, float y, float z)
{
    uint32_t g = h >> 28;
    g = g < 12u ? g : g == 12u ? 0u : g == 13u ? 1u : g == 14u ? 9u : 11u;
    uint32_t group = g >> 2;
    float first = group == 2u ? y : x, second = group == 0u ? y : z;
    float a = g & 1u ? -first : first, b = g & 2u ? -second : second;
    return a + b;
}

static inline float gnoise1(float x, int32_t px, uint32_t seed)
{
    float f;
    int32_t i = cell_of(x, &f);
    float g0 = (float)(hash4(seed, wrap(i, px), 0, 0, 0) >> 8) * (2.0f / 16777216.0f) - 1.0f;
    float g1 = (float)(hash4(seed, wrap(i + 1, px), 0, 0, 0) >> 8) * (2.0f / 16777216.0f) - 1.0f;
    return NOISE_SCALE1 * lerp_(g0 * f, g1 * (f - 1.0f), fade(f));
}

static inline float gnoise2(float x, float y, int32_t px, int32_t py, uint32_t seed)
{
    float fx, fy;
    int32_t ix = cell_of(x, &fx), iy = cell_of(y, &fy);
    float v[4];
    for (int c = 0; c < 4; c++) {
        int dx = c & 1, dy = c >> 1;
        const float *g = grad2[hash4(seed, wrap(ix + dx, px), wrap(iy + dy, py), 0, 0) >> 29];
        v[c] = g[0] * (fx - (float)dx) + g[1] * (fy - (float)dy);
    }
    float u = fade(fx);
    return NOISE_SCALE2 * lerp_(lerp_(v[0], v[1], u), lerp_(v[2], v[3], u), fade(fy));
}

static inline float gnoise3(float x, float y, float z, const int32_t *p, uint32_t seed)
{
    float fx, fy, fz;
    int32_t ix = cell_of(x, &fx), iy = cell_of(y, &fy), iz = cell_of(z, &fz);
    float v[8];
    for (int c = 0; c < 8; c++) {
        int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
        uint32_t h = hash4(seed, wrap(ix + dx, p[0]), wrap(iy + dy, p[1]), wrap(iz + dz, p[2]), 0);
        v[c] = grad3_dot(h, fx - (float)dx, fy - (float)dy, fz - (float)dz);
    }
    float u = fade(fx), w = fade(fy);
    float a = lerp_(lerp_(v[0], v[1], u), lerp_(v[2], v[3], u), w);
    float b = lerp_(lerp_(v[4], v[5], u), lerp_(v[6], v[7], u), w);
    return NOISE_SCALE3 * lerp_(a, b, fade(fz));
}

/* The same without periods, with the 8 corners written out and no
 * branch; gnoise3_free8 below is its eight-lane form. Same values, bit for
 * bit. */
#define CORNER3(dx, dy, dz)                                                   \
    grad3_dot(hash4(seed, ix + dx, iy + dy, iz + dz, 0), fx - (float)dx, fy - (float)dy, \
              fz - (float)dz)

static inline float gnoise3_free(float x, float y, float z, uint32_t seed)
{
    float fx, fy, fz;
    int32_t ix = cell_of(x, &fx), iy = cell_of(y, &fy), iz = cell_of(z, &fz);
    float u = fade(fx), w = fade(fy);
    float a = lerp_(lerp_(CORNER3(0, 0, 0), CORNER3(1, 0, 0), u),
                    lerp_(CORNER3(0, 1, 0), CORNER3(1, 1, 0), u), w);
    float b = lerp_(lerp_(CORNER3(0, 0, 1), CORNER3(1, 0, 1), u),
                    lerp_(CORNER3(0, 1, 1), CORNER3(1, 1, 1), u), w);
    return NOISE_SCALE3 * lerp_(a, b, fade(fz));
}

static inline float to_unit(float n) { return clamp01(0.5f + 0.5f * n); }

/* gnoise3_free on eight lanes, written with vectors (gcc does not
 * vectorise the lane loop of the kernel: the clamps and selects stay
 * branches), for CPUs with AVX2 (eight lanes, a 32-bit multiply in one
 * instruction; checked when the kernel runs, the lane loop serves the
 * others). Each lane does the scalar code's operations in its order, with
 * no FMA: the same bits. */
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define NOISE_AVX2 1
#if defined(__GNUC__) && !defined(__clang__)
/* every function passing F8 is inlined (the warning comes at the file's end) */
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
typedef float F8 __attribute__((vector_size(32)));
typedef int32_t I8 __attribute__((vector_size(32)));
typedef uint32_t U8 __attribute__((vector_size(32)));

#define INL __attribute__((always_inline)) static inline
INL F8 sel8(I8 m, F8 a, F8 b) { return (F8)(((I8)a & m) | ((I8)b & ~m)); }
INL U8 selu8(I8 m, U8 a, U8 b) { return (a & (U8)m) | (b & ~(U8)m); }

INL I8 cell8(F8 x, F8 *frac)
{
    const F8 zero = {0};
    x = sel8(x > -NOISE_LIMIT, x, zero - NOISE_LIMIT);   /* NaN reads as -2^30 */
    x = sel8(x < NOISE_LIMIT, x, zero + NOISE_LIMIT);
    I8 i = __builtin_convertvector(x, I8);
    i += __builtin_convertvector(i, F8) > x;
    *frac = x - __builtin_convertvector(i, F8);
    return i;
}

INL U8 mix8(U8 h)
{
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

INL F8 grad3_dot8(U8 h, F8 x, F8 y, F8 z)
{
    U8 g = h >> 28;
    g = selu8(g == 12u, g - g, g);
    g = selu8(g == 13u, g - g + 1u, g);
    g = selu8(g == 14u, g - g + 9u, g);
    g = selu8(g == 15u, g - g + 11u, g);
    U8 group = g >> 2;
    F8 first = sel8(group == 2u, y, x), second = sel8(group == 0u, y, z);
    F8 a = sel8((g & 1u) != 0u, -first, first), b = sel8((g & 2u) != 0u, -second, second);
    return a + b;
}

INL F8 fade8(F8 t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
INL F8 lerp8(F8 a, F8 b, F8 t) { return a + (b - a) * t; }

#define CORNER8(dx, dy, dz)                                                   \
    grad3_dot8(mix8(seed + (U8)(ix + dx) * 0x8da6b343u + (U8)(iy + dy) * 0xd8163841u +   \
                    (U8)(iz + dz) * 0xcb1ab31fu + 0u * 0x165667b1u),          \
               fx - (float)dx, fy - (float)dy, fz - (float)dz)

INL F8 gnoise3_free8(F8 x, F8 y, F8 z, uint32_t seed)
{
    F8 fx, fy, fz;
    I8 ix = cell8(x, &fx), iy = cell8(y, &fy), iz = cell8(z, &fz);
    F8 u = fade8(fx), w = fade8(fy);
    F8 a = lerp8(lerp8(CORNER8(0, 0, 0), CORNER8(1, 0, 0), u),
                 lerp8(CORNER8(0, 1, 0), CORNER8(1, 1, 0), u), w);
    F8 b = lerp8(lerp8(CORNER8(0, 0, 1), CORNER8(1, 0, 1), u),
                 lerp8(CORNER8(0, 1, 1), CORNER8(1, 1, 1), u), w);
    F8 n = NOISE_SCALE3 * lerp8(a, b, fade8(fz));
    const F8 zero = {0};
    n = 0.5f + 0.5f * n;          /* to_unit */
    n = sel8(n > 0.0f, n, zero);
    return sel8(n < 1.0f, n, zero + 1.0f);
}

/* 3-d noise over n lanes (masked by m when m is not NULL), eight at a
 * time: the last eight read the slabs' padding (a varying slab holds a
 * multiple of VM_LANES floats) and store only the lanes below n. */
INL int32_t
noise3_wide(float *o, const float *x, const float *y, const float *z, const int32_t *m, int n,
            uint32_t seed)
{
    for (int i = 0; i < n; i += 8) {
        F8 vx, vy, vz, old = {0};
        memcpy(&vx, x + i, sizeof vx);
        memcpy(&vy, y + i, sizeof vy);
        memcpy(&vz, z + i, sizeof vz);
        F8 v = gnoise3_free8(vx, vy, vz, seed);
        int k = n - i < 8 ? n - i : 8;
        if (m) {
            I8 on = {0};
            memcpy(&on, m + i, (size_t)k * sizeof(int32_t));
            memcpy(&old, o + i, (size_t)k * sizeof(float));
            v = sel8(on, v, old);
        }
        memcpy(o + i, &v, (size_t)k * sizeof(float));
    }
    return 0;
}

__attribute__((target("avx2"))) static int32_t noise3_avx2(float *o, const float *x,
                                                          const float *y, const float *z,
                                                          const int32_t *m, int n, uint32_t seed)
{
    return noise3_wide(o, x, y, z, m, n, seed);
}
#endif

/* The 4-d gradient of hash h: component (h & 3) is zero, the other three
 * are +-1 by bits 2..4. */
static inline float grad4_dot(uint32_t h, const float *d)
{
    int zero = (int)(h >> 30);
    float s = 0.0f;
    for (int k = 0, bit = 27; k < 4; k++) {
        if (k == zero)
            continue;
        s += (h >> bit) & 1 ? -d[k] : d[k];
        bit--;
    }
    return s;
}

static inline float gnoise4(const float *x, const int32_t *p, uint32_t seed)
{
    float f[4];
    int32_t ic[4];
    for (int k = 0; k < 4; k++)
        ic[k] = cell_of(x[k], &f[k]);
    float v[16];
    for (int c = 0; c < 16; c++) {
        float d[4];
        int32_t q[4];
        for (int k = 0; k < 4; k++) {
            int bit = (c >> k) & 1;
            d[k] = f[k] - (float)bit;
            q[k] = wrap(ic[k] + bit, p[k]);
        }
        v[c] = grad4_dot(hash4(seed, q[0], q[1], q[2], q[3]), d);
    }
    for (int k = 0, len = 16; k < 4; k++, len /= 2) {
        float u = fade(f[k]);
        for (int c = 0; c < len / 2; c++)
            v[c] = lerp_(v[2 * c], v[2 * c + 1], u);
    }
    return NOISE_SCALE4 * v[0];
}


/* ---- cellnoise -------------------------------------------------------- */

static inline float cellnoise4(const float *x, int d, uint32_t seed)
{
    int32_t q[4] = {0, 0, 0, 0};
    float f;
    for (int k = 0; k < d; k++)
        q[k] = cell_of(x[k], &f);
    return (float)(hash4(seed, q[0], q[1], q[2], q[3]) >> 8) * (1.0f / 16777216.0f);
}

/* ---- the kernels -------------------------------------------------------- */

/* Lane bodies: coordinates i0..i3, periods (pnoise) i4..i7, after the
 * coordinates; u0 the component's seed. */
static const int32_t no_period[4] = {0, 0, 0, 0};

KERNEL_LANES(noise1, PUT(o0, i, to_unit(gnoise1(i0[i], 0, u0))))
KERNEL_LANES(noise2, PUT(o0, i, to_unit(gnoise2(i0[i], i1[i], 0, 0, u0))))
KERNEL_LANES(noise3, PUT(o0, i, to_unit(gnoise3_free(i0[i], i1[i], i2[i], u0))))
KERNEL_LANES(noise4, float x[4] = {i0[i], i1[i], i2[i], i3[i]};
             PUT(o0, i, to_unit(gnoise4(x, no_period, u0))))
KERNEL_LANES(pnoise1, acc_ |= on_ & fractional(i1[i]);
             PUT(o0, i, to_unit(gnoise1(i0[i], period_of(i1[i]), u0))))
KERNEL_LANES(pnoise2, acc_ |= on_ & (fractional(i2[i]) | fractional(i3[i]));
             PUT(o0, i, to_unit(gnoise2(i0[i], i1[i], period_of(i2[i]), period_of(i3[i]), u0))))
KERNEL_LANES(pnoise3, int32_t p[3] = {period_of(i3[i]), period_of(i4[i]), period_of(i5[i])};
             acc_ |= on_ & (fractional(i3[i]) | fractional(i4[i]) | fractional(i5[i]));
             PUT(o0, i, to_unit(gnoise3(i0[i], i1[i], i2[i], p, u0))))
KERNEL_LANES(pnoise4, float x[4] = {i0[i], i1[i], i2[i], i3[i]};
             int32_t p[4] = {period_of(i4[i]), period_of(i5[i]), period_of(i6[i]), period_of(i7[i])};
             acc_ |= on_ & (fractional(i4[i]) | fractional(i5[i]) | fractional(i6[i]) | fractional(i7[i]));
             PUT(o0, i, to_unit(gnoise4(x, p, u0))))
KERNEL_LANES(cell1, float x[4] = {i0[i], 0, 0, 0}; PUT(o0, i, cellnoise4(x, 1, u0)))
KERNEL_LANES(cell2, float x[4] = {i0[i], i1[i], 0, 0}; PUT(o0, i, cellnoise4(x, 2, u0)))
KERNEL_LANES(cell3, float x[4] = {i0[i], i1[i], i2[i], 0}; PUT(o0, i, cellnoise4(x, 3, u0)))
KERNEL_LANES(cell4, float x[4] = {i0[i], i1[i], i2[i], i3[i]}; PUT(o0, i, cellnoise4(x, 4, u0)))

/* The seed of result component k of a noise family: a float result and
 * the first component of a triple share it, so float(noise(P)) and
 * comp(color noise(P), 0) agree. */
static uint32_t noise_seed(uint32_t family, int k)
{
    return vm_mix32(family * 0x9e3779b9u + (uint32_t)k * 0x632be5abu);
}

/* Runs the lane functions once per result component; a lane function's
 * flag means a period was not an integer. */
static void run_noise(VmCall *c, LaneFn on, LaneFn masked, LaneFn one, uint32_t family)
{
    VmCall part = *c;
    part.res.ncomp = 1;
    int32_t odd = 0;
    for (int k = 0; k < c->res.ncomp; k++) {
        part.res.p = CMP(c->res, k);
        odd |= vm_run_lanes(&part, on, masked, one, 0.0f, noise_seed(family, k));
    }
    if (odd)
        vm_call_warn_once(c, "pnoise: a period is not an integer (RISpec requires integer "
                          "periods); it is rounded");
}

#define NOISE_KERNEL(kname, lanes, family)                                    \
    void kname(VmCall *c) { run_noise(c, lanes##_lanes_on, lanes##_lanes, lanes##_lanes_one, family); }

NOISE_KERNEL(k_noise1, noise1, 1)
NOISE_KERNEL(k_noise2, noise2, 1)

static int32_t noise3w_lanes_on(SLOT_PARAMS)
{
#ifdef NOISE_AVX2
    if (__builtin_cpu_supports("avx2"))
        return noise3_avx2(s_[0], s_[8], s_[9], s_[10], NULL, n, u0);
#endif
    return noise3_lanes_on(SLOT_ARGS);
}

static int32_t noise3w_lanes(SLOT_PARAMS)
{
#ifdef NOISE_AVX2
    if (__builtin_cpu_supports("avx2"))
        return noise3_avx2(s_[0], s_[8], s_[9], s_[10], m_, n, u0);
#endif
    return noise3_lanes(SLOT_ARGS);
}

void k_noise3(VmCall *c) { run_noise(c, noise3w_lanes_on, noise3w_lanes, noise3_lanes_one, 1); }
NOISE_KERNEL(k_noise4, noise4, 1)
NOISE_KERNEL(k_pnoise1, pnoise1, 1)
NOISE_KERNEL(k_pnoise2, pnoise2, 1)
NOISE_KERNEL(k_pnoise3, pnoise3, 1)
NOISE_KERNEL(k_pnoise4, pnoise4, 1)
NOISE_KERNEL(k_cellnoise1, cell1, 2)
NOISE_KERNEL(k_cellnoise2, cell2, 2)
NOISE_KERNEL(k_cellnoise3, cell3, 2)
NOISE_KERNEL(k_cellnoise4, cell4, 2)

float vm_noise_p(float x, float y, float z)
{
    return to_unit(gnoise3_free(x, y, z, noise_seed(1, 0)));
}
