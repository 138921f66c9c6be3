/* shadertest.c: runs the shader tests, each a .sl file whose expectations
 * are written inside it:
 *
 *   // expect: TEXT            the next line the shader prints (printf) must be TEXT
 *   // expect error: L:C MSG   compiling must fail with "FILE:L:C: error: MSG..."
 *                              (several such lines: every one must be reported)
 *   // expect error count: N   exactly N errors (no cascades)
 *   // expect compile warning: L:C MSG
 *                              compiling must warn "FILE:L:C: warning: MSG...";
 *                              a compile warning no line expects fails the test
 *   // expect warning: L MSG   running must report a warning at line L
 *                              containing MSG (once per grid, not per point)
 *   // grid: N                 shade N points (default 1)
 *   // param: NAME VALUE       override a float parameter
 *
 * Options: -I DIR (the include path), -O0 or -O2 (the optimisation level;
 * default that of slc_init, 0; results are then named "-O2 FILE"), -runaway
 * N (the VM's runaway budget for every run, vm_exec_set_insn_limit; a run
 * that exhausts it fails its test).
 *
 * Each file is compiled in-process (slc), then shaded on an N-point grid by
 * the VM with test services: P = (u, 0, 1) for u = i/(N-1) ... (u ramps over
 * [0,1]), N = (0,0,-1) facing the eye at the origin, I = P, s = t = u,
 * Cs = Os = 1; rayhittest answers from a plane z = 2 (rays with dz > 0 hit
 * it, others miss), and named spaces come from host_space below. One
 * "PASS file" or "FAIL file" line per test, with the first difference.
 *
 * A file may define several shaders: the first that is not a light is the
 * one run, and every light shader in the file shines on it (in the order
 * written, with their default parameters, their shader space = current
 * space). A file of light shaders alone runs its first one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../slc/slc.h"
#include "../../vm/lights.h"
#include "../../vm/vm.h"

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

typedef struct {
    SL_BUF(char *) expect;        /* expected output lines */
    char *expect_error;           /* "L:C MSG" */
    SL_BUF(char *) more_errors;   /* further "L:C MSG" */
    SL_BUF(char *) cwarnings;     /* expected compile warnings, "L:C MSG" */
    int error_count;              /* -1: any */
    char *expect_warning;         /* "L MSG" */
    int grid;
    SL_BUF(char *) params;        /* "NAME VALUE" */
    uint64_t runaway;             /* -runaway, or 0: the VM's default */
} Expect;

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' '))
        s[--n] = 0;
    return s;
}

static int read_expectations(const char *path, Expect *e)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[1024];
    e->grid = 1;
    e->error_count = -1;
    while (fgets(line, sizeof line, f)) {
        char *p = strstr(line, "// ");
        if (!p)
            continue;
        p += 3;
        if (strncmp(p, "expect error:", 13) == 0 && e->expect_error)
            SL_PUSH(e->more_errors, sl_strdup(trim(p + 13)));
        else if (strncmp(p, "expect error:", 13) == 0)
            e->expect_error = sl_strdup(trim(p + 13));
        else if (strncmp(p, "expect error count:", 19) == 0)
            e->error_count = atoi(p + 19);
        else if (strncmp(p, "expect compile warning:", 23) == 0)
            SL_PUSH(e->cwarnings, sl_strdup(trim(p + 23)));
        else if (strncmp(p, "expect warning:", 15) == 0)
            e->expect_warning = sl_strdup(trim(p + 15));
        else if (strncmp(p, "expect:", 7) == 0)
            SL_PUSH(e->expect, sl_strdup(trim(p + 7)));
        else if (strncmp(p, "grid:", 5) == 0)
            e->grid = atoi(p + 5);
        else if (strncmp(p, "param:", 6) == 0)
            SL_PUSH(e->params, sl_strdup(trim(p + 6)));
    }
    fclose(f);
    if (e->grid < 1 || e->grid > 4096)
        e->grid = 1;
    return 0;
}

static void free_expectations(Expect *e)
{
    for (int i = 0; i < e->expect.len; i++)
        sl_free(e->expect.data[i]);
    for (int i = 0; i < e->params.len; i++)
        sl_free(e->params.data[i]);
    for (int i = 0; i < e->more_errors.len; i++)
        sl_free(e->more_errors.data[i]);
    for (int i = 0; i < e->cwarnings.len; i++)
        sl_free(e->cwarnings.data[i]);
    SL_BUF_FREE(e->expect);
    SL_BUF_FREE(e->params);
    SL_BUF_FREE(e->more_errors);
    SL_BUF_FREE(e->cwarnings);
    sl_free(e->expect_error);
    sl_free(e->expect_warning);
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
static int check_compile_error(const char *path, const Expect *e, const char *diag, char *why, size_t n)
{
    if (check_diag(path, "error", e->expect_error, diag, why, n) != 0)
        return -1;
    for (int i = 0; i < e->more_errors.len; i++)
        if (check_diag(path, "error", e->more_errors.data[i], diag, why, n) != 0)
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
static int check_compile_warnings(const char *path, const Expect *e, const char *diag, char *why,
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

static int run_shader(SloShader **slos, int count, const Expect *e, Host *host, char *why, size_t n)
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
    vm_exec_set_insn_limit(ex, e->runaway);
    vm_exec_set_insn_limit(vm_lights_exec(lights), e->runaway);
    vm_exec_set_limit_hint(ex, "shadertest -runaway N");
    vm_exec_set_limit_hint(vm_lights_exec(lights), "shadertest -runaway N");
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

static int compare_output(const Expect *e, const Host *host, char *why, size_t n)
{
    const char *p = host->out;
    for (int i = 0; i < e->expect.len; i++) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        if (!*p) {
            snprintf(why, n, "output line %d missing, expected '%s'", i + 1, e->expect.data[i]);
            return -1;
        }
        if (len != strlen(e->expect.data[i]) || strncmp(p, e->expect.data[i], len) != 0) {
            snprintf(why, n, "output line %d is '%.*s', expected '%s'", i + 1, (int)len, p,
                     e->expect.data[i]);
            return -1;
        }
        p = nl ? nl + 1 : p + len;
    }
    if (*p) {
        snprintf(why, n, "unexpected output after line %d: '%.2000s'", e->expect.len, p);
        return -1;
    }
    if (e->expect_warning) {
        int line = 0, off = 0;
        sscanf(e->expect_warning, "%d %n", &line, &off);
        char want[64];
        snprintf(want, sizeof want, ":%d: warning: ", line);
        const char *w = strstr(host->warnings, want);
        if (!w || !strstr(w, e->expect_warning + off)) {
            snprintf(why, n, "expected warning at line %d containing '%.200s', got:\n%.2000s", line,
                     e->expect_warning + off, host->warnings);
            return -1;
        }
        if (host->nwarnings != 1) {
            snprintf(why, n, "expected one warning, got %d:\n%.2000s", host->nwarnings, host->warnings);
            return -1;
        }
    } else if (host->nwarnings) {
        snprintf(why, n, "unexpected runtime diagnostics:\n%.2000s", host->warnings);
        return -1;
    }
    return 0;
}

static int run_test(const char *path, const char *incdir, int opt, uint64_t runaway)
{
    Expect e;
    memset(&e, 0, sizeof e);
    e.runaway = runaway;
    char why[4096] = "";
    int ok = 0;
    if (read_expectations(path, &e) != 0) {
        printf("FAIL %s\n  cannot read the file\n", path);
        return 0;
    }
    char *diagbuf = NULL;
    size_t diaglen = 0;
    FILE *diag = open_memstream(&diagbuf, &diaglen);
    Slc c;
    slc_init(&c);
    c.diag.out = diag;
    if (opt >= 0)
        c.opt_level = opt;
    SL_PUSH(c.include_dirs, incdir);
    int count = 0;
    SloShader **shaders = slc_compile_file(&c, path, &count);
    fflush(diag);
    if (e.expect_error) {
        if (shaders)
            snprintf(why, sizeof why, "compiled, but an error was expected: %s", e.expect_error);
        else
            ok = check_compile_error(path, &e, diagbuf, why, sizeof why) == 0;
    } else if (!shaders || count < 1) {
        snprintf(why, sizeof why, "compile failed:\n%.3000s", diagbuf);
    } else if (check_compile_warnings(path, &e, diagbuf, why, sizeof why) != 0) {
        ok = 0;
    } else {
        Host *host = calloc(1, sizeof *host);
        if (run_shader(shaders, count, &e, host, why, sizeof why) == 0)
            ok = compare_output(&e, host, why, sizeof why) == 0;
        free(host);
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
    free_expectations(&e);
    printf("%s %s%s\n", ok ? "PASS" : "FAIL", opt == 2 ? "-O2 " : opt == 0 ? "-O0 " : "", path);
    if (!ok)
        printf("  %s\n", why);
    return ok;
}

int main(int argc, char **argv)
{
    const char *incdir = "stdlib/include";
    int failed = 0, first = 1, opt = -1;
    uint64_t runaway = 0;
    for (;;) {
        if (argc > first + 1 && strcmp(argv[first], "-I") == 0) {
            incdir = argv[first + 1];
            first += 2;
        } else if (argc > first && (!strcmp(argv[first], "-O0") || !strcmp(argv[first], "-O2"))) {
            opt = argv[first][2] - '0';
            first++;
        } else if (argc > first + 1 && strcmp(argv[first], "-runaway") == 0) {
            char *end = NULL;
            runaway = strtoull(argv[first + 1], &end, 10);
            if (!end || *end || argv[first + 1][0] == '-' || runaway < 1) {
                fprintf(stderr, "shadertest: -runaway needs a positive whole number\n");
                return 2;
            }
            first += 2;
        } else {
            break;
        }
    }
    for (int i = first; i < argc; i++)
        failed += !run_test(argv[i], incdir, opt, runaway);
    return failed ? 1 : 0;
}
