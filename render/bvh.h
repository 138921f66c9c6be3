/* bvh.h: a bounding volume hierarchy over anonymous primitives.
 *
 * The builder sees only one box and one centre per primitive, never the
 * primitives themselves: it reorders primitive indices (Bvh.prims) so that
 * every leaf covers a contiguous range of them, and the caller tests its own
 * primitives through a leaf callback during traversal. Nodes are flattened
 * into one array, 32 bytes each; the two children of an interior node sit
 * side by side in one 64-byte cache line. Splits are chosen by the surface area heuristic over binned
 * centroids on all three axes. Traversal keeps an explicit stack and visits
 * the child on the near side of the split first, chosen by the sign of the
 * ray direction on the split axis. */
#ifndef RENDER_BVH_H
#define RENDER_BVH_H

#include <stdint.h>

typedef struct {
    float lo[3], hi[3];
} BvhBox;

typedef struct {
    float b[2][3];      /* b[0] low corner, b[1] high corner */
    uint32_t index;     /* leaf: first entry of Bvh.prims; interior: left child (right = index + 1) */
    uint16_t count;     /* primitives in a leaf; 0 marks an interior node */
    uint16_t axis;      /* interior: split axis 0, 1 or 2 */
} BvhNode;

typedef struct {
    BvhNode *nodes;     /* nodes[0] is the root, nodes[1] unused; 64-byte aligned */
    uint32_t *prims;    /* primitive indices in leaf order */
    int nnodes, nprims;
    int depth;          /* deepest leaf, root = 1 */
    void *node_mem;     /* the allocation behind nodes */
} Bvh;

typedef struct {
    int bins;           /* SAH bins per axis, 2..64 (0: 16) */
    int max_leaf;       /* largest leaf, 1..255 (0: 4) */
} BvhOptions;

/* Builds over n primitives; box[i] and centre[i] describe primitive i. opt
 * may be NULL. Non-finite boxes or centres do not break the build (such a
 * primitive is placed somewhere and may never be reached). Returns 0, or -1
 * when n is negative or too large for 32-bit indices. */
int bvh_build(Bvh *bvh, const BvhBox *box, const float (*centre)[3], int n,
              const BvhOptions *opt);
void bvh_free(Bvh *bvh);

/* A ray segment (tmin, tmax]; dir need not be unit length, t is measured
 * in units of dir. The leaf callback shrinks tmax when it finds a closer
 * hit. */
typedef struct {
    float org[3], dir[3];
    float tmin, tmax;
} BvhRay;

/* Tests primitives Bvh.prims[first .. first+count) against the ray (those
 * indices, or the caller's own copy of its primitives stored in leaf order);
 * on a hit inside (tmin, tmax] sets ray->tmax to the hit distance and
 * returns non-zero. */
typedef int (*BvhLeafFn)(void *ctx, BvhRay *ray, uint32_t first, uint32_t count);

/* Closest hit: visits every leaf the ray may reach before its nearest hit;
 * returns non-zero if any leaf reported a hit (ray->tmax is then the
 * nearest). Any hit: stops at the first leaf that reports one. tmax may be
 * +inf; a ray with a non-finite origin or direction, or a NaN tmin or tmax,
 * misses. Zero direction components are fine. */
int bvh_closest(const Bvh *bvh, BvhRay *ray, BvhLeafFn leaf, void *ctx);
int bvh_any(const Bvh *bvh, BvhRay *ray, BvhLeafFn leaf, void *ctx);

#endif
