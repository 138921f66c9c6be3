/* tess.h: scene primitives as world-space triangles, for ray tracing.
 *
 * Each primitive becomes a grid of triangles whose chord error, the
 * furthest any point of a triangle lies from the true surface, stays below
 * a tolerance sized to what rays need (tess_tolerance):
 *
 *   tol = clamp(TESS_PIXEL_ERROR * pixel(D),
 *               TESS_REL_MIN * S, TESS_REL_MAX * S)
 *
 * with S the primitive's size (half the longest edge of its camera-space
 * bound), D the distance from the eye to that bound (0 when it holds the
 * eye) and pixel(D) the width of one pixel at that distance (constant for
 * an orthographic camera). So a primitive is cut as finely as a quarter of
 * a pixel where the camera sees it, never finer than 1/1000 of its size
 * (the tessellation of a sphere filling the view, 9,800 triangles) and never
 * coarser than 1/50 of its size, the floor that keeps a distant primitive
 * right where rays see it large: in a mirror, or casting occlusion on
 * something close to it (a whole sphere at the floor is 506 triangles). The
 * distance is to the eye, not along the view, so primitives behind or
 * beside the camera are cut as if seen at that distance. tess.c states how
 * each primitive type meets the bound. Triangles of zero area, and any with
 * a non-finite corner, are left out. Each triangle winds so that its
 * geometric normal, (p1 - p0) x (p2 - p0), points along dP/du x dP/dv of the
 * primitive in object space. */
#ifndef RENDER_TESS_H
#define RENDER_TESS_H

#include <stdint.h>
#include "../base/base.h"
#include "scene.h"

#define TESS_PIXEL_ERROR 0.25
#define TESS_REL_MIN 1e-3
#define TESS_REL_MAX 2e-2

typedef struct {
    float p[3][3];      /* corners, world space */
    float uv[3][2];     /* the primitive's (u, v) at the corners, for shading hits */
    uint32_t prim;      /* index into Scene.prims */
} TessTri;

typedef SL_BUF(TessTri) TessTriBuf;

/* What the bound needs of the camera: the width of a pixel in camera
 * units, at unit distance for a perspective camera. */
typedef struct {
    int perspective;
    float pixel;
} TessView;

void tess_view(const Options *opt, TessView *view);

/* The chord error allowed for prim seen through view, in object space
 * (the bound above divided by the longest image of an object axis); 0 for
 * a primitive with an empty or non-finite bound. */
double tess_tolerance(const Prim *prim, const TessView *view);

/* Appends the triangles of prim within chord error tol (object space; none
 * for tol <= 0), carried to world space by obj_to_world, to out, tagged
 * with prim_index; returns how many were appended. */
int tess_prim(const Prim *prim, const Mat4 *obj_to_world, uint32_t prim_index, double tol,
              TessTriBuf *out);

/* Appends the triangles of every primitive some rays see (visible_trace,
 * or a transmission other than transparent), each at its tess_tolerance for the scene's camera, using camera_to_world
 * (the inverse of Options.world_to_camera); returns how many were
 * appended. With tol, tol[i] is the chord error of Scene.prims[i]'s
 * triangles in camera units as measured at sampled centroids, with a margin
 * (0 for one flat or not tessellated). */
int tess_scene(const Scene *scene, const Mat4 *camera_to_world, TessTriBuf *out, float *tol);

#endif
