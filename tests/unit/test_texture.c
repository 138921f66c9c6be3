/* test_texture.c: texture(), environment() of a map, shadow() and
 * textureinfo() from the kernel through the renderer's texture service
 * (render/texture.c) and the OIIO bridge, on tiny images written here:
 * an 8x8 RGBA "position" map (R = column, G = row, B = 1 on a checker,
 * A = 100 + column), a 16x8 lat-long map (R = column, G = row) and an 8x8
 * depth map with identity matrices (left half at depth 1, right half far).
 * Kernels are called as the VM calls a wide row: n lanes, varying slabs,
 * optionally a grid topology. Values at texel centres with a point
 * footprint are exact for the box (bilinear) filter: tolerance 1e-4. */
#include <stdlib.h>
#include <unistd.h>
#include "check.h"
#include "../../render/display.h"
#include "../../render/oiio_bridge.h"
#include "../../render/texture.h"
#include "../../vm/kernels.h"

static char dir_[64];

static const char *path_of(const char *name)
{
    static char buf[4][256];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir_, name);
    return buf[k];
}

/* ---- the host ---------------------------------------------------------- */

typedef struct {
    TexThread *tt;
    int nwarn;
    char last[512];
    int rotate;               /* current -> world: 90 degrees about z */
} Host;

static void h_diag(void *h, VmDiagLevel l, const char *f, int line, const char *m)
{
    Host *host = h;
    host->nwarn++;
    snprintf(host->last, sizeof host->last, "%s", m);
}

static int h_texture(void *h, const VmTexBatch *b, float *const out[3], char *err, size_t len)
{
    return tex_lookup(((Host *)h)->tt, b, out, err, len);
}

static int h_info(void *h, const char *name, const char *data, float *vals, int max)
{
    return tex_info(((Host *)h)->tt, name, data, vals, max);
}

static int h_space(void *h, const char *from, const char *to, float m[4][4])
{
    memset(m, 0, 16 * sizeof(float));
    for (int k = 0; k < 4; k++)
        m[k][k] = 1.0f;
    if (((Host *)h)->rotate) {
        /* (x, y, z) -> (-y, x, z) as row vectors */
        m[0][0] = 0, m[0][1] = 1;
        m[1][0] = -1, m[1][1] = 0;
    }
    return 0;
}

static void h_trace(void *h, const VmRayBatch *r, VmRayHits *o)
{
    for (int i = 0; i < r->n; i++)
        if (r->mask[i])
            o->dist[i] = r->dir[2][i] > 0 ? 1.0f : VM_RAY_MISS;
}

static VmServices svc_ = {.diag = h_diag, .texture = h_texture, .textureinfo = h_info,
                          .space = h_space, .rayhittest = h_trace};

/* ---- a wide call ------------------------------------------------------- */

/* An argument: a string, or ncomp floats, uniform (n_vals == ncomp) or per
 * lane (component-major, ncomp * n). */
typedef struct {
    const char *s;
    int ncomp;
    const float *v;
    int per_lane;
} WArg;

#define WS(str) ((WArg){(str), 0, NULL, 0})
#define WF(x) ((WArg){NULL, 1, (const float[]){(x)}, 0})
#define WV(x, y, z) ((WArg){NULL, 3, (const float[]){(x), (y), (z)}, 0})
#define WL(nc, arr) ((WArg){NULL, (nc), (arr), 1})

/* Runs row `key` over n lanes (grid nu x nv when nu > 0) with the given
 * arguments; res gets ncomp * n floats, component-major. Returns the
 * warnings reported. mask NULL: all on. */
static int wide(Host *host, const char *key, int n, int nu, int nv, const WArg *args, int nargs,
                float *res, const int *mask)
{
    int row = sl_builtin_find_key(key);
    if (row < 0) {
        printf("  no row '%s'\n", key);
        return -1;
    }
    int stride = vm_pad(n), before = host->nwarn;
    int rc = sl_kind_floats(sl_type_kind(sl_type_from_code(sl_builtins[row].sig[0])));
    static const SloShader slo;
    int32_t *m = (int32_t *)vm_alloc_floats((size_t)stride);
    for (int i = 0; i < n; i++)
        m[i] = !mask || mask[i] ? -1 : 0;
    VmSlab slabs[32];
    float *mem[32] = {0};
    for (int a = 0; a < nargs; a++) {
        if (args[a].s || !args[a].ncomp) {
            slabs[a] = (VmSlab){NULL, 1, 0, 0, args[a].s};
            continue;
        }
        int nc = args[a].ncomp;
        mem[a] = vm_alloc_floats((size_t)nc * (size_t)stride);
        for (int k = 0; k < nc; k++)
            for (int i = 0; i < n; i++)
                mem[a][k * stride + i] = args[a].per_lane ? args[a].v[k * n + i] : args[a].v[k];
        slabs[a] = (VmSlab){mem[a], stride, 1, nc, NULL};
    }
    float *out = vm_alloc_floats((size_t)(rc ? rc : 1) * (size_t)stride);
    float *scratch = vm_alloc_floats((size_t)VM_KERNEL_SCRATCH * (size_t)stride);
    unsigned char *bytes = (unsigned char *)vm_alloc_floats((size_t)stride);
    VmGrid grid;
    memset(&grid, 0, sizeof grid);
    grid.n = n;
    grid.stride = stride;
    grid.nu = nu;
    grid.nv = nv;
    float *P = vm_alloc_floats(3 * (size_t)stride);
    grid.g[GL_P] = P;
    int warned = 0;
    VmText text = {0};
    SlArena arena = {0};
    VmCall c = {.n = n, .stride = stride, .mask = m, .all_on = !mask, .args = slabs,
                .nargs = nargs, .row = row, .warned = &warned, .grid = &grid, .svc = &svc_,
                .host = host, .slo = &slo, .scratch = scratch, .bytes = bytes, .text = &text,
                .arena = &arena};
    c.res = (VmSlab){out, stride, 1, rc, NULL};
    vm_kernels[row](&c);
    /* the same site again: its warning is not repeated */
    vm_kernels[row](&c);
    for (int k = 0; k < rc; k++)
        for (int i = 0; i < n; i++)
            res[k * n + i] = out[k * stride + i];
    for (int a = 0; a < nargs; a++)
        vm_free(mem[a]);
    vm_free(out), vm_free(scratch), vm_free(bytes), vm_free(m), vm_free(P);
    sl_arena_free(&arena);
    SL_BUF_FREE(text);
    return host->nwarn - before;
}

/* ---- the images -------------------------------------------------------- */

static int write_maps(TexSystem *ts)
{
    char err[512];
    float px[8 * 8 * 4], env[16 * 8 * 3], depth[8 * 8];
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            float *p = px + (j * 8 + i) * 4;
            p[0] = (float)i, p[1] = (float)j, p[2] = (float)((i + j) & 1), p[3] = 100.0f + (float)i;
            depth[j * 8 + i] = i < 4 ? 1.0f : 1000.0f;
        }
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 16; i++) {
            float *p = env + (j * 16 + i) * 3;
            p[0] = (float)i, p[1] = (float)j, p[2] = 0.0f;
        }
    if (display_write_exr(path_of("pos.exr"), 8, 8, 4, px, 0, 0, err, sizeof err) < 0 ||
        display_write_exr(path_of("env.exr"), 16, 8, 3, env, 0, 0, err, sizeof err) < 0) {
        printf("  %s\n", err);
        return -1;
    }
    static const float ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const char *const z[1] = {"Z"};
    if (tex_write_image(ts, path_of("shadow.exr"), 8, 8, 1, depth, z, ident, ident, err,
                        sizeof err) < 0) {
        printf("  %s\n", err);
        return -1;
    }
    FILE *f = fopen(path_of("bad.exr"), "wb");
    if (f) {
        fputs("v/1\001 this is not an image", f);
        fclose(f);
    }
    return 0;
}

static TexSystem *sys_;
static Host host_;

/* ---- texture ----------------------------------------------------------- */

TEST(bridge_loads_at_first_lookup_only)
{
    TexSystem *ts = tex_system_new(NULL);
    Host h = {tex_thread_new(ts), 0, "", 0};
    CHECK(!tex_system_loaded(ts));
    float r[1];
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f / 8), WF(0.5f / 8)};
    CHECK(wide(&h, "texture f(sf*)", 1, 0, 0, a, 4, r, NULL) == 0);
    CHECK(tex_system_loaded(ts));
    tex_thread_free(h.tt);
    tex_system_free(ts);
}

/* A map rewritten between two renders (two systems) is read afresh: a
 * shadow pass may make a file the next pass reads. */
TEST(next_system_sees_a_rewritten_map)
{
    char err[256];
    float px[4 * 3], r[1];
    for (int round = 1; round <= 2; round++) {
        for (int k = 0; k < 12; k++)
            px[k] = (float)round;
        CHECK(display_write_exr(path_of("re.exr"), 2, 2, 3, px, 0, 0, err, sizeof err) == 0);
        TexSystem *ts = tex_system_new(NULL);
        Host h = {tex_thread_new(ts), 0, "", 0};
        WArg a[] = {WS(path_of("re.exr")), WF(0), WF(0.5f), WF(0.5f)};
        wide(&h, "texture f(sf*)", 1, 0, 0, a, 4, r, NULL);
        CHECK_NEAR(r[0], round, 1e-6);
        tex_thread_free(h.tt);
        tex_system_free(ts);
    }
}

/* Texel (i, j) at s = (i + .5)/8, t = (j + .5)/8: t = 0 is the top row. */
TEST(texel_centres_exact)
{
    enum { N = 64 };
    float s[N], t[N], res[3 * N];
    for (int k = 0; k < N; k++)
        s[k] = ((float)(k % 8) + 0.5f) / 8.0f, t[k] = ((float)(k / 8) + 0.5f) / 8.0f;
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WL(1, s), WL(1, t)};
    CHECK(wide(&host_, "texture c(sf*)", N, 0, 0, a, 4, res, NULL) == 0);
    for (int k = 0; k < N; k++) {
        CHECK_NEAR(res[k], k % 8, 1e-4);
        CHECK_NEAR(res[N + k], k / 8, 1e-4);
        CHECK_NEAR(res[2 * N + k], ((k % 8) + (k / 8)) & 1, 1e-4);
    }
}

/* name[1] arrives as channel 1: float texture gives G; channel 3 the
 * alpha; a colour from channel 1 is G, B, A; channels past the end fill. */
TEST(channel_selection_and_fill)
{
    float s[1] = {(2 + 0.5f) / 8}, t[1] = {(5 + 0.5f) / 8}, r[3];
    WArg a[] = {WS(path_of("pos.exr")), WF(1), WL(1, s), WL(1, t), WS("fill"), WF(-7)};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL) == 0);
    CHECK_NEAR(r[0], 5, 1e-4);
    a[1] = WF(3);
    wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL);
    CHECK_NEAR(r[0], 102, 1e-3);
    a[1] = WF(1);
    wide(&host_, "texture c(sf*)", 1, 0, 0, a, 6, r, NULL);
    CHECK_NEAR(r[0], 5, 1e-4);
    CHECK_NEAR(r[1], 1, 1e-4);
    CHECK_NEAR(r[2], 102, 1e-3);
    a[1] = WF(3);
    wide(&host_, "texture c(sf*)", 1, 0, 0, a, 6, r, NULL);
    CHECK_NEAR(r[0], 102, 1e-3);
    CHECK_NEAR(r[1], -7, 1e-6);
    CHECK_NEAR(r[2], -7, 1e-6);
}

/* texture(name) reads the grid's s and t. */
TEST(default_coordinates_are_s_t)
{
    enum { N = 2 };
    float s[N] = {0.5f / 8, 7.5f / 8}, t[N] = {3.5f / 8, 0.5f / 8}, r[3 * N];
    float *gs = vm_alloc_floats(16), *gt = vm_alloc_floats(16);
    memcpy(gs, s, sizeof s), memcpy(gt, t, sizeof t);
    /* run by hand: the wide() helper has no s, t globals, so go through a
     * one-off grid */
    int row = sl_builtin_find_key("texture c(sf*)");
    static const SloShader slo;
    int32_t *m = (int32_t *)vm_alloc_floats(16);
    m[0] = m[1] = -1;
    float *out = vm_alloc_floats(48), *scratch = vm_alloc_floats(16 * VM_KERNEL_SCRATCH);
    unsigned char *bytes = (unsigned char *)vm_alloc_floats(16);
    float *chan = vm_alloc_floats(16);
    VmSlab slabs[2] = {{NULL, 1, 0, 0, path_of("pos.exr")}, {chan, 16, 1, 1, NULL}};
    VmGrid grid;
    memset(&grid, 0, sizeof grid);
    grid.n = N, grid.stride = 16;
    grid.g[GL_s] = gs, grid.g[GL_t] = gt;
    int warned = 0;
    SlArena arena = {0};
    VmCall c = {.n = N, .stride = 16, .mask = m, .all_on = 1, .args = slabs, .nargs = 2,
                .row = row, .warned = &warned, .grid = &grid, .svc = &svc_, .host = &host_,
                .slo = &slo, .scratch = scratch, .bytes = bytes, .arena = &arena};
    c.res = (VmSlab){out, 16, 1, 3, NULL};
    vm_kernels[row](&c);
    CHECK_NEAR(out[0], 0, 1e-4);
    CHECK_NEAR(out[16], 3, 1e-4);
    CHECK_NEAR(out[1], 7, 1e-4);
    CHECK_NEAR(out[17], 0, 1e-4);
    (void)r;
    vm_free(gs), vm_free(gt), vm_free(m), vm_free(out), vm_free(scratch), vm_free(bytes);
    vm_free(chan);
    sl_arena_free(&arena);
}

/* On a grid with topology the footprint comes from the change of s, t
 * across it: a 2x2 grid two texels apart averages the checker (B) towards
 * 0.5, while the same points without topology are point lookups. "blur"
 * widens a point lookup the same way. */
TEST(footprint_from_grid_and_blur)
{
    enum { N = 4 };
    float s[N] = {2.5f / 8, 4.5f / 8, 2.5f / 8, 4.5f / 8};
    float t[N] = {2.5f / 8, 2.5f / 8, 4.5f / 8, 4.5f / 8}, pt[3 * N], fp[3 * N], bl[3 * N];
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WL(1, s), WL(1, t), WS("blur"), WF(0.5f)};
    wide(&host_, "texture c(sf*)", N, 0, 0, a, 4, pt, NULL);
    wide(&host_, "texture c(sf*)", N, 2, 2, a, 4, fp, NULL);
    wide(&host_, "texture c(sf*)", N, 0, 0, a, 6, bl, NULL);
    for (int k = 0; k < N; k++) {
        CHECK_NEAR(pt[2 * N + k], 0, 1e-4);     /* (i + j) even at every corner */
        CHECK(fp[2 * N + k] > 0.2f && fp[2 * N + k] < 0.8f);
        CHECK(bl[2 * N + k] > 0.2f && bl[2 * N + k] < 0.8f);
    }
    /* "width" 0 shrinks the grid's footprint back to a point */
    WArg w[] = {WS(path_of("pos.exr")), WF(0), WL(1, s), WL(1, t), WS("width"), WF(0)};
    wide(&host_, "texture c(sf*)", N, 2, 2, w, 6, fp, NULL);
    for (int k = 0; k < N; k++)
        CHECK_NEAR(fp[2 * N + k], 0, 1e-4);
}

/* The four-corner form: a collapsed quadrilateral is a point lookup at
 * its centre; corners in RISpec order. */
TEST(four_corner_form)
{
    float c = 3.5f / 8, d = 4.5f / 8, r[3];
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WF(c), WF(d), WF(c), WF(d),
                WF(c), WF(d), WF(c), WF(d)};
    CHECK(wide(&host_, "texture c(sf*)", 1, 0, 0, a, 10, r, NULL) == 0);
    CHECK_NEAR(r[0], 3, 1e-4);
    CHECK_NEAR(r[1], 4, 1e-4);
    /* the quad (3,4)-(4,4)-(3,5)-(4,5) in texel centres: the mean of four */
    float s0 = 3.5f / 8, s1 = 4.5f / 8, t0 = 4.5f / 8, t1 = 5.5f / 8;
    WArg q[] = {WS(path_of("pos.exr")), WF(0), WF(s0), WF(t0), WF(s1), WF(t0),
                WF(s0), WF(t1), WF(s1), WF(t1)};
    wide(&host_, "texture c(sf*)", 1, 0, 0, q, 10, r, NULL);
    CHECK_NEAR(r[0], 3.5, 1e-3);
    CHECK_NEAR(r[1], 4.5, 1e-3);
}

/* "gaussian" (bicubic) reproduces the linear ramp R = column inside the
 * map; "closest" snaps to the texel. */
TEST(filters)
{
    float s[1] = {4.2f / 8}, t[1] = {4.0f / 8}, r[3];
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WL(1, s), WL(1, t), WS("filter"), WS("gaussian")};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL) == 0);
    CHECK_NEAR(r[0], 3.7, 1e-3);
    a[5] = WS("box");
    wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL);
    CHECK_NEAR(r[0], 3.7, 1e-4);
    a[5] = WS("closest");
    wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL);
    CHECK_NEAR(r[0], 4, 1e-4);
    a[5] = WS("sinc-of-doom");
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, a, 6, r, NULL) == 1);
    CHECK(strstr(host_.last, "unknown filter 'sinc-of-doom'") != NULL);
}

/* ---- failures ---------------------------------------------------------- */

TEST(missing_map_warns_once_and_fills)
{
    float r[3 * 4];
    WArg a[] = {WS(path_of("nosuch.exr")), WF(0), WF(0.5f), WF(0.5f), WS("fill"), WF(0.25f)};
    CHECK(wide(&host_, "texture c(sf*)", 4, 0, 0, a, 6, r, NULL) == 1);
    CHECK(strstr(host_.last, "texture: cannot read map '") != NULL);
    CHECK(strstr(host_.last, "nosuch.exr") != NULL);
    for (int k = 0; k < 12; k++)
        CHECK_NEAR(r[k], 0.25, 0);
    WArg b[] = {WS(path_of("bad.exr")), WF(0), WF(0.5f), WF(0.5f)};
    CHECK(wide(&host_, "texture f(sf*)", 4, 0, 0, b, 4, r, NULL) == 1);
    CHECK(strstr(host_.last, "bad.exr") != NULL);
    CHECK_NEAR(r[0], 0, 0);
    WArg e[] = {WS(path_of("nosuch.exr")), WF(0), WV(0, 0, 1)};
    CHECK(wide(&host_, "environment c(sf*)", 1, 0, 0, e, 3, r, NULL) == 1);
    CHECK_NEAR(r[0], 0, 0);
}

TEST(no_texture_service_fills)
{
    VmServices saved = svc_;
    svc_.texture = NULL;
    float r[3];
    WArg a[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f), WF(0.5f), WS("fill"), WF(2)};
    CHECK(wide(&host_, "texture c(sf*)", 1, 0, 0, a, 6, r, NULL) == 1);
    CHECK(strstr(host_.last, "no texture maps") != NULL);
    CHECK_NEAR(r[1], 2, 0);
    svc_ = saved;
}

TEST(bad_inputs_stay_finite)
{
    enum { N = 4 };
    float s[N] = {NAN, INFINITY, -1e30f, 0.5f}, t[N] = {0.5f, NAN, 1e30f, -INFINITY};
    float bl[N] = {NAN, 1e30f, -1, INFINITY}, r[3 * N];
    WArg a[] = {WS(path_of("pos.exr")), WF(NAN), WL(1, s), WL(1, t), WS("blur"), WL(1, bl),
                WS("width"), WF(INFINITY)};
    wide(&host_, "texture c(sf*)", N, 2, 2, a, 8, r, NULL);
    for (int k = 0; k < 3 * N; k++)
        CHECK(isfinite(r[k]));
    float d[3 * N] = {NAN, 0, 0, 0, INFINITY, 0, 0, 0, NAN, 0, 0, 1e30f};
    WArg e[] = {WS(path_of("env.exr")), WF(0), WL(3, d), WS("blur"), WL(1, bl)};
    wide(&host_, "environment c(sf*)", N, 2, 2, e, 5, r, NULL);
    for (int k = 0; k < 3 * N; k++)
        CHECK(isfinite(r[k]));
    WArg sh[] = {WS(path_of("shadow.exr")), WF(0), WL(3, d)};
    wide(&host_, "shadow f(sf*)", N, 2, 2, sh, 3, r, NULL);
    for (int k = 0; k < N; k++)
        CHECK(isfinite(r[k]) && r[k] >= 0 && r[k] <= 1);
    /* malformed argument lists warn and give 0 */
    WArg m1[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f)};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, m1, 3, r, NULL) == 1);
    CHECK_NEAR(r[0], 0, 0);
    WArg m2[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f), WF(0.5f), WF(3)};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, m2, 5, r, NULL) == 1);
    WArg m3[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f), WF(0.5f), WS("blur")};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, m3, 5, r, NULL) == 1);
    WArg m4[] = {WS(path_of("pos.exr")), WF(0), WF(0.5f), WF(0.5f), WS("frobnicate"), WF(1)};
    CHECK(wide(&host_, "texture f(sf*)", 1, 0, 0, m4, 6, r, NULL) == 1);
    CHECK(strstr(host_.last, "unknown optional parameter 'frobnicate'") != NULL);
}

/* ---- environment ------------------------------------------------------- */

/* The direction of lat-long texel (i, j) of a W x H map: longitude
 * 2pi (i + .5)/W - pi from +x towards +y (the edges are -x, the middle
 * +x, as PRMan, Pixie and Aqsis read such maps), colatitude
 * pi (j + .5)/H from +z. */
static void texel_dir(int i, int j, int W, int H, float d[3])
{
    double phi = 2 * M_PI * (i + 0.5) / W - M_PI, th = M_PI * (j + 0.5) / H;
    d[0] = (float)(sin(th) * cos(phi)), d[1] = (float)(sin(th) * sin(phi)), d[2] = (float)cos(th);
}

TEST(latlong_directions)
{
    enum { N = 128 };
    float d[3 * N], r[3 * N];
    for (int k = 0; k < N; k++) {
        float v[3];
        texel_dir(k % 16, k / 16, 16, 8, v);
        for (int c = 0; c < 3; c++)
            d[c * N + k] = 2.0f * v[c];    /* not unit: the lookup normalises */
    }
    WArg a[] = {WS(path_of("env.exr")), WF(0), WL(3, d)};
    CHECK(wide(&host_, "environment c(sf*)", N, 0, 0, a, 3, r, NULL) == 0);
    for (int k = 0; k < N; k++) {
        /* OIIO widens the filter along s in the two polar rows */
        int polar = k / 16 == 0 || k / 16 == 7;
        CHECK_NEAR(r[k], k % 16, polar ? 2.5 : 1e-3);
        CHECK_NEAR(r[N + k], k / 16, 1e-3);
    }
    /* +x just above the equator towards +y is column 8 (the middle), -x
     * towards -y column 0 (the left edge); +z is row 0 */
    float x[1], r1[3];
    WArg b[] = {WS(path_of("env.exr")), WF(0), WV(1, 0.05f, 0.2f), WS("filter"), WS("closest")};
    wide(&host_, "environment c(sf*)", 1, 0, 0, b, 5, r1, NULL);
    CHECK_NEAR(r1[0], 8, 1e-4);
    CHECK_NEAR(r1[1], 3, 1e-4);
    WArg bx[] = {WS(path_of("env.exr")), WF(0), WV(-1, -0.05f, 0.2f), WS("filter"), WS("closest")};
    wide(&host_, "environment c(sf*)", 1, 0, 0, bx, 5, r1, NULL);
    CHECK_NEAR(r1[0], 0, 1e-4);
    CHECK_NEAR(r1[1], 3, 1e-4);
    (void)x;
    WArg up[] = {WS(path_of("env.exr")), WF(1), WV(0.01f, 0.01f, 1), WS("filter"), WS("closest")};
    wide(&host_, "environment f(sf*)", 1, 0, 0, up, 5, r1, NULL);
    CHECK_NEAR(r1[0], 0, 1e-4);   /* channel 1: the row */
}

/* A direction indexes the map as given: the shader turns it into the
 * map's space, so a current space that is not world space changes nothing
 * (turned again, the texel would be the one of (-y, x, z)). */
TEST(environment_direction_as_given)
{
    float w[3], r[3];
    texel_dir(5, 2, 16, 8, w);
    host_.rotate = 1;
    WArg a[] = {WS(path_of("env.exr")), WF(0), WV(w[0], w[1], w[2])};
    wide(&host_, "environment c(sf*)", 1, 0, 0, a, 3, r, NULL);
    host_.rotate = 0;
    CHECK_NEAR(r[0], 5, 1e-3);
    CHECK_NEAR(r[1], 2, 1e-3);
}

/* "reflection" and "raytrace" still trace (the host's rays hit when they
 * head to +z); the colour form has no hit colours to give. */
TEST(reflection_is_traced)
{
    float r[1];
    WArg a[] = {WS("reflection"), WF(0), WV(0, 0, 1)};
    CHECK(wide(&host_, "environment f(sf*)", 1, 0, 0, a, 3, r, NULL) == 0);
    CHECK_NEAR(r[0], 1, 0);
    WArg b[] = {WS("raytrace"), WF(0), WV(0, 0, -1), WS("samples"), WF(4)};
    CHECK(wide(&host_, "environment f(sf*)", 1, 0, 0, b, 5, r, NULL) == 0);
    CHECK_NEAR(r[0], 0, 0);
    float c3[3];
    CHECK(wide(&host_, "environment c(sf*)", 1, 0, 0, a, 3, c3, NULL) == 1);
    CHECK_NEAR(c3[0], 0, 0);
}

/* environment(name, R1..R4): the centre of the four directions. */
TEST(environment_four_directions)
{
    float v[3], r[3];
    texel_dir(9, 6, 16, 8, v);
    WArg a[] = {WS(path_of("env.exr")), WF(0), WV(v[0], v[1], v[2]), WV(v[0], v[1], v[2]),
                WV(v[0], v[1], v[2]), WV(v[0], v[1], v[2])};
    CHECK(wide(&host_, "environment c(sf*)", 1, 0, 0, a, 6, r, NULL) == 0);
    CHECK_NEAR(r[0], 9, 1e-3);
    CHECK_NEAR(r[1], 6, 1e-3);
}

/* ---- shadow ------------------------------------------------------------ */

/* The depth map's matrices are identities: screen x, y = world x, y, depth
 * = world z; the occluder covers x < 0 at depth 1. */
TEST(shadow_depth_comparison)
{
    enum { N = 4 };
    float P[3 * N] = {-0.5f, 0.5f, -0.5f, -0.5f,   /* x */
                      0, 0, 0, 0,                   /* y */
                      5, 5, 0.5f, 1.0f};            /* z */
    float r[3 * N];
    WArg a[] = {WS(path_of("shadow.exr")), WF(0), WL(3, P)};
    CHECK(wide(&host_, "shadow f(sf*)", N, 0, 0, a, 3, r, NULL) == 0);
    CHECK_NEAR(r[0], 1, 0);     /* behind the occluder */
    CHECK_NEAR(r[1], 0, 0);     /* right half: nothing near */
    CHECK_NEAR(r[2], 0, 0);     /* in front of it */
    CHECK_NEAR(r[3], 0, 0);     /* on it: the bias keeps it lit */
    WArg b[] = {WS(path_of("shadow.exr")), WF(0), WL(3, P), WS("bias"), WF(-0.5f)};
    wide(&host_, "shadow c(sf*)", N, 0, 0, b, 5, r, NULL);
    CHECK_NEAR(r[3], 1, 0);
    CHECK_NEAR(r[N + 3], 1, 0);
    /* a blurred lookup on the edge x = 0 is partly in shadow */
    WArg c[] = {WS(path_of("shadow.exr")), WF(0), WV(0.0f, 0, 5), WS("blur"), WF(0.25f),
                WS("samples"), WF(64)};
    wide(&host_, "shadow f(sf*)", 1, 0, 0, c, 7, r, NULL);
    CHECK(r[0] > 0.3f && r[0] < 0.7f);
    /* a plain texture is not a shadow map */
    WArg d[] = {WS(path_of("pos.exr")), WF(0), WV(0, 0, 5)};
    CHECK(wide(&host_, "shadow f(sf*)", 1, 0, 0, d, 3, r, NULL) == 1);
    CHECK(strstr(host_.last, "not a shadow map") != NULL);
}

/* ---- textureinfo, make_texture ----------------------------------------- */

TEST(textureinfo_facts)
{
    float v[16], r[1];
    CHECK(tex_info(host_.tt, path_of("pos.exr"), "resolution", v, 16) == 2);
    CHECK_NEAR(v[0], 8, 0);
    CHECK(tex_info(host_.tt, path_of("env.exr"), "resolution", v, 16) == 2);
    CHECK_NEAR(v[0], 16, 0);
    CHECK_NEAR(v[1], 8, 0);
    CHECK(tex_info(host_.tt, path_of("nosuch.exr"), "resolution", v, 16) == -1);
    float out[1] = {-1};
    WArg a[] = {WS(path_of("pos.exr")), WS("channels"), WL(1, out)};
    int row = sl_builtin_find_key("textureinfo f(ssof)");
    CHECK(row >= 0);
    /* through the kernel: the output argument receives the value */
    static const SloShader slo;
    static const int32_t on = -1;
    int warned = 0;
    float res = 0, o = 0;
    VmSlab slabs[3] = {{NULL, 1, 0, 0, a[0].s}, {NULL, 1, 0, 0, "channels"}, {&o, 1, 0, 1, NULL}};
    VmGrid grid;
    memset(&grid, 0, sizeof grid);
    VmCall c = {.n = 1, .stride = 1, .mask = &on, .all_on = 1, .args = slabs, .nargs = 3,
                .row = row, .warned = &warned, .grid = &grid, .svc = &svc_, .host = &host_,
                .slo = &slo};
    c.res = (VmSlab){&res, 1, 0, 1, NULL};
    vm_kernels[row](&c);
    CHECK_NEAR(res, 1, 0);
    CHECK_NEAR(o, 4, 0);
    slabs[1].s = "viewingmatrix";
    o = -1;
    vm_kernels[row](&c);
    CHECK_NEAR(res, 0, 0);          /* a float cannot take a matrix */
    CHECK_NEAR(o, -1, 0);
    float m[16] = {0};
    int mrow = sl_builtin_find_key("textureinfo f(ssom)");
    VmSlab ms[3] = {{NULL, 1, 0, 0, path_of("shadow.exr")}, {NULL, 1, 0, 0, "projectionmatrix"},
                    {m, 1, 0, 16, NULL}};
    c.row = mrow, c.args = ms;
    vm_kernels[mrow](&c);
    CHECK_NEAR(res, 1, 0);
    CHECK_NEAR(m[0], 1, 0);
    CHECK_NEAR(m[5], 1, 0);
    CHECK_NEAR(m[1], 0, 0);
    (void)r;
}

/* A scanline EXR made into a tiled MIP-mapped .tx looks up the same. */
TEST(make_texture_round_trip)
{
    char err[512];
    CHECK(tex_make_texture(sys_, OIIO_MAKE_TEXTURE, path_of("pos.exr"), path_of("pos.tx"), "box",
                           NULL, NULL, err, sizeof err) == 0);
    float s[1] = {6.5f / 8}, t[1] = {1.5f / 8}, r[3];
    WArg a[] = {WS(path_of("pos.tx")), WF(0), WL(1, s), WL(1, t)};
    CHECK(wide(&host_, "texture c(sf*)", 1, 0, 0, a, 4, r, NULL) == 0);
    CHECK_NEAR(r[0], 6, 1e-3);
    CHECK_NEAR(r[1], 1, 1e-3);
    CHECK(tex_make_texture(sys_, OIIO_MAKE_TEXTURE, path_of("nosuch.exr"), path_of("x.tx"), NULL,
                           NULL, NULL, err, sizeof err) == -1);
    CHECK(strstr(err, "nosuch.exr") != NULL);
}

/* MakeLatLongEnvironment's conversion keeps the layout texel_dir reads, in either
 * output format (a maketx'd EXR declares its up axis; TIFF does not). */
TEST(make_latlong_keeps_convention)
{
    const char *outs[2] = {"env_ll.exr", "env_ll.tx"};
    for (int f = 0; f < 2; f++) {
        char err[512];
        CHECK(tex_make_texture(sys_, OIIO_MAKE_LATLONG, path_of("env.exr"), path_of(outs[f]), NULL,
                               NULL, NULL, err, sizeof err) == 0);
        float v[3], r[3];
        texel_dir(5, 2, 16, 8, v);
        WArg a[] = {WS(path_of(outs[f])), WF(0), WV(v[0], v[1], v[2])};
        CHECK(wide(&host_, "environment c(sf*)", 1, 0, 0, a, 3, r, NULL) == 0);
        CHECK_NEAR(r[0], 5, 1e-3);
        CHECK_NEAR(r[1], 2, 1e-3);
    }
}

int main(void)
{
    snprintf(dir_, sizeof dir_, "/tmp/sltexXXXXXX");
    if (!mkdtemp(dir_)) {
        printf("FAIL texture_setup (no temporary folder)\n");
        return 1;
    }
    sys_ = tex_system_new(NULL);
    host_.tt = tex_thread_new(sys_);
    svc_.diag = h_diag;
    if (write_maps(sys_) < 0) {
        printf("FAIL texture_setup (cannot write the maps)\n");
        return 1;
    }
    RUN(bridge_loads_at_first_lookup_only);
    RUN(next_system_sees_a_rewritten_map);
    RUN(texel_centres_exact);
    RUN(channel_selection_and_fill);
    RUN(default_coordinates_are_s_t);
    RUN(footprint_from_grid_and_blur);
    RUN(four_corner_form);
    RUN(filters);
    RUN(missing_map_warns_once_and_fills);
    RUN(no_texture_service_fills);
    RUN(bad_inputs_stay_finite);
    RUN(latlong_directions);
    RUN(environment_direction_as_given);
    RUN(reflection_is_traced);
    RUN(environment_four_directions);
    RUN(shadow_depth_comparison);
    RUN(textureinfo_facts);
    RUN(make_texture_round_trip);
    RUN(make_latlong_keeps_convention);
    tex_thread_free(host_.tt);
    tex_system_free(sys_);
    const char *names[] = {"pos.exr", "env.exr", "shadow.exr", "bad.exr", "pos.tx", "re.exr", "env_ll.exr", "env_ll.tx"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        unlink(path_of(names[i]));
    rmdir(dir_);
    CHECK_EXIT();
}
