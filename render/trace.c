/* trace.c: the ray services of trace.h over a BVH of camera-space triangles
 * (the "world" of the ray code below is camera space: its numbers stay
 * small near what is rendered, wherever the scene's world origin is).
 *
 * trace_build tessellates the trace-visible primitives (tess.c), builds the
 * binary BVH over the triangles' boxes and centres (bvh.c), stores the
 * triangles again in its leaf order so that a leaf is one contiguous run of
 * them, and collapses it into the eight-wide SIMD BVH that rays traverse
 * (tribvh.h, which holds the triangle test). The automatic bias is 1e-4 times the diagonal of the
 * bound of all triangles (0 for a scene with none), a camera-space length
 * as the ray parameter is.
 *
 * trace_closest converts each active camera-space ray at this boundary: it
 * normalises the direction, offsets the origin by the bias, and carries both
 * to world space with the same affine map. Since the map is linear along
 * the ray, the world-space ray parameter is the camera-space distance from
 * the offset origin, so no distance needs converting back; the hit point is
 * computed in camera space from it and only the normal is transformed (by
 * the inverse transpose). The triangle test is the watertight one of Woop,
 * Benthin and Wald (JCGT 2013), so rays cannot slip between triangles that
 * share an edge; of hits at one distance the first triangle in leaf order
 * is the one reported. */
#include "trace.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "../base/base.h"
#include "../vm/services.h"
#include "bvh.h"
#include "prim.h"
#include "tess.h"
#include "trace_prep.h"
#include "tribvh.h"

typedef struct {
    float v[3][3];
} TraceTri;

/* A triangle's primitive and corner parameters, for shading hits. */
typedef struct {
    float uv[3][2];
    uint32_t prim;
} TraceTriAttr;

struct TraceScene {
    Bvh bvh;                 /* freed once `wide` is built from it */
    TriBvh wide;
    TraceTri *tris;          /* in BVH leaf order */
    TraceTriAttr *attr;      /* the same order */
    int ntris;
    Mat4 camera_to_world;
    int affine;              /* camera_to_world has no projective part */
    int identity;            /* camera_to_world is the identity: rays need no transform */
    float bias;
    float *prim_tol;         /* per Scene.prims: chord error of its triangles, camera units */
    int nprims;
    uint8_t *pvis;           /* per Scene.prims: the TRACE_SEES_* kinds of ray that see it */
    int vis_all;             /* every primitive is seen by trace and transmission rays */
    int vis_camera;          /* every primitive is seen by rays from the eye */
    uint8_t *psemi;          /* per Scene.prims: transmission rays may pass it */
    int nsemi;
};

enum { TRACE_SEES_TRACE = 1, TRACE_SEES_TRANSMISSION = 2, TRACE_SEES_CAMERA = 4 };

/* Camera to world for one ray: with an affine camera (every RIB camera built
 * from Translate/Rotate/Scale is) three multiply-adds per component in float;
 * a projective ConcatTransform falls back to the general transform. */
static inline void to_world(const TraceScene *ts, const float oc[3], const float d[3],
                            float org[3], float dir[3])
{
    const float (*m)[4] = ts->camera_to_world.m;
    if (!ts->affine) {
        mat4_point(&ts->camera_to_world, oc, org);
        mat4_vector(&ts->camera_to_world, d, dir);
        return;
    }
    for (int j = 0; j < 3; j++) {
        org[j] = oc[0] * m[0][j] + oc[1] * m[1][j] + oc[2] * m[2][j] + m[3][j];
        dir[j] = d[0] * m[0][j] + d[1] * m[1][j] + d[2] * m[2][j];
    }
}

/* Per-ray state: the triangle hit and the primitive the ray starts on. */
typedef struct {
    uint32_t hit;            /* triangle of the last reported hit */
    uint32_t own;            /* the primitive the ray starts on (UINT32_MAX: none) */
    float own_tmin;          /* its triangles' hits nearer than this are its own chords */
} TraceRayCtx;

static void set_err(char *err, size_t errlen, const char *msg)
{
    if (err && errlen)
        snprintf(err, errlen, "%s", msg);
}

/* Which rays see each primitive, and which of them transmission rays may
 * pass: those whose transmission is "shader", or "Os" with an Opacity or an
 * "Os" variable below 1. */
static void prim_rays(TraceScene *ts, const Scene *scene)
{
    int n = scene->prims.len;
    ts->pvis = sl_malloc((size_t)(n ? n : 1));
    ts->psemi = sl_malloc((size_t)(n ? n : 1));
    ts->vis_all = 1;
    ts->vis_camera = 1;
    ts->nsemi = 0;
    for (int i = 0; i < n; i++) {
        const Prim *p = &scene->prims.data[i];
        const Attributes *at = p->attr;
        float cs[3], os[3];
        uint8_t v = 0, semi = 0;
        if (at) {
            v = (at->visible_trace ? TRACE_SEES_TRACE : 0) |
                (at->transmission != TRANSMIT_TRANSPARENT ? TRACE_SEES_TRANSMISSION : 0) |
                (at->visible_camera ? TRACE_SEES_CAMERA : 0);
            semi = at->transmission == TRANSMIT_SHADER ||
                   (at->transmission == TRANSMIT_OS &&
                    (at->opacity[0] < 1 || at->opacity[1] < 1 || at->opacity[2] < 1 ||
                     (prim_vertex_color(p, 0, 0, cs, os) & 2)));
        }
        ts->pvis[i] = v;
        ts->psemi[i] = semi;
        ts->vis_all &= (v & (TRACE_SEES_TRACE | TRACE_SEES_TRANSMISSION)) ==
                       (TRACE_SEES_TRACE | TRACE_SEES_TRANSMISSION);
        ts->vis_camera &= (v & TRACE_SEES_CAMERA) != 0;
        ts->nsemi += semi;
    }
}

int trace_prim_semi(const TraceScene *ts, int prim)
{
    return ts && prim >= 0 && prim < ts->nprims && ts->psemi[prim];
}

int trace_has_semi(const TraceScene *ts)
{
    return ts && ts->nsemi > 0;
}

/* On failure: NULL, and in err a bare message for the caller to prefix. */
TraceScene *trace_build(const Scene *scene, char *err, size_t errlen)
{
    /* the triangles live in camera space, whose numbers stay small about
     * what the camera sees however far the world's origin lies (a world
     * space of 1e6-unit coordinates keeps only 1/16 of a unit in float) */
    Mat4 c2w = mat4_identity();
    TessTriBuf tb = { 0 };
    float *prim_tol = sl_malloc((size_t)(scene->prims.len ? scene->prims.len : 1) * sizeof *prim_tol);
    tess_scene(scene, &c2w, &tb, prim_tol);
    int n = tb.len;
    BvhBox *box = sl_malloc((size_t)(n ? n : 1) * sizeof *box);
    float (*centre)[3] = sl_malloc((size_t)(n ? n : 1) * sizeof *centre);
    float lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
    for (int i = 0; i < n; i++) {
        const TessTri *t = &tb.data[i];
        for (int a = 0; a < 3; a++) {
            float mn = t->p[0][a], mx = t->p[0][a];
            mn = t->p[1][a] < mn ? t->p[1][a] : mn;
            mx = t->p[1][a] > mx ? t->p[1][a] : mx;
            mn = t->p[2][a] < mn ? t->p[2][a] : mn;
            mx = t->p[2][a] > mx ? t->p[2][a] : mx;
            box[i].lo[a] = mn;
            box[i].hi[a] = mx;
            centre[i][a] = 0.5f * (mn + mx);
            lo[a] = mn < lo[a] ? mn : lo[a];
            hi[a] = mx > hi[a] ? mx : hi[a];
        }
    }
    TraceScene *ts = sl_calloc(1, sizeof *ts);
    ts->camera_to_world = c2w;
    ts->affine = c2w.m[0][3] == 0 && c2w.m[1][3] == 0 && c2w.m[2][3] == 0 && c2w.m[3][3] == 1;
    Mat4 id = mat4_identity();
    ts->identity = memcmp(&c2w, &id, sizeof id) == 0;
    if (bvh_build(&ts->bvh, box, (const float (*)[3])centre, n, NULL) != 0) {
        set_err(err, errlen, "too many triangles to trace");
        sl_free(box);
        sl_free(centre);
        SL_BUF_FREE(tb);
        sl_free(prim_tol);
        sl_free(ts);
        return NULL;
    }
    ts->ntris = n;
    ts->prim_tol = prim_tol;
    ts->nprims = scene->prims.len;
    ts->tris = sl_malloc((size_t)(n ? n : 1) * sizeof *ts->tris);
    ts->attr = sl_malloc((size_t)(n ? n : 1) * sizeof *ts->attr);
    for (int i = 0; i < n; i++) {
        const TessTri *t = &tb.data[ts->bvh.prims[i]];
        memcpy(ts->tris[i].v, t->p, sizeof ts->tris[i].v);
        memcpy(ts->attr[i].uv, t->uv, sizeof ts->attr[i].uv);
        ts->attr[i].prim = t->prim;
    }
    uint32_t *tri_prim = sl_malloc((size_t)(n ? n : 1) * sizeof *tri_prim);
    for (int i = 0; i < n; i++)
        tri_prim[i] = ts->attr[i].prim;
    int wide_rc = tribvh_build(&ts->wide, &ts->bvh, (const float (*)[3][3])ts->tris, tri_prim);
    sl_free(tri_prim);
    bvh_free(&ts->bvh);
    if (wide_rc != 0) {
        set_err(err, errlen, "too many triangles in one BVH leaf");
        sl_free(box);
        sl_free(centre);
        SL_BUF_FREE(tb);
        trace_free(ts);
        return NULL;
    }
    if (n > 0) {
        double d2 = 0;
        for (int a = 0; a < 3; a++)
            d2 += ((double)hi[a] - lo[a]) * ((double)hi[a] - lo[a]);
        ts->bias = (float)(1e-4 * sqrt(d2));
    }
    sl_free(box);
    sl_free(centre);
    SL_BUF_FREE(tb);
    prim_rays(ts, scene);
    return ts;
}

void trace_free(TraceScene *ts)
{
    if (!ts)
        return;
    bvh_free(&ts->bvh);
    tribvh_free(&ts->wide);
    sl_free(ts->tris);
    sl_free(ts->attr);
    sl_free(ts->prim_tol);
    sl_free(ts->pvis);
    sl_free(ts->psemi);
    sl_free(ts);
}

size_t trace_triangle_count(const TraceScene *ts)
{
    return ts ? (size_t)ts->ntris : 0;
}

float trace_default_bias(const TraceScene *ts)
{
    return ts ? ts->bias : 0;
}

/* The unit direction of d in out, or 0 when it has none (zero, NaN, inf). */
static inline int unit_dir(const float d[3], float out[3])
{
    float l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (l2 > 1e-30f && l2 < 1e30f) {         /* the common case: no rescaling */
        float il = 1.0f / sqrtf(l2);
        for (int k = 0; k < 3; k++)
            out[k] = d[k] * il;
        return 1;
    }
    float m = fabsf(d[0]);
    m = fabsf(d[1]) > m ? fabsf(d[1]) : m;
    m = fabsf(d[2]) > m ? fabsf(d[2]) : m;
    if (!(m > 0) || !isfinite(m) || isnan(d[0]) || isnan(d[1]) || isnan(d[2]))
        return 0;
    float im = 1.0f / m;
    float s[3] = { d[0] * im, d[1] * im, d[2] * im };
    float il = 1.0f / sqrtf(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int k = 0; k < 3; k++)
        out[k] = s[k] * il;
    return 1;
}

/* The (u, v) of world point p on triangle i, from its barycentric
 * coordinates. */
static void hit_uv(const TraceScene *ts, uint32_t i, const float p[3], float *u, float *v)
{
    const TraceTri *t = &ts->tris[i];
    double e1[3], e2[3], q[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = (double)t->v[1][k] - t->v[0][k];
        e2[k] = (double)t->v[2][k] - t->v[0][k];
        q[k] = (double)p[k] - t->v[0][k];
    }
    double d00 = 0, d01 = 0, d11 = 0, d20 = 0, d21 = 0;
    for (int k = 0; k < 3; k++) {
        d00 += e1[k] * e1[k], d01 += e1[k] * e2[k], d11 += e2[k] * e2[k];
        d20 += q[k] * e1[k], d21 += q[k] * e2[k];
    }
    double den = d00 * d11 - d01 * d01;
    double b1 = den != 0 ? (d11 * d20 - d01 * d21) / den : 0;
    double b2 = den != 0 ? (d00 * d21 - d01 * d20) / den : 0;
    b1 = b1 < 0 ? 0 : b1 > 1 ? 1 : b1;
    b2 = b2 < 0 ? 0 : b2 > 1 - b1 ? 1 - b1 : b2;
    const float (*c)[2] = ts->attr[i].uv;
    *u = (float)((1 - b1 - b2) * c[0][0] + b1 * c[1][0] + b2 * c[2][0]);
    *v = (float)((1 - b1 - b2) * c[0][1] + b1 * c[1][1] + b2 * c[2][1]);
}

void trace_closest(const TraceScene *ts, const VmRayBatch *rays, float bias,
                   VmRayHits *out, uint64_t *nrays)
{
    trace_closest_from(ts, rays, bias, NULL, out, NULL, nrays);
}

void trace_closest_info(const TraceScene *ts, const VmRayBatch *rays, float bias,
                        VmRayHits *out, TraceHitInfo *info, uint64_t *nrays)
{
    trace_closest_from(ts, rays, bias, NULL, out, info, nrays);
}

/* Rounding of a coordinate of size m through the camera-to-world map and
 * the triangle test: a few units in the last place of the larger of m and
 * the map's translation. */
static float coord_w(const TraceScene *ts)
{
    const float *t = ts->camera_to_world.m[3];
    float w = fabsf(t[0]) > fabsf(t[1]) ? fabsf(t[0]) : fabsf(t[1]);
    return fabsf(t[2]) > w ? fabsf(t[2]) : w;
}

static float coord_eps(const TraceScene *ts, float m)
{
    float w = coord_w(ts);
    w = m > w ? m : w;
    return 32.0f * FLT_EPSILON * (w > 1e-6f ? w : 1e-6f);
}


/* Start i's step inward (st->in), at least 4 eps long where it is not
 * zero; zero where it is absent or not finite. */
static void start_inward(const TraceStart *st, int i, float eps, float w[3])
{
    w[0] = w[1] = w[2] = 0;
    if (!st->in[0])
        return;
    for (int k = 0; k < 3; k++)
        w[k] = st->in[k][i];
    float l = sqrtf(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!isfinite(l))
        w[0] = w[1] = w[2] = 0;
    else if (l > 0 && l < 4 * eps)
        for (int k = 0; k < 3; k++)
            w[k] *= 4 * eps / l;
}
/* For a ray leaving point i of the start surface (its origin is P[i]): the
 * origin moved off the surface and into its face, in oc. Returns 0 when
 * the ray does not start on the surface. */
static int start_origin(const TraceScene *ts, const TraceStart *st, int i, const float o[3],
                        const float d[3], float oc[3], TraceRayCtx *c)
{
    if (!st || i < 0 || i >= st->n || o[0] != st->P[0][i] || o[1] != st->P[1][i] || o[2] != st->P[2][i])
        return 0;
    float n[3] = { st->nrm[0][i], st->nrm[1][i], st->nrm[2][i] }, un[3];
    if (!unit_dir(n, un))
        return 0;
    float m = fabsf(o[0]) > fabsf(o[1]) ? fabsf(o[0]) : fabsf(o[1]);
    m = fabsf(o[2]) > m ? fabsf(o[2]) : m;
    float eps = coord_eps(ts, m);
    float off = st->offset > eps ? st->offset : eps;
    if (!isfinite(off))
        return 0;
    float dn = un[0] * d[0] + un[1] * d[1] + un[2] * d[2];
    int own = st->prim ? st->prim[i] : -1;
    if (own >= 0 && own < ts->nprims && ts->prim_tol[own] > 0) {
        float cosine = fabsf(dn) > TRACE_OWN_MIN_COS ? fabsf(dn) : TRACE_OWN_MIN_COS;
        c->own = (uint32_t)own;
        c->own_tmin = 2 * ts->prim_tol[own] / cosine;
    }
    if (st->side[0]) {
        float sn = st->side[0][i] * un[0] + st->side[1][i] * un[1] + st->side[2][i] * un[2];
        float sd = st->side[0][i] * d[0] + st->side[1][i] * d[1] + st->side[2][i] * d[2];
        if (sn != 0 && sd != 0)
            dn = (sn < 0) == (sd < 0) ? 1.0f : -1.0f;
    }
    float side = dn < 0 ? -off : off;
    float w[3];
    start_inward(st, i, eps, w);
    for (int k = 0; k < 3; k++)
        oc[k] = o[k] + side * un[k] + w[k];
    return 1;
}

/* Lane i of the batch as the ray the BVH traces (in r), with its origin
 * moved off its start surface or by the bias (in oc; *lead: the distance
 * from the lane's origin to oc along d, *moved: whether it left a start
 * surface). 0 when the lane has no ray: no direction or a non-finite
 * origin. */
static inline int ray_prep(const TraceScene *ts, const VmRayBatch *rays, int i, float bias,
                    const TraceStart *start, TriRay *r, float oc[3], float d[3], float *lead,
                    int *moved)
{
    const float o[3] = { rays->org[0][i], rays->org[1][i], rays->org[2][i] };
    if (!unit_dir((const float[3]){ rays->dir[0][i], rays->dir[1][i], rays->dir[2][i] }, d) ||
        !isfinite(o[0]) || !isfinite(o[1]) || !isfinite(o[2]))
        return 0;
    TraceRayCtx c;
    c.own = UINT32_MAX;
    c.own_tmin = 0;
    *lead = bias;
    *moved = start && start_origin(ts, start, rays->point ? rays->point[i] : i, o, d, oc, &c);
    if (*moved) {
        *lead = 0;
        for (int k = 0; k < 3; k++)
            *lead += (oc[k] - o[k]) * d[k];
    } else {
        for (int k = 0; k < 3; k++)
            oc[k] = o[k] + bias * d[k];
    }
    if (ts->identity) {
        for (int k = 0; k < 3; k++) {
            r->org[k] = oc[k];
            r->dir[k] = d[k];
        }
    } else {
        to_world(ts, oc, d, r->org, r->dir);
    }
    r->tmin = 0;
    r->tmax = INFINITY;
    r->own = c.own;
    r->own_tmin = c.own_tmin;
    r->seen = (rays->camera ? ts->vis_camera : ts->vis_all) ? NULL : ts->pvis;
    r->want = rays->camera ? TRACE_SEES_CAMERA
            : rays->transmission ? TRACE_SEES_TRANSMISSION : TRACE_SEES_TRACE;
    return 1;
}

/* An any-hit batch whose hits nobody shades goes through the BVH
 * TRACE_BATCH rays at a time, as arrays (tribvh_any_rays: streams or
 * packets where the processor has AVX-512), and each ray gets only its
 * distance: no hit point, normal or plane distance, nor a miss's Ph and
 * Nh, which no caller of an any-hit batch reads. Its rays go point by
 * point, and what their start depends on that is the point's alone (its
 * unit normal, offset, step into the face, both origins and its chord
 * error) is worked out once for each run of rays of one point
 * (StartPoint), not once a ray. Lanes that come point by point already
 * (occlusion() hands them over so) are set up sixteen at a time where the
 * BVH's traversal is AVX-512 (trace_prep_avx512), to the same bits. */
enum { TRACE_BATCH = 1024 };

/* Whether the active lanes of a batch come point by point already (as
 * occlusion() hands its rays over), or name no points; *maxp (when not
 * NULL) the largest point an active lane names (-1: none). */
static int lanes_in_order(const VmRayBatch *rays, int *maxp)
{
    int sorted = 1, top = -1;
    for (int i = 0; i < rays->n && rays->point; i++)
        if (rays->mask[i]) {
            sorted &= rays->point[i] >= 0 && rays->point[i] >= top;
            top = rays->point[i] > top ? rays->point[i] : top;
        }
    if (maxp)
        *maxp = top;
    return sorted;
}

/* The active lanes of a batch into order; returns how many. Where the
 * lanes name their shading points, the lanes of each point together in
 * the order of the points (in lane order within a point, those naming none
 * last); otherwise in lane order. */
static int lanes_by_point(const VmRayBatch *rays, int *order)
{
    int maxp;
    if (lanes_in_order(rays, &maxp)) {
        /* in lane order, or point by point already (as occlusion() hands
         * its rays over) */
        int m = 0;
        for (int i = 0; i < rays->n; i++)
            if (rays->mask[i])
                order[m++] = i;
        return m;
    }
    int *count = sl_calloc((size_t)maxp + 3, sizeof(int));
    int m = 0;
#define LANE_KEY(i) (rays->point[i] >= 0 ? rays->point[i] : maxp + 1)
    for (int i = 0; i < rays->n; i++)
        if (rays->mask[i]) {
            count[LANE_KEY(i) + 1]++;
            m++;
        }
    for (int p = 0; p <= maxp + 1; p++)
        count[p + 1] += count[p];
    for (int i = 0; i < rays->n; i++)
        if (rays->mask[i])
            order[count[LANE_KEY(i)]++] = i;
#undef LANE_KEY
    sl_free(count);
    return m;
}

/* start_origin's per-point numbers for point i into sp (the same
 * operations in the same order). */
static void start_point(const TraceScene *ts, const TraceStart *st, int i, StartPoint *sp)
{
    sp->point = i;
    sp->ok = 0;
    if (!st || i < 0 || i >= st->n)
        return;
    const float o[3] = { st->P[0][i], st->P[1][i], st->P[2][i] };
    float n[3] = { st->nrm[0][i], st->nrm[1][i], st->nrm[2][i] };
    if (!unit_dir(n, sp->un))
        return;
    float m = fabsf(o[0]) > fabsf(o[1]) ? fabsf(o[0]) : fabsf(o[1]);
    m = fabsf(o[2]) > m ? fabsf(o[2]) : m;
    float eps = coord_eps(ts, m);
    float off = st->offset > eps ? st->offset : eps;
    if (!isfinite(off))
        return;
    int own = st->prim ? st->prim[i] : -1;
    sp->own = UINT32_MAX;
    sp->own_tol2 = 0;
    if (own >= 0 && own < ts->nprims && ts->prim_tol[own] > 0) {
        sp->own = (uint32_t)own;
        sp->own_tol2 = 2 * ts->prim_tol[own];
    }
    sp->has_side = st->side[0] != NULL;
    if (sp->has_side) {
        for (int k = 0; k < 3; k++)
            sp->side[k] = st->side[k][i];
        sp->sn = sp->side[0] * sp->un[0] + sp->side[1] * sp->un[1] + sp->side[2] * sp->un[2];
    }
    float w[3];
    start_inward(st, i, eps, w);
    for (int s = 0; s < 2; s++) {
        float side = s ? -off : off;
        for (int k = 0; k < 3; k++) {
            sp->org[s][k] = o[k] + side * sp->un[k] + w[k];
            sp->step[s][k] = sp->org[s][k] - o[k];
        }
    }
    memcpy(sp->P, o, sizeof sp->P);
    sp->ok = 1;
}

/* ray_prep for an any-hit lane whose ray has unit direction d and origin o
 * (both finite), leaving point sp when sp is not NULL: the same numbers,
 * with what depends on the point alone taken from sp: the traced ray's
 * origin and direction, own primitive and its distance, and the lead. */
__attribute__((always_inline))
static inline void any_prep(const TraceScene *ts, const StartPoint *sp, const float o[3],
                            const float d[3], float bias, float org[3], float dir[3], uint32_t *own,
                            float *own_tmin, float *lead)
{
    float oc[3];
    const int direct = ts->identity;
    float *out_org = direct ? org : oc;
    *own = UINT32_MAX;
    *own_tmin = 0;
    if (sp && sp->ok && o[0] == sp->P[0] && o[1] == sp->P[1] && o[2] == sp->P[2]) {
        float dn = sp->un[0] * d[0] + sp->un[1] * d[1] + sp->un[2] * d[2];
        if (sp->own != UINT32_MAX) {
            float cosine = fabsf(dn) > TRACE_OWN_MIN_COS ? fabsf(dn) : TRACE_OWN_MIN_COS;
            *own = sp->own;
            *own_tmin = sp->own_tol2 / cosine;
        }
        if (sp->has_side) {
            float sd = sp->side[0] * d[0] + sp->side[1] * d[1] + sp->side[2] * d[2];
            if (sp->sn != 0 && sd != 0)
                dn = (sp->sn < 0) == (sd < 0) ? 1.0f : -1.0f;
        }
        int s = dn < 0;
        float l = 0;
        for (int a = 0; a < 3; a++) {
            out_org[a] = sp->org[s][a];
            l += sp->step[s][a] * d[a];
        }
        *lead = l;
    } else {
        for (int a = 0; a < 3; a++)
            out_org[a] = o[a] + bias * d[a];
        *lead = bias;
    }
    if (direct)
        for (int a = 0; a < 3; a++)
            dir[a] = d[a];
    else
        to_world(ts, oc, d, org, dir);
}

/* c ? a : b by bits, with no branch: gcc branches on `c ? a : b` for
 * floats, and of a batch's AO rays a third or so hit, in no order a
 * predictor could learn. */
static inline float select_float(int c, float a, float b)
{
    uint32_t ua, ub, m = -(uint32_t)(c != 0);
    memcpy(&ua, &a, sizeof ua);
    memcpy(&ub, &b, sizeof ub);
    ua = (ua & m) | (ub & ~m);
    memcpy(&a, &ua, sizeof a);
    return a;
}

/* The traced ray of any-hit lane i into slot k of the arrays (leaving
 * point sp when start is not NULL, sp then the lane's point's); 0, with
 * the lane answered, when it has no ray. */
static inline int any_lane(const TraceScene *ts, const VmRayBatch *rays, int i, float bias,
                           const TraceStart *start, const StartPoint *sp, float *const org[3],
                           float *const dir[3], uint32_t *own, float *own_tmin, float *lead, int k,
                           VmRayHits *out)
{
    const float o[3] = { rays->org[0][i], rays->org[1][i], rays->org[2][i] };
    float d[3];
    if (!unit_dir((const float[3]){ rays->dir[0][i], rays->dir[1][i], rays->dir[2][i] }, d) ||
        !isfinite(o[0]) || !isfinite(o[1]) || !isfinite(o[2])) {
        out->dist[i] = VM_RAY_MISS;
        return 0;
    }
    float ro[3], rd[3];
    any_prep(ts, start ? sp : NULL, o, d, bias, ro, rd, &own[k], &own_tmin[k], &lead[k]);
    for (int a = 0; a < 3; a++) {
        org[a][k] = ro[a];
        dir[a][k] = rd[a];
    }
    return 1;
}

static uint64_t trace_any_batch(const TraceScene *ts, const VmRayBatch *rays, float bias,
                                const TraceStart *start, VmRayHits *out)
{
    uint64_t traced = 0;
    float o0[TRACE_BATCH], o1[TRACE_BATCH], o2[TRACE_BATCH], d0[TRACE_BATCH], d1[TRACE_BATCH], d2[TRACE_BATCH];
    float own_tmin[TRACE_BATCH], lead[TRACE_BATCH], t[TRACE_BATCH];
    float *const org[3] = { o0, o1, o2 }, *const dir[3] = { d0, d1, d2 };
    uint32_t own[TRACE_BATCH], hit[TRACE_BATCH];
    int lane[TRACE_BATCH];
    unsigned char found[TRACE_BATCH];
    const TriRays tr = {
        .org = { o0, o1, o2 },
        .dir = { d0, d1, d2 },
        .own = start ? own : NULL,
        .own_tmin = start ? own_tmin : NULL,
        .seen = (rays->camera ? ts->vis_camera : ts->vis_all) ? NULL : ts->pvis,
        .want = rays->camera ? TRACE_SEES_CAMERA : rays->transmission ? TRACE_SEES_TRANSMISSION : TRACE_SEES_TRACE,
    };
    StartPoint sp = { .point = INT_MIN };
    TriBvhPlan plan = TRIBVH_PLAN_PROBE;
#if defined(__x86_64__)
    /* lanes in order (point by point where they start from their points):
     * set up sixteen at a time, run by run of one point or each from its
     * own, each lane in its own slot (one without a ray left dead, an
     * origin the BVH rejects) */
    if (ts->identity && ts->wide.isa == TRIBVH_AVX512 && lanes_in_order(rays, NULL)) {
        const int each = start && !rays->point;
        PrepStart ps = { NULL, start, 0, ts->prim_tol, ts->nprims, coord_w(ts) };
        unsigned char good[TRACE_BATCH];
        for (int i = 0; i < rays->n;) {
            int k = 0, dead = 0;
            while (i < rays->n && k < TRACE_BATCH) {
                int r = TRACE_BATCH - k < rays->n - i ? TRACE_BATCH - k : rays->n - i;
                if (start && !each) {
                    int p = rays->point[i], e = 1;
                    while (e < r && rays->point[i + e] == p)
                        e++;
                    r = e;
                    if (p != sp.point)
                        start_point(ts, start, p, &sp);
                    ps.sp = &sp;
                }
                ps.first = i;
                const float *const ro[3] = { rays->org[0] + i, rays->org[1] + i, rays->org[2] + i };
                const float *const rd[3] = { rays->dir[0] + i, rays->dir[1] + i, rays->dir[2] + i };
                float *const so[3] = { o0 + k, o1 + k, o2 + k }, *const sd[3] = { d0 + k, d1 + k, d2 + k };
                int left = trace_prep_avx512(ro, rd, rays->mask + i, r, bias, start ? &ps : NULL, so, sd, own + k,
                                             own_tmin + k, lead + k, good);
                for (int j = 0; j < r; j++)
                    lane[k + j] = i + j;
                for (int j = 0; j < r && left; j++) {
                    if (good[j])
                        continue;
                    left--;
                    if (each)
                        start_point(ts, start, i + j, &sp);
                    if (rays->mask[i + j] &&
                        any_lane(ts, rays, i + j, bias, start, &sp, org, dir, own, own_tmin, lead, k + j, out))
                        continue;
                    o0[k + j] = NAN;
                    o1[k + j] = o2[k + j] = d0[k + j] = d1[k + j] = d2[k + j] = 0;
                    lane[k + j] = -1;
                    dead++;
                }
                k += r;
                i += r;
            }
            traced += (uint64_t)(k - dead);
            tribvh_any_rays(&ts->wide, &tr, k, t, hit, found, &plan);
            for (int j = 0; j < k; j++)
                if (lane[j] >= 0)
                    out->dist[lane[j]] = select_float(found[j], t[j] + lead[j], VM_RAY_MISS);
        }
        return traced;
    }
#endif
    int *order = sl_malloc((size_t)(rays->n ? rays->n : 1) * sizeof(int));
    int m = lanes_by_point(rays, order);
    for (int q = 0; q < m;) {
        int k = 0;
        for (; q < m && k < TRACE_BATCH; q++) {
            int i = order[q];
            if (start) {
                int p = rays->point ? rays->point[i] : i;
                if (p != sp.point)
                    start_point(ts, start, p, &sp);
            }
            if (any_lane(ts, rays, i, bias, start, &sp, org, dir, own, own_tmin, lead, k, out))
                lane[k++] = i;
        }
        traced += (uint64_t)k;
        tribvh_any_rays(&ts->wide, &tr, k, t, hit, found, &plan);
        for (int j = 0; j < k; j++)
            out->dist[lane[j]] = select_float(found[j], t[j] + lead[j], VM_RAY_MISS);
    }
    sl_free(order);
    return traced;
}

/* Lane i's answer to a closest-hit batch: r its traced ray (NULL when the
 * lane had none), oc, d, lead and moved as ray_prep gave them, hit whether
 * the ray met triangle tri_hit at distance r->tmax. */
static void lane_answer(const TraceScene *ts, const VmRayBatch *rays, int i, const TriRay *r,
                        const float oc[3], const float d[3], float lead, int moved, int hit,
                        uint32_t tri_hit, VmRayHits *out, TraceHitInfo *info)
{
    const float o[3] = { rays->org[0][i], rays->org[1][i], rays->org[2][i] };
    float t = hit ? r->tmax : 0;
    if (info) {
        info->prim[i] = hit ? (int32_t)ts->attr[tri_hit].prim : -1;
        info->u[i] = info->v[i] = 0.0f;
        if (hit) {
            float pw[3];
            for (int k = 0; k < 3; k++)
                pw[k] = r->org[k] + t * r->dir[k];
            hit_uv(ts, tri_hit, pw, &info->u[i], &info->v[i]);
        }
    }
    if (!hit) {
        out->dist[i] = VM_RAY_MISS;
        for (int k = 0; k < 3; k++) {
            out->ph[k][i] = o[k];
            out->nh[k][i] = 0;
        }
        return;
    }
    const TraceTri *tri = &ts->tris[tri_hit];
    float e1[3], e2[3], nw[3], nc[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = tri->v[1][k] - tri->v[0][k];
        e2[k] = tri->v[2][k] - tri->v[0][k];
    }
    nw[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nw[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nw[2] = e1[0] * e2[1] - e1[1] * e2[0];
    mat4_normal(&ts->camera_to_world, nw, nc);
    float un[3];
    if (!unit_dir(nc, un))
        un[0] = un[1] = un[2] = 0;
    float ph[3];
    for (int k = 0; k < 3; k++)
        ph[k] = oc[k] + t * d[k];
    out->dist[i] = t + lead;
    if (moved) {
        /* where the unmoved ray meets the plane of the triangle hit, so
         * a segment aimed at a point of a surface still ends there */
        float dn = 0, pn = 0;
        for (int k = 0; k < 3; k++) {
            dn += d[k] * un[k];
            pn += (ph[k] - o[k]) * un[k];
        }
        float s = pn / dn;
        if (fabsf(dn) > 1e-3f && isfinite(s))
            out->dist[i] = s > 0 ? s : 0;
    }
    for (int k = 0; k < 3; k++) {       /* ph and nh may be one array */
        out->ph[k][i] = ph[k];
        out->nh[k][i] = un[k];
    }
}

void trace_closest_from(const TraceScene *ts, const VmRayBatch *rays, float bias,
                        const TraceStart *start, VmRayHits *out, TraceHitInfo *info,
                        uint64_t *nrays)
{
    if (!(bias > 0) || !isfinite(bias))
        bias = 0;
    if (ts && rays->any_hit && !info && !(rays->transmission && ts->nsemi)) {
        uint64_t traced = trace_any_batch(ts, rays, bias, start, out);
        if (nrays)
            *nrays += traced;
        return;
    }
    uint64_t traced = 0;
    /* TRACE_BATCH lanes at a time (point by point where the lanes name
     * their points, as the any-hit path takes them: a closest hit is the
     * same in any order): their rays through tribvh_closest_batch (packets
     * where the processor has AVX-512), then each lane's answer */
    TriRay rb[TRACE_BATCH];
    float ocb[TRACE_BATCH][3], db[TRACE_BATCH][3], leadb[TRACE_BATCH];
    int movedb[TRACE_BATCH], slot[TRACE_BATCH];
    uint32_t hitb[TRACE_BATCH];
    unsigned char foundb[TRACE_BATCH];
    int *order = NULL, m = rays->n;
    if (ts && rays->point) {
        order = sl_malloc((size_t)(rays->n ? rays->n : 1) * sizeof(int));
        m = lanes_by_point(rays, order);
    }
    for (int first = 0; first < m; first += TRACE_BATCH) {
        int end = m - first < TRACE_BATCH ? m : first + TRACE_BATCH;
        int k = 0;
        for (int q = first; q < end; q++) {
            int i = order ? order[q] : q;
            slot[q - first] = -1;
            if (rays->mask[i] && ts &&
                ray_prep(ts, rays, i, bias, start, &rb[k], ocb[k], db[k], &leadb[k], &movedb[k]))
                slot[q - first] = k++;
        }
        traced += (uint64_t)k;
        if (k)
            tribvh_closest_batch(&ts->wide, rb, k, hitb, foundb);
        for (int q = first; q < end; q++) {
            int i = order ? order[q] : q;
            if (!rays->mask[i])
                continue;
            int j = slot[q - first];
            if (j < 0) {
                static const float none[3] = { 0, 0, 0 };
                lane_answer(ts, rays, i, NULL, none, none, 0, 0, 0, 0, out, info);
            } else {
                lane_answer(ts, rays, i, &rb[j], ocb[j], db[j], leadb[j], movedb[j], foundb[j], hitb[j],
                            out, info);
            }
        }
    }
    sl_free(order);
    if (nrays)
        *nrays += traced;
}
