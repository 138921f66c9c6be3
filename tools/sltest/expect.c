/* expect.c: the directives of a shader test (expect.h), its compilation
 * and its run on the test grid. Reading a file: each comment "// " that
 * starts with a directive's spelling (st_directives, from ST_DIRECTIVES)
 * sets that expectation. Checking: compile in-process; an expected error
 * must be reported (with the count, when one is given); otherwise every
 * compile warning must be expected; then, for a test without a scene, the
 * grid is shaded with the test host below and its printed lines and
 * runtime warnings compared. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "expect.h"
#include "../../slc/slc.h"
#include "../../vm/lights.h"
#include "../../vm/vm.h"

const StDirectiveInfo st_directives[ST_NDIRECTIVES] = {
#define ST_ROW(id, spelling, arg, meaning) {spelling, arg, meaning},
    ST_DIRECTIVES(ST_ROW)
#undef ST_ROW
};

typedef struct {
    char out[1 << 16];
    size_t len;
    char warnings[4096];
    size_t wlen;
    int nwarnings;
} Host;

static void host_print(void *h, const char *text)
{
    Host *host = h;
    size_t n = strlen(text);
    if (host->len + n < sizeof host->out) {
        memcpy(host->out + host->len, text, n);
        host->len += n;
        host->out[host->len] = 0;
    }
}

static void host_diag(void *h, VmDiagLevel level, const char *file, int line, const char *msg)
{
    Host *host = h;
    host->nwarnings++;
    int n = snprintf(host->warnings + host->wlen, sizeof host->warnings - host->wlen,
                     "%s:%d: %s: %s\n", file, line,
                     level == VM_DIAG_ERROR ? "error" : "warning", msg);
    if (n > 0 && host->wlen + (size_t)n < sizeof host->warnings)
        host->wlen += (size_t)n;
}

/* Rays hit the plane z = 2 when they travel towards +z. */
static void host_rayhittest(void *h, const VmRayBatch *r, VmRayHits *o)
{
    for (int i = 0; i < r->n; i++) {
        if (!r->mask[i])
            continue;
        float dx = r->dir[0][i], dy = r->dir[1][i], dz = r->dir[2][i];
        float len = sqrtf(dx * dx + dy * dy + dz * dz);
        float oz = r->org[2][i];
        if (len > 0 && dz > 0 && oz < 2) {
            float t = (2 - oz) / (dz / len);
            o->dist[i] = t;
            for (int k = 0; k < 3; k++)
                o->ph[k][i] = r->org[k][i] + t * r->dir[k][i] / len;
            o->nh[0][i] = o->nh[1][i] = 0;
            o->nh[2][i] = -1;
        } else {
            o->dist[i] = VM_RAY_MISS;
        }
    }
}

/* Named spaces of the test host, each as p_camera = p A + off with its
 * inverse given too:
 *   "world"   off (1, 2, 3)
 *   "double"  A = 2 I
 *   "shear"   x_camera = x + z (A is not symmetric, so normals and
 *             vectors transform differently)
 *   "shader", "object"  the camera space
 * (current/camera are handled by the VM). */
typedef struct {
    const char *name;
    float a[3][3], ainv[3][3], off[3];
} TestSpace;

static const TestSpace test_spaces[] = {
    {"camera", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}},
    {"shader", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}},
    {"object", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}},
    {"world", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {1, 2, 3}},
    {"double", {{2, 0, 0}, {0, 2, 0}, {0, 0, 2}}, {{.5f, 0, 0}, {0, .5f, 0}, {0, 0, .5f}}, {0, 0, 0}},
    {"shear", {{1, 0, 0}, {0, 1, 0}, {1, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {-1, 0, 1}}, {0, 0, 0}},
};

static const TestSpace *test_space(const char *name)
{
    if (!strcmp(name, "current"))
        name = "camera";
    for (size_t i = 0; i < sizeof test_spaces / sizeof *test_spaces; i++)
        if (!strcmp(test_spaces[i].name, name))
            return &test_spaces[i];
    return NULL;
}

/* from -> camera -> to: m = [A_f | off_f] [A_t | off_t]^-1 */
static int host_space(void *h, const char *from, const char *to, float m[4][4])
{
    const TestSpace *f = test_space(from), *t = test_space(to);
    if (!f || !t)
        return -1;
    memset(m, 0, 16 * sizeof(float));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                m[i][j] += f->a[i][k] * t->ainv[k][j];
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++)
            m[3][j] += (f->off[k] - t->off[k]) * t->ainv[k][j];
    m[3][3] = 1;
    return 0;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' '))
        s[--n] = 0;
    return s;
}

/* "IMAGE [fail T] [failpercent P] [max M] [rms R]" */
static int parse_golden(char *arg, int line, StGolden *g, char *why, size_t n)
{
    memset(g, 0, sizeof *g);
    g->fail = 1e-6;
    g->max = g->rms = INFINITY;
    g->line = line;
    char *save = NULL, *w = strtok_r(arg, " \t", &save);
    if (!w) {
        snprintf(why, n, "line %d: 'golden:' needs the name of an image", line);
        return -1;
    }
    g->image = sl_strdup(w);
    while ((w = strtok_r(NULL, " \t", &save)) != NULL) {
        char *v = strtok_r(NULL, " \t", &save), *end = NULL;
        double x = v ? strtod(v, &end) : 0;
        double *to = !strcmp(w, "fail") ? &g->fail : !strcmp(w, "failpercent") ? &g->failpercent
                     : !strcmp(w, "max") ? &g->max : !strcmp(w, "rms") ? &g->rms : NULL;
        if (!to) {
            snprintf(why, n, "line %d: unknown golden metric '%s' (fail, failpercent, max, rms)",
                     line, w);
            return -1;
        }
        if (!v || !end || *end || !(x >= 0) || !isfinite(x)) {
            snprintf(why, n, "line %d: golden metric '%s' needs a number >= 0", line, w);
            return -1;
        }
        *to = x;
    }
    return 0;
}

int st_read(const char *path, StExpect *e, char *why, size_t n)
{
    memset(e, 0, sizeof *e);
    e->grid = 1;
    e->error_count = -1;
    e->image[0] = e->image[1] = 64;
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(why, n, "cannot read the file");
        return -1;
    }
    char line[1024];
    int lineno = 0, rc = 0;
    while (rc == 0 && fgets(line, sizeof line, f)) {
        lineno++;
        char *p = strstr(line, "// ");
        if (!p)
            continue;
        p += 3;
        int d = 0;
        size_t len = 0;
        for (; d < ST_NDIRECTIVES; d++) {
            len = strlen(st_directives[d].spelling);
            if (strncmp(p, st_directives[d].spelling, len) == 0)
                break;
        }
        if (d == ST_NDIRECTIVES)
            continue;
        e->ndirectives++;
        char *arg = trim(p + len);
        switch ((StDirective)d) {
        case ST_EXPECT: SL_PUSH(e->expect, sl_strdup(arg)); break;
        case ST_ERROR: SL_PUSH(e->errors, sl_strdup(arg)); break;
        case ST_ERROR_COUNT: e->error_count = atoi(arg); break;
        case ST_CWARNING: SL_PUSH(e->cwarnings, sl_strdup(arg)); break;
        case ST_WARNING:
            sl_free(e->expect_warning);
            e->expect_warning = sl_strdup(arg);
            break;
        case ST_GRID: e->grid = atoi(arg); break;
        case ST_PARAM: SL_PUSH(e->params, sl_strdup(arg)); break;
        case ST_SCENE:
            sl_free(e->scene);
            e->scene = sl_strdup(arg);
            break;
        case ST_IMAGE:
            if (sscanf(arg, "%d %d", &e->image[0], &e->image[1]) != 2 || e->image[0] < 1 ||
                e->image[1] < 1 || e->image[0] > 4096 || e->image[1] > 4096) {
                snprintf(why, n, "line %d: 'image:' needs two sizes from 1 to 4096", lineno);
                rc = -1;
            }
            break;
        case ST_GOLDEN: {
            StGolden g;
            rc = parse_golden(arg, lineno, &g, why, n);
            SL_PUSH(e->goldens, g);
            break;
        }
        case ST_NDIRECTIVES: break;
        }
    }
    fclose(f);
    if (e->grid < 1 || e->grid > 4096)
        e->grid = 1;
    return rc;
}

static void free_strings(char **s, int len)
{
    for (int i = 0; i < len; i++)
        sl_free(s[i]);
}

void st_free(StExpect *e)
{
    free_strings(e->expect.data, e->expect.len);
    free_strings(e->params.data, e->params.len);
    free_strings(e->errors.data, e->errors.len);
    free_strings(e->cwarnings.data, e->cwarnings.len);
    for (int i = 0; i < e->goldens.len; i++)
        sl_free(e->goldens.data[i].image);
    SL_BUF_FREE(e->expect);
    SL_BUF_FREE(e->params);
    SL_BUF_FREE(e->errors);
    SL_BUF_FREE(e->cwarnings);
    SL_BUF_FREE(e->goldens);
    sl_free(e->expect_warning);
    sl_free(e->scene);
    memset(e, 0, sizeof *e);
}

/* The diagnostics must contain "path:L:C: LEVEL: MSG" for spec "L:C MSG". */
static int check_diag(const char *path, const char *level, const char *spec, const char *diag,
                      char *why, size_t n)
{
    int l = 0, c = 0, off = 0;
    if (sscanf(spec, "%d:%d %n", &l, &c, &off) < 2) {
        snprintf(why, n, "bad 'expect %s' line: %s", level, spec);
        return -1;
    }
    char want[1200];
    snprintf(want, sizeof want, "%s:%d:%d: %s: %s", path, l, c, level, spec + off);
    if (!strstr(diag, want)) {
        snprintf(why, n, "expected diagnostic\n    %.500s\n  got\n%.3000s", want, diag);
        return -1;
    }
    return 0;
}

/* Compile errors must contain every expected "path:L:C: error: MSG". */
static int check_compile_error(const char *path, const StExpect *e, const char *diag, char *why,
                               size_t n)
{
    for (int i = 0; i < e->errors.len; i++)
        if (check_diag(path, "error", e->errors.data[i], diag, why, n) != 0)
            return -1;
    int count = 0;
    for (const char *p = diag; (p = strstr(p, ": error: ")) != NULL; p++)
        count++;
    if (e->error_count >= 0 && count != e->error_count) {
        snprintf(why, n, "expected %d errors, got %d:\n%.3000s", e->error_count, count, diag);
        return -1;
    }
    return 0;
}

/* Every expected compile warning is there, and no other. */
static int check_compile_warnings(const char *path, const StExpect *e, const char *diag, char *why,
                                  size_t n)
{
    int count = 0;
    for (const char *p = diag; (p = strstr(p, ": warning: ")) != NULL; p++)
        count++;
    for (int i = 0; i < e->cwarnings.len; i++)
        if (check_diag(path, "warning", e->cwarnings.data[i], diag, why, n) != 0)
            return -1;
    if (count != e->cwarnings.len) {
        snprintf(why, n, "expected %d compile warning%s, got %d:\n%.3000s", e->cwarnings.len,
                 e->cwarnings.len == 1 ? "" : "s", count, diag);
        return -1;
    }
    return 0;
}

#define MAX_LIGHTS 8

/* Loads the file's lights (taking their .slo) into sh/inst/defs. */
static int load_lights(SloShader **slos, int count, int main_i, VmShader **sh, VmInstance **inst,
                       VmLightDef *defs, char *why, size_t n)
{
    int nl = 0;
    for (int i = 0; i < count && nl < MAX_LIGHTS; i++) {
        if (i == main_i || slos[i]->type != SL_LIGHT)
            continue;
        char err[512];
        sh[nl] = vm_shader_from_slo(slos[i], err, sizeof err);
        slos[i] = NULL;
        if (!sh[nl]) {
            snprintf(why, n, "VM rejected the light shader: %s", err);
            return -1;
        }
        inst[nl] = vm_instance_new(sh[nl]);
        memset(&defs[nl], 0, sizeof defs[nl]);
        defs[nl].inst = inst[nl];
        for (int k = 0; k < 4; k++)
            defs[nl].shader_to_current[k][k] = defs[nl].current_to_shader[k][k] = 1.0f;
        nl++;
    }
    return nl;
}

static int run_shader(SloShader **slos, int count, const StExpect *e, uint64_t runaway,
                      const char *limit_hint, Host *host, char *why, size_t n)
{
    char err[512];
    int main_i = 0;
    while (main_i < count && slos[main_i]->type == SL_LIGHT)
        main_i++;
    if (main_i == count)
        main_i = 0;
    VmShader *lsh[MAX_LIGHTS] = {0};
    VmInstance *linst[MAX_LIGHTS] = {0};
    VmLightDef defs[MAX_LIGHTS];
    int nl = load_lights(slos, count, main_i, lsh, linst, defs, why, n);
    VmShader *sh = nl < 0 ? NULL : vm_shader_from_slo(slos[main_i], err, sizeof err);
    slos[main_i] = NULL;
    if (!sh) {
        if (nl >= 0)
            snprintf(why, n, "VM rejected the compiled shader: %s", err);
        for (int i = 0; i < MAX_LIGHTS; i++) {
            vm_instance_free(linst[i]);
            vm_shader_free(lsh[i]);
        }
        return -1;
    }
    VmInstance *inst = vm_instance_new(sh);
    for (int i = 0; i < e->params.len; i++) {
        char name[256];
        float val;
        if (sscanf(e->params.data[i], "%255s %f", name, &val) != 2 ||
            vm_instance_set(inst, name, SLT_FLOAT, &val, 1, NULL, err, sizeof err) != 0) {
            snprintf(why, n, "cannot set param '%s': %s", e->params.data[i], err);
            vm_instance_free(inst);
            vm_shader_free(sh);
            for (int j = 0; j < nl; j++) {
                vm_instance_free(linst[j]);
                vm_shader_free(lsh[j]);
            }
            return -1;
        }
    }
    VmServices svc = {.rayhittest = host_rayhittest, .diag = host_diag, .print = host_print,
                      .space = host_space};
    VmExec *ex = vm_exec_new(&svc, host);
    VmLights *lights = vm_lights_new(&svc, host);
    vm_exec_set_lights(ex, lights);
    vm_exec_set_insn_limit(ex, runaway);
    vm_exec_set_insn_limit(vm_lights_exec(lights), runaway);
    vm_exec_set_limit_hint(ex, limit_hint);
    vm_exec_set_limit_hint(vm_lights_exec(lights), limit_hint);
    vm_lights_bind(lights, defs, nl);
    VmGrid g;
    memset(&g, 0, sizeof g);
    g.n = e->grid;
    g.stride = vm_pad(g.n);
    g.nu = g.n;
    g.nv = 1;
    g.seed = 12345;
    float *slabs[GL_COUNT] = {0};
    for (int k = 0; k < GL_COUNT; k++) {
        int comps = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)k)));
        slabs[k] = vm_alloc_floats((size_t)comps * (size_t)g.stride);
        g.g[k] = slabs[k];
    }
    int s = g.stride;
    for (int i = 0; i < g.n; i++) {
        float u = g.n > 1 ? (float)i / (float)(g.n - 1) : 0.0f;
        g.g[GL_P][i] = u, g.g[GL_P][s + i] = 0, g.g[GL_P][2 * s + i] = 1;
        g.g[GL_I][i] = u, g.g[GL_I][s + i] = 0, g.g[GL_I][2 * s + i] = 1;
        g.g[GL_N][2 * s + i] = -1;
        g.g[GL_Ng][2 * s + i] = -1;
        g.g[GL_u][i] = g.g[GL_s][i] = g.g[GL_t][i] = u;
        for (int k = 0; k < 3; k++)
            g.g[GL_Cs][k * s + i] = g.g[GL_Os][k * s + i] = 1;
    }
    int rc = vm_run(ex, inst, &g);
    for (int k = 0; k < GL_COUNT; k++)
        vm_free(slabs[k]);
    vm_lights_free(lights);
    for (int i = 0; i < nl; i++) {
        vm_instance_free(linst[i]);
        vm_shader_free(lsh[i]);
    }
    vm_exec_free(ex);
    vm_instance_free(inst);
    vm_shader_free(sh);
    if (rc != 0 && !e->expect_warning) {
        snprintf(why, n, "vm_run failed:\n%.2000s", host->warnings);
        return -1;
    }
    return 0;
}

int st_compare_output(const StExpect *e, const char *out, const char *warnings, int nwarnings,
                      char *why, size_t n)
{
    const char *p = out;
    for (int i = 0; i < e->expect.len; i++) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        if (!*p) {
            snprintf(why, n, "output line %d missing, expected '%s'", i + 1, e->expect.data[i]);
            return 0;
        }
        if (len != strlen(e->expect.data[i]) || strncmp(p, e->expect.data[i], len) != 0) {
            snprintf(why, n, "output line %d is '%.*s', expected '%s'", i + 1, (int)len, p,
                     e->expect.data[i]);
            return 0;
        }
        p = nl ? nl + 1 : p + len;
    }
    if (*p) {
        snprintf(why, n, "unexpected output after line %d: '%.2000s'", e->expect.len, p);
        return 0;
    }
    if (e->expect_warning) {
        int line = 0, off = 0;
        sscanf(e->expect_warning, "%d %n", &line, &off);
        char want[64];
        snprintf(want, sizeof want, ":%d: warning: ", line);
        const char *w = strstr(warnings, want);
        if (!w || !strstr(w, e->expect_warning + off)) {
            snprintf(why, n, "expected warning at line %d containing '%.200s', got:\n%.2000s", line,
                     e->expect_warning + off, warnings);
            return 0;
        }
        if (nwarnings != 1) {
            snprintf(why, n, "expected one warning, got %d:\n%.2000s", nwarnings, warnings);
            return 0;
        }
    } else if (nwarnings) {
        snprintf(why, n, "unexpected runtime diagnostics:\n%.2000s", warnings);
        return 0;
    }
    return 1;
}

static void note_compiled(SloShader **shaders, int count, const char *slo_dir, StCompiled *out,
                          char *why, size_t n, int *ok)
{
    for (int i = 0; i < count; i++) {
        if (out && out->n < ST_MAX_SHADERS) {
            snprintf(out->name[out->n], sizeof out->name[0], "%s", shaders[i]->name);
            out->light[out->n++] = shaders[i]->type == SL_LIGHT;
        }
        if (!slo_dir)
            continue;
        char path[4096], err[512];
        snprintf(path, sizeof path, "%s/%s.slo", slo_dir, shaders[i]->name);
        if (slo_write(shaders[i], path, err, sizeof err) != 0 && *ok) {
            snprintf(why, n, "cannot write %s: %s", path, err);
            *ok = 0;
        }
    }
}

int st_check(const char *path, const StExpect *e, const StOptions *o, StCompiled *compiled,
             char *why, size_t n)
{
    int ok = 0;
    if (compiled)
        compiled->n = 0;
    char *diagbuf = NULL;
    size_t diaglen = 0;
    FILE *diag = open_memstream(&diagbuf, &diaglen);
    Slc c;
    slc_init(&c);
    c.diag.out = diag;
    if (o->opt >= 0)
        c.opt_level = o->opt;
    SL_PUSH(c.include_dirs, o->incdir);
    int count = 0;
    SloShader **shaders = slc_compile_file(&c, path, &count);
    fflush(diag);
    if (e->errors.len) {
        if (shaders)
            snprintf(why, n, "compiled, but an error was expected: %s", e->errors.data[0]);
        else
            ok = check_compile_error(path, e, diagbuf, why, n) == 0;
    } else if (!shaders || count < 1) {
        snprintf(why, n, "compile failed:\n%.3000s", diagbuf);
    } else if (check_compile_warnings(path, e, diagbuf, why, n) != 0) {
        ok = 0;
    } else {
        ok = 1;
        note_compiled(shaders, count, o->slo_dir, compiled, why, n, &ok);
        if (ok && !e->scene) {
            Host *host = calloc(1, sizeof *host);
            ok = run_shader(shaders, count, e, o->runaway, o->limit_hint, host, why, n) == 0 &&
                 st_compare_output(e, host->out, host->warnings, host->nwarnings, why, n);
            free(host);
        }
    }
    if (shaders) {
        for (int i = 0; i < count; i++)
            if (shaders[i])
                slo_free(shaders[i]);
        sl_free(shaders);
    }
    slc_free(&c);
    fclose(diag);
    free(diagbuf);
    return ok;
}
