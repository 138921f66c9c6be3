/* prim_bicubic.c: the bicubic patch (RiPatch "bicubic"), held as 16
 * Bezier control points whatever Basis it was given in (rib_geom.c converts).
 *
 * P(u, v) = sum_ij B_i(u) B_j(v) C[j][i] with the Bernstein cubics B; the
 * derivatives are their derivatives. A piece's bound is the box of its own
 * Bezier control points (the restriction of a cubic to [a, b] through its
 * blossom), which holds the piece by the convex-hull property, taken to
 * camera space through its corners. The normal is dPdu x dPdv, with the
 * diagonals' cross product where that vanishes (a collapsed edge). */
#include <math.h>
#include "prim.h"
#include "bezier.h"

typedef double D2 __attribute__((vector_size(16)));

void prim_bernstein(double t, double b[4], double d[4])
{
    double s = 1 - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

void prim_bicubic_eval(const Prim *p, float u, float v, PrimPoint *out)
{
    const float (*C)[3] = p->u.bicubic.P;
    double bu[4], du[4], bv[4], dv[4];
    prim_bernstein(u, bu, du);
    prim_bernstein(v, bv, dv);
    /* x and y as the two lanes of one vector, z alone: each term is
     * (B_i B_j) c, summed in this order */
    D2 Pxy = {0, 0}, Puxy = {0, 0}, Pvxy = {0, 0};
    double Pz = 0, Puz = 0, Pvz = 0;
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double w = bu[i] * bv[j], wu = du[i] * bv[j], wv = bu[i] * dv[j];
            const float *cp = C[j * 4 + i];
            D2 cxy = {cp[0], cp[1]};
            double cz = cp[2];
            Pxy += w * cxy, Pz += w * cz;
            Puxy += wu * cxy, Puz += wu * cz;
            Pvxy += wv * cxy, Pvz += wv * cz;
        }
    double P[3] = {Pxy[0], Pxy[1], Pz}, Pu[3] = {Puxy[0], Puxy[1], Puz};
    double Pv[3] = {Pvxy[0], Pvxy[1], Pvz};
    double n[3] = {Pu[1] * Pv[2] - Pu[2] * Pv[1], Pu[2] * Pv[0] - Pu[0] * Pv[2],
                   Pu[0] * Pv[1] - Pu[1] * Pv[0]};
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(l > 1e-20)) {
        /* a collapsed edge: the corners' diagonals */
        const float *a = C[0], *b = C[15], *c = C[3], *d = C[12];
        double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double f[3] = {d[0] - c[0], d[1] - c[1], d[2] - c[2]};
        n[0] = e[1] * f[2] - e[2] * f[1];
        n[1] = e[2] * f[0] - e[0] * f[2];
        n[2] = e[0] * f[1] - e[1] * f[0];
        l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(l > 1e-20))
            n[0] = n[1] = 0, n[2] = 1, l = 1;
    }
    for (int k = 0; k < 3; k++) {
        out->P[k] = (float)P[k];
        out->dPdu[k] = (float)Pu[k];
        out->dPdv[k] = (float)Pv[k];
        out->Ng[k] = out->N[k] = (float)(n[k] / l);
    }
    const float (*st)[2] = p->u.bicubic.st;
    for (int k = 0; k < 2; k++) {
        float a = st[0][k] + u * (st[1][k] - st[0][k]), b = st[2][k] + u * (st[3][k] - st[2][k]);
        (k ? &out->t : &out->s)[0] = a + v * (b - a);
    }
}

/* prim_bicubic_eval's P alone, by the same operations in the same order
 * (the same bits): a third of its products, no normal. */
void prim_bicubic_eval_P(const Prim *p, float u, float v, float P[3])
{
    const float (*C)[3] = p->u.bicubic.P;
    double bu[4], du[4], bv[4], dv[4];
    prim_bernstein(u, bu, du);
    prim_bernstein(v, bv, dv);
    D2 Pxy = {0, 0};
    double Pz = 0;
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double w = bu[i] * bv[j];
            const float *cp = C[j * 4 + i];
            D2 cxy = {cp[0], cp[1]};
            Pxy += w * cxy, Pz += w * (double)cp[2];
        }
    P[0] = (float)Pxy[0], P[1] = (float)Pxy[1], P[2] = (float)Pz;
}

void prim_bicubic_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    const float (*C)[3] = pc->prim->u.bicubic.P;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double cp[16][3];
    for (int i = 0; i < 16; i++)
        for (int k = 0; k < 3; k++)
            cp[i][k] = C[i][k];
    bezier_patch_extend((const double (*)[3])cp, pc->u0, pc->u1, pc->v0, pc->v1, lo, hi);
    for (int k = 0; k < 3; k++) {
        bmin[k] = INFINITY;
        bmax[k] = -INFINITY;
    }
    for (int c = 0; c < 8; c++) {
        float q[3] = {(float)(c & 1 ? hi[0] : lo[0]), (float)(c & 2 ? hi[1] : lo[1]),
                      (float)(c & 4 ? hi[2] : lo[2])};
        prim_bound_add(pc->prim, q, bmin, bmax);
    }
}
