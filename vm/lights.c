/* lights.c: the light cache behind the light kernels (see lights.h).
 *
 * One slot per bound light holds its results on the current surface grid:
 * L, Cl and Ol as three-slab triples of the grid's stride, and the lit
 * bytes. A slot is filled on first request by running the light shader on
 * a VmGrid of the surface grid's shape whose Ps (and I, Ps - E with E the
 * origin) is the requested positions, and again when a request asks at
 * other positions (or normals); vm_lights_reset marks every slot stale.
 * A light whose result at a point depends on that point alone (it takes
 * no derivatives, reads no map and traces no ray) keeps the position (and,
 * when it reads Ns, the normal) each point last ran at, and runs again only
 * for the points of a request that are active and were not run there:
 * gathered into a grid without topology whose blocks keep each point's
 * random() identity, and its results scattered back. A volume shader
 * marching along its rays then runs its lights once per step for the rays
 * still marching, not for the whole grid. Ns is worked out only for a
 * light that reads it. Slabs grow with the largest grid seen and are
 * reused, so a thread allocates once. */
#include <math.h>
#include <string.h>
#include "../stdlib/builtins.h"
#include "../base/base.h"
#include "kernels.h"
#include "lights.h"

/* A light's output parameter after its run, for lightsource(). */
typedef struct {
    const char *name;           /* the shader's string table */
    VmParamView view;           /* vals and str point into buf and str */
    float *buf;
    size_t cap;                 /* floats in buf */
    char *str;
} SavedOut;

typedef struct {
    int state;                  /* 0 stale, 1 evaluated, -1 failed */
    SL_BUF(SavedOut) outs;
    float *L, *Cl, *Ol, *Ln;    /* 3 * cap floats each */
    float *litf;                /* cap floats */
    unsigned char *lit;         /* cap bytes */
    float *keyP, *keyN;         /* 3 * cap floats each: the Ps and Ns it ran at */
    unsigned char *valid;       /* cap bytes: the points whose results are those
                                   of a run at keyP and keyN (state 1) */
    int all_valid;              /* every point's valid byte is 1 */
} Slot;

/* What a light's shader fixes, worked out when it is bound. */
typedef struct {
    uint32_t reads;             /* vm_shader_globals of its shader */
    int per_point;              /* its result at a point depends on that point alone */
    VmLightKind kind;
} LightFacts;

struct VmLights {
    VmExec *exec;
    VmServices svc;             /* the light shaders' (shadow rays) */
    void *host;
    int current;                /* the light of the illuminance body running, or -1 */
    VmLightDef *defs;
    Slot *slots;
    int n, cap_defs;
    int cap;                    /* floats per slab in every slot */
    float *Ps, *Ns, *P, *E, *I, *N; /* 3 * cap floats each, shared by all slots */
    float *zero;                /* 3 * cap floats of 0: the N of a grid without one */
    const char **category;      /* per light: its __category, "" for none */
    VmGrid grid;                /* the grid evaluate runs a light on (its other globals NULL) */
    unsigned char *skip;        /* per light: VM_LIGHT_NONDIFFUSE | VM_LIGHT_NONSPECULAR */
    LightFacts *facts;          /* per light */
    /* a run on some points: cap entries each, 3 * cap floats per triple */
    int *idx;                   /* the gathered points' lanes, ascending */
    VmBlock *blocks;
    float *cPs, *cNs, *cE, *cI, *cL, *cCl, *cOl;
    unsigned char *clit;
    /* shadow rays (VmLightDef.shadows): 3 * cap floats each, cap bytes */
    float *rorg, *rdir, *rph, *rtr, *rdist, *rlen;
    unsigned char *rmask;
};

VmLights *vm_lights_new(const VmServices *svc, void *host)
{
    VmLights *l = sl_calloc(1, sizeof *l);
    l->exec = vm_exec_new(svc, host);
    if (svc)
        l->svc = *svc;
    l->host = host;
    l->current = -1;
    return l;
}

static void free_outs(Slot *s);

/* Every slot's slabs and saved outputs (a slot is stale after it). */
static void free_slabs(VmLights *l)
{
    for (int i = 0; i < l->cap_defs; i++) {
        free_outs(&l->slots[i]);
        vm_free(l->slots[i].L);
        vm_free(l->slots[i].Cl);
        vm_free(l->slots[i].Ol);
        vm_free(l->slots[i].Ln);
        vm_free(l->slots[i].litf);
        vm_free(l->slots[i].lit);
        vm_free(l->slots[i].keyP);
        vm_free(l->slots[i].keyN);
        vm_free(l->slots[i].valid);
        memset(&l->slots[i], 0, sizeof l->slots[i]);
    }
    float **gathered[] = {&l->cPs, &l->cNs, &l->cE, &l->cI, &l->cL, &l->cCl, &l->cOl,
                          &l->rorg, &l->rdir, &l->rph, &l->rtr, &l->rdist, &l->rlen};
    for (size_t k = 0; k < sizeof gathered / sizeof *gathered; k++) {
        vm_free(*gathered[k]);
        *gathered[k] = NULL;
    }
    vm_free(l->clit);
    vm_free(l->rmask);
    l->rmask = NULL;
    sl_free(l->idx);
    sl_free(l->blocks);
    l->clit = NULL;
    l->idx = NULL;
    l->blocks = NULL;
    vm_free(l->Ps);
    vm_free(l->Ns);
    vm_free(l->P);
    vm_free(l->E);
    vm_free(l->I);
    vm_free(l->N);
    vm_free(l->zero);
    l->Ps = l->Ns = l->P = l->E = l->I = l->N = l->zero = NULL;
    l->cap = 0;
}

static void free_outs(Slot *s)
{
    for (int i = 0; i < s->outs.len; i++) {
        sl_free(s->outs.data[i].buf);
        sl_free(s->outs.data[i].str);
    }
    SL_BUF_FREE(s->outs);
}

void vm_lights_free(VmLights *l)
{
    if (!l)
        return;
    free_slabs(l);
    sl_free(l->slots);
    sl_free(l->defs);
    sl_free(l->category);
    sl_free(l->skip);
    sl_free(l->facts);
    vm_exec_free(l->exec);
    sl_free(l);
}

void vm_lights_bind(VmLights *l, const VmLightDef *defs, int n)
{
    if (n > l->cap_defs) {
        int old = l->cap_defs;
        l->defs = sl_realloc(l->defs, (size_t)n * sizeof *l->defs);
        l->slots = sl_realloc(l->slots, (size_t)n * sizeof *l->slots);
        l->category = sl_realloc(l->category, (size_t)n * sizeof *l->category);
        l->skip = sl_realloc(l->skip, (size_t)n);
        l->facts = sl_realloc(l->facts, (size_t)n * sizeof *l->facts);
        memset(l->slots + old, 0, (size_t)(n - old) * sizeof *l->slots);
        l->cap_defs = n;
        free_slabs(l);          /* the next grid allocates every slot anew */
    }
    if (n > 0)
        memcpy(l->defs, defs, (size_t)n * sizeof *defs);
    for (int i = 0; i < n; i++) {
        const char *c = vm_instance_string(defs[i].inst, "__category");
        l->category[i] = c ? c : "";
        float nd = 0, ns = 0;
        vm_instance_float(defs[i].inst, "__nondiffuse", &nd);
        vm_instance_float(defs[i].inst, "__nonspecular", &ns);
        l->skip[i] = (nd != 0 ? VM_LIGHT_NONDIFFUSE : 0) | (ns != 0 ? VM_LIGHT_NONSPECULAR : 0);
        const VmShader *sh = vm_instance_shader(defs[i].inst);
        const SloShader *slo = vm_shader_slo(sh);
        l->facts[i].reads = vm_shader_globals(sh);
        /* no derivatives (which read the neighbours), no map lookups (whose
         * filter widths are derivatives) and no rays (whose cones are) */
        l->facts[i].per_point =
            !(slo->needs_services & (SL_NEED_DERIVS | SL_NEED_TEXTURE | SL_NEED_TRACE));
        l->facts[i].kind = slo->needs_services & SL_NEED_EMITS ? VM_LIGHT_SOLID : VM_LIGHT_AMBIENT;
    }
    l->n = n;
    vm_lights_reset(l);
}

void vm_lights_reset(VmLights *l)
{
    for (int i = 0; i < l->n; i++)
        l->slots[i].state = 0;
    l->current = -1;
}

void vm_lights_set_current(VmLights *l, int i)
{
    if (l)
        l->current = i >= 0 && i < l->n ? i : -1;
}

/* Copy the light's output parameters out of its exec's registers, which
 * the next light's run reuses. After a run on m gathered points (idx not
 * NULL), a varying output goes to those points' lanes of a slab of the
 * surface grid's stride st, the other lanes keeping what earlier runs
 * left. */
static void save_outputs(VmLights *l, Slot *s, const VmLightDef *d, const int *idx, int m, int st)
{
    const SloShader *slo = vm_shader_slo(vm_instance_shader(d->inst));
    int k = 0;
    for (uint32_t i = 0; i < slo->nparams; i++) {
        const SloParam *p = &slo->params[i];
        VmParamView v;
        if (!p->is_output || vm_exec_param(l->exec, slo->strings[p->name], 1, &v) != 0)
            continue;
        if (k == s->outs.len) {
            SavedOut z = {0};
            SL_PUSH(s->outs, z);
        }
        SavedOut *o = &s->outs.data[k++];
        o->name = slo->strings[p->name];
        o->view = v;
        int nf = sl_kind_floats(sl_type_kind(v.type));
        int scatter = idx && v.varying;
        size_t need = (size_t)nf * (size_t)(scatter ? st : v.varying ? v.stride : 1);
        int kept = scatter && o->view.varying && o->view.stride == st && o->view.type == v.type &&
                   o->cap >= need;
        if (need > o->cap) {
            o->buf = sl_realloc(o->buf, need * sizeof *o->buf);
            o->cap = need;
        }
        if (scatter) {
            if (!kept)
                memset(o->buf, 0, need * sizeof *o->buf);
            for (int c = 0; c < nf; c++)
                for (int j = 0; j < m; j++)
                    o->buf[(size_t)c * st + idx[j]] = v.vals[(size_t)c * v.stride + j];
        } else if (need) {
            memcpy(o->buf, v.vals, need * sizeof *o->buf);
        }
        sl_free(o->str);
        o->str = v.str ? sl_strdup(v.str) : NULL;
        o->view.vals = o->buf;
        o->view.str = o->str;
        if (scatter)
            o->view.stride = st;
    }
    for (int j = k; j < s->outs.len; j++)
        s->outs.data[j].name = NULL;
}

int vm_lights_skips(const VmLights *l, int i, int what)
{
    return l && i >= 0 && i < l->n && (l->skip[i] & what) != 0;
}

int vm_lights_output(const VmLights *l, const char *name, VmParamView *out)
{
    memset(out, 0, sizeof *out);
    if (!l || l->current < 0 || l->slots[l->current].state != 1)
        return -1;
    const Slot *s = &l->slots[l->current];
    for (int i = 0; i < s->outs.len; i++)
        if (s->outs.data[i].name && !strcmp(s->outs.data[i].name, name)) {
            *out = s->outs.data[i].view;
            return 0;
        }
    return -1;
}

VmStats vm_lights_stats(const VmLights *l) { return vm_exec_stats(l->exec); }
VmExec *vm_lights_exec(VmLights *l) { return l->exec; }
int vm_lights_count(const VmLights *l) { return l ? l->n : 0; }

static void ensure_cap(VmLights *l, int stride)
{
    if (stride <= l->cap)
        return;
    free_slabs(l);
    size_t f = 3 * (size_t)stride;
    for (int i = 0; i < l->cap_defs; i++) {
        l->slots[i].L = vm_alloc_floats(f);
        l->slots[i].Cl = vm_alloc_floats(f);
        l->slots[i].Ol = vm_alloc_floats(f);
        l->slots[i].Ln = vm_alloc_floats(f);
        l->slots[i].litf = vm_alloc_floats((size_t)stride);
        l->slots[i].lit = (unsigned char *)vm_alloc_floats((size_t)stride / 4 + 1);
        l->slots[i].keyP = vm_alloc_floats(f);
        l->slots[i].keyN = vm_alloc_floats(f);
        l->slots[i].valid = (unsigned char *)vm_alloc_floats((size_t)stride / 4 + 1);
    }
    float **gathered[] = {&l->cPs, &l->cNs, &l->cE, &l->cI, &l->cL, &l->cCl, &l->cOl,
                          &l->rorg, &l->rdir, &l->rph, &l->rtr, &l->rdist, &l->rlen};
    for (size_t k = 0; k < sizeof gathered / sizeof *gathered; k++)
        *gathered[k] = vm_alloc_floats(f);
    l->clit = (unsigned char *)vm_alloc_floats((size_t)stride / 4 + 1);
    l->rmask = (unsigned char *)vm_alloc_floats((size_t)stride / 4 + 1);
    l->idx = sl_malloc((size_t)stride * sizeof *l->idx);
    l->blocks = sl_malloc((size_t)stride * sizeof *l->blocks);
    l->Ps = vm_alloc_floats(f);
    l->Ns = vm_alloc_floats(f);
    l->P = vm_alloc_floats(f);
    l->E = vm_alloc_floats(f);
    l->I = vm_alloc_floats(f);
    l->N = vm_alloc_floats(f);
    l->zero = vm_alloc_floats(f);
    l->cap = stride;
}

/* RISpec categories: a light's __category is a comma-separated list; a
 * wanted category matches a light listing it, "-name" one that does not. */
static int listed(const char *list, const char *name, size_t len)
{
    while (*list) {
        const char *end = strchr(list, ',');
        size_t n = end ? (size_t)(end - list) : strlen(list);
        while (n && *list == ' ')
            list++, n--;
        while (n && list[n - 1] == ' ')
            n--;
        if (n == len && strncmp(list, name, len) == 0)
            return 1;
        if (!end)
            break;
        list = end + 1;
    }
    return 0;
}

static int category_matches(const char *have, const char *want)
{
    if (!want || !*want)
        return 1;
    if (*want == '-')
        return !listed(have, want + 1, strlen(want + 1));
    return listed(have, want, strlen(want));
}

/* Ns: the request's normal where it gives one that is not (0,0,0), else
 * the surface's N, else 0; a blend per lane over restrict, aligned slabs,
 * so that it vectorises. */
static void normals_from(const float *restrict ax_, const float *restrict ay_,
                         const float *restrict az_, const float *restrict bx_,
                         const float *restrict by_, const float *restrict bz_,
                         float *restrict dx_, float *restrict dy_, float *restrict dz_, int n)
{
    const float *ax = VM_ALIGNED(ax_), *ay = VM_ALIGNED(ay_), *az = VM_ALIGNED(az_);
    const float *bx = VM_ALIGNED(bx_), *by = VM_ALIGNED(by_), *bz = VM_ALIGNED(bz_);
    float *dx = VM_ALIGNED(dx_), *dy = VM_ALIGNED(dy_), *dz = VM_ALIGNED(dz_);
    VM_FOR(j, n, {
        int32_t own = vm_lane(ax[j] != 0.0f) | vm_lane(ay[j] != 0.0f) | vm_lane(az[j] != 0.0f);
        dx[j] = vm_blend(bx[j], ax[j], own);
        dy[j] = vm_blend(by[j], ay[j], own);
        dz[j] = vm_blend(bz[j], az[j], own);
    });
}

/* Whether light i reads Ns: only then is Ns worked out for it and part of
 * what makes a request the same as the last. */
static int reads_Ns(const VmLights *l, int i) { return (l->facts[i].reads & GL_BIT(GL_Ns)) != 0; }

static void normals_lit(VmLights *l, const VmGrid *sg, const float *const nrm[3])
{
    size_t st = (size_t)sg->stride;
    int n = sg->n;
    const float *sn = sg->g[GL_N] ? sg->g[GL_N] : l->zero;
    if (nrm)
        normals_from(nrm[0], nrm[1], nrm[2], sn, sn + st, sn + 2 * st, l->Ns, l->Ns + st,
                     l->Ns + 2 * st, n);
    else
        memcpy(l->Ns, sn, 3 * st * sizeof(float));
}

/* The unit vector from each point to the light, -L / |L| (0 where L is
 * 0), over restrict, aligned slabs so that it vectorises. */
static void toward_light(const float *restrict lx_, const float *restrict ly_,
                         const float *restrict lz_, float *restrict nx_, float *restrict ny_,
                         float *restrict nz_, int n)
{
    const float *lx = VM_ALIGNED(lx_), *ly = VM_ALIGNED(ly_), *lz = VM_ALIGNED(lz_);
    float *nx = VM_ALIGNED(nx_), *ny = VM_ALIGNED(ny_), *nz = VM_ALIGNED(nz_);
    VM_FOR(j, n, {
        float l2 = lx[j] * lx[j] + ly[j] * ly[j] + lz[j] * lz[j];
        float inv = vm_blend(0.0f, -1.0f / sqrtf(l2), vm_lane(l2 > 0.0f));
        nx[j] = lx[j] * inv, ny[j] = ly[j] * inv, nz[j] = lz[j] * inv;
    });
}

/* The light's E and I = Ps - E: the surface grid's E (the eye, a point of
 * an orthographic camera's image plane, the origin of the ray that found a
 * hit), or P - I where the grid has I and P but no E, else the origin.
 * Made only for a light that reads either (reads_eye); the others' runs
 * see neither. */
static void sub_lanes(const float *restrict a_, const float *restrict b_, float *restrict d_, int n)
{
    const float *a = VM_ALIGNED(a_), *b = VM_ALIGNED(b_);
    float *d = VM_ALIGNED(d_);
    VM_FOR(j, n, d[j] = a[j] - b[j]);
}

static int reads_eye(const VmLights *l, int i)
{
    return (l->facts[i].reads & (GL_BIT(GL_E) | GL_BIT(GL_I))) != 0;
}

static void eye(VmLights *l, const VmGrid *sg)
{
    int st = sg->stride, n = sg->n;
    const float *E = sg->g[GL_E], *I = sg->g[GL_I], *P = sg->g[GL_P];
    for (size_t k = 0; k < 3; k++) {
        size_t o = k * (size_t)st;
        if (E)
            memcpy(l->E + o, E + o, (size_t)n * sizeof(float));
        else if (I && P)
            sub_lanes(P + o, I + o, l->E + o, n);
        else
            memset(l->E + o, 0, (size_t)n * sizeof(float));
        sub_lanes(l->Ps + o, l->E + o, l->I + o, n);
    }
}

static void fill_lanes(float *restrict d_, float v, int n)
{
    float *d = VM_ALIGNED(d_);
    VM_FOR(j, n, d[j] = v);
}

/* 1 where a light reaches the point, else 0, as floats for vector loops. */
static void lit_floats(const unsigned char *restrict lit, float *restrict f_, int n)
{
    float *f = VM_ALIGNED(f_);
    VM_FOR(j, n, f[j] = lit[j] ? 1.0f : 0.0f);
}

/* VmLightDef.shadows: Cl of the lit points of a run on n points (stride
 * st) times the light that passes between Ps and the light. */
static void shadow_rays(VmLights *l, const VmGrid *g, const float *Ps, const float *L,
                        const unsigned char *lit, float *Cl)
{
    if (!l->svc.rayhittest)
        return;
    int n = g->n, st = g->stride, any = 0;
    for (int i = 0; i < n; i++) {
        l->rmask[i] = 0;
        if (!lit[i])
            continue;
        float d[3] = {-L[i], -L[st + i], -L[2 * st + i]};
        float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(len > 0.0f) || !isfinite(len))
            continue;
        for (int k = 0; k < 3; k++) {
            l->rdir[k * st + i] = d[k] / len;
            l->rorg[k * st + i] = Ps[k * st + i];
            l->rtr[k * st + i] = -1.0f;
        }
        l->rlen[i] = lit[i] == 2 ? 1e20f : len * (1.0f - 1e-4f);
        l->rdist[i] = VM_RAY_MISS;
        l->rmask[i] = 1;
        any = 1;
    }
    if (!any)
        return;
    float *dir = l->rdir, *org = l->rorg, *ph = l->rph, *tr = l->rtr;
    VmRayBatch rays = {.n = n,
                       .mask = l->rmask,
                       .org = {org, org + st, org + 2 * st},
                       .dir = {dir, dir + st, dir + 2 * st},
                       .raylevel = g->raylevel,
                       .transmission = 1,
                       .tmax = l->rlen};
    VmRayHits hits = {l->rdist, {ph, ph + st, ph + 2 * st}, {ph, ph + st, ph + 2 * st},
                      {tr, tr + st, tr + 2 * st}};
    l->svc.rayhittest(l->host, &rays, &hits);
    for (int i = 0; i < n; i++) {
        if (!l->rmask[i])
            continue;
        for (int k = 0; k < 3; k++) {
            float t = tr[k * st + i];
            if (!(t >= 0.0f))
                t = l->rdist[i] < l->rlen[i] ? 0.0f : 1.0f;
            Cl[k * st + i] *= t;
        }
    }
}

/* Run light i on a grid of n points and stride st whose slabs are Ps, Ns,
 * E, I (given; NULL for a light that reads neither) and L, Cl, Ol, lit
 * (zeroed here), the rest of the grid's shape from g0; P and N are the
 * light's origin and axis. */
static int run_light(VmLights *l, int i, const VmGrid *sg, const VmGrid *shape, float *Ps, float *Ns,
                     float *E, float *I, float *L, float *Cl, float *Ol, unsigned char *lit)
{
    const VmLightDef *d = &l->defs[i];
    int n = shape->n, st = shape->stride;
    uint32_t reads = l->facts[i].reads;
    int wantP = (reads & GL_BIT(GL_P)) != 0, wantN = (reads & GL_BIT(GL_N)) != 0;
    for (int k = 0; k < 3; k++) {
        float o = d->sample ? d->sample_P[k] : d->shader_to_current[3][k];
        float nk = d->sample ? d->sample_N[k] : d->current_to_shader[k][2];
        if (wantP)
            fill_lanes(l->P + (size_t)k * st, o, n);
        if (wantN)
            fill_lanes(l->N + (size_t)k * st, nk, n);
    }
    memset(L, 0, 3 * (size_t)st * sizeof(float));
    memset(Cl, 0, 3 * (size_t)st * sizeof(float));
    memset(Ol, 0, 3 * (size_t)st * sizeof(float));
    memset(lit, 0, (size_t)st);
    VmGrid *g = &l->grid;     /* the globals set here, the rest NULL */
    g->n = n;
    g->stride = st;
    g->nu = shape->nu;
    g->nv = shape->nv;
    g->blocks = shape->blocks;
    g->nblocks = shape->nblocks;
    g->seed = sg->seed ^ (0x9e3779b9u * (uint32_t)(i + 1));
    g->sampling = sg->sampling;
    g->raylevel = sg->raylevel;
    g->diffusedepth = sg->diffusedepth;
    g->g[GL_Ps] = Ps;
    g->g[GL_Ns] = Ns;
    g->g[GL_I] = I;
    g->g[GL_E] = E;
    g->g[GL_P] = wantP ? l->P : NULL;
    g->g[GL_N] = wantN ? l->N : NULL;
    g->g[GL_L] = L;
    g->g[GL_Cl] = Cl;
    g->g[GL_Ol] = Ol;
    g->lit = lit;
    g->shader_space = d->spaces;
    int rc = vm_run(l->exec, d->inst, g);
    if (rc == 0 && d->shadows)
        shadow_rays(l, g, Ps, L, lit, Cl);
    if (d->sample)
        for (size_t j = 0; j < 3 * (size_t)st; j++)
            Cl[j] *= d->weight, Ol[j] *= d->weight;
    return rc;
}

/* The direction to the light, which diffuse, specular and phong share,
 * and the lit bytes as floats. */
static void derived(Slot *s, int n, int st)
{
    toward_light(s->L, s->L + st, s->L + 2 * (size_t)st, s->Ln, s->Ln + st, s->Ln + 2 * (size_t)st, n);
    lit_floats(s->lit, s->litf, n);
}

/* Light i on every point of the surface grid, at pos. */
static int evaluate(VmLights *l, int i, const VmGrid *sg, const float *const pos[3])
{
    Slot *s = &l->slots[i];
    int st = sg->stride, n = sg->n, readsN = reads_Ns(l, i);
    for (int k = 0; k < 3; k++) {
        memcpy(l->Ps + (size_t)k * st, pos[k], (size_t)n * sizeof(float));
        memcpy(s->keyP + (size_t)k * st, pos[k], (size_t)n * sizeof(float));
        if (readsN)
            memcpy(s->keyN + (size_t)k * st, l->Ns + (size_t)k * st, (size_t)n * sizeof(float));
    }
    int eyed = reads_eye(l, i);
    if (eyed)
        eye(l, sg);
    int rc = run_light(l, i, sg, sg, l->Ps, l->Ns, eyed ? l->E : NULL, eyed ? l->I : NULL, s->L, s->Cl,
                       s->Ol, s->lit);
    s->state = rc == 0 ? 1 : -1;
    if (rc == 0)
        save_outputs(l, s, &l->defs[i], NULL, 0, st);
    memset(s->valid, 1, (size_t)n);
    s->all_valid = 1;
    derived(s, n, st);
    return rc;
}

/* The blocks of the m points l->idx gathered from grid sg: each run of
 * them that lies in one block of sg, with that block's seed and the run's
 * first index in it. Returns how many. */
static int gather_blocks(VmLights *l, const VmGrid *sg, int m)
{
    VmBlock whole = {0, sg->n, 1, 0, 0};
    const VmBlock *ob = sg->blocks && sg->nblocks > 0 ? sg->blocks : &whole;
    int nob = sg->blocks && sg->nblocks > 0 ? sg->nblocks : 1, q = 0, nb = 0;
    for (int j = 0; j < m; j++) {
        int lane = l->idx[j];
        while (q + 1 < nob && lane >= ob[q].off + ob[q].nu * ob[q].nv)
            q++;
        VmBlock *last = nb ? &l->blocks[nb - 1] : NULL;
        if (last && lane == l->idx[j - 1] + 1 && last->seed == ob[q].seed &&
            lane - ob[q].off == last->first + last->nu) {
            last->nu++;
            continue;
        }
        l->blocks[nb++] = (VmBlock){j, 1, 1, ob[q].seed, lane - ob[q].off};
    }
    return nb;
}

static void gather(const float *restrict from, float *restrict to, const int *restrict idx, int m,
                   int st, int cst)
{
    for (int k = 0; k < 3; k++)
        for (int j = 0; j < m; j++)
            to[(size_t)k * cst + j] = from[(size_t)k * st + idx[j]];
}

static void scatter(const float *restrict from, float *restrict to, const int *restrict idx, int m,
                    int st, int cst)
{
    for (int k = 0; k < 3; k++)
        for (int j = 0; j < m; j++)
            to[(size_t)k * st + idx[j]] = from[(size_t)k * cst + j];
}

/* Light i on the m points l->idx of the surface grid, at pos. */
static int evaluate_points(VmLights *l, int i, const VmGrid *sg, const float *const pos[3], int m)
{
    Slot *s = &l->slots[i];
    int st = sg->stride, n = sg->n, cst = vm_pad(m), readsN = reads_Ns(l, i);
    const int *idx = l->idx;
    for (int k = 0; k < 3; k++) {
        memcpy(l->Ps + (size_t)k * st, pos[k], (size_t)n * sizeof(float));
        for (int j = 0; j < m; j++) {
            size_t at = (size_t)k * st + idx[j];
            s->keyP[at] = pos[k][idx[j]];
            if (readsN)
                s->keyN[at] = l->Ns[at];
        }
    }
    int eyed = reads_eye(l, i);
    gather(l->Ps, l->cPs, idx, m, st, cst);
    gather(l->Ns, l->cNs, idx, m, st, cst);
    if (eyed) {
        eye(l, sg);
        gather(l->E, l->cE, idx, m, st, cst);
        gather(l->I, l->cI, idx, m, st, cst);
    }
    VmGrid shape = {0};
    shape.n = m;
    shape.stride = cst;
    shape.blocks = l->blocks;
    shape.nblocks = gather_blocks(l, sg, m);
    int rc = run_light(l, i, sg, &shape, l->cPs, l->cNs, eyed ? l->cE : NULL, eyed ? l->cI : NULL,
                       l->cL, l->cCl, l->cOl, l->clit);
    if (rc != 0) {
        s->state = -1;
        return rc;
    }
    scatter(l->cL, s->L, idx, m, st, cst);
    scatter(l->cCl, s->Cl, idx, m, st, cst);
    scatter(l->cOl, s->Ol, idx, m, st, cst);
    for (int j = 0; j < m; j++) {
        s->lit[idx[j]] = l->clit[j];
        s->valid[idx[j]] = 1;
    }
    save_outputs(l, s, &l->defs[i], idx, m, st);
    derived(s, n, st);
    s->state = 1;
    return 0;
}

/* Whether light i last ran at these positions and at the normals
 * normals_lit left in l->Ns (those only for a light that reads Ns). */
static int same_request(const VmLights *l, int i, const VmGrid *sg, const float *const pos[3])
{
    const Slot *s = &l->slots[i];
    size_t st = (size_t)sg->stride, bytes = (size_t)sg->n * sizeof(float);
    int readsN = reads_Ns(l, i);
    for (int k = 0; k < 3; k++) {
        if (memcmp(s->keyP + k * st, pos[k], bytes) != 0)
            return 0;
        if (readsN && memcmp(s->keyN + k * st, l->Ns + k * st, bytes) != 0)
            return 0;
    }
    return 1;
}

/* The points of a request (its active lanes, every lane for mask NULL)
 * that light i has no result for at their position and normal, into
 * l->idx; how many. A stale slot runs every point of the request, and one
 * whose every point ran at these positions and normals none: neither
 * needs the lane by lane comparison. */
static int points_to_run(VmLights *l, int i, const VmGrid *sg, const float *const pos[3],
                         const int32_t *mask)
{
    const Slot *s = &l->slots[i];
    size_t st = (size_t)sg->stride;
    int readsN = reads_Ns(l, i);
    int m = 0;
    if (s->state == 1 && s->all_valid && same_request(l, i, sg, pos))
        return 0;
    if (s->state == 0 && !mask)
        return sg->n;
    for (int j = 0; j < sg->n; j++) {
        if (mask && !mask[j])
            continue;
        int same = s->state == 1 && s->valid[j];
        for (int k = 0; k < 3 && same; k++) {
            same = memcmp(&s->keyP[k * st + j], &pos[k][j], sizeof(float)) == 0;
            if (readsN && same)
                same = memcmp(&s->keyN[k * st + j], &l->Ns[k * st + j], sizeof(float)) == 0;
        }
        if (!same)
            l->idx[m++] = j;
    }
    return m;
}

VmLightKind vm_lights_kind(const VmLights *l, int i)
{
    if (!l || i < 0 || i >= l->n)
        return VM_LIGHT_NONE;
    return l->facts[i].kind;
}

int vm_lights_get(VmLights *l, int i, const char *category, const VmGrid *grid,
                  const float *const pos[3], const float *const nrm[3], const int32_t *mask,
                  VmLightResult *out)
{
    static const VmLightResult none;
    *out = none;
    if (!l || i < 0 || i >= l->n || !category_matches(l->category[i], category))
        return 0;
    ensure_cap(l, grid->stride);
    Slot *s = &l->slots[i];
    if (reads_Ns(l, i))
        normals_lit(l, grid, nrm);
    if (!l->facts[i].per_point) {
        if (s->state != 0 && !same_request(l, i, grid, pos))
            s->state = 0;
        if (s->state == 0)
            evaluate(l, i, grid, pos);
    } else if (s->state >= 0) {
        int m = points_to_run(l, i, grid, pos, mask);
        if (s->state == 0 && m < grid->n) {
            memset(s->valid, 0, (size_t)grid->n);
            s->all_valid = 0;
        }
        if (m == grid->n)
            evaluate(l, i, grid, pos);
        else if (m > 0)
            evaluate_points(l, i, grid, pos, m);
    }
    if (s->state < 0)
        return -1;
    int st = grid->stride;
    out->kind = vm_lights_kind(l, i);
    for (int k = 0; k < 3; k++) {
        out->L[k] = s->L + (size_t)k * st;
        out->Cl[k] = s->Cl + (size_t)k * st;
        out->Ol[k] = s->Ol + (size_t)k * st;
        out->Ln[k] = s->Ln + (size_t)k * st;
    }
    out->lit = s->lit;
    out->litf = s->litf;
    return 0;
}
