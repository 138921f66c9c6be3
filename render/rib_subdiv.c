/* rib_subdiv.c: the SubdivisionMesh request (RISpec 3.2 section 5.5).
 *
 *   SubdivisionMesh scheme [nverts] [verts] [[tags] [nargs] [intargs]
 *       [floatargs] [[stringargs]]] "P" [...] ...
 *
 * Schemes "catmull-clark", "loop" (every face a triangle) and "bilinear";
 * tags "crease" (a chain of vertices, one sharpness or one an edge),
 * "corner" (vertices, one sharpness or one each), "hole" (faces),
 * "interpolateboundary" (0 none, 1 edges and corners, 2 edges only; 1 when
 * the tag has no integer, 0, as in PRMan, without the tag) and
 * "facevaryinginterpolateboundary" (OpenSubdiv's face-varying modes in its
 * order: 0 smooth .. 5 linear everywhere; 1, sharp corners only, when not
 * given). nargs holds two counts a tag (integers, floats) or three
 * (with strings, then a stringargs array follows). Everything is checked
 * here, with a located error for what is wrong, before OpenSubdiv sees it.
 *
 * Variables: "P" (vertex) makes the surface; other vertex variables and
 * facevarying ones (st across UV seams among them) are evaluated at the
 * limit by the mesh, a facevarying one through an OpenSubdiv face-varying
 * channel whose values are the face corners' welded where neighbouring
 * corners at one vertex agree (so a seam is wherever they differ);
 * varying ones are bilinear over each primitive (quad corners, edge
 * midpoints, face centres), uniform ones the face's, constant ones one
 * value. "st" gives s and t; "N" is ignored (the limit has its normal). */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "rib_private.h"
#include "primvar.h"
#include "subdiv.h"

typedef struct {
    int scheme;
    int nfaces, npoints;
    const int *nverts, *verts, *first;  /* first[f]: face f's first corner */
    int split;               /* quads are quartered */
} Mesh;

/* One primitive of face f: ptex face, placement, and which corner of an
 * n-gon (or -1). */
typedef struct {
    int face, corner, ptex;
    float u0, v0, scale;
} Piece;

/* The weights over face f's vertices of the varying value at corner c
 * ((0,0) (1,0) (0,1) (1,1)) of piece pc: the face's bilinear blend for a
 * quad, for an n-gon's corner k the vertex, the midpoints of its edges to
 * the next and previous vertices and the centroid. */
static void corner_weights(const Mesh *ms, const Piece *pc, int c, double *w)
{
    int n = ms->nverts[pc->face];
    for (int i = 0; i < n; i++)
        w[i] = 0;
    if (ms->scheme == OSD_LOOP) {
        w[c == 0 ? 0 : c == 1 ? 1 : 2] = 1;
        return;
    }
    if (pc->corner < 0) {
        double U = pc->u0 + (c & 1) * pc->scale, V = pc->v0 + (c >> 1) * pc->scale;
        w[0] = (1 - U) * (1 - V), w[1] = U * (1 - V), w[2] = U * V, w[3] = (1 - U) * V;
        return;
    }
    int k = pc->corner, nx = (k + 1) % n, pv = (k + n - 1) % n;
    if (c == 0) {
        w[k] = 1;
    } else if (c == 1) {
        w[k] = w[nx] = 0.5;
    } else if (c == 2) {
        w[k] = w[pv] = 0.5;
    } else {
        for (int i = 0; i < n; i++)
            w[i] = 1.0 / n;
    }
}

/* The pieces of face f (at most n of them, n >= 4); how many. */
static int face_pieces(const Mesh *ms, const OsdApi *api, OsdMesh *osd, int f, Piece *out)
{
    int n = ms->nverts[f], base = api->ptex_of_face(osd, f), count = 0;
    if (ms->scheme == OSD_LOOP) {
        out[count++] = (Piece){f, -1, base, 0, 0, -1};
    } else if (n == 4 && !ms->split) {
        out[count++] = (Piece){f, -1, base, 0, 0, 1};
    } else if (n == 4) {
        for (int j = 0; j < 2; j++)
            for (int i = 0; i < 2; i++)
                out[count++] = (Piece){f, -1, base, 0.5f * (float)i, 0.5f * (float)j, 0.5f};
    } else {
        for (int k = 0; k < n; k++)
            out[count++] = (Piece){f, k, base + k, 0, 0, 1};
    }
    int kept = 0;
    for (int i = 0; i < count; i++)
        if (api->has_surface(osd, out[i].ptex))
            out[kept++] = out[i];
    return kept;
}

/* A facevarying variable as an OpenSubdiv channel: one value index per
 * face corner, equal corners at one vertex sharing theirs. Returns the
 * number of distinct values (written to vals, total x nf at most). */
static int weld_fvar(const Mesh *ms, const RibPv *q, int total, int *index, float *vals)
{
    int nf = q->nf;
    int *start = sl_calloc((size_t)ms->npoints + 1, sizeof(int));
    int *order = sl_malloc(sizeof(int) * (size_t)(total ? total : 1));
    for (int i = 0; i < total; i++)
        start[ms->verts[i] + 1]++;
    for (int v = 0; v < ms->npoints; v++)
        start[v + 1] += start[v];
    int *fill = sl_malloc(sizeof(int) * (size_t)(ms->npoints ? ms->npoints : 1));
    memcpy(fill, start, sizeof(int) * (size_t)ms->npoints);
    for (int i = 0; i < total; i++)
        order[fill[ms->verts[i]]++] = i;
    int nvals = 0;
    for (int v = 0; v < ms->npoints; v++)
        for (int a = start[v]; a < start[v + 1]; a++) {
            int i = order[a], same = -1;
            for (int b = start[v]; b < a && same < 0; b++)
                if (!memcmp(q->f + (size_t)order[b] * nf, q->f + (size_t)i * nf,
                            sizeof(float) * (size_t)nf))
                    same = index[order[b]];
            if (same < 0) {
                memcpy(vals + (size_t)nvals * nf, q->f + (size_t)i * nf, sizeof(float) * (size_t)nf);
                same = nvals++;
            }
            index[i] = same;
        }
    sl_free(start);
    sl_free(order);
    sl_free(fill);
    return nvals;
}

typedef struct {
    SL_BUF(int) crease_v, corner_v, holes;
    SL_BUF(float) crease_w, corner_w;
    int boundary, fvar_boundary;
} Tags;

static int check_sharpness(Rib *r, int line, const char *tag, float s)
{
    if (!(s >= 0) || !isfinite(s)) {
        rib_error(r, line, "'SubdivisionMesh': '%s' sharpness %g is not a finite number >= 0",
                  tag, (double)s);
        return -1;
    }
    return 0;
}

/* The tags, their counts and arguments checked against the mesh. */
static int take_tags(Rib *r, const RibArgs *a, int at, const Mesh *ms, Tags *t, int *next)
{
    const RibVal *tv = &a->data[at];
    int ntags = tv->n;
    if (a->len < at + 4 || a->data[at + 1].is_str || a->data[at + 2].is_str ||
        a->data[at + 3].is_str || !a->data[at + 1].bracketed || !a->data[at + 2].bracketed ||
        !a->data[at + 3].bracketed) {
        rib_error(r, tv->line, "'SubdivisionMesh': [tags] must be followed by [nargs] [intargs] "
                  "[floatargs]");
        return -1;
    }
    int *nargs = NULL, *ints = NULL;
    const RibVal *iv = &a->data[at + 2], *fv = &a->data[at + 3];
    int rc = -1;
    if (rib_int_array(r, &a->data[at + 1], "nargs", &nargs) < 0)
        return -1;
    int per = a->data[at + 1].n == 3 * ntags && ntags ? 3 : 2;
    if (a->data[at + 1].n != per * ntags) {
        rib_error(r, a->data[at + 1].line, "'SubdivisionMesh': nargs has %d values for %d tags "
                  "(2 or 3 a tag)", a->data[at + 1].n, ntags);
        goto done;
    }
    *next = at + 4;
    if (per == 3) {
        if (a->len < at + 5 || !a->data[at + 4].is_str || !a->data[at + 4].bracketed) {
            rib_error(r, a->data[at + 1].line, "'SubdivisionMesh': three counts a tag need a "
                      "[stringargs] array after [floatargs]");
            goto done;
        }
        *next = at + 5;
    }
    if (rib_int_array(r, iv, "intargs", &ints) < 0)
        goto done;
    long ni = 0, nfl = 0, ns = 0;
    for (int k = 0; k < ntags; k++) {
        ni += nargs[per * k], nfl += nargs[per * k + 1];
        if (per == 3)
            ns += nargs[per * k + 2];
    }
    if (ni != iv->n || nfl != fv->n || (per == 3 && ns != a->data[at + 4].n)) {
        rib_error(r, a->data[at + 1].line, "'SubdivisionMesh': nargs asks for %ld integer, %ld "
                  "float arguments; intargs has %d, floatargs %d", ni, nfl, iv->n, fv->n);
        goto done;
    }
    const int *ip = ints;
    const float *fp = fv->f;
    for (int k = 0; k < ntags; ip += nargs[per * k], fp += nargs[per * k + 1], k++) {
        const char *tag = tv->s[k];
        int n_i = nargs[per * k], n_f = nargs[per * k + 1];
        if (!strcmp(tag, "interpolateboundary") || !strcmp(tag, "facevaryinginterpolateboundary")) {
            int fvar = tag[0] == 'f', mx = fvar ? 5 : 2;
            int val = n_i ? ip[0] : 1;
            if (n_f)
                rib_warning(r, tv->line, "'SubdivisionMesh': '%s' takes no float arguments (%d "
                            "ignored)", tag, n_f);
            if (n_i > 1 || val > mx) {
                rib_error(r, tv->line, "'SubdivisionMesh': '%s' takes at most one integer, "
                          "0 to %d", tag, mx);
                goto done;
            }
            *(fvar ? &t->fvar_boundary : &t->boundary) = val;
        } else if (!strcmp(tag, "crease")) {
            if (n_i < 2 || (n_f != 1 && n_f != n_i - 1)) {
                rib_error(r, tv->line, "'SubdivisionMesh': 'crease' needs two or more vertices "
                          "and one sharpness (or one an edge), found %d and %d", n_i, n_f);
                goto done;
            }
            if (rib_check_indices(r, iv->line, ip, n_i, ms->npoints) < 0)
                goto done;
            for (int e = 0; e + 1 < n_i; e++) {
                float s = fp[n_f == 1 ? 0 : e];
                if (check_sharpness(r, fv->line, tag, s) < 0)
                    goto done;
                SL_PUSH(t->crease_v, ip[e]);
                SL_PUSH(t->crease_v, ip[e + 1]);
                SL_PUSH(t->crease_w, s);
            }
        } else if (!strcmp(tag, "corner")) {
            if (n_i < 1 || (n_f != 1 && n_f != n_i)) {
                rib_error(r, tv->line, "'SubdivisionMesh': 'corner' needs vertices and one "
                          "sharpness (or one each), found %d and %d", n_i, n_f);
                goto done;
            }
            if (rib_check_indices(r, iv->line, ip, n_i, ms->npoints) < 0)
                goto done;
            for (int e = 0; e < n_i; e++) {
                float s = fp[n_f == 1 ? 0 : e];
                if (check_sharpness(r, fv->line, tag, s) < 0)
                    goto done;
                SL_PUSH(t->corner_v, ip[e]);
                SL_PUSH(t->corner_w, s);
            }
        } else if (!strcmp(tag, "hole")) {
            if (n_f)
                rib_warning(r, tv->line, "'SubdivisionMesh': 'hole' takes face indices only (%d "
                            "float arguments ignored)", n_f);
            for (int e = 0; e < n_i; e++) {
                if (ip[e] >= ms->nfaces) {
                    rib_error(r, iv->line, "'SubdivisionMesh': hole face %d out of range (%d "
                              "faces)", ip[e], ms->nfaces);
                    goto done;
                }
                SL_PUSH(t->holes, ip[e]);
            }
        } else {
            rib_warning(r, tv->line, "unknown 'SubdivisionMesh' tag '%s' (ignored)", tag);
        }
    }
    rc = 0;
done:
    sl_free(nargs);
    sl_free(ints);
    return rc;
}

/* The request's variables: P, and the others as primitive variables;
 * checked against their classes' counts. */
static int take_vars(Rib *r, const RibParams *ps, const Mesh *ms, int total, const float **P,
                     RibPv *pv, int *npv)
{
    *P = NULL;
    *npv = 0;
    const RibParam *pP = NULL;
    for (int i = 0; i < ps->len; i++) {
        const RibParam *p = &ps->data[i];
        if (!strcmp(p->name, "P")) {
            pP = p;
            continue;
        }
        if (!strcmp(p->name, "N") || !strcmp(p->name, "s") || !strcmp(p->name, "t") ||
            !strcmp(p->name, "Pw") || !strcmp(p->name, "Pz")) {
            rib_warning(r, p->line, "'SubdivisionMesh' parameter '%s' is not supported (ignored)",
                        p->name);
            continue;
        }
        if (*npv == 64) {
            rib_error(r, p->line, "'SubdivisionMesh': more than 64 primitive variables");
            return -1;
        }
        RibPv q;
        int rc = rib_take_primvar(r, p, &q);
        if (rc < 0)
            return -1;
        if (rc > 0)
            continue;
        if (p->t.cls == RC_NONE && (!strcmp(p->name, "st") || !strcmp(p->name, "Cs") ||
                                    !strcmp(p->name, "Os")))
            q.cls = RC_VARYING;
        pv[(*npv)++] = q;
    }
    if (!pP) {
        rib_error(r, r->req_line, "'SubdivisionMesh' without \"P\"");
        return -1;
    }
    if (pP->t.type != RT_POINT || pP->t.arraylen != 1 || pP->val->is_str || pP->val->n % 3 ||
        pP->val->n == 0) {
        rib_error(r, pP->line, "'SubdivisionMesh': \"P\" must be points (a multiple of 3 "
                  "numbers), found %d values", pP->val->n);
        return -1;
    }
    for (int i = 0; i < pP->val->n; i++)
        if (!isfinite(pP->val->f[i])) {
            rib_error(r, pP->line, "'SubdivisionMesh': \"P\" holds a non-finite number");
            return -1;
        }
    *P = pP->val->f;
    static const char *const names[] = {
        [RC_CONSTANT] = "constant", [RC_UNIFORM] = "uniform", [RC_VARYING] = "varying",
        [RC_VERTEX] = "vertex", [RC_FACEVARYING] = "facevarying",
    };
    int npoints = pP->val->n / 3;
    int want[RC_FACEVARYING + 1] = {0, 1, ms->nfaces, npoints, npoints, total};
    for (int i = 0; i < *npv; i++) {
        const RibPv *q = &pv[i];
        if (q->n != want[q->cls]) {
            rib_error(r, q->line, "'SubdivisionMesh': %s primitive variable '%s' needs %d "
                      "value%s, found %d", names[q->cls], q->name, want[q->cls],
                      want[q->cls] == 1 ? "" : "s", q->n);
            return -1;
        }
        if (!strcmp(q->name, "st") && (q->type != SLT_FLOAT || q->nf != 2)) {
            rib_error(r, q->line, "'SubdivisionMesh': \"st\" must be float[2]");
            return -1;
        }
    }
    return npoints;
}

/* The points of the once-refined mesh that primitive corners can be: a
 * vertex, the midpoint of edge (a, b), the centre of face f. */
static uint64_t vertex_key(int a)
{
    return (uint64_t)a << 2;
}

static uint64_t mid_key(int a, int b)
{
    int lo = a < b ? a : b, hi = a < b ? b : a;
    return (((uint64_t)lo << 31 | (uint64_t)hi) << 2) | 1;
}

static uint64_t centre_key(int f)
{
    return (uint64_t)f << 2 | 2;
}

/* The points at piece pc's corners (0,0) (1,0) (0,1) (1,1). */
static void piece_corners(const Mesh *ms, const Piece *pc, uint64_t key[4])
{
    const int *fv = ms->verts + ms->first[pc->face];
    int n = ms->nverts[pc->face];
    if (ms->scheme == OSD_LOOP) {
        key[0] = vertex_key(fv[0]), key[1] = vertex_key(fv[1]);
        key[2] = key[3] = vertex_key(fv[2]);
    } else if (pc->corner >= 0) {
        int k = pc->corner, nx = (k + 1) % n, pv = (k + n - 1) % n;
        key[0] = vertex_key(fv[k]), key[1] = mid_key(fv[k], fv[nx]);
        key[2] = mid_key(fv[pv], fv[k]), key[3] = centre_key(pc->face);
    } else {
        /* a quad's ptex points at half steps: (0,0) a, (1,0) b, (1,1) c, (0,1) d */
        for (int c = 0; c < 4; c++) {
            int i = (int)lrintf(2 * (pc->u0 + (float)(c & 1) * pc->scale));
            int j = (int)lrintf(2 * (pc->v0 + (float)(c >> 1) * pc->scale));
            static const int corner_of[3][3] = {{0, -1, 3}, {-1, -1, -1}, {1, -1, 2}};
            int at = corner_of[i][j];
            if (at >= 0)
                key[c] = vertex_key(fv[at]);
            else if (i == 1 && j == 1)
                key[c] = centre_key(pc->face);
            else if (j == 0)
                key[c] = mid_key(fv[0], fv[1]);
            else if (i == 2)
                key[c] = mid_key(fv[1], fv[2]);
            else if (j == 2)
                key[c] = mid_key(fv[3], fv[2]);
            else
                key[c] = mid_key(fv[0], fv[3]);
        }
    }
}

/* Open addressing from a pair of keys to the first value stored. */
typedef struct {
    uint64_t *k;
    int *val;
    size_t cap;
} KeyMap;

static int keymap_get_or_put(KeyMap *m, uint64_t a, uint64_t b, int val)
{
    uint64_t h = (a * 0x9e3779b97f4a7c15ull) ^ (b + 0x632be59bd9b4e019ull + (a << 6));
    h ^= h >> 29;
    for (size_t i = (size_t)h & (m->cap - 1);; i = (i + 1) & (m->cap - 1)) {
        if (m->val[i] < 0) {
            m->k[2 * i] = a, m->k[2 * i + 1] = b, m->val[i] = val;
            return val;
        }
        if (m->k[2 * i] == a && m->k[2 * i + 1] == b)
            return m->val[i];
    }
}

/* Each primitive's canonical boundary: a corner at the first primitive's
 * corner on the same point, an edge along the first primitive's edge
 * between the same points (turned when it runs the other way). */
static void link_boundaries(const Mesh *ms, Prim *prims, const Piece *pcs, int n)
{
    static const int from[4] = {0, 1, 2, 0}, to[4] = {1, 3, 3, 2};
    uint64_t (*keys)[4] = sl_malloc(sizeof *keys * (size_t)(n ? n : 1));
    KeyMap pm, em;
    size_t cap = 16;
    while (cap < (size_t)n * 8)
        cap *= 2;
    pm.cap = em.cap = cap;
    pm.k = sl_malloc(sizeof(uint64_t) * 2 * cap), em.k = sl_malloc(sizeof(uint64_t) * 2 * cap);
    pm.val = sl_malloc(sizeof(int) * cap), em.val = sl_malloc(sizeof(int) * cap);
    memset(pm.val, 0xff, sizeof(int) * cap);
    memset(em.val, 0xff, sizeof(int) * cap);
    for (int i = 0; i < n; i++) {
        Prim *p = &prims[i];
        piece_corners(ms, &pcs[i], keys[i]);
        for (int c = 0; c < 4; c++) {
            double U, V, u = c & 1, v = c >> 1;
            if (p->u.subdiv.scale < 0)
                U = u * (1 - v), V = v;
            else
                U = p->u.subdiv.u0 + u * p->u.subdiv.scale, V = p->u.subdiv.v0 + v * p->u.subdiv.scale;
            p->u.subdiv.corner[c].ptex = p->u.subdiv.ptex;
            p->u.subdiv.corner[c].U = (float)U, p->u.subdiv.corner[c].V = (float)V;
        }
        for (int e = 0; e < 4; e++) {
            p->u.subdiv.edge[e].ptex = p->u.subdiv.ptex;
            p->u.subdiv.edge[e].U0 = p->u.subdiv.corner[from[e]].U;
            p->u.subdiv.edge[e].V0 = p->u.subdiv.corner[from[e]].V;
            p->u.subdiv.edge[e].dU = p->u.subdiv.corner[to[e]].U - p->u.subdiv.corner[from[e]].U;
            p->u.subdiv.edge[e].dV = p->u.subdiv.corner[to[e]].V - p->u.subdiv.corner[from[e]].V;
        }
    }
    for (int i = 0; i < n; i++) {
        Prim *p = &prims[i];
        for (int c = 0; c < 4; c++) {
            int o = keymap_get_or_put(&pm, keys[i][c], 0, 4 * i + c);
            p->u.subdiv.corner[c] = prims[o / 4].u.subdiv.corner[o % 4];
        }
        for (int e = 0; e < 4; e++) {
            uint64_t a = keys[i][from[e]], b = keys[i][to[e]];
            int o = keymap_get_or_put(&em, a < b ? a : b, a < b ? b : a, 4 * i + e);
            if (o == 4 * i + e)
                continue;
            const Prim *q = &prims[o / 4];
            int eq = o % 4;
            p->u.subdiv.edge[e] = q->u.subdiv.edge[eq];
            if (keys[o / 4][from[eq]] != a) {
                p->u.subdiv.edge[e].U0 += p->u.subdiv.edge[e].dU;
                p->u.subdiv.edge[e].V0 += p->u.subdiv.edge[e].dV;
                p->u.subdiv.edge[e].dU = -p->u.subdiv.edge[e].dU;
                p->u.subdiv.edge[e].dV = -p->u.subdiv.edge[e].dV;
            }
        }
    }
    sl_free(keys);
    sl_free(pm.k), sl_free(em.k), sl_free(pm.val), sl_free(em.val);
}

/* The mesh's primitives: their variables and (s, t). */
static void emit_prims(Rib *r, const Mesh *ms, SubdivMesh *sm, const RibPv *pv, int npv,
                       const int *var_of)
{
    int first = r->scene->prims.len;
    Piece pieces[64];
    Piece *pcs = pieces;
    int maxn = 4;
    for (int f = 0; f < ms->nfaces; f++)
        maxn = ms->nverts[f] > maxn ? ms->nverts[f] : maxn;
    if (maxn > 64)
        pcs = sl_malloc(sizeof *pcs * (size_t)maxn);
    double *w = sl_malloc(sizeof(double) * (size_t)maxn);
    SL_BUF(Piece) made = {0};
    for (int f = 0; f < ms->nfaces; f++) {
        int np = face_pieces(ms, sm->api, sm->osd, f, pcs);
        const int *fv = ms->verts + ms->first[f];
        for (int k = 0; k < np; k++) {
            const Piece *pc = &pcs[k];
            Prim *p = rib_new_prim(r, PRIM_SUBDIV);
            if (!p)
                goto done;
            SL_PUSH(made, *pc);
            p->u.subdiv.mesh = sm;
            p->u.subdiv.ptex = pc->ptex;
            p->u.subdiv.u0 = pc->u0, p->u.subdiv.v0 = pc->v0, p->u.subdiv.scale = pc->scale;
            for (int c = 0; c < 4; c++) {
                float U = pc->scale < 0 ? (c == 1 ? 1.0f : 0.0f) : pc->u0 + (float)(c & 1) * pc->scale;
                float V = pc->scale < 0 ? (c >= 2 ? 1.0f : 0.0f) : pc->v0 + (float)(c >> 1) * pc->scale;
                p->u.subdiv.st[c][0] = U, p->u.subdiv.st[c][1] = V;
            }
            int nout = 0;
            PrimVar *out = npv ? sl_arena_alloc(&r->scene->arena, sizeof *out * (size_t)npv) : NULL;
            for (int i = 0; i < npv; i++) {
                const RibPv *q = &pv[i];
                int is_st = !strcmp(q->name, "st");
                if (var_of[i] >= 0) {
                    if (is_st)
                        continue;
                    PrimVar *o = &out[nout++];
                    memset(o, 0, sizeof *o);
                    o->name = q->name, o->type = q->type, o->arraylen = q->arraylen, o->nf = q->nf;
                    o->nvals = 0, o->limit = var_of[i];
                    continue;
                }
                int nv = q->cls == RC_VARYING ? 4 : 1, nf = q->nf;
                float *v = nf ? sl_arena_alloc(&r->scene->arena, sizeof(float) * (size_t)(nf * nv))
                              : NULL;
                if (q->cls == RC_VARYING) {
                    for (int c = 0; c < 4; c++) {
                        corner_weights(ms, pc, c, w);
                        for (int e = 0; e < nf; e++) {
                            double s = 0;
                            for (int j = 0; j < ms->nverts[f]; j++)
                                s += w[j] * q->f[(size_t)fv[j] * nf + e];
                            v[c * nf + e] = (float)s;
                        }
                    }
                } else if (nf) {
                    int at = q->cls == RC_CONSTANT ? 0 : f;
                    memcpy(v, q->f + (size_t)at * nf, sizeof(float) * (size_t)nf);
                }
                if (is_st) {
                    for (int c = 0; c < 4; c++)
                        for (int e = 0; e < 2; e++)
                            p->u.subdiv.st[c][e] = v[(nv == 4 ? c : 0) * 2 + e];
                    continue;
                }
                PrimVar *o = &out[nout++];
                memset(o, 0, sizeof *o);
                o->name = q->name, o->type = q->type, o->arraylen = q->arraylen, o->nf = nf;
                o->nvals = nv, o->v = v;
                if (q->type == SLT_STRING) {
                    int per = q->arraylen ? q->arraylen : 1;
                    o->s = q->s + (size_t)(q->cls == RC_CONSTANT ? 0 : f) * (size_t)per;
                }
            }
            p->pv = out;
            p->npv = nout;
        }
    }
done:
    link_boundaries(ms, r->scene->prims.data + first, made.data, made.len);
    subdiv_measure(sm, r->scene->prims.data + first, r->scene->prims.len - first);
    SL_BUF_FREE(made);
    if (pcs != pieces)
        sl_free(pcs);
    sl_free(w);
}

void req_subdivisionmesh(Rib *r, const RibArgs *a, int variant)
{
    RibParams ps = {0};
    Tags tags = {0};
    int *nverts = NULL, *verts = NULL, *first = NULL, *fvn = NULL;
    int **fvi = NULL;
    float *vdata = NULL;
    RibPv *pv = NULL;
    int var_of[64];
    OsdMesh *osd = NULL;
    if (a->len < 3 || !a->data[0].is_str || a->data[0].n != 1 || a->data[1].is_str ||
        a->data[2].is_str) {
        rib_error(r, r->req_line, "'SubdivisionMesh' expects a scheme, [nverts] and [verts]");
        return;
    }
    Mesh ms = {0};
    const char *scheme = a->data[0].s[0];
    if (!strcmp(scheme, "catmull-clark")) {
        ms.scheme = OSD_CATMARK;
    } else if (!strcmp(scheme, "loop")) {
        ms.scheme = OSD_LOOP;
    } else if (!strcmp(scheme, "bilinear")) {
        ms.scheme = OSD_BILINEAR;
    } else {
        rib_warning(r, a->data[0].line, "unknown subdivision scheme '%s' (using "
                    "\"catmull-clark\")", scheme);
        ms.scheme = OSD_CATMARK;
    }
    if (rib_int_array(r, &a->data[1], "nverts", &nverts) < 0 ||
        rib_int_array(r, &a->data[2], "verts", &verts) < 0)
        goto done;
    ms.nfaces = a->data[1].n;
    ms.nverts = nverts;
    ms.verts = verts;
    long total = rib_count_sum(r, a->data[1].line, nverts, ms.nfaces, 3, "face", "vertices");
    if (total < 0)
        goto done;
    if (total != a->data[2].n) {
        rib_error(r, a->data[2].line, "'SubdivisionMesh': nverts adds up to %ld but verts has "
                  "%d", total, a->data[2].n);
        goto done;
    }
    if (ms.nfaces == 0) {
        rib_error(r, a->data[1].line, "'SubdivisionMesh' with no faces");
        goto done;
    }
    first = sl_malloc(sizeof(int) * (size_t)ms.nfaces);
    for (int f = 0, at = 0; f < ms.nfaces; at += nverts[f], f++) {
        first[f] = at;
        if (ms.scheme == OSD_LOOP && nverts[f] != 3) {
            rib_error(r, a->data[1].line, "'SubdivisionMesh' \"loop\": face %d has %d vertices "
                      "(a loop mesh is triangles)", f, nverts[f]);
            goto done;
        }
        ms.split |= ms.scheme != OSD_LOOP && nverts[f] != 4;
    }
    ms.first = first;
    int pos = 3;
    tags.fvar_boundary = 1;
    if (a->len > 3 && a->data[3].is_str && a->data[3].bracketed) {
        /* P's count is not known yet: tags are checked against verts' range */
        int maxv = 0;
        for (long i = 0; i < total; i++)
            maxv = verts[i] + 1 > maxv ? verts[i] + 1 : maxv;
        ms.npoints = maxv;
        if (take_tags(r, a, 3, &ms, &tags, &pos) < 0)
            goto done;
    }
    if (rib_take_params(r, a, pos, &ps) < 0 || rib_need_world(r) < 0)
        goto done;
    pv = sl_malloc(sizeof *pv * 64);
    int npv;
    const float *P;
    int npoints = take_vars(r, &ps, &ms, (int)total, &P, pv, &npv);
    if (npoints < 0)
        goto done;
    if (rib_check_indices(r, a->data[2].line, verts, (int)total, npoints) < 0)
        goto done;
    ms.npoints = npoints;
    for (int i = 0; i < tags.crease_v.len; i++)
        if (rib_check_indices(r, r->req_line, &tags.crease_v.data[i], 1, npoints) < 0)
            goto done;
    for (int i = 0; i < tags.corner_v.len; i++)
        if (rib_check_indices(r, r->req_line, &tags.corner_v.data[i], 1, npoints) < 0)
            goto done;
    rib_check_extent(r, r->req_line, P, npoints);

    char err[512];
    const OsdApi *api = subdiv_api(err, sizeof err);
    if (!api) {
        rib_error(r, r->req_line, "'SubdivisionMesh': %s", err);
        goto done;
    }
    int nfvar = 0, vertex_nf = 0;
    for (int i = 0; i < npv; i++) {
        var_of[i] = -1;
        if (pv[i].cls == RC_FACEVARYING && pv[i].nf)
            nfvar++;
        if (pv[i].cls == RC_VERTEX && pv[i].nf)
            vertex_nf += pv[i].nf;
    }
    fvi = sl_calloc((size_t)(nfvar ? nfvar : 1), sizeof *fvi);
    fvn = sl_calloc((size_t)(nfvar ? nfvar : 1), sizeof *fvn);
    for (int i = 0, c = 0; i < npv; i++)
        if (pv[i].cls == RC_FACEVARYING && pv[i].nf) {
            fvi[c] = sl_malloc(sizeof(int) * (size_t)total);
            c++;
        }
    OsdTopology t = {0};
    t.scheme = ms.scheme;
    t.nverts = npoints;
    t.nfaces = ms.nfaces;
    t.face_nverts = nverts;
    t.face_verts = verts;
    t.boundary = tags.boundary;
    t.fvar_boundary = tags.fvar_boundary;
    t.ncreases = tags.crease_w.len;
    t.crease_verts = tags.crease_v.data;
    t.crease_sharpness = tags.crease_w.data;
    t.ncorners = tags.corner_w.len;
    t.corner_verts = tags.corner_v.data;
    t.corner_sharpness = tags.corner_w.data;
    t.nholes = tags.holes.len;
    t.holes = tags.holes.data;
    /* the welded channels: indices now, values refined after create */
    float **chan_vals = sl_calloc((size_t)(nfvar ? nfvar : 1), sizeof *chan_vals);
    for (int i = 0, c = 0; i < npv; i++)
        if (pv[i].cls == RC_FACEVARYING && pv[i].nf) {
            chan_vals[c] = sl_malloc(sizeof(float) * (size_t)(total * pv[i].nf));
            fvn[c] = weld_fvar(&ms, &pv[i], (int)total, fvi[c], chan_vals[c]);
            c++;
        }
    t.nfvar = nfvar;
    t.fvar_nvalues = fvn;
    t.fvar_index = (const int *const *)fvi;
    err[0] = 0;
    osd = api->create(&t, err, sizeof err);
    if (!osd) {
        rib_error(r, r->req_line, "'SubdivisionMesh': %s", err);
    } else {
        if (err[0])
            rib_warning(r, r->req_line, "'SubdivisionMesh': OpenSubdiv: %s", err);
        api->set_vertex(osd, 0, P, 3);
        SubdivMesh *sm = subdiv_mesh_new(api, osd);
        osd = NULL;
        SL_PUSH(r->scene->subdivs, sm);
        sm->vars = sl_malloc(sizeof *sm->vars * (size_t)(npv ? npv : 1));
        if (vertex_nf) {
            vdata = sl_malloc(sizeof(float) * (size_t)npoints * (size_t)vertex_nf);
            for (int i = 0, off = 0; i < npv; i++)
                if (pv[i].cls == RC_VERTEX && pv[i].nf) {
                    for (int v = 0; v < npoints; v++)
                        memcpy(vdata + (size_t)v * vertex_nf + off, pv[i].f + (size_t)v * pv[i].nf,
                               sizeof(float) * (size_t)pv[i].nf);
                    sm->vars[sm->nvars] = (SubdivVar){SUBDIV_VERTEX, 0, off, pv[i].nf};
                    var_of[i] = sm->nvars++;
                    off += pv[i].nf;
                }
            api->set_vertex(sm->osd, 1, vdata, vertex_nf);
            sm->vertex_nf = vertex_nf;
        }
        for (int i = 0, c = 0; i < npv; i++)
            if (pv[i].cls == RC_FACEVARYING && pv[i].nf) {
                api->set_fvar(sm->osd, c, chan_vals[c], pv[i].nf);
                sm->vars[sm->nvars] = (SubdivVar){SUBDIV_FVAR, c, 0, pv[i].nf};
                var_of[i] = sm->nvars++;
                c++;
            }
        for (int i = 0; i < npv; i++)
            if (var_of[i] >= 0 && !strcmp(pv[i].name, "st"))
                sm->st = var_of[i];
        emit_prims(r, &ms, sm, pv, npv, var_of);
    }
    for (int c = 0; c < nfvar; c++) {
        sl_free(fvi[c]);
        sl_free(chan_vals[c]);
    }
    sl_free(chan_vals);
done:
    sl_free(nverts);
    sl_free(verts);
    sl_free(first);
    sl_free(fvn);
    sl_free(fvi);
    sl_free(vdata);
    sl_free(pv);
    SL_BUF_FREE(tags.crease_v);
    SL_BUF_FREE(tags.corner_v);
    SL_BUF_FREE(tags.holes);
    SL_BUF_FREE(tags.crease_w);
    SL_BUF_FREE(tags.corner_w);
    SL_BUF_FREE(ps);
}
