/* ri_geom.c: the RenderMan C API's geometric primitives (include/ri.h):
 * polygons, patches, NURBS and trim curves, subdivision meshes, quadrics,
 * blobbies, curves, points, Geometry and procedurals. Each call pushes
 * the positional values of its RIB request and the sizes of its storage
 * classes (RISpec 3.2 section 5: uniform per face or patch, varying per
 * corner or segment end, vertex per control point, facevarying per face
 * corner), which count its parameter list's values; render/ri.c plays or
 * writes the request. Counts that cannot be (negative, indices below 0,
 * NULL arrays) are errors of the call, before anything is read past them. */
#include <stdint.h>
#include <string.h>
#include "ri_private.h"

/* ---- requests: primitives --------------------------------------------- */

/* The sum of c[0..n), each at least `least`, or -1 after an error naming
 * `what`. */
static long ri_sum(const RtInt *c, long n, int least, const char *what)
{
    long sum = 0;
    if (n > 0 && !c) {
        ri_error(RIE_MISSINGDATA, "no %s", what);
        return -1;
    }
    for (long i = 0; i < n; i++) {
        if (c[i] < least) {
            ri_error(RIE_RANGE, "%s[%ld] is %d (at least %d)", what, i, (int)c[i], least);
            return -1;
        }
        sum += c[i];
        if (sum > (1L << 28)) {
            ri_error(RIE_LIMIT, "the %s add up to more than %ld", what, 1L << 28);
            return -1;
        }
    }
    return sum;
}

/* One more than the largest of the n indices v (the vertices they need),
 * or -1 after an error. */
static long ri_points_needed(const RtInt *v, long n)
{
    long most = -1;
    if (n > 0 && !v) {
        ri_error(RIE_MISSINGDATA, "no vertices");
        return -1;
    }
    for (long i = 0; i < n; i++) {
        if (v[i] < 0) {
            ri_error(RIE_RANGE, "vertices[%ld] is %d", i, (int)v[i]);
            return -1;
        }
        if (v[i] > most)
            most = v[i];
    }
    return most + 1;
}

static int ri_count_ok(long n, const char *what)
{
    if (n < 0 || n > (1L << 28)) {
        ri_error(RIE_RANGE, "%s is %ld", what, n);
        return 0;
    }
    return 1;
}

/* A primitive: its positional values are pushed; then its parameters. */
static void ri_prim(const char *request, RiSizes sz, RtInt n, RtToken tokens[],
                    RtPointer parms[])
{
    if (!ri_in_error())
        ri_params(&sz, n, tokens, parms);
    ri_play(request);
}

static const RiSizes ri_quadric = {1, 4, 4, 4};

RtVoid RiPolygonV(RtInt nvertices, RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPolygon") < 0 || !ri_count_ok(nvertices, "nvertices"))
        return;
    RiSizes sz = {1, nvertices, nvertices, nvertices};
    ri_prim("Polygon", sz, n, tokens, parms);
}

RtVoid RiPolygon(RtInt nvertices, ...)
{
    RI_VARARGS(nvertices, l);
    RiPolygonV(nvertices, l.n, l.tokens, l.parms);
}

RtVoid RiGeneralPolygonV(RtInt nloops, RtInt nvertices[], RtInt n, RtToken tokens[],
                         RtPointer parms[])
{
    if (ri_enter("RiGeneralPolygon") < 0 || !ri_count_ok(nloops, "nloops"))
        return;
    long nv = ri_sum(nvertices, nloops, 0, "nvertices");
    if (nv < 0)
        return;
    ri_ints(nvertices, nloops);
    RiSizes sz = {1, nv, nv, nv};
    ri_prim("GeneralPolygon", sz, n, tokens, parms);
}

RtVoid RiGeneralPolygon(RtInt nloops, RtInt nvertices[], ...)
{
    RI_VARARGS(nvertices, l);
    RiGeneralPolygonV(nloops, nvertices, l.n, l.tokens, l.parms);
}

RtVoid RiPointsPolygonsV(RtInt npolys, RtInt nvertices[], RtInt vertices[], RtInt n,
                         RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPointsPolygons") < 0 || !ri_count_ok(npolys, "npolys"))
        return;
    long nv = ri_sum(nvertices, npolys, 0, "nvertices");
    long np = nv < 0 ? -1 : ri_points_needed(vertices, nv);
    if (np < 0)
        return;
    ri_ints(nvertices, npolys);
    ri_ints(vertices, nv);
    RiSizes sz = {npolys, np, np, nv};
    ri_prim("PointsPolygons", sz, n, tokens, parms);
}

RtVoid RiPointsPolygons(RtInt npolys, RtInt nvertices[], RtInt vertices[], ...)
{
    RI_VARARGS(vertices, l);
    RiPointsPolygonsV(npolys, nvertices, vertices, l.n, l.tokens, l.parms);
}

RtVoid RiPointsGeneralPolygonsV(RtInt npolys, RtInt nloops[], RtInt nvertices[],
                                RtInt vertices[], RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPointsGeneralPolygons") < 0 || !ri_count_ok(npolys, "npolys"))
        return;
    long nl = ri_sum(nloops, npolys, 0, "nloops");
    long nv = nl < 0 ? -1 : ri_sum(nvertices, nl, 0, "nvertices");
    long np = nv < 0 ? -1 : ri_points_needed(vertices, nv);
    if (np < 0)
        return;
    ri_ints(nloops, npolys);
    ri_ints(nvertices, nl);
    ri_ints(vertices, nv);
    RiSizes sz = {npolys, np, np, nv};
    ri_prim("PointsGeneralPolygons", sz, n, tokens, parms);
}

RtVoid RiPointsGeneralPolygons(RtInt npolys, RtInt nloops[], RtInt nvertices[],
                               RtInt vertices[], ...)
{
    RI_VARARGS(vertices, l);
    RiPointsGeneralPolygonsV(npolys, nloops, nvertices, vertices, l.n, l.tokens, l.parms);
}

RtBasis RiBezierBasis = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
RtBasis RiBSplineBasis = {{-1 / 6.f, 3 / 6.f, -3 / 6.f, 1 / 6.f}, {3 / 6.f, -6 / 6.f, 3 / 6.f, 0},
                          {-3 / 6.f, 0, 3 / 6.f, 0}, {1 / 6.f, 4 / 6.f, 1 / 6.f, 0}};
RtBasis RiCatmullRomBasis = {{-0.5f, 1.5f, -1.5f, 0.5f}, {1, -2.5f, 2, -0.5f},
                             {-0.5f, 0, 0.5f, 0}, {0, 1, 0, 0}};
RtBasis RiHermiteBasis = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}};
RtBasis RiPowerBasis = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

/* A standard basis by its RIB name, any other as its 16 numbers. */
static void ri_basis(RtBasis b)
{
    static const struct { RtFloat (*m)[4]; const char *name; } named[] = {
        {RiBezierBasis, "bezier"}, {RiBSplineBasis, "b-spline"},
        {RiCatmullRomBasis, "catmull-rom"}, {RiHermiteBasis, "hermite"},
        {RiPowerBasis, "power"},
    };
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
        if (b == named[i].m || memcmp(b, named[i].m, sizeof(RtBasis)) == 0) {
            ri_str(named[i].name);
            return;
        }
    ri_floats(&b[0][0], 16);
}

RtVoid RiBasis(RtBasis ubasis, RtInt ustep, RtBasis vbasis, RtInt vstep)
{
    if (ri_enter("RiBasis") < 0)
        return;
    if (!ubasis || !vbasis) {
        ri_error(RIE_MISSINGDATA, "no basis matrix");
        return;
    }
    ri_basis(ubasis);
    ri_num((float)ustep);
    ri_basis(vbasis);
    ri_num((float)vstep);
    if (ustep >= 1 && ustep <= 4 && vstep >= 1 && vstep <= 4)
        ri_set_steps(ustep, vstep);
    ri_play("Basis");
}

static int ri_is(const char *s, const char *word) { return s && strcmp(s, word) == 0; }

RtVoid RiPatchV(RtToken type, RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPatch") < 0)
        return;
    ri_str(type);
    RiSizes sz = {1, 4, ri_is(type, RI_BICUBIC) ? 16 : 4, 4};
    ri_prim("Patch", sz, n, tokens, parms);
}

RtVoid RiPatch(RtToken type, ...)
{
    RI_VARARGS(type, l);
    RiPatchV(type, l.n, l.tokens, l.parms);
}

/* Patches or segments along one direction of a mesh of n vertices, and
 * the varying values along it. */
static void ri_mesh_dir(int bicubic, long n, int periodic, int step, long *patches,
                        long *varying)
{
    if (!bicubic) {
        *patches = periodic ? n : n - 1;
        *varying = n;
    } else {
        *patches = periodic ? n / step : (n - 4) / step + 1;
        *varying = periodic ? *patches : *patches + 1;
    }
    if (*patches < 0)
        *patches = 0;
    if (*varying < 0)
        *varying = 0;
}

RtVoid RiPatchMeshV(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, RtInt n,
                    RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPatchMesh") < 0 || !ri_count_ok(nu, "nu") || !ri_count_ok(nv, "nv"))
        return;
    if ((long)nu * nv > (1L << 28)) {
        ri_error(RIE_LIMIT, "%d x %d vertices", (int)nu, (int)nv);
        return;
    }
    int step[2];
    ri_steps(step);
    int bicubic = ri_is(type, RI_BICUBIC);
    long pu, pv, vu, vv;
    ri_mesh_dir(bicubic, nu, ri_is(uwrap, RI_PERIODIC), step[0], &pu, &vu);
    ri_mesh_dir(bicubic, nv, ri_is(vwrap, RI_PERIODIC), step[1], &pv, &vv);
    ri_str(type);
    ri_num((float)nu);
    ri_str(uwrap);
    ri_num((float)nv);
    ri_str(vwrap);
    RiSizes sz = {pu * pv, vu * vv, (long)nu * nv, vu * vv};
    ri_prim("PatchMesh", sz, n, tokens, parms);
}

RtVoid RiPatchMesh(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, ...)
{
    RI_VARARGS(vwrap, l);
    RiPatchMeshV(type, nu, uwrap, nv, vwrap, l.n, l.tokens, l.parms);
}

RtVoid RiNuPatchV(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax,
                  RtInt nv, RtInt vorder, RtFloat vknot[], RtFloat vmin, RtFloat vmax,
                  RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiNuPatch") < 0)
        return;
    if (nu < 1 || nv < 1 || uorder < 1 || vorder < 1 || uorder > nu || vorder > nv ||
        (long)nu * nv > (1L << 28)) {
        ri_error(RIE_RANGE, "%d x %d vertices of order %d x %d", (int)nu, (int)nv,
                 (int)uorder, (int)vorder);
        return;
    }
    if (!uknot || !vknot) {
        ri_error(RIE_MISSINGDATA, "no knots");
        return;
    }
    ri_num((float)nu);
    ri_num((float)uorder);
    ri_floats(uknot, nu + uorder);
    ri_num(umin);
    ri_num(umax);
    ri_num((float)nv);
    ri_num((float)vorder);
    ri_floats(vknot, nv + vorder);
    ri_num(vmin);
    ri_num(vmax);
    long var = (long)(nu - uorder + 2) * (nv - vorder + 2);
    RiSizes sz = {(long)(nu - uorder + 1) * (nv - vorder + 1), var, (long)nu * nv, var};
    ri_prim("NuPatch", sz, n, tokens, parms);
}

RtVoid RiNuPatch(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax,
                 RtInt nv, RtInt vorder, RtFloat vknot[], RtFloat vmin, RtFloat vmax, ...)
{
    RI_VARARGS(vmax, l);
    RiNuPatchV(nu, uorder, uknot, umin, umax, nv, vorder, vknot, vmin, vmax, l.n, l.tokens,
               l.parms);
}

RtVoid RiTrimCurve(RtInt nloops, RtInt ncurves[], RtInt order[], RtFloat knot[],
                   RtFloat min[], RtFloat max[], RtInt n[], RtFloat u[], RtFloat v[],
                   RtFloat w[])
{
    if (ri_enter("RiTrimCurve") < 0 || !ri_count_ok(nloops, "nloops"))
        return;
    long nc = ri_sum(ncurves, nloops, 1, "ncurves");
    long np = nc < 0 ? -1 : ri_sum(n, nc, 1, "n");
    long no = np < 0 ? -1 : ri_sum(order, nc, 1, "order");
    if (no < 0)
        return;
    ri_ints(ncurves, nloops);
    ri_ints(order, nc);
    ri_floats(knot, np + no);
    ri_floats(min, nc);
    ri_floats(max, nc);
    ri_ints(n, nc);
    ri_floats(u, np);
    ri_floats(v, np);
    ri_floats(w, np);
    ri_play("TrimCurve");
}

RtVoid RiSubdivisionMeshV(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[],
                          RtInt ntags, RtToken tags[], RtInt nargs[], RtInt intargs[],
                          RtFloat floatargs[], RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiSubdivisionMesh") < 0 || !ri_count_ok(nfaces, "nfaces") ||
        !ri_count_ok(ntags, "ntags"))
        return;
    long nv = ri_sum(nvertices, nfaces, 0, "nvertices");
    long np = nv < 0 ? -1 : ri_points_needed(vertices, nv);
    if (np < 0)
        return;
    long ni = 0, nf = 0;
    if (ri_missing(nargs, 2L * ntags))
        return;
    for (RtInt i = 0; i < ntags; i++) {
        if (nargs[2 * i] < 0 || nargs[2 * i + 1] < 0) {
            ri_error(RIE_RANGE, "nargs of tag %d are %d %d", (int)i, (int)nargs[2 * i],
                     (int)nargs[2 * i + 1]);
            return;
        }
        ni += nargs[2 * i];
        nf += nargs[2 * i + 1];
    }
    ri_str(scheme);
    ri_ints(nvertices, nfaces);
    ri_ints(vertices, nv);
    ri_strs(tags, ntags);
    ri_ints(nargs, 2L * ntags);
    ri_ints(intargs, ni);
    ri_floats(floatargs, nf);
    RiSizes sz = {nfaces, np, np, nv};
    ri_prim("SubdivisionMesh", sz, n, tokens, parms);
}

RtVoid RiSubdivisionMesh(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[],
                         RtInt ntags, RtToken tags[], RtInt nargs[], RtInt intargs[],
                         RtFloat floatargs[], ...)
{
    RI_VARARGS(floatargs, l);
    RiSubdivisionMeshV(scheme, nfaces, nvertices, vertices, ntags, tags, nargs, intargs,
                       floatargs, l.n, l.tokens, l.parms);
}

/* A quadric: its k numbers, then its parameters. */
static void ri_quadric_req(const char *call, const char *request, const float *v, int k,
                           RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter(call) < 0)
        return;
    for (int i = 0; i < k; i++)
        ri_num(v[i]);
    ri_prim(request, ri_quadric, n, tokens, parms);
}

RtVoid RiSphereV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n,
                 RtToken tokens[], RtPointer parms[])
{
    float v[4] = {radius, zmin, zmax, thetamax};
    ri_quadric_req("RiSphere", "Sphere", v, 4, n, tokens, parms);
}

RtVoid RiSphere(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiSphereV(radius, zmin, zmax, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiConeV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[],
               RtPointer parms[])
{
    float v[3] = {height, radius, thetamax};
    ri_quadric_req("RiCone", "Cone", v, 3, n, tokens, parms);
}

RtVoid RiCone(RtFloat height, RtFloat radius, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiConeV(height, radius, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiCylinderV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n,
                   RtToken tokens[], RtPointer parms[])
{
    float v[4] = {radius, zmin, zmax, thetamax};
    ri_quadric_req("RiCylinder", "Cylinder", v, 4, n, tokens, parms);
}

RtVoid RiCylinder(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiCylinderV(radius, zmin, zmax, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiHyperboloidV(RtPoint point1, RtPoint point2, RtFloat thetamax, RtInt n,
                      RtToken tokens[], RtPointer parms[])
{
    float v[7] = {point1[0], point1[1], point1[2], point2[0], point2[1], point2[2], thetamax};
    ri_quadric_req("RiHyperboloid", "Hyperboloid", v, 7, n, tokens, parms);
}

RtVoid RiHyperboloid(RtPoint point1, RtPoint point2, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiHyperboloidV(point1, point2, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiParaboloidV(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n,
                     RtToken tokens[], RtPointer parms[])
{
    float v[4] = {rmax, zmin, zmax, thetamax};
    ri_quadric_req("RiParaboloid", "Paraboloid", v, 4, n, tokens, parms);
}

RtVoid RiParaboloid(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiParaboloidV(rmax, zmin, zmax, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiDiskV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[],
               RtPointer parms[])
{
    float v[3] = {height, radius, thetamax};
    ri_quadric_req("RiDisk", "Disk", v, 3, n, tokens, parms);
}

RtVoid RiDisk(RtFloat height, RtFloat radius, RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiDiskV(height, radius, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiTorusV(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax,
                RtFloat thetamax, RtInt n, RtToken tokens[], RtPointer parms[])
{
    float v[5] = {majorradius, minorradius, phimin, phimax, thetamax};
    ri_quadric_req("RiTorus", "Torus", v, 5, n, tokens, parms);
}

RtVoid RiTorus(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax,
               RtFloat thetamax, ...)
{
    RI_VARARGS(thetamax, l);
    RiTorusV(majorradius, minorradius, phimin, phimax, thetamax, l.n, l.tokens, l.parms);
}

RtVoid RiBlobbyV(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[],
                 RtInt nstr, RtToken str[], RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiBlobby") < 0 || !ri_count_ok(nleaf, "nleaf") ||
        !ri_count_ok(ncode, "ncode") || !ri_count_ok(nflt, "nflt") || !ri_count_ok(nstr, "nstr"))
        return;
    ri_num((float)nleaf);
    ri_ints(code, ncode);
    ri_floats(flt, nflt);
    ri_strs(str, nstr);
    RiSizes sz = {1, nleaf, nleaf, nleaf};
    ri_prim("Blobby", sz, n, tokens, parms);
}

RtVoid RiBlobby(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[],
                RtInt nstr, RtToken str[], ...)
{
    RI_VARARGS(str, l);
    RiBlobbyV(nleaf, ncode, code, nflt, flt, nstr, str, l.n, l.tokens, l.parms);
}

RtVoid RiCurvesV(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, RtInt n,
                 RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiCurves") < 0 || !ri_count_ok(ncurves, "ncurves"))
        return;
    int cubic = ri_is(type, RI_CUBIC), periodic = ri_is(wrap, RI_PERIODIC);
    long nv = ri_sum(nvertices, ncurves, cubic ? 4 : 2, "nvertices");
    if (nv < 0)
        return;
    int step[2];
    ri_steps(step);
    long varying = 0;
    for (RtInt i = 0; i < ncurves; i++) {
        long segs, vary;
        ri_mesh_dir(cubic, nvertices[i], periodic, step[1], &segs, &vary);
        varying += vary;
    }
    ri_str(type);
    ri_ints(nvertices, ncurves);
    ri_str(wrap);
    RiSizes sz = {ncurves, varying, nv, varying};
    ri_prim("Curves", sz, n, tokens, parms);
}

RtVoid RiCurves(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, ...)
{
    RI_VARARGS(wrap, l);
    RiCurvesV(type, ncurves, nvertices, wrap, l.n, l.tokens, l.parms);
}

RtVoid RiPointsV(RtInt npoints, RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiPoints") < 0 || !ri_count_ok(npoints, "npoints"))
        return;
    RiSizes sz = {1, npoints, npoints, npoints};
    ri_prim("Points", sz, n, tokens, parms);
}

RtVoid RiPoints(RtInt npoints, ...)
{
    RI_VARARGS(npoints, l);
    RiPointsV(npoints, l.n, l.tokens, l.parms);
}

RtVoid RiGeometryV(RtToken type, RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiGeometry") < 0)
        return;
    ri_str(type);
    ri_prim("Geometry", ri_one, n, tokens, parms);
}

RtVoid RiGeometry(RtToken type, ...)
{
    RI_VARARGS(type, l);
    RiGeometryV(type, l.n, l.tokens, l.parms);
}

/* The three procedurals RIB names; they are never called, only compared. */
RtVoid RiProcDelayedReadArchive(RtPointer data, RtFloat detail) {}
RtVoid RiProcRunProgram(RtPointer data, RtFloat detail) {}
RtVoid RiProcDynamicLoad(RtPointer data, RtFloat detail) {}

/* A RIB-named procedural is a Procedural request; the program's own
 * function is called at once, inside an attribute block, with the
 * largest detail, and what it makes is part of the scene (or the RIB). */
RtVoid RiProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc,
                    RtProcFreeFunc freefunc)
{
    if (ri_enter("RiProcedural") < 0)
        return;
    if (!subdivfunc || !bound) {
        ri_error(RIE_MISSINGDATA, "needs a bound and a subdivision function");
        return;
    }
    const char *kind = subdivfunc == RiProcDelayedReadArchive ? "DelayedReadArchive"
                       : subdivfunc == RiProcRunProgram      ? "RunProgram"
                       : subdivfunc == RiProcDynamicLoad     ? "DynamicLoad"
                                                             : NULL;
    if (kind) {
        if (!data) {
            ri_error(RIE_MISSINGDATA, "\"%s\" needs its strings", kind);
            return;
        }
        ri_str(kind);
        ri_strs(data, subdivfunc == RiProcDelayedReadArchive ? 1 : 2);
        ri_floats(bound, 6);
        ri_play("Procedural");
    } else {
        RiAttributeBegin();
        subdivfunc(data, RI_INFINITY);
        RiAttributeEnd();
    }
    if (freefunc)
        freefunc(data);
}
