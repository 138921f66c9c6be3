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
#include <string.h>
#include "prim.h"
#include "bezier.h"

/* A point's three coordinates as lanes of one vector of four doubles:
 * each lane takes the same products and sums as a scalar would, so the
 * bits do not depend on the build. The evaluations are also compiled for
 * AVX2 (a term's product and sum on one register where the baseline
 * uses two) and picked at load, as the hider's hottest functions are
 * (hider.c). */
typedef double V4d __attribute__((vector_size(32)));

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define BICUBIC_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BICUBIC_CLONES
#endif

/* The control points as floats in one run with a float after the last,
 * so each point's x, y, z and one more are read and widened to four
 * doubles at once (the fourth lane is never used). */
typedef struct {
    float f[16 * 3 + 1];
} CtlRun;

static inline void ctl_run(const float (*C)[3], CtlRun *r)
{
    memcpy(r->f, C, 16 * 3 * sizeof(float));
    r->f[16 * 3] = 0.0f;
}

static inline void ctl_point(const CtlRun *r, int k, V4d *c)
{
    float q[4];
    memcpy(q, r->f + 3 * k, sizeof q);
    *c = (V4d){q[0], q[1], q[2], q[3]};
}

/* The Bernstein cubics at t, and (with d) their derivatives; inlined in
 * the evaluations below, exported for the curves. */
static inline void bernstein(double t, double b[4], double d[4])
{
    double s = 1 - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    if (!d)
        return;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

void prim_bernstein(double t, double b[4], double d[4]) { bernstein(t, b, d); }

BICUBIC_CLONES
void prim_bicubic_eval(const Prim *p, float u, float v, PrimPoint *out)
{
    const float (*C)[3] = p->u.bicubic.P;
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    CtlRun cr;
    ctl_run(C, &cr);
    /* x, y and z as three lanes of one vector: each term is (B_i B_j) c,
     * summed in this order */
    V4d Ps = {0, 0, 0, 0}, Pus = {0, 0, 0, 0}, Pvs = {0, 0, 0, 0};
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double w = bu[i] * bv[j], wu = du[i] * bv[j], wv = bu[i] * dv[j];
            V4d c;
            ctl_point(&cr, j * 4 + i, &c);
            Ps += w * c;
            Pus += wu * c;
            Pvs += wv * c;
        }
    double P[3] = {Ps[0], Ps[1], Ps[2]}, Pu[3] = {Pus[0], Pus[1], Pus[2]};
    double Pv[3] = {Pvs[0], Pvs[1], Pvs[2]};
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
    prim_corner_st(p->u.bicubic.st, u, v, &out->s, &out->t);
}

/* prim_bicubic_eval's P alone, by the same operations in the same order
 * (the same bits): a third of its products, no normal. */
BICUBIC_CLONES
void prim_bicubic_eval_P(const Prim *p, float u, float v, float P[3])
{
    const float (*C)[3] = p->u.bicubic.P;
    double bu[4], bv[4];
    bernstein(u, bu, NULL);
    bernstein(v, bv, NULL);
    CtlRun cr;
    ctl_run(C, &cr);
    V4d Ps = {0, 0, 0, 0};
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double w = bu[i] * bv[j];
            V4d c;
            ctl_point(&cr, j * 4 + i, &c);
            Ps += w * c;
        }
    P[0] = (float)Ps[0], P[1] = (float)Ps[1], P[2] = (float)Ps[2];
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
