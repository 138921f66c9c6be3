/* vm_bench.c: the VM against the same computation hand-written in C, in one
 * process, per shader and grid size; prints VM time / native time.
 *
 * Each case is a shader compiled in process by slc and a C function doing
 * its arithmetic over the same SoA arrays (compiled with the same flags).
 * Both run on the same seeded grid; their Ci must agree (the largest
 * difference is printed), and each timing is the best of several runs of
 * at least 4 ms of the thread's CPU time, the two sides in turn, so the
 * ratio is stable on a shared machine.
 *
 *   dynrange    Listing 5.1's dynamic-range expansion of an environment
 *               colour (here Cs stands in for the environment lookup)
 *   marble      a noise-based marble: six octaves of |noise - 0.5|
 *               turbulence, a sine vein, a colour mix and eye lighting
 *   bentdecode  Listing 5.4's arithmetic after its texture reads (s and Cs
 *               stand in for the occlusion and bent-normal channels):
 *               ntransform to object space, decode, vtransform to the
 *               environment's space
 *   plastic     the standard plastic under two point lights: the light
 *               shaders run on the VM too (once per grid each, cached for
 *               diffuse() and specular()); the native code inlines both
 *               lights into one loop
 *
 * The last lines read "vm/native worst ratio at 16: R" (the smallest grid,
 * where each run's fixed cost weighs most) and "vm/native worst ratio at
 * 256: R"; `vm_bench NAME`
 * runs one case, `vm_bench NAME POINTS` one size of it, and `vm_bench NAME
 * POINTS vm` (or `native`) times only that side, for a profiler. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../slc/slc.h"
#include "../vm/kernels.h"
#include "../vm/lights.h"
#include "../vm/vm.h"
#include "bench_clock.h"

typedef struct {
    int n, stride;
    float *g[GL_COUNT];
    float *ci;               /* the native result, 3 slabs */
} Grid;

/* ---- the host: a space service with an "object" and an "env" space ----- */

/* object -> camera: a rotation of 30 degrees about y and a shift; env ->
 * camera: a rotation of 90 degrees about x. Row vectors. */
static void space_to_camera(const char *name, float m[4][4])
{
    memset(m, 0, 16 * sizeof(float));
    m[3][3] = 1;
    if (!strcmp(name, "object")) {
        float c = cosf(0.5235988f), s = sinf(0.5235988f);
        m[0][0] = c, m[0][2] = -s, m[1][1] = 1, m[2][0] = s, m[2][2] = c;
        m[3][0] = 0.5f, m[3][1] = -1, m[3][2] = 4;
    } else if (!strcmp(name, "env")) {
        m[0][0] = 1, m[1][2] = 1, m[2][1] = -1;
    } else {
        m[0][0] = m[1][1] = m[2][2] = 1;
    }
}

/* Inverse of a rigid 4x4 (rotation + translation), row vectors. */
static void rigid_inverse(const float m[4][4], float r[4][4])
{
    memset(r, 0, 16 * sizeof(float));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r[i][j] = m[j][i];
    for (int j = 0; j < 3; j++)
        r[3][j] = -(m[3][0] * r[0][j] + m[3][1] * r[1][j] + m[3][2] * r[2][j]);
    r[3][3] = 1;
}

static void mat_mul(const float a[4][4], const float b[4][4], float r[4][4])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
}

static int host_space(void *h, const char *from, const char *to, float m[4][4])
{
    float a[4][4], b[4][4], binv[4][4];
    space_to_camera(from, a);
    space_to_camera(to, b);
    rigid_inverse(b, binv);
    mat_mul(a, binv, m);
    return 0;
}

static void host_diag(void *h, VmDiagLevel level, const char *file, int line, const char *msg)
{
    fprintf(stderr, "%s:%d: %s\n", file ? file : "?", line, msg);
}

/* ---- the cases ---------------------------------------------------------- */

static const char *src_dynrange =
    "surface dynrange(float expandDynRange = 4; float dynRangeStartLum = 0.5;\n"
    "                 float dynRangeExponent = 2;)\n"
    "{\n"
    "    color Cenv = Cs;\n"
    "    if (expandDynRange > 1) {\n"
    "        float lum = 0.3*comp(Cenv,0)+0.59*comp(Cenv,1)+0.11*comp(Cenv,2);\n"
    "        if (lum > dynRangeStartLum) {\n"
    "            lum = (lum - dynRangeStartLum)/(1.0 - dynRangeStartLum);\n"
    "            float dynMix = pow(lum,dynRangeExponent);\n"
    "            Cenv = mix(Cenv, Cenv*expandDynRange, dynMix);\n"
    "        }\n"
    "    }\n"
    "    Ci = Cenv;\n"
    "}\n";

/* Shader parameters reach the native code at run time, as they reach the
 * VM: read through volatile so the compiler cannot fold them into the
 * code (pow(x, 2) would become x*x, which no shader compiler could do for a
 * parameter). */
static volatile float param_values[4] = {4, 0.5f, 2, 0.8f};
static float param(int k) { return param_values[k]; }

static void native_dynrange(Grid *g)
{
    const int S = g->stride;
    const float *cs = g->g[GL_Cs];
    const float expand = param(0), start = param(1), expo = param(2);
    for (int i = 0; i < g->n; i++) {
        float r = cs[i], gg = cs[S + i], b = cs[2 * S + i];
        if (expand > 1) {
            float lum = 0.3f * r + 0.59f * gg + 0.11f * b;
            if (lum > start) {
                lum = (lum - start) / (1.0f - start);
                float mixw = powf(lum, expo);
                r = r * (1 - mixw) + r * expand * mixw;
                gg = gg * (1 - mixw) + gg * expand * mixw;
                b = b * (1 - mixw) + b * expand * mixw;
            }
        }
        g->ci[i] = r, g->ci[S + i] = gg, g->ci[2 * S + i] = b;
    }
}

static const char *src_marble =
    "surface marble(float Kd = 0.8; float scale = 2;)\n"
    "{\n"
    "    point PP = P * scale;\n"
    "    float sum = 0, freq = 1, i;\n"
    "    for (i = 0; i < 6; i += 1) {\n"
    "        sum += abs(0.5 - noise(PP * freq)) / freq;\n"
    "        freq *= 2;\n"
    "    }\n"
    "    float m = 0.5 + 0.5 * sin(xcomp(PP) * 4 + sum * 8);\n"
    "    color c = mix(color(0.9, 0.85, 0.8), color(0.3, 0.25, 0.35), m);\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    Ci = c * (0.2 + Kd * abs(normalize(I) . Nf));\n"
    "}\n";

static void native_marble(Grid *g)
{
    const int S = g->stride;
    const float *P = g->g[GL_P], *N = g->g[GL_N], *Ng = g->g[GL_Ng], *I = g->g[GL_I];
    const float Kd = param(3), scale = param(2);
    for (int k = 0; k < g->n; k++) {
        float px = P[k] * scale, py = P[S + k] * scale, pz = P[2 * S + k] * scale;
        float sum = 0, freq = 1;
        for (int o = 0; o < 6; o++) {
            sum += fabsf(0.5f - vm_noise_p(px * freq, py * freq, pz * freq)) / freq;
            freq *= 2;
        }
        float m = 0.5f + 0.5f * sinf(px * 4 + sum * 8);
        float c[3] = {0.9f * (1 - m) + 0.3f * m, 0.85f * (1 - m) + 0.25f * m,
                      0.8f * (1 - m) + 0.35f * m};
        float nx = N[k], ny = N[S + k], nz = N[2 * S + k];
        float nl = sqrtf(nx * nx + ny * ny + nz * nz);
        nl = nl > 0 ? 1 / nl : 0;
        nx *= nl, ny *= nl, nz *= nl;
        float ix = I[k], iy = I[S + k], iz = I[2 * S + k];
        if (ix * Ng[k] + iy * Ng[S + k] + iz * Ng[2 * S + k] >= 0)   /* faceforward: Ng's view */
            nx = -nx, ny = -ny, nz = -nz;
        float il = sqrtf(ix * ix + iy * iy + iz * iz);
        il = il > 0 ? 1 / il : 0;
        float d = fabsf(ix * il * nx + iy * il * ny + iz * il * nz);
        for (int c3 = 0; c3 < 3; c3++)
            g->ci[c3 * S + k] = c[c3] * (0.2f + Kd * d);
    }
}

static const char *src_bentdecode =
    "surface bentdecode(float ambOcclDensity = 1; string environmentSpace = \"env\";)\n"
    "{\n"
    "    vector IN = normalize(I);\n"
    "    normal NN = normalize(N);\n"
    "    normal bentNormal = normalize(ntransform(\"object\", faceforward(NN, IN)));\n"
    "    float ambOccAmt = mix(1, s, ambOcclDensity);\n"
    "    color ambBendNormColor = Cs;\n"
    "    normal addNormal = -1 + 2 * (normal ambBendNormColor);\n"
    "    bentNormal = normalize(bentNormal + addNormal);\n"
    "    vector R = vtransform(\"object\", environmentSpace, bentNormal);\n"
    "    R = normalize(R);\n"
    "    Ci = ambOccAmt * (color R);\n"
    "}\n";

static void normalize3(float *x, float *y, float *z)
{
    float l = sqrtf(*x * *x + *y * *y + *z * *z);
    float il = l > 0 ? 1 / l : 0;
    *x *= il, *y *= il, *z *= il;
}

static void native_bentdecode(Grid *g)
{
    const int S = g->stride;
    const float *N = g->g[GL_N], *Ng = g->g[GL_Ng], *I = g->g[GL_I], *s = g->g[GL_s];
    const float *cs = g->g[GL_Cs];
    float c2o[4][4], o2e[4][4], obj[4][4], env[4][4], inv[4][4];
    space_to_camera("object", obj);
    space_to_camera("env", env);
    rigid_inverse(obj, inv);
    memcpy(c2o, inv, sizeof c2o);   /* camera -> object; rigid: normals alike */
    rigid_inverse(env, inv);
    mat_mul(obj, inv, o2e);          /* object -> env */
    for (int k = 0; k < g->n; k++) {
        float ix = I[k], iy = I[S + k], iz = I[2 * S + k];
        normalize3(&ix, &iy, &iz);
        float nx = N[k], ny = N[S + k], nz = N[2 * S + k];
        normalize3(&nx, &ny, &nz);
        if (ix * Ng[k] + iy * Ng[S + k] + iz * Ng[2 * S + k] >= 0)
            nx = -nx, ny = -ny, nz = -nz;
        float bx = nx * c2o[0][0] + ny * c2o[1][0] + nz * c2o[2][0];
        float by = nx * c2o[0][1] + ny * c2o[1][1] + nz * c2o[2][1];
        float bz = nx * c2o[0][2] + ny * c2o[1][2] + nz * c2o[2][2];
        normalize3(&bx, &by, &bz);
        float occ = 1 * (1 - 1.0f) + s[k] * 1.0f;
        bx += -1 + 2 * cs[k], by += -1 + 2 * cs[S + k], bz += -1 + 2 * cs[2 * S + k];
        normalize3(&bx, &by, &bz);
        float rx = bx * o2e[0][0] + by * o2e[1][0] + bz * o2e[2][0];
        float ry = bx * o2e[0][1] + by * o2e[1][1] + bz * o2e[2][1];
        float rz = bx * o2e[0][2] + by * o2e[1][2] + bz * o2e[2][2];
        normalize3(&rx, &ry, &rz);
        g->ci[k] = occ * rx, g->ci[S + k] = occ * ry, g->ci[2 * S + k] = occ * rz;
    }
}

static const char *src_plastic =
    "surface plastic(float Ka = 1; float Kd = 0.5; float Ks = 0.5; float roughness = 0.1;\n"
    "                color specularcolor = 1;)\n"
    "{\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    vector V = -normalize(I);\n"
    "    Oi = Os;\n"
    "    Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf))\n"
    "               + specularcolor * Ks * specular(Nf, V, roughness));\n"
    "}\n";

static const char *src_pointlight =
    "light pointlight(float intensity = 1; color lightcolor = 1;\n"
    "                 point from = point \"shader\" (0, 0, 0);)\n"
    "{\n"
    "    illuminate(from)\n"
    "        Cl = intensity * lightcolor / (L . L);\n"
    "}\n";

/* The two lights: position (current space) and intensity. */
static volatile float light_values[2][4] = {{-3, 3, -2, 12}, {4, 1, -1, 6}};

static void native_plastic(Grid *g)
{
    const int S = g->stride;
    const float Ka = 1, Kd = param(1), Ks = param(1), rough = 1.0f / param(2) / 5.0f;
    (void)Ka;   /* no ambient light: ambient() is 0 */
    float lp[2][3], li[2];
    for (int l = 0; l < 2; l++) {
        for (int k = 0; k < 3; k++)
            lp[l][k] = light_values[l][k];
        li[l] = light_values[l][3];
    }
    const float inv_rough = 8.0f / rough;   /* specular()'s exponent, as the renderers */
    const float *P = g->g[GL_P], *N = g->g[GL_N], *Ng = g->g[GL_Ng], *I = g->g[GL_I];
    const float *cs = g->g[GL_Cs], *os = g->g[GL_Os];
    for (int i = 0; i < g->n; i++) {
        float nx = N[i], ny = N[S + i], nz = N[2 * S + i];
        float ix = I[i], iy = I[S + i], iz = I[2 * S + i];
        float nl = sqrtf(nx * nx + ny * ny + nz * nz);
        if (nl > 0)
            nx /= nl, ny /= nl, nz /= nl;
        if (ix * Ng[i] + iy * Ng[S + i] + iz * Ng[2 * S + i] >= 0)
            nx = -nx, ny = -ny, nz = -nz;
        float il = sqrtf(ix * ix + iy * iy + iz * iz);
        float vx = -ix / il, vy = -iy / il, vz = -iz / il;
        float diff = 0, spec = 0;
        for (int l = 0; l < 2; l++) {
            float lx = lp[l][0] - P[i], ly = lp[l][1] - P[S + i], lz = lp[l][2] - P[2 * S + i];
            float d2 = lx * lx + ly * ly + lz * lz;
            if (lx * nx + ly * ny + lz * nz < 0)
                continue;
            float cl = li[l] / d2, ll = sqrtf(d2);
            lx /= ll, ly /= ll, lz /= ll;
            diff += cl * (lx * nx + ly * ny + lz * nz);
            float hx = lx + vx, hy = ly + vy, hz = lz + vz;
            float hl = sqrtf(hx * hx + hy * hy + hz * hz);
            float d = hl > 0 ? (nx * hx + ny * hy + nz * hz) / hl : 0;
            d = d > 0 ? d : 0;
            spec += cl * (d >= 1 ? 1 : powf(d, inv_rough));
        }
        for (int c = 0; c < 3; c++)
            g->ci[c * S + i] = os[c * S + i] * (cs[c * S + i] * Kd * diff + Ks * spec);
    }
}

typedef struct {
    const char *name, *src;
    void (*native)(Grid *g);
} Case;

static const Case cases[] = {
    {"dynrange", NULL, native_dynrange},
    {"marble", NULL, native_marble},
    {"bentdecode", NULL, native_bentdecode},
    {"plastic", NULL, native_plastic},
};

/* ---- the harness -------------------------------------------------------- */

static uint32_t rng = 12345;
static float frand(void)
{
    rng = rng * 1664525u + 1013904223u;
    return (float)(rng >> 8) * (1.0f / 16777216.0f);
}

static void grid_make(Grid *g, int n)
{
    memset(g, 0, sizeof *g);
    g->n = n;
    g->stride = vm_pad(n);
    int S = g->stride;
    for (int k = 0; k < GL_COUNT; k++) {
        int comps = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)k)));
        g->g[k] = vm_alloc_floats((size_t)comps * (size_t)S);
    }
    g->ci = vm_alloc_floats(3 * (size_t)S);
    rng = 12345;
    for (int i = 0; i < n; i++) {
        for (int c = 0; c < 3; c++) {
            g->g[GL_P][c * S + i] = 2 * frand() - 1;
            g->g[GL_N][c * S + i] = g->g[GL_Ng][c * S + i] = 2 * frand() - 1;
            g->g[GL_Cs][c * S + i] = 1.2f * frand();
            g->g[GL_Os][c * S + i] = 1;
        }
        g->g[GL_I][i] = g->g[GL_P][i];
        g->g[GL_I][S + i] = g->g[GL_P][S + i];
        g->g[GL_I][2 * S + i] = g->g[GL_P][2 * S + i] + 5;
        g->g[GL_s][i] = g->g[GL_u][i] = frand();
        g->g[GL_t][i] = g->g[GL_v][i] = frand();
    }
}

static void grid_free(Grid *g)
{
    for (int k = 0; k < GL_COUNT; k++)
        vm_free(g->g[k]);
    vm_free(g->ci);
}

/* Seconds per run of fn: a repetition of >= 4 ms of CPU time, the clock
 * read once per batch of >= 0.5 ms of runs (a read of the thread's clock is
 * a system call, as long as a whole native run on a 16-point grid). */
typedef void (*RunFn)(void *ctx);
static double rep_time(RunFn fn, void *ctx)
{
    double t0 = cpu_now();
    for (int k = 0; k < 16; k++)
        fn(ctx);
    double once = (cpu_now() - t0) / 16;
    long batch = once > 0 ? (long)(5e-4 / once) + 1 : 1000, iters = 0;
    double t;
    t0 = cpu_now();
    do {
        for (long k = 0; k < batch; k++)
            fn(ctx);
        iters += batch;
        t = cpu_now() - t0;
    } while (t < 0.004);
    return t / (double)iters;
}

/* The best per-run times of a and b over REPS repetitions of each, taken
 * in turn (a, b, a, b, ...) so that a change of load or clock speed
 * during the measurement falls on both sides alike. side: 1 times only a,
 * 2 only b, 0 both. */
#define REPS 25
static void best_times(RunFn a, RunFn b, void *ctx, int side, double *ta, double *tb)
{
    *ta = *tb = 1e30;
    for (int rep = 0; rep < REPS; rep++) {
        if (side != 2) {
            double t = rep_time(a, ctx);
            *ta = t < *ta ? t : *ta;
        }
        if (side != 1) {
            double t = rep_time(b, ctx);
            *tb = t < *tb ? t : *tb;
        }
    }
}

typedef struct {
    VmExec *e;
    VmInstance *inst;
    VmGrid vg;
    Grid *g;
    const Case *c;
} Ctx;

static void run_vm(void *p)
{
    Ctx *x = p;
    vm_run(x->e, x->inst, &x->vg);
}

static void run_native(void *p)
{
    Ctx *x = p;
    x->c->native(x->g);
}

static VmShader *compile(const char *name, const char *src)
{
    Slc c;
    slc_init(&c);
    c.opt_level = 2;
    int count = 0;
    SloShader **sh = slc_compile_source(&c, name, src, &count);
    slc_free(&c);
    if (!sh || count != 1) {
        fprintf(stderr, "vm_bench: cannot compile %s\n", name);
        exit(1);
    }
    char err[256];
    VmShader *s = vm_shader_from_slo(sh[0], err, sizeof err);
    sl_free(sh);
    if (!s) {
        fprintf(stderr, "vm_bench: %s\n", err);
        exit(1);
    }
    return s;
}

int main(int argc, char **argv)
{
    static const int sizes[] = {16, 64, 256, 1024, 4096};
    const char *srcs[] = {src_dynrange, src_marble, src_bentdecode, src_plastic};
    VmServices svc = {.diag = host_diag, .space = host_space};
    double worst256 = 0, worst16 = 0;
    int side = argc > 3 ? (!strcmp(argv[3], "vm") ? 1 : !strcmp(argv[3], "native") ? 2 : 0) : 0;
    printf("%-11s %6s %12s %12s %7s %10s\n", "shader", "points", "vm ns/pt", "native ns/pt",
           "ratio", "max |diff|");
    for (size_t ci = 0; ci < sizeof cases / sizeof *cases; ci++) {
        if (argc > 1 && strcmp(argv[1], cases[ci].name) != 0)
            continue;           /* "vm_bench NAME" measures one case */
        VmShader *sh = compile(cases[ci].name, srcs[ci]);
        VmInstance *inst = vm_instance_new(sh);
        VmExec *e = vm_exec_new(&svc, NULL);
        VmLights *lights = vm_lights_new(&svc, NULL);
        VmShader *lsh = compile("pointlight", src_pointlight);
        VmInstance *linst[2];
        VmLightDef defs[2];
        for (int l = 0; l < 2; l++) {
            char err[128];
            float from[3] = {light_values[l][0], light_values[l][1], light_values[l][2]};
            float in = light_values[l][3];
            linst[l] = vm_instance_new(lsh);
            if (vm_instance_set(linst[l], "from", SLT_POINT, from, 3, NULL, err, sizeof err) ||
                vm_instance_set(linst[l], "intensity", SLT_FLOAT, &in, 1, NULL, err, sizeof err)) {
                fprintf(stderr, "vm_bench: %s\n", err);
                return 1;
            }
            memset(&defs[l], 0, sizeof defs[l]);
            defs[l].inst = linst[l];
            for (int k = 0; k < 4; k++)
                defs[l].shader_to_current[k][k] = defs[l].current_to_shader[k][k] = 1;
        }
        if (!strcmp(cases[ci].name, "plastic")) {
            float r = 0.1f;
            char err[128];
            vm_instance_set(inst, "roughness", SLT_FLOAT, &r, 1, NULL, err, sizeof err);
            vm_exec_set_lights(e, lights);
            vm_lights_bind(lights, defs, 2);
        }
        for (size_t si = 0; si < sizeof sizes / sizeof *sizes; si++) {
            if (argc > 2 && atoi(argv[2]) != sizes[si])
                continue;       /* "vm_bench NAME POINTS": one size (for profiling) */
            Grid g;
            grid_make(&g, sizes[si]);
            Ctx x = {e, inst, {0}, &g, &cases[ci]};
            x.vg.n = g.n;
            x.vg.stride = g.stride;
            x.vg.nu = g.n;
            x.vg.nv = 1;
            x.vg.seed = 7;
            memcpy(x.vg.g, g.g, sizeof g.g);
            double tv, tn;
            best_times(run_vm, run_native, &x, side, &tv, &tn);
            if (side) {
                run_vm(&x);     /* both results, for the check below */
                run_native(&x);
            }
            float diff = 0;
            const float *vci = g.g[GL_Ci];
            for (int c = 0; c < 3; c++)
                for (int i = 0; i < g.n; i++) {
                    float d = fabsf(vci[c * g.stride + i] - g.ci[c * g.stride + i]);
                    diff = d > diff ? d : diff;
                }
            double ratio = tv / tn;
            printf("%-11s %6d %12.1f %12.1f %7.2f %10.2g\n", cases[ci].name, g.n, tv * 1e9 / g.n,
                   tn * 1e9 / g.n, ratio, diff);
            if (g.n == 256 && ratio > worst256)
                worst256 = ratio;
            if (g.n == 16 && ratio > worst16)
                worst16 = ratio;
            grid_free(&g);
            if (!(diff <= 1e-3f)) {  /* a ratio of two different computations means nothing */
                fprintf(stderr, "vm_bench: %s: the VM and the native code disagree by %g\n",
                        cases[ci].name, (double)diff);
                return 1;
            }
        }
        vm_exec_free(e);
        vm_lights_free(lights);
        for (int l = 0; l < 2; l++)
            vm_instance_free(linst[l]);
        vm_shader_free(lsh);
        vm_instance_free(inst);
        vm_shader_free(sh);
    }
    printf("vm/native worst ratio at 16: %.2f\n", worst16);
    printf("vm/native worst ratio at 256: %.2f\n", worst256);
    return 0;
}
