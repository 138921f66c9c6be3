/* shade.c: shading a diced grid, and the services rendrib offers shaders.
 *
 * shade_grid fills the grid's remaining shading globals (Cs and Os from the
 * attributes, Ci = 0 and Oi = Os before the shader runs), hands every slab
 * to the VM in place and runs the surface instance, or the built-in default
 * surface Ci = Os Cs (0.2 + 0.8 |N . normalize(I)|), Oi = Os when the
 * primitive has none (Ci premultiplied by Oi, as RenderMan shaders leave
 * it, so the hider composites colours directly). Afterwards every
 * non-finite Ci/Oi value is replaced by 0 and counted.
 *
 * The services: rayhittest goes to trace_closest_from with the grid's ray
 * bias (Attribute "trace" "bias", or the scene's automatic bias) and the
 * grid as the rays' start, so rays from its points leave the surface along
 * its normal and, from its boundary, from just inside it (rays of the
 * frame's occlusion records, free_origin, with the scene's bias and no
 * start); aostore hands out the frame's one store of them; diag prints
 * each (file, line, message) once per render however many grids and
 * threads report it; print writes to stdout under the shared lock. The host
 * pointer is the thread's ShadeHost, so ray counts and trace times are
 * per-thread counters summed by reyes.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "shade.h"
#include "prim.h"
#include "primvar.h"
#include "texture.h"
#include "bake.h"
#include "../vm/aocache.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void report_tex_warning(void *ctx, const char *msg)
{
    warn_once(ctx, VM_DIAG_WARNING, NULL, 0, msg);
}

void shade_shared_init(ShadeShared *sh)
{
    memset(sh, 0, sizeof *sh);
    warn_init(&sh->warn);
    pthread_mutex_init(&sh->lock, NULL);
    pthread_mutex_init(&sh->trace_lock, NULL);
    sh->out = stdout;
    sh->tex = tex_system_new(NULL);
    tex_system_set_warn(sh->tex, report_tex_warning, &sh->warn);
    sh->bake = bake_set_new();
    sh->aostore = vm_aostore_new();
}

static void report_bake(void *ctx, const char *msg)
{
    warn_once(ctx, VM_DIAG_ERROR, NULL, 0, msg);
}

int shade_shared_write_bakes(ShadeShared *sh)
{
    return bake_write(sh->bake, report_bake, &sh->warn) ? -1 : 0;
}

void shade_shared_free(ShadeShared *sh)
{
    trace_free(sh->lazy_trace);
    vm_aostore_free(sh->aostore);
    pthread_mutex_destroy(&sh->trace_lock);
    tex_system_free(sh->tex);
    bake_set_free(sh->bake);
    pthread_mutex_destroy(&sh->lock);
    warn_free(&sh->warn);
}

/* The scene's BVH: the one built before the render, or the lazy one built
 * at the first ray of a light (every thread waits for the one build). */
static const TraceScene *host_trace(ShadeHost *h)
{
    if (h->trace || !h->shared->lazy_scene)
        return h->trace;
    ShadeShared *sh = h->shared;
    pthread_mutex_lock(&sh->trace_lock);
    if (!sh->lazy_built) {
        double t0 = now();
        char err[256] = "";
        sh->lazy_trace = trace_build(sh->lazy_scene, err, sizeof err);
        sh->t_lazy_bvh = now() - t0;
        sh->lazy_built = 1;
        if (!sh->lazy_trace) {
            char msg[320];
            snprintf(msg, sizeof msg, "cannot build the ray-tracing scene: %s", err);
            warn_once(&sh->warn, VM_DIAG_ERROR, NULL, 0, msg);
            atomic_store(&sh->failed, 1);
        }
    }
    pthread_mutex_unlock(&sh->trace_lock);
    h->trace = sh->lazy_trace;
    return h->trace;
}

/* The ray bias of the grid being shaded: its Attribute "trace" "bias", or
 * the scene's automatic one. */
static float host_bias(ShadeHost *h)
{
    const TraceScene *ts = host_trace(h);
    return h->bias >= 0.0f ? h->bias : ts ? trace_default_bias(ts) : 0.0f;
}

/* The start of a grid's rays (trace.h): each point's normal, its
 * primitive (a packed grid's blocks are its faces in order, from the
 * grid's primitive on) and, for a grid with its topology (a diced grid,
 * or each block of a packed one), a step of 1/TRACE_IN_STEPS of the way to
 * its inner neighbour for a point on the grid's boundary, so rays from a
 * face's edge start inside the face. The normal is the cross
 * product of the grid's central differences (one-sided at the boundary);
 * where that vanishes (a pole), or on a hit grid without topology, Ng or
 * N of the grid when it has them. A ray leaves by the side of the grid's
 * N, the normal shaders cast their rays about, where the grid has it. */
enum { TRACE_IN_STEPS = 256 };

static void make_start(ShadeHost *h)
{
    const Grid *g = h->start_grid;
    TraceStart *st = &h->start;
    memset(st, 0, sizeof *st);
    const float *P = g->slab[GL_P];
    if (!P || g->n <= 0)
        return;
    int n = g->n, S = g->stride;
    VmBlock one = { 0, g->nu, g->nv, 0, 0 };
    const VmBlock *blocks = g->blocks && g->nblocks > 0 ? g->blocks : &one;
    int nblocks = g->blocks && g->nblocks > 0 ? g->nblocks : 1;
    float *nrm = sl_arena_alloc(h->start_arena, 3 * (size_t)S * sizeof(float));
    float *in = sl_arena_alloc(h->start_arena, 3 * (size_t)S * sizeof(float));
    int *prim = sl_arena_alloc(h->start_arena, (size_t)S * sizeof(int));
    const float *alt = g->slab[GL_Ng] ? g->slab[GL_Ng] : g->slab[GL_N];
    int p0 = -1;
    if (h->scene && h->prim >= h->scene->prims.data &&
        h->prim < h->scene->prims.data + h->scene->prims.len)
        p0 = (int)(h->prim - h->scene->prims.data);
    memset(in, 0, 3 * (size_t)S * sizeof(float));
    for (int b = 0; b < nblocks; b++) {
        const VmBlock *bl = &blocks[b];
        int end = b + 1 < nblocks ? blocks[b + 1].off : n;
        int nu = bl->nu, nv = bl->nv;
        int topo = nu >= 1 && nv >= 1 && nu * nv == end - bl->off;
        for (int k = bl->off; k < end; k++) {
            float nk[3] = { 0, 0, 0 };
            prim[k] = p0 >= 0 && p0 + b < h->scene->prims.len ? p0 + b : -1;
            if (topo) {
                int l = k - bl->off, i = l % nu, j = l / nu;
                int i0 = i > 0 ? k - 1 : k, i1 = i < nu - 1 ? k + 1 : k;
                int j0 = j > 0 ? k - nu : k, j1 = j < nv - 1 ? k + nu : k;
                float du[3], dv[3];
                for (int c = 0; c < 3; c++) {
                    const float *Pc = P + c * S;
                    float w = 0;
                    du[c] = Pc[i1] - Pc[i0];
                    dv[c] = Pc[j1] - Pc[j0];
                    if (nu > 1 && i == 0)
                        w += Pc[k + 1] - Pc[k];
                    if (nu > 1 && i == nu - 1)
                        w += Pc[k - 1] - Pc[k];
                    if (nv > 1 && j == 0)
                        w += Pc[k + nu] - Pc[k];
                    if (nv > 1 && j == nv - 1)
                        w += Pc[k - nu] - Pc[k];
                    in[c * S + k] = w / (float)TRACE_IN_STEPS;
                }
                nk[0] = du[1] * dv[2] - du[2] * dv[1];
                nk[1] = du[2] * dv[0] - du[0] * dv[2];
                nk[2] = du[0] * dv[1] - du[1] * dv[0];
            }
            if (!(nk[0] != 0 || nk[1] != 0 || nk[2] != 0) && alt)
                for (int c = 0; c < 3; c++)
                    nk[c] = alt[c * S + k];
            for (int c = 0; c < 3; c++)
                nrm[c * S + k] = nk[c];
        }
    }
    st->n = n;
    for (int c = 0; c < 3; c++) {
        st->P[c] = P + c * S;
        st->nrm[c] = nrm + c * S;
        st->in[c] = in + c * S;
        if (g->slab[GL_N])
            st->side[c] = g->slab[GL_N] + c * S;
    }
    st->prim = prim;
    st->offset = h->bias > 0.0f ? h->bias : 0.0f;
}

static const TraceStart *host_start(ShadeHost *h)
{
    if (!h->start_grid)
        return NULL;
    if (!h->start_ready) {
        make_start(h);
        h->start_ready = 1;
    }
    return h->start.n ? &h->start : NULL;
}

static void layered_hits(ShadeHost *h, const VmRayBatch *rays, VmRayHits *out);

static void svc_rayhittest(void *host, const VmRayBatch *rays, VmRayHits *out)
{
    ShadeHost *h = host;
    if (!host_trace(h)) {
        for (int i = 0; i < rays->n; i++) {
            if (!rays->mask[i])
                continue;
            out->dist[i] = VM_RAY_MISS;
            for (int c = 0; c < 3; c++) {
                out->ph[c][i] = rays->org[c][i];
                out->nh[c][i] = 0.0f;
                if (out->trans[0])
                    out->trans[c][i] = 1.0f;
            }
        }
        return;
    }
    if (trace_has_semi(h->trace)) {
        layered_hits(h, rays, out);
        return;
    }
    double t0 = now();
    uint64_t n = 0;
    if (rays->free_origin)
        trace_closest_from(h->trace, rays, trace_default_bias(h->trace), NULL, out, NULL, &n);
    else
        trace_closest_from(h->trace, rays, host_bias(h), host_start(h), out, NULL, &n);
    h->rays += n;
    h->t_trace += now() - t0;
    for (int i = 0; i < rays->n && out->trans[0]; i++)
        if (rays->mask[i]) {
            float t = out->dist[i] < (rays->tmax ? rays->tmax[i] : 1e20f) ? 0.0f : 1.0f;
            for (int c = 0; c < 3; c++)
                out->trans[c][i] = t;
        }
}

/* The hit points of one primitive as a grid without topology, from the
 * primitive evaluated at each hit's (u, v): P is the hit point, N, Ng,
 * dPdu and dPdv the primitive's there, I runs from the ray's origin. */
static void hit_grid(Grid *g, SlArena *a, const Prim *p, const VmRayBatch *rays,
                     const VmRayHits *hits, const float *hu, const float *hv, const int *lanes, int k,
                     uint32_t need)
{
    memset(g, 0, sizeof *g);
    g->n = k;
    g->stride = vm_pad(k);
    int S = g->stride;
    grid_alloc_globals(g, a, (need & GRID_DICED) | GRID_ALWAYS);
    float *gP = g->slab[GL_P], *gN = g->slab[GL_N], *gNg = g->slab[GL_Ng], *gI = g->slab[GL_I];
    float *gE = g->slab[GL_E], *gPu = g->slab[GL_dPdu], *gPv = g->slab[GL_dPdv];
    float *gu = g->slab[GL_u], *gv = g->slab[GL_v], *gs = g->slab[GL_s], *gt = g->slab[GL_t];
    int eval = gN || gNg || gPu || gPv || gs || gt;
    int flip = p->attr && p->attr->orientation_inside;
    float vc[3], vo[3];
    g->own_color = prim_vertex_color(p, 0.0f, 0.0f, vc, vo);
    if (g->own_color & 1)
        g->slab[GL_Cs] = grid_slab(a, S, 3);
    if (g->own_color & 2)
        g->slab[GL_Os] = grid_slab(a, S, 3);
    for (int j = 0; j < k; j++) {
        int i = lanes[j];
        PrimPoint pp;
        if (eval)
            prim_eval(p, hu[i], hv[i], &pp);
        float n[3], ng[3], du[3], dv[3];
        if (gN)
            mat4_normal(&p->camera_to_obj, pp.N, n);
        if (gNg)
            mat4_normal(&p->camera_to_obj, pp.Ng, ng);
        if (gPu)
            mat4_vector(&p->obj_to_camera, pp.dPdu, du);
        if (gPv)
            mat4_vector(&p->obj_to_camera, pp.dPdv, dv);
        for (int c = 0; c < 3; c++) {
            gP[c * S + j] = hits->ph[c][i];
            gE[c * S + j] = rays->org[c][i];
            gI[c * S + j] = hits->ph[c][i] - rays->org[c][i];
            if (gN)
                gN[c * S + j] = flip ? -n[c] : n[c];
            if (gNg)
                gNg[c * S + j] = flip ? -ng[c] : ng[c];
            if (gPu)
                gPu[c * S + j] = du[c];
            if (gPv)
                gPv[c * S + j] = dv[c];
        }
        if (gu)
            gu[j] = hu[i];
        if (gv)
            gv[j] = hv[i];
        if (gs)
            gs[j] = pp.s;
        if (gt)
            gt[j] = pp.t;
        if (g->own_color) {
            prim_vertex_color(p, hu[i], hv[i], vc, vo);
            for (int c = 0; c < 3; c++) {
                if (g->own_color & 1)
                    g->slab[GL_Cs][c * S + j] = vc[c];
                if (g->own_color & 2)
                    g->slab[GL_Os][c * S + j] = vo[c];
            }
        }
    }
    g->seed = grid_hash(p->id, (uint32_t)rays->raylevel + 1u, (uint32_t)lanes[0] * 0x9e3779b9u ^ (uint32_t)k);
    primvar_grid(g, a, p, hu, hv, lanes);
}

/* Shade the hits of the active lanes whose prim[i] >= 0 (each primitive's
 * lanes as one grid at the ray level after the batch's, prim[] is used up)
 * and put their Ci and Oi in ci and oi; other lanes are left alone. */
static void shade_hits(ShadeHost *h, const VmRayBatch *rays, const VmRayHits *hits,
                       int32_t *prim, const float *hu, const float *hv, SlArena *a,
                       float *const ci[3], float *const oi[3])
{
    int n = rays->n;
    int *lanes = sl_arena_alloc(a, (size_t)n * sizeof *lanes);
    const Prim *save_prim = h->prim;
    int save_level = h->raylevel, save_diffuse = h->diffusedepth;
    float save_bias = h->bias;
    const Grid *save_grid = h->start_grid;
    SlArena *save_arena = h->start_arena;
    int save_ready = h->start_ready;
    TraceStart save_start = h->start;
    for (int i = 0; i < n; i++) {
        if (!rays->mask[i] || prim[i] < 0)
            continue;
        int pi = prim[i], k = 0;
        for (int j = i; j < n; j++)
            if (rays->mask[j] && prim[j] == pi) {
                lanes[k++] = j;
                prim[j] = -1;            /* taken */
            }
        const Prim *p = &h->scene->prims.data[pi];
        Grid g;
        h->raylevel = rays->raylevel + 1;
        hit_grid(&g, a, p, rays, hits, hu, hv, lanes, k, shade_globals(h, p));
        h->diffusedepth = save_diffuse + (rays->diffuse != 0);
        shade_grid(h, &g, p, a);
        h->raylevel = save_level;
        h->diffusedepth = save_diffuse;
        h->prim = save_prim;
        h->bias = save_bias;
        h->start_grid = save_grid;
        h->start_arena = save_arena;
        h->start_ready = save_ready;
        h->start = save_start;
        int S = g.stride;
        for (int j = 0; j < k; j++)
            for (int c = 0; c < 3; c++) {
                if (ci)
                    ci[c][lanes[j]] = g.slab[GL_Ci][c * S + j];
                oi[c][lanes[j]] = g.slab[GL_Oi][c * S + j];
            }
    }
}

/* How many surfaces a ray passes at most before the rest of it is
 * dropped (a miss, or the transmittance it has then). */
enum { RAY_LAYERS = 32 };

/* Per-lane arrays of one layer of hits. */
typedef struct {
    float *org[3], *dist, *ph[3], *nh[3], *hu, *hv, *o[3], *ci[3];
    int32_t *prim;
    unsigned char *live;
} Layer;

static float *lane_floats(SlArena *a, int n) { return sl_arena_alloc(a, (size_t)n * sizeof(float)); }

static void layer_init(Layer *L, SlArena *a, int n)
{
    for (int c = 0; c < 3; c++) {
        L->org[c] = lane_floats(a, n);
        L->ph[c] = lane_floats(a, n);
        L->nh[c] = lane_floats(a, n);
        L->o[c] = lane_floats(a, n);
        L->ci[c] = lane_floats(a, n);
    }
    L->dist = lane_floats(a, n);
    L->hu = lane_floats(a, n);
    L->hv = lane_floats(a, n);
    L->prim = sl_arena_alloc(a, (size_t)n * sizeof *L->prim);
    L->live = sl_arena_alloc(a, (size_t)n);
}

/* Trace one layer: the rays of the live lanes from org (layer 0: the
 * batch's own origins, which may start on the grid's surface), hits into
 * L, the primitive hit in L->prim (-1: a miss). */
static void trace_layer(ShadeHost *h, const VmRayBatch *rays, Layer *L, int layer, float bias)
{
    VmRayBatch b = *rays;
    b.mask = L->live;
    b.any_hit = 0;
    if (layer > 0)
        for (int c = 0; c < 3; c++)
            b.org[c] = L->org[c];
    VmRayHits hh = {L->dist, {L->ph[0], L->ph[1], L->ph[2]}, {L->nh[0], L->nh[1], L->nh[2]}, {0}};
    TraceHitInfo info = {L->prim, L->hu, L->hv};
    double t0 = now();
    uint64_t nr = 0;
    trace_closest_from(h->trace, &b, bias, layer == 0 ? host_start(h) : NULL, &hh, &info, &nr);
    h->rays += nr;
    h->t_trace += now() - t0;
}

/* Whether the host may shade hits of rays issued at this ray level. */
static int can_shade_hits(const ShadeHost *h, int raylevel)
{
    int maxdepth = h->scene ? h->scene->opt.trace_maxdepth : 0;
    return raylevel < maxdepth && raylevel < SHADE_MAX_DEPTH;
}

/* The opacity a transmission or hit-test ray sees at each hit of the
 * layer (L->prim >= 0): 1 for a primitive rays cannot pass; its surface
 * shader's Oi for transmission "shader" (run on the hits, when the ray
 * level allows; else as "Os"); otherwise its "Os" variable there, or its
 * Opacity. Clamped to [0, 1]. */
static void hit_opacity(ShadeHost *h, const VmRayBatch *rays, Layer *L, SlArena *a)
{
    int n = rays->n, nshade = 0, deeper = can_shade_hits(h, rays->raylevel);
    int32_t *sprim = sl_arena_alloc(a, (size_t)n * sizeof *sprim);
    VmRayHits hh = {L->dist, {L->ph[0], L->ph[1], L->ph[2]}, {L->nh[0], L->nh[1], L->nh[2]}, {0}};
    for (int i = 0; i < n; i++) {
        sprim[i] = -1;
        if (!L->live[i] || L->prim[i] < 0)
            continue;
        float os[3] = {1.0f, 1.0f, 1.0f}, cs[3];
        if (trace_prim_semi(h->trace, L->prim[i])) {
            const Prim *p = &h->scene->prims.data[L->prim[i]];
            if (p->attr->transmission == TRANSMIT_SHADER && deeper) {
                sprim[i] = L->prim[i];
                nshade++;
                continue;
            }
            if (!(prim_vertex_color(p, L->hu[i], L->hv[i], cs, os) & 2))
                memcpy(os, p->attr->opacity, sizeof os);
        }
        for (int c = 0; c < 3; c++)
            L->o[c][i] = os[c];
    }
    if (nshade) {
        VmRayBatch b = *rays;
        b.mask = L->live;
        shade_hits(h, &b, &hh, sprim, L->hu, L->hv, a, NULL, L->o);
    }
    for (int i = 0; i < n; i++)
        if (L->live[i] && L->prim[i] >= 0)
            for (int c = 0; c < 3; c++)
                L->o[c][i] = L->o[c][i] > 0.0f ? (L->o[c][i] < 1.0f ? L->o[c][i] : 1.0f) : 0.0f;
}

/* A number in [0, 1) from the ray's origin and direction and the layer:
 * the same ray makes the same choice on any thread. */
static float ray_hash(const VmRayBatch *rays, int i, int layer)
{
    uint32_t x = 0x9e3779b9u * (uint32_t)(layer + 1);
    for (int c = 0; c < 3; c++) {
        uint32_t a, b;
        memcpy(&a, &rays->org[c][i], sizeof a);
        memcpy(&b, &rays->dir[c][i], sizeof b);
        x = grid_hash(x, a, b);
    }
    return (float)(x >> 8) * (1.0f / 16777216.0f);
}

/* Hit tests through surfaces rays may pass (VmRayHits in services.h): each
 * layer traces the live lanes to their next surface, finds its opacity,
 * and either takes the hit, or goes on from it keeping 1 - o of the ray.
 * A ray goes on from a hit point offset by the bias along the ray, never
 * less than the scene's automatic bias, so it cannot find the same surface
 * again. */
static void layered_hits(ShadeHost *h, const VmRayBatch *rays, VmRayHits *out)
{
    int n = rays->n;
    int level = rays->raylevel < 0 ? 0 : rays->raylevel > SHADE_MAX_DEPTH ? SHADE_MAX_DEPTH : rays->raylevel;
    SlArena *a = &h->level[level].arena;
    Layer L;
    layer_init(&L, a, n);
    float *trav = lane_floats(a, n), *T[3];
    unsigned char *found = sl_arena_alloc(a, (size_t)n);
    for (int c = 0; c < 3; c++)
        T[c] = out->trans[0] ? out->trans[c] : lane_floats(a, n);
    int live = 0;
    for (int i = 0; i < n; i++) {
        L.live[i] = rays->mask[i] != 0;
        live += L.live[i];
        trav[i] = 0.0f;
        found[i] = 0;
        if (!rays->mask[i])
            continue;
        out->dist[i] = VM_RAY_MISS;
        for (int c = 0; c < 3; c++) {
            out->ph[c][i] = rays->org[c][i];
            out->nh[c][i] = 0.0f;
            T[c][i] = 1.0f;
        }
    }
    float bias = host_bias(h), step = trace_default_bias(h->trace);
    for (int layer = 0; layer < RAY_LAYERS && live; layer++) {
        trace_layer(h, rays, &L, layer, layer == 0 ? bias : (bias > step ? bias : step));
        for (int i = 0; i < n; i++) {
            if (!L.live[i])
                continue;
            float d = trav[i] + L.dist[i];
            if (L.prim[i] < 0 || !(L.dist[i] < 1e20f) || (rays->tmax && !(d < rays->tmax[i]))) {
                L.live[i] = 0;
                L.prim[i] = -1;
                live--;
            }
        }
        hit_opacity(h, rays, &L, a);
        for (int i = 0; i < n; i++) {
            if (!L.live[i])
                continue;
            float d = trav[i] + L.dist[i];
            float om = (L.o[0][i] + L.o[1][i] + L.o[2][i]) / 3.0f;
            int take = out->trans[0] ? !found[i] && om > 0.0f
                                     : om >= 1.0f || ray_hash(rays, i, layer) < om;
            if (take) {
                found[i] = 1;
                out->dist[i] = d;
                for (int c = 0; c < 3; c++) {
                    out->ph[c][i] = L.ph[c][i];
                    out->nh[c][i] = L.nh[c][i];
                }
            }
            int through = 0;
            for (int c = 0; c < 3; c++) {
                T[c][i] *= 1.0f - L.o[c][i];
                through |= T[c][i] > 0.0f;
            }
            if ((take && !out->trans[0]) || !through) {
                L.live[i] = 0;
                live--;
                continue;
            }
            trav[i] = d;
            for (int c = 0; c < 3; c++)
                L.org[c][i] = L.ph[c][i];
        }
    }
    sl_arena_reset(a);
}

static void svc_trace(void *host, const VmRayBatch *rays, VmRayHits *hits, float *const ci[3],
                      float *const oi[3])
{
    ShadeHost *h = host;
    int n = rays->n;
    for (int i = 0; i < n; i++)
        if (rays->mask[i])
            for (int c = 0; c < 3; c++)
                ci[c][i] = oi[c][i] = 0.0f;
    if (!host_trace(h) || !can_shade_hits(h, rays->raylevel)) {
        VmRayHits hh = *hits;
        hh.trans[0] = hh.trans[1] = hh.trans[2] = NULL;
        svc_rayhittest(host, rays, &hh);
        return;
    }
    ShadeLevel *lv = &h->level[rays->raylevel < 0 ? 0 : rays->raylevel];
    SlArena *a = &lv->arena;
    Layer L;
    layer_init(&L, a, n);
    float *acc[3];           /* Oi so far (the caller's oi may be one slab thrice) */
    int live = 0;
    for (int c = 0; c < 3; c++)
        acc[c] = lane_floats(a, n);
    for (int i = 0; i < n; i++) {
        L.live[i] = rays->mask[i] != 0;
        live += L.live[i];
        acc[0][i] = acc[1][i] = acc[2][i] = 0.0f;
    }
    float bias = host_bias(h), step = trace_default_bias(h->trace);
    /* each layer's hits are shaded and composited under the layers before
     * (Ci, Oi premultiplied): a ray goes on while its Oi is below 1 */
    for (int layer = 0; layer < RAY_LAYERS && live; layer++) {
        trace_layer(h, rays, &L, layer, layer == 0 ? bias : (bias > step ? bias : step));
        if (layer == 0)
            for (int i = 0; i < n; i++)
                if (rays->mask[i]) {
                    hits->dist[i] = L.dist[i];
                    for (int c = 0; c < 3; c++) {
                        hits->ph[c][i] = L.ph[c][i];
                        hits->nh[c][i] = L.nh[c][i];
                    }
                }
        VmRayHits hh = {L.dist, {L.ph[0], L.ph[1], L.ph[2]}, {L.nh[0], L.nh[1], L.nh[2]}, {0}};
        VmRayBatch b = *rays;
        b.mask = L.live;
        for (int c = 0; c < 3; c++)
            b.org[c] = layer == 0 ? rays->org[c] : L.org[c];
        int32_t *sprim = sl_arena_alloc(a, (size_t)n * sizeof *sprim);
        memcpy(sprim, L.prim, (size_t)n * sizeof *sprim);
        shade_hits(h, &b, &hh, sprim, L.hu, L.hv, a, L.ci, L.o);
        for (int i = 0; i < n; i++) {
            if (!L.live[i])
                continue;
            int through = 0;
            if (L.prim[i] >= 0)
                for (int c = 0; c < 3; c++) {
                    float keep = 1.0f - acc[c][i];
                    ci[c][i] += keep * L.ci[c][i];
                    acc[c][i] += keep * L.o[c][i];
                    through |= acc[c][i] < 1.0f;
                }
            if (L.prim[i] < 0 || !through || !(L.dist[i] < 1e20f)) {
                L.live[i] = 0;
                live--;
                continue;
            }
            for (int c = 0; c < 3; c++)
                L.org[c][i] = L.ph[c][i];
        }
    }
    for (int i = 0; i < n; i++)
        if (rays->mask[i])
            for (int c = 0; c < 3; c++)
                oi[c][i] = acc[c][i];
    sl_arena_reset(a);
}

static void svc_diag(void *host, VmDiagLevel level, const char *file, int line, const char *msg)
{
    ShadeHost *h = host;
    if (level == VM_DIAG_ERROR) {
        h->shader_errors++;
        atomic_store(&h->shared->failed, 1);
    }
    warn_once(&h->shared->warn, level, file ? file : "<shader>", line, msg);
}

static void svc_print(void *host, const char *text)
{
    ShadeHost *h = host;
    pthread_mutex_lock(&h->shared->lock);
    fputs(text, h->shared->out);
    pthread_mutex_unlock(&h->shared->lock);
}

/* Screen to NDC ((0,0) top left, (1,1) bottom right) and NDC to raster. */
static Mat4 screen_to_ndc(const Camera *c)
{
    Mat4 m = mat4_identity();
    m.m[0][0] = 1.0f / (c->r - c->l);
    m.m[1][1] = -1.0f / (c->t - c->b);
    m.m[3][0] = -c->l / (c->r - c->l);
    m.m[3][1] = c->t / (c->t - c->b);
    return m;
}

/* Camera to screen, NDC or raster (1; 0 for another name), built
 * directly: inverting the inverse would lose raster space to the near
 * plane's tiny terms. */
static int camera_to_projective(const ShadeHost *h, const char *name, Mat4 *out)
{
    if (!h->cam || (strcmp(name, "screen") && strcmp(name, "NDC") && strcmp(name, "raster")))
        return 0;
    Mat4 m = cam_to_screen(h->cam);
    if (strcmp(name, "screen") != 0)
        m = mat4_mul(m, screen_to_ndc(h->cam));
    if (!strcmp(name, "raster"))
        m = mat4_mul(m, mat4_scale((float)h->cam->xres, (float)h->cam->yres, 1.0f));
    *out = m;
    return 1;
}

/* The matrix from space `name` to camera space; projective spaces give
 * their inverse. 0, or -1 for an unknown name. */
static int to_camera(const ShadeHost *h, const char *name, Mat4 *out)
{
    const Attributes *at = h->prim ? h->prim->attr : NULL;
    if (!strcmp(name, "camera") || !strcmp(name, "current")) {
        *out = mat4_identity();
        return 0;
    }
    if (!strcmp(name, "world") && h->scene) {
        *out = h->scene->opt.world_to_camera;
        return 0;
    }
    if (!strcmp(name, "object") && h->prim) {
        *out = h->prim->obj_to_camera;
        return 0;
    }
    if (!strcmp(name, "shader") && at && at->surface) {
        *out = at->shader_to_camera;
        return 0;
    }
    Mat4 m;
    if (camera_to_projective(h, name, &m))
        return mat4_invert(m, out) == 0 ? 0 : -1;
    if (h->scene)
        for (int i = h->scene->spaces.len - 1; i >= 0; i--)
            if (!strcmp(h->scene->spaces.data[i].name, name)) {
                *out = h->scene->spaces.data[i].to_camera;
                return 0;
            }
    return -1;
}

static int svc_space(void *host, const char *from, const char *to, float m[4][4])
{
    const ShadeHost *h = host;
    Mat4 a, b, binv;
    if (to_camera(h, from, &a) < 0)
        return -1;
    if (!camera_to_projective(h, to, &binv) &&
        (to_camera(h, to, &b) < 0 || mat4_invert(b, &binv) < 0))
        return -1;
    Mat4 r = mat4_mul(a, binv);
    memcpy(m, r.m, sizeof r.m);
    return 0;
}

/* Texture maps: the render's TexSystem hangs off the shared state (made
 * in shade_shared_init, loading nothing), each host's TexThread is made at
 * its first lookup (render/texture.h). */
static TexThread *host_tex(ShadeHost *h)
{
    if (!h->tex && h->shared->tex)
        h->tex = tex_thread_new(h->shared->tex);
    return h->tex;
}

static int svc_texture(void *host, const VmTexBatch *b, float *const out[3], char *err,
                       size_t errlen)
{
    ShadeHost *h = host;
    TexThread *tt = host_tex(h);
    if (tt) {
        double t0 = now();
        int rc = tex_lookup(tt, b, out, err, errlen);
        h->t_texture += now() - t0;
        return rc;
    }
    snprintf(err, errlen, "%s: no texture system", b->name);
    return -1;
}

static int svc_textureinfo(void *host, const char *name, const char *data, float *vals, int max)
{
    TexThread *tt = host_tex(host);
    return tt ? tex_info(tt, name, data, vals, max) : -1;
}

/* attribute() and option(): RISpec's names for what rendrib keeps, plus
 * its own Attribute "visibility" and "trace" values. */
static int svc_query(void *host, int kind, const char *name, float *vals, int max,
                     const char **str)
{
    ShadeHost *h = host;
    const Attributes *at = h->prim ? h->prim->attr : NULL;
    if (max < 3)
        return -1;
    if (kind == VM_QUERY_ATTRIBUTE && at) {
        struct { const char *name; float v; } f[] = {
            {"ShadingRate", at->shading_rate}, {"Sides", (float)at->sides},
            {"visibility:camera", (float)at->visible_camera},
            {"visibility:trace", (float)at->visible_trace}, {"trace:bias", host_bias(h)},
        };
        for (size_t i = 0; i < sizeof f / sizeof *f; i++)
            if (!strcmp(name, f[i].name)) {
                vals[0] = f[i].v;
                return 1;
            }
        if (!strcmp(name, "Orientation")) {
            *str = at->orientation_inside ? "inside" : "outside";
            return 0;
        }
        if (!strcmp(name, "identifier:name")) {
            *str = at->identifier ? at->identifier : "";
            return 0;
        }
        return -1;
    }
    if (kind == VM_QUERY_OPTION && h->scene) {
        const Options *o = &h->scene->opt;
        if (!strcmp(name, "Format") || !strcmp(name, "DeviceResolution")) {
            vals[0] = (float)o->xres, vals[1] = (float)o->yres, vals[2] = o->pixel_aspect;
            return 3;
        }
        if (!strcmp(name, "Clipping")) {
            vals[0] = o->near_clip, vals[1] = o->far_clip;
            return 2;
        }
        if (!strcmp(name, "FrameAspectRatio")) {
            vals[0] = o->yres > 0 ? (float)o->xres * o->pixel_aspect / (float)o->yres : 1.0f;
            return 1;
        }
        if (!strcmp(name, "shading:specularmodel")) {
            *str = o->specular_rispec ? "rispec" : "renderers";
            return 0;
        }
    }
    return -1;
}

static int svc_bake(void *host, const VmBakeBatch *b, char *err, size_t errlen)
{
    ShadeHost *h = host;
    return bake_add(h->shared->bake, b, err, errlen);
}

/* The frame's occlusion records, where a ray's hit depends on the ray
 * alone: not in a scene whose surfaces transmission rays may pass (their
 * opacity is shaded in batches). */
static struct VmAoStore *svc_aostore(void *host)
{
    ShadeHost *h = host;
    const TraceScene *ts = host_trace(h);
    return ts && !trace_has_semi(ts) ? h->shared->aostore : NULL;
}

static const VmServices services = {
    .rayhittest = svc_rayhittest, .diag = svc_diag, .print = svc_print, .space = svc_space,
    .texture = svc_texture, .textureinfo = svc_textureinfo, .query = svc_query,
    .trace = svc_trace, .bake = svc_bake, .aostore = svc_aostore};

const VmServices *shade_services(void) { return &services; }

void shade_host_free(ShadeHost *h)
{
    for (int i = 0; i <= SHADE_MAX_DEPTH; i++) {
        ShadeLevel *lv = &h->level[i];
        vm_exec_free(lv->exec);
        vm_lights_free(lv->lights);
        vm_exec_free(lv->aux);
        vm_lights_free(lv->aux_lights);
        SL_BUF_FREE(lv->defs);
        sl_arena_free(&lv->arena);
        memset(lv, 0, sizeof *lv);
    }
    tex_thread_free(h->tex);
    h->tex = NULL;
}

/* The primitive's lights, bound for the next vm_run at this level: each
 * light's shader space goes to current (= camera) space as it is. */
static void bind_lights(ShadeHost *h, ShadeLevel *lv, const Attributes *at)
{
    lv->defs.len = 0;
    for (int i = 0; at && i < at->nlights; i++) {
        const Light *l = &h->scene->lights.data[at->lights[i]];
        VmLightDef d;
        memset(&d, 0, sizeof d);
        d.inst = l->inst;
        d.shadows = l->shadows;
        memcpy(d.shader_to_current, l->to_camera.m, sizeof d.shader_to_current);
        memcpy(d.current_to_shader, l->from_camera.m, sizeof d.current_to_shader);
        if (!l->area) {
            SL_PUSH(lv->defs, d);
            continue;
        }
        /* an area light is one light per sample point on its surface */
        d.sample = 1;
        for (int k = 0; k < l->nsamples; k++) {
            d.weight = l->sample_w[k];
            memcpy(d.sample_P, l->sample_P + 3 * k, sizeof d.sample_P);
            memcpy(d.sample_N, l->sample_N + 3 * k, sizeof d.sample_N);
            SL_PUSH(lv->defs, d);
        }
    }
    vm_lights_bind(lv->lights, lv->defs.data, lv->defs.len);
}

/* RISpec's defaultsurface (Kd 0.8, Ka 0.2) where a primitive has no
 * surface shader: Ci = Os Cs (Ka + Kd d^2), d = normalize(I).normalize(N),
 * so a displacement that lengthens N cannot push it past Os Cs. */
static void default_surface(Grid *g)
{
    int S = g->stride;
    const float *I = g->slab[GL_I], *N = g->slab[GL_N], *Cs = g->slab[GL_Cs], *Os = g->slab[GL_Os];
    float *Ci = g->slab[GL_Ci], *Oi = g->slab[GL_Oi];
    for (int k = 0; k < g->n; k++) {
        float ix = I[k], iy = I[S + k], iz = I[2 * S + k];
        float nx = N[k], ny = N[S + k], nz = N[2 * S + k];
        float l = sqrtf(ix * ix + iy * iy + iz * iz) * sqrtf(nx * nx + ny * ny + nz * nz);
        float d = l > 0.0f ? (nx * ix + ny * iy + nz * iz) / l : 0.0f;
        d = d > 1.0f ? 1.0f : d < -1.0f ? -1.0f : d;
        float f = 0.2f + 0.8f * d * d;
        for (int c = 0; c < 3; c++) {
            Oi[c * S + k] = Os[c * S + k];
            Ci[c * S + k] = Os[c * S + k] * Cs[c * S + k] * f;
        }
    }
}

static uint64_t scrub(float *x, int n, int S)
{
    uint64_t bad = 0;
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < n; k++)
            if (!isfinite(x[c * S + k])) {
                x[c * S + k] = 0.0f;
                bad++;
            }
    return bad;
}

/* The exec (and its light cache) of the host's current ray level. */
static ShadeLevel *host_level(ShadeHost *h)
{
    ShadeLevel *lv = &h->level[h->raylevel < SHADE_MAX_DEPTH ? h->raylevel : SHADE_MAX_DEPTH];
    if (!lv->exec) {
        lv->exec = vm_exec_new(shade_services(), h);
        lv->lights = vm_lights_new(shade_services(), h);
        vm_exec_set_lights(lv->exec, lv->lights);
        lv->aux = vm_exec_new(shade_services(), h);
        lv->aux_lights = vm_lights_new(shade_services(), h);
        vm_exec_set_lights(lv->aux, lv->aux_lights);
        uint64_t limit = h->scene ? h->scene->opt.runaway : 0;
        vm_exec_set_insn_limit(lv->exec, limit);
        vm_exec_set_insn_limit(lv->aux, limit);
        vm_exec_set_insn_limit(vm_lights_exec(lv->lights), limit);
        vm_exec_set_insn_limit(vm_lights_exec(lv->aux_lights), limit);
        static const char hint[] = "Option \"limits\" \"runaway\" [n] or rendrib --runaway N";
        vm_exec_set_limit_hint(lv->exec, hint);
        vm_exec_set_limit_hint(lv->aux, hint);
        vm_exec_set_limit_hint(vm_lights_exec(lv->lights), hint);
        vm_exec_set_limit_hint(vm_lights_exec(lv->aux_lights), hint);
    }
    return lv;
}

/* Run inst on the grid (its slabs in place). `space` is the shader space
 * of a displacement or atmosphere shader, which run on the level's aux
 * exec; NULL for the surface's (which the space service knows). Returns
 * the VM's result. */
static int run_on_grid(ShadeHost *h, Grid *g, const Attributes *at, const VmInstance *inst,
                       const Mat4 *space)
{
    ShadeLevel *lv = host_level(h);
    VmExec *ex = space ? lv->aux : lv->exec;
    if (vm_shader_slo(vm_instance_shader(inst))->needs_services & SL_NEED_LIGHTS) {
        bind_lights(h, lv, at);
        if (space)
            vm_lights_bind(lv->aux_lights, lv->defs.data, lv->defs.len);
    }
    if (space) {
        vm_exec_set_parent(ex, lv->exec);      /* an atmosphere's surface() */
    } else {
        vm_exec_set_displaced(ex, g->displaced ? lv->aux : NULL);
    }
    VmGrid vg;
    memset(&vg, 0, sizeof vg);
    vg.n = g->n;
    vg.stride = g->stride;
    vg.nu = g->nu;
    vg.nv = g->nv;
    vg.blocks = g->blocks;
    vg.nblocks = g->nblocks;
    vg.seed = g->seed;
    vg.sampling = h->scene ? h->scene->opt.sampling : VM_SAMPLING_INDEPENDENT;
    vg.raylevel = h->raylevel;
    vg.diffusedepth = h->diffusedepth;
    _Static_assert(sizeof vg.g == sizeof g->slab, "a grid's globals are the VM's");
    memcpy(vg.g, g->slab, sizeof vg.g);
    vg.primvars = g->primvars;
    vg.nprimvars = g->nprimvars;
    float own[2][4][4];
    Mat4 inv;
    if (space && mat4_invert(*space, &inv) == 0) {
        memcpy(own[0], space->m, sizeof own[0]);
        memcpy(own[1], inv.m, sizeof own[1]);
        vg.shader_space = (const float (*)[4][4])own;
    }
    h->bias = at->trace_bias;    /* < 0: automatic, resolved at the first ray */
    uint64_t errors = h->shader_errors;
    int rc = vm_run(ex, inst, &vg);
    if (rc < 0 && h->shader_errors == errors) {
        h->shader_errors++;
        atomic_store(&h->shared->failed, 1);
    }
    return rc;
}

/* Cs and Os of the grid: the primitive's per-point values where it gave
 * them (grid_dice filled those), else its attributes' Color and Opacity. */
static void fill_colors(Grid *g, const Attributes *at, SlArena *a)
{
    static const float one[3] = {1.0f, 1.0f, 1.0f};
    const float *cs = at ? at->color : one, *os = at ? at->opacity : one;
    int S = g->stride;
    /* a slab made here is written at every point below */
    if (!g->slab[GL_Cs])
        g->slab[GL_Cs] = (g->own_color & 1) ? grid_slab(a, S, 3) : grid_slab_filled(a, S, g->n, 3);
    if (!g->slab[GL_Os])
        g->slab[GL_Os] = (g->own_color & 2) ? grid_slab(a, S, 3) : grid_slab_filled(a, S, g->n, 3);
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < g->n; k++) {
            if (!(g->own_color & 1))
                g->slab[GL_Cs][c * S + k] = cs[c];
            if (!(g->own_color & 2))
                g->slab[GL_Os][c * S + k] = os[c];
        }
}

static uint32_t shader_globals(const VmInstance *inst)
{
    return inst ? vm_shader_globals(vm_instance_shader(inst)) : 0;
}

uint32_t shade_globals(const ShadeHost *h, const Prim *p)
{
    const Attributes *at = p->attr;
    uint32_t m = GL_BIT(GL_N) | GL_BIT(GL_I);       /* the default surface's */
    if (at && at->surface)
        m = shader_globals(at->surface);
    if (at)
        m |= shader_globals(at->displacement) | shader_globals(at->atmosphere);
    /* a light that reads Ns may see the surface's N (vm/lights.h) */
    for (int i = 0; at && h->scene && i < at->nlights; i++)
        if (shader_globals(h->scene->lights.data[at->lights[i]].inst) & GL_BIT(GL_Ns))
            m |= GL_BIT(GL_N);
    for (int q = 0; h->scene && h->raylevel == 0 && q < h->scene->opt.aovs.len; q++) {
        SlGlobal gl = sl_global_lookup(h->scene->opt.aovs.data[q]);
        if (gl != GL_COUNT)
            m |= GL_BIT(gl);
    }
    return m;
}

void shade_displace(ShadeHost *h, Grid *g, const Prim *p, SlArena *a)
{
    const Attributes *at = p->attr;
    if (!at || !at->displacement)
        return;
    int S = g->stride;
    h->prim = p;
    h->start_grid = NULL;
    fill_colors(g, at, a);
    float *before = NULL;
    if (g->Phide) {
        before = grid_slab(a, S, 3);
        memcpy(before, g->slab[GL_P], 3 * (size_t)S * sizeof(float));
    }
    run_on_grid(h, g, at, at->displacement, &at->displacement_to_camera);
    g->displaced = 1;
    /* the eye sees the moved points: I follows P, as grid_dice makes it */
    int persp = !h->cam || h->cam->proj == PROJ_PERSPECTIVE;
    float *P = g->slab[GL_P], *N = g->slab[GL_N], *I = g->slab[GL_I], *E = g->slab[GL_E];
    for (int k = 0; k < g->n; k++) {
        for (int c = 0; c < 3; c++)
            if (!isfinite(P[c * S + k]) || (N && !isfinite(N[c * S + k]))) {
                P[c * S + k] = isfinite(P[c * S + k]) ? P[c * S + k] : 0.0f;
                if (N)
                    N[c * S + k] = isfinite(N[c * S + k]) ? N[c * S + k] : 0.0f;
            }
        if (persp)
            for (int c = 0; c < 3; c++)
                I[c * S + k] = P[c * S + k];
        else
            I[2 * S + k] = P[2 * S + k], E[k] = P[k], E[S + k] = P[S + k];
    }
    /* a boundary point the hider puts on a chord moves as its surface point
     * did; the others go where P went, exactly */
    for (int i = 0; before && i < 3 * S; i++)
        g->Phide[i] = g->Phide[i] == before[i] ? P[i] : g->Phide[i] + (P[i] - before[i]);
}

/* The grid's arbitrary output variables as the surface left them: a
 * global by that name, else a parameter of the surface shader (its value
 * after the run); a float fills all three channels, a name the grid has
 * not gives 0. */
static void fill_aovs(ShadeHost *h, Grid *g, const Attributes *at, SlArena *a)
{
    int S = g->stride, naov = h->scene->opt.aovs.len;
    g->aov = grid_slab(a, S, 3 * naov);
    ShadeLevel *lv = host_level(h);
    for (int q = 0; q < naov; q++) {
        const char *name = h->scene->opt.aovs.data[q];
        float *out = g->aov + (size_t)q * 3 * S;
        SlGlobal gl = sl_global_lookup(name);
        const float *src = NULL;
        int comps = 0, stride = S, varying = 1;
        if (gl != GL_COUNT) {
            src = g->slab[gl];
            comps = sl_kind_floats(sl_type_kind(sl_global_type(gl)));
        } else if (at && at->surface) {
            VmParamView v;
            if (vm_exec_param(lv->exec, name, 0, &v) == 0) {
                src = v.vals;
                comps = sl_kind_floats(sl_type_kind(v.type));
                varying = v.varying;
                stride = v.stride;
            }
        }
        if (!src || (comps != 1 && comps != 3)) {
            if (at && at->surface) {
                char msg[200];
                snprintf(msg, sizeof msg, "output variable '%s' is neither a global nor a float or "
                         "triple parameter of shader '%s' (written as 0)", name,
                         vm_shader_slo(vm_instance_shader(at->surface))->name);
                warn_once(&h->shared->warn, VM_DIAG_WARNING, NULL, 0, msg);
            }
            continue;                /* left 0 */
        }
        for (int c = 0; c < 3; c++)
            for (int k = 0; k < g->n; k++) {
                float x = src[(comps == 3 ? c : 0) * stride + (varying ? k : 0)];
                out[c * S + k] = isfinite(x) ? x : 0.0f;
            }
    }
}

int shade_grid(ShadeHost *h, Grid *g, const Prim *p, SlArena *a)
{
    int S = g->stride;
    const Attributes *at = p->attr;
    h->prim = p;
    h->start_grid = g;
    h->start_arena = a;
    h->start_ready = 0;
    fill_colors(g, at, a);
    g->slab[GL_Ci] = grid_slab(a, S, 3);
    g->slab[GL_Oi] = grid_slab(a, S, 3);
    memcpy(g->slab[GL_Oi], g->slab[GL_Os], 3 * (size_t)S * sizeof(float));
    int rc = 0;
    const char *name = "default";
    if (at && at->surface) {
        name = vm_shader_slo(vm_instance_shader(at->surface))->name;
        rc = run_on_grid(h, g, at, at->surface, NULL);
    } else {
        default_surface(g);
    }
    if (h->scene && h->scene->opt.aovs.len && h->raylevel == 0)
        fill_aovs(h, g, at, a);
    if (rc == 0 && at && at->atmosphere) {
        name = vm_shader_slo(vm_instance_shader(at->atmosphere))->name;
        rc = run_on_grid(h, g, at, at->atmosphere, &at->atmosphere_to_camera);
    }
    uint64_t bad = scrub(g->slab[GL_Ci], g->n, S) + scrub(g->slab[GL_Oi], g->n, S);
    if (bad) {
        h->nonfinite += bad;
        char msg[256];
        snprintf(msg, sizeof msg, "shader '%s' produced non-finite Ci or Oi (replaced by 0)",
                 name ? name : "?");
        warn_once(&h->shared->warn, VM_DIAG_WARNING, NULL, 0, msg);
    }
    return rc;
}

int shade_imager(ShadeHost *h, const VmInstance *inst, float *rgba, int w, int h_px, int y_begin,
                 int y_end)
{
    enum { ROW = 256 };
    int S = vm_pad(ROW), rc = 0;
    float *slab = vm_alloc_floats((size_t)S * 12);
    ShadeLevel *lv = host_level(h);
    h->prim = NULL;
    h->start_grid = NULL;
    int sets_alpha = (vm_shader_slo(vm_instance_shader(inst))->globals_written & GL_BIT(GL_alpha)) != 0;
    for (int y = y_begin; y < y_end && rc == 0; y++)
        for (int x0 = 0; x0 < w && rc == 0; x0 += ROW) {
            int n = w - x0 < ROW ? w - x0 : ROW, st = vm_pad(n);
            float *P = slab, *Ci = slab + 3 * st, *Oi = slab + 6 * st, *alpha = slab + 9 * st;
            float *u = slab + 10 * st, *v = slab + 11 * st;
            float *px = rgba + ((size_t)(y - y_begin) * w + x0) * 4;
            for (int k = 0; k < n; k++) {
                P[k] = (float)(x0 + k) + 0.5f, P[st + k] = (float)y + 0.5f, P[2 * st + k] = 0.0f;
                for (int c = 0; c < 3; c++) {
                    Ci[c * st + k] = px[4 * k + c];
                    Oi[c * st + k] = px[4 * k + 3];
                }
                alpha[k] = px[4 * k + 3];
                u[k] = w > 1 ? (float)(x0 + k) / (float)(w - 1) : 0.0f;
                v[k] = h_px > 1 ? (float)y / (float)(h_px - 1) : 0.0f;
            }
            VmGrid vg;
            memset(&vg, 0, sizeof vg);
            vg.n = n;
            vg.stride = st;
            vg.nu = n;
            vg.nv = 1;
            vg.seed = grid_hash((uint32_t)y, (uint32_t)x0, 0x1a9e7u);
            vg.g[GL_P] = P;
            vg.g[GL_Ci] = Ci;
            vg.g[GL_Oi] = Oi;
            vg.g[GL_alpha] = alpha;
            vg.g[GL_u] = u;
            vg.g[GL_v] = v;
            vg.g[GL_s] = P;         /* x + 1/2 */
            vg.g[GL_t] = P + st;    /* y + 1/2 */
            uint64_t errors = h->shader_errors;
            rc = vm_run(lv->exec, inst, &vg);
            if (rc < 0 && h->shader_errors == errors)
                h->shader_errors++;
            uint64_t bad = scrub(Ci, n, st) + scrub(Oi, n, st);
            for (int k = 0; sets_alpha && k < n; k++)
                if (!isfinite(alpha[k]))
                    alpha[k] = 0.0f, bad++;
            for (int k = 0; k < n; k++) {
                for (int c = 0; c < 3; c++)
                    px[4 * k + c] = Ci[c * st + k];
                px[4 * k + 3] = sets_alpha ? alpha[k] : (Oi[k] + Oi[st + k] + Oi[2 * st + k]) / 3.0f;
            }
            if (bad) {
                h->nonfinite += bad;
                warn_once(&h->shared->warn, VM_DIAG_WARNING, NULL, 0,
                               "the imager produced non-finite Ci, Oi or alpha (replaced by 0)");
            }
        }
    vm_free(slab);
    return rc;
}
