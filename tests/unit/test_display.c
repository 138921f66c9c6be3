/* test_display.c: EXR written and read back (half and float, rgb and
 * rgba, channel order by name), the half conversion and quantisers,
 * non-finite values replaced, errors named, and the OIIO bridge left
 * unloaded by EXR, PNG and integer TIFF output. */
#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include "check.h"
#include "../../render/display.h"

static char tmpdir[64];

static const char *tmp_path(const char *name)
{
    static char buf[2][256];
    static int k;
    k ^= 1;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

/* A film whose every channel is distinct: r = x/w, g = y/h + 2, b = -(x+y),
 * a = 0.25 + small steps. */
static void make_film(Film *f, int w, int h)
{
    film_init(f, w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            float *p = f->rgba + ((size_t)y * w + x) * 4;
            p[0] = (float)x / w + 0.001f * y;
            p[1] = (float)y / h + 2.0f;
            p[2] = -(float)(x + y) * 0.37f;
            p[3] = 0.25f + 0.0078125f * (float)((x * 7 + y) % 64);
        }
}

static DisplaySpec spec_of(const char *name, const char *mode, int half)
{
    DisplaySpec d;
    memset(&d, 0, sizeof d);
    d.name = (char *)name;
    d.type = (char *)"file";
    d.mode = (char *)mode;
    d.exr_half = half;
    return d;
}

typedef struct {
    DisplayCtx d;
    FILE *out;
    char *buf;
    size_t len;
} Env;

static void env_init(Env *e)
{
    e->buf = NULL;
    e->len = 0;
    e->out = open_memstream(&e->buf, &e->len);
    display_init(&e->d, e->out);
}

static const char *env_text(Env *e)
{
    fflush(e->out);
    return e->buf ? e->buf : "";
}

static void env_free(Env *e)
{
    display_close(&e->d);
    fclose(e->out);
    free(e->buf);
}

static void roundtrip(int half, int rgba, int compress)
{
    Film f;
    make_film(&f, 37, 21);  /* odd sizes: a short last chunk */
    Env e;
    env_init(&e);
    DisplaySpec s = spec_of(tmp_path("rt.exr"), rgba ? "rgba" : "rgb", half);
    s.exr_uncompressed = !compress;
    CHECK(display_write(&e.d, &s, &f) == 0);
    CHECK(env_text(&e)[0] == 0);
    int w = 0, h = 0, nch = 0;
    float *px = NULL;
    char err[256];
    CHECK(display_read_exr(s.name, &w, &h, &nch, &px, err, sizeof err) == 0);
    CHECK(w == 37 && h == 21 && nch == (rgba ? 4 : 3));
    if (px && w == 37 && h == 21 && nch == (rgba ? 4 : 3)) {
        double maxerr = 0;
        for (int i = 0; i < w * h; i++)
            for (int c = 0; c < nch; c++) {
                float want = f.rgba[i * 4 + c], got = px[i * nch + c];
                double d = fabs((double)want - got);
                /* half: relative error at most 2^-11 */
                double tol = half ? fabs(want) * (1.0 / 2048) + 1e-7 : 0.0;
                if (d > tol && !check_failed_++)
                    printf("  pixel %d channel %d: wrote %.9g read %.9g\n", i, c, want, got);
                if (d > maxerr)
                    maxerr = d;
            }
        if (!half)
            CHECK(maxerr == 0);
    }
    sl_free(px);
    CHECK(!display_bridge_loaded(&e.d));
    env_free(&e);
    film_free(&f);
}

TEST(exr_float_rgba) { roundtrip(0, 1, 1); }
TEST(exr_float_rgb) { roundtrip(0, 0, 1); }
TEST(exr_half_rgba) { roundtrip(1, 1, 1); }
TEST(exr_half_rgb) { roundtrip(1, 0, 1); }
TEST(exr_uncompressed) { roundtrip(1, 1, 0); roundtrip(0, 0, 0); }

/* Distinct constant values per channel must come back in R G B A order
 * even though the file stores them A B G R. */
TEST(exr_channel_order)
{
    for (int half = 0; half <= 1; half++) {
        Film f;
        film_init(&f, 4, 3);
        for (int i = 0; i < 12; i++) {
            f.rgba[i * 4 + 0] = 0.125f;
            f.rgba[i * 4 + 1] = 0.5f;
            f.rgba[i * 4 + 2] = 2.0f;
            f.rgba[i * 4 + 3] = 0.75f;
        }
        Env e;
        env_init(&e);
        DisplaySpec s = spec_of(tmp_path("order.exr"), "rgba", half);
        CHECK(display_write(&e.d, &s, &f) == 0);
        int w, h, nch;
        float *px = NULL;
        char err[256];
        CHECK(display_read_exr(s.name, &w, &h, &nch, &px, err, sizeof err) == 0);
        if (px && nch == 4) {
            for (int i = 0; i < 12; i++) {
                CHECK(px[i * 4 + 0] == 0.125f);
                CHECK(px[i * 4 + 1] == 0.5f);
                CHECK(px[i * 4 + 2] == 2.0f);
                CHECK(px[i * 4 + 3] == 0.75f);
            }
        } else {
            CHECK(0);
        }
        sl_free(px);
        env_free(&e);
        film_free(&f);
    }
}

TEST(exr_nonfinite_replaced)
{
    Film f;
    film_init(&f, 2, 2);
    for (int i = 0; i < 16; i++)
        f.rgba[i] = 0.5f;
    f.rgba[0] = NAN;
    f.rgba[5] = INFINITY;
    f.rgba[10] = -INFINITY;
    f.rgba[3] = NAN;  /* alpha: dropped in rgb mode, so not counted */
    Env e;
    env_init(&e);
    DisplaySpec s = spec_of(tmp_path("nan.exr"), "rgb", 0);
    CHECK(display_write(&e.d, &s, &f) == 0);
    char want[320];
    snprintf(want, sizeof want, "%s: warning: 3 non-finite pixel values replaced by 0", s.name);
    CHECK(strstr(env_text(&e), want) != NULL);
    CHECK(e.d.nwarnings == 1);
    int w, h, nch;
    float *px = NULL;
    char err[256];
    CHECK(display_read_exr(s.name, &w, &h, &nch, &px, err, sizeof err) == 0);
    if (px) {
        for (int i = 0; i < w * h * nch; i++)
            CHECK(isfinite(px[i]));
        CHECK(px[0] == 0.0f && px[4] == 0.0f && px[8] == 0.0f && px[1] == 0.5f);
    }
    sl_free(px);
    env_free(&e);
    film_free(&f);
}

TEST(half_conversion)
{
    CHECK(display_float_to_half(0.0f) == 0x0000);
    CHECK(display_float_to_half(-0.0f) == 0x8000);
    CHECK(display_float_to_half(1.0f) == 0x3c00);
    CHECK(display_float_to_half(-2.0f) == 0xc000);
    CHECK(display_float_to_half(65504.0f) == 0x7bff);
    CHECK(display_float_to_half(1e9f) == 0x7bff);        /* clamped, never Inf */
    CHECK(display_float_to_half(INFINITY) == 0x7bff);
    CHECK(display_float_to_half(5.9604645e-8f) == 0x0001);  /* smallest subnormal */
    CHECK(display_float_to_half(6.1035156e-5f) == 0x0400);  /* smallest normal */
    CHECK(display_float_to_half(1.0f + 1.0f / 2048) == 0x3c00);      /* tie -> even */
    CHECK(display_float_to_half(1.0f + 3.0f / 2048) == 0x3c02);      /* tie -> even (up) */
    CHECK(display_float_to_half(1.0f + 1.5f / 2048) == 0x3c01);
    for (uint32_t h = 0; h < 0x7c00; h++) {
        float f = display_half_to_float((uint16_t)h);
        if (display_float_to_half(f) != h && !check_failed_++)
            printf("  half 0x%04x -> %g -> 0x%04x\n", h, f, display_float_to_half(f));
    }
    CHECK(display_half_to_float(0x3555) > 0.333f && display_half_to_float(0x3555) < 0.3334f);
}

TEST(quantize)
{
    CHECK(display_quantize8(-1.0f) == 0);
    CHECK(display_quantize8(NAN) == 0);
    CHECK(display_quantize8(2.0f) == 255);
    CHECK(display_quantize8(0.5f) == 128);
    CHECK(display_quantize8(1.0f / 255 * 0.49f) == 0);
    CHECK(display_quantize8(1.0f / 255 * 0.51f) == 1);
    CHECK(display_quantize16(1.0f) == 65535);
    CHECK(display_quantize16(0.5f) == 32768);
    CHECK(display_quantize16(1.0f / 65535 * 3.4f) == 3);
}

TEST(display_errors)
{
    Film f;
    make_film(&f, 4, 4);
    Env e;
    env_init(&e);
    DisplaySpec s = spec_of("/nonexistent-dir/x.exr", "rgb", 1);
    CHECK(display_write(&e.d, &s, &f) == -1);
    CHECK(strstr(env_text(&e), "/nonexistent-dir/x.exr: error: cannot write image") != NULL);
    /* A missing bridge is an error naming the file where a float TIFF
     * needs it; an 8-bit PNG does not. */
    e.d.bridge_path = "/nonexistent-dir/libnobridge.so";
    DisplaySpec p = spec_of(tmp_path("x.tif"), "rgbz", 0);
    CHECK(display_write(&e.d, &p, &f) == -1);
    CHECK(strstr(env_text(&e), "x.tif: error: cannot write image: cannot load the OpenImageIO bridge") != NULL);
    DisplaySpec p8 = spec_of(tmp_path("x.png"), "rgb", 0);
    CHECK(display_write(&e.d, &p8, &f) == 0);
    CHECK(!display_bridge_loaded(&e.d));
    CHECK(e.d.nerrors == 2);
    e.d.bridge_path = SL_BRIDGE_PATH;
    e.d.bridge_failed = 0;
    char err0[256];
    /* The "file" driver is PRMan's TIFF driver, whatever the name ends in
     * (cube faces named "env.xp"): a TIFF, with no warning. */
    size_t before = strlen(env_text(&e));
    DisplaySpec u = spec_of(tmp_path("env.xp"), "rgb", 1);
    CHECK(display_write(&e.d, &u, &f) == 0);
    CHECK(strlen(env_text(&e)) == before);
    int uw = 0, uh = 0, un = 0;
    float *upx = NULL;
    CHECK(display_read_image(&e.d, tmp_path("env.xp"), &uw, &uh, &un, &upx, err0, sizeof err0) == 0);
    CHECK(uw == 4 && uh == 4 && un == 3);
    sl_free(upx);
    FILE *magic = fopen(tmp_path("env.xp"), "rb");
    unsigned char mb[2] = {0, 0};
    CHECK(magic && fread(mb, 1, 2, magic) == 2 && ((mb[0] == 'I' && mb[1] == 'I') || (mb[0] == 'M' && mb[1] == 'M')));
    if (magic)
        fclose(magic);
    /* An unknown driver is written as TIFF, with a warning saying so. */
    DisplaySpec x = spec_of(tmp_path("t.xpm"), "rgb", 1);
    x.type = (char *)"xpm";
    CHECK(display_write(&e.d, &x, &f) == 0);
    CHECK(strstr(env_text(&e), "t.xpm: warning: unknown display type 'xpm': written as TIFF") != NULL);
    CHECK(access(tmp_path("t.xpm"), F_OK) == 0);
    /* With no viewer, an interactive display's image goes to name.tif,
     * with a warning naming it; with an image extension, to its name. */
    char fbname[512];
    snprintf(fbname, sizeof fbname, "%s", tmp_path("ao"));
    DisplaySpec fb = spec_of(fbname, "rgb", 1);
    fb.type = (char *)"framebuffer";
    CHECK(display_write(&e.d, &fb, &f) == 0);
    CHECK(strstr(env_text(&e), "ao: warning: no viewer for display type 'framebuffer': the image "
                 "is written to '") != NULL);
    CHECK(access(tmp_path("ao.tif"), F_OK) == 0);
    DisplaySpec it = spec_of(tmp_path("view.png"), "rgb", 1);
    it.type = (char *)"it";
    before = strlen(env_text(&e));
    CHECK(display_write(&e.d, &it, &f) == 0);
    CHECK(strlen(env_text(&e)) == before);
    CHECK(access(tmp_path("view.png"), F_OK) == 0);
    CHECK(display_driver("zfile") == DRIVER_DEPTH && display_driver("piqsl") == DRIVER_VIEWER &&
          display_driver("nosuch") == DRIVER_UNKNOWN);
    int w, h, n;
    float *px;
    char err[256];
    CHECK(display_read_exr(tmp_path("missing.exr"), &w, &h, &n, &px, err, sizeof err) == -1);
    CHECK(strstr(err, "missing.exr") != NULL);
    CHECK(px == NULL);
    /* not an EXR */
    FILE *junk = fopen(tmp_path("junk.exr"), "w");
    if (junk) {
        fputs("this is not an exr file at all", junk);
        fclose(junk);
    }
    CHECK(display_read_exr(tmp_path("junk.exr"), &w, &h, &n, &px, err, sizeof err) == -1);
    env_free(&e);
    film_free(&f);
}

/* Memory that is not there is an error naming what did not fit, and the
 * displays that fit are still written (failures injected through the
 * allocation choke point: sl_try_* above a size fail). */
TEST(out_of_memory_named)
{
    Film f;
    sl_alloc_set_try_limit(1000);
    CHECK(film_init(&f, 64, 64) == -1 && f.rgba == NULL && f.z == NULL);
    sl_alloc_set_try_limit(0);
    make_film(&f, 16, 16);                 /* 4 KB of rgba */
    Env e;
    env_init(&e);
    sl_alloc_set_try_limit(3000);          /* a row fits, 16 rows of rgba planes (4 KB) do not */
    char bigname[256];
    snprintf(bigname, sizeof bigname, "%s", tmp_path("oom_rgba.exr"));
    DisplaySpec big = spec_of(bigname, "rgba", 0);
    CHECK(display_write(&e.d, &big, &f) == -1);
    CHECK(strstr(env_text(&e), "oom_rgba.exr: error: cannot write image: out of memory for its "
                 "4096-byte chunk of 16 rows in EXR planes") != NULL);
    char err[256];
    const char *names[1] = {"Y"};
    sl_alloc_set_try_limit(1000);          /* the EXR writer's planes: 1 KB */
    CHECK(display_write_exr_named(tmp_path("oom_y.exr"), 16, 16, NULL, 1, names, f.rgba, 0, 0, 1, err,
                                  sizeof err) == -1);
    CHECK(strstr(err, "oom_y.exr: out of memory for its 1024-byte chunk of 16 rows in EXR "
                 "planes") != NULL);
    sl_alloc_set_try_limit(1024);
    DisplaySpec a = spec_of(tmp_path("oom_a.exr"), "a", 0);
    CHECK(display_write(&e.d, &a, &f) == 0);      /* 1 KB and 1 KB: written */
    CHECK(access(a.name, R_OK) == 0);
    CHECK(access(bigname, F_OK) != 0);
    sl_alloc_set_try_limit(0);
    CHECK(e.d.nerrors == 1);
    env_free(&e);
    film_free(&f);
}

TEST(display_write_all_exr_only)
{
    Film f;
    make_film(&f, 8, 8);
    Options o;
    memset(&o, 0, sizeof o);
    DisplaySpec a = spec_of(tmp_path("all1.exr"), "rgba", 1);
    DisplaySpec b = spec_of(tmp_path("all2.exr"), "rgb", 0);
    SL_PUSH(o.displays, a);
    SL_PUSH(o.displays, b);
    Env e;
    env_init(&e);
    CHECK(display_write_all(&e.d, &o, &f) == 0);
    CHECK(!display_bridge_loaded(&e.d));
    CHECK(access(a.name, R_OK) == 0 && access(b.name, R_OK) == 0);
    env_free(&e);
    SL_BUF_FREE(o.displays);
    film_free(&f);
}

/* PNG and TIFF written without the bridge, read back through it. Skipped
 * when the bridge library has not been built. */
TEST(png_tiff_through_bridge)
{
    Env e;
    env_init(&e);
    if (access(e.d.bridge_path, R_OK) != 0) {
        printf("SKIP png_tiff_through_bridge (no %s)\n", e.d.bridge_path);
        env_free(&e);
        return;
    }
    Film f;
    film_init(&f, 5, 3);
    for (int i = 0; i < 15; i++) {
        f.rgba[i * 4 + 0] = (float)i / 14;
        f.rgba[i * 4 + 1] = 1.5f;      /* clamps to 1 */
        f.rgba[i * 4 + 2] = -0.5f;     /* clamps to 0 */
        f.rgba[i * 4 + 3] = 1.0f;
    }
    DisplaySpec p = spec_of(tmp_path("b.png"), "rgb", 0);
    DisplaySpec t = spec_of(tmp_path("b.tif"), "rgba", 0);
    CHECK(display_write(&e.d, &p, &f) == 0);
    CHECK(display_write(&e.d, &t, &f) == 0);
    CHECK(!display_bridge_loaded(&e.d));
    int w, h, n;
    float *px = NULL;
    char err[256];
    CHECK(display_read_image(&e.d, p.name, &w, &h, &n, &px, err, sizeof err) == 0);
    if (px && w == 5 && h == 3 && n == 3) {
        for (int i = 0; i < 15; i++) {
            CHECK_NEAR(px[i * 3 + 0], display_quantize8(f.rgba[i * 4]) / 255.0, 1e-6);
            CHECK(px[i * 3 + 1] == 1.0f && px[i * 3 + 2] == 0.0f);
        }
    } else {
        CHECK(0);
    }
    sl_free(px);
    px = NULL;
    CHECK(display_read_image(&e.d, t.name, &w, &h, &n, &px, err, sizeof err) == 0);
    if (px && w == 5 && h == 3 && n == 4) {
        for (int i = 0; i < 15; i++)  /* 16-bit by default */
            CHECK_NEAR(px[i * 4 + 0], display_quantize16(f.rgba[i * 4]) / 65535.0, 1e-6);
    } else {
        CHECK(0);
    }
    sl_free(px);
    CHECK(strcmp(env_text(&e), "") == 0);
    env_free(&e);
    film_free(&f);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/test_display_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    RUN(exr_float_rgba);
    RUN(exr_float_rgb);
    RUN(exr_half_rgba);
    RUN(exr_half_rgb);
    RUN(exr_uncompressed);
    RUN(exr_channel_order);
    RUN(exr_nonfinite_replaced);
    RUN(half_conversion);
    RUN(quantize);
    RUN(display_errors);
    RUN(out_of_memory_named);
    RUN(display_write_all_exr_only);
    RUN(png_tiff_through_bridge);
    static const char *files[] = {"rt.exr", "order.exr", "nan.exr", "all1.exr", "all2.exr",
                                  "b.png", "b.tif", "junk.exr", "x.png", "x.tif"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        unlink(tmp_path(files[i]));
    rmdir(tmpdir);
    CHECK_EXIT();
}
