/* trace.h: the ray services the renderer offers shaders.
 *
 * trace_build tessellates every primitive some rays see into camera-space
 * triangles (render/tess.c) and builds a BVH over them (render/bvh.h). A
 * batch's rays see the primitives visible to their kind
 * (VmRayBatch.transmission: Attributes.transmission, else visible_trace). It is called only when some shader in the scene needs ray
 * services (Scene.needs_services & SL_NEED_TRACE). Queries take rays in
 * camera ("current") space, as shaders see them, and convert at this
 * boundary. The TraceScene is read-only after building: threads share it. */
#ifndef RENDER_TRACE_H
#define RENDER_TRACE_H

#include <stddef.h>
#include <stdint.h>
#include "scene.h"

typedef struct TraceScene TraceScene;

TraceScene *trace_build(const Scene *scene, char *err, size_t errlen);
void trace_free(TraceScene *ts);
size_t trace_triangle_count(const TraceScene *ts);

/* Whether transmission rays may pass through Scene.prims[prim] (its
 * transmission is "shader", or "Os" with an opacity below 1), and whether
 * any primitive is such. */
int trace_prim_semi(const TraceScene *ts, int prim);
int trace_has_semi(const TraceScene *ts);

/* The automatic ray bias: a small fraction of the scene's world bound
 * diagonal, used where Attribute "trace" "bias" is not given. */
float trace_default_bias(const TraceScene *ts);

/* Closest hit for each active ray of the batch. Origins are offset by `bias`
 * along the ray direction before tracing. Distances are from the offset-free
 * origin along the unit direction; Ph and Nh (geometric, unit length, facing
 * whatever way the triangle winds) come back in camera space. *nrays counts
 * the rays traced. */
void trace_closest(const TraceScene *ts, const VmRayBatch *rays, float bias,
                   VmRayHits *out, uint64_t *nrays);

/* What shading a hit needs: per ray, the index of the primitive hit in
 * Scene.prims (-1 for a miss) and its (u, v) there, interpolated from the
 * tessellation's corners. */
typedef struct {
    int32_t *prim;
    float *u, *v;
} TraceHitInfo;

/* trace_closest, and the hit primitives in info (any_hit is ignored: the
 * nearest hit is the one shaded). */
void trace_closest_info(const TraceScene *ts, const VmRayBatch *rays, float bias,
                        VmRayHits *out, TraceHitInfo *info, uint64_t *nrays);

/* The surface the batch's rays start on: the points of the grid being
 * shaded. A ray whose origin is exactly P[i] of its point i (the lane's
 * VmRayBatch.point, or the lane itself; 0 <= i < n) starts on the surface:
 * it leaves from P[i] moved off the surface
 * along nrm[i], to the side the ray goes by side[i] (the shading normal the
 * shader casts its rays about, so a ray leaving a convex surface at a
 * grazing angle is not started inside it; nrm[i] without side), by the
 * larger of `offset` and the rounding of its coordinates, and moved by
 * in[i] into its own face, so that a point on an edge the face shares with
 * another surface does not start on that surface too. It takes no bias
 * along its direction; instead it passes through the triangles of its own
 * primitive (prim[i]) within twice their
 * chord error over the cosine to the normal, the chords a curved surface's
 * triangles put before a point on its concave side. Its distance is where
 * the ray from P[i] itself meets the plane of the triangle hit (so a
 * segment aimed at a point of a surface, a shadow ray to an area light's
 * sample, ends there). Other rays are traced as trace_closest traces
 * them. */
typedef struct {
    int n;
    const float *P[3];       /* camera space */
    const float *nrm[3];     /* a normal of the surface at P, any length; 0: unknown */
    const float *in[3];      /* a short step from P into its face; NULL: none */
    const float *side[3];    /* the normal whose side a ray leaves by; NULL: nrm */
    const int *prim;         /* per lane: the index into Scene.prims of its point's
                                primitive, or -1; NULL: none */
    float offset;
} TraceStart;

/* trace_closest_info with the rays' start (start may be NULL, info too). */
void trace_closest_from(const TraceScene *ts, const VmRayBatch *rays, float bias,
                        const TraceStart *start, VmRayHits *out, TraceHitInfo *info,
                        uint64_t *nrays);

#endif
