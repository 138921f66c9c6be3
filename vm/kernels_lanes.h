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
 * A lane function takes its slabs as an array of 24 slots (o0..o7, then
 * i0..i15) and passes them on to the body, an always-inlined function that
 * takes every slab as a restrict, 64-byte aligned parameter, which is what
 * lets gcc's vectoriser take the loops at -O2 (the restrict of an inlined
 * parameter survives the inlining). A body loads only the slots it uses,
 * so a caller sets only those, and a call passes five arguments in
 * registers instead of twenty-eight, most of them on the stack.
 * Two per-call constants reach the body: k0 (float) and u0 (uint32), which
 * a kernel written with KERNEL_LANES sets from its string arguments or its
 * signature before it calls vm_run_lanes. */
#ifndef VM_KERNELS_LANES_H
#define VM_KERNELS_LANES_H

#include <float.h>
#include <math.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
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
 * masked-off lanes is pure gain. A kernel of such a body is written with
 * KERNEL_ON, whose masked lane function visits the active lanes only. */
#define PUT_ON(d, i, v) do { if (on_) (d)[i] = (v); } while (0)

/* Bit k set where lane k of m (n <= 64 lanes) is on. */
static inline uint64_t vm_lane_bits(const int32_t *m, int n)
{
    uint64_t bits = 0;
    int i = 0;
#ifdef __SSE2__
    const __m128i zero = _mm_setzero_si128();
    for (; i + 4 <= n; i += 4) {
        __m128i off = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(m + i)), zero);
        bits |= (uint64_t)(~_mm_movemask_ps(_mm_castsi128_ps(off)) & 15) << i;
    }
#endif
    for (; i < n; i++)
        bits |= (uint64_t)(m[i] != 0) << i;
    return bits;
}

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

/* A lane function's parameters: the slots, the mask, the lane count and
 * the two constants; SLOT_ARGS passes them on to another lane function. */
#define SLOT_PARAMS                                                           \
    float *const *restrict s_, const int32_t *restrict m_, int n, float k0, uint32_t u0
#define SLOT_ARGS s_, m_, n, k0, u0

/* The slots as a body's parameters (LANE_PARAMS). */
#define SLOTS_AS_LANES                                                        \
    s_[0], s_[1], s_[2], s_[3], s_[4], s_[5], s_[6], s_[7], s_[8], s_[9], s_[10], s_[11],  \
        s_[12], s_[13], s_[14], s_[15], s_[16], s_[17], s_[18], s_[19], s_[20], s_[21], \
        s_[22], s_[23], m_, n, k0, u0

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

typedef int32_t (*LaneFn)(SLOT_PARAMS);

/* The body may OR lane flags into acc_ (returned to the kernel). The
 * masked body runs every lane and blends (MASKED_DENSE), or, for a body of
 * PUT_ON stores, visits the active lanes alone (MASKED_SPARSE): a branch
 * on a mask of scattered lanes would be mispredicted about once every
 * other lane, which costs more than the libm call it skips. */
#define VM_BODY static inline __attribute__((always_inline)) int32_t
#define MASKED_DENSE(name, ...)                                               \
    VM_BODY name##_body(LANE_PARAMS)                                          \
    {                                                                         \
        LANE_SLABS(VM_ALIGNED);                                               \
        const int32_t *m = VM_ALIGNED(m_);                                    \
        int32_t acc_ = 0;                                                     \
        VM_FOR(i, n, const int32_t on_ = m[i]; __VA_ARGS__);                  \
        return acc_;                                                          \
    }
#define MASKED_SPARSE(name, ...)                                              \
    VM_BODY name##_body(LANE_PARAMS)                                          \
    {                                                                         \
        LANE_SLABS(AS_IS);                                                    \
        int32_t acc_ = 0;                                                     \
        for (int b_ = 0; b_ < n; b_ += 64) {                                  \
            uint64_t bits_ = vm_lane_bits(m_ + b_, n - b_ < 64 ? n - b_ : 64); \
            while (bits_) {                                                   \
                const int i = b_ + __builtin_ctzll(bits_);                    \
                const int32_t on_ = -1;                                       \
                bits_ &= bits_ - 1;                                           \
                __VA_ARGS__;                                                  \
            }                                                                 \
        }                                                                     \
        return acc_;                                                          \
    }
#define LANES_REST(name, ...)                                                 \
    VM_BODY name##_body_on(LANE_PARAMS)                                       \
    {                                                                         \
        LANE_SLABS(VM_ALIGNED);                                               \
        int32_t acc_ = 0;                                                     \
        VM_FOR(i, n, const int32_t on_ = -1; __VA_ARGS__);                    \
        return acc_;                                                          \
    }                                                                         \
    VM_BODY name##_body_one(LANE_PARAMS)                                      \
    {                                                                         \
        LANE_SLABS(AS_IS);                                                    \
        int32_t acc_ = 0;                                                     \
        for (int i = 0; i < n; i++) {                                         \
            const int32_t on_ = -1;                                           \
            __VA_ARGS__;                                                      \
        }                                                                     \
        return acc_;                                                          \
    }                                                                         \
    static int32_t name##_lanes(SLOT_PARAMS) { return name##_body(SLOTS_AS_LANES); }        \
    static int32_t name##_lanes_on(SLOT_PARAMS) { return name##_body_on(SLOTS_AS_LANES); }  \
    static int32_t name##_lanes_one(SLOT_PARAMS) { return name##_body_one(SLOTS_AS_LANES); }
#define KERNEL_LANES(name, ...) MASKED_DENSE(name, __VA_ARGS__) LANES_REST(name, __VA_ARGS__)

/* Runs the lane functions of name with the constants k0, u0. */
#define RUN_LANES(c, name, k0, u0)                                            \
    vm_run_lanes((c), name##_lanes_on, name##_lanes, name##_lanes_one, (k0), (u0))

#define KERNEL(name, ...)                                                     \
    KERNEL_LANES(name, __VA_ARGS__)                                           \
    const VmLanes name##_lanes_set = {name##_lanes_on, name##_lanes, name##_lanes_one}; \
    void name(VmCall *c) { RUN_LANES(c, name, 0.0f, 0); }

/* KERNEL for a body of PUT_ON stores (MASKED_SPARSE). */
#define KERNEL_ON(name, ...)                                                  \
    MASKED_SPARSE(name, __VA_ARGS__) LANES_REST(name, __VA_ARGS__)            \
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
    float inv = vm_blend(0.0f, 1.0f / sqrtf(l2), vm_lane(l2 > 0.0f));
    *x = a * inv, *y = b * inv, *z = c * inv;
}

#endif
