/* grid.h: diced grids.
 *
 * A Grid is a piece of a primitive diced into nu x nv points (u varies
 * fastest: point (i, j) is index j * nu + i), so (nu - 1) x (nv - 1)
 * micropolygons. Every per-point quantity is a slab in the VM's layout
 * (stride = vm_pad(n) floats, 64-byte aligned, a triple is three slabs back
 * to back), so shading hands the slabs to the VM without copying. All
 * positions and directions are in camera ("current") space; u and v are in
 * the primitive's full [0,1] range. Grids live in an arena reset per grid.
 *
 * grid.c: the dicing-rate estimate, crack-free boundaries and dicing.
 * Shading a grid is shade.h's. */
#ifndef RENDER_GRID_H
#define RENDER_GRID_H

#include <stdint.h>
#include "camera.h"
#include "prim.h"

/* Largest grid diced without splitting, in micropolygons (the VM is at its
 * fastest around 256 points per grid). */
#define GRID_MAX_MICROPOLYS 256

typedef struct {
    int nu, nv;              /* points along u and v */
    int n, stride;
    uint32_t seed;           /* identity of the points: prim id and (u,v) range */
    float facing;            /* the sign of (raster dPdu x raster dPdv, x right,
                              * y down) on the faces that face the eye */
    float u0, u1, v0, v1;
    float *slab[GL_COUNT];   /* the shading globals by SlGlobal (stdlib/globals.h),
                              * in the VM's layout: grid_dice fills those of
                              * GRID_DICED the shaders read, shade_grid Cs, Os,
                              * Ci, Oi; NULL where not filled */
    float *Phide;            /* triple or NULL: where the hider puts each point
                              * when crack-free boundaries moved some (a point on
                              * a neighbour's chord); P stays on the surface, so
                              * shading and the rays it casts start there */
    float *raster;           /* triple: raster x, raster y, camera z (grid_project),
                              * from Phide when there is one, else P */
    float rmin[2], rmax[2];  /* raster bound of the points in front of near */
    int all_front;           /* every point at z >= near */
    int displaced;           /* a displacement shader ran on it (shade_displace) */
    float *aov;              /* naov triples after shading (Options.aovs), or NULL */
    int own_color;           /* 1: Cs, 2: Os came per point from the primitive
                                (its "Cs"/"Os" vertex values), not its attributes */
    const VmPrimvar *primvars; /* the primitive's variables over the points
                                (primvar.h), nprimvars of them */
    int nprimvars;
    const VmBlock *blocks;   /* a grid packing several faces (meshgrid.h):
                                nblocks sub-grids, each its own nu x nv
                                (the grid's nu, nv are then 0); NULL otherwise */
    int nblocks;
    const float *uv;         /* two slabs: each point's (u, v) on the primitive */
    const Prim *trimmed;     /* a NURBS patch under trim curves (nurbs.h): the hider
                                keeps the samples whose (u, v) its trim keeps; else NULL */
} Grid;

/* Raster lengths of the piece along u and v (the longest row and column of
 * a coarse lattice of surface points). Returns 0, with camera-space lengths
 * instead, when some lattice point lies before the near plane. */
int grid_piece_extent(const PrimPiece *pc, const Camera *cam, float *lu, float *lv);

/* Micropolygons along u and v for micropolygons of about `shading_rate`
 * pixels of area (side sqrt(rate)); at least 1 each, and for curved
 * primitives at least 8 across their whole parameter range. Returns the extent
 * test's result (0: the piece crosses the near plane). */
int grid_dice_rate(const PrimPiece *pc, const Camera *cam, float shading_rate,
                   int *nu, int *nv, float *lu, float *lv);

/* Crack-free boundaries. Every line of constant v (or u) across a
 * primitive has one canonical polyline: the adaptive dyadic subdivision of
 * the line's [0,1] parameter range, from the top, until a piece's raster
 * length is at most twice the micropolygon side. It depends only on the
 * line, so two grids meeting along it, whatever their dicing rates and
 * sizes, can both put their boundary points on it: its vertices exactly,
 * the other points on its chords. grid_edges builds the polylines of a
 * piece's four boundary lines and raises *nu, *nv so that each boundary row
 * has room for all of its vertices. */
typedef struct GridEdges GridEdges;
GridEdges *grid_edges(SlArena *a, const PrimPiece *pc, const Camera *cam, float shading_rate,
                      int *nu, int *nv);

/* Dice into (nu + 1) x (nv + 1) points, allocated from `a`; fills the
 * seed and the globals of GRID_DICED that `need` names (GL_BIT of each),
 * and GRID_ALWAYS whatever it says; the others stay NULL. With edges (from
 * grid_edges with the same nu, nv), the boundary points are placed on the
 * canonical polylines. */
void grid_dice(Grid *g, SlArena *a, const PrimPiece *pc, int nu, int nv, const Camera *cam,
               const GridEdges *edges, uint32_t need);

/* Raster positions of the points, their raster bound and all_front. */
void grid_project(Grid *g, SlArena *a, const Camera *cam);

/* The globals dicing can fill: grid_dice, and the hit grids of traced rays. */
#define GRID_DICED                                                                        \
    (GL_BIT(GL_P) | GL_BIT(GL_N) | GL_BIT(GL_Ng) | GL_BIT(GL_dPdu) | GL_BIT(GL_dPdv) |    \
     GL_BIT(GL_I) | GL_BIT(GL_E) | GL_BIT(GL_u) | GL_BIT(GL_v) | GL_BIT(GL_s) |           \
     GL_BIT(GL_t) | GL_BIT(GL_du) | GL_BIT(GL_dv))
/* The ones it always fills: P (the hider's), and I and E, which cost a copy
 * of P and which displacement moves and rayinfo reads. */
#define GRID_ALWAYS (GL_BIT(GL_P) | GL_BIT(GL_I) | GL_BIT(GL_E))
/* Zeroed slabs for the globals in mask (GL_BIT of each), as many floats a
 * point as each one's type has, from the arena. */
void grid_alloc_globals(Grid *g, SlArena *a, uint32_t mask);

/* A hash of three words; grid_hash_c(grid_hash_ab(a, b), c) is the same
 * value, for hashing many c under one (a, b). */
uint32_t grid_hash(uint32_t a, uint32_t b, uint32_t c);
/* One round of the hash: mixes word x into h. A macro, so that the
 * hider's four-lane form (vectors of uint32_t) runs the same operations. */
#define GRID_HASH_ROUND(h, x)                                                                      \
    do {                                                                                           \
        (h) ^= (x) * 0xcc9e2d51u;                                                                  \
        (h) = ((h) << 15) | ((h) >> 17);                                                           \
        (h) *= 0x1b873593u;                                                                        \
        (h) ^= (h) >> 16;                                                                          \
        (h) *= 0x85ebca6bu;                                                                        \
        (h) ^= (h) >> 13;                                                                          \
        (h) *= 0xc2b2ae35u;                                                                        \
        (h) ^= (h) >> 16;                                                                          \
    } while (0)
static inline uint32_t grid_hash_round(uint32_t h, uint32_t x)
{
    GRID_HASH_ROUND(h, x);
    return h;
}
static inline uint32_t grid_hash_ab(uint32_t a, uint32_t b)
{
    return grid_hash_round(grid_hash_round(0x9e3779b9u, a), b);
}
static inline uint32_t grid_hash_c(uint32_t ab, uint32_t c) { return grid_hash_round(ab, c); }
/* k zeroed slabs of `stride` floats, VM_ALIGN-aligned, from the arena. */
float *grid_slab(SlArena *a, int stride, int k);
/* The same for a caller that writes points 0 .. n-1 of every row before
 * anything reads them: only the padding past n is zeroed. */
float *grid_slab_filled(SlArena *a, int stride, int n, int k);

#endif
