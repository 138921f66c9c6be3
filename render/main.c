/* main.c: the rendrib command line.
 *
 *   rendrib [--stats] [--progress] [-t threads] [--searchpath dir] [--runaway N]
 *           [--max-input BYTES] file.rib...
 *
 * A file may be gzip-compressed, in RISpec's binary encoding, or "-" (the
 * standard input).
 * Each file is parsed into its own Scene; at every WorldEnd the reader
 * hands the complete scene back here, which builds the ray-tracing scene
 * only when some shader traces, renders it with REYES into a Film, and
 * writes the Displays. One progress line per frame goes to stderr, and
 * --stats adds the counters, the globals diced for each set of shaders and
 * the time per stage; --progress (or Option "statistics" "progress" [1])
 * reports the buckets done while a frame renders (render/progress.h: a
 * bar on a terminal, plain lines elsewhere). The exit status is 1
 * when any file had errors or any image failed to render or write.
 * --runaway N sets the work one shader run may do before it is stopped as
 * a runaway loop (Option "limits" "runaway", which it overrides).
 * --max-input BYTES bounds a RIB file, and the archives and program
 * outputs it reads unless its Option "limits" "inputsize" says otherwise
 * (default 1 GiB): past it the input is refused with an error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "progress.h"
#include "rib.h"
#include "reyes.h"
#include "trace.h"
#include "display.h"

typedef struct {
    const char *file;
    int stats;
    int progress;         /* --progress */
    int failed;
    int frames;
    uint64_t runaway;     /* --runaway, or 0 */
    double parse_start;   /* when parsing of this file (or the last frame) began */
    DisplayCtx display;
} Rendrib;

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void print_stats(const Rendrib *rr, const RenderStats *st, int have_bvh,
                        size_t bvh_triangles, int rib_warnings)
{
    char bvh[64];
    if (have_bvh)
        snprintf(bvh, sizeof bvh, "%12zu", bvh_triangles);
    else
        snprintf(bvh, sizeof bvh, "        none (no shader traces rays)");
    fprintf(stderr,
            "rendrib: %s: stats:\n"
            "  grids           %12llu\n",
            rr->file, (unsigned long long)st->grids);
    for (int i = 0; i < st->ndiced; i++) {
        fprintf(stderr, "  globals diced  ");
        for (int q = 0; q < GL_COUNT; q++)
            if (st->diced[i].globals & GL_BIT(q))
                fprintf(stderr, " %s", sl_global_name((SlGlobal)q));
        fprintf(stderr, " (%llu grids)\n", (unsigned long long)st->diced[i].grids);
    }
    if (st->diced_other)
        fprintf(stderr, "  globals diced   other sets (%llu grids)\n",
                (unsigned long long)st->diced_other);
    fprintf(stderr,
            "  micropolygons   %12llu\n"
            "  shaded points   %12llu\n"
            "  points per grid %12.1f\n"
            "  rays cast       %12llu\n"
            "  BVH triangles   %s\n"
            "  threads         %12d\n"
            "  RIB warnings    %12d (all counted; the first %d printed)\n"
            "  time (s): parse %.3f  bvh %.3f  dice %.3f  shade %.3f  trace %.3f  texture %.3f"
            "  hide %.3f  filter %.3f  output %.3f  total %.3f\n"
            "  (dice, shade, trace, texture, hide and filter are summed over threads; trace and\n"
            "   texture are the parts of shade spent in ray queries and in map lookups; total\n"
            "   is elapsed time)\n",
            (unsigned long long)st->micropolygons,
            (unsigned long long)st->shaded_points,
            st->grids ? (double)st->shaded_points / (double)st->grids : 0.0,
            (unsigned long long)st->rays, bvh,
            st->threads, rib_warnings, RIB_MAX_WARNINGS_SHOWN, st->t_parse, st->t_bvh, st->t_dice,
            st->t_shade, st->t_trace, st->t_texture, st->t_hide, st->t_filter, st->t_output, st->t_total);
}

/* Called by the RIB reader at each WorldEnd with the complete scene. */
static void render_world(Scene *scene, void *user)
{
    Rendrib *rr = user;
    double t_start = now_seconds();
    double t_parse = t_start - rr->parse_start;
    rr->frames++;
    if (scene->nerrors) {
        fprintf(stderr, "rendrib: %s: not rendered because of errors\n", rr->file);
        rr->failed = 1;
        rr->parse_start = now_seconds();
        return;
    }
    if (rr->runaway)
        scene->opt.runaway = rr->runaway;
    const Options *o = &scene->opt;
    if (o->displays.len == 0)
        fprintf(stderr, "rendrib: %s: warning: no 'Display': the image is not written\n", rr->file);

    int ok = 1;
    char err[512];
    TraceScene *ts = NULL;
    double t_bvh = 0.0;
    size_t ntri = 0;
    if (scene->needs_services & SL_NEED_TRACE) {
        double t0 = now_seconds();
        err[0] = 0;
        ts = trace_build(scene, err, sizeof err);
        t_bvh = now_seconds() - t0;
        if (!ts) {
            fprintf(stderr, "rendrib: %s: error: cannot build the ray-tracing scene: %s\n",
                    rr->file, err[0] ? err : "unknown reason");
            ok = 0;
        } else {
            ntri = trace_triangle_count(ts);
        }
    }

    Film film;
    RenderStats st;
    memset(&st, 0, sizeof st);
    memset(&film, 0, sizeof film);
    double t_output = 0.0;
    if (ok && film_init(&film, o->xres, o->yres) < 0) {
        fprintf(stderr, "rendrib: %s: error: out of memory for the %dx%d film (%zu bytes: 4 "
                "floats and a depth a pixel): the frame is not rendered\n", rr->file, o->xres,
                o->yres, (size_t)o->xres * (size_t)o->yres * 5 * sizeof(float));
        ok = 0;
    }
    int rendered = ok;
    Progress progress;
    int report = ok && (rr->progress || o->progress);
    if (report) {
        progress_begin(&progress, stderr, isatty(fileno(stderr)), rr->file);
        film.watch.bucket = progress_bucket;
        film.watch.user = &progress;
    }
    if (ok && reyes_render(scene, ts, &film, &st) < 0) {
        fprintf(stderr, "rendrib: %s: error: rendering failed\n", rr->file);
        ok = rendered = 0;
    }
    if (report)
        progress_end(&progress);
    if (ok && st.shader_errors) {
        fprintf(stderr, "rendrib: %s: error: shaders reported %llu runtime error%s\n", rr->file,
                (unsigned long long)st.shader_errors, st.shader_errors == 1 ? "" : "s");
        ok = 0;
    }
    if (rendered) {
        double t0 = now_seconds();
        if (display_write_all(&rr->display, o, &film) < 0)
            ok = 0;
        t_output = now_seconds() - t0;
    }
    film_free(&film);
    trace_free(ts);

    double t_end = now_seconds();
    st.t_parse = t_parse;
    st.t_bvh += t_bvh;
    st.t_output = t_output;
    st.t_total = t_end - rr->parse_start;
    if (ok)
        fprintf(stderr, "rendrib: %s: %dx%d, %d spp, %d primitive%s ... done in %.2f s\n",
                rr->file, o->xres, o->yres, o->xsamples * o->ysamples, scene->prims.len,
                scene->prims.len == 1 ? "" : "s", st.t_total);
    else
        rr->failed = 1;
    if (rr->stats)
        print_stats(rr, &st, ts != NULL || st.lazy_bvh, ntri + st.lazy_triangles,
                    scene->nwarnings);
    rr->parse_start = now_seconds();
}

static void usage(FILE *out)
{
    fprintf(out, "usage: rendrib [--stats] [--progress] [-t threads] [--searchpath dir] [--runaway N]\n"
                 "               [--max-input BYTES] file.rib...\n"
                 "  (a file may be gzip-compressed or binary RIB; - reads the standard input)\n"
                 "  --stats            print counters and time per stage (stderr)\n"
                 "  --progress         report the buckets done while rendering (stderr)\n"
                 "  -t N               render with N threads (default: all cores)\n"
                 "  --searchpath DIR   look for shaders in DIR before the defaults\n"
                 "  --runaway N        stop a shader run after N units of work (each\n"
                 "                     instruction costs 1 + active points / 16; default 2e8)\n"
                 "  --max-input BYTES  refuse RIB input (a file, an archive, a program's\n"
                 "                     output) larger than BYTES (default 1 GiB)\n");
}

int main(int argc, char **argv)
{
    int stats = 0, progress = 0, threads = 0, nfiles = 0;
    uint64_t runaway = 0, max_input = 0;
    const char *searchpath = NULL;
    const char **files = calloc((size_t)argc, sizeof *files);
    if (!files)
        return 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--stats") == 0) {
            stats = 1;
        } else if (strcmp(a, "--progress") == 0) {
            progress = 1;
        } else if (strcmp(a, "-t") == 0 || strcmp(a, "--threads") == 0) {
            char *end = NULL;
            long n = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : -1;
            if (i + 1 >= argc || !end || *end || n < 1 || n > 1024) {
                fprintf(stderr, "rendrib: error: '%s' needs a thread count from 1 to 1024\n", a);
                free(files);
                return 1;
            }
            threads = (int)n;
            i++;
        } else if (strcmp(a, "--runaway") == 0 || strcmp(a, "--max-input") == 0) {
            char *end = NULL;
            unsigned long long n = i + 1 < argc ? strtoull(argv[i + 1], &end, 10) : 0;
            if (i + 1 >= argc || !end || *end || argv[i + 1][0] == '-' || n < 1) {
                fprintf(stderr, "rendrib: error: '%s' needs a positive whole number\n", a);
                free(files);
                return 1;
            }
            *(a[2] == 'r' ? &runaway : &max_input) = n;
            i++;
        } else if (strcmp(a, "--searchpath") == 0) {
            if (i + 1 >= argc) {
                fprintf(stderr, "rendrib: error: '--searchpath' needs a directory\n");
                free(files);
                return 1;
            }
            searchpath = argv[++i];
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            free(files);
            return 0;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rendrib: error: unknown option '%s'\n", a);
            usage(stderr);
            free(files);
            return 1;
        } else {
            files[nfiles++] = a;
        }
    }
    if (nfiles == 0) {
        usage(stderr);
        free(files);
        return 1;
    }

    int status = 0;
    for (int f = 0; f < nfiles; f++) {
        Rendrib rr;
        memset(&rr, 0, sizeof rr);
        rr.file = files[f];
        rr.stats = stats;
        rr.progress = progress;
        rr.runaway = runaway;
        rr.parse_start = now_seconds();
        display_init(&rr.display, stderr);

        RibConfig cfg;
        memset(&cfg, 0, sizeof cfg);
        cfg.diag = stderr;
        cfg.searchpath = searchpath;
        cfg.threads = threads;
        cfg.max_input = max_input;
        cfg.world_end = render_world;
        cfg.user = &rr;

        Scene scene;
        scene_init(&scene);
        int rc = rib_parse_file(&scene, files[f], &cfg);
        if (rc == 0 && rr.frames == 0)
            fprintf(stderr, "rendrib: %s: warning: no 'WorldBegin'/'WorldEnd': nothing rendered\n",
                    files[f]);
        if (rc < 0 || rr.failed)
            status = 1;
        scene_free(&scene);
        display_close(&rr.display);
    }
    free(files);
    return status;
}
