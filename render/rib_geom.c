/* rib_geom.c: the RIB requests that make primitives: the quadrics,
 * Polygon, GeneralPolygon, PointsPolygons and PointsGeneralPolygons
 * (vertex data checked against float-safe range, polygons cut into
 * patches, concave ones and those with holes by ear clipping), Basis, and
 * Patch and PatchMesh (bicubic patches converted to Bezier form). rib.c's
 * table dispatches to the handlers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "rib_private.h"
#include "primvar.h"
#include "teapot.h"

/* ---- requests: geometry ---------------------------------------------- */

static void rib_quadric_texcoords(const Rib *r, int *has_st, float st[4][2]);

/* The corners of the cube of half-side `size` about the origin, checked. */
static void rib_check_size(Rib *r, float size)
{
    float c[24];
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            c[3 * i + k] = (i >> k) & 1 ? size : -size;
    rib_check_extent(r, r->req_line, c, 8);
}

/* The vertex data a polygon request carries: P, optional N and st, indexed
 * by vertex number, and its primitive variables; face is the face being
 * cut into patches, fverts (nfverts of them, the first at face-vertex
 * fvbase) its vertex indices, or NULL where a patch's face-varying values
 * are its own four (patch meshes). */
typedef struct {
    const float *P, *N, *st, *Cs, *Os;
    int npoints;             /* P values / 3 */
    RibPv *pv;               /* request arena */
    int npv;
    int face;
    const int *fverts;
    int nfverts, fvbase;
} RibVerts;

/* Parameter p as a primitive variable; 0 when it is one, 1 when it is
 * skipped with a warning, -1 on error. */
int rib_take_primvar(Rib *r, const RibParam *p, RibPv *out)
{
    static const struct { RibType rt; SlType st; int comps; } map[] = {
        {RT_FLOAT, SLT_FLOAT, 1}, {RT_INT, SLT_FLOAT, 1}, {RT_COLOR, SLT_COLOR, 3},
        {RT_POINT, SLT_POINT, 3}, {RT_VECTOR, SLT_VECTOR, 3}, {RT_NORMAL, SLT_NORMAL, 3},
        {RT_MATRIX, SLT_MATRIX, 16}, {RT_STRING, SLT_STRING, 0},
    };
    int m = -1;
    for (int i = 0; i < (int)(sizeof map / sizeof map[0]); i++)
        if (map[i].rt == p->t.type)
            m = i;
    if (m < 0) {
        if (p->t.type == RT_UNKNOWN)
            rib_warning(r, p->line, "'%s' parameter '%s' has no declared type (ignored)",
                        r->req_name, p->name);
        else
            rib_warning(r, p->line, "'%s' parameter '%s': %s primitive variables are not "
                        "supported (ignored)", r->req_name, p->name, rib_type_name(p->t.type));
        return 1;
    }
    memset(out, 0, sizeof *out);
    out->name = rib_scene_str(r, p->name);
    out->type = map[m].st;
    out->arraylen = p->t.arraylen > 1 ? p->t.arraylen : 0;
    out->cls = p->t.cls == RC_NONE ? RC_UNIFORM : p->t.cls;
    out->nf = map[m].comps * p->t.arraylen;
    out->line = p->line;
    if (out->type == SLT_STRING) {
        if (out->cls != RC_CONSTANT && out->cls != RC_UNIFORM) {
            rib_error(r, p->line, "'%s': string primitive variable '%s' must be constant or "
                      "uniform", r->req_name, p->name);
            return -1;
        }
        int per = p->t.arraylen;
        if (p->val->n % per) {
            rib_error(r, p->line, "'%s': primitive variable '%s' has %d strings, not a multiple "
                      "of %d", r->req_name, p->name, p->val->n, per);
            return -1;
        }
        const char **s = sl_arena_alloc(&r->scene->arena, sizeof *s * (size_t)(p->val->n + 1));
        for (int i = 0; i < p->val->n; i++)
            s[i] = rib_scene_str(r, p->val->s[i]);
        out->s = s;
        out->n = p->val->n / per;
        return 0;
    }
    if (p->val->n % out->nf) {
        rib_error(r, p->line, "'%s': primitive variable '%s' has %d numbers, not a multiple of %d",
                  r->req_name, p->name, p->val->n, out->nf);
        return -1;
    }
    for (int i = 0; i < p->val->n; i++)
        if (!isfinite(p->val->f[i])) {
            rib_error(r, p->line, "'%s': primitive variable '%s' holds a non-finite number",
                      r->req_name, p->name);
            return -1;
        }
    out->f = p->val->f;
    out->n = p->val->n / out->nf;
    return 0;
}

/* Each primitive variable's count against its class: want[c] values for
 * class c (constant is always 1). A located error on the first mismatch. */
static int rib_check_primvars(Rib *r, const RibVerts *vt, int uniform, int varying, int vertex,
                              int facevarying)
{
    static const char *const names[] = {
        [RC_CONSTANT] = "constant", [RC_UNIFORM] = "uniform", [RC_VARYING] = "varying",
        [RC_VERTEX] = "vertex", [RC_FACEVARYING] = "facevarying",
    };
    int want[RC_FACEVARYING + 1] = {0, 1, uniform, varying, vertex, facevarying};
    for (int i = 0; i < vt->npv; i++) {
        const RibPv *q = &vt->pv[i];
        if (q->n != want[q->cls]) {
            rib_error(r, q->line, "'%s': %s primitive variable '%s' needs %d value%s, found %d",
                      r->req_name, names[q->cls], q->name, want[q->cls],
                      want[q->cls] == 1 ? "" : "s", q->n);
            return -1;
        }
    }
    return 0;
}

/* Give p the request's primitive variables: a constant one its value, a
 * uniform one value `face`, the others the four corner values: varying
 * vary[k], vertex vert[k], facevarying fvary[k]. With conv (a bicubic
 * patch's basis-to-Bezier matrices, u then v), a vertex variable takes the
 * 16 values vert16 (u fastest) converted to Bezier form as P is. */
static void rib_attach_primvars(Rib *r, Prim *p, const RibVerts *vt, int face, const int vary[4],
                                const int vert[4], const int fvary[4], const float conv[2][16],
                                const int vert16[16])
{
    if (!vt || !vt->npv)
        return;
    SlArena *a = &r->scene->arena;
    PrimVar *out = sl_arena_alloc(a, sizeof *out * (size_t)vt->npv);
    for (int i = 0; i < vt->npv; i++) {
        const RibPv *q = &vt->pv[i];
        PrimVar *o = &out[i];
        o->name = q->name;
        o->type = q->type;
        o->arraylen = q->arraylen;
        o->nf = q->nf;
        int at[16], nv;
        int one = q->cls == RC_CONSTANT ? 0 : face;
        if (q->cls == RC_CONSTANT || q->cls == RC_UNIFORM) {
            nv = 1, at[0] = one;
        } else if (q->cls == RC_VERTEX && conv) {
            nv = 16;
            memcpy(at, vert16, sizeof(int) * 16);
        } else {
            nv = 4;
            const int *src = q->cls == RC_VARYING ? vary : q->cls == RC_VERTEX ? vert : fvary;
            memcpy(at, src, sizeof(int) * 4);
        }
        o->nvals = nv;
        if (q->type == SLT_STRING) {
            int per = q->arraylen ? q->arraylen : 1;
            o->s = q->s + (size_t)at[0] * (size_t)per;
            continue;
        }
        size_t nf = (size_t)q->nf;
        float *v = sl_arena_alloc(a, sizeof(float) * nf * (size_t)nv);
        for (int k = 0; k < nv; k++)
            memcpy(v + k * nf, q->f + (size_t)at[k] * nf, sizeof(float) * nf);
        if (nv == 16) {
            float *tmp = sl_malloc(sizeof(float) * nf * 16);
            for (int row = 0; row < 4; row++)
                for (int ii = 0; ii < 4; ii++)
                    for (size_t c = 0; c < nf; c++) {
                        float s = 0;
                        for (int j = 0; j < 4; j++)
                            s += conv[0][ii * 4 + j] * v[(row * 4 + j) * nf + c];
                        tmp[(row * 4 + ii) * nf + c] = s;
                    }
            for (int col = 0; col < 4; col++)
                for (int ii = 0; ii < 4; ii++)
                    for (size_t c = 0; c < nf; c++) {
                        float s = 0;
                        for (int j = 0; j < 4; j++)
                            s += conv[1][ii * 4 + j] * tmp[(j * 4 + col) * nf + c];
                        v[(ii * 4 + col) * nf + c] = s;
                    }
            sl_free(tmp);
        }
        o->v = v;
    }
    p->pv = out;
    p->npv = vt->npv;
}

/* Primitive variables one request may carry. */
#define RIB_MAX_PRIMVARS 64

/* Append parameter p to vt's primitive variables when it is one. */
static int rib_take_pv(Rib *r, const RibParam *p, RibVerts *vt)
{
    RibPv q;
    int rc = rib_take_primvar(r, p, &q);
    if (rc != 0)
        return rc < 0 ? -1 : 0;
    if (!vt->pv)
        vt->pv = sl_arena_alloc(&r->req, sizeof *vt->pv * RIB_MAX_PRIMVARS);
    if (vt->npv == RIB_MAX_PRIMVARS) {
        rib_error(r, p->line, "'%s': more than %d primitive variables", r->req_name,
                  RIB_MAX_PRIMVARS);
        return -1;
    }
    vt->pv[vt->npv++] = q;
    return 0;
}

/* The corners of a quadric's parametric domain, as its varying,
 * vertex and facevarying values are given. */
static const int rib_corners[4] = {0, 1, 2, 3};

/* A quadric's parameters: its primitive variables (four values for the
 * varying, vertex and facevarying classes), "Cs" and "Os" among them; the
 * other standard names are not supported on quadrics. */
static int rib_quadric_primvars(Rib *r, const RibParams *ps, RibVerts *vt)
{
    memset(vt, 0, sizeof *vt);
    for (int i = 0; i < ps->len; i++) {
        const RibParam *p = &ps->data[i];
        static const char *const std[] = {"P", "N", "st", "s", "t", "Pw", "Pz"};
        int is_std = 0;
        for (size_t k = 0; k < sizeof std / sizeof std[0]; k++)
            is_std |= !strcmp(p->name, std[k]);
        if (is_std)
            rib_warning(r, p->line, "'%s' parameter '%s' is not supported (ignored)", r->req_name,
                        p->name);
        else if (rib_take_pv(r, p, vt) < 0)
            return -1;
    }
    return rib_check_primvars(r, vt, 1, 4, 4, 4);
}

/* Sphere radius zmin zmax thetamax */
/* Disk height radius thetamax, Cylinder radius zmin zmax thetamax, Cone
 * height radius thetamax, Paraboloid rmax zmin zmax thetamax, Hyperboloid
 * x1 y1 z1 x2 y2 z2 thetamax, Torus rmajor rminor phimin phimax thetamax */
void req_quadric(Rib *r, const RibArgs *a, int variant)
{
    static const struct { const char *name; int n; } q[] = {
        [QUAD_DISK] = {"Disk", 3}, [QUAD_CYLINDER] = {"Cylinder", 4}, [QUAD_CONE] = {"Cone", 3},
        [QUAD_PARABOLOID] = {"Paraboloid", 4}, [QUAD_HYPERBOLOID] = {"Hyperboloid", 7},
        [QUAD_TORUS] = {"Torus", 5},
    };
    int k = variant;
    float v[7];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, q[k].n) < 0)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0 || rib_need_world(r) < 0)
        goto done;
    RibVerts vt;
    if (rib_quadric_primvars(r, &ps, &vt) < 0)
        goto done;
    for (int i = 0; i < q[k].n; i++)
        if (!isfinite(v[i])) {
            rib_error(r, r->req_line, "'%s' needs finite numbers", q[k].name);
            goto done;
        }
    float th = fmaxf(-360.0f, fminf(360.0f, v[q[k].n - 1]));
    if (th == 0) {
        rib_warning(r, r->req_line, "'%s' sweeps no angle (skipped)", q[k].name);
        goto done;
    }
    float size = 0;
    for (int i = 0; i < q[k].n - 1; i++)
        size = fmaxf(size, fabsf(v[i]));
    rib_check_size(r, size);
    Prim *p = rib_new_prim(r, PRIM_QUADRIC);
    if (p) {
        p->u.quadric.kind = (QuadricKind)k;
        for (int i = 0; i < q[k].n - 1; i++)
            p->u.quadric.a[i] = v[i];
        p->u.quadric.thetamax = th;
        rib_quadric_texcoords(r, &p->u.quadric.has_st, p->u.quadric.st);
        rib_attach_primvars(r, p, &vt, 0, rib_corners, rib_corners, rib_corners, NULL, NULL);
    }
done:
    SL_BUF_FREE(ps);
}

void req_sphere(Rib *r, const RibArgs *a, int variant)
{
    float v[4];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 4) < 0)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0 || rib_need_world(r) < 0)
        goto done;
    if (!(v[0] != 0)) {
        rib_warning(r, r->req_line, "'Sphere' of radius 0 (skipped)");
        goto done;
    }
    RibVerts vt;
    if (rib_quadric_primvars(r, &ps, &vt) < 0)
        goto done;
    float rad = fabsf(v[0]);
    float zmin = fmaxf(fminf(v[1], v[2]), -rad), zmax = fminf(fmaxf(v[1], v[2]), rad);
    float th = fmaxf(-360.0f, fminf(360.0f, v[3]));
    if (!(zmin < zmax) || th == 0) {
        rib_warning(r, r->req_line, "'Sphere' is empty (skipped)");
        goto done;
    }
    rib_check_size(r, rad);
    Prim *p = rib_new_prim(r, PRIM_SPHERE);
    if (p) {
        p->u.sphere.radius = v[0];
        p->u.sphere.zmin = zmin;
        p->u.sphere.zmax = zmax;
        p->u.sphere.thetamax = th;
        rib_quadric_texcoords(r, &p->u.sphere.has_st, p->u.sphere.st);
        rib_attach_primvars(r, p, &vt, 0, rib_corners, rib_corners, rib_corners, NULL, NULL);
    }
done:
    SL_BUF_FREE(ps);
}

/* Coordinates beyond this (in camera space) overflow the float products
 * of bounding, dicing and projection. */
#define RIB_MAX_COORD 1e15f

/* A warning when some of the n points lies beyond float-safe range once in
 * camera space: it would otherwise vanish silently. */
void rib_check_extent(Rib *r, int line, const float *P, int n)
{
    for (int i = 0; i < n; i++) {
        float c[3];
        mat4_point(&r->xform, P + 3 * i, c);
        for (int k = 0; k < 3; k++)
            if (!(fabsf(c[k]) <= RIB_MAX_COORD)) {
                rib_warning(r, line, "'%s': point %d lies at %g in camera space, beyond the %g "
                            "that float arithmetic handles: it may not render", r->req_name, i,
                            (double)c[k], (double)RIB_MAX_COORD);
                return;
            }
    }
}

static int rib_take_verts(Rib *r, const RibParams *ps, RibVerts *vt)
{
    memset(vt, 0, sizeof *vt);
    const RibParam *pP = NULL, *pN = NULL, *pst = NULL, *pCs = NULL, *pOs = NULL;
    for (int i = 0; i < ps->len; i++) {
        const RibParam *p = &ps->data[i];
        if (strcmp(p->name, "P") == 0)
            pP = p;
        else if (strcmp(p->name, "N") == 0)
            pN = p;
        else if (strcmp(p->name, "st") == 0)
            pst = p;
        else if (strcmp(p->name, "Cs") == 0)
            pCs = p;
        else if (strcmp(p->name, "Os") == 0)
            pOs = p;
        else if (!strcmp(p->name, "s") || !strcmp(p->name, "t") || !strcmp(p->name, "Pw") ||
                 !strcmp(p->name, "Pz"))
            rib_warning(r, p->line, "'%s' parameter '%s' is not supported (ignored)", r->req_name,
                        p->name);
        else if (rib_take_pv(r, p, vt) < 0)
            return -1;
    }
    if (!pP) {
        rib_error(r, r->req_line, "'%s' without \"P\"", r->req_name);
        return -1;
    }
    if (pP->t.type != RT_POINT || pP->t.arraylen != 1 || pP->val->is_str || pP->val->n % 3 ||
        pP->val->n == 0) {
        rib_error(r, pP->line, "'%s': \"P\" must be points (a multiple of 3 numbers), found %d values",
                  r->req_name, pP->val->n);
        return -1;
    }
    vt->P = pP->val->f;
    vt->npoints = pP->val->n / 3;
    rib_check_extent(r, pP->line, vt->P, vt->npoints);
    if (pN) {
        if (pN->t.type != RT_NORMAL || pN->val->is_str || pN->val->n != vt->npoints * 3) {
            rib_error(r, pN->line, "'%s': \"N\" has %d values for %d points", r->req_name,
                      pN->val->n, vt->npoints);
            return -1;
        }
        vt->N = pN->val->f;
    }
    if (pst) {
        if (pst->t.type != RT_FLOAT || pst->val->is_str || pst->val->n != vt->npoints * 2) {
            rib_error(r, pst->line, "'%s': \"st\" has %d values for %d points", r->req_name,
                      pst->val->n, vt->npoints);
            return -1;
        }
        vt->st = pst->val->f;
    }
    const RibParam *cols[2] = {pCs, pOs};
    const float **dst[2] = {&vt->Cs, &vt->Os};
    for (int c = 0; c < 2; c++) {
        const RibParam *q = cols[c];
        if (!q)
            continue;
        if (q->val->is_str || q->val->n != vt->npoints * 3) {
            rib_error(r, q->line, "'%s': \"%s\" has %d values for %d points (one colour each)",
                      r->req_name, q->name, q->val->n, vt->npoints);
            return -1;
        }
        *dst[c] = q->val->f;
    }
    return 0;
}

void rib_texcoords(const Rib *r, float st[4][2])
{
    const Attributes *at = r->attr;
    if (!at->have_texcoords)
        return;
    const float (*c)[2] = at->texcoords;
    for (int k = 0; k < 4; k++) {
        float u = st[k][0], v = st[k][1], o[2];
        for (int j = 0; j < 2; j++) {
            float a = c[0][j] + u * (c[1][j] - c[0][j]), b = c[2][j] + u * (c[3][j] - c[2][j]);
            o[j] = a + v * (b - a);
        }
        st[k][0] = o[0], st[k][1] = o[1];
    }
}

/* A quadric is parametric, so TextureCoordinates maps its (u, v) corners
 * too (RISpec leaves out only polygons; the RenderMan Companion's listing
 * 12.2 lays one map over a stack of hyperboloids this way): has_st when
 * they are other than s = u, t = v. */
static void rib_quadric_texcoords(const Rib *r, int *has_st, float st[4][2])
{
    static const float corners[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    *has_st = r->attr->have_texcoords;
    memcpy(st, corners, sizeof corners);
    rib_texcoords(r, st);
}

/* TextureCoordinates s1 t1 s2 t2 s3 t3 s4 t4: the (s, t) at the (u, v)
 * corners (0,0) (1,0) (0,1) (1,1) of the patches (of a whole patch mesh)
 * and quadrics that follow; polygons and primitives with their own "st"
 * are not changed. */
void req_texturecoordinates(Rib *r, const RibArgs *a, int variant)
{
    float v[8];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 8) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    static const float unit[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    for (int k = 0; k < 8; k++)
        if (!isfinite(v[k]) || fabsf(v[k]) > 1e15f) {
            rib_error(r, r->req_line, "'TextureCoordinates' needs finite numbers");
            return;
        }
    Attributes *at = rib_attr_mut(r);
    at->have_texcoords = memcmp(v, unit, sizeof v) != 0;
    memcpy(at->texcoords, v, sizeof v);
}

/* One patch through vertices (a, b, c, d) as corners (0,0) (1,0) (0,1) (1,1). */
static void rib_emit_patch(Rib *r, const RibVerts *vt, const int idx[4])
{
    static const float uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    Prim *p = rib_new_prim(r, PRIM_PATCH);
    if (!p)
        return;
    p->u.patch.has_N = vt->N != NULL;
    p->u.patch.has_Cs = vt->Cs != NULL;
    p->u.patch.has_Os = vt->Os != NULL;
    for (int k = 0; k < 4; k++) {
        memcpy(p->u.patch.P[k], vt->P + 3 * idx[k], sizeof(float) * 3);
        if (vt->N)
            memcpy(p->u.patch.N[k], vt->N + 3 * idx[k], sizeof(float) * 3);
        if (vt->Cs)
            memcpy(p->u.patch.Cs[k], vt->Cs + 3 * idx[k], sizeof(float) * 3);
        if (vt->Os)
            memcpy(p->u.patch.Os[k], vt->Os + 3 * idx[k], sizeof(float) * 3);
        if (vt->st)
            memcpy(p->u.patch.st[k], vt->st + 2 * idx[k], sizeof(float) * 2);
        else
            memcpy(p->u.patch.st[k], uv[k], sizeof(float) * 2);
    }
    int fv[4];
    for (int k = 0; k < 4; k++) {
        fv[k] = 4 * vt->face + k;
        for (int j = 0; vt->fverts && j < vt->nfverts; j++)
            if (vt->fverts[j] == idx[k]) {
                fv[k] = vt->fvbase + j;
                break;
            }
    }
    rib_attach_primvars(r, p, vt, vt->face, idx, idx, fv, NULL, NULL);
}

/* A polygon of n vertices (indices into vt) as patches: a quad is v0 v1 v3
 * v2, a triangle v0 v1 v2 v2, larger polygons a fan of quads from v0 closed
 * by a triangle when the count is odd. */
static void rib_emit_polygon(Rib *r, const RibVerts *vt, const int *v, int n)
{
    for (int i = 1; i + 1 < n; i += 2) {
        if (i + 2 < n) {
            int q[4] = {v[0], v[i], v[i + 2], v[i + 1]};
            rib_emit_patch(r, vt, q);
        } else {
            int t[4] = {v[0], v[i], v[i + 1], v[i + 1]};
            rib_emit_patch(r, vt, t);
        }
    }
}

/* The axis along which the Newell normal of loop v[0..n) is largest (the
 * loop is cut in the plane of the other two), and in *sign (unless NULL)
 * that normal's sign along it. */
static int newell_drop(const RibVerts *vt, const int *v, int n, double *sign)
{
    double nrm[3] = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        const float *p = vt->P + 3 * v[i], *q = vt->P + 3 * v[(i + 1) % n];
        nrm[0] += ((double)p[1] - q[1]) * ((double)p[2] + q[2]);
        nrm[1] += ((double)p[2] - q[2]) * ((double)p[0] + q[0]);
        nrm[2] += ((double)p[0] - q[0]) * ((double)p[1] + q[1]);
    }
    int drop = fabs(nrm[0]) > fabs(nrm[1]) ? 0 : 1;
    drop = fabs(nrm[2]) > fabs(nrm[drop]) ? 2 : drop;
    if (sign)
        *sign = nrm[drop] < 0 ? -1 : 1;
    return drop;
}

/* Count arrays of the mesh requests: the sum of c[0..n), each at least
 * `least`, or -1 after a located error ("'Request': ITEM i has c[i]
 * UNITS"). */
long rib_count_sum(Rib *r, int line, const int *c, int n, int least, const char *item,
                   const char *units)
{
    long total = 0;
    for (int i = 0; i < n; i++) {
        if (c[i] < least) {
            rib_error(r, line, "'%s': %s %d has %d %s", r->req_name, item, i, c[i], units);
            return -1;
        }
        total += c[i];
    }
    return total;
}

/* Whether every index of v[0..n) names one of npoints points; a located
 * error when one does not. */
int rib_check_indices(Rib *r, int line, const int *v, int n, int npoints)
{
    for (int i = 0; i < n; i++)
        if (v[i] >= npoints) {
            rib_error(r, line, "'%s': vertex %d out of range (%d points)", r->req_name, v[i],
                      npoints);
            return -1;
        }
    return 0;
}

/* A simple (possibly concave) polygon of n vertices (indices into vt) cut
 * into triangles by ear clipping in the plane its Newell normal is most
 * along; each triangle is a degenerate patch in the polygon's winding. A
 * polygon with no ear left (self-intersecting) is finished as a fan. */
static void rib_emit_concave(Rib *r, const RibVerts *vt, const int *v, int n)
{
    double sign;
    int drop = newell_drop(vt, v, n, &sign);
    int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
    int *left = sl_malloc(sizeof(int) * (size_t)n), m = n;
    for (int i = 0; i < n; i++)
        left[i] = v[i];
#define RIB_PX(i) ((double)vt->P[3 * (i) + ax])
#define RIB_PY(i) ((double)vt->P[3 * (i) + ay])
#define RIB_CROSS(a, b, c) (sign * ((RIB_PX(b) - RIB_PX(a)) * (RIB_PY(c) - RIB_PY(a)) - \
                                    (RIB_PY(b) - RIB_PY(a)) * (RIB_PX(c) - RIB_PX(a))))
    while (m > 3) {
        int ear = -1;
        for (int i = 0; i < m && ear < 0; i++) {
            int a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
            if (!(RIB_CROSS(a, b, c) > 0))
                continue;
            int inside = 0;
            for (int j = 0; j < m && !inside; j++) {
                int q = left[j];
                if (q == a || q == b || q == c)
                    continue;
                inside = RIB_CROSS(a, b, q) >= 0 && RIB_CROSS(b, c, q) >= 0 &&
                         RIB_CROSS(c, a, q) >= 0;
            }
            if (!inside)
                ear = i;
        }
        if (ear < 0)
            break;
        int tri[4] = {left[(ear + m - 1) % m], left[ear], left[(ear + 1) % m], left[(ear + 1) % m]};
        rib_emit_patch(r, vt, tri);
        memmove(left + ear, left + ear + 1, sizeof(int) * (size_t)(m - ear - 1));
        m--;
    }
#undef RIB_CROSS
#undef RIB_PX
#undef RIB_PY
    rib_emit_polygon(r, vt, left, m);
    sl_free(left);
}

/* Twice the signed area of loop v[0..n) in the plane (ax, ay). */
static double loop_area(const RibVerts *vt, const int *v, int n, int ax, int ay)
{
    double a2 = 0;
    for (int i = 0; i < n; i++) {
        const float *p = vt->P + 3 * v[i], *q = vt->P + 3 * v[(i + 1) % n];
        a2 += (double)p[ax] * q[ay] - (double)q[ax] * p[ay];
    }
    return a2;
}

/* Whether segments (a, b) and (c, d) cross at a point inside both (sharing
 * an end point or touching is not crossing). */
static int segments_cross(const double a[2], const double b[2], const double c[2], const double d[2])
{
    double o1 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    double o2 = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    double o3 = (d[0] - c[0]) * (a[1] - c[1]) - (d[1] - c[1]) * (a[0] - c[0]);
    double o4 = (d[0] - c[0]) * (b[1] - c[1]) - (d[1] - c[1]) * (b[0] - c[0]);
    return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

typedef struct {
    const RibVerts *vt;
    int ax, ay;
} LoopPlane;

typedef struct {
    double d;                /* squared distance from the hole's bridge vertex */
    int at;                  /* position in the joined loop */
} BridgeCand;

static int cand_order(const void *a, const void *b)
{
    const BridgeCand *x = a, *y = b;
    return x->d < y->d ? -1 : x->d > y->d ? 1 : x->at - y->at;
}

static void plane_xy(const LoopPlane *pl, int i, double out[2])
{
    out[0] = pl->vt->P[3 * i + pl->ax];
    out[1] = pl->vt->P[3 * i + pl->ay];
}

/* Whether the bridge m -> w crosses an edge of loop v[0..n). */
static int bridge_blocked(const LoopPlane *pl, int m, int w, const int *v, int n)
{
    double pm[2], pw[2], pa[2], pb[2];
    plane_xy(pl, m, pm);
    plane_xy(pl, w, pw);
    for (int i = 0; i < n; i++) {
        int a = v[i], b = v[(i + 1) % n];
        if (a == m || a == w || b == m || b == w)
            continue;
        plane_xy(pl, a, pa);
        plane_xy(pl, b, pb);
        if (segments_cross(pm, pw, pa, pb))
            return 1;
    }
    return 0;
}

/* A polygon with holes as one loop: each hole, turned against the outline,
 * is joined to the outline (as it has grown) by a bridge from its vertex of
 * greatest x to the nearest outline vertex the bridge reaches without
 * crossing an edge of the outline or of any hole, walked there and back:
 * the loop ear clipping then cuts. loops[k] are the indices of loop k
 * (loop 0 the outline), n[k] its length; returns the joined loop's length
 * in *out (allocated). */
static int join_holes(const RibVerts *vt, int *const *loops, const int *n, int nloops, int **out)
{
    int drop = newell_drop(vt, loops[0], n[0], NULL);
    LoopPlane pl = {vt, (drop + 1) % 3, (drop + 2) % 3};
    long total = 0;
    for (int k = 0; k < nloops; k++)
        total += n[k] + (k ? 2 : 0);
    int *joined = sl_malloc(sizeof(int) * (size_t)total), len = n[0];
    memcpy(joined, loops[0], sizeof(int) * (size_t)n[0]);
    double outer = loop_area(vt, loops[0], n[0], pl.ax, pl.ay);
    int *hole = sl_malloc(sizeof(int) * (size_t)total);
    char *done = sl_calloc((size_t)nloops, 1);
    for (int step = 1; step < nloops; step++) {
        /* the hole whose greatest x is greatest goes first */
        int best = -1, bm = 0;
        double bx = -INFINITY;
        for (int k = 1; k < nloops; k++)
            for (int i = 0; !done[k] && i < n[k]; i++) {
                double p[2];
                plane_xy(&pl, loops[k][i], p);
                if (p[0] > bx)
                    bx = p[0], best = k, bm = i;
            }
        done[best] = 1;
        int hn = n[best];
        int rev = (loop_area(vt, loops[best], hn, pl.ax, pl.ay) > 0) == (outer > 0);
        for (int i = 0; i < hn; i++)   /* the hole from its bridge vertex, turned */
            hole[i] = loops[best][rev ? (bm - i + hn) % hn : (bm + i) % hn];
        int m = hole[0];
        double pm[2];
        plane_xy(&pl, m, pm);
        /* the nearest outline vertex the bridge reaches */
        BridgeCand *cand = sl_malloc(sizeof(BridgeCand) * (size_t)len);
        for (int i = 0; i < len; i++) {
            double p[2];
            plane_xy(&pl, joined[i], p);
            cand[i].d = (p[0] - pm[0]) * (p[0] - pm[0]) + (p[1] - pm[1]) * (p[1] - pm[1]);
            cand[i].at = i;
        }
        qsort(cand, (size_t)len, sizeof *cand, cand_order);
        int pick = -1;
        for (int c = 0; c < len && pick < 0; c++) {
            int w = joined[cand[c].at];
            int blocked = bridge_blocked(&pl, m, w, joined, len);
            for (int k = 1; k < nloops && !blocked; k++)
                blocked = bridge_blocked(&pl, m, w, loops[k], n[k]);
            if (!blocked)
                pick = cand[c].at;
        }
        sl_free(cand);
        if (pick < 0)
            pick = 0;              /* nothing visible (a hole outside the outline) */
        /* joined[0..pick], the hole from m around to m, joined[pick..] */
        memmove(joined + pick + hn + 3, joined + pick + 1, sizeof(int) * (size_t)(len - pick - 1));
        for (int i = 0; i < hn; i++)
            joined[pick + 1 + i] = hole[i];
        joined[pick + 1 + hn] = m;
        joined[pick + 2 + hn] = joined[pick];
        len += hn + 2;
    }
    sl_free(hole);
    sl_free(done);
    *out = joined;
    return len;
}

/* One general polygon: loops[k] the indices of loop k, the first the
 * outline (concave allowed), the rest holes cut out of it. */
static void rib_emit_general(Rib *r, const RibVerts *vt, int *const *loops, const int *n, int nloops)
{
    if (nloops == 1) {
        rib_emit_concave(r, vt, loops[0], n[0]);
        return;
    }
    int *joined = NULL;
    int len = join_holes(vt, loops, n, nloops, &joined);
    rib_emit_concave(r, vt, joined, len);
    sl_free(joined);
}

/* GeneralPolygon [nvertices per loop] "P" [...] ...: the first loop is the
 * outline (concave allowed), the others holes in it. */
void req_generalpolygon(Rib *r, const RibArgs *a, int variant)
{
    RibParams ps = {0};
    int *nl = NULL;
    RibVerts vt;
    if (a->len < 1) {
        rib_error(r, r->req_line, "'GeneralPolygon' expects [nvertices]");
        return;
    }
    if (rib_int_array(r, &a->data[0], "nvertices", &nl) < 0 ||
        rib_take_params(r, a, 1, &ps) < 0 || rib_need_world(r) < 0 ||
        rib_take_verts(r, &ps, &vt) < 0)
        goto done;
    int nloops = a->data[0].n;
    long total = rib_count_sum(r, a->data[0].line, nl, nloops, 3, "loop", "vertices");
    if (total < 0)
        goto done;
    if (nloops == 0 || total != vt.npoints) {
        rib_error(r, r->req_line, "'GeneralPolygon': the loops add up to %ld vertices but \"P\" "
                  "has %d", total, vt.npoints);
        goto done;
    }
    if (rib_check_primvars(r, &vt, 1, vt.npoints, vt.npoints, vt.npoints) < 0)
        goto done;
    int *idx = sl_malloc(sizeof(int) * (size_t)total);
    int **loops = sl_malloc(sizeof(int *) * (size_t)nloops);
    for (int i = 0; i < total; i++)
        idx[i] = i;
    vt.fverts = idx;
    vt.nfverts = (int)total;
    for (int k = 0, at = 0; k < nloops; at += nl[k], k++)
        loops[k] = idx + at;
    rib_emit_general(r, &vt, loops, nl, nloops);
    sl_free(loops);
    sl_free(idx);
done:
    sl_free(nl);
    SL_BUF_FREE(ps);
}

/* PointsGeneralPolygons [nloops per polygon] [nvertices per loop] [vertices]
 * "P" [...] ...: general polygons (outline and holes) over shared points. */
void req_pointsgeneralpolygons(Rib *r, const RibArgs *a, int variant)
{
    RibParams ps = {0};
    int *nloops = NULL, *nverts = NULL, *verts = NULL;
    RibVerts vt;
    if (a->len < 3) {
        rib_error(r, r->req_line, "'PointsGeneralPolygons' expects [nloops] [nvertices] [vertices]");
        return;
    }
    if (rib_int_array(r, &a->data[0], "nloops", &nloops) < 0 ||
        rib_int_array(r, &a->data[1], "nvertices", &nverts) < 0 ||
        rib_int_array(r, &a->data[2], "vertices", &verts) < 0 ||
        rib_take_params(r, a, 3, &ps) < 0 || rib_need_world(r) < 0 ||
        rib_take_verts(r, &ps, &vt) < 0)
        goto done;
    long loops = rib_count_sum(r, a->data[0].line, nloops, a->data[0].n, 1, "polygon", "loops");
    if (loops < 0)
        goto done;
    if (loops != a->data[1].n) {
        rib_error(r, a->data[1].line, "'PointsGeneralPolygons': nloops adds up to %ld but "
                  "nvertices has %d", loops, a->data[1].n);
        goto done;
    }
    long total = rib_count_sum(r, a->data[1].line, nverts, a->data[1].n, 3, "loop", "vertices");
    if (total < 0)
        goto done;
    if (total != a->data[2].n) {
        rib_error(r, a->data[2].line, "'PointsGeneralPolygons': nvertices adds up to %ld but "
                  "vertices has %d", total, a->data[2].n);
        goto done;
    }
    if (rib_check_indices(r, a->data[2].line, verts, a->data[2].n, vt.npoints) < 0)
        goto done;
    if (rib_check_primvars(r, &vt, a->data[0].n, vt.npoints, vt.npoints, (int)total) < 0)
        goto done;
    int **lp = sl_malloc(sizeof(int *) * (size_t)(loops > 0 ? loops : 1));
    for (int i = 0, l = 0, at = 0; i < a->data[0].n; i++) {
        int first = l;
        vt.face = i;
        vt.fverts = verts + at;
        vt.fvbase = at;
        for (int k = 0; k < nloops[i]; k++, l++) {
            lp[l] = verts + at;
            at += nverts[l];
        }
        vt.nfverts = at - vt.fvbase;
        rib_emit_general(r, &vt, lp + first, nverts + first, nloops[i]);
    }
    sl_free(lp);
done:
    sl_free(nloops);
    sl_free(nverts);
    sl_free(verts);
    SL_BUF_FREE(ps);
}

/* Polygon "P" [...] ["N" [...]] ["st" [...]] */
void req_polygon(Rib *r, const RibArgs *a, int variant)
{
    RibParams ps = {0};
    RibVerts vt;
    if (rib_take_params(r, a, 0, &ps) < 0 || rib_need_world(r) < 0 ||
        rib_take_verts(r, &ps, &vt) < 0)
        goto done;
    if (vt.npoints < 3) {
        rib_error(r, r->req_line, "'Polygon' needs at least 3 points, found %d", vt.npoints);
        goto done;
    }
    if (rib_check_primvars(r, &vt, 1, vt.npoints, vt.npoints, vt.npoints) < 0)
        goto done;
    int *idx = sl_malloc(sizeof(int) * (size_t)vt.npoints);
    for (int i = 0; i < vt.npoints; i++)
        idx[i] = i;
    vt.fverts = idx;
    vt.nfverts = vt.npoints;
    rib_emit_polygon(r, &vt, idx, vt.npoints);
    sl_free(idx);
done:
    SL_BUF_FREE(ps);
}

/* RISpec's basis matrices (row-major, P(t) = [t^3 t^2 t 1] M G) and steps. */
static const struct { const char *name; float m[16]; int step; } rib_bases[] = {
    {"bezier", {-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0}, 3},
    {"b-spline", {-1 / 6.f, 3 / 6.f, -3 / 6.f, 1 / 6.f, 3 / 6.f, -6 / 6.f, 3 / 6.f, 0,
                  -3 / 6.f, 0, 3 / 6.f, 0, 1 / 6.f, 4 / 6.f, 1 / 6.f, 0}, 1},
    {"catmull-rom", {-0.5f, 1.5f, -1.5f, 0.5f, 1, -2.5f, 2, -0.5f, -0.5f, 0, 0.5f, 0, 0, 1, 0, 0}, 1},
    {"hermite", {2, 1, -2, 1, -3, -2, 3, -1, 0, 1, 0, 0, 1, 0, 0, 0}, 2},
    {"power", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 4},
};

/* Set basis `which` (0 u, 1 v) of the attributes by name; -1 when unknown. */
int rib_set_basis(Attributes *at, int which, const char *name)
{
    for (size_t i = 0; i < sizeof rib_bases / sizeof *rib_bases; i++)
        if (!strcmp(rib_bases[i].name, name)) {
            memcpy(at->basis[which], rib_bases[i].m, sizeof at->basis[which]);
            at->basis_step[which] = rib_bases[i].step;
            return 0;
        }
    return -1;
}

/* Basis ubasis ustep vbasis vstep: each basis a name or 16 numbers */
void req_basis(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    for (int w = 0; w < 2; w++) {
        Attributes *at = rib_attr_mut(r);
        if (pos < a->len && a->data[pos].is_str) {
            const char *name = a->data[pos].s[0];
            pos++;
            if (rib_set_basis(at, w, name) < 0) {
                rib_error(r, r->req_line, "unknown basis '%s' (bezier, b-spline, catmull-rom, "
                          "hermite, power)", name);
                return;
            }
        } else if (rib_take_nums(r, a, &pos, at->basis[w], 16) < 0) {
            return;
        }
        float step;
        if (rib_take_nums(r, a, &pos, &step, 1) < 0)
            return;
        if (!(step >= 1 && step <= 4)) {
            rib_error(r, r->req_line, "'Basis' step %g is not 1..4", step);
            return;
        }
        at->basis_step[w] = (int)step;
    }
    rib_no_more(r, a, pos);
}

/* The Bezier control points of a bicubic patch whose 16 points g (u
 * fastest) are given in the bases of the attributes: per row and column,
 * Bezier = Mb^-1 M g. */
static void rib_emit_bicubic(Rib *r, const float (*g)[3], const float st[4][2], const RibVerts *vt,
                             int face, const int vary[4], const int vert16[16])
{
    static const float mb_inv[16] = {0, 0, 0, 1, 0, 0, 1 / 3.f, 1, 0, 1 / 3.f, 2 / 3.f, 1, 1, 1, 1, 1};
    float conv[2][16];
    for (int w = 0; w < 2; w++)
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                float s = 0;
                for (int k = 0; k < 4; k++)
                    s += mb_inv[i * 4 + k] * r->attr->basis[w][k * 4 + j];
                conv[w][i * 4 + j] = s;
            }
    Prim *p = rib_new_prim(r, PRIM_BICUBIC);
    if (!p)
        return;
    float tmp[16][3];
    for (int row = 0; row < 4; row++)            /* along u */
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++) {
                float s = 0;
                for (int j = 0; j < 4; j++)
                    s += conv[0][i * 4 + j] * g[row * 4 + j][k];
                tmp[row * 4 + i][k] = s;
            }
    for (int col = 0; col < 4; col++)            /* along v */
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++) {
                float s = 0;
                for (int j = 0; j < 4; j++)
                    s += conv[1][i * 4 + j] * tmp[j * 4 + col][k];
                p->u.bicubic.P[i * 4 + col][k] = s;
            }
    memcpy(p->u.bicubic.st, st, sizeof p->u.bicubic.st);
    int fv[4] = {4 * face, 4 * face + 1, 4 * face + 2, 4 * face + 3};
    rib_attach_primvars(r, p, vt, face, vary, vary, fv, (const float (*)[16])conv, vert16);
}

/* Geometry "teapot": the Utah teapot (render/teapot.c) as 32 bicubic
 * Bezier patches, each with st over (0, 0)..(1, 1), whatever the current
 * Basis; another name is skipped with a warning. */
void req_geometry(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the geometry's name");
    if (!name || rib_need_world(r) < 0)
        return;
    if (strcmp(name, "teapot") != 0) {
        rib_warning(r, r->req_line, "'Geometry' \"%s\" is not known (only \"teapot\"; skipped)", name);
        return;
    }
    if (pos < a->len)
        rib_warning(r, r->req_line, "'Geometry' \"teapot\" takes no parameters (ignored)");
    static const float st[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int k = 0; k < TEAPOT_PATCHES; k++) {
        Prim *p = rib_new_prim(r, PRIM_BICUBIC);
        if (!p)
            return;
        for (int i = 0; i < 16; i++)
            memcpy(p->u.bicubic.P[i], teapot_points[teapot_patches[k][i]], sizeof(float) * 3);
        memcpy(p->u.bicubic.st, st, sizeof p->u.bicubic.st);
    }
}

/* RISpec's height fields: a patch given "Pz" (one height per point, no
 * "P") has its points spread evenly over x, y in [0,1] (u, v of the
 * point's place in the nu x nv array) at those heights. The parameter is
 * turned into "P" in place; 0, or -1 after an error. */
static int rib_patch_heights(Rib *r, RibParams *ps, int nu, int nv)
{
    RibParam *pz = NULL;
    for (int i = 0; i < ps->len; i++) {
        if (!strcmp(ps->data[i].name, "P") || !strcmp(ps->data[i].name, "Pw"))
            return 0;
        if (!strcmp(ps->data[i].name, "Pz"))
            pz = &ps->data[i];
    }
    if (!pz)
        return 0;
    if (pz->val->is_str || pz->val->n != nu * nv) {
        rib_error(r, pz->line, "'%s': \"Pz\" needs %d heights, found %d", r->req_name, nu * nv,
                  pz->val->n);
        return -1;
    }
    RibVal *v = sl_arena_alloc(&r->scene->arena, sizeof *v);
    *v = *pz->val;
    v->n = 3 * nu * nv;
    v->f = sl_arena_alloc(&r->scene->arena, sizeof *v->f * (size_t)v->n);
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            float *q = v->f + 3 * (j * nu + i);
            q[0] = (float)i / (float)(nu - 1);
            q[1] = (float)j / (float)(nv - 1);
            q[2] = pz->val->f[j * nu + i];
        }
    pz->name = "P";
    pz->t.type = RT_POINT;
    pz->t.arraylen = 1;
    pz->val = v;
    return 0;
}

/* A PatchMesh wrap word: 1 periodic, 0 nonperiodic, -1 (after an error)
 * otherwise. Old exporters wrote "wrap" and "nowrap": read as meant, with
 * a warning. */
static int rib_patch_wrap(Rib *r, const char *w, const char *dir)
{
    if (!strcmp(w, "periodic") || !strcmp(w, "nonperiodic"))
        return w[0] == 'p';
    if (!strcmp(w, "wrap") || !strcmp(w, "nowrap")) {
        rib_warning(r, r->req_line, "'PatchMesh' %s wrap '%s' taken as \"%s\"", dir, w,
                    w[0] == 'w' ? "periodic" : "nonperiodic");
        return w[0] == 'w';
    }
    rib_error(r, r->req_line, "'PatchMesh' %s wrap '%s' is neither \"periodic\" nor "
              "\"nonperiodic\"", dir, w);
    return -1;
}

/* Patch "bilinear"|"bicubic" "P" [...] and PatchMesh type nu uwrap nv vwrap
 * "P" [nu*nv points] (u fastest), as RiPatch and RiPatchMesh define them:
 * bilinear patches between neighbouring points, bicubic ones every basis
 * step (Basis, default bezier), converted to Bezier form. */
void req_patch(Rib *r, const RibArgs *a, int variant)
{
    int mesh = variant == RIB_PATCHMESH, pos = 0, nu = 2, nv = 2, uper = 0, vper = 0;
    const char *type = rib_take_str(r, a, &pos, "the patch type");
    if (!type)
        return;
    if (mesh) {
        float n[1];
        const char *w;
        if (rib_take_nums(r, a, &pos, n, 1) < 0 || !(w = rib_take_str(r, a, &pos, "the u wrap")))
            return;
        nu = (int)n[0];
        if ((uper = rib_patch_wrap(r, w, "u")) < 0)
            return;
        if (rib_take_nums(r, a, &pos, n, 1) < 0 || !(w = rib_take_str(r, a, &pos, "the v wrap")))
            return;
        nv = (int)n[0];
        if ((vper = rib_patch_wrap(r, w, "v")) < 0)
            return;
    }
    RibParams ps = {0};
    RibVerts vt;
    if (rib_take_params(r, a, pos, &ps) < 0 || rib_need_world(r) < 0)
        goto done;
    int cubic = !strcmp(type, "bicubic");
    if (!cubic && strcmp(type, "bilinear") != 0) {
        rib_error(r, r->req_line, "'%s' type '%s' is neither \"bilinear\" nor \"bicubic\"",
                  r->req_name, type);
        goto done;
    }
    if (cubic && !mesh)
        nu = nv = 4;
    int need = cubic ? 4 : 2;
    if (nu < need || nv < need || nu > 1 << 14 || nv > 1 << 14) {
        rib_error(r, r->req_line, "'%s' needs at least %d x %d points, found %d x %d", r->req_name,
                  need, need, nu, nv);
        goto done;
    }
    if (rib_patch_heights(r, &ps, nu, nv) < 0 || rib_take_verts(r, &ps, &vt) < 0)
        goto done;
    if (vt.npoints != nu * nv) {
        rib_error(r, r->req_line, "'%s' expects %d points, found %d", r->req_name, nu * nv,
                  vt.npoints);
        goto done;
    }
    if (cubic) {
        /* patches start every step points; a periodic wrap reuses the first */
        int su = r->attr->basis_step[0], sv = r->attr->basis_step[1];
        int npu = uper ? nu / su : (nu - 4) / su + 1, npv = vper ? nv / sv : (nv - 4) / sv + 1;
        if ((uper && nu % su) || (vper && nv % sv)) {
            rib_error(r, r->req_line, "'%s': %d points in a periodic %s do not fit the basis step %d",
                      r->req_name, uper && nu % su ? nu : nv, uper && nu % su ? "u" : "v",
                      uper && nu % su ? su : sv);
            goto done;
        }
        if (!uper && (nu - 4) % su) {
            rib_error(r, r->req_line, "'%s': %d points in u do not fit the basis step %d",
                      r->req_name, nu, su);
            goto done;
        }
        if (!vper && (nv - 4) % sv) {
            rib_error(r, r->req_line, "'%s': %d points in v do not fit the basis step %d",
                      r->req_name, nv, sv);
            goto done;
        }
        int nvu = uper ? npu : npu + 1, nvv = vper ? npv : npv + 1;
        if (rib_check_primvars(r, &vt, npu * npv, nvu * nvv, nu * nv, 4 * npu * npv) < 0)
            goto done;
        for (int pv = 0; pv < npv; pv++)
            for (int pu = 0; pu < npu; pu++) {
                float g[16][3], st[4][2];
                int vert16[16];
                for (int j = 0; j < 4; j++)
                    for (int i = 0; i < 4; i++) {
                        int vi = (pv * sv + j) % nv, ui = (pu * su + i) % nu;
                        vert16[j * 4 + i] = vi * nu + ui;
                        memcpy(g[j * 4 + i], vt.P + 3 * (vi * nu + ui), sizeof g[0]);
                    }
                int pu1 = (pu + 1) % nvu, pv1 = (pv + 1) % nvv;
                int vary[4] = {pv * nvu + pu, pv * nvu + pu1, pv1 * nvu + pu, pv1 * nvu + pu1};
                float u0 = (float)pu / (float)npu, u1 = (float)(pu + 1) / (float)npu;
                float v0 = (float)pv / (float)npv, v1 = (float)(pv + 1) / (float)npv;
                float corners[4][2] = {{u0, v0}, {u1, v0}, {u0, v1}, {u1, v1}};
                memcpy(st, corners, sizeof st);
                rib_texcoords(r, st);
                rib_emit_bicubic(r, (const float (*)[3])g, (const float (*)[2])st, &vt,
                                 pv * npu + pu, vary, vert16);
            }
        goto done;
    }
    int cu = uper ? nu : nu - 1, cv = vper ? nv : nv - 1;
    if (rib_check_primvars(r, &vt, cu * cv, nu * nv, nu * nv, 4 * cu * cv) < 0)
        goto done;
    for (int j = 0; j < cv; j++)
        for (int i = 0; i < cu; i++) {
            int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
            int idx[4] = {j * nu + i, j * nu + i1, j1 * nu + i, j1 * nu + i1};
            int before = r->scene->prims.len;
            vt.face = j * cu + i;
            rib_emit_patch(r, &vt, idx);
            if (!vt.st && r->scene->prims.len > before) {
                /* without "st", s and t run over the whole mesh, as u and v do */
                Prim *p = &r->scene->prims.data[r->scene->prims.len - 1];
                float s0 = (float)i / (float)cu, s1 = (float)(i + 1) / (float)cu;
                float t0 = (float)j / (float)cv, t1 = (float)(j + 1) / (float)cv;
                float st[4][2] = {{s0, t0}, {s1, t0}, {s0, t1}, {s1, t1}};
                rib_texcoords(r, st);
                memcpy(p->u.patch.st, st, sizeof st);
            }
        }
done:
    SL_BUF_FREE(ps);
}

int rib_int_array(Rib *r, const RibVal *v, const char *what, int **out)
{
    if (v->is_str || !v->bracketed) {
        rib_error(r, v->line, "'%s' expects an array of integers (%s)", r->req_name, what);
        return -1;
    }
    int *xs = sl_malloc(sizeof(int) * (size_t)(v->n ? v->n : 1));
    for (int i = 0; i < v->n; i++) {
        float f = v->f[i];
        if (f != floorf(f) || f < 0 || f > 1e8f) {
            rib_error(r, v->line, "'%s': %s holds %g, not a non-negative integer", r->req_name,
                      what, f);
            sl_free(xs);
            return -1;
        }
        xs[i] = (int)f;
    }
    *out = xs;
    return 0;
}

/* PointsPolygons [nverts] [verts] "P" [...] ["N" [...]] ["st" [...]] */
void req_pointspolygons(Rib *r, const RibArgs *a, int variant)
{
    RibParams ps = {0};
    int *nverts = NULL, *verts = NULL;
    RibVerts vt;
    if (a->len < 2) {
        rib_error(r, r->req_line, "'PointsPolygons' expects [nverts] [verts]");
        return;
    }
    if (rib_int_array(r, &a->data[0], "nverts", &nverts) < 0 ||
        rib_int_array(r, &a->data[1], "verts", &verts) < 0 ||
        rib_take_params(r, a, 2, &ps) < 0 || rib_need_world(r) < 0 ||
        rib_take_verts(r, &ps, &vt) < 0)
        goto done;
    long total = rib_count_sum(r, a->data[0].line, nverts, a->data[0].n, 3, "polygon", "vertices");
    if (total < 0)
        goto done;
    if (total != a->data[1].n) {
        rib_error(r, a->data[1].line, "'PointsPolygons': nverts adds up to %ld but verts has %d",
                  total, a->data[1].n);
        goto done;
    }
    if (rib_check_indices(r, a->data[1].line, verts, a->data[1].n, vt.npoints) < 0)
        goto done;
    if (rib_check_primvars(r, &vt, a->data[0].n, vt.npoints, vt.npoints, (int)total) < 0)
        goto done;
    for (int i = 0, at = 0; i < a->data[0].n; at += nverts[i], i++) {
        vt.face = i;
        vt.fverts = verts + at;
        vt.nfverts = nverts[i];
        vt.fvbase = at;
        rib_emit_polygon(r, &vt, verts + at, nverts[i]);
    }
done:
    sl_free(nverts);
    sl_free(verts);
    SL_BUF_FREE(ps);
}
