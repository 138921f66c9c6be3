/* cone.h: directions in a cone about an axis, for the kernels that sample
 * with rays (environment("reflection"), occlusion). Samples are seeded like
 * random(): from the grid's seed, the call site, the point and the sample
 * index, never from threads or time; independent or, where the grid asks
 * for it, low-discrepancy (vm/sampling.h). */
#ifndef VM_CONE_H
#define VM_CONE_H

#include <math.h>
#include "kernels_lanes.h"
#include "sampling.h"

#define VM_PI_F 3.14159265358979f

/* A unit vector t orthogonal to unit n, and b = n x t. */
static inline void vm_cone_basis(float nx, float ny, float nz, float t[3], float b[3])
{
    if (fabsf(nx) > 0.5f)
        t[0] = -ny, t[1] = nx, t[2] = 0;
    else
        t[0] = 0, t[1] = -nz, t[2] = ny;
    float l = sqrtf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    for (int k = 0; k < 3; k++)
        t[k] /= l;
    b[0] = ny * t[2] - nz * t[1];
    b[1] = nz * t[0] - nx * t[2];
    b[2] = nx * t[1] - ny * t[0];
}

/* The seed of a call site's execution `count` at lane i (mix it with the
 * point index *local and the sample): the lane's point seed (vm.h), so a
 * point packed in a block of a larger grid draws what it draws alone. */
static inline uint32_t vm_cone_site(const VmCall *c, uint32_t count, int i, int *local)
{
    uint32_t seed = vm_lane_seed(c->grid, i, local);
    return vm_mix32(seed ^ vm_mix32(c->stream * 0x85ebca6bu ^ count));
}

/* Two uniform numbers in [0, 1) for point i and sample s, the first
 * stratified over the n samples. */
static inline void vm_cone_uv(uint32_t site, int i, int s, int n, float *u1, float *u2)
{
    uint32_t h = vm_mix32(site ^ vm_mix32((uint32_t)i * 0x9e3779b9u + (uint32_t)s * 0x632be5abu));
    uint32_t h2 = vm_mix32(h + 0x7f4a7c15u);
    *u1 = ((float)s + (float)(h >> 8) * (1.0f / 16777216.0f)) / (float)n;
    *u2 = (float)(h2 >> 8) * (1.0f / 16777216.0f);
}

/* The two numbers from the scrambled low-discrepancy sequence of point i
 * (vm/sampling.h), for s below 65536. */
static inline void vm_cone_uv_lds(uint32_t site, int i, int s, float *u1, float *u2)
{
    uint32_t run = vm_mix32(site ^ vm_mix32((uint32_t)i * 0x9e3779b9u + 0x2545f491u));
    *u1 = vm_lds(0, (uint32_t)s, run >> 16, vm_mix32(run ^ 0x165667b1u));
    *u2 = vm_lds(1, (uint32_t)s, run >> 16, vm_mix32(run ^ 0x27d4eb2fu));
}

/* The same two numbers for a call: from the scrambled low-discrepancy
 * sequence of point i (vm/sampling.h) where the grid asks for it, else
 * vm_cone_uv's. */
static inline void vm_cone_uv_call(const VmCall *c, uint32_t site, int i, int s, int n, float *u1,
                                   float *u2)
{
    if (c->grid->sampling != VM_SAMPLING_LDS || s < 0 || s >= 0x10000) {
        vm_cone_uv(site, i, s, n, u1, u2);
        return;
    }
    vm_cone_uv_lds(site, i, s, u1, u2);
}

/* The direction with cos(theta) = ct from unit axis a, at azimuth 2 pi u2. */
static inline void vm_cone_dir(const float a[3], float ct, float u2, float d[3])
{
    float st = sqrtf(fmax_(0.0f, 1.0f - ct * ct)), t[3], b[3];
    vm_cone_basis(a[0], a[1], a[2], t, b);
    float phi = 2.0f * VM_PI_F * u2, cp = cosf(phi) * st, sp = sinf(phi) * st;
    for (int k = 0; k < 3; k++)
        d[k] = a[k] * ct + t[k] * cp + b[k] * sp;
}

#endif
