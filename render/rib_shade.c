/* rib_shade.c: the RIB requests that bind shaders and lights: the table
 * of requests that name a shader, a shader found along the search path
 * and loaded once per name, an instance's parameters typed by the
 * shader's declarations (for the C API too, rib_shader_token) and carried
 * into current space, then Surface, Displacement and Atmosphere, Interior
 * and Exterior, Imager, LightSource and AreaLightSource, Illuminate; also
 * MakeTexture and its kin, and CoordinateSystem (a named space for
 * shaders). rib.c's table dispatches to the handlers. */
#include <assert.h>
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "rib_private.h"
#include "oiio_bridge.h"
#include "texture.h"

/* ---- requests: shaders ----------------------------------------------- */

const char *rib_shader_path(Rib *r)
{
    return r->scene->opt.shader_path ? r->scene->opt.shader_path : r->default_path;
}

int rib_file_exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    fclose(f);
    return 1;
}

/* The file of folder `dir` (dn bytes) named `file` but for the case of its
 * letters, malloc'd; NULL when there is none. */
static char *rib_find_folded(const char *dir, size_t dn, const char *file)
{
    char *d = sl_malloc(dn + 1);
    memcpy(d, dir, dn);
    d[dn] = 0;
    DIR *dp = opendir(d);
    char *full = NULL;
    for (struct dirent *de; dp && !full && (de = readdir(dp));)
        if (strcasecmp(de->d_name, file) == 0 && strcmp(de->d_name, file) != 0) {
            size_t n = dn + strlen(de->d_name) + 2;
            full = sl_malloc(n);
            snprintf(full, n, "%s/%s", d, de->d_name);
            if (!rib_file_exists(full)) {
                sl_free(full);
                full = NULL;
            }
        }
    if (dp)
        closedir(dp);
    sl_free(d);
    return full;
}

/* The .slo for `name` along the search path, in a malloc'd string; NULL
 * when none exists. `skip` files that exist are passed over first. When no
 * folder holds the file, one whose name differs only in case will do (the
 * scene was written on a file system that ignores case). */
static char *rib_find_shader(Rib *r, const char *name, int skip)
{
    size_t nl = strlen(name);
    int has_ext = nl > 4 && strcmp(name + nl - 4, ".slo") == 0;
    if (name[0] == '/')
        return rib_file_exists(name) && !skip ? sl_strdup(name) : NULL;
    const char *path = rib_shader_path(r);
    char *file = sl_malloc(nl + 5);
    snprintf(file, nl + 5, "%s%s", name, has_ext ? "" : ".slo");
    char *found = NULL;
    for (int folded = 0; folded < 2 && !found; folded++)
        for (const char *p = path;;) {
            const char *end = strchr(p, ':');
            size_t dn = end ? (size_t)(end - p) : strlen(p);
            if (dn && !folded) {
                size_t n = dn + nl + 6;
                char *full = sl_malloc(n);
                snprintf(full, n, "%.*s/%s", (int)dn, p, file);
                if (rib_file_exists(full) && skip-- == 0) {
                    found = full;
                    break;
                }
                sl_free(full);
            } else if (dn) {
                char *full = rib_find_folded(p, dn, file);
                if (full && skip-- == 0) {
                    found = full;
                    break;
                }
                sl_free(full);
            }
            if (!end)
                break;
            p = end + 1;
        }
    sl_free(file);
    return found;
}

/* Whether the shading-language source at `path` declares a shader named
 * `name` (a shader type's keyword, then the name, then '('), comments
 * skipped: a file named plastic.sl may define RCPlastic, and then a
 * "plastic" the scene asks for is another shader. Unreadable files count
 * as declaring it (the file's name is all that is known). */
static int source_declares(const char *path, const char *name)
{
    static const char *const kinds[] = {"surface", "displacement", "light", "volume", "imager",
                                        "transformation"};
    FILE *f = fopen(path, "rb");
    if (!f)
        return 1;
    char word[128], prev[128] = "";
    int c, n = 0, found = 0, want_paren = 0;
    size_t nl = strlen(name);
    while (!found && (c = fgetc(f)) != EOF) {
        if (c == '/') {
            int d = fgetc(f);
            if (d == '*') {
                for (int e = 0; (c = fgetc(f)) != EOF && !(e == '*' && c == '/'); e = c) {}
                continue;
            }
            if (d == '/') {
                while ((c = fgetc(f)) != EOF && c != '\n') {}
                continue;
            }
            if (d != EOF)
                ungetc(d, f);
        }
        int alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
                    (n && c >= '0' && c <= '9');
        if (alnum) {
            if (n < (int)sizeof word - 1)
                word[n++] = (char)c;
            continue;
        }
        if (n) {
            word[n] = 0;
            want_paren = 0;
            for (size_t k = 0; k < sizeof kinds / sizeof *kinds; k++)
                want_paren |= !strcmp(prev, kinds[k]) && strlen(word) == nl &&
                              !strcmp(word, name);
            memcpy(prev, word, (size_t)n + 1);
            n = 0;
        }
        if (c == '(' && want_paren)
            found = 1;
        else if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
            want_paren = 0;
    }
    fclose(f);
    return found;
}

/* A `name.sl` in the current folder or beside the RIB file that does not
 * sit beside `found` (the .slo the path gave, NULL: none) and declares the
 * shader `name`; malloc'd, NULL when there is none. A shader written for
 * the scene but not compiled would otherwise lose silently to a standard
 * shader of its name. */
static char *rib_uncompiled_source(Rib *r, const char *name, const char *found)
{
    if (strchr(name, '/') || strstr(name, ".slo"))
        return NULL;
    const char *slash = strrchr(r->file, '/');
    int dn[2] = {0, slash ? (int)(slash - r->file) : -1};
    const char *dirs[2] = {"", r->file};
    for (int k = 0; k < 2; k++) {
        if (dn[k] < 0)
            continue;
        size_t n = (size_t)dn[k] + strlen(name) + 8;
        char *src = sl_malloc(n);
        snprintf(src, n, "%.*s%s%s.sl", dn[k], dirs[k], dn[k] ? "/" : "", name);
        if (rib_file_exists(src) && source_declares(src, name)) {
            const char *fs = found ? strrchr(found, '/') : NULL;
            int same_dir = fs && (size_t)(fs - found) == (size_t)dn[k] &&
                           strncmp(found, dirs[k], (size_t)dn[k]) == 0;
            int here = found && !fs && dn[k] == 0;
            if (!same_dir && !here && !(found && dn[k] == 0 && strncmp(found, "./", 2) == 0))
                return src;
        }
        sl_free(src);
    }
    return NULL;
}

/* Whether shader sh was compiled from the source file src: a file of its
 * line table names the same file (a .slo compiled elsewhere from the .sl
 * beside the scene is that shader). */
static int compiled_from(const VmShader *sh, const char *src)
{
    char *want = sh ? realpath(src, NULL) : NULL;
    int same = 0;
    const SloShader *slo = sh ? vm_shader_slo(sh) : NULL;
    uint32_t last = UINT32_MAX;     /* the entries of one file come in runs */
    for (uint32_t i = 0; want && !same && i < slo->nlines; i++) {
        if (slo->lines[i].file == last)
            continue;
        last = slo->lines[i].file;
        char *have = realpath(slo->strings[last], NULL);
        same = have && strcmp(have, want) == 0;
        free(have);
    }
    free(want);
    return same;
}

/* Whether the file at `path` is named `name`.slo, letter case included. */
static int slo_named(const char *path, const char *name)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    size_t n = strlen(name);
    return strncmp(b, name, n) == 0 && strcmp(b + n, ".slo") == 0;
}

/* The requests that name a shader (their first value): the type of shader
 * each binds and what it does when the shader is unavailable. The RIB
 * reader's handlers and the C API (which types a parameter list before it
 * plays the request) both read it. */
static const struct { const char *request; SlShaderType type; const char *without; }
    rib_shader_requests[] = {
    {"Surface", SL_SURFACE, "using the default surface"},
    {"Displacement", SL_DISPLACEMENT, "no displacement"},
    {"Atmosphere", SL_VOLUME, "no atmosphere"},
    {"Interior", SL_VOLUME, "no interior volume"},
    {"Exterior", SL_VOLUME, "no exterior volume"},
    {"Imager", SL_IMAGER, "no imager"},
    {"LightSource", SL_LIGHT, "the light is ignored"},
    {"AreaLightSource", SL_LIGHT, "the light is ignored"},
};

static int rib_shader_request(const char *request)
{
    for (size_t i = 0; i < sizeof rib_shader_requests / sizeof rib_shader_requests[0]; i++)
        if (strcmp(rib_shader_requests[i].request, request) == 0)
            return (int)i;
    return -1;
}

/* The shader of a name, loaded once per name whatever its type; NULL with a
 * warning (`what` says what the request does instead) when it is missing
 * or unloadable. `quiet`: a shader not found is not reported and not
 * remembered as missing (the request that uses it reports it). */
static VmShader *rib_cached_shader(Rib *r, const char *name, const char *what, int quiet)
{
    RibShaderEntry *e = NULL;
    for (int i = 0; i < r->shader_cache.len && !e; i++)
        if (strcmp(r->shader_cache.data[i].name, name) == 0)
            e = &r->shader_cache.data[i];
    if (e && !e->shader && !quiet)
        rib_warning(r, r->req_line, "shader '%s' is unavailable (%s)", name, what);
    if (e)
        return e->shader;
    RibShaderEntry ne = {NULL, NULL};
    /* another renderer's .slo of the name (its own magic) is passed over */
    char *path = NULL;
    for (int skip = 0; (path = rib_find_shader(r, name, skip)); skip++) {
        char err[512];
        ne.shader = vm_shader_load(path, err, sizeof err);
        if (ne.shader || !strstr(err, "bad magic"))
            break;
        rib_warning(r, r->req_line, "'%s' is not a shader compiled by slc (another renderer's "
                    ".slo?): passed over", path);
        sl_free(path);
    }
    if (!path && quiet)
        return NULL;
    ne.name = rib_scene_str(r, name);
    char *src = rib_uncompiled_source(r, name, path);
    if (!path && src) {
        rib_warning(r, r->req_line, "shader '%s' is not compiled: '%s' has no '%s.slo' on "
                    "the path '%s' (run slc on it; %s)", name, src, name, rib_shader_path(r),
                    what);
    } else if (!path) {
        rib_warning(r, r->req_line, "shader '%s' not found on the path '%s' (%s)", name,
                    rib_shader_path(r), what);
    } else if (!slo_named(path, name) && !strchr(name, '/') && !strstr(name, ".slo")) {
        rib_warning(r, r->req_line, "shader '%s' is '%s', whose name differs in case (read "
                    "as on a file system that ignores case)", name, path);
    } else if (src && !compiled_from(ne.shader, src)) {
        rib_warning(r, r->req_line, "shader '%s' is '%s', but '%s' beside the scene is not "
                    "compiled (run slc on it to use it)", name, path, src);
    }
    sl_free(src);
    if (path) {
        char err[512];
        if (!ne.shader && !(ne.shader = vm_shader_load(path, err, sizeof err)))
            rib_warning(r, r->req_line, "cannot load shader '%s': %s (%s)", name, err, what);
        else
            SL_PUSH(r->scene->shaders, ne.shader);
        sl_free(path);
    }
    SL_PUSH(r->shader_cache, ne);
    return ne.shader;
}

/* The shader the current request names, of the type the request binds;
 * NULL with a warning when it is unavailable or of another type. */
static VmShader *rib_load_shader(Rib *r, const char *name)
{
    int k = rib_shader_request(r->req_name);
    assert(k >= 0);
    const char *what = rib_shader_requests[k].without;
    SlShaderType want = rib_shader_requests[k].type;
    VmShader *sh = rib_cached_shader(r, name, what, 0);
    if (!sh)
        return NULL;
    SlShaderType have = vm_shader_slo(sh)->type;
    if (have != want) {
        const char *hn = sl_shadertype_name(have), *wn = sl_shadertype_name(want);
        rib_warning(r, r->req_line, "'%s' is %s %s shader, not %s %s (%s)", name,
                    strchr("aeiou", hn[0]) ? "an" : "a", hn, strchr("aeiou", wn[0]) ? "an" : "a",
                    wn, what);
        return NULL;
    }
    return sh;
}

/* The type of a parameter as the shader declares it, for RIB parameters
 * given without a type. */
static int rib_shader_param_type(const VmShader *sh, const char *name, RibDeclType *t)
{
    const SloShader *slo = vm_shader_slo(sh);
    for (uint32_t i = 0; i < slo->nparams; i++) {
        const SloParam *p = &slo->params[i];
        if (p->name < slo->nstrings && strcmp(slo->strings[p->name], name) == 0) {
            switch (p->type) {
            case SLT_FLOAT: t->type = RT_FLOAT; break;
            case SLT_POINT: t->type = RT_POINT; break;
            case SLT_VECTOR: t->type = RT_VECTOR; break;
            case SLT_NORMAL: t->type = RT_NORMAL; break;
            case SLT_COLOR: t->type = RT_COLOR; break;
            case SLT_STRING: t->type = RT_STRING; break;
            case SLT_MATRIX: t->type = RT_MATRIX; break;
            default: return -1;
            }
            t->arraylen = p->arraylen ? (int)p->arraylen : 1;
            return 0;
        }
    }
    return -1;
}

static SlType rib_sl_type(RibType t)
{
    switch (t) {
    case RT_FLOAT: case RT_INT: return SLT_FLOAT;
    case RT_COLOR: return SLT_COLOR;
    case RT_POINT: return SLT_POINT;
    case RT_VECTOR: return SLT_VECTOR;
    case RT_NORMAL: return SLT_NORMAL;
    case RT_MATRIX: return SLT_MATRIX;
    case RT_STRING: return SLT_STRING;
    default: return SLT_COUNT;
    }
}

/* Point, vector and normal parameters are written in the shader's space
 * (the transform current at the request) and reach the shader in current
 * space, as in PRMan. One number stands for all three components. */
static float *rib_to_current(Rib *r, SlType ty, const float *v, int n, int *nout)
{
    int elems = n == 1 ? 1 : n / 3;
    float *out = sl_malloc((size_t)elems * 3 * sizeof *out);
    Mat4 inv;
    int have_inv = ty == SLT_NORMAL && mat4_invert(r->xform, &inv) == 0;
    for (int e = 0; e < elems; e++) {
        float in[3];
        for (int k = 0; k < 3; k++)
            in[k] = n == 1 ? v[0] : v[3 * e + k];
        if (ty == SLT_POINT)
            mat4_point(&r->xform, in, out + 3 * e);
        else if (ty == SLT_VECTOR)
            mat4_vector(&r->xform, in, out + 3 * e);
        else if (have_inv)
            mat4_normal(&inv, in, out + 3 * e);
        else
            memcpy(out + 3 * e, in, sizeof in);
    }
    *nout = elems * 3;
    return out;
}

/* Parameters of PRMan's built-in shaders whose names RSL cannot spell: a
 * request naming one for the standard shader of that name reaches the
 * standard shader's parameter instead. */
static const struct { const char *shader, *param, *as; } rib_param_aliases[] = {
    {"background", "color", "bgcolor"},   /* PRMan's imager; "color" is a type word */
};

static const char *rib_param_alias(const VmShader *sh, const char *shader, const char *param)
{
    RibDeclType t;
    if (rib_shader_param_type(sh, param, &t) == 0)
        return param;
    for (size_t i = 0; i < sizeof rib_param_aliases / sizeof rib_param_aliases[0]; i++)
        if (!strcmp(rib_param_aliases[i].shader, shader) && !strcmp(rib_param_aliases[i].param, param) &&
            rib_shader_param_type(sh, rib_param_aliases[i].as, &t) == 0)
            return rib_param_aliases[i].as;
    return param;
}

int rib_shader_token(Rib *r, const char *request, const char *shader, const char *token,
                     RibDeclType *t)
{
    int k = rib_shader_request(request);
    if (k < 0)
        return RIB_NOT_A_SHADER_REQUEST;
    const VmShader *sh = rib_cached_shader(r, shader, rib_shader_requests[k].without, 1);
    t->cls = RC_NONE;
    if (!sh)
        return RIB_SHADER_NOT_FOUND;
    return rib_shader_param_type(sh, rib_param_alias(sh, shader, token), t) == 0
               ? RIB_SHADER_DECLARES : RIB_SHADER_LACKS;
}

/* An instance of sh with the request's parameters from position pos on;
 * NULL when the parameter list is malformed. */
static VmInstance *rib_instance(Rib *r, const RibArgs *a, int pos, VmShader *sh, const char *name)
{
    RibParams ps = {0};
    if (rib_take_params_ex(r, a, pos, &ps, 1) < 0) {
        SL_BUF_FREE(ps);
        return NULL;
    }
    VmInstance *inst = vm_instance_new(sh);
    SL_PUSH(r->scene->instances, inst);
    for (int i = 0; i < ps.len; i++) {
        RibParam *p = &ps.data[i];
        int own = 0;
        p->name = rib_param_alias(sh, name, p->name);
        /* A declaration written in the request wins; otherwise the shader's
         * own declaration of the name beats Declare and the standard names. */
        RibDeclType st;
        if (p->bare && rib_shader_param_type(sh, p->name, &st) == 0) {
            p->t = st;
            own = 1;
        }
        if (p->t.type == RT_UNKNOWN) {
            rib_warning(r, p->line, "shader '%s' has no parameter '%s' (ignored)", name, p->name);
            continue;
        }
        SlType ty = rib_sl_type(p->t.type);
        if (ty == SLT_COUNT) {
            rib_error(r, p->line, "parameter '%s' of type '%s' cannot be given to a shader",
                      p->name, rib_type_name(p->t.type));
            continue;
        }
        if ((ty == SLT_STRING) != (p->val->is_str != 0)) {
            rib_error(r, p->line, "parameter '%s' is a %s but its value is %s", p->name,
                      rib_type_name(p->t.type), p->val->is_str ? "a string" : "a number");
            continue;
        }
        int want = rib_type_floats(p->t.type) * p->t.arraylen;
        if (ty == SLT_STRING) {   /* a string or a string array: one string per element */
            char err[256];
            if (vm_instance_set_strings(inst, p->name, (const char *const *)p->val->s, p->val->n, err,
                                        sizeof err) < 0) {
                if (rib_shader_param_type(sh, p->name, &st) < 0)
                    rib_warning(r, p->line, "shader '%s': %s (ignored)", name, err);
                else
                    rib_error(r, p->line, "shader '%s': %s", name, err);
            }
            continue;
        }
        if (!(p->val->n == want || (own && ty != SLT_FLOAT && p->val->n == 1))) {
            rib_error(r, p->line, "parameter '%s' expects %d value%s, found %d", p->name,
                      want, want == 1 ? "" : "s", p->val->n);
            continue;
        }
        char err[256];
        const float *vals = ty == SLT_STRING ? NULL : p->val->f;
        int nvals = ty == SLT_STRING ? 0 : p->val->n;
        float *moved = NULL;
        if (ty == SLT_POINT || ty == SLT_VECTOR || ty == SLT_NORMAL) {
            moved = rib_to_current(r, ty, vals, nvals, &nvals);
            vals = moved;
        } else if (ty != SLT_STRING && ty != SLT_FLOAT && nvals == 1) {
            ty = SLT_FLOAT;
        }
        if (vm_instance_set(inst, p->name, ty, vals, nvals, ty == SLT_STRING ? p->val->s[0] : NULL,
                            err, sizeof err) < 0)
            rib_warning(r, p->line, "shader '%s': %s (ignored)", name, err);
        sl_free(moved);
    }
    SL_BUF_FREE(ps);
    return inst;
}

/* Surface "name" params: the shader loaded once per name, an instance per call */
void req_surface(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the shader name");
    if (!name)
        return;
    VmShader *sh = rib_load_shader(r, name);
    VmInstance *inst = sh ? rib_instance(r, a, pos, sh, name) : NULL;
    if (sh && !inst)
        return;
    Attributes *at = rib_attr_mut(r);
    at->surface = inst;
    at->shader_to_camera = r->xform;
}

/* Displacement "name" params and Atmosphere "name" params: a displacement
 * shader run on every grid before it is hidden and shaded, a volume shader
 * run on every grid after its surface (rendrib has no volumes: Atmosphere
 * shades the surfaces' colours, as fog and depthcue expect). */
void req_displacement(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0, atmos = variant == RIB_ATMOSPHERE;
    const char *name = rib_take_str(r, a, &pos, "the shader name");
    if (!name)
        return;
    VmShader *sh = rib_load_shader(r, name);
    VmInstance *inst = sh ? rib_instance(r, a, pos, sh, name) : NULL;
    if (sh && !inst)
        return;
    Attributes *at = rib_attr_mut(r);
    if (atmos) {
        at->atmosphere = inst;
        at->atmosphere_to_camera = r->xform;
    } else {
        at->displacement = inst;
        at->displacement_to_camera = r->xform;
    }
    if (sh)
        r->scene->needs_services |= vm_shader_slo(sh)->needs_services;
}

/* Interior "name" params and Exterior "name" params: volume shaders for
 * the space inside and outside the surfaces, which rendrib does not run
 * (its rays carry no volumes): the shader is loaded and its parameters
 * checked as any shader's, then left unused, with one warning saying so. */
void req_interior(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the shader name");
    VmShader *sh = name ? rib_load_shader(r, name) : NULL;
    if (!sh || !rib_instance(r, a, pos, sh, name) || r->volume_warned)
        return;
    rib_warning(r, r->req_line, "'%s': rendrib runs no interior or exterior volume shaders "
                "('%s' and the later ones are ignored)", r->req_name, name);
    r->volume_warned = 1;
}

/* Imager "name" params: an imager shader run over the finished pixels of
 * the frame (an option: the one in effect at WorldEnd is used). */
void req_imager(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the shader name");
    if (!name)
        return;
    if (!strcmp(name, "null") || !*name) {     /* RISpec's way to remove one */
        r->scene->opt.imager = NULL;
        return;
    }
    VmShader *sh = rib_load_shader(r, name);
    VmInstance *inst = sh ? rib_instance(r, a, pos, sh, name) : NULL;
    if (inst)
        r->scene->opt.imager = inst;
}

/* The light list of the current attributes with light li turned on or off.
 * Lists are shared: attribute blocks that saved one keep it, since a list
 * only ever grows past its own length. Turning on a light appends in place
 * when the list is the whole of the last buffer made, so a run of
 * LightSource requests costs time and memory in proportion to the lights,
 * not their square; `fresh` says li is a new light, not on yet. */
static void rib_switch_light(Rib *r, int li, int on, int fresh)
{
    const Attributes *cur = r->attr;
    int have = 0;
    for (int i = 0; !fresh && i < cur->nlights; i++)
        have |= cur->lights[i] == li;
    if (have == on)
        return;
    int n = cur->nlights;
    if (on && cur->lights == r->light_buf && n == r->light_used && n < r->light_cap) {
        r->light_buf[r->light_used++] = li;
    } else {
        int cap = on ? 2 * n + 8 : n;
        int *l = sl_arena_alloc(&r->scene->arena, (size_t)(cap > 0 ? cap : 1) * sizeof *l);
        n = 0;
        for (int i = 0; i < cur->nlights; i++)
            if (cur->lights[i] != li)
                l[n++] = cur->lights[i];
        if (on)
            l[n++] = li;
        r->light_buf = l;
        r->light_used = n;
        r->light_cap = cap;
    }
    Attributes *at = rib_attr_mut(r);
    at->lights = r->light_buf;
    at->nlights = r->light_used;
}

/* A handle (of a light or an object): a number or a string, as RISpec 3.2
 * allows, as written. */
const char *rib_handle(Rib *r, const RibArgs *a, int *pos, const char *what)
{
    if (*pos >= a->len) {
        rib_error(r, r->req_line, "'%s' expects %s", r->req_name, what);
        return NULL;
    }
    const RibVal *v = &a->data[*pos];
    if (v->n != 1 || v->bracketed) {
        rib_error(r, v->line, "'%s': %s must be one number or one string", r->req_name, what);
        return NULL;
    }
    (*pos)++;
    if (v->is_str)
        return rib_scene_str(r, v->s[0]);
    char buf[32];
    snprintf(buf, sizeof buf, "%g", (double)v->f[0]);
    return rib_scene_str(r, buf);
}

/* BMRT's Attribute "light" "shadows" "on": the light traces its shadows,
 * which the standard lights do when their "shadowname" is "raytrace" (a
 * shadowname the request gives wins). A light shader without one (BMRT's
 * own lights trace none) has its light shadowed by the renderer, as BMRT
 * does: returns 1 for that (VmLightDef.shadows). */
static int rib_light_shadows(Rib *r, const RibArgs *a, int pos, VmShader *sh, VmInstance *inst,
                             const char *name)
{
    for (int i = pos; i < a->len; i += 2)
        if (a->data[i].is_str && a->data[i].n == 1 && strstr(a->data[i].s[0], "shadowname"))
            return 0;
    RibDeclType t;
    if (rib_shader_param_type(sh, "shadowname", &t) < 0 || t.type != RT_STRING)
        return 1;
    static const char *const raytrace[] = {"raytrace"};
    char err[256];
    if (vm_instance_set_strings(inst, "shadowname", raytrace, 1, err, sizeof err) < 0)
        rib_warning(r, r->req_line, "shader '%s': %s (no shadows)", name, err);
    return 0;
}

/* LightSource "name" handle params; AreaLightSource too, whose surface is
 * the primitives that follow it in the same attribute block: the light
 * shader runs at Attribute "light" "nsamples" points spread over them. */
void req_lightsource(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the shader name");
    if (!name)
        return;
    const char *handle = rib_handle(r, a, &pos, "a light handle");
    if (!handle)
        return;
    VmShader *sh = rib_load_shader(r, name);
    VmInstance *inst = sh ? rib_instance(r, a, pos, sh, name) : NULL;
    if (!inst)
        return;
    Light l;
    memset(&l, 0, sizeof l);
    l.inst = inst;
    l.handle = handle;
    l.to_camera = r->xform;
    if (mat4_invert(r->xform, &l.from_camera) < 0) {
        rib_error(r, r->req_line, "'%s': the current transform is singular", r->req_name);
        return;
    }
    if (variant == RIB_AREALIGHT) {
        l.area = 1;
        l.nsamples = r->attr->area_samples;
        rib_attr_mut(r)->area_light = r->scene->lights.len;
    }
    if (r->attr->light_shadows)
        l.shadows = rib_light_shadows(r, a, pos, sh, inst, name);
    SL_PUSH(r->scene->lights, l);
    r->scene->needs_light_services |= vm_shader_slo(sh)->needs_services;
    if (l.shadows)
        r->scene->needs_light_services |= SL_NEED_TRACE;
    rib_switch_light(r, r->scene->lights.len - 1, 1, 1);
}

/* The convolved tables an environment request stores beside its map
 * (texture.h): parameters "irradiance" (default 1), "glossy" and "blur"
 * (default 0), each 1 to store those tables or 0 not to. -1 after an
 * error. */
static int stored_tables(Rib *r, const RibParams *ps, unsigned *store)
{
    static const struct {
        const char *name;
        unsigned bit;
    } opts[] = {
        {"irradiance", TEX_STORE_IRRADIANCE},
        {"glossy", TEX_STORE_GLOSSY},
        {"blur", TEX_STORE_BLUR},
    };
    for (int i = 0; i < ps->len; i++)
        for (size_t k = 0; k < sizeof opts / sizeof opts[0]; k++) {
            float v;
            if (strcmp(ps->data[i].name, opts[k].name))
                continue;
            if (rib_param_floats(r, &ps->data[i], &v, 1) < 0)
                return -1;
            *store = v != 0 ? *store | opts[k].bit : *store & ~opts[k].bit;
        }
    return 0;
}

/* The tables of the map `out` just made, stored beside it; when they
 * cannot be, a warning (the map is fine: it is convolved at its first
 * lookup). */
static void store_tables(Rib *r, TexSystem *ts, const char *out, unsigned store)
{
    char err[512];
    if (tex_make_stored(ts, out, store, err, sizeof err) != 0)
        rib_warning(r, r->req_line, "'%s': %s: the map is convolved at its first lookup instead",
                    r->req_name, err);
}

/* MakeTexture "picture" "texture" swrap twrap filter swidth twidth,
 * MakeLatLongEnvironment "picture" "texture" filter swidth twidth,
 * MakeShadow "picture" "texture": a MIP-mapped texture file made through
 * OIIO (the bridge is loaded for it); the filter widths are OIIO's to
 * choose. Paths are relative to the current folder. An environment
 * also stores its convolved tables (stored_tables). */
void req_maketexture(Rib *r, const RibArgs *a, int variant)
{
    if (r->scene->opt.sandbox) {
        rib_error(r, r->req_line, "'%s': no files are written here", r->req_name);
        return;
    }
    int pos = 0, latlong = variant == OIIO_MAKE_LATLONG, shadow = variant == OIIO_MAKE_SHADOW;
    const char *in = rib_take_str(r, a, &pos, "the picture name");
    const char *out = in ? rib_take_str(r, a, &pos, "the texture name") : NULL;
    const char *swrap = NULL, *twrap = NULL, *filter = NULL;
    if (!out)
        return;
    if (!latlong && !shadow) {
        swrap = rib_take_str(r, a, &pos, "the s wrap mode");
        twrap = swrap ? rib_take_str(r, a, &pos, "the t wrap mode") : NULL;
        if (!twrap)
            return;
    }
    if (!shadow) {
        float w[2];
        filter = rib_take_str(r, a, &pos, "the filter name");
        if (!filter || rib_take_nums(r, a, &pos, w, 2) < 0)
            return;
    }
    RibParams ps = {0};
    unsigned store = TEX_STORE_IRRADIANCE;
    if (rib_take_params_ex(r, a, pos, &ps, 1) < 0 ||
        (latlong && stored_tables(r, &ps, &store) < 0)) {
        SL_BUF_FREE(ps);
        return;
    }
    SL_BUF_FREE(ps);
    TexSystem *ts = tex_system_new(NULL);
    char err[512];
    if (!ts || tex_make_texture(ts, variant, in, out, filter, swrap, twrap, err, sizeof err) != 0)
        rib_error(r, r->req_line, "'%s': %s", r->req_name, ts ? err : "no texture system");
    else if (latlong)
        store_tables(r, ts, out, store);
    tex_system_free(ts);
}

/* MakeCubeFaceEnvironment px nx py ny pz nz "texture" fov filter swidth
 * twidth: the six faces become one lat-long environment (OIIO reads no
 * cube maps; texture.c resamples them), looked up as MakeLatLongEnvironment's,
 * with its stored tables. */
void req_makecubefaceenvironment(Rib *r, const RibArgs *a, int variant)
{
    if (r->scene->opt.sandbox) {
        rib_error(r, r->req_line, "'%s': no files are written here", r->req_name);
        return;
    }
    int pos = 0;
    const char *faces[6];
    for (int i = 0; i < 6; i++)
        if (!(faces[i] = rib_take_str(r, a, &pos, "six face images")))
            return;
    const char *out = rib_take_str(r, a, &pos, "the texture name");
    float fov, w[2];
    if (!out || rib_take_nums(r, a, &pos, &fov, 1) < 0)
        return;
    const char *filter = rib_take_str(r, a, &pos, "the filter name");
    if (!filter || rib_take_nums(r, a, &pos, w, 2) < 0)
        return;
    RibParams ps = {0};
    unsigned store = TEX_STORE_IRRADIANCE;
    int bad = rib_take_params_ex(r, a, pos, &ps, 1) < 0 || stored_tables(r, &ps, &store) < 0;
    SL_BUF_FREE(ps);
    if (bad)
        return;
    TexSystem *ts = tex_system_new(NULL);
    char err[512];
    if (!ts || tex_make_cube_latlong(ts, faces, out, fov, filter, err, sizeof err) != 0)
        rib_error(r, r->req_line, "'MakeCubeFaceEnvironment': %s", ts ? err : "no texture system");
    else
        store_tables(r, ts, out, store);
    tex_system_free(ts);
}

/* Illuminate handle onoff */
void req_illuminate(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *handle = rib_handle(r, a, &pos, "a light handle");
    float on;
    if (!handle || rib_take_nums(r, a, &pos, &on, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    /* the latest light of the handle: a handle may be reused */
    for (int i = r->scene->lights.len - 1; i >= 0; i--)
        if (strcmp(r->scene->lights.data[i].handle, handle) == 0) {
            rib_switch_light(r, i, on != 0.0f, 0);
            return;
        }
    rib_warning(r, r->req_line, "'Illuminate': no light has the handle '%s' (ignored)", handle);
}

/* CoordinateSystem "name": names the current transform for shaders */
void req_coordinatesystem(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the coordinate system name");
    if (!name || rib_no_more(r, a, pos) < 0)
        return;
    NamedSpace ns = {sl_arena_strdup(&r->scene->arena, name, strlen(name)), r->xform};
    SL_PUSH(r->scene->spaces, ns);
}
