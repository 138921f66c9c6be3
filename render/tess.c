/* tess.c: tessellation of scene primitives into world-space triangles.
 *
 * Every primitive is first evaluated on a regular (nu + 1) x (nv + 1) grid
 * of object-space points, which are carried to world space; each grid cell
 * then yields two triangles wound along u then v. The grid is sized so that
 * no point of a cell's triangles lies further than a chord error tol (object
 * space, from tess_tolerance) from the surface. Each PRIM_LIST row's
 * tess_<name>(prim, obj_to_world, index, tol, out) meets tol its own way:
 *   sphere  u sweeps theta over [0, thetamax], v sweeps phi over
 *           [asin(zmin/r), asin(zmax/r)] (RiSphere); the angular step is at
 *           most 2 sqrt(tol / r), so a cell's triangles sag below the
 *           sphere by at most r step^2 / 4 = tol. Pole rings collapse to one
 *           exact point and a full sweep reuses its first column, so the
 *           mesh has no cracks.
 *   patch   bilinear through its four corners; one cell when the corners are
 *           coplanar, otherwise k x k cells (k <= 64) for the twist h
 *           (p00 - p10 - p01 + p11, out of the plane of the diagonals, or
 *           of the largest corner triangle where the diagonals are nearly
 *           parallel; in double): a cell of a k x k grid leaves its two
 *           triangles by at most h / (4 k^2) <= tol.
 *   quadric the sweep about z at a step of at most 2 sqrt(tol / rho) for the
 *           largest profile radius rho (sagitta rho step^2 / 8 = tol / 2);
 *           the profile's quarters halved, down to 1/1024 of v, until each
 *           step's chord lies within tol / 2 of the profile at the step's
 *           middle, or one step where the profile is linear in v (disk,
 *           cylinder, cone, hyperboloid); a paraboloid's steps shorten only
 *           towards its apex.
 *   bicubic nu x nv cells from the Bezier control points' second
 *           differences, which bound the second derivatives (|P_uu| <= 6
 *           max |d2u C|, |P_vv| <= 6 max |d2v C|, |P_uv| <= 9 max |dudv C|):
 *           linear interpolation over a cell of hu x hv errs by at most
 *           (hu^2 |P_uu| + 2 hu hv |P_uv| + hv^2 |P_vv|) / 8, each term kept
 *           below tol / 3.
 *   curve   a segment straight across its width (one cell) and along it
 *           in steps h of t with h^2 |C''| / 8 <= tol (|C''| <= 6 x the
 *           largest second difference of its Bezier points), facing the
 *           camera position as the hider's ribbons do (or lying across its
 *           "N"); the rows carry the segment's own range of the curve's v.
 *   point   its disc, facing the camera position (or across its "N"), in n
 *           sectors whose rim sags r (1 - cos(pi / n)) <= tol below the
 *           circle (8 <= n <= 256).
 *   nurbs   per knot span, from its Bezier net's second differences (see
 *           tess_nurbs and prim_nurbs_lattice).
 *   subdiv  n x n cells, n the same for every face of a mesh so that
 *           shared edges get the same points: the tolerance is the whole
 *           mesh's, and n from its measured chord errors (subdiv.h). */
#include "tess.h"
#include "camera.h"
#include "nurbs.h"
#include "subdiv.h"

#include <math.h>
#include <string.h>
#include "../base/base.h"

enum { TESS_MAX_CELLS = 1024, TESS_PATCH_MAX = 64, TESS_BICUBIC_MAX = 128,
       TESS_PROFILE_DEPTH = 10, TESS_ERROR_SAMPLES = 64 };

/* The measured chord error of tess_scene's tol times this: a triangle's
 * centroid is not its furthest point from the surface (for a sphere's cell
 * it lies about 2/3 as far as the deepest one). */
#define TESS_ERROR_MARGIN 2.0

static void v_sub(const float a[3], const float b[3], float out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

static void v_cross(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static float v_dot(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Appends triangle (a, b, c) at parameters (ua, ub, uc) unless it is
 * degenerate or not finite. */
static int emit_tri(const float *a, const float *b, const float *c, const float *ua,
                    const float *ub, const float *uc, uint32_t prim, TessTriBuf *out)
{
    float e1[3], e2[3], n[3];
    v_sub(b, a, e1);
    v_sub(c, a, e2);
    v_cross(e1, e2, n);
    float n2 = v_dot(n, n);
    if (!(n2 > 0) || !isfinite(n2))
        return 0;
    for (int k = 0; k < 3; k++)
        if (!isfinite(a[k]) || !isfinite(b[k]) || !isfinite(c[k]))
            return 0;
    TessTri t;
    for (int k = 0; k < 3; k++) {
        t.p[0][k] = a[k];
        t.p[1][k] = b[k];
        t.p[2][k] = c[k];
    }
    for (int k = 0; k < 2; k++) {
        t.uv[0][k] = ua[k];
        t.uv[1][k] = ub[k];
        t.uv[2][k] = uc[k];
    }
    t.prim = prim;
    SL_PUSH(*out, t);
    return 1;
}

/* Triangulates a grid of (nu + 1) * (nv + 1) world points, u fastest, at
 * u = i / nu and v = vs[j] (j / nv without vs) of the primitive. */
static int emit_grid_rows(const float (*g)[3], int nu, int nv, const float *vs, uint32_t prim,
                          TessTriBuf *out)
{
    int count = 0;
    for (int j = 0; j < nv; j++) {
        for (int i = 0; i < nu; i++) {
            const float *p00 = g[j * (nu + 1) + i], *p10 = g[j * (nu + 1) + i + 1];
            const float *p01 = g[(j + 1) * (nu + 1) + i], *p11 = g[(j + 1) * (nu + 1) + i + 1];
            float u0 = (float)i / (float)nu, u1 = (float)(i + 1) / (float)nu;
            float v0 = vs ? vs[j] : (float)j / (float)nv;
            float v1 = vs ? vs[j + 1] : (float)(j + 1) / (float)nv;
            const float q00[2] = {u0, v0}, q10[2] = {u1, v0}, q01[2] = {u0, v1}, q11[2] = {u1, v1};
            count += emit_tri(p00, p10, p11, q00, q10, q11, prim, out);
            count += emit_tri(p00, p11, p01, q00, q11, q01, prim, out);
        }
    }
    return count;
}

static int emit_grid(const float (*g)[3], int nu, int nv, uint32_t prim, TessTriBuf *out)
{
    return emit_grid_rows(g, nu, nv, NULL, prim, out);
}

static int clamp_cells(double x)
{
    if (!(x >= 1))
        return 1;
    return x < TESS_MAX_CELLS ? (int)ceil(x) : TESS_MAX_CELLS;
}

static double clamp_unit(double x)
{
    return x < -1 ? -1 : x > 1 ? 1 : x;
}

static int tess_sphere(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                       TessTriBuf *out)
{
    double r = prim->u.sphere.radius;
    double thetamax = prim->u.sphere.thetamax;
    if (!(r != 0) || !isfinite(r) || !isfinite(thetamax) || !(thetamax != 0))
        return 0;
    thetamax = thetamax > 360 ? 360 : thetamax < -360 ? -360 : thetamax;
    double zlo = clamp_unit(prim->u.sphere.zmin / r), zhi = clamp_unit(prim->u.sphere.zmax / r);
    if (isnan(zlo) || isnan(zhi))
        return 0;
    double philo = asin(zlo), phihi = asin(zhi);
    double tmax = thetamax * (M_PI / 180);
    double step = 2 * sqrt(tol / fabs(r));
    int nu = clamp_cells(fabs(tmax) / step);
    int nv = clamp_cells(fabs(phihi - philo) / step);
    int full = fabs(thetamax) >= 360;
    float (*g)[3] = sl_malloc((size_t)(nu + 1) * (size_t)(nv + 1) * sizeof *g);
    for (int j = 0; j <= nv; j++) {
        double sphi, cphi;
        if (j == 0 || j == nv) {
            sphi = j == 0 ? zlo : zhi;
            cphi = sqrt(1 - sphi * sphi);
        } else {
            double phi = philo + (phihi - philo) * j / nv;
            sphi = sin(phi);
            cphi = cos(phi);
        }
        for (int i = 0; i <= nu; i++) {
            double th = (full && i == nu) ? 0 : tmax * i / nu;
            float p[3] = { (float)(r * cphi * cos(th)), (float)(r * cphi * sin(th)),
                           (float)(r * sphi) };
            mat4_point(m, p, g[j * (nu + 1) + i]);
        }
    }
    int count = emit_grid((const float (*)[3])g, nu, nv, index, out);
    sl_free(g);
    return count;
}

/* How far a bilinear patch's twist (p00 - p10 - p01 + p11) leaves the
 * plane of its corners, and in *diag its longer diagonal, in double so that
 * the rounding of coordinates far from the origin is not taken for a twist.
 * The plane's normal is the cross product of the diagonals; when they are
 * (nearly) parallel, as in a flat patch whose corners go round in order (a
 * bow tie), that product says nothing about the plane, and the normal of
 * the corner triangle of largest area is taken instead. */
static double patch_twist(const float (*P)[3], double *diag)
{
    double p[4][3], d1[3], d2[3], tw[3], n[3];
    for (int c = 0; c < 4; c++)
        for (int k = 0; k < 3; k++)
            p[c][k] = P[c][k];
    for (int k = 0; k < 3; k++) {
        d1[k] = p[3][k] - p[0][k];
        d2[k] = p[1][k] - p[2][k];
        tw[k] = (p[0][k] - p[1][k]) - (p[2][k] - p[3][k]);
    }
    n[0] = d1[1] * d2[2] - d1[2] * d2[1];
    n[1] = d1[2] * d2[0] - d1[0] * d2[2];
    n[2] = d1[0] * d2[1] - d1[1] * d2[0];
    double l1 = sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
    double l2 = sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]);
    double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    *diag = l1 > l2 ? l1 : l2;
    if (!(nl > 1e-3 * l1 * l2)) {
        /* each corner with its two neighbours along u and v */
        static const int tri[4][3] = { { 0, 1, 2 }, { 1, 3, 0 }, { 3, 2, 1 }, { 2, 0, 3 } };
        for (int c = 0; c < 4; c++) {
            const double *a = p[tri[c][0]], *b = p[tri[c][1]], *e = p[tri[c][2]];
            double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
            double v[3] = { e[0] - a[0], e[1] - a[1], e[2] - a[2] };
            double m[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                            u[0] * v[1] - u[1] * v[0] };
            double ml = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
            if (ml > nl) {
                nl = ml;
                memcpy(n, m, sizeof n);
            }
        }
    }
    if (!(nl > 0) || !isfinite(nl))
        return 0;
    return fabs(tw[0] * n[0] + tw[1] * n[1] + tw[2] * n[2]) / nl;
}

static int tess_patch(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                      TessTriBuf *out)
{
    const float (*P)[3] = prim->u.patch.P;
    double diag, h = patch_twist(P, &diag);
    int k = 1;
    if (h > 1e-6 * diag) {
        k = clamp_cells(sqrt(h / (4 * tol)));
        k = k > TESS_PATCH_MAX ? TESS_PATCH_MAX : k;
    }
    float (*g)[3] = sl_malloc((size_t)(k + 1) * (size_t)(k + 1) * sizeof *g);
    for (int j = 0; j <= k; j++) {
        float v = (float)j / (float)k;
        for (int i = 0; i <= k; i++) {
            float u = (float)i / (float)k, p[3];
            for (int c = 0; c < 3; c++)
                p[c] = (1 - u) * (1 - v) * P[0][c] + u * (1 - v) * P[1][c] +
                       (1 - u) * v * P[2][c] + u * v * P[3][c];
            mat4_point(m, p, g[j * (k + 1) + i]);
        }
    }
    int count = emit_grid((const float (*)[3])g, k, k, index, out);
    sl_free(g);
    return count;
}

/* Triangulates prim_eval over nu equal steps of u and the rows vs[0..nv]
 * of v (equal steps without vs). */
static int tess_eval_grid(const Prim *prim, const Mat4 *m, uint32_t index, int nu, int nv,
                          const float *vs, TessTriBuf *out)
{
    float (*g)[3] = sl_malloc((size_t)(nu + 1) * (size_t)(nv + 1) * sizeof *g);
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) {
            PrimPoint pt;
            prim_eval(prim, (float)i / (float)nu, vs ? vs[j] : (float)j / (float)nv, &pt);
            mat4_point(m, pt.P, g[j * (nu + 1) + i]);
        }
    int count = emit_grid_rows((const float (*)[3])g, nu, nv, vs, index, out);
    sl_free(g);
    return count;
}

static double dist3(const float a[3], const float b[3])
{
    double d0 = (double)a[0] - b[0], d1 = (double)a[1] - b[1], d2 = (double)a[2] - b[2];
    return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

typedef SL_BUF(float) TessRows;

/* Appends to rows the ends after v0 of the profile steps (u = 0) that
 * cover [v0, v1]: a step is halved while the profile at its middle lies
 * further than err from its chord's middle, down to 2^-TESS_PROFILE_DEPTH
 * of v. */
static void profile_rows(const Prim *prim, float v0, float v1, const float p0[3],
                         const float p1[3], double err, int depth, TessRows *rows)
{
    float vm = 0.5f * (v0 + v1);
    PrimPoint mid;
    prim_eval(prim, 0.0f, vm, &mid);
    float c[3] = { 0.5f * (p0[0] + p1[0]), 0.5f * (p0[1] + p1[1]), 0.5f * (p0[2] + p1[2]) };
    double d = dist3(c, mid.P);
    if (depth < TESS_PROFILE_DEPTH && !(d <= err)) {
        float q0[3], q1[3];
        memcpy(q0, p0, sizeof q0);
        memcpy(q1, p1, sizeof q1);
        profile_rows(prim, v0, vm, q0, mid.P, err, depth + 1, rows);
        profile_rows(prim, vm, v1, mid.P, q1, err, depth + 1, rows);
        return;
    }
    SL_PUSH(*rows, v1);
}

static int tess_quadric(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                        TessTriBuf *out)
{
    double rho = 0;
    for (int j = 0; j <= 32; j++) {
        PrimPoint pt;
        prim_eval(prim, 0.0f, (float)j / 32.0f, &pt);
        double r = hypot((double)pt.P[0], (double)pt.P[1]);
        rho = r > rho ? r : rho;
    }
    if (!isfinite(rho))
        return 0;
    double tmax = fabs((double)prim->u.quadric.thetamax) * (M_PI / 180);
    int nu = rho > 0 ? clamp_cells(tmax / (2 * sqrt(tol / rho))) : 1;
    /* the profile's rows: one step when it is linear in v (within tol / 2
     * at eighths), else its quarters, each halved as its chords need */
    PrimPoint e0, e1;
    prim_eval(prim, 0.0f, 0.0f, &e0);
    prim_eval(prim, 0.0f, 1.0f, &e1);
    int linear = 1;
    for (int k = 1; k < 8 && linear; k++) {
        PrimPoint pt;
        float t = (float)k / 8.0f, c[3];
        prim_eval(prim, 0.0f, t, &pt);
        for (int a = 0; a < 3; a++)
            c[a] = e0.P[a] + t * (e1.P[a] - e0.P[a]);
        linear = dist3(c, pt.P) <= 0.5 * tol;
    }
    TessRows rows = { 0 };
    SL_PUSH(rows, 0.0f);
    if (linear)
        SL_PUSH(rows, 1.0f);
    for (int q = 0; q < 4 && !linear; q++) {
        PrimPoint a, b;
        prim_eval(prim, 0.0f, (float)q / 4.0f, &a);
        prim_eval(prim, 0.0f, (float)(q + 1) / 4.0f, &b);
        profile_rows(prim, (float)q / 4.0f, (float)(q + 1) / 4.0f, a.P, b.P, 0.5 * tol, 2, &rows);
    }
    int count = tess_eval_grid(prim, m, index, nu, rows.len - 1, rows.data, out);
    SL_BUF_FREE(rows);
    return count;
}

static int tess_bicubic(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                        TessTriBuf *out)
{
    const float (*C)[3] = prim->u.bicubic.P;
    double duu = 0, dvv = 0, duv = 0;
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double a[3] = { 0, 0, 0 }, b[3] = { 0, 0, 0 }, c[3] = { 0, 0, 0 };
            for (int k = 0; k < 3; k++) {
                const double p = C[j * 4 + i][k];
                if (i < 2)
                    a[k] = C[j * 4 + i + 2][k] - 2.0 * C[j * 4 + i + 1][k] + p;
                if (j < 2)
                    b[k] = C[(j + 2) * 4 + i][k] - 2.0 * C[(j + 1) * 4 + i][k] + p;
                if (i < 3 && j < 3)
                    c[k] = C[(j + 1) * 4 + i + 1][k] - C[(j + 1) * 4 + i][k] - C[j * 4 + i + 1][k] + p;
            }
            duu = fmax(duu, sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
            dvv = fmax(dvv, sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
            duv = fmax(duv, sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
        }
    double Muu = 6 * duu, Mvv = 6 * dvv, Muv = 9 * duv;
    double fu = sqrt(3 * Muu / (8 * tol)), fv = sqrt(3 * Mvv / (8 * tol));
    fu = fu > 1 ? fu : 1;
    fv = fv > 1 ? fv : 1;
    double need = 3 * Muv / (4 * tol);      /* nu nv >= need keeps the mixed term */
    if (fu * fv < need) {
        double s = sqrt(need / (fu * fv));
        fu *= s;
        fv *= s;
    }
    if (!isfinite(fu) || !isfinite(fv))
        return 0;
    int nu = clamp_cells(fu), nv = clamp_cells(fv);
    nu = nu > TESS_BICUBIC_MAX ? TESS_BICUBIC_MAX : nu;
    nv = nv > TESS_BICUBIC_MAX ? TESS_BICUBIC_MAX : nv;
    return tess_eval_grid(prim, m, index, nu, nv, NULL, out);
}

static int tess_curve(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                      TessTriBuf *out)
{
    const float (*cv)[3] = prim->u.curve.cv;
    double d2 = 0;
    for (int i = 0; i < 2; i++) {
        double s = 0;
        for (int k = 0; k < 3; k++) {
            double d = (double)cv[i + 2][k] - 2.0 * cv[i + 1][k] + cv[i][k];
            s += d * d;
        }
        d2 = fmax(d2, sqrt(s));
    }
    double f = sqrt(6 * d2 / (8 * tol));
    if (!isfinite(f))
        return 0;
    int nv = clamp_cells(f);
    nv = nv > TESS_BICUBIC_MAX ? TESS_BICUBIC_MAX : nv;
    float *vs = sl_malloc(sizeof(float) * (size_t)(nv + 1));
    float v0 = prim->u.curve.v0, v1 = prim->u.curve.v1;
    for (int j = 0; j <= nv; j++)
        vs[j] = j == nv ? v1 : v0 + (v1 - v0) * (float)j / (float)nv;
    int count = tess_eval_grid(prim, m, index, 1, nv, vs, out);
    sl_free(vs);
    return count;
}

/* A NURBS patch on the lattice prim_nurbs_lattice gives for tol (each
 * knot span's Bezier net sized by its second differences); under trim
 * curves, the triangles whose centres the trim drops are left out, so a
 * trimmed edge is exact to a cell. */
static int tess_nurbs(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                      TessTriBuf *out)
{
    float *us, *vs;
    int nu, nv;
    if (prim_nurbs_lattice(prim, tol, &us, &nu, &vs, &nv) < 0)
        return 0;
    float (*g)[3] = sl_malloc((size_t)nu * (size_t)nv * sizeof *g);
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            PrimPoint pt;
            prim_eval(prim, us[i], vs[j], &pt);
            mat4_point(m, pt.P, g[j * nu + i]);
        }
    int count = 0, trim = nurbs_trimmed(prim);
    for (int j = 0; j + 1 < nv; j++)
        for (int i = 0; i + 1 < nu; i++) {
            const float q00[2] = {us[i], vs[j]}, q10[2] = {us[i + 1], vs[j]};
            const float q01[2] = {us[i], vs[j + 1]}, q11[2] = {us[i + 1], vs[j + 1]};
            const float *p00 = g[j * nu + i], *p10 = g[j * nu + i + 1];
            const float *p01 = g[(j + 1) * nu + i], *p11 = g[(j + 1) * nu + i + 1];
            if (!trim || nurbs_trim_keep(prim, (us[i] + 2 * us[i + 1]) / 3,
                                         (2 * vs[j] + vs[j + 1]) / 3))
                count += emit_tri(p00, p10, p11, q00, q10, q11, index, out);
            if (!trim || nurbs_trim_keep(prim, (2 * us[i] + us[i + 1]) / 3,
                                         (vs[j] + 2 * vs[j + 1]) / 3))
                count += emit_tri(p00, p11, p01, q00, q11, q01, index, out);
        }
    sl_free(g);
    sl_free(us);
    sl_free(vs);
    return count;
}

static int tess_point(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                      TessTriBuf *out)
{
    double r = fabs((double)prim->u.point.radius);
    double f = M_PI * sqrt(r / (2 * tol));
    if (!isfinite(f))
        return 0;
    int n = clamp_cells(f);
    n = n < 8 ? 8 : n > 256 ? 256 : n;
    return tess_eval_grid(prim, m, index, n, 1, NULL, out);
}

/* A face of a subdivision mesh on its mesh's grid for tol (subdiv.h). */
static int tess_subdiv(const Prim *prim, const Mat4 *m, uint32_t index, double tol,
                       TessTriBuf *out)
{
    int n = subdiv_tess_cells(prim, tol);
    return tess_eval_grid(prim, m, index, n, n, NULL, out);
}

int tess_prim(const Prim *prim, const Mat4 *obj_to_world, uint32_t prim_index, double tol,
              TessTriBuf *out)
{
    if (!(tol > 0) || !isfinite(tol))
        return 0;
    switch (prim->type) {
#define PRIM_TESS_ROW(E, name) case PRIM_##E: return tess_##name(prim, obj_to_world, prim_index, tol, out);
    PRIM_LIST(PRIM_TESS_ROW)
#undef PRIM_TESS_ROW
    case PRIM_COUNT: break;
    }
    return 0;
}

/* The longest image of an object axis: object lengths times at most this
 * (exactly, for rotations and uniform or axis-aligned scales). */
static double axis_scale(const Mat4 *m)
{
    double scale = 0;
    for (int r = 0; r < 3; r++) {
        const float *a = m->m[r];
        double l = sqrt((double)a[0] * a[0] + (double)a[1] * a[1] + (double)a[2] * a[2]);
        scale = l > scale ? l : scale;
    }
    return scale;
}

/* The chord error of a primitive's n triangles as measured: the largest
 * distance between a triangle's centroid and the surface at the centroid's
 * (u, v), over at most TESS_ERROR_SAMPLES triangles spread over them (0 for
 * flat ones). */
static double chord_error(const Prim *prim, const Mat4 *m, const TessTri *t, int n)
{
    int step = n > TESS_ERROR_SAMPLES ? n / TESS_ERROR_SAMPLES : 1;
    double worst = 0;
    for (int i = 0; i < n; i += step) {
        float c[3], q[3];
        for (int k = 0; k < 3; k++)
            c[k] = (t[i].p[0][k] + t[i].p[1][k] + t[i].p[2][k]) / 3;
        PrimPoint pt;
        prim_eval(prim, (t[i].uv[0][0] + t[i].uv[1][0] + t[i].uv[2][0]) / 3,
                  (t[i].uv[0][1] + t[i].uv[1][1] + t[i].uv[2][1]) / 3, &pt);
        mat4_point(m, pt.P, q);
        double d = dist3(c, q);
        worst = d > worst ? d : worst;
    }
    return worst;
}

void tess_view(const Options *opt, TessView *view)
{
    Camera cam;
    cam_init(&cam, opt);
    double px = fmin(((double)cam.r - cam.l) / cam.xres, ((double)cam.t - cam.b) / cam.yres);
    view->perspective = cam.proj == PROJ_PERSPECTIVE;
    view->pixel = (float)(view->perspective ? px * cam.tanhalf : px);
}

double tess_tolerance(const Prim *prim, const TessView *view)
{
    float lo[3], hi[3];
    PrimPiece whole = prim_piece_whole(prim);
    if (prim->type == PRIM_SUBDIV)
        subdiv_mesh_bound(prim, lo, hi);   /* one tolerance for the whole mesh */
    else
        prim_bound(&whole, lo, hi);
    double size = 0, d2 = 0;
    for (int k = 0; k < 3; k++) {
        double e = 0.5 * ((double)hi[k] - lo[k]);
        size = e > size ? e : size;
        double gap = lo[k] > 0 ? lo[k] : hi[k] < 0 ? -hi[k] : 0;
        d2 += gap * gap;
    }
    double scale = axis_scale(&prim->obj_to_camera);
    if (!(size > 0) || !isfinite(size) || !(scale > 0) || !isfinite(scale) || !isfinite(d2))
        return 0;
    double pixel = view->perspective ? view->pixel * sqrt(d2) : view->pixel;
    double tol = TESS_PIXEL_ERROR * pixel;
    tol = tol < TESS_REL_MIN * size ? TESS_REL_MIN * size : tol;
    tol = tol > TESS_REL_MAX * size ? TESS_REL_MAX * size : tol;
    return tol / scale;
}

int tess_scene(const Scene *scene, const Mat4 *camera_to_world, TessTriBuf *out, float *tol)
{
    TessView view;
    tess_view(&scene->opt, &view);
    /* the chord errors are measured where the triangles are and kept in
     * camera-space lengths, as rays measure them */
    Mat4 to_camera = mat4_identity();
    mat4_invert(*camera_to_world, &to_camera);
    double unit = axis_scale(&to_camera);
    int count = 0;
    for (int i = 0; i < scene->prims.len; i++) {
        const Prim *prim = &scene->prims.data[i];
        if (tol)
            tol[i] = 0;
        const Attributes *at = prim->attr;
        if (!at || !(at->visible_trace || at->transmission != TRANSMIT_TRANSPARENT))
            continue;
        Mat4 m = mat4_mul(prim->obj_to_camera, *camera_to_world);
        int first = out->len;
        int n = tess_prim(prim, &m, (uint32_t)i, tess_tolerance(prim, &view), out);
        count += n;
        if (tol)
            tol[i] = (float)(TESS_ERROR_MARGIN * chord_error(prim, &m, out->data + first, n) * unit);
    }
    return count;
}
