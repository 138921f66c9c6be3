/* kernels_lanes.h: the lane machinery the kernel files (kernels.c and
 * kernels_*.c) share, and the declaration of every kernel, expanded from
 * stdlib/builtins.def. Nothing outside the kernel files includes it.
 *
 * A kernel's lane loop is written once, with KERNEL, as a body over flat
 * component slabs: o0..o7 are the components of the result and then of the
 * output arguments, i0..i15 those of the input arguments in order (x y z
 * for a triple; strings take no slot, a kernel reads them from c->args).
 * KERNEL generates three lane functions from the body: an unmasked one for
 * a call with all lanes on, a masked twin whose stores (PUT) blend under
 * the lane mask, and a plain one for a uniform call (one lane, unaligned).
 * The lane functions take every slab as a restrict, 64-byte aligned
 * parameter, which is what lets gcc's vectoriser take the loops at -O2.
 * Two per-call constants reach the body: k0 (float) and u0 (uint32), which
 * a kernel written with KERNEL_LANES sets from its string arguments or its
 * signature before it calls vm_run_lanes. */
#ifndef VM_KERNELS_LANES_H
#define VM_KERNELS_LANES_H

#include <float.h>
#include <math.h>
#include "../stdlib/builtins.h"
#include "kernels.h"

/* A KERNEL kernel defines kernel_lanes_set too; for the others the weak
 * reference stays NULL, which is how vm_kernel_lanes tells them apart. */
#define B(name, sig, kernel, ...)                                             \
    void kernel(VmCall *c);                                                   \
    extern const VmLanes kernel##_lanes_set __attribute__((weak));
#include "../stdlib/builtins.def"
#undef B

/* Component k of slab a. */
#define CMP(a, k) ((a).p + (size_t)(k) * (size_t)(a).cs)

#define PUT(d, i, v) ((d)[i] = vm_blend((d)[i], (v), on_))
/* A store that evaluates v only in active lanes: for libm calls (powf,
 * cosf, ...), which the vectoriser cannot take anyway, so skipping the
 * masked-off lanes is pure gain. */
#define PUT_ON(d, i, v) do { if (on_) (d)[i] = (v); } while (0)

/* A 32-bit avalanche mixer (two multiply-xorshift rounds): random() and
 * the noise family hash with it. */
static inline uint32_t vm_mix32(uint32_t h)
{
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

static inline float fmin_(float a, float b) { return a < b ? a : b; }
static inline float fmax_(float a, float b) { return a > b ? a : b; }

#define LANE_PARAMS                                                           \
    float *restrict o0_, float *restrict o1_, float *restrict o2_,            \
        float *restrict o3_, float *restrict o4_, float *restrict o5_,        \
        float *restrict o6_, float *restrict o7_,                             \
        const float *restrict i0_, const float *restrict i1_,                 \
        const float *restrict i2_, const float *restrict i3_,                 \
        const float *restrict i4_, const float *restrict i5_,                 \
        const float *restrict i6_, const float *restrict i7_,                 \
        const float *restrict i8_, const float *restrict i9_,                 \
        const float *restrict i10_, const float *restrict i11_,               \
        const float *restrict i12_, const float *restrict i13_,               \
        const float *restrict i14_, const float *restrict i15_,               \
        const int32_t *restrict m_, int n, float k0, uint32_t u0

/* The parameters of LANE_PARAMS passed on to another lane function. */
#define LANE_ARGS                                                             \
    o0_, o1_, o2_, o3_, o4_, o5_, o6_, o7_, i0_, i1_, i2_, i3_, i4_, i5_, i6_, i7_, i8_, i9_, \
        i10_, i11_, i12_, i13_, i14_, i15_, m_, n, k0, u0

#define LANE_SLABS(AL)                                                        \
    float *o0 = AL(o0_), *o1 = AL(o1_), *o2 = AL(o2_), *o3 = AL(o3_);         \
    float *o4 = AL(o4_), *o5 = AL(o5_), *o6 = AL(o6_), *o7 = AL(o7_);         \
    const float *i0 = AL(i0_), *i1 = AL(i1_), *i2 = AL(i2_), *i3 = AL(i3_);   \
    const float *i4 = AL(i4_), *i5 = AL(i5_), *i6 = AL(i6_), *i7 = AL(i7_);   \
    const float *i8 = AL(i8_), *i9 = AL(i9_), *i10 = AL(i10_);                \
    const float *i11 = AL(i11_), *i12 = AL(i12_), *i13 = AL(i13_);            \
    const float *i14 = AL(i14_), *i15 = AL(i15_);                             \
    (void)o0; (void)o1; (void)o2; (void)o3; (void)o4; (void)o5; (void)o6;     \
    (void)o7; (void)i0; (void)i1; (void)i2; (void)i3; (void)i4; (void)i5;     \
    (void)i6; (void)i7; (void)i8; (void)i9; (void)i10; (void)i11; (void)i12;  \
    (void)i13; (void)i14; (void)i15; (void)k0; (void)u0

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

/* Runs the lane functions of name with the constants k0, u0. */
#define RUN_LANES(c, name, k0, u0)                                            \
    vm_run_lanes((c), name##_lanes_on, name##_lanes, name##_lanes_one, (k0), (u0))

#define KERNEL(name, ...)                                                     \
    KERNEL_LANES(name, __VA_ARGS__)                                           \
    const VmLanes name##_lanes_set = {name##_lanes_on, name##_lanes, name##_lanes_one}; \
    void name(VmCall *c) { RUN_LANES(c, name, 0.0f, 0); }

/* Splits the call's slabs into output and input components and runs the
 * right lane function; returns the body's OR of flags. Slots beyond the
 * call's components are NULL. */
int32_t vm_run_lanes(VmCall *c, LaneFn on, LaneFn masked, LaneFn one, float k0, uint32_t u0);

/* The lane loop of kernels written by hand, masked and unmasked. */
#define KLOOP(c, i, ...)                                                      \
    do {                                                                      \
        const int32_t *m_ = (c)->mask;                                        \
        if ((c)->all_on) {                                                    \
            VM_FOR(i, (c)->n, const int32_t on_ = -1; __VA_ARGS__);           \
        } else {                                                              \
            VM_FOR(i, (c)->n, const int32_t on_ = m_[i]; __VA_ARGS__);        \
        }                                                                     \
    } while (0)

/* The matrix taking points from space `from` to space `to` (row vectors,
 * p' = p M): "current" and "camera" need no host, a run's own "shader" and
 * "object" (a light on a surface's grid) come from its grid, the rest from
 * services->space. Returns 0, or -1 when a name is unknown (kernels_space.c). */
int vm_space_matrix(VmCall *c, const char *from, const char *to, float m[4][4]);

/* shadow("raytrace", P) in a light shader: 1 where a surface blocks the
 * way from P to the light (kernels_gi.c). */
void vm_shadow_traced(VmCall *c, int first);

/* services->rayhittest with res->trans set: a host that leaves the
 * transmittance of a lane unwritten gets it from the hit, 0 for a hit
 * nearer than the lane's tmax (any hit without one), else 1
 * (kernels_gi.c). */
void vm_hit_test(VmCall *c, const VmRayBatch *rays, VmRayHits *res);

/* Robust scalar math every family uses. */
static inline float safe_sqrt(float x) { return sqrtf(vm_blend(0.0f, x, vm_lane(x > 0.0f))); }
static inline float safe_cos(float x) { return isfinite(x) ? cosf(x) : 0.0f; }
static inline float safe_sin(float x) { return isfinite(x) ? sinf(x) : 0.0f; }
static inline float clamp01(float x) { return fmin_(fmax_(x, 0.0f), 1.0f); }
/* Lengths and unit vectors of float triples with no overflow or underflow
 * of the squared length: outside [1e-30, 1e30] the triple is scaled by a
 * power of two first (2^100 or 2^-100, exact), so 1e-40 and 1e30 vectors
 * normalise like 1; lanes inside that range (nearly all) pay a compare and
 * a blend. A length beyond FLT_MAX is FLT_MAX; the unit of 0 is 0. */
static inline float scale3(float x, float y, float z)
{
    float l2 = x * x + y * y + z * z;
    return vm_blend(vm_blend(1.0f, 0x1p-100f, vm_lane(l2 > 1e30f)), 0x1p100f, vm_lane(l2 < 1e-30f));
}
static inline float length3(float x, float y, float z)
{
    float s = scale3(x, y, z);
    x *= s, y *= s, z *= s;
    return fmin_(sqrtf(x * x + y * y + z * z) / s, FLT_MAX);
}
/* (x, y, z) becomes its unit vector */
static inline void unit3(float *x, float *y, float *z)
{
    float s = scale3(*x, *y, *z);
    float a = *x * s, b = *y * s, c = *z * s;
    float l2 = a * a + b * b + c * c;
    int32_t ok = vm_lane(l2 > 0.0f);
    float inv = vm_blend(0.0f, 1.0f / sqrtf(vm_blend(1.0f, l2, ok)), ok);
    *x = a * inv, *y = b * inv, *z = c * inv;
}

#endif
