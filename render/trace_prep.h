/* trace_prep.h: what the ray service's any-hit set-up (trace.c) shares
 * with its sixteen-lane build (trace_avx512.c). Private to those two. */
#ifndef RENDER_TRACE_PREP_H
#define RENDER_TRACE_PREP_H

#include <stdint.h>
#include "trace.h"

/* A ray leaving its own curved primitive passes its chords (the triangles
 * lie up to the chord error tol from the surface its point is on) within
 * tol / cos of its start, cos the cosine to the normal, kept above this. */
#define TRACE_OWN_MIN_COS 0.05f

/* What start_origin works out from a point alone, kept while a batch's
 * rays come point after point: whether the point starts its rays (ok), its
 * position, unit normal un, the origin and its step from P for a ray
 * leaving by either side (org[0], step[0]: along +un; [1]: along -un),
 * twice its primitive's chord error (own: UINT32_MAX when none) and the
 * dot product of its side normal with un (has_side: there is one). */
typedef struct {
    int point;               /* the point held; INT_MIN: none yet */
    int ok;
    float P[3], un[3], side[3], sn;
    float org[2][3], step[2][3];
    uint32_t own;
    float own_tol2;
    int has_side;
} StartPoint;

/* Where a run's rays start: all from point sp, or (sp NULL) lane j from
 * point first + j of st; with the scene's chord errors (prim_tol, nprims)
 * and the largest coordinate of its camera-to-world translation (tw, as
 * coord_eps takes it). */
typedef struct {
    const StartPoint *sp;
    const TraceStart *st;
    int first;
    const float *prim_tol;
    int nprims;
    float tw;
} PrepStart;

/* The any-hit set-up of lanes 0 .. n of a run of a batch (o, d and mask
 * the run's own), rays leaving where ps says (NULL: from nowhere), in the
 * operations of trace.c's unit_dir, start_point and any_prep, sixteen
 * lanes at a time, for a scene without a transform: each lane's traced
 * origin and direction, own primitive and its distance, and lead, into
 * slot j of the out arrays. good[j] is 1 for a lane set up, 0 for one
 * left to the caller: off in mask, with a direction (or its point's
 * normal) unit_dir rescales or rejects, or a non-finite origin. Returns
 * how many are left. x86-64 processors with AVX-512 only. */
int trace_prep_avx512(const float *const o[3], const float *const d[3], const unsigned char *mask, int n,
                      float bias, const PrepStart *ps, float *const org[3], float *const dir[3],
                      uint32_t *own, float *own_tmin, float *lead, unsigned char *good);

#endif
