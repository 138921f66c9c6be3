/* kernels_trace.c: the ray-traced environment of BMRT/Entropy, and
 * raylevel().
 *
 * float environment("reflection", R, ["blur", b], ["samples", n]) casts n
 * rays from each shading point P in a cone about R and returns the fraction
 * that hit something: the reflection occlusion of Listing 5.2. The cone's
 * half-angle is b * pi/2 (b = 1 spreads over the hemisphere; b = 0 is the
 * mirror direction; a ray through a surface of opacity o counts o, as
 * occlusion() counts); directions are stratified in the cone's solid angle
 * and seeded like random() (grid, point, call site, sample), so images do
 * not depend on threads. Only whether a ray hits matters, so the batch goes
 * to the host as an any-hit query. The map names "reflection" and
 * "raytrace" are traced; any other name is a lat-long environment map,
 * looked up by kernels_texture.c. The rows are BF_CHANNEL: the channel is
 * the second argument (ignored when tracing), the direction follows it.
 * color environment("reflection", ...) averages the colour of the surfaces
 * its rays hit instead (shaded through services->trace), misses counting
 * black. */
#include "cone.h"
#include "kernels_texture.h"


/* Component k of slab s at lane i (a uniform slab has one lane). */
static float value_at(const VmSlab *s, int k, int i) { return s->p[k * s->cs + (s->varying ? i : 0)]; }


/* The direction follows the map name and its channel. */
#define FIRST_COORD 2

static int is_traced(const VmCall *c) { return sl_builtin_ray_map(c->row, c->args[0].s); }

/* The float form counts the rays that hit (any-hit queries); the colour
 * form averages the colour of the surfaces they hit (shaded through
 * services->trace), misses counting black. */
static void traced_environment(VmCall *c, int first)
{
    int n = c->n, st = c->stride, nc = c->res.ncomp, shade = nc == 3;
    float *out[3] = {CMP(c->res, 0), shade ? CMP(c->res, 1) : NULL, shade ? CMP(c->res, 2) : NULL};
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            for (int k = 0; k < nc; k++)
                out[k][i] = 0.0f;
    if (first >= c->nargs || c->args[first].s || c->args[first].ncomp != 3) {
        vm_call_warn_once(c, "environment(\"reflection\"): takes (name, R, params...); returns 0");
        return;
    }
    const VmSlab *blur = NULL, *samples = NULL;
    for (int a = first + 1; a + 1 < c->nargs; a += 2) {
        const char *name = c->args[a].s;
        if (name && !strcmp(name, "blur") && c->args[a + 1].ncomp == 1)
            blur = &c->args[a + 1];
        else if (name && !strcmp(name, "samples") && c->args[a + 1].ncomp == 1)
            samples = &c->args[a + 1];
        else
            vm_call_warn_once(c, "environment: unknown or malformed optional parameter (ignored)");
    }
    int nsamples = 1;
    for (int i = 0; i < n; i++)
        if (c->mask[i] && samples) {
            float s = value_at(samples, 0, i);
            int k = s >= 1 && s <= 4096 ? (int)s : s > 4096 ? 4096 : 1;
            nsamples = k > nsamples ? k : nsamples;
        }
    const float *P = c->grid->g[GL_P];
    float *dir = c->scratch, *dist = c->scratch + 3 * st;
    float *ph = c->scratch + 4 * st, *nh = c->scratch + 7 * st;
    int active = 0;
    for (int i = 0; i < n; i++) {
        c->bytes[i] = c->mask[i] != 0 && P;
        active += c->bytes[i];
    }
    if (!P || !c->svc || !(shade ? c->svc->trace != NULL : c->svc->rayhittest != NULL)) {
        if (active || (!P && n))
            vm_call_warn_once(c, shade ? "color environment(\"reflection\"): the renderer offers no "
                                         "ray tracing; returns 0"
                                       : "environment(\"reflection\"): the renderer offers no ray "
                                         "tracing; nothing is occluded");
        return;
    }
    float *ci = shade ? sl_arena_alloc(c->arena, 4 * (size_t)st * sizeof(float)) : NULL;
    float *cip[3] = {ci, ci ? ci + st : NULL, ci ? ci + 2 * (size_t)st : NULL};
    float *tr = shade ? NULL : sl_arena_alloc(c->arena, 3 * (size_t)st * sizeof(float));
    const VmSlab *R = &c->args[first];
    for (int s = 0; s < nsamples; s++) {
        for (int i = 0; i < n; i++) {
            if (!c->bytes[i])
                continue;
            float r[3] = {value_at(R, 0, i), value_at(R, 1, i), value_at(R, 2, i)};
            float l = sqrtf(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            if (!(l > 0) || !isfinite(l)) {
                dir[i] = dir[st + i] = dir[2 * st + i] = 0.0f;   /* no direction: a miss */
                continue;
            }
            for (int k = 0; k < 3; k++)
                r[k] /= l;
            float b = blur ? value_at(blur, 0, i) : 0.0f;
            b = b > 0 ? (b < 1 ? b : 1) : 0;
            /* stratified in s along the cone's cos(theta), jittered */
            float u1, u2, d[3];
            int pt;
            uint32_t site = vm_cone_site(c, c->count, i, &pt);
            vm_cone_uv_call(c, site, pt, s, nsamples, &u1, &u2);
            float cosmax = cosf(b * 0.5f * VM_PI_F);
            vm_cone_dir(r, 1.0f - u1 * (1.0f - cosmax), u2, d);
            for (int k = 0; k < 3; k++)
                dir[k * st + i] = d[k];
        }
        VmRayBatch rays = {.n = n,
                           .mask = c->bytes,
                           .org = {P, P + st, P + 2 * st},
                           .dir = {dir, dir + st, dir + 2 * st},
                           .raylevel = c->grid->raylevel,
                           .any_hit = !shade};
        VmRayHits res = {dist, {ph, ph + st, ph + 2 * st}, {nh, nh + st, nh + 2 * st},
                         {tr, tr + st, tr + 2 * st}};
        for (int i = 0; i < n; i++)
            dist[i] = VM_RAY_MISS;
        if (shade) {
            float *op[3] = {ci + 3 * (size_t)st, ci + 3 * (size_t)st, ci + 3 * (size_t)st};
            c->svc->trace(c->host, &rays, &res, cip, op);
        } else {
            vm_hit_test(c, &rays, &res);
            for (int i = 0; i < n; i++)
                if (c->bytes[i])
                    out[0][i] += 1.0f - (tr[i] + tr[st + i] + tr[2 * st + i]) / 3.0f;
            continue;
        }
        for (int i = 0; i < n; i++)
            if (c->bytes[i] && dist[i] < 1e20f)
                for (int k = 0; k < nc; k++)
                    out[k][i] += cip[k][i];
    }
    for (int i = 0; i < n; i++)
        if (c->mask[i])
            for (int k = 0; k < nc; k++)
                out[k][i] /= (float)nsamples;
}

void k_environment_f(VmCall *c)
{
    if (is_traced(c))
        traced_environment(c, FIRST_COORD);
    else
        vm_environment_map(c, FIRST_COORD);
}

void k_environment_c(VmCall *c)
{
    if (is_traced(c))
        traced_environment(c, FIRST_COORD);
    else
        vm_environment_map(c, FIRST_COORD);
}

void k_raylevel(VmCall *c)
{
    for (int i = 0; i < c->n; i++)
        if (c->mask[i])
            c->res.p[i] = (float)c->grid->raylevel;
}
