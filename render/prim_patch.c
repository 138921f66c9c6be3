/* prim_patch.c: the bilinear patch (polygons arrive cut into these).
 *
 * Corners in the order (0,0) (1,0) (0,1) (1,1); P, the optional corner
 * normals and s,t interpolate bilinearly. A sub-rectangle of a bilinear
 * patch is again a bilinear patch whose corners are the evaluated points,
 * and lies in their convex hull, so a piece's bound is the box of its four
 * corners in camera space. The natural normal is dPdu x dPdv; where that
 * vanishes (a triangle given as a patch with two equal corners, or any
 * collapsed edge) it falls back to the cross product of the diagonals,
 * which has the same orientation for every non-degenerate patch, and
 * finally to +z, so a normal is always finite and of unit length. */
#include <math.h>
#include "prim.h"
#include "primvar.h"

static void bilerp3(const float c[4][3], float u, float v, float out[3])
{
    for (int k = 0; k < 3; k++) {
        float a = c[0][k] + u * (c[1][k] - c[0][k]);
        float b = c[2][k] + u * (c[3][k] - c[2][k]);
        out[k] = a + v * (b - a);
    }
}

static void cross(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static float len3(const float a[3]) { return sqrtf(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/* Normalise n into out when it is not negligible against `scale`. */
static int normalize_rel(const float n[3], float scale, float out[3])
{
    float l = len3(n);
    if (!(l > 1e-7f * scale) || !isfinite(l))
        return 0;
    for (int k = 0; k < 3; k++)
        out[k] = n[k] / l;
    return 1;
}

void prim_patch_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    const float (*C)[3] = pc->prim->u.patch.P;
    float us[2] = { pc->u0, pc->u1 }, vs[2] = { pc->v0, pc->v1 };
    for (int k = 0; k < 3; k++) {
        bmin[k] = INFINITY;
        bmax[k] = -INFINITY;
    }
    for (int c = 0; c < 4; c++) {
        float q[3];
        bilerp3(C, us[c & 1], vs[c >> 1], q);
        prim_bound_add(pc->prim, q, bmin, bmax);
    }
}

void prim_patch_eval(const Prim *p, float u, float v, PrimPoint *out)
{
    const float (*C)[3] = p->u.patch.P;
    bilerp3(C, u, v, out->P);
    for (int k = 0; k < 3; k++) {
        out->dPdu[k] = (1 - v) * (C[1][k] - C[0][k]) + v * (C[3][k] - C[2][k]);
        out->dPdv[k] = (1 - u) * (C[2][k] - C[0][k]) + u * (C[3][k] - C[1][k]);
    }
    float n[3];
    cross(out->dPdu, out->dPdv, n);
    float scale = len3(out->dPdu) * len3(out->dPdv);
    if (!normalize_rel(n, scale, out->Ng)) {
        float d1[3], d2[3];
        for (int k = 0; k < 3; k++) {
            d1[k] = C[3][k] - C[0][k];
            d2[k] = C[2][k] - C[1][k];
        }
        cross(d1, d2, n);
        if (!normalize_rel(n, len3(d1) * len3(d2), out->Ng)) {
            out->Ng[0] = out->Ng[1] = 0.0f;
            out->Ng[2] = 1.0f;
        }
    }
    float shading[3];
    if (p->u.patch.has_N) {
        bilerp3(p->u.patch.N, u, v, n);
        if (!normalize_rel(n, 0.0f, shading))
            for (int k = 0; k < 3; k++)
                shading[k] = out->Ng[k];
    } else {
        for (int k = 0; k < 3; k++)
            shading[k] = out->Ng[k];
    }
    for (int k = 0; k < 3; k++)
        out->N[k] = shading[k];
    prim_corner_st(p->u.patch.st, u, v, &out->s, &out->t);
}

void prim_patch_eval_P(const Prim *p, float u, float v, float P[3])
{
    bilerp3(p->u.patch.P, u, v, P);
}

int prim_vertex_color(const Prim *p, float u, float v, float Cs[3], float Os[3])
{
    if (p->type != PRIM_PATCH)
        return (p->type != PRIM_BICUBIC && primvar_color(p, "Cs", u, v, Cs)) |
               (p->type != PRIM_BICUBIC && primvar_color(p, "Os", u, v, Os)) << 1;
    int got = 0;
    if (p->u.patch.has_Cs) {
        bilerp3(p->u.patch.Cs, u, v, Cs);
        got |= 1;
    }
    if (p->u.patch.has_Os) {
        bilerp3(p->u.patch.Os, u, v, Os);
        got |= 2;
    }
    return got;
}
