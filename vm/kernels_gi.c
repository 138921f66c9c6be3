/* kernels_gi.c: PRMan 11's occlusion() and transmission() and BMRT's
 * visibility() and isshadowray(), over the ray service.
 *
 * float occlusion(P, N, samples, ["maxdist", d], ["coneangle", a],
 *                 ["distribution", "cosine"|"uniform"], ["bias", b])
 *   casts `samples` rays from P in the cone of half-angle a (default PI/2,
 *   the hemisphere) about N, cosine-weighted unless "uniform", stratified
 *   and seeded like random(), and returns the mean over the rays of the
 *   light the surfaces within d (default: any distance) take from them: 0
 *   unoccluded, 1 fully occluded; a ray through one surface of opacity o
 *   counts o, through two 1 - (1-o)^2 (transmission rays: services.h). A
 *   point with a zero N is unoccluded. "bias" moves each ray's origin
 *   along its direction (the renderer's trace bias applies as well).
 *   Without a limit the rays are any-hit queries. The parameters of
 *   PRMan's point-based form ("filename", "microbufres", ...;
 *   SL_POINTBASED_OPTIONS) are accepted and ignored: the rays are cast all
 *   the same, SL_STANDIN_SAMPLES of them where samples is below 1.
 *   ["maxerror", e] with e > 0 interpolates between the frame's records
 *   and sparse traced points of the grid where they are within the error
 *   bound e (Pixie's measure: 0.6 is its default), ["maxpixeldist", d]
 *   (default 20) setting how far apart in raster pixels they may be, and
 *   traces where not (vm/aocache.c); e = 0, the default, traces every
 *   point, as PRMan's ray-traced occlusion does.
 * float occlusion(map, P, N, samples, ["samples", n], ...)  Aqsis's form
 *   that reads a set of shadow maps is the same ray tracing (the maps are
 *   not read; it warns once), with n rays where "samples" is given.
 * color transmission(Psrc, Pdst), float/color visibility(Psrc, Pdst)
 *   are the colour fraction of light that gets along the segment from Psrc
 *   to Pdst: 1 clear, 0 blocked, the product of 1 - Oi over the surfaces in
 *   between (stained glass; the float form is the mean of the three).
 * float isshadowray() is 0: a surface shaded at a transmission ray's hit
 *   (transmission "shader", for its opacity) runs as at any ray hit.
 *
 * Rays whose hits are shaded (services->trace: the hit surface's shader
 * runs at raylevel + 1):
 * color trace(P, R)  the colour Ci of the surface seen from P along R, 0
 *   for a miss (there is no background);
 * float fulltrace(P, R, out hitcolor, out hitdist, out Phit, out Nhit,
 *   out Pmiss, out Rmiss)  BMRT's: 1 and the hit's colour, distance,
 *   point and normal, or 0 and (hitdist 1e30, Pmiss = P, Rmiss = R);
 * color indirectdiffuse(P, N, samples, ["maxdist", d], ["coneangle", a],
 *   ["bias", b], ["maxerror", e], ["maxpixeldist", d])  the mean colour of the surfaces seen by occlusion()'s
 *   cosine-weighted rays (misses and hits beyond d count 0). One diffuse
 *   bounce, as PRMan's default maxdiffusedepth: called on a ray hit it
 *   returns 0, so samples do not multiply down the levels.
 *
 * attribute(name, out v) and option(name, out v) ask the host
 * (services->query; option("Format", float f[3]) fills an array);
 * rendererinfo(name, out v) knows "renderer"
 * ("slrender"), "versionstring" and "version" (the major version, a
 * float: the language has no array outputs here). Each returns 1 and sets
 * v when the value fits v's type (1 float, a triple, 16 floats or a
 * string), else 0 and leaves v as it was. They run once per grid: the
 * facts are the same for every point.
 *
 * rayinfo(name, out v), PRMan's, answers for the ray that reached each
 * point: "depth" is raylevel() (0 where the camera sees the grid),
 * "diffusedepth" how many of those rays were diffuse (indirectdiffuse's,
 * and gather's with "distribution" "cosine"), "speculardepth" the rest
 * (trace, fulltrace, environment("reflection"), a uniform gather), "type"
 * "camera" or "trace"; "origin" is E and "direction" is I (not unit: it
 * runs from the origin to P), so for the camera origin is the eye and
 * direction I, and on a hit the issuing point and the ray's segment to the
 * hit. Where the shader type has no I (a light), direction is 0. */
#include "aocache.h"
#include "cone.h"

#define VM_MAX_DIFFUSE_DEPTH 1

static void shade_rays(VmCall *c, float *const org[3], float *const dir[3], float *dist,
                       float *const ph[3], float *const nh[3], float *const ci[3], float *oi,
                       int diffuse);
static int can_shade(VmCall *c, const char *what);

/* Component k of slab s at lane i (a uniform slab has one lane). */
static float value_at(const VmSlab *s, int k, int i) { return s->p[k * s->cs + (s->varying ? i : 0)]; }

/* Warn once, for active lanes, that the host offers no ray service. */
static void no_rays(VmCall *c, const char *what, const char *consequence)
{
    int active = 0;
    for (int i = 0; i < c->n; i++)
        active |= c->mask[i] != 0;
    if (active) {
        char msg[160];
        snprintf(msg, sizeof msg, "%s: the renderer offers no ray tracing; %s", what, consequence);
        vm_call_warn_once(c, msg);
    }
}

static int can_trace(VmCall *c, const char *what)
{
    if (c->svc && c->svc->rayhittest && c->grid->g[GL_P])
        return 1;
    no_rays(c, what, "nothing is occluded");
    return 0;
}

/* The rays lane i casts: its samples argument (or the "samples" parameter
 * given), at most 4096; where the call stands in for another form (a
 * point-based parameter, the shadow-map form), SL_STANDIN_SAMPLES for
 * fewer than 1. */
static int lane_samples(const VmCall *c, int i, int pointbased, const VmSlab *given)
{
    float s = given ? value_at(given, 0, i) : value_at(&c->args[2], 0, i);
    if (pointbased && !(s >= 1))
        s = SL_STANDIN_SAMPLES;
    return s >= 1 ? (s < 4096 ? (int)s : 4096) : 0;
}

int vm_hemi_samples(const VmCall *c, const VmHemi *h, int i)
{
    return lane_samples(c, i, h->pointbased, h->samples);
}

/* The cone sampling of occlusion (shade = 0: the fraction of rays that hit
 * within maxdist, into the float result) and indirectdiffuse (shade = 1:
 * the mean Ci of those hits, into the colour result); standin: the call
 * stands in for Aqsis's shadow-map form. With "maxerror" > 0 the grid's
 * points go through the interpolating cache (vm/aocache.c). */
static void hemisphere(VmCall *c, int shade, int standin)
{
    int n = c->n, nc = shade ? 3 : 1;
    const char *what = shade ? "indirectdiffuse" : "occlusion";
    VmHemi h = {shade, standin, 0, 0, NULL, NULL, NULL, NULL};
    const VmSlab *maxerror = NULL, *maxpixeldist = NULL;
    for (int a = 3; a < c->nargs; a += 2) {
        const char *name = c->args[a].s;
        const VmSlab *v = a + 1 < c->nargs ? &c->args[a + 1] : NULL;
        if (name && v && !strcmp(name, "maxdist") && v->ncomp == 1)
            h.maxdist = v;
        else if (name && v && !strcmp(name, "coneangle") && v->ncomp == 1)
            h.cone = v;
        else if (name && v && !strcmp(name, "bias") && v->ncomp == 1)
            h.bias = v;
        else if (name && v && !strcmp(name, "samples") && v->ncomp == 1 &&
                 sl_builtin_option(c->row, name) == SLT_FLOAT)
            h.samples = v;
        else if (name && v && !strcmp(name, "maxerror") && v->ncomp == 1 &&
                 sl_builtin_option(c->row, name) == SLT_FLOAT)
            maxerror = v;
        else if (name && v && !strcmp(name, "maxpixeldist") && v->ncomp == 1 &&
                 sl_builtin_option(c->row, name) == SLT_FLOAT)
            maxpixeldist = v;
        else if (name && v && !strcmp(name, "distribution") && v->s)
            h.uniform_dist = !strcmp(v->s, "uniform");
        else if (sl_builtin_option_ignored(c->row, name))
            h.pointbased = 1;   /* slc warned */
        else {
            char msg[128];
            snprintf(msg, sizeof msg, "%s: unknown or malformed optional parameter (ignored)", what);
            vm_call_warn_once(c, msg);
        }
    }
    float *out[3] = {CMP(c->res, 0), nc > 1 ? CMP(c->res, 1) : NULL, nc > 1 ? CMP(c->res, 2) : NULL};
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            for (int k = 0; k < nc; k++)
                out[k][i] = 0.0f;
    if (shade ? !can_shade(c, what) : !can_trace(c, what))
        return;
    if (shade && c->grid->raylevel >= VM_MAX_DIFFUSE_DEPTH)
        return;     /* one diffuse bounce: hits do not gather again (0) */
    if (maxerror && vm_aocache(c, &h, maxerror, maxpixeldist, out))
        return;
    vm_hemi_trace(c, &h, NULL, out, NULL);
}

/* A lane's rays as vm_hemi_trace casts them: the unit axis, what fixes
 * the cone, the seed and the count. */
typedef struct {
    int lane, ns, pt;
    uint32_t site;
    float a[3], ang, smax, b;
} HemiLane;

/* Sample s's direction of lane e. */
static void hemi_dir(VmCall *c, const VmHemi *h, const HemiLane *e, int s, float d[3])
{
    float u1, u2, ct;
    if (h->lds && s < 0x10000)
        vm_cone_uv_lds(e->site, e->pt, s, &u1, &u2);
    else
        vm_cone_uv_call(c, e->site, e->pt, s, e->ns, &u1, &u2);
    if (h->uniform_dist)
        ct = 1.0f - u1 * (1.0f - cosf(e->ang));            /* uniform in solid angle */
    else
        ct = sqrtf(fmax_(0.0f, 1.0f - u1 * e->smax * e->smax)); /* cosine-weighted */
    vm_cone_dir(e->a, ct, u2, d);
}

/* The hit tests of vm_hemi_trace (occlusion: no shading) for the m lanes of hl: as
 * many samples of every lane in one batch as make at most VM_RAY_BATCH_MAX
 * rays (lane by lane, sample by sample within a lane; each ray names its
 * lane as its point, so that the host, which traces a point's rays
 * together, finds them together already). A sample's direction depends
 * on its lane and number alone, and each lane sums its samples in sample
 * order, as one batch a sample would. */
static void hemi_hit_batches(VmCall *c, const HemiLane *hl, int m, int nmax, const VmHemi *h,
                             int any, float *const out[3], float *rinv)
{
    if (m == 0 || nmax == 0)
        return;
    const float *P = c->grid->g[GL_P];
    int st = c->stride;
    int per = VM_RAY_BATCH_MAX / m > 1 ? VM_RAY_BATCH_MAX / m : 1;
    per = per < nmax ? per : nmax;
    size_t nb = (size_t)per * (size_t)m;
    float *fb = sl_malloc(14 * nb * sizeof(float));
    float *org[3], *dir[3], *ph[3], *tr[3], *dist = fb + 12 * nb, *tmax = h->maxdist ? fb + 13 * nb : NULL;
    for (int k = 0; k < 3; k++) {
        org[k] = fb + (size_t)k * nb;
        dir[k] = fb + (size_t)(3 + k) * nb;
        ph[k] = fb + (size_t)(6 + k) * nb;
        tr[k] = fb + (size_t)(9 + k) * nb;
    }
    unsigned char *on = sl_malloc(nb);
    int *point = sl_malloc(nb * sizeof(int));
    for (int s0 = 0; s0 < nmax; s0 += per) {
        int gs = nmax - s0 < per ? nmax - s0 : per;
        size_t t = 0;
        for (int j = 0; j < m; j++)
            for (int s = s0; s < s0 + gs; s++, t++) {
                const HemiLane *e = &hl[j];
                int i = e->lane;
                on[t] = 0;
                point[t] = i;
                if (s >= e->ns)
                    continue;
                float d[3];
                hemi_dir(c, h, e, s, d);
                for (int k = 0; k < 3; k++) {
                    dir[k][t] = d[k];
                    org[k][t] = P[k * st + i] + e->b * d[k];
                }
                if (tmax)
                    tmax[t] = value_at(h->maxdist, 0, i);
                dist[t] = VM_RAY_MISS;
                tr[0][t] = -1.0f;
                on[t] = 1;
            }
        VmRayBatch rays = {.n = (int)t,
                           .mask = on,
                           .org = {org[0], org[1], org[2]},
                           .dir = {dir[0], dir[1], dir[2]},
                           .raylevel = c->grid->raylevel,
                           .any_hit = any,
                           .transmission = 1,
                           .tmax = tmax,
                           .point = point};
        VmRayHits res = {dist, {ph[0], ph[1], ph[2]}, {ph[0], ph[1], ph[2]}, {tr[0], tr[1], tr[2]}};
        c->svc->rayhittest(c->host, &rays, &res);
        for (size_t q = 0; q < t; q++) {
            if (!on[q])
                continue;
            int i = point[q];
            if (!(tr[0][q] >= 0.0f)) {
                float lim = tmax ? tmax[q] : 1e20f;
                float v = dist[q] < lim ? 0.0f : 1.0f;
                for (int k = 0; k < 3; k++)
                    tr[k][q] = v;
            }
            out[0][i] += 1.0f - (tr[0][q] + tr[1][q] + tr[2][q]) / 3.0f;
            if (rinv && dist[q] < 1e20f)
                rinv[i] = fmax_(rinv[i], 2.0f / fmax_(dist[q], 1e-6f));
        }
    }
    sl_free(fb);
    sl_free(on);
    sl_free(point);
}

void vm_hemi_trace(VmCall *c, const VmHemi *h, const unsigned char *sel, float *const out[3],
                   float *rinv)
{
    int n = c->n, st = c->stride, shade = h->shade, nc = shade ? 3 : 1, pointbased = h->pointbased;
    const VmSlab *maxdist = h->maxdist, *cone = h->cone, *bias = h->bias, *samples = h->samples;
#define LANE_ON(i) (sel ? sel[i] != 0 : c->mask[i] != 0)
    int nmax = 0, m = 0;
    HemiLane *hl = sl_arena_alloc(c->arena, (size_t)n * sizeof *hl);
    for (int i = 0; i < n; i++) {
        c->bytes[i] = 0;
        if (!LANE_ON(i))
            continue;
        int k = lane_samples(c, i, pointbased, samples);
        nmax = k > nmax ? k : nmax;
        for (int q = 0; q < nc; q++)
            out[q][i] = 0.0f;
        if (rinv)
            rinv[i] = 0.0f;
        HemiLane *e = &hl[m++];
        e->lane = i;
        e->ns = k;
        float *a = e->a;
        a[0] = value_at(&c->args[1], 0, i), a[1] = value_at(&c->args[1], 1, i);
        a[2] = value_at(&c->args[1], 2, i);
        float l = sqrtf(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        if (!(l > 0.0f) || !isfinite(l)) {
            e->ns = 0;                      /* no direction: nothing seen */
            continue;
        }
        for (int q = 0; q < 3; q++)
            a[q] /= l;
        float ang = cone ? value_at(cone, 0, i) : VM_PI_F / 2;
        e->ang = ang > 0.0f ? (ang < VM_PI_F / 2 ? ang : VM_PI_F / 2) : 0.0f;
        e->smax = sinf(e->ang);
        e->site = vm_cone_site(c, c->count, i, &e->pt);
        e->b = bias ? fmax_(value_at(bias, 0, i), 0.0f) : 0.0f;
    }
    const float *P = c->grid->g[GL_P];
    /* scratch: org 3, dir 3, dist 1, ph 3 (nh shares it); Ci and the
     * unused Oi from the per-grid arena */
    float *org = c->scratch, *dir = c->scratch + 3 * st, *dist = c->scratch + 6 * st;
    float *ph = c->scratch + 7 * st;
    float *orgp[3] = {org, org + st, org + 2 * st}, *dirp[3] = {dir, dir + st, dir + 2 * st};
    float *php[3] = {ph, ph + st, ph + 2 * st};
    float *ci = shade ? sl_arena_alloc(c->arena, 4 * (size_t)st * sizeof(float)) : NULL;
    float *cip[3] = {ci, ci ? ci + st : NULL, ci ? ci + 2 * st : NULL};
    int any = !shade && !rinv;
    for (int i = 0; i < n && maxdist; i++)
        if (LANE_ON(i) && value_at(maxdist, 0, i) < 1e20f)
            any = 0;
    if (!shade)
        hemi_hit_batches(c, hl, m, nmax, h, any, out, rinv);
    for (int s = 0; s < nmax && shade; s++) {
        for (int j = 0; j < m; j++) {
            const HemiLane *e = &hl[j];
            int i = e->lane;
            c->bytes[i] = 0;
            if (s >= e->ns)
                continue;
            float d[3];
            hemi_dir(c, h, e, s, d);
            for (int k = 0; k < 3; k++) {
                dir[k * st + i] = d[k];
                org[k * st + i] = P[k * st + i] + e->b * d[k];
            }
            dist[i] = VM_RAY_MISS;
            c->bytes[i] = 1;
        }
        shade_rays(c, orgp, dirp, dist, php, php, cip, ci + 3 * st, 1);
        if (rinv)
            for (int j = 0; j < m; j++) {
                int i = hl[j].lane;
                if (c->bytes[i] && dist[i] < 1e20f)
                    rinv[i] = fmax_(rinv[i], 2.0f / fmax_(dist[i], 1e-6f));
            }
        for (int j = 0; j < m; j++) {
            int i = hl[j].lane;
            if (c->bytes[i] && dist[i] < (maxdist ? value_at(maxdist, 0, i) : 1e20f))
                for (int k = 0; k < nc; k++)
                    out[k][i] += cip[k][i];
        }
    }
    for (int j = 0; j < m; j++) {
        int i = hl[j].lane, k = lane_samples(c, i, pointbased, samples);
        for (int q = 0; q < nc; q++)
            out[q][i] = k ? out[q][i] / (float)k : 0.0f;
    }
#undef LANE_ON
}

void vm_hit_test(VmCall *c, const VmRayBatch *rays, VmRayHits *res)
{
    for (int i = 0; i < rays->n; i++)
        if (rays->mask[i])
            res->trans[0][i] = -1.0f;
    c->svc->rayhittest(c->host, rays, res);
    for (int i = 0; i < rays->n; i++)
        if (rays->mask[i] && !(res->trans[0][i] >= 0.0f)) {
            float lim = rays->tmax ? rays->tmax[i] : 1e20f;
            float t = res->dist[i] < lim ? 0.0f : 1.0f;
            for (int k = 0; k < 3; k++)
                res->trans[k][i] = t;
        }
}

void k_occlusion(VmCall *c) { hemisphere(c, 0, 0); }

void k_occlusion_map(VmCall *c)
{
    char msg[200];
    snprintf(msg, sizeof msg, "occlusion: the form that reads shadow maps (Aqsis's) is ray traced "
             "here; '%s' is not read", c->args[0].s ? c->args[0].s : "");
    vm_call_warn_once(c, msg);
    VmCall rest = *c;
    rest.args = c->args + 1;
    rest.nargs = c->nargs - 1;
    hemisphere(&rest, 0, 1);
}
void k_indirectdiffuse(VmCall *c) { hemisphere(c, 1, 0); }

/* Trace the active lanes' transmission rays (origins org, unit directions
 * dir, three slabs each) as far as len (shortened by 1e-4 of itself, so the
 * surface a segment ends on is not in its way) and leave in tr (three
 * slabs) the colour fraction of light that passes. dist and ph are
 * scratch; len is overwritten. */
static void trace_segments(VmCall *c, float *const org[3], float *dir, float *dist, float *ph,
                           float *len, float *const tr[3])
{
    int n = c->n, st = c->stride;
    for (int i = 0; i < n; i++)
        len[i] *= 1.0f - 1e-4f;
    VmRayBatch rays = {.n = n,
                       .mask = c->bytes,
                       .org = {org[0], org[1], org[2]},
                       .dir = {dir, dir + st, dir + 2 * st},
                       .raylevel = c->grid->raylevel,
                       .transmission = 1,
                       .tmax = len};
    VmRayHits res = {dist, {ph, ph + st, ph + 2 * st}, {ph, ph + st, ph + 2 * st},
                     {tr[0], tr[1], tr[2]}};
    vm_hit_test(c, &rays, &res);
}

/* 1 where the segment from args[0] to args[1] is clear, into ncomp
 * components of the result. */
static void segment(VmCall *c, const char *what)
{
    int n = c->n, st = c->stride, nc = c->res.ncomp;
    float *out = c->res.p;
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            for (int k = 0; k < nc; k++)
                out[k * st + i] = 1.0f;
    if (c->nargs > 2)
        vm_call_warn_once(c, "transmission: optional parameters are not supported (ignored)");
    if (!(c->svc && c->svc->rayhittest)) {
        can_trace(c, what);
        return;
    }
    float *dir = c->scratch, *dist = c->scratch + 3 * st, *ph = c->scratch + 4 * st;
    float *len = c->scratch + 7 * st;
    const VmSlab *a = &c->args[0], *b = &c->args[1];
    for (int i = 0; i < n; i++) {
        c->bytes[i] = 0;
        if (!c->mask[i])
            continue;
        float d[3], l2 = 0;
        for (int k = 0; k < 3; k++) {
            d[k] = value_at(b, k, i) - value_at(a, k, i);
            l2 += d[k] * d[k];
        }
        len[i] = sqrtf(l2);
        if (!(len[i] > 0.0f) || !isfinite(len[i]))
            continue;                       /* an empty segment is clear */
        for (int k = 0; k < 3; k++)
            dir[k * st + i] = d[k] / len[i];
        dist[i] = VM_RAY_MISS;
        c->bytes[i] = 1;
    }
    float *org[3] = {CMP(*a, 0), CMP(*a, 1), CMP(*a, 2)};
    float *t = sl_arena_alloc(c->arena, 3 * (size_t)st * sizeof(float));
    float *tr[3] = {t, t + st, t + 2 * st};
    trace_segments(c, org, dir, dist, ph, len, tr);
    for (int i = 0; i < n; i++)
        if (c->bytes[i])
            for (int k = 0; k < nc; k++)
                out[k * st + i] = nc == 3 ? tr[k][i] : (tr[0][i] + tr[1][i] + tr[2][i]) / 3.0f;
}

void k_transmission(VmCall *c) { segment(c, "transmission"); }
void k_visibility(VmCall *c) { segment(c, "visibility"); }

void k_isshadowray(VmCall *c) { c->res.p[0] = 0.0f; }

/* Set the output (args[1]) from a fact of nf floats (or a string when
 * nf == 0); the result says whether it fitted. */
static void answer(VmCall *c, int nf, const float *vals, const char *str)
{
    VmSlab *o = &c->args[1];
    int nout = c->nargs - 1;
    if (nout > 1) {             /* a float array, one output per element */
        int fits = nf == nout;
        for (int i = 0; i < c->n; i++) {
            if (!c->mask[i])
                continue;
            for (int k = 0; fits && k < nout; k++)
                c->args[1 + k].p[c->args[1 + k].varying ? i : 0] = vals[k];
            c->res.p[c->res.varying ? i : 0] = fits ? 1.0f : 0.0f;
        }
        return;
    }
    int fits = nf < 0 ? 0 : o->ncomp == 0 ? nf == 0 && str : nf == o->ncomp;
    if (fits && o->ncomp == 0) {
        o->s = str;
        c->res.p[0] = 1.0f;
        return;
    }
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        if (fits)
            for (int k = 0; k < o->ncomp; k++)
                o->p[k * o->cs + i] = vals[k];
        c->res.p[i * (c->res.varying ? 1 : 0)] = fits ? 1.0f : 0.0f;
    }
}

static void query(VmCall *c, int kind)
{
    float vals[16];
    const char *str = NULL;
    int nf = -1;
    if (c->svc && c->svc->query && c->args[0].s)
        nf = c->svc->query(c->host, kind, c->args[0].s, vals, 16, &str);
    answer(c, nf, vals, str);
}

void k_attribute(VmCall *c) { query(c, VM_QUERY_ATTRIBUTE); }
void k_option(VmCall *c) { query(c, VM_QUERY_OPTION); }

void k_rendererinfo(VmCall *c)
{
    const char *name = c->args[0].s ? c->args[0].s : "";
    float v = 0.0f;
    if (!strcmp(name, "renderer"))
        answer(c, 0, NULL, "slrender");
    else if (!strcmp(name, "versionstring"))
        answer(c, 0, NULL, "0.4");
    else if (!strcmp(name, "version"))
        answer(c, 1, &v, NULL);
    else
        answer(c, -1, NULL, NULL);
}

/* rayinfo's "origin" (E) and "direction" (I) per lane, into a triple
 * output; a global the host leaves out reads 0. */
static void ray_triple(VmCall *c, SlGlobal g)
{
    VmSlab *o = &c->args[1];
    const float *src = c->grid->g[g];
    int st = c->grid->stride;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        int fits = o->ncomp == 3;
        for (int k = 0; fits && k < 3; k++)
            o->p[k * o->cs + (o->varying ? i : 0)] = src ? src[k * st + i] : 0.0f;
        c->res.p[c->res.varying ? i : 0] = fits ? 1.0f : 0.0f;
    }
}

void k_rayinfo(VmCall *c)
{
    const char *name = c->args[0].s ? c->args[0].s : "";
    float depth = (float)c->grid->raylevel, diffuse = (float)c->grid->diffusedepth;
    float specular = depth - diffuse;
    if (!strcmp(name, "depth"))
        answer(c, 1, &depth, NULL);
    else if (!strcmp(name, "diffusedepth"))
        answer(c, 1, &diffuse, NULL);
    else if (!strcmp(name, "speculardepth"))
        answer(c, 1, &specular, NULL);
    else if (!strcmp(name, "type"))
        answer(c, 0, NULL, c->grid->raylevel ? "trace" : "camera");
    else if (!strcmp(name, "origin"))
        ray_triple(c, GL_E);
    else if (!strcmp(name, "direction"))
        ray_triple(c, GL_I);
    else
        answer(c, -1, NULL, NULL);
}

/* Trace one ray per active lane (dir in three slabs, origins org), shaded;
 * Ci into ci (three slabs), hits into dist/ph/nh; oi is one slab the
 * opacities may land in (they are not used); diffuse as VmRayBatch's. */
static void shade_rays(VmCall *c, float *const org[3], float *const dir[3], float *dist,
                       float *const ph[3], float *const nh[3], float *const ci[3], float *oi,
                       int diffuse)
{
    VmRayBatch rays = {.n = c->n,
                       .mask = c->bytes,
                       .org = {org[0], org[1], org[2]},
                       .dir = {dir[0], dir[1], dir[2]},
                       .raylevel = c->grid->raylevel,
                       .diffuse = diffuse};
    VmRayHits res = {dist, {ph[0], ph[1], ph[2]}, {nh[0], nh[1], nh[2]}, {0}};
    for (int i = 0; i < c->n; i++)
        dist[i] = VM_RAY_MISS;
    float *op[3] = {oi, oi, oi};
    c->svc->trace(c->host, &rays, &res, ci, op);
}

static int can_shade(VmCall *c, const char *what)
{
    if (c->svc && c->svc->trace)
        return 1;
    no_rays(c, what, "every ray misses");
    return 0;
}

void k_trace(VmCall *c)
{
    int n = c->n, st = c->stride;
    float *out[3] = {CMP(c->res, 0), CMP(c->res, 1), CMP(c->res, 2)};
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            out[0][i] = out[1][i] = out[2][i] = 0.0f;
    if (!can_shade(c, "trace"))
        return;
    float *dist = c->scratch, *ph = c->scratch + st, *nh = c->scratch + 4 * st;
    float *org[3] = {CMP(c->args[0], 0), CMP(c->args[0], 1), CMP(c->args[0], 2)};
    float *dir[3] = {CMP(c->args[1], 0), CMP(c->args[1], 1), CMP(c->args[1], 2)};
    float *php[3] = {ph, ph + st, ph + 2 * st}, *nhp[3] = {nh, nh + st, nh + 2 * st};
    for (int i = 0; i < n; i++)
        c->bytes[i] = c->mask[i] != 0;
    shade_rays(c, org, dir, dist, php, nhp, out, c->scratch + 9 * (size_t)st, 0);
}

void k_fulltrace(VmCall *c)
{
    int n = c->n;
    VmSlab *a = c->args;
    float *res = c->res.p, *hd = a[3].p, *d = c->scratch;
    float *hc[3] = {CMP(a[2], 0), CMP(a[2], 1), CMP(a[2], 2)};
    float *ph[3] = {CMP(a[4], 0), CMP(a[4], 1), CMP(a[4], 2)};
    float *nh[3] = {CMP(a[5], 0), CMP(a[5], 1), CMP(a[5], 2)};
    float *org[3] = {CMP(a[0], 0), CMP(a[0], 1), CMP(a[0], 2)};
    float *dir[3] = {CMP(a[1], 0), CMP(a[1], 1), CMP(a[1], 2)};
    for (int i = 0; i < n; i++) {
        c->bytes[i] = c->mask[i] != 0;
        d[i] = VM_RAY_MISS;
        if (c->mask[i])
            for (int k = 0; k < 3; k++)
                hc[k][i] = 0.0f, ph[k][i] = org[k][i], nh[k][i] = 0.0f;
    }
    /* the service writes the hit point, normal and colour of active lanes */
    if (can_shade(c, "fulltrace"))
        shade_rays(c, org, dir, d, ph, nh, hc, c->scratch + c->stride, 0);
    for (int i = 0; i < n; i++) {
        if (!c->mask[i])
            continue;
        int hit = d[i] < 1e20f;
        res[i] = hit ? 1.0f : 0.0f;
        hd[i] = hit ? d[i] : VM_RAY_MISS;
        for (int k = 0; k < 3; k++) {
            CMP(a[6], k)[i] = org[k][i];
            CMP(a[7], k)[i] = dir[k][i];
        }
    }
}

/* One sample of a gather loop (see __gather in builtins.def): the ray of
 * sample i of n in the cone of half-angle `angle` about dir (uniform in
 * solid angle, or cosine-weighted with "distribution" "cosine"),
 * stratified and seeded like occlusion()'s with one seed for all the
 * samples of one gather; 1 where it hits within "maxdist". */
void k_gather(VmCall *c)
{
    int n = c->n;
    VmSlab *a = c->args;
    float *res = c->res.p;
    const VmSlab *maxdist = NULL, *bias = NULL;
    int cosine = 0;
    for (int k = 14; k + 1 < c->nargs; k += 2) {
        const char *name = a[k].s;
        if (name && !strcmp(name, "maxdist") && a[k + 1].ncomp == 1)
            maxdist = &a[k + 1];
        else if (name && !strcmp(name, "bias") && a[k + 1].ncomp == 1)
            bias = &a[k + 1];
        else if (name && !strcmp(name, "distribution") && a[k + 1].s)
            cosine = !strcmp(a[k + 1].s, "cosine");
    }
    int shade = a[13].p[0] != 0.0f;
    float *oci[3], *ooi[3], *odir[3], *oorg[3], *oph[3], *onh[3];
    for (int k = 0; k < 3; k++) {
        oci[k] = CMP(a[6], k), ooi[k] = CMP(a[7], k), odir[k] = CMP(a[9], k);
        oorg[k] = CMP(a[10], k), oph[k] = CMP(a[11], k), onh[k] = CMP(a[12], k);
    }
    float *olen = a[8].p, *dist = c->scratch;
    int sample = (int)a[0].p[0];
    uint32_t base = c->count - (uint32_t)(sample > 0 ? sample : 0);
    for (int i = 0; i < n; i++) {
        c->bytes[i] = 0;
        if (!c->mask[i])
            continue;
        res[i] = 0.0f;
        olen[i] = VM_RAY_MISS;
        dist[i] = VM_RAY_MISS;
        for (int k = 0; k < 3; k++)
            oci[k][i] = ooi[k][i] = 0.0f, onh[k][i] = 0.0f;
        float d0[3] = {CMP(a[4], 0)[i], CMP(a[4], 1)[i], CMP(a[4], 2)[i]};
        float l = sqrtf(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
        int ns = (int)a[1].p[i], s = (int)a[0].p[i];
        if (!(l > 0.0f) || !isfinite(l) || ns < 1 || s < 0 || s >= ns) {
            for (int k = 0; k < 3; k++)
                odir[k][i] = 0.0f, oorg[k][i] = oph[k][i] = CMP(a[3], k)[i];
            continue;
        }
        for (int k = 0; k < 3; k++)
            d0[k] /= l;
        float ang = a[5].p[i];
        ang = ang > 0.0f ? (ang < VM_PI_F / 2 ? ang : VM_PI_F / 2) : 0.0f;
        float u1, u2, ct, d[3];
        int pt;
        uint32_t site = vm_cone_site(c, base, i, &pt);
        vm_cone_uv_call(c, site, pt, s, ns, &u1, &u2);
        if (cosine) {
            float smax = sinf(ang);
            ct = sqrtf(fmax_(0.0f, 1.0f - u1 * smax * smax));
        } else {
            ct = 1.0f - u1 * (1.0f - cosf(ang));
        }
        vm_cone_dir(d0, ct, u2, d);
        float b = bias ? fmax_(value_at(bias, 0, i), 0.0f) : 0.0f;
        for (int k = 0; k < 3; k++) {
            odir[k][i] = d[k];
            oorg[k][i] = CMP(a[3], k)[i] + b * d[k];
            oph[k][i] = oorg[k][i];
        }
        c->bytes[i] = 1;
    }
    if (shade ? !can_shade(c, "gather") : !can_trace(c, "gather"))
        return;
    VmRayBatch rays = {.n = n,
                       .mask = c->bytes,
                       .org = {oorg[0], oorg[1], oorg[2]},
                       .dir = {odir[0], odir[1], odir[2]},
                       .raylevel = c->grid->raylevel,
                       .diffuse = cosine};
    VmRayHits hits = {dist, {oph[0], oph[1], oph[2]}, {onh[0], onh[1], onh[2]}, {0}};
    if (shade)
        c->svc->trace(c->host, &rays, &hits, oci, ooi);
    else
        c->svc->rayhittest(c->host, &rays, &hits);
    for (int i = 0; i < n; i++) {
        if (!c->bytes[i])
            continue;
        int hit = dist[i] < (maxdist ? value_at(maxdist, 0, i) : 1e20f);
        res[i] = hit ? 1.0f : 0.0f;
        olen[i] = dist[i];
        if (!hit)
            for (int k = 0; k < 3; k++)
                oci[k][i] = ooi[k][i] = 0.0f;
    }
}

/* depth(P): camera-space z of P mapped so the near clipping plane is 0 and
 * the far one 1 (option "Clipping" from the host; without it, z itself). */
void k_depth(VmCall *c)
{
    float clip[16], nearp = 0.0f, farp = 1.0f;
    const char *str = NULL;
    if (c->svc && c->svc->query &&
        c->svc->query(c->host, VM_QUERY_OPTION, "Clipping", clip, 16, &str) == 2 &&
        clip[1] > clip[0]) {
        nearp = clip[0];
        farp = clip[1];
    }
    const float *z = CMP(c->args[0], 2);
    float inv = 1.0f / (farp - nearp);
    for (int i = 0; i < c->n; i++)
        if (c->mask[i]) {
            float d = (z[c->args[0].varying ? i : 0] - nearp) * inv;
            c->res.p[c->res.varying ? i : 0] = isfinite(d) ? d : 0.0f;
        }
}

/* shadow("raytrace", P, ["bias", b]): in a light shader, the fraction of
 * the light the surfaces between P and the light take (1 behind an opaque
 * one, 0 where the way is clear, 1 - the transmission through coloured
 * glass, per channel for the colour form): towards -L for
 * |L| (a light at a position) or without end (a solar direction), as the
 * light's illuminate or solar statement left L. Anywhere else (no light's
 * L to follow) it is 0, with a warning. */
void vm_shadow_traced(VmCall *c, int first)
{
    int n = c->n, st = c->stride, nc = c->res.ncomp;
    const float *L = c->grid->g[GL_L];
    const unsigned char *lit = c->grid->lit;
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            for (int k = 0; k < nc; k++)
                CMP(c->res, k)[i] = 0.0f;
    if (!L || !lit) {
        vm_call_warn_once(c, "shadow(\"raytrace\"): only a light shader knows the way to its "
                             "light; returns 0");
        return;
    }
    if (first >= c->nargs || c->args[first].ncomp != 3) {
        vm_call_warn_once(c, "shadow(\"raytrace\"): takes (\"raytrace\", P, params...); returns 0");
        return;
    }
    float bias = 0.0f;
    for (int a = first + 1; a + 1 < c->nargs; a += 2) {
        if (c->args[a].s && !strcmp(c->args[a].s, "bias") && c->args[a + 1].ncomp == 1)
            bias = fmax_(c->args[a + 1].p[0], 0.0f);
        else
            vm_call_warn_once(c, "shadow(\"raytrace\"): unknown or malformed optional parameter "
                                 "(ignored)");
    }
    if (!can_trace(c, "shadow(\"raytrace\")"))
        return;
    float *org = c->scratch, *dir = c->scratch + 3 * st, *dist = c->scratch + 6 * st;
    float *ph = c->scratch + 7 * st, *len = sl_arena_alloc(c->arena, 4 * (size_t)st * sizeof(float));
    float *tr[3] = {len + st, len + 2 * st, len + 3 * st};
    const VmSlab *P = &c->args[first];
    for (int i = 0; i < n; i++) {
        c->bytes[i] = 0;
        if (!c->mask[i] || !lit[i])
            continue;
        float d[3] = {-L[i], -L[st + i], -L[2 * st + i]};
        float l = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(l > 0.0f) || !isfinite(l))
            continue;
        for (int k = 0; k < 3; k++) {
            dir[k * st + i] = d[k] / l;
            org[k * st + i] = value_at(P, k, i) + bias * d[k] / l;
        }
        len[i] = lit[i] == 2 ? 1e20f : l - bias;
        dist[i] = VM_RAY_MISS;
        c->bytes[i] = 1;
    }
    float *orgp[3] = {org, org + st, org + 2 * st};
    trace_segments(c, orgp, dir, dist, ph, len, tr);
    for (int i = 0; i < n; i++)
        if (c->bytes[i])
            for (int k = 0; k < nc; k++)
                CMP(c->res, k)[i] = 1.0f - (nc == 3 ? tr[k][i] : (tr[0][i] + tr[1][i] + tr[2][i]) / 3.0f);
}
