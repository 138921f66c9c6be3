/* prim_quadric.c: RiDisk, RiCylinder, RiCone, RiParaboloid, RiHyperboloid
 * and RiTorus as parametric surfaces, as RISpec 3.2 defines them: theta =
 * u * thetamax sweeps about z, v runs along the profile.
 *
 *   Disk        P = ((1-v) r cos t, (1-v) r sin t, height)
 *   Cylinder    P = (r cos t, r sin t, zmin + v (zmax - zmin))
 *   Cone        P = ((1-v) r cos t, (1-v) r sin t, v height)
 *   Paraboloid  z = zmin + v (zmax - zmin), r = rmax sqrt(z / zmax)
 *   Hyperboloid the line p1 + v (p2 - p1) turned by t about z
 *   Torus       phi = phimin + v (phimax - phimin),
 *               P = ((R + r cos phi) cos t, (R + r cos phi) sin t, r sin phi)
 *
 * Each is a profile (radius and height as functions of v, or for the
 * hyperboloid a point) swept about z, so evaluation is one function, and
 * the derivatives are central differences of it (the surfaces are smooth;
 * h = 1e-4 of the parameter in double precision). A piece's bound is the
 * box of its points on a 9 x 9 lattice grown by a quarter of its largest
 * lattice step, more than the sagitta of any cell (each spans at most 45
 * degrees of sweep, whose sagitta is under 0.08 of the chord), taken to
 * camera space through its corners. */
#include <math.h>
#include "prim.h"

#define DEG (3.14159265358979323846 / 180.0)

/* The object-space point at (u, v). */
static void quad_point(const Prim *p, double u, double v, double P[3])
{
    const float *a = p->u.quadric.a;
    double t = u * p->u.quadric.thetamax * DEG, r = 0, z = 0;
    switch (p->u.quadric.kind) {
    case QUAD_DISK: r = (1 - v) * a[1]; z = a[0]; break;
    case QUAD_CYLINDER: r = a[0]; z = a[1] + v * (a[2] - a[1]); break;
    case QUAD_CONE: r = (1 - v) * a[1]; z = v * a[0]; break;
    case QUAD_PARABOLOID:
        z = a[1] + v * (a[2] - a[1]);
        r = a[2] != 0 && z / a[2] > 0 ? a[0] * sqrt(z / a[2]) : 0;
        break;
    case QUAD_HYPERBOLOID: {
        double x = a[0] + v * (a[3] - a[0]), y = a[1] + v * (a[4] - a[1]);
        P[0] = x * cos(t) - y * sin(t);
        P[1] = x * sin(t) + y * cos(t);
        P[2] = a[2] + v * (a[5] - a[2]);
        return;
    }
    case QUAD_TORUS: {
        double phi = (a[2] + v * (a[3] - a[2])) * DEG;
        r = a[0] + a[1] * cos(phi);
        z = a[1] * sin(phi);
        break;
    }
    }
    P[0] = r * cos(t);
    P[1] = r * sin(t);
    P[2] = z;
}

static void eval_at(const Prim *p, float u, float v, PrimPoint *out, int depth)
{
    const double h = 1e-4;
    double P[3], a[3], b[3], c[3], d[3];
    quad_point(p, u, v, P);
    quad_point(p, u + h, v, a);
    quad_point(p, u - h, v, b);
    quad_point(p, u, v + h, c);
    quad_point(p, u, v - h, d);
    double du[3], dv[3];
    for (int k = 0; k < 3; k++) {
        du[k] = (a[k] - b[k]) / (2 * h);
        dv[k] = (c[k] - d[k]) / (2 * h);
        out->P[k] = (float)P[k];
        out->dPdu[k] = (float)du[k];
        out->dPdv[k] = (float)dv[k];
    }
    double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                   du[0] * dv[1] - du[1] * dv[0]};
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(l > 1e-30) && depth == 0) {
        /* a degenerate point (the disk's or cone's apex): the normal of a
         * point just inside */
        PrimPoint q;
        eval_at(p, u, v > 0.5f ? v - 1e-3f : v + 1e-3f, &q, 1);
        for (int k = 0; k < 3; k++)
            n[k] = q.Ng[k];
        l = 1;
    } else if (!(l > 1e-30)) {
        n[0] = n[1] = 0, n[2] = 1, l = 1;   /* degenerate everywhere: any normal */
    }
    for (int k = 0; k < 3; k++) {
        out->Ng[k] = (float)(n[k] / l);
        out->N[k] = out->Ng[k];
    }
    if (p->u.quadric.has_st)
        prim_corner_st(p->u.quadric.st, u, v, &out->s, &out->t);
    else
        out->s = u, out->t = v;
}

void prim_quadric_eval(const Prim *p, float u, float v, PrimPoint *out) { eval_at(p, u, v, out, 0); }

void prim_quadric_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    enum { K = 9 };
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double step = 0, prev[K][3];
    for (int j = 0; j < K; j++)
        for (int i = 0; i < K; i++) {
            double u = pc->u0 + (pc->u1 - pc->u0) * i / (K - 1);
            double v = pc->v0 + (pc->v1 - pc->v0) * j / (K - 1);
            double P[3];
            quad_point(pc->prim, u, v, P);
            for (int k = 0; k < 3; k++) {
                lo[k] = fmin(lo[k], P[k]);
                hi[k] = fmax(hi[k], P[k]);
            }
            if (i > 0 || j > 0) {
                const double *q = i > 0 ? prev[i - 1] : prev[i];
                double d = sqrt((P[0] - q[0]) * (P[0] - q[0]) + (P[1] - q[1]) * (P[1] - q[1]) +
                                (P[2] - q[2]) * (P[2] - q[2]));
                step = fmax(step, d);
                if (j > 0) {
                    const double *w = prev[i];
                    d = sqrt((P[0] - w[0]) * (P[0] - w[0]) + (P[1] - w[1]) * (P[1] - w[1]) +
                             (P[2] - w[2]) * (P[2] - w[2]));
                    step = fmax(step, d);
                }
            }
            for (int k = 0; k < 3; k++)
                prev[i][k] = P[k];
        }
    double pad = 0.25 * step + 1e-6 * fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
    for (int k = 0; k < 3; k++) {
        bmin[k] = INFINITY;
        bmax[k] = -INFINITY;
    }
    for (int c = 0; c < 8; c++) {
        float q[3] = {(float)((c & 1 ? hi[0] : lo[0]) + (c & 1 ? pad : -pad)),
                      (float)((c & 2 ? hi[1] : lo[1]) + (c & 2 ? pad : -pad)),
                      (float)((c & 4 ? hi[2] : lo[2]) + (c & 4 ? pad : -pad))};
        prim_bound_add(pc->prim, q, bmin, bmax);
    }
}
