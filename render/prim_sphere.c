/* prim_sphere.c: RiSphere as a parametric surface.
 *
 * theta = u * thetamax, phi = phi_min + v * (phi_max - phi_min) with
 * phi_min = asin(zmin / r), phi_max = asin(zmax / r) (ratios clamped to
 * [-1, 1]); P = r (cos theta cos phi, sin theta cos phi, sin phi). The bound
 * of a piece comes from the ranges of cos and sin over its theta and phi
 * intervals (a box in object space, taken to camera space through its eight
 * corners); the evaluation is analytic, including the normal, which stays
 * well defined at the poles where dPdu vanishes. */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "prim.h"

#define TWO_PI 6.28318530717958647692

static double clamp1(double x) { return x < -1.0 ? -1.0 : x > 1.0 ? 1.0 : x; }

typedef struct {
    double r, thetamax, phimin, phimax;
} SphereParams;

/* A grid evaluates every point of a row at one v and every column at one
 * u; the angles' sines and cosines and the parameters' arcsines are kept
 * per thread, keyed by the bits of what they are made from, so an
 * evaluation looks up what an earlier one made (the same doubles). */
#define ANGLE_SLOTS 256

typedef struct {
    double a, c, s;          /* an angle, its cosine and sine */
    int used;
} AngleSlot;

static _Thread_local AngleSlot angle_slots[2][ANGLE_SLOTS];

static void angle_fill(AngleSlot *e, double a)
{
    e->a = a;
    e->c = cos(a);
    e->s = sin(a);
    e->used = 1;
}

static inline void cos_sin(int table, double a, double *c, double *s)
{
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    AngleSlot *e = &angle_slots[table][(bits ^ bits >> 29 ^ bits >> 41) % ANGLE_SLOTS];
    if (!e->used || memcmp(&e->a, &a, sizeof a) != 0)
        angle_fill(e, a);
    *c = e->c;
    *s = e->s;
}

static SphereParams sphere_params_of(const Prim *p);

static _Thread_local struct {
    float key[4];
    int used;
    SphereParams sp;
} last_params;

static void sphere_params_fill(const Prim *p, const float key[4])
{
    memcpy(last_params.key, key, sizeof last_params.key);
    last_params.sp = sphere_params_of(p);
    last_params.used = 1;
}

static inline const SphereParams *sphere_params(const Prim *p)
{
    float key[4] = { p->u.sphere.radius, p->u.sphere.zmin, p->u.sphere.zmax,
                     p->u.sphere.thetamax };
    if (!last_params.used || memcmp(last_params.key, key, sizeof key) != 0)
        sphere_params_fill(p, key);
    return &last_params.sp;
}

static SphereParams sphere_params_of(const Prim *p)
{
    SphereParams sp;
    sp.r = p->u.sphere.radius;
    sp.thetamax = p->u.sphere.thetamax * (TWO_PI / 360.0);
    if (sp.r != 0.0) {
        sp.phimin = asin(clamp1(p->u.sphere.zmin / sp.r));
        sp.phimax = asin(clamp1(p->u.sphere.zmax / sp.r));
    } else {
        sp.phimin = -TWO_PI / 4;
        sp.phimax = TWO_PI / 4;
    }
    return sp;
}

/* Does [lo, hi] contain a + 2 pi k for some integer k? */
static int contains_angle(double lo, double hi, double a)
{
    double k = ceil((lo - a) / TWO_PI);
    return a + k * TWO_PI <= hi;
}

static void interval_mul(double a0, double a1, double b0, double b1, double *lo, double *hi)
{
    double c[4] = { a0 * b0, a0 * b1, a1 * b0, a1 * b1 };
    *lo = *hi = c[0];
    for (int i = 1; i < 4; i++) {
        if (c[i] < *lo)
            *lo = c[i];
        if (c[i] > *hi)
            *hi = c[i];
    }
}

void prim_sphere_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    SphereParams sp = *sphere_params(pc->prim);
    double t0 = pc->u0 * sp.thetamax, t1 = pc->u1 * sp.thetamax;
    double p0 = sp.phimin + pc->v0 * (sp.phimax - sp.phimin);
    double p1 = sp.phimin + pc->v1 * (sp.phimax - sp.phimin);
    if (t0 > t1) { double x = t0; t0 = t1; t1 = x; }
    if (p0 > p1) { double x = p0; p0 = p1; p1 = x; }

    double cmin = fmin(cos(t0), cos(t1)), cmax = fmax(cos(t0), cos(t1));
    double smin = fmin(sin(t0), sin(t1)), smax = fmax(sin(t0), sin(t1));
    if (contains_angle(t0, t1, 0.0)) cmax = 1.0;
    if (contains_angle(t0, t1, TWO_PI / 2)) cmin = -1.0;
    if (contains_angle(t0, t1, TWO_PI / 4)) smax = 1.0;
    if (contains_angle(t0, t1, 3 * TWO_PI / 4)) smin = -1.0;
    double rmin = fmin(cos(p0), cos(p1));
    double rmax = (p0 <= 0.0 && p1 >= 0.0) ? 1.0 : fmax(cos(p0), cos(p1));

    double lo[3], hi[3];
    interval_mul(cmin, cmax, rmin, rmax, &lo[0], &hi[0]);
    interval_mul(smin, smax, rmin, rmax, &lo[1], &hi[1]);
    lo[2] = sin(p0);
    hi[2] = sin(p1);
    double pad = 1e-6 * fabs(sp.r);
    float box[2][3];
    for (int k = 0; k < 3; k++) {
        double a = lo[k] * sp.r, b = hi[k] * sp.r;
        box[0][k] = (float)(fmin(a, b) - pad);
        box[1][k] = (float)(fmax(a, b) + pad);
    }
    for (int k = 0; k < 3; k++) {
        bmin[k] = INFINITY;
        bmax[k] = -INFINITY;
    }
    for (int c = 0; c < 8; c++) {
        float q[3] = { box[c & 1][0], box[(c >> 1) & 1][1], box[(c >> 2) & 1][2] };
        prim_bound_add(pc->prim, q, bmin, bmax);
    }
}

void prim_sphere_eval_P(const Prim *p, float u, float v, float P[3])
{
    SphereParams sp = *sphere_params(p);
    double theta = u * sp.thetamax, phi = sp.phimin + v * (sp.phimax - sp.phimin);
    double ct, st, cp, sphi;
    cos_sin(0, theta, &ct, &st);
    cos_sin(1, phi, &cp, &sphi);
    P[0] = (float)(sp.r * ct * cp);
    P[1] = (float)(sp.r * st * cp);
    P[2] = (float)(sp.r * sphi);
}

void prim_sphere_eval(const Prim *p, float u, float v, PrimPoint *out)
{
    SphereParams sp = *sphere_params(p);
    double dphi = sp.phimax - sp.phimin;
    double theta = u * sp.thetamax, phi = sp.phimin + v * dphi;
    double ct, st, cp, sphi;
    cos_sin(0, theta, &ct, &st);
    cos_sin(1, phi, &cp, &sphi);
    double r = sp.r;
    out->P[0] = (float)(r * ct * cp);
    out->P[1] = (float)(r * st * cp);
    out->P[2] = (float)(r * sphi);
    out->dPdu[0] = (float)(-r * st * cp * sp.thetamax);
    out->dPdu[1] = (float)(r * ct * cp * sp.thetamax);
    out->dPdu[2] = 0.0f;
    out->dPdv[0] = (float)(-r * ct * sphi * dphi);
    out->dPdv[1] = (float)(-r * st * sphi * dphi);
    out->dPdv[2] = (float)(r * cp * dphi);
    /* dPdu x dPdv = r^2 cos(phi) thetamax dphi (ct cp, st cp, sphi): the
     * radial direction, signed by the parameter ranges' directions. */
    double sgn = ((sp.thetamax < 0) != (dphi < 0)) ? -1.0 : 1.0;
    out->Ng[0] = (float)(sgn * ct * cp);
    out->Ng[1] = (float)(sgn * st * cp);
    out->Ng[2] = (float)(sgn * sphi);
    for (int k = 0; k < 3; k++)
        out->N[k] = out->Ng[k];
    if (p->u.sphere.has_st)
        prim_corner_st(p->u.sphere.st, u, v, &out->s, &out->t);
    else
        out->s = u, out->t = v;
}
