/* prim.h: the primitives' interface to the REYES path: bound, split, and
 * evaluate a piece of a primitive.
 *
 * A PrimPiece is a primitive restricted to a rectangle (u0,u1) x (v0,v1) of
 * its parametric domain; splitting halves the rectangle, so the pieces of a
 * primitive form a binary tree that depends only on the primitive and the
 * camera, never on the bucket that asks (a grid diced in two buckets is the
 * same grid). Each primitive type implements two functions in its own file
 * (prim_sphere.c, prim_patch.c): a conservative camera-space bound of a
 * piece, and the evaluation of one surface point at (u, v) in the
 * primitive's full [0,1]^2 range, in object space. Dicing (grid.c) turns
 * evaluated points into camera-space grids.
 *
 * Orientation: every primitive reports its natural normal in object space,
 * pointing the way of dPdu x dPdv (for a sphere: outward; for a polygon: the
 * side from which the vertices (0,0) -> (1,0) -> (1,1) -> (0,1) appear
 * clockwise in a left-handed space, as RISpec defines front faces). grid.c
 * carries it to camera space as a normal and flips it when the attributes
 * say the orientation is "inside". */
#ifndef RENDER_PRIM_H
#define RENDER_PRIM_H

#include "scene.h"

/* Splits allowed below a primitive before it is diced whatever its size
 * (or culled, for a piece still crossing the near clipping plane). */
#define PRIM_MAX_SPLIT_DEPTH 24

typedef struct {
    const Prim *prim;
    float u0, u1, v0, v1;    /* the piece's range of the prim's (u, v) */
    int depth;               /* splits from the whole primitive */
} PrimPiece;

typedef struct {
    float P[3];              /* object space */
    float dPdu[3], dPdv[3];  /* with respect to the full-range u and v */
    float Ng[3];             /* natural normal, object space, unit length */
    float N[3];              /* shading normal, object space: Ng or the prim's N */
    float s, t;
} PrimPoint;

#define PRIM_FN_ROW(E, name)                                                     \
    void prim_##name##_bound(const PrimPiece *pc, float bmin[3], float bmax[3]); \
    void prim_##name##_eval(const Prim *p, float u, float v, PrimPoint *out);
PRIM_LIST(PRIM_FN_ROW)
#undef PRIM_FN_ROW

/* The primitive's own colour and opacity at (u, v), from its vertex "Cs"
 * and "Os": bit 1 when Cs was set, bit 2 when Os was. */
int prim_vertex_color(const Prim *p, float u, float v, float Cs[3], float Os[3]);
/* The cubic Bernstein polynomials b and their derivatives d at t
 * (prim_bicubic.c; restrictions of cubics are in bezier.h). */
void prim_bernstein(double t, double b[4], double d[4]);
/* The object-space direction from object point P towards the camera (the
 * eye, or along -z when ortho): curves and points face the camera by it
 * (prim_curves.c). */
void prim_facing_dir(const Prim *p, int ortho, const float P[3], double out[3]);
/* A point's disc frame from its centre, "N" and transform, once it has
 * them all (prim_points.c). */
void prim_point_frame(Prim *p);

/* The (s, t) at (u, v) of a primitive whose corners (0,0) (1,0) (0,1)
 * (1,1) carry st: bilinear, as RISpec's TextureCoordinates defines it. */
static inline void prim_corner_st(const float st[4][2], float u, float v, float *s, float *t)
{
    float sa = st[0][0] + u * (st[1][0] - st[0][0]), sb = st[2][0] + u * (st[3][0] - st[2][0]);
    float ta = st[0][1] + u * (st[1][1] - st[0][1]), tb = st[2][1] + u * (st[3][1] - st[2][1]);
    *s = sa + v * (sb - sa);
    *t = ta + v * (tb - ta);
}

/* A curve segment covers only its own range of its curve's v, so that v
 * runs along the whole curve; every other primitive covers [0,1]^2. */
static inline PrimPiece prim_piece_whole(const Prim *p)
{
    PrimPiece pc = { p, 0.0f, 1.0f, 0.0f, 1.0f, 0 };
    if (p->type == PRIM_CURVE)
        pc.v0 = p->u.curve.v0, pc.v1 = p->u.curve.v1;
    return pc;
}

/* The v of the primitive's own [0,1] range at its v (what its primitive
 * variables' corner values are interpolated over). */
static inline float prim_own_v(const Prim *p, float v)
{
    if (p->type == PRIM_CURVE)
        return (v - p->u.curve.v0) / (p->u.curve.v1 - p->u.curve.v0);
    return v;
}

/* Whether the piece boundary along u (dir 0) at v = c, or along v at
 * u = c, is an outer edge no other grid meets, on a primitive whose grids
 * then keep their own points there (grid.h's crack-free boundaries would
 * put them on chords of 2 micropolygon sides): a disc's rim, a ribbon's
 * sides, whose area that keeps. */
static inline int prim_free_edge(const Prim *p, int dir, float c)
{
    if (p->type == PRIM_POINT)
        return dir == 0 && c == 1.0f;
    if (p->type == PRIM_CURVE)
        return dir == 1 && (c == 0.0f || c == 1.0f);
    return 0;
}

/* Micropolygons the primitive keeps across its whole range in u (dir 0)
 * or v however coarse the rate, so that a curved one stays roughly round:
 * a ribbon is straight across its width, a disc along its radius. */
static inline int prim_min_cells(const Prim *p, int dir)
{
    switch (p->type) {
    case PRIM_PATCH: return 1;
    case PRIM_SUBDIV: return 1;   /* a small part of its mesh, as a polygon is */
    case PRIM_CURVE: return dir == 0 ? 1 : 8;
    case PRIM_POINT: return dir == 0 ? 16 : 1;
    default: return 8;
    }
}

/* Camera-space axis-aligned bound of the piece (conservative). */
static inline void prim_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    switch (pc->prim->type) {
#define PRIM_BOUND_ROW(E, name) case PRIM_##E: prim_##name##_bound(pc, bmin, bmax); break;
    PRIM_LIST(PRIM_BOUND_ROW)
#undef PRIM_BOUND_ROW
    case PRIM_COUNT: break;
    }
}

static inline void prim_eval(const Prim *p, float u, float v, PrimPoint *out)
{
    switch (p->type) {
#define PRIM_EVAL_ROW(E, name) case PRIM_##E: prim_##name##_eval(p, u, v, out); break;
    PRIM_LIST(PRIM_EVAL_ROW)
#undef PRIM_EVAL_ROW
    case PRIM_COUNT: break;
    }
}

/* prim_eval's object-space P alone, the same bits: what the dicing-rate
 * lattice, the edge walks and the split direction read. The bicubic and
 * bilinear patches and the sphere have cheaper paths (no derivatives, no
 * normal); the others evaluate the whole point. */
void prim_bicubic_eval_P(const Prim *p, float u, float v, float P[3]);
void prim_patch_eval_P(const Prim *p, float u, float v, float P[3]);
void prim_sphere_eval_P(const Prim *p, float u, float v, float P[3]);
static inline void prim_eval_P(const Prim *p, float u, float v, float P[3])
{
    switch (p->type) {
    case PRIM_BICUBIC: prim_bicubic_eval_P(p, u, v, P); return;
    case PRIM_PATCH: prim_patch_eval_P(p, u, v, P); return;
    case PRIM_SPHERE: prim_sphere_eval_P(p, u, v, P); return;
    default: break;
    }
    PrimPoint pt;
    prim_eval(p, u, v, &pt);
    P[0] = pt.P[0], P[1] = pt.P[1], P[2] = pt.P[2];
}

/* Halve the piece in u (dir 0) or v (dir 1); the children share the split
 * value exactly, so together they cover the parent's range with no gap. */
static inline void prim_split(const PrimPiece *pc, int dir, PrimPiece out[2])
{
    out[0] = out[1] = *pc;
    out[0].depth = out[1].depth = pc->depth + 1;
    if (dir == 0) {
        float m = 0.5f * (pc->u0 + pc->u1);
        out[0].u1 = m;
        out[1].u0 = m;
    } else {
        float m = 0.5f * (pc->v0 + pc->v1);
        out[0].v1 = m;
        out[1].v0 = m;
    }
}

/* Extend a bound by the camera-space image of an object-space point. */
static inline void prim_bound_add(const Prim *p, const float obj[3], float bmin[3],
                                  float bmax[3])
{
    float c[3];
    mat4_point(&p->obj_to_camera, obj, c);
    for (int k = 0; k < 3; k++) {
        if (c[k] < bmin[k])
            bmin[k] = c[k];
        if (c[k] > bmax[k])
            bmax[k] = c[k];
    }
}

#endif
