/* tribvh.h: an eight-wide BVH over triangles, traversed with SIMD.
 *
 * tribvh_build collapses a binary BVH (bvh.h) into nodes of up to eight
 * children, whose eight boxes one vector operation tests against a ray, and
 * turns every subtree of at most eight triangles into one leaf whose
 * triangles one vector operation tests, with the watertight test of Woop,
 * Benthin and Wald (JCGT 2013) done in the same arithmetic, operation for
 * operation, as the scalar tribvh_tri_hit: a hit's distance is the same float
 * on every path. The triangles keep the binary BVH's leaf order (a
 * triangle's index is its place in that order).
 *
 * Traversal comes in three builds of one source: AVX-512 (VL, its compares
 * into mask registers and compressing stores), AVX2, and portable C for any
 * other processor, chosen once at run time from what the processor offers;
 * the environment variable SL_BVH_ISA ("generic", "avx2", "avx512") or
 * tribvh_set_isa caps the choice, so every path can be tested on one
 * machine. All paths give the same answers: the closest hit is the least
 * (distance, triangle index) of the triangles the ray meets, whatever order
 * the nodes are visited in. */
#ifndef RENDER_TRIBVH_H
#define RENDER_TRIBVH_H

#include <stdint.h>
#include "bvh.h"

typedef enum { TRIBVH_GENERIC, TRIBVH_AVX2, TRIBVH_AVX512 } TriBvhIsa;

typedef struct TriBvhNode TriBvhNode;
typedef struct TriBvhLeaf TriBvhLeaf;

typedef struct TriBvhFns TriBvhFns;

typedef struct {
    TriBvhNode *nodes;       /* 64-byte aligned, in huge pages (sl_malloc_huge) */
    TriBvhLeaf *leaves;      /* likewise */
    uint32_t root;           /* a node, or a leaf (TRIBVH_LEAF set); none when ntris is 0 */
    int nnodes, nleaves, ntris;
    const TriBvhFns *fns;    /* the traversal build in use */
    TriBvhIsa isa;           /* and its instruction set */
} TriBvh;

/* A ray segment (tmin, tmax], t in units of dir. own: a primitive whose
 * triangles the ray passes through nearer than own_tmin (UINT32_MAX:
 * none). seen: per primitive, the kinds of ray that see it; the ray passes
 * the triangles of those without its want bit (NULL: it sees every one). */
typedef struct {
    float org[3], dir[3];
    float tmin, tmax;
    uint32_t own;
    float own_tmin;
    const uint8_t *seen;
    uint8_t want;
} TriRay;

/* Builds over bvh's leaf order: tri[i] and prim[i] are the corners and the
 * primitive of the triangle at place i of bvh->prims. Returns 0, or -1 when
 * bvh has leaves of more than 64 triangles. */
int tribvh_build(TriBvh *tb, const Bvh *bvh, const float (*tri)[3][3], const uint32_t *prim);
void tribvh_free(TriBvh *tb);

/* Closest hit: returns non-zero when the ray meets a triangle in
 * (tmin, tmax] (one of its own primitive's only from own_tmin on); then
 * ray->tmax is the distance and *hit the triangle. Any hit: the same for
 * whichever such triangle it finds first. A ray with a non-finite origin
 * or direction, or tmin > tmax or NaN, misses. */
int tribvh_closest(const TriBvh *tb, TriRay *ray, uint32_t *hit);
int tribvh_any(const TriBvh *tb, TriRay *ray, uint32_t *hit);

/* How the AVX-512 path traces the any-hit rays of one batch of calls:
 * TRIBVH_PLAN_PROBE (0) lets the first rays decide and keeps the choice
 * for the calls after; the others force a way (for tests). */
typedef enum { TRIBVH_PLAN_PROBE, TRIBVH_PLAN_STREAMS, TRIBVH_PLAN_PACKETS } TriBvhPlan;

/* A batch of any-hit rays as arrays: ray i from (org[0][i], org[1][i],
 * org[2][i]) along dir over (tmin[i], tmax[i]] (tmin and tmax NULL: over
 * (0, inf)), with own[i] and own_tmin[i] as a TriRay's (both NULL: no ray
 * has its own primitive), and seen and want, as a TriRay's, the same for
 * every ray. */
typedef struct {
    const float *org[3], *dir[3];
    const float *tmin, *tmax;
    const uint32_t *own;
    const float *own_tmin;
    const uint8_t *seen;
    uint8_t want;
} TriRays;

/* tribvh_any for each of rays 0 .. n of r: out[i] non-zero when ray i
 * hits, t[i] and hit[i] then the distance and triangle of that hit (for a
 * miss t[i] is its tmax and hit[i] UINT32_MAX). The AVX-512 path sorts
 * each 1024 rays by direction octant, keeping their order within one, and
 * traces the rays of each octant as streams of up to 64 rays that walk the
 * tree together (a node's boxes tested against each ray that reaches it)
 * or as packets of sixteen (each node's boxes and each leaf's triangles
 * against all the rays still looking, a ray alone once few are left),
 * whichever *plan says; the others one by one. Rays that start together,
 * given together, trace fastest. plan may be NULL (each call probes for
 * itself); rays of one batch given in several calls share one plan, zeroed
 * before the first. */
void tribvh_any_rays(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit, unsigned char *out,
                     TriBvhPlan *plan);

/* tribvh_closest for each of rays[0 .. n), the same answers (the least
 * distance and triangle index) as one by one: the AVX-512 path traces them
 * sixteen at a time as packets, the others one by one. */
void tribvh_closest_batch(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out);

/* The watertight test of one triangle, the reference every path matches:
 * its distance in (tmin, tmax], or a negative value. */
float tribvh_tri_hit(const float v[3][3], const TriRay *ray);

/* The best path this processor runs, capped by SL_BVH_ISA; tribvh_set_isa
 * caps it further for the trees built after it (returns the path they
 * get). */
TriBvhIsa tribvh_isa(void);
TriBvhIsa tribvh_set_isa(TriBvhIsa cap);
const char *tribvh_isa_name(TriBvhIsa isa);

#define TRIBVH_LEAF 0x80000000u

#endif
