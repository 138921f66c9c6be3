/* kernels_texture.c: texture(), environment() of a map, shadow() and
 * textureinfo(), over services->texture and services->textureinfo.
 *
 * The rows are BF_CHANNEL: args[0] is the map name, args[1] the channel
 * slc took from name[channel] (0 without one), then the coordinates, then
 * "name", value pairs:
 *   texture(name)                  s, t are the grid's globals
 *   texture(name, s, t)
 *   texture(name, s1,t1, s2,t2, s3,t3, s4,t4)    a quadrilateral
 *   environment(name, R) | environment(name, R1, R2, R3, R4)
 *   shadow(name, P)      | shadow(name, P1, P2, P3, P4)
 * Parameters: "blur" (both axes), "sblur", "tblur" (fractions of the map),
 * "width", "swidth", "twidth" (multipliers of the footprint), "filter"
 * ("box": bilinear, the default; "gaussian", "disk", "radial-bspline":
 * bicubic when magnifying; "closest"/"point"), "fill" (missing channels
 * and unreadable maps), "samples" (shadow, default 16; a map lookup is
 * one filtered lookup and ignores it), "bias" (shadow depth bias),
 * "irradiance" (environment: non-zero returns E(R)/pi, the map's diffuse
 * light on a surface of normal R; its first active lane decides),
 * "glossy" (environment: the roughness, per lane, of a glossy lobe about
 * R the map's light is averaged over; the last of the two given wins).
 * Unknown ones warn once and are ignored.
 *
 * The footprint. A quadrilateral gives it directly: (corner 2 - corner 1
 * + corner 4 - corner 3) / 2 along u and (3 - 1 + 4 - 2) / 2 along v, the
 * corners in RISpec's order. A single coordinate on a grid with topology
 * (VmGrid nu x nv, or each of its blocks) takes the change of the coordinate across one
 * micropolygon along u and along v: the centred difference of its
 * neighbours' values halved (one-sided at the grid's edges and next to
 * lanes the mask turns off), which is Du(x) du and Dv(x) dv as
 * kernels_deriv.c computes them. Without topology (a batch of ray hits)
 * the footprint is zero: a point lookup, blur only.
 *
 * An environment direction is used as given: the map is indexed by its
 * components, so a shader turns R into the space the map was made in
 * first (vtransform("world", R)), as PRMan and BMRT shaders do. A shadow
 * point arrives in current space and is looked up in "world" space
 * (services->space; without it current is taken as world), where the
 * map's matrices lead. A map that cannot be read warns once
 * per call site (the host names the file) and gives the fill value;
 * every result is finite, whatever the inputs. */
#include <stdarg.h>
#include <stdio.h>
#include "kernels_lanes.h"
#include "kernels_texture.h"

typedef struct {
    const float *sblur, *tblur, *swidth, *twidth, *bias, *roughness;
    float fill;
    VmTexFilter filter;
    int samples;
    VmTexLobe lobe;
} TexOpts;

static const char *fname(const VmCall *c) { return sl_builtins[c->row].name; }

/* The value of a (normally uniform) argument: its first active lane. */
static float first_value(const VmCall *c, const VmSlab *a)
{
    if (!a->p)
        return 0.0f;
    if (a->varying)
        for (int i = 0; i < c->n; i++)
            if (c->mask[i])
                return a->p[i];
    return a->p[0];
}

/* A per-lane view of component k of a float argument: the slab itself
 * when it is varying or the call has one lane, else a broadcast copy. */
static const float *lanes_of(VmCall *c, const VmSlab *a, int k)
{
    if (a->varying || c->n == 1)
        return CMP(*a, k);
    float *p = sl_arena_alloc(c->arena, sizeof(float) * (size_t)c->n);
    for (int i = 0; i < c->n; i++)
        p[i] = a->p[k];
    return p;
}

/* Consecutive non-string arguments of ncomp floats from index `from`. */
static int count_args(const VmCall *c, int from, int ncomp)
{
    int k = 0;
    while (from + k < c->nargs && !c->args[from + k].s && c->args[from + k].ncomp == ncomp)
        k++;
    return k;
}

/* A warning once per call site, "builtin: message". */
__attribute__((format(printf, 2, 3)))
static void warnf(VmCall *c, const char *fmt, ...)
{
    char msg[400];
    int k = snprintf(msg, sizeof msg, "%s: ", fname(c));
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg + k, sizeof msg - (size_t)k, fmt, ap);
    va_end(ap);
    vm_call_warn_once(c, msg);
}

/* The "name", value pairs from index `from`; a malformed tail warns and is
 * ignored. */
static void parse_opts(VmCall *c, int from, TexOpts *o)
{
    memset(o, 0, sizeof *o);
    o->filter = VM_TEX_FILTER_BOX;
    o->samples = 16;
    for (int a = from; a < c->nargs; a += 2) {
        const char *name = c->args[a].s;
        if (!name) {
            warnf(c, "optional parameters come as \"name\", value pairs (the rest is ignored)");
            return;
        }
        if (a + 1 >= c->nargs) {
            warnf(c, "optional parameter '%s' has no value (ignored)", name);
            return;
        }
        const VmSlab *v = &c->args[a + 1];
        if (!strcmp(name, "filter")) {
            const char *f = v->s ? v->s : "";
            if (!strcmp(f, "box"))
                o->filter = VM_TEX_FILTER_BOX;
            else if (!strcmp(f, "gaussian") || !strcmp(f, "disk") || !strcmp(f, "radial-bspline"))
                o->filter = VM_TEX_FILTER_GAUSSIAN;
            else if (!strcmp(f, "closest") || !strcmp(f, "point"))
                o->filter = VM_TEX_FILTER_CLOSEST;
            else
                warnf(c, "unknown filter '%s' (box is used)", f);
            continue;
        }
        if (v->s || v->ncomp != 1) {
            warnf(c, "optional parameter '%s' takes a float (ignored)", name);
            continue;
        }
        const float *p = lanes_of(c, v, 0);
        if (!strcmp(name, "blur"))
            o->sblur = o->tblur = p;
        else if (!strcmp(name, "sblur"))
            o->sblur = p;
        else if (!strcmp(name, "tblur"))
            o->tblur = p;
        else if (!strcmp(name, "width"))
            o->swidth = o->twidth = p;
        else if (!strcmp(name, "swidth"))
            o->swidth = p;
        else if (!strcmp(name, "twidth"))
            o->twidth = p;
        else if (!strcmp(name, "bias"))
            o->bias = p;
        else if (!strcmp(name, "fill")) {
            float f = first_value(c, v);
            o->fill = isfinite(f) ? f : 0.0f;
        } else if (!strcmp(name, "samples")) {
            float s = first_value(c, v);
            o->samples = s >= 1 ? (s < 256 ? (int)s : 256) : 1;
        } else if (!strcmp(name, "irradiance")) {
            o->lobe = first_value(c, v) != 0.0f ? VM_TEX_LOBE_IRRADIANCE : VM_TEX_LOBE_NONE;
        } else if (!strcmp(name, "glossy")) {
            o->lobe = VM_TEX_LOBE_GLOSSY;
            o->roughness = p;
        } else {
            warnf(c, "unknown optional parameter '%s' (ignored)", name);
        }
    }
}

/* Scale the footprint's s (or first) components by swidth, the others by
 * twidth, lane by lane. */
static void apply_widths(const VmCall *c, const TexOpts *o, float *const dx[3], float *const dy[3],
                         int ncomp)
{
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        float sw = o->swidth && isfinite(o->swidth[i]) ? o->swidth[i] : 1.0f;
        float tw = o->twidth && isfinite(o->twidth[i]) ? o->twidth[i] : 1.0f;
        if (ncomp == 2) {
            dx[0][i] *= sw, dy[0][i] *= sw;
            dx[1][i] *= tw, dy[1][i] *= tw;
        } else {
            for (int k = 0; k < 3; k++)
                dx[k][i] *= sw, dy[k][i] *= tw;
        }
    }
}

/* Hand the batch to the host and clean the results. */
static void run_batch(VmCall *c, VmTexBatch *b, const TexOpts *o)
{
    float *out[3] = {CMP(c->res, 0), NULL, NULL};
    b->nchannels = c->res.ncomp == 3 ? 3 : 1;
    for (int k = 1; k < b->nchannels; k++)
        out[k] = CMP(c->res, k);
    int chan = sl_builtins[c->row].flags & BF_CHANNEL && c->nargs >= 2 && !c->args[1].s &&
               c->args[1].ncomp == 1;
    float ch = chan ? first_value(c, &c->args[1]) : 0.0f;
    b->name = c->args[0].s ? c->args[0].s : "";
    b->channel = ch >= 0 && ch < 4096 ? (int)ch : 0;
    b->n = c->n;
    b->mask = c->bytes;
    for (int i = 0; i < c->n; i++)
        c->bytes[i] = c->mask[i] != 0;
    b->sblur = o->sblur;
    b->tblur = o->tblur;
    b->bias = o->bias;
    b->fill = o->fill;
    b->filter = o->filter;
    b->samples = o->samples;
    b->lobe = b->kind == VM_TEX_ENVIRONMENT ? o->lobe : VM_TEX_LOBE_NONE;
    b->roughness = o->roughness;
    char err[400] = "";
    int rc = -1;
    if (c->svc && c->svc->texture)
        rc = c->svc->texture(c->host, b, out, err, sizeof err);
    else
        snprintf(err, sizeof err, "the renderer offers no texture maps");
    for (int k = 0; k < b->nchannels; k++)
        for (int i = 0; i < c->n; i++)
            if (c->mask[i] && (rc < 0 || !isfinite(out[k][i])))
                out[k][i] = o->fill;
    if (rc < 0) {
        size_t nl = strlen(b->name);
        const char *why = nl && !strncmp(err, b->name, nl) && err[nl] == ':' && err[nl + 1] == ' '
                              ? err + nl + 2 : err;
        char msg[600];
        snprintf(msg, sizeof msg, "%s: cannot read map '%.200s': %.300s (returns the fill value)",
                 fname(c), b->name, why);
        vm_call_warn_once(c, msg);
    }
}

static void fill_result(VmCall *c, float v)
{
    for (int k = 0; k < c->res.ncomp; k++)
        for (int i = 0; i < c->n; i++)
            if (c->mask[i])
                CMP(c->res, k)[i] = v;
}

/* texture f(sf*), c(sf*) */
static void texture_lookup(VmCall *c)
{
    int st = c->stride, nco = count_args(c, 2, 1);
    int ncoord = nco >= 8 ? 8 : nco >= 2 ? 2 : 0;
    TexOpts o;
    if (nco != 0 && nco != 2 && nco != 8) {
        warnf(c, "takes (name), (name, s, t) or (name, s1, t1, ..., s4, t4); returns 0");
        fill_result(c, 0.0f);
        return;
    }
    parse_opts(c, 2 + ncoord, &o);
    float *sc = c->scratch;
    float *dx[3] = {sc + 2 * st, sc + 3 * st, NULL}, *dy[3] = {sc + 4 * st, sc + 5 * st, NULL};
    const float *s, *t;
    if (ncoord == 8) {
        const float *q[8];
        for (int k = 0; k < 8; k++)
            q[k] = lanes_of(c, &c->args[2 + k], 0);
        for (int i = 0; i < c->n; i++) {
            if (!c->mask[i])
                continue;
            for (int a = 0; a < 2; a++) {
                float c1 = q[a][i], c2 = q[2 + a][i], c3 = q[4 + a][i], c4 = q[6 + a][i];
                sc[a * st + i] = 0.25f * (c1 + c2 + c3 + c4);
                dx[a][i] = 0.5f * (c2 - c1 + c4 - c3);
                dy[a][i] = 0.5f * (c3 - c1 + c4 - c2);
            }
        }
        s = sc, t = sc + st;
    } else {
        if (ncoord == 2) {
            s = lanes_of(c, &c->args[2], 0);
            t = lanes_of(c, &c->args[3], 0);
        } else {
            s = c->grid->g[GL_s];
            t = c->grid->g[GL_t];
            if (!s || !t) {
                memset(sc, 0, sizeof(float) * 2 * (size_t)st);
                s = s ? s : sc;
                t = t ? t : sc + st;
            }
        }
        vm_call_grid_diff(c, 0, s, NULL, dx[0]);
        vm_call_grid_diff(c, 0, t, NULL, dx[1]);
        vm_call_grid_diff(c, 1, s, NULL, dy[0]);
        vm_call_grid_diff(c, 1, t, NULL, dy[1]);
    }
    apply_widths(c, &o, dx, dy, 2);
    VmTexBatch b;
    memset(&b, 0, sizeof b);
    b.kind = VM_TEX_TEXTURE;
    b.st[0] = s;
    b.st[1] = t;
    b.dx[0] = dx[0], b.dx[1] = dx[1];
    b.dy[0] = dy[0], b.dy[1] = dy[1];
    run_batch(c, &b, &o);
}

void k_texture_f(VmCall *c) { texture_lookup(c); }
void k_texture_c(VmCall *c) { texture_lookup(c); }

/* current -> world as a 4x4 (row vectors); identity without a host. */
static void to_world(VmCall *c, float m[4][4])
{
    memset(m, 0, 16 * sizeof(float));
    for (int k = 0; k < 4; k++)
        m[k][k] = 1.0f;
    if (c->svc && c->svc->space && c->svc->space(c->host, "current", "world", m) < 0) {
        memset(m, 0, 16 * sizeof(float));
        for (int k = 0; k < 4; k++)
            m[k][k] = 1.0f;
        warnf(c, "the renderer knows no \"world\" space; current space is used");
    }
}

/* Directions (environment, as given) or points (shadow, turned into world
 * space) and their footprint into nine scratch slabs: dir 0-2, dx 3-5,
 * dy 6-8. Returns the number of coordinate arguments (1 or 4), or 0 when
 * malformed. */
static int world_coords(VmCall *c, int first, int points, float *const dir[3], float *const dx[3],
                        float *const dy[3])
{
    int nco = count_args(c, first, 3);
    if (nco != 1 && nco < 4)
        return 0;
    nco = nco >= 4 ? 4 : 1;
    float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    if (points)
        to_world(c, m);
    if (nco == 1) {
        for (int k = 0; k < 3; k++) {
            const float *x = lanes_of(c, &c->args[first], k);
            vm_call_grid_diff(c, 0, x, NULL, dx[k]);
            vm_call_grid_diff(c, 1, x, NULL, dy[k]);
            for (int i = 0; i < c->n; i++)
                if (c->mask[i])
                    dir[k][i] = x[i];
        }
    } else {
        const float *q[4][3];
        for (int a = 0; a < 4; a++)
            for (int k = 0; k < 3; k++)
                q[a][k] = lanes_of(c, &c->args[first + a], k);
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < c->n; i++) {
                if (!c->mask[i])
                    continue;
                float c1 = q[0][k][i], c2 = q[1][k][i], c3 = q[2][k][i], c4 = q[3][k][i];
                dir[k][i] = 0.25f * (c1 + c2 + c3 + c4);
                dx[k][i] = 0.5f * (c2 - c1 + c4 - c3);
                dy[k][i] = 0.5f * (c3 - c1 + c4 - c2);
            }
    }
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        float *const *sl[3] = {dir, dx, dy};
        for (int w = 0; w < 3; w++) {
            float v[3] = {sl[w][0][i], sl[w][1][i], sl[w][2][i]}, r[3];
            for (int k = 0; k < 3; k++) {
                r[k] = v[0] * m[0][k] + v[1] * m[1][k] + v[2] * m[2][k];
                if (w == 0 && points)
                    r[k] += m[3][k];
                sl[w][k][i] = isfinite(r[k]) ? r[k] : 0.0f;
            }
        }
    }
    return nco;
}

void vm_environment_map(VmCall *c, int first)
{
    int st = c->stride;
    float *sc = c->scratch;
    float *dir[3] = {sc, sc + st, sc + 2 * st};
    float *dx[3] = {sc + 3 * st, sc + 4 * st, sc + 5 * st};
    float *dy[3] = {sc + 6 * st, sc + 7 * st, sc + 8 * st};
    int nco = world_coords(c, first, 0, dir, dx, dy);
    TexOpts o;
    if (!nco) {
        warnf(c, "takes (name, R) or (name, R1, R2, R3, R4); returns 0");
        fill_result(c, 0.0f);
        return;
    }
    parse_opts(c, first + nco, &o);
    /* unit directions, the footprint relative to them */
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        float l = sqrtf(dir[0][i] * dir[0][i] + dir[1][i] * dir[1][i] + dir[2][i] * dir[2][i]);
        float inv = l > 0 && isfinite(l) ? 1.0f / l : 0.0f;
        for (int k = 0; k < 3; k++)
            dir[k][i] *= inv, dx[k][i] *= inv, dy[k][i] *= inv;
    }
    apply_widths(c, &o, dx, dy, 3);
    VmTexBatch b;
    memset(&b, 0, sizeof b);
    b.kind = VM_TEX_ENVIRONMENT;
    for (int k = 0; k < 3; k++)
        b.dir[k] = dir[k], b.dx[k] = dx[k], b.dy[k] = dy[k];
    run_batch(c, &b, &o);
}

/* shadow f(sf*), c(sf*) */
static void shadow_lookup(VmCall *c)
{
    if (sl_builtin_ray_map(c->row, c->args[0].s)) {
        vm_shadow_traced(c, 2);
        return;
    }
    int st = c->stride;
    float *sc = c->scratch;
    float *P[3] = {sc, sc + st, sc + 2 * st};
    float *dx[3] = {sc + 3 * st, sc + 4 * st, sc + 5 * st};
    float *dy[3] = {sc + 6 * st, sc + 7 * st, sc + 8 * st};
    int nco = world_coords(c, 2, 1, P, dx, dy);
    TexOpts o;
    if (!nco) {
        warnf(c, "takes (name, P) or (name, P1, P2, P3, P4); returns 0");
        fill_result(c, 0.0f);
        return;
    }
    parse_opts(c, 2 + nco, &o);
    apply_widths(c, &o, dx, dy, 3);
    VmTexBatch b;
    memset(&b, 0, sizeof b);
    b.kind = VM_TEX_SHADOW;
    for (int k = 0; k < 3; k++)
        b.dir[k] = P[k], b.dx[k] = dx[k], b.dy[k] = dy[k];
    run_batch(c, &b, &o);
}

void k_shadow_f(VmCall *c) { shadow_lookup(c); }
void k_shadow_c(VmCall *c) { shadow_lookup(c); }

/* textureinfo(name, dataname, out): 1 and out set when the host knows the
 * fact for that output type, else 0 and out untouched. A float output
 * takes "channels"; a matrix output "viewingmatrix" or "projectionmatrix";
 * a string output "type"; a float[2] (two outputs) "resolution". */
void k_textureinfo(VmCall *c)
{
    const char *name = c->args[0].s ? c->args[0].s : "", *data = c->args[1].s ? c->args[1].s : "";
    VmSlab *out = &c->args[2];
    float vals[16];
    int want = out->ncomp, got = -1;
    if (c->nargs == 4) {
        /* "resolution" into a float[2]: one output per element */
        int ok = c->svc && c->svc->textureinfo && !strcmp(data, "resolution") &&
                 c->svc->textureinfo(c->host, name, data, vals, 16) == 2;
        for (int i = 0; i < c->n; i++) {
            if (!c->mask[i])
                continue;
            for (int k = 0; ok && k < 2; k++)
                c->args[2 + k].p[c->args[2 + k].varying ? i : 0] = vals[k];
            c->res.p[c->res.varying ? i : 0] = ok ? 1.0f : 0.0f;
        }
        return;
    }
    if (want == 0) {
        /* "type" as RISpec names it: "texture", "environment" or "shadow" */
        static const char *const types[] = {"texture", "environment", "shadow"};
        int t = c->svc && c->svc->textureinfo && !strcmp(data, "type")
                    ? c->svc->textureinfo(c->host, name, data, vals, 16) : -1;
        int ok = t == 1 && vals[0] >= 0 && vals[0] <= 2;
        if (ok)
            out->s = types[(int)vals[0]];
        for (int i = 0; i < c->n; i++)
            if (c->mask[i])
                c->res.p[c->res.varying ? i : 0] = ok ? 1.0f : 0.0f;
        return;
    }
    if (c->svc && c->svc->textureinfo && (want == 1 || want == 16)) {
        got = c->svc->textureinfo(c->host, name, data, vals, 16);
        if (want == 1 && (!strcmp(data, "resolution") || !strcmp(data, "type")))
            got = -1;   /* a float[2] and a string: not a float */
    }
    int ok = got == want;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        c->res.p[i] = ok ? 1.0f : 0.0f;
        if (ok)
            for (int k = 0; k < want; k++)
                CMP(*out, k)[out->varying ? i : 0] = isfinite(vals[k]) ? vals[k] : 0.0f;
    }
}
