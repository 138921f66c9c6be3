/* rib_curves.c: the requests Curves and Points (RISpec 3.2 section 5.5).
 *
 * Curves becomes one PRIM_CURVE (prim_curves.c) per segment: a linear
 * curve has a segment between each two vertices, a cubic one a segment
 * every v step of the current Basis, each converted to Bezier form (the v
 * basis M and step, Bezier = Mb^-1 M g) for its centre line, its width and
 * its "N"; periodic curves wrap around to their first vertices. Per curve,
 * with nseg segments, varying values number nseg + 1 (nseg when periodic)
 * and fall on the segments' ends. Points becomes one PRIM_POINT
 * (prim_points.c) per point, facing the camera or lying across its "N".
 * "width" (varying; one per point for Points)
 * or "constantwidth" give the widths, 1 by default; every other parameter
 * is a primitive variable of its class, carried to each segment or point
 * as primvar.h keeps them: constant and uniform ones one value, varying
 * ones a segment's two end values as four corners (u across the width),
 * vertex ones of a cubic curve sixteen Bezier control values (the same
 * four in every u column), and a point's own value for a point. */
#include <math.h>
#include <string.h>
#include "rib_private.h"
#include "primvar.h"

/* The parameters of a Curves or Points request. */
typedef struct {
    const RibParam *P, *N, *width, *cwidth;
    RibPv pv[64];
    int npv;
} CurveParams;

/* 0, or 1 for an empty "P" (the request is skipped with a warning), or -1
 * on an error. */
static int take_params(Rib *r, const RibParams *ps, CurveParams *cp)
{
    memset(cp, 0, sizeof *cp);
    for (int i = 0; i < ps->len; i++) {
        const RibParam *p = &ps->data[i];
        static const char *const unsupported[] = {"st", "s", "t", "Pw", "Pz"};
        int skip = 0;
        for (size_t k = 0; k < sizeof unsupported / sizeof *unsupported; k++)
            skip |= !strcmp(p->name, unsupported[k]);
        if (skip) {
            rib_warning(r, p->line, "'%s' parameter '%s' is not supported (ignored)", r->req_name,
                        p->name);
            continue;
        }
        if (!strcmp(p->name, "P")) {
            cp->P = p;
            continue;
        }
        if (!strcmp(p->name, "N")) {
            cp->N = p;
            continue;
        }
        if (!strcmp(p->name, "width")) {
            cp->width = p;
            continue;
        }
        if (!strcmp(p->name, "constantwidth")) {
            cp->cwidth = p;
            continue;
        }
        if (cp->npv == (int)(sizeof cp->pv / sizeof *cp->pv)) {
            rib_error(r, p->line, "'%s': more than %d primitive variables", r->req_name,
                      (int)(sizeof cp->pv / sizeof *cp->pv));
            return -1;
        }
        int rc = rib_take_primvar(r, p, &cp->pv[cp->npv]);
        if (rc < 0)
            return -1;
        if (rc == 0)
            cp->npv++;
    }
    if (!cp->P) {
        rib_error(r, r->req_line, "'%s' without \"P\"", r->req_name);
        return -1;
    }
    const RibParam *P = cp->P;
    if (P->t.type == RT_POINT && P->t.arraylen == 1 && !P->val->is_str && P->val->n == 0) {
        rib_warning(r, P->line, "'%s' with no points in \"P\" (skipped)", r->req_name);
        return 1;
    }
    if (P->t.type != RT_POINT || P->t.arraylen != 1 || P->val->is_str || P->val->n % 3 ||
        P->val->n == 0) {
        rib_error(r, P->line, "'%s': \"P\" must be points (a multiple of 3 numbers), found %d "
                  "values", r->req_name, P->val->n);
        return -1;
    }
    rib_check_extent(r, P->line, P->val->f, P->val->n / 3);
    if (cp->width && cp->cwidth) {
        rib_error(r, cp->width->line, "'%s' has both \"width\" and \"constantwidth\"", r->req_name);
        return -1;
    }
    return 0;
}

static const char *const class_names[] = {
    [RC_NONE] = "varying", [RC_CONSTANT] = "constant", [RC_UNIFORM] = "uniform",
    [RC_VARYING] = "varying", [RC_VERTEX] = "vertex", [RC_FACEVARYING] = "facevarying",
};

/* A float or normal parameter of a standard name (width, constantwidth,
 * N): its class (unstated: `dflt`), checked against the counts want[c]
 * per class, finite and, for a width, not negative. */
static int check_std(Rib *r, const RibParam *p, RibType type, RibClass dflt, const int want[6],
                     RibClass *cls)
{
    int per = type == RT_NORMAL ? 3 : 1;
    RibClass c = p->t.cls == RC_NONE ? dflt : p->t.cls;
    if (p->t.type != type || p->t.arraylen != 1 || p->val->is_str) {
        rib_error(r, p->line, "'%s': \"%s\" must be %s", r->req_name, p->name,
                  type == RT_NORMAL ? "normals" : "floats");
        return -1;
    }
    if (p->val->n != want[c] * per) {
        rib_error(r, p->line, "'%s': %s \"%s\" needs %d value%s, found %d", r->req_name,
                  class_names[c], p->name, want[c] * per, want[c] * per == 1 ? "" : "s",
                  p->val->n);
        return -1;
    }
    for (int i = 0; i < p->val->n; i++)
        if (!isfinite(p->val->f[i]) || (type == RT_FLOAT && p->val->f[i] < 0)) {
            rib_error(r, p->line, "'%s': \"%s\" holds %g, not a %s number", r->req_name, p->name,
                      (double)p->val->f[i], type == RT_FLOAT ? "finite non-negative" : "finite");
            return -1;
        }
    *cls = c;
    return 0;
}

static int check_primvars(Rib *r, const CurveParams *cp, const int want[6])
{
    for (int i = 0; i < cp->npv; i++) {
        const RibPv *q = &cp->pv[i];
        if (q->n != want[q->cls]) {
            rib_error(r, q->line, "'%s': %s primitive variable '%s' needs %d value%s, found %d",
                      r->req_name, class_names[q->cls], q->name, want[q->cls],
                      want[q->cls] == 1 ? "" : "s", q->n);
            return -1;
        }
    }
    return 0;
}

/* Where one segment or point takes its values from: per class, the
 * index of its one value (constant, uniform), of its two end values
 * (varying, facevarying) and of its vertex values (vertex: 2 linear, 4
 * cubic, 1 for a point). */
typedef struct {
    int uniform;
    int vary[2];
    int vert[4];
    int nvert;               /* 1, 2 or 4 */
    const float *conv;       /* a cubic's basis-to-Bezier matrix */
} Source;

/* The Bezier coefficients (nf floats each) of values x (nf floats each)
 * at the source's vertices: converted by the basis for a cubic, the
 * thirds of a line for a linear segment. */
static void bezier_of(const Source *src, const float *x, int nf, float *out)
{
    for (int c = 0; c < nf; c++) {
        if (src->nvert == 4) {
            for (int i = 0; i < 4; i++) {
                float s = 0;
                for (int j = 0; j < 4; j++)
                    s += src->conv[i * 4 + j] * x[(size_t)src->vert[j] * (size_t)nf + (size_t)c];
                out[i * nf + c] = s;
            }
        } else {
            float a = x[(size_t)src->vert[0] * (size_t)nf + (size_t)c];
            float b = x[(size_t)src->vert[1] * (size_t)nf + (size_t)c];
            for (int i = 0; i < 4; i++)
                out[i * nf + c] = a + (b - a) * (float)i / 3.0f;
        }
    }
}

/* The primitive variables of one segment or point (scene arena). */
static void attach(Rib *r, Prim *p, const CurveParams *cp, const Source *src, int point)
{
    if (!cp->npv)
        return;
    SlArena *a = &r->scene->arena;
    PrimVar *out = sl_arena_alloc(a, sizeof *out * (size_t)cp->npv);
    for (int i = 0; i < cp->npv; i++) {
        const RibPv *q = &cp->pv[i];
        PrimVar *o = &out[i];
        memset(o, 0, sizeof *o);
        o->name = q->name;
        o->type = q->type;
        o->arraylen = q->arraylen;
        o->nf = q->nf;
        int per = q->arraylen ? q->arraylen : 1;
        if (q->type == SLT_STRING) {
            o->nvals = 1;
            o->s = q->s + (size_t)(q->cls == RC_CONSTANT ? 0 : src->uniform) * (size_t)per;
            continue;
        }
        size_t nf = (size_t)q->nf;
        int one = -1;
        if (q->cls == RC_CONSTANT)
            one = 0;
        else if (q->cls == RC_UNIFORM)
            one = src->uniform;
        else if (point)
            one = src->vert[0];
        if (one >= 0) {
            o->nvals = 1;
            o->v = q->f + (size_t)one * nf;
            continue;
        }
        float *v;
        if (q->cls == RC_VERTEX && src->nvert == 4) {
            float bz[4 * 16];
            float *tmp = nf <= 16 ? bz : sl_malloc(sizeof(float) * 4 * nf);
            bezier_of(src, q->f, (int)nf, tmp);
            o->nvals = 16;
            v = sl_arena_alloc(a, sizeof(float) * nf * 16);
            for (int j = 0; j < 4; j++)
                for (int k = 0; k < 4; k++)
                    memcpy(v + (size_t)(j * 4 + k) * nf, tmp + (size_t)j * nf, sizeof(float) * nf);
            if (tmp != bz)
                sl_free(tmp);
        } else {
            const int *ends = q->cls == RC_VERTEX ? src->vert : src->vary;
            o->nvals = 4;
            v = sl_arena_alloc(a, sizeof(float) * nf * 4);
            for (int k = 0; k < 4; k++)
                memcpy(v + (size_t)k * nf, q->f + (size_t)ends[k / 2] * nf, sizeof(float) * nf);
        }
        o->v = v;
    }
    p->pv = out;
    p->npv = cp->npv;
}

/* The basis-to-Bezier matrix of the current v basis. */
static void v_conversion(const Rib *r, float conv[16])
{
    static const float mb_inv[16] = {0, 0, 0, 1, 0, 0, 1 / 3.f, 1, 0, 1 / 3.f, 2 / 3.f, 1, 1, 1, 1, 1};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            float s = 0;
            for (int k = 0; k < 4; k++)
                s += mb_inv[i * 4 + k] * r->attr->basis[1][k * 4 + j];
            conv[i * 4 + j] = s;
        }
}

/* Curves "linear"|"cubic" [nvertices] "nonperiodic"|"periodic" "P" [...]
 *        ["width" [...] | "constantwidth" w] ["N" [...]] ... */
void req_curves(Rib *r, const RibArgs *a, int variant)
{
    (void)variant;
    int pos = 0, *nverts = NULL, *nseg = NULL;
    RibParams ps = {0};
    CurveParams cp;
    const char *type = rib_take_str(r, a, &pos, "the curve type");
    if (!type)
        return;
    int cubic = !strcmp(type, "cubic");
    if (!cubic && strcmp(type, "linear") != 0) {
        rib_error(r, r->req_line, "'Curves' type '%s' is neither \"linear\" nor \"cubic\"", type);
        return;
    }
    if (pos >= a->len) {
        rib_error(r, r->req_line, "'Curves' expects [nvertices]");
        return;
    }
    const RibVal *nv = &a->data[pos++];
    if (rib_int_array(r, nv, "nvertices", &nverts) < 0)
        return;
    const char *wrap = rib_take_str(r, a, &pos, "the wrap");
    if (!wrap)
        goto done;
    int periodic = !strcmp(wrap, "periodic");
    if (!periodic && strcmp(wrap, "nonperiodic") != 0) {
        rib_error(r, r->req_line, "'Curves' wrap '%s' is neither \"periodic\" nor \"nonperiodic\"",
                  wrap);
        goto done;
    }
    if (rib_take_params(r, a, pos, &ps) < 0 || rib_need_world(r) < 0 ||
        take_params(r, &ps, &cp) != 0)
        goto done;
    int ncurves = nv->n;
    if (ncurves == 0) {
        rib_error(r, nv->line, "'Curves' has no curves (nvertices is empty)");
        goto done;
    }
    long total = rib_count_sum(r, nv->line, nverts, ncurves, cubic ? 4 : 2, "curve",
                               cubic ? "vertices (a cubic curve needs 4 or more)"
                                     : "vertices (a linear curve needs 2 or more)");
    if (total < 0)
        goto done;
    int npoints = cp.P->val->n / 3;
    if (total != npoints) {
        rib_error(r, cp.P->line, "'Curves': nvertices adds up to %ld but \"P\" has %d points", total,
                  npoints);
        goto done;
    }
    int step = cubic ? r->attr->basis_step[1] : 1;
    nseg = sl_malloc(sizeof(int) * (size_t)ncurves);
    long nvary = 0;
    for (int c = 0; c < ncurves; c++) {
        int n = nverts[c];
        if (cubic && (periodic ? n % step : (n - 4) % step)) {
            rib_error(r, nv->line, "'Curves': curve %d has %d vertices, which do not fit the v "
                      "basis step %d", c, n, step);
            goto done;
        }
        nseg[c] = cubic ? (periodic ? n / step : (n - 4) / step + 1) : (periodic ? n : n - 1);
        nvary += periodic ? nseg[c] : nseg[c] + 1;
    }
    int want[6] = {[RC_CONSTANT] = 1, [RC_UNIFORM] = ncurves, [RC_VARYING] = (int)nvary,
                   [RC_VERTEX] = npoints, [RC_FACEVARYING] = (int)nvary};
    RibClass wcls = RC_CONSTANT, ncls = RC_VARYING;
    int one[6] = {1, 1, 1, 1, 1, 1};
    if ((cp.width && check_std(r, cp.width, RT_FLOAT, RC_VARYING, want, &wcls) < 0) ||
        (cp.cwidth && check_std(r, cp.cwidth, RT_FLOAT, RC_CONSTANT, one, &wcls) < 0) ||
        (cp.N && check_std(r, cp.N, RT_NORMAL, RC_VARYING, want, &ncls) < 0) ||
        check_primvars(r, &cp, want) < 0)
        goto done;
    static const float unit_width = 1.0f;
    const float *wv = cp.width ? cp.width->val->f : cp.cwidth ? cp.cwidth->val->f : &unit_width;
    if (!cp.width)
        wcls = RC_CONSTANT;
    float conv[16];
    v_conversion(r, conv);
    int ortho = r->scene->opt.projection == PROJ_ORTHOGRAPHIC;
    for (int c = 0, vbase = 0, ybase = 0; c < ncurves; c++) {
        int n = nverts[c], ny = periodic ? nseg[c] : nseg[c] + 1;
        for (int s = 0; s < nseg[c]; s++) {
            Source src = {c, {ybase + s, ybase + (s + 1) % ny}, {0}, cubic ? 4 : 2, conv};
            for (int k = 0; k < src.nvert; k++)
                src.vert[k] = vbase + (s * step + k) % n;
            Prim *p = rib_new_prim(r, PRIM_CURVE);
            if (!p)
                goto done;
            bezier_of(&src, cp.P->val->f, 3, &p->u.curve.cv[0][0]);
            if (wcls == RC_VERTEX) {
                bezier_of(&src, wv, 1, p->u.curve.w);
            } else {
                float w0, w1;
                if (wcls == RC_CONSTANT || wcls == RC_UNIFORM)
                    w0 = w1 = wv[wcls == RC_UNIFORM ? c : 0];
                else
                    w0 = wv[src.vary[0]], w1 = wv[src.vary[1]];
                for (int i = 0; i < 4; i++)
                    p->u.curve.w[i] = w0 + (w1 - w0) * (float)i / 3.0f;
            }
            if (cp.N) {
                p->u.curve.has_N = 1;
                const float *Nv = cp.N->val->f;
                if (ncls == RC_VERTEX) {
                    bezier_of(&src, Nv, 3, &p->u.curve.N[0][0]);
                } else {
                    Source ends = src;
                    ends.nvert = 2;
                    if (ncls == RC_CONSTANT || ncls == RC_UNIFORM)
                        ends.vert[0] = ends.vert[1] = ncls == RC_UNIFORM ? c : 0;
                    else
                        ends.vert[0] = src.vary[0], ends.vert[1] = src.vary[1];
                    bezier_of(&ends, Nv, 3, &p->u.curve.N[0][0]);
                }
            }
            p->u.curve.v0 = (float)s / (float)nseg[c];
            p->u.curve.v1 = (float)(s + 1) / (float)nseg[c];
            p->u.curve.ortho = ortho;
            attach(r, p, &cp, &src, 0);
        }
        vbase += n;
        ybase += ny;
    }
done:
    sl_free(nverts);
    sl_free(nseg);
    SL_BUF_FREE(ps);
}

/* Points "P" [...] ["width" [...] | "constantwidth" w] ["N" [...]] ... */
void req_points(Rib *r, const RibArgs *a, int variant)
{
    (void)variant;
    RibParams ps = {0};
    CurveParams cp;
    if (rib_take_params(r, a, 0, &ps) < 0 || rib_need_world(r) < 0 || take_params(r, &ps, &cp) != 0)
        goto done;
    int npoints = cp.P->val->n / 3;
    int want[6] = {[RC_CONSTANT] = 1, [RC_UNIFORM] = 1, [RC_VARYING] = npoints,
                   [RC_VERTEX] = npoints, [RC_FACEVARYING] = npoints};
    int one[6] = {1, 1, 1, 1, 1, 1};
    RibClass wcls = RC_CONSTANT, ncls = RC_VARYING;
    if ((cp.width && check_std(r, cp.width, RT_FLOAT, RC_VARYING, want, &wcls) < 0) ||
        (cp.cwidth && check_std(r, cp.cwidth, RT_FLOAT, RC_CONSTANT, one, &wcls) < 0) ||
        (cp.N && check_std(r, cp.N, RT_NORMAL, RC_VARYING, want, &ncls) < 0) ||
        check_primvars(r, &cp, want) < 0)
        goto done;
    const float *wv = cp.width ? cp.width->val->f : cp.cwidth ? cp.cwidth->val->f : NULL;
    int per_point = cp.width && (wcls == RC_VARYING || wcls == RC_VERTEX || wcls == RC_FACEVARYING);
    int ortho = r->scene->opt.projection == PROJ_ORTHOGRAPHIC;
    for (int i = 0; i < npoints; i++) {
        Prim *p = rib_new_prim(r, PRIM_POINT);
        if (!p)
            goto done;
        memcpy(p->u.point.P, cp.P->val->f + 3 * (size_t)i, sizeof p->u.point.P);
        p->u.point.radius = 0.5f * (wv ? wv[per_point ? i : 0] : 1.0f);
        p->u.point.ortho = ortho;
        if (cp.N) {
            int at = ncls == RC_CONSTANT || ncls == RC_UNIFORM ? 0 : i;
            p->u.point.has_N = 1;
            memcpy(p->u.point.N, cp.N->val->f + 3 * (size_t)at, sizeof p->u.point.N);
        }
        prim_point_frame(p);
        Source src = {0, {i, i}, {i}, 1, NULL};
        attach(r, p, &cp, &src, 1);
    }
done:
    SL_BUF_FREE(ps);
}
