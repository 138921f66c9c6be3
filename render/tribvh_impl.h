/* tribvh_impl.h: the layout of tribvh.h's nodes and leaves and what the
 * three traversal builds (tribvh_generic.c, tribvh_avx2.c, tribvh_avx512.c,
 * each instantiating tribvh_body.h) share: the per-ray set-up and the
 * scalar watertight test.
 *
 * A node holds eight child boxes as structure of arrays, b[side][axis][lane]
 * (side 0 the low corner), so one vector load reads one plane of all eight;
 * an empty slot has the box (+inf, -inf), which no ray enters. A child is a
 * node index, or TRIBVH_LEAF | leaf << 3 | (count - 1). A leaf holds up to
 * eight triangles as v[corner][axis][lane], their indices in the binary
 * BVH's leaf order and their primitives. */
#ifndef RENDER_TRIBVH_IMPL_H
#define RENDER_TRIBVH_IMPL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include "tribvh.h"

enum { TRIBVH_WIDTH = 8, TRIBVH_STACK = 1024 };

struct TriBvhNode {
    float b[2][3][TRIBVH_WIDTH];
    uint32_t child[TRIBVH_WIDTH];
};

struct TriBvhLeaf {
    float v[3][3][TRIBVH_WIDTH];
    uint32_t idx[TRIBVH_WIDTH];
    uint32_t prim[TRIBVH_WIDTH];
};

struct TriBvhFns {
    int (*closest)(const TriBvh *tb, TriRay *ray, uint32_t *hit);
    int (*any)(const TriBvh *tb, TriRay *ray, uint32_t *hit);
    void (*any_rays)(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit, unsigned char *out,
                     TriBvhPlan *plan);
    void (*closest_batch)(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out);
};

/* Box slabs are widened by this factor so that rounding in the slab test
 * never culls a triangle the leaf test would hit (pbrt's 1 + 2 gamma(3)). */
#define TRIBVH_SLAB_GROW 1.0000004f

/* Entry distances are narrowed by this factor (they are never negative),
 * so that a box whose triangle lies at exactly the nearest distance found
 * so far is still entered despite the rounding of the slab test and of the
 * triangle's distance: a tie in distance is settled by triangle index, not
 * by the order of the boxes. */
#define TRIBVH_ENTRY_SHRINK 0.999998f

/* What a ray needs, computed once: the box test's inverse direction and
 * the side of each axis's near plane, and the watertight test's axes
 * (the ray runs along kz; kx, ky keep the winding) and shear. */
typedef struct {
    float org[3], inv[3];
    int near[3];             /* 1 where the direction is negative: the high plane is met first */
    int near_off[3], far_off[3];  /* byte offsets in a node of each axis's near and far planes */
    unsigned flat;           /* bit a: no direction along axis a (|d| < 1e-30) */
    int kx, ky, kz;
    float sx, sy, sz;
    float tmin;              /* max(ray tmin, 0) for boxes */
} TriRayPre;

/* Ray i of r as a TriRay. */
static inline void tribvh_rays_get(const TriRays *r, int i, TriRay *ray)
{
    for (int a = 0; a < 3; a++) {
        ray->org[a] = r->org[a][i];
        ray->dir[a] = r->dir[a][i];
    }
    ray->tmin = r->tmin ? r->tmin[i] : 0;
    ray->tmax = r->tmax ? r->tmax[i] : INFINITY;
    ray->own = r->own ? r->own[i] : UINT32_MAX;
    ray->own_tmin = r->own_tmin ? r->own_tmin[i] : 0;
    ray->seen = r->seen;
    ray->want = r->want;
}

/* The answers of rays 0 .. n before any is traced: every one a miss. */
static inline void tribvh_rays_clear(const TriRays *r, int n, float *t, uint32_t *hit, unsigned char *out)
{
    for (int i = 0; i < n; i++) {
        t[i] = r->tmax ? r->tmax[i] : INFINITY;
        hit[i] = UINT32_MAX;
        out[i] = 0;
    }
}

/* 0 when the ray can meet nothing (non-finite origin or direction, tmin
 * above tmax or NaN). */
__attribute__((always_inline))
static inline int tribvh_setup(const TriRay *ray, TriRayPre *r)
{
    if (!(ray->tmin <= ray->tmax))
        return 0;
    r->flat = 0;
    for (int a = 0; a < 3; a++) {
        float d = ray->dir[a];
        if (!isfinite(d) || !isfinite(ray->org[a]))
            return 0;
        if (d > -1e-30f && d < 1e-30f) {
            d = d < 0 ? -1e-30f : 1e-30f;
            r->flat |= 1u << a;
        }
        r->org[a] = ray->org[a];
        r->inv[a] = 1.0f / d;
        r->near[a] = r->inv[a] < 0;
        r->near_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * r->near[a] + a));
        r->far_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * (1 - r->near[a]) + a));
    }
    const float *d = ray->dir;
    float ax = fabsf(d[0]), ay = fabsf(d[1]), az = fabsf(d[2]);
    r->kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r->kx = r->kz == 2 ? 0 : r->kz + 1;
    r->ky = r->kx == 2 ? 0 : r->kx + 1;
    if (d[r->kz] < 0) {
        int t = r->kx;
        r->kx = r->ky;
        r->ky = t;
    }
    /* 1 / d[kz] is inv[kz] unless the direction was clamped (then it is
     * all but zero, and the triangle test keeps its own reciprocal) */
    r->sz = fabsf(d[r->kz]) >= 1e-30f ? r->inv[r->kz] : 1.0f / d[r->kz];
    r->sx = d[r->kx] * r->sz;
    r->sy = d[r->ky] * r->sz;
    r->tmin = ray->tmin > 0 ? ray->tmin : 0;
    return 1;
}

/* The watertight test of triangle (a, b, c), corners given by axis:
 * p[corner][axis]. The vector builds do the same operations lane by lane
 * and call this for a lane whose edge function is exactly zero (the
 * double-precision case). */
static inline float tribvh_tri_scalar(const float pa[3], const float pb[3], const float pc[3],
                                      const TriRayPre *r, float tmin, float tmax)
{
    const int kx = r->kx, ky = r->ky, kz = r->kz;
    const float *o = r->org;
    float az = pa[kz] - o[kz], bz = pb[kz] - o[kz], cz = pc[kz] - o[kz];
    float ax = pa[kx] - o[kx] - r->sx * az, ay = pa[ky] - o[ky] - r->sy * az;
    float bx = pb[kx] - o[kx] - r->sx * bz, by = pb[ky] - o[ky] - r->sy * bz;
    float cx = pc[kx] - o[kx] - r->sx * cz, cy = pc[ky] - o[ky] - r->sy * cz;
    float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if (u == 0 || v == 0 || w == 0) {
        u = (float)((double)cx * by - (double)cy * bx);
        v = (float)((double)ax * cy - (double)ay * cx);
        w = (float)((double)bx * ay - (double)by * ax);
    }
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0))
        return -1.0f;
    float det = u + v + w;
    if (det == 0)
        return -1.0f;
    float t = (u * az + v * bz + w * cz) * r->sz / det;
    return t > tmin && t <= tmax ? t : -1.0f;
}

/* Lane l of a leaf through the scalar test. */
static inline float tribvh_lane_scalar(const TriBvhLeaf *lf, int l, const TriRayPre *r,
                                       float tmin, float tmax)
{
    float p[3][3];
    for (int c = 0; c < 3; c++)
        for (int a = 0; a < 3; a++)
            p[c][a] = lf->v[c][a][l];
    return tribvh_tri_scalar(p[0], p[1], p[2], r, tmin, tmax);
}

int tribvh_closest_generic(const TriBvh *tb, TriRay *ray, uint32_t *hit);
int tribvh_any_generic(const TriBvh *tb, TriRay *ray, uint32_t *hit);
void tribvh_any_rays_generic(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                        unsigned char *out, TriBvhPlan *plan);
void tribvh_closest_batch_generic(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out);
int tribvh_closest_avx2(const TriBvh *tb, TriRay *ray, uint32_t *hit);
int tribvh_any_avx2(const TriBvh *tb, TriRay *ray, uint32_t *hit);
void tribvh_any_rays_avx2(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                        unsigned char *out, TriBvhPlan *plan);
void tribvh_closest_batch_avx2(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out);
int tribvh_closest_avx512(const TriBvh *tb, TriRay *ray, uint32_t *hit);
int tribvh_any_avx512(const TriBvh *tb, TriRay *ray, uint32_t *hit);
void tribvh_any_rays_avx512(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                        unsigned char *out, TriBvhPlan *plan);
void tribvh_closest_batch_avx512(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out);

#endif
