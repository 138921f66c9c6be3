/* mesh_bench.c: a dense polygon mesh shaded in grids of many faces
 * (render/meshgrid.h) against grids of one face each, in one process.
 *
 * The scene is a heightfield of about one million triangles (708 x 708
 * quads, each cut in two) under the standard plastic shader and one
 * distant light, seen at 1024 x 768 so that a face is about a pixel: a
 * PointsPolygons RIB built in memory and parsed once. It renders with
 * Option "render" "facegrids" 1 (every face its own grids, the baseline)
 * and 0 (faces packed, the contender), each RUNS times, alternating; the
 * best frame of each is reported with its grid count, shaded points per
 * grid, and the shading and whole-frame times, then the ratios. The two
 * images must be the same bits, or no ratio is printed. Threads: all
 * cores (rendrib's default), or the count given as the first argument. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>
#include "../base/base.h"
#include "../render/rib.h"
#include "../render/reyes.h"
#include "bench_clock.h"

enum { N = 708, XRES = 1024, YRES = 768, RUNS = 3 };

typedef struct {
    char *p;
    size_t len, cap;
} Text;

static void put(Text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(Text *t, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(t->p + t->len, t->cap - t->len, fmt, ap);
        va_end(ap);
        if (n >= 0 && (size_t)n < t->cap - t->len) {
            t->len += (size_t)n;
            return;
        }
        t->cap = t->cap * 2 + 4096 + (size_t)(n > 0 ? n : 0);
        t->p = sl_realloc(t->p, t->cap);
    }
}

static void scene_text(Text *t, int threads)
{
    put(t, "Format %d %d 1\nPixelSamples 2 2\nShadingRate 1\n", XRES, YRES);
    if (threads > 0)
        put(t, "Option \"render\" \"threads\" [%d]\n", threads);
    put(t, "Projection \"perspective\" \"fov\" [38]\nTranslate 0 -0.1 2.6\nRotate -55 1 0 0\n"
           "WorldBegin\nLightSource \"distantlight\" 1 \"from\" [1 3 -2] \"to\" [0 0 0]\n"
           "Surface \"plastic\"\nPointsPolygons [");
    for (long i = 0; i < 2L * N * N; i++)
        put(t, " 3");
    put(t, " ] [");
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            put(t, " %d %d %d %d %d %d", a, b, d, a, d, c);
        }
    put(t, " ] \"P\" [");
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            double x = -1.0 + 2.0 * i / N, y = -1.0 + 2.0 * j / N;
            double z = 0.12 * sin(7.0 * x) * cos(5.0 * y) + 0.04 * sin(23.0 * x + 17.0 * y);
            put(t, " %.6g %.6g %.6g", x, y, z);
        }
    put(t, " ]\nWorldEnd\n");
}

typedef struct {
    double frame, shade;
    uint64_t grids, points, micropolys;
} Run;

typedef struct {
    Run best[2];             /* [0] per-face grids, [1] packed */
    float *image[2];
    int failed;
} Bench;

static void one_run(Scene *sc, Bench *b, int packed)
{
    Film film;
    memset(&film, 0, sizeof film);
    RenderStats st;
    memset(&st, 0, sizeof st);
    sc->opt.face_grids = !packed;
    if (film_init(&film, sc->opt.xres, sc->opt.yres) < 0) {
        b->failed = 1;
        return;
    }
    double t0 = now();
    if (reyes_render(sc, NULL, &film, &st) < 0)
        b->failed = 1;
    double t = now() - t0;
    Run *r = &b->best[packed];
    if (r->frame == 0.0 || t < r->frame) {
        r->frame = t;
        r->shade = st.t_shade;
        r->grids = st.grids, r->points = st.shaded_points, r->micropolys = st.micropolygons;
    }
    size_t n = (size_t)film.width * (size_t)film.height * 4;
    if (!b->image[packed]) {
        b->image[packed] = sl_malloc(n * sizeof(float));
        memcpy(b->image[packed], film.rgba, n * sizeof(float));
    }
    film_free(&film);
}

static void at_world_end(Scene *sc, void *user)
{
    Bench *b = user;
    for (int k = 0; k < RUNS && !b->failed; k++) {
        one_run(sc, b, 0);
        one_run(sc, b, 1);
    }
}

int main(int argc, char **argv)
{
    int threads = argc > 1 ? atoi(argv[1]) : 0;
    Text t = { NULL, 0, 0 };
    scene_text(&t, threads);
    Scene sc;
    scene_init(&sc);
    Bench b;
    memset(&b, 0, sizeof b);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.world_end = at_world_end;
    cfg.user = &b;
    printf("mesh_bench: %ld triangles, %dx%d, 2x2 samples, ShadingRate 1, plastic, threads %s\n",
           2L * N * N, XRES, YRES, threads > 0 ? argv[1] : "all");
    double t0 = now();
    int rc = rib_parse_mem(&sc, t.p, t.len, "mesh_bench.rib", &cfg);
    sl_free(t.p);
    if (rc < 0 || b.failed || !b.image[0] || !b.image[1]) {
        fprintf(stderr, "mesh_bench: the render failed\n");
        return 1;
    }
    printf("  (parse and %d renders of each: %.1f s)\n", RUNS, now() - t0);
    static const char *name[2] = { "per-face grids", "packed grids  " };
    for (int k = 0; k < 2; k++) {
        const Run *r = &b.best[k];
        printf("  %s  grids %8llu  micropolygons %8llu  points/grid %7.1f  shade %6.3f s"
               "  frame %6.3f s\n", name[k], (unsigned long long)r->grids,
               (unsigned long long)r->micropolys,
               r->grids ? (double)r->points / (double)r->grids : 0.0, r->shade, r->frame);
    }
    size_t n = (size_t)XRES * YRES * 4;
    if (memcmp(b.image[0], b.image[1], n * sizeof(float)) != 0) {
        fprintf(stderr, "mesh_bench: the two images differ\n");
        return 1;
    }
    printf("per-face/packed shade ratio: %.2f  frame ratio: %.2f  (images identical)\n",
           b.best[0].shade / b.best[1].shade, b.best[0].frame / b.best[1].frame);
    sl_free(b.image[0]);
    sl_free(b.image[1]);
    scene_free(&sc);
    return 0;
}
