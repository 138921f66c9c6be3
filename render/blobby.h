/* blobby.h: RiBlobby's implicit surfaces, as a field to evaluate and a mesh
 * of triangles to render.
 *
 * The code array is a program of items, numbered in order from 0: leaves
 * (1000 constant, 1001 ellipsoid, 1002 segment, 1003 repelling plane, 1004
 * plugin field, 9000 AIR's dynamic blob op: a count, then that many values) and operators over earlier items (0 add, 1 multiply, 2
 * maximum, 3 minimum with a count of operands; 4 subtract a - b, 5 divide
 * a / b; 6 negate, 7 identity). The last item is the field. A leaf's field
 * is (1 - r^2)^3 for r^2 < 1 and 0 beyond, r being the distance from the
 * leaf's centre (a segment's axis) in the leaf's own space (its matrix maps
 * the unit sphere onto it; a segment is divided by its radius). The surface
 * is the level set BLOBBY_THRESHOLD = 27/64, where an isolated leaf of unit
 * matrix has radius 1/2 (as Aqsis renders PRMan's scenes). Repelling planes
 * need a depth map and plugin fields (1004, 9000) a shared library: both
 * read 0, with a note for the caller. blobby.c. */
#ifndef RENDER_BLOBBY_H
#define RENDER_BLOBBY_H

#include <stddef.h>
#include "scene.h"

#define BLOBBY_THRESHOLD (27.0f / 64.0f)

typedef enum {
    BLOB_ADD, BLOB_MUL, BLOB_MAX, BLOB_MIN, BLOB_SUB, BLOB_DIV, BLOB_NEG, BLOB_IDENTITY,
    BLOB_CONSTANT, BLOB_ELLIPSOID, BLOB_SEGMENT, BLOB_ZERO
} BlobKind;

typedef struct {
    BlobKind kind;
    int leaf;                /* leaves: their number among the leaves */
    int first, count;        /* operators: operands ops[first .. first+count) */
    float value;             /* constant */
    Mat4 to_unit;            /* ellipsoid, segment: object -> the leaf's space */
    float p0[3], p1[3], inv_radius; /* segment, in its own space */
    float bmin[3], bmax[3];  /* object-space bound of the leaf's support */
} BlobItem;

/* One item to evaluate in a bin: its operands are ops[first .. first+count)
 * of the Blobby (own 0) or of the bin (own 1: a sum's operands there that
 * can be other than 0). */
typedef struct {
    int item, first, count, own;
} BlobStep;

typedef struct {
    BlobItem *items;
    int nitems, nleaf;
    int *ops;                /* operand item numbers */
    int unsupported;         /* repelling planes or plugin fields read as 0 */
    float bmin[3], bmax[3];  /* bound of every leaf with a support */
    int bounded;             /* some leaf has a finite support */
    /* Bins: a lattice of boxes over the bound. A leaf can be other than 0
     * only inside its own box, so in a bin only the items that depend on a
     * leaf whose box meets the bin can differ from their value far from
     * every leaf (rest); a bin lists those, in order, as steps. */
    float *rest;
    int bin_n[3];
    float bin_lo[3], bin_inv[3];
    int *bin_start;          /* bin_n[0] * bin_n[1] * bin_n[2] + 1 offsets */
    BlobStep *steps;
    int *bin_ops;
} Blobby;

/* Read the program. 0, or -1 with the reason in err (the item and what is
 * wrong with it). */
int blobby_compile(Blobby *b, int nleaf, const int *code, int ncode, const float *flt, int nflt,
                   int nstr, char *err, size_t errlen);
void blobby_free(Blobby *b);

/* The field at an object-space point; with leaves non-NULL, each leaf's own
 * field there too (nleaf values). blobby_field evaluates the items of the
 * point's bin; blobby_field_every every item, with the same result. */
float blobby_field(const Blobby *b, const float p[3], float *leaves);
float blobby_field_every(const Blobby *b, const float p[3], float *leaves);

/* How many items the field evaluates at p (the steps of its bin). */
int blobby_bin_steps(const Blobby *b, const float p[3]);

/* The surface as triangles: vertices P (object space) with unit normals N
 * pointing out of the blob (down the field), three vertices a triangle,
 * wound so that (b - a) x (c - a) points along N; with weights, each
 * vertex's nleaf leaf fields normalised to sum 1 (0 where all are 0). */
typedef struct {
    float *P, *N, *w;
    int ntris;
} BlobbyMesh;

/* Marching tetrahedra over the bound cut into cells of at most `res` along
 * its longest side (and as many as fit the others at the same size); the
 * six tetrahedra of every cell share its main diagonal, so the faces of
 * neighbouring cells are cut alike and the mesh has no cracks. */
void blobby_polygonize(const Blobby *b, int res, int weights, BlobbyMesh *out);
void blobby_mesh_free(BlobbyMesh *m);

#endif
