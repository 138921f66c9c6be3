/* slshade.c: run a compiled shader over a grid of points without the
 * renderer, as OSL's testshade does.
 *
 *   slshade -g NU NV [-param NAME VALUE]... [-o VAR FILE.exr]... [-p VAR]...
 *           [-light LIGHT.slo [-lparam NAME VALUE]...]... SHADER.slo
 *
 * The grid is NU x NV points on a simple surface, the plane z = 1 seen
 * from the eye at the origin: point (i, j) has u = (i + 0.5)/NU and
 * v = (j + 0.5)/NV, s = u, t = v, P = (u, v, 1), N = Ng = (0, 0, -1)
 * (facing the eye), I = P, E = 0, dPdu = (1,0,0), dPdv = (0,1,0),
 * du = 1/NU, dv = 1/NV, Cs = Os = 1. The grid has its topology, so
 * derivatives are taken across it.
 *
 * -param sets a shader parameter: a float takes one number, a triple one
 * number (promoted) or three ("1 0 0" as one argument, or 1,0,0), a string
 * its text. -o writes a global (Ci, Oi, N, P, s, ...) as an NU x NV EXR
 * (float; triples as R,G,B, floats as grey, A = 1). -p prints a global per
 * point ("i j: v..."); with neither -o nor -p, Ci is printed. Both also
 * take a parameter of the shader, as the run left it (its output
 * parameters: the AOVs a renderer would write). printf output
 * goes to stdout, runtime diagnostics to stderr, once per call site. Rays
 * find nothing: the grid is alone in the world, so "world", "object" and
 * "shader" space are current space (screen, NDC and raster are unknown).
 * Texture maps are read through OpenImageIO.
 *
 * -light attaches a light shader (up to 16), whose shader space is current
 * space: a pointlight at its default "from" sits at the eye. -lparam sets a
 * parameter of the light named last. The lights shine on the grid through
 * illuminance, ambient(), diffuse(), specular() and phong().
 *
 * -runaway N stops the surface's (and each light's) run after N units of
 * work, each instruction costing 1 + active points / 16 (the VM's runaway
 * budget, default 2e8), with a located error and exit status 1.
 * -maxsize BYTES refuses a .slo file larger than BYTES (default 64 MiB). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../render/display.h"
#include "../render/texture.h"
#include "../vm/lights.h"
#include "../vm/vm.h"

#define MAX_OUT 32
#define MAX_LIGHTS 16
#define MAX_PARAMS 64

/* A shader named on the command line and its -param (-lparam) settings. */
typedef struct {
    const char *path;
    const char *names[MAX_PARAMS], *values[MAX_PARAMS];
    int n;
} ShaderArg;

typedef struct {
    int nerrors, nwarnings;
    TexThread *tex;          /* texture maps: the OIIO bridge loads at the first lookup */
} Host;

static void host_diag(void *h, VmDiagLevel level, const char *file, int line, const char *msg)
{
    Host *host = h;
    if (level == VM_DIAG_ERROR)
        host->nerrors++;
    else
        host->nwarnings++;
    fprintf(stderr, "%s:%d: %s: %s\n", file ? file : "?", line,
            level == VM_DIAG_ERROR ? "error" : "warning", msg);
}

static void host_print(void *h, const char *text) { fputs(text, stdout); }

/* The grid is alone in the world: "world", "object" and "shader" are
 * current (= camera) space; screen, NDC and raster are unknown (no camera). */
static int host_space(void *h, const char *from, const char *to, float m[4][4])
{
    static const char *const same[] = {"current", "camera", "world", "object", "shader"};
    int known = 0;
    for (size_t i = 0; i < sizeof same / sizeof *same; i++)
        known += !strcmp(from, same[i]) + !strcmp(to, same[i]);
    if (known < 2)
        return -1;
    memset(m, 0, 16 * sizeof(float));
    for (int k = 0; k < 4; k++)
        m[k][k] = 1.0f;
    return 0;
}

static void host_miss(void *h, const VmRayBatch *r, VmRayHits *o)
{
    for (int i = 0; i < r->n; i++) {
        if (!r->mask[i])
            continue;
        o->dist[i] = VM_RAY_MISS;
        for (int k = 0; k < 3; k++) {
            o->ph[k][i] = r->org[k][i];
            o->nh[k][i] = 0;
        }
    }
}

static int host_texture(void *h, const VmTexBatch *b, float *const out[3], char *err,
                        size_t errlen)
{
    return tex_lookup(((Host *)h)->tex, b, out, err, errlen);
}

static int host_textureinfo(void *h, const char *name, const char *data, float *vals, int max)
{
    return tex_info(((Host *)h)->tex, name, data, vals, max);
}

static int usage(FILE *f)
{
    fprintf(f, "usage: slshade -g NU NV [-param NAME VALUE]... [-o VAR FILE.exr]... [-p VAR]...\n"
               "               [-light LIGHT.slo [-lparam NAME VALUE]...]... [-runaway N]\n"
               "               [-maxsize BYTES] SHADER.slo\n");
    return f == stderr ? 2 : 0;
}

/* Numbers of a -param value: "1", "1 2 3" or "1,2,3". Returns the count. */
static int parse_numbers(const char *s, float *out, int max)
{
    int n = 0;
    char *end;
    while (*s && n < max) {
        while (*s == ' ' || *s == ',')
            s++;
        if (!*s)
            break;
        float f = strtof(s, &end);
        if (end == s)
            return -1;
        out[n++] = f;
        s = end;
    }
    while (*s == ' ' || *s == ',')
        s++;
    return *s ? -1 : n;
}

static const SloParam *find_param(const SloShader *slo, const char *name)
{
    for (uint32_t i = 0; i < slo->nparams; i++)
        if (strcmp(slo->strings[slo->params[i].name], name) == 0)
            return &slo->params[i];
    return NULL;
}

static int set_param(VmInstance *inst, const SloShader *slo, const char *name, const char *value)
{
    const SloParam *p = find_param(slo, name);
    char err[256];
    if (!p) {
        fprintf(stderr, "slshade: error: shader '%s' has no parameter '%s'\n", slo->name, name);
        return -1;
    }
    float vals[16];
    int n = 0;
    if (p->type == SLT_STRING) {
        if (vm_instance_set(inst, name, SLT_STRING, NULL, 0, value, err, sizeof err) == 0)
            return 0;
    } else if ((n = parse_numbers(value, vals, 16)) < 1) {
        fprintf(stderr, "slshade: error: -param %s: '%s' is not a number\n", name, value);
        return -1;
    } else {
        SlType t = n == 1 ? SLT_FLOAT : p->type;
        if (vm_instance_set(inst, name, t, vals, n, NULL, err, sizeof err) == 0)
            return 0;
    }
    fprintf(stderr, "slshade: error: -param %s: %s\n", name, err);
    return -1;
}

/* Load a shader of the wanted type and set its parameters; NULL after a
 * message. The shader is returned in *sh for freeing. */
static VmInstance *load_instance(const ShaderArg *a, SlShaderType want, uint64_t maxsize,
                                 VmShader **sh)
{
    char err[512];
    SloShader *s = slo_read_max(a->path, maxsize, err, sizeof err);
    *sh = s ? vm_shader_from_slo(s, err, sizeof err) : NULL;
    if (!*sh) {
        fprintf(stderr, "slshade: error: %s\n", err);
        return NULL;
    }
    const SloShader *slo = vm_shader_slo(*sh);
    if (want == SL_LIGHT && slo->type != SL_LIGHT) {
        fprintf(stderr, "slshade: error: %s: '%s' is a %s shader, not a light\n", a->path, slo->name,
                sl_shadertype_name(slo->type));
        return NULL;
    }
    VmInstance *inst = vm_instance_new(*sh);
    for (int i = 0; i < a->n; i++)
        if (set_param(inst, slo, a->names[i], a->values[i]) != 0) {
            vm_instance_free(inst);
            return NULL;
        }
    return inst;
}

static int comps_of(SlGlobal g) { return sl_kind_floats(sl_type_kind(sl_global_type(g))); }

/* The plane z = 1 as the header describes. */
static void fill_grid(VmGrid *g, int nu, int nv)
{
    int s = g->stride;
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int k = j * nu + i;
            float u = ((float)i + 0.5f) / (float)nu, v = ((float)j + 0.5f) / (float)nv;
            g->g[GL_u][k] = g->g[GL_s][k] = u;
            g->g[GL_v][k] = g->g[GL_t][k] = v;
            g->g[GL_du][k] = 1.0f / (float)nu;
            g->g[GL_dv][k] = 1.0f / (float)nv;
            float P[3] = {u, v, 1};
            for (int c = 0; c < 3; c++) {
                g->g[GL_P][c * s + k] = g->g[GL_I][c * s + k] = P[c];
                g->g[GL_N][c * s + k] = g->g[GL_Ng][c * s + k] = c == 2 ? -1.0f : 0.0f;
                g->g[GL_dPdu][c * s + k] = c == 0 ? 1.0f : 0.0f;
                g->g[GL_dPdv][c * s + k] = c == 1 ? 1.0f : 0.0f;
                g->g[GL_Cs][c * s + k] = g->g[GL_Os][c * s + k] = 1.0f;
            }
        }
}

/* What -o and -p name: a global of the grid, or a parameter of the shader
 * (an output parameter, as the run left it). comps floats per point, each
 * component at vals[c * stride + k] (stride 0: the same value everywhere). */
typedef struct {
    const char *name;
    const float *vals;
    int comps, stride;
    const char *str;          /* a string parameter (printed only) */
} Output;

static int find_output(const VmGrid *g, VmExec *ex, const char *name, Output *o)
{
    memset(o, 0, sizeof *o);
    o->name = name;
    SlGlobal gl = sl_global_lookup(name);
    if (gl != GL_COUNT) {
        o->vals = g->g[gl];
        o->comps = comps_of(gl);
        o->stride = g->stride;
        return 0;
    }
    VmParamView v;
    if (vm_exec_param(ex, name, 0, &v) != 0)
        return -1;
    o->vals = v.vals;
    o->comps = sl_kind_floats(sl_type_kind(v.type));
    o->stride = v.varying ? v.stride : 0;
    o->str = v.str;
    return 0;
}

static float out_at(const Output *o, int c, int k)
{
    return o->vals[c * (o->stride ? o->stride : 1) + (o->stride ? k : 0)];
}

static int write_output(const Output *o, int nu, int nv, const char *path)
{
    int n = nu * nv;
    if (o->comps != 1 && o->comps != 3) {
        fprintf(stderr, "slshade: error: -o %s: only float, colour and point-like values make "
                        "an image\n", o->name);
        return -1;
    }
    float *px = malloc((size_t)n * 4 * sizeof *px);
    if (!px)
        return -1;
    for (int k = 0; k < n; k++)
        for (int c = 0; c < 4; c++)
            px[k * 4 + c] = c == 3 ? 1.0f : out_at(o, o->comps == 3 ? c : 0, k);
    char err[512];
    int rc = display_write_exr(path, nu, nv, 4, px, 0, 1, err, sizeof err);
    if (rc != 0)
        fprintf(stderr, "slshade: error: %s\n", err);
    free(px);
    return rc;
}

static void print_output(const Output *o, int nu, int nv)
{
    for (int k = 0; k < nu * nv; k++) {
        printf("%d %d: %s =", k % nu, k / nu, o->name);
        if (o->comps == 0)
            printf(" %s", o->str ? o->str : "");
        for (int c = 0; c < o->comps; c++)
            printf(" %g", out_at(o, c, k));
        printf("\n");
    }
}

int main(int argc, char **argv)
{
    int nu = 1, nv = 1;
    ShaderArg surf = {0}, lights[MAX_LIGHTS];
    int nlights = 0;
    const char *outs[MAX_OUT], *prints[MAX_OUT];
    const char *outfiles[MAX_OUT];
    int nouts = 0, nprints = 0;
    unsigned long long runaway = 0, maxsize = SLO_MAX_FILE_BYTES;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0)
            return usage(stdout);
        if (strcmp(a, "-g") == 0 && i + 2 < argc) {
            nu = atoi(argv[++i]);
            nv = atoi(argv[++i]);
        } else if ((strcmp(a, "-param") == 0 || strcmp(a, "-lparam") == 0) && i + 2 < argc) {
            ShaderArg *t = a[1] == 'p' ? &surf : nlights ? &lights[nlights - 1] : NULL;
            if (!t) {
                fprintf(stderr, "slshade: error: -lparam before any -light\n");
                return usage(stderr);
            }
            if (t->n == MAX_PARAMS) {
                fprintf(stderr, "slshade: error: more than %d parameters for one shader\n", MAX_PARAMS);
                return 2;
            }
            t->names[t->n] = argv[++i];
            t->values[t->n++] = argv[++i];
        } else if ((strcmp(a, "-runaway") == 0 || strcmp(a, "-maxsize") == 0) && i + 1 < argc) {
            char *end = NULL;
            unsigned long long n = strtoull(argv[++i], &end, 10);
            if (!end || *end || argv[i][0] == '-' || n < 1) {
                fprintf(stderr, "slshade: error: %s needs a positive whole number, not '%s'\n", a,
                        argv[i]);
                return 2;
            }
            *(a[1] == 'r' ? &runaway : &maxsize) = n;
        } else if (strcmp(a, "-light") == 0 && i + 1 < argc) {
            if (nlights == MAX_LIGHTS) {
                fprintf(stderr, "slshade: error: more than %d lights\n", MAX_LIGHTS);
                return 2;
            }
            lights[nlights].path = argv[++i];
            lights[nlights++].n = 0;
        } else if ((strcmp(a, "-o") == 0 && i + 2 < argc && nouts < MAX_OUT) ||
                   (strcmp(a, "-p") == 0 && i + 1 < argc && nprints < MAX_OUT)) {
            const char *g = argv[++i];
            if (a[1] == 'o') {
                outs[nouts] = g;
                outfiles[nouts++] = argv[++i];
            } else {
                prints[nprints++] = g;
            }
        } else if (a[0] == '-' || surf.path) {
            fprintf(stderr, "slshade: error: unexpected argument '%s'\n", a);
            return usage(stderr);
        } else {
            surf.path = a;
        }
    }
    if (!surf.path)
        return usage(stderr);
    if (nu < 1 || nv < 1 || (long)nu * nv > 1 << 22) {
        fprintf(stderr, "slshade: error: grid %d x %d: each side must be at least 1 and the "
                        "grid at most 4M points\n", nu, nv);
        return 2;
    }
    VmShader *sh = NULL, *lsh[MAX_LIGHTS] = {0};
    VmInstance *inst = load_instance(&surf, SL_SURFACE, maxsize, &sh), *linst[MAX_LIGHTS] = {0};
    int rc = inst ? 0 : 1;
    VmLightDef defs[MAX_LIGHTS];
    for (int i = 0; i < nlights && rc == 0; i++) {
        linst[i] = load_instance(&lights[i], SL_LIGHT, maxsize, &lsh[i]);
        rc = linst[i] ? 0 : 1;
        memset(&defs[i], 0, sizeof defs[i]);
        defs[i].inst = linst[i];
        for (int k = 0; k < 4; k++)
            defs[i].shader_to_current[k][k] = defs[i].current_to_shader[k][k] = 1.0f;
    }

    TexSystem *texsys = tex_system_new(NULL);
    Host host = {0, 0, tex_thread_new(texsys)};
    VmServices svc = {.rayhittest = host_miss, .diag = host_diag, .print = host_print,
                      .texture = host_texture, .textureinfo = host_textureinfo,
                      .space = host_space};
    VmExec *ex = vm_exec_new(&svc, &host);
    VmLights *vl = vm_lights_new(&svc, &host);
    vm_exec_set_lights(ex, vl);
    vm_exec_set_insn_limit(ex, runaway);
    vm_exec_set_insn_limit(vm_lights_exec(vl), runaway);
    vm_exec_set_limit_hint(ex, "slshade -runaway N");
    vm_exec_set_limit_hint(vm_lights_exec(vl), "slshade -runaway N");
    VmGrid g;
    memset(&g, 0, sizeof g);
    g.n = nu * nv;
    g.stride = vm_pad(g.n);
    g.nu = nu;
    g.nv = nv;
    g.seed = 1;
    for (int k = 0; k < GL_COUNT; k++)
        g.g[k] = vm_alloc_floats((size_t)comps_of((SlGlobal)k) * (size_t)g.stride);
    fill_grid(&g, nu, nv);
    if (rc == 0) {
        vm_lights_bind(vl, defs, nlights);
        if (vm_run(ex, inst, &g) != 0 || host.nerrors)
            rc = 1;
    }
    for (int i = 0; rc == 0 && i < nouts + nprints; i++) {
        const char *name = i < nouts ? outs[i] : prints[i - nouts];
        Output o;
        if (find_output(&g, ex, name, &o) != 0) {
            fprintf(stderr, "slshade: error: '%s' is neither a shader global nor a parameter of "
                            "'%s'\n", name, vm_shader_slo(sh)->name);
            rc = 2;
        } else if (i < nouts ? write_output(&o, nu, nv, outfiles[i]) != 0 : 0) {
            rc = 1;
        } else if (i >= nouts) {
            print_output(&o, nu, nv);
        }
    }
    if (rc == 0 && !nouts && !nprints) {
        Output o;
        find_output(&g, ex, "Ci", &o);
        print_output(&o, nu, nv);
    }
    for (int k = 0; k < GL_COUNT; k++)
        vm_free(g.g[k]);
    vm_lights_free(vl);
    vm_exec_free(ex);
    tex_thread_free(host.tex);
    tex_system_free(texsys);
    for (int i = 0; i < nlights; i++) {
        vm_instance_free(linst[i]);
        vm_shader_free(lsh[i]);
    }
    vm_instance_free(inst);
    vm_shader_free(sh);
    return rc;
}
