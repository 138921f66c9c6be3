/* main.c: the rendrib command line.
 *
 *   rendrib [--stats] [--progress] [-t threads] [--searchpath dir] [--runaway N]
 *           [--max-input BYTES] [--frames A-B] [--tile I/N] [--outputs] file.rib...
 *   rendrib --merge OUT TILE...
 *   rendrib --merge-tiles N [--remove] IMAGE...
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
 * bar on a terminal, plain lines elsewhere). A Display of type
 * "framebuffer" is served as a web page on localhost (render/webfb.h),
 * its URL printed when the first such frame starts. The exit status is 1
 * when any file had errors or any image failed to render or write.
 * --runaway N sets the work one shader run may do before it is stopped as
 * a runaway loop (Option "limits" "runaway", which it overrides).
 * --max-input BYTES bounds a RIB file, and the archives and program
 * outputs it reads unless its Option "limits" "inputsize" says otherwise
 * (default 1 GiB): past it the input is refused with an error.
 * --frames A-B renders only the frames (FrameBegin n) numbered A to B, an
 * error naming the file's frames when some of them are not in it; --tile I/N
 * renders tile I of N of each frame (render/frames.h); --outputs prints the
 * frame number and name of every image the run would write, one a line,
 * and renders nothing. --merge joins tile images into OUT, --merge-tiles the
 * N tiles --tile wrote of each IMAGE (render/merge.h), removing them once
 * joined under --remove. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "progress.h"
#include "rib.h"
#include "webfb.h"
#include "reyes.h"
#include "trace.h"
#include "display.h"
#include "frames.h"
#include "merge.h"

/* The framebuffer page of the whole run (render/webfb.h), started at the
 * first frame with a framebuffer display. */
typedef struct {
    WebFb *fb;
    int failed;          /* could not start: framebuffer displays are written to files */
    double wait;         /* the last frame's Option "framebuffer" "wait" */
} Viewer;

/* Which frames and which part of them the run renders. */
typedef struct {
    int have_range, first, last;   /* --frames */
    int tile, ntiles;              /* --tile; 0 0: whole frames */
    int outputs;                   /* --outputs */
} RunFrames;

/* Who watches the buckets of a frame land: the progress report, the page;
 * and who takes its final rows: the displays, the page. */
typedef struct {
    Progress *progress;
    WebFb *fb;
    DisplayStream *displays;
    double t_output;      /* seconds spent writing the displays' rows */
} Watchers;

typedef struct {
    const char *file;
    int stats;
    int progress;         /* --progress */
    int failed;
    int frames;
    uint64_t runaway;     /* --runaway, or 0 */
    const RunFrames *sel; /* --frames, --tile, --outputs */
    SL_BUF(int) seen;     /* the numbers of the file's frames */
    Viewer *viewer;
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
    fprintf(stderr, "  film held       %12zu bytes at most (bands of %d rows)\n", st->film_bytes,
            st->film_band_rows);
    fprintf(stderr, "  grid cache      %12zu bytes at most (%d grids shared between buckets; "
            "%d still kept at the frame's end)\n", st->cache_peak_bytes, st->cache_peak_grids,
            st->cache_left);
    fprintf(stderr,
            "  micropolygons   %12llu\n"
            "  shaded points   %12llu\n"
            "  diced points    %12llu (shaded, or found hidden after dicing)\n"
            "  points per grid %12.1f\n"
            "  shaded points per pixel sample %.3f\n"
            "  hidden culled   %12llu (pieces and grids not shaded: behind what was drawn)\n"
            "  rays cast       %12llu\n"
            "  BVH triangles   %s\n"
            "  threads         %12d\n"
            "  RIB warnings    %12d (all counted; the first %d printed)\n"
            "  environments    %12d convolved at a first lookup, %d read from stored tables\n"
            "  time (s): parse %.3f  bvh %.3f  dice %.3f  shade %.3f  trace %.3f  texture %.3f"
            "  hide %.3f  filter %.3f  output %.3f  total %.3f\n"
            "  (dice, shade, trace, texture, hide and filter are summed over threads; trace and\n"
            "   texture are the parts of shade spent in ray queries and in map lookups; total\n"
            "   is elapsed time)\n",
            (unsigned long long)st->micropolygons,
            (unsigned long long)st->shaded_points,
            (unsigned long long)st->diced_points,
            st->grids ? (double)st->shaded_points / (double)st->grids : 0.0,
            st->pixel_samples ? (double)st->shaded_points / (double)st->pixel_samples : 0.0,
            (unsigned long long)st->hidden_pieces,
            (unsigned long long)st->rays, bvh,
            st->threads, rib_warnings, RIB_MAX_WARNINGS_SHOWN, st->env_convolved, st->env_stored,
            st->t_parse, st->t_bvh, st->t_dice,
            st->t_shade, st->t_trace, st->t_texture, st->t_hide, st->t_filter, st->t_output, st->t_total);
}

static void watch_bucket(void *user, const Film *f, int x0, int y0, int x1, int y1, int done,
                         int total, double seconds)
{
    Watchers *w = user;
    if (w->progress)
        progress_bucket(w->progress, f, x0, y0, x1, y1, done, total, seconds);
    if (w->fb)
        webfb_bucket(w->fb, f, x0, y0, x1, y1, done, total, seconds);
}

static int sink_rows(void *user, const Film *f, int y0, int y1)
{
    Watchers *w = user;
    double t0 = now_seconds();
    display_stream_rows(w->displays, f, y0, y1);
    w->t_output += now_seconds() - t0;
    if (w->fb)
        webfb_rows(w->fb, f, y0, y1);
    return 0;
}

/* The page of the run when the scene has a framebuffer display (started at
 * the first; NULL when it cannot start, with a warning). */
static WebFb *frame_viewer(Rendrib *rr, const Options *o, int width, int height)
{
    Viewer *v = rr->viewer;
    const char *name = NULL;
    for (int i = 0; i < o->displays.len && !name; i++)
        if (display_driver(o->displays.data[i].type) == DRIVER_VIEWER)
            name = o->displays.data[i].name;
    if (!name || v->failed)
        return NULL;
    v->wait = o->fb_wait;
    if (!v->fb) {
        char err[256];
        v->fb = webfb_start(o->fb_port, err, sizeof err);
        if (!v->fb) {
            fprintf(stderr, "rendrib: %s: warning: framebuffer display '%s': %s (written to a "
                    "file instead)\n", rr->file, name, err);
            v->failed = 1;
            return NULL;
        }
        fprintf(stderr, "rendrib: framebuffer: http://127.0.0.1:%d/\n", webfb_port(v->fb));
        if (o->fb_wait > 0 && !webfb_wait_page(v->fb, o->fb_wait))
            fprintf(stderr, "rendrib: %s: no page opened in %g s: rendering\n", rr->file,
                    o->fb_wait);
    }
    webfb_frame(v->fb, name[0] == '+' ? name + 1 : name, width, height);
    return v->fb;
}

/* Whether the run renders this world (--frames), its tile set (--tile)
 * and, under --outputs, the names of its images printed instead. */
static int frame_selected(Rendrib *rr, Scene *scene)
{
    const RunFrames *sel = rr->sel;
    Options *o = &scene->opt;
    if (sel->have_range && !(o->have_frame && o->frame >= sel->first && o->frame <= sel->last))
        return 0;
    if (sel->ntiles) {
        int crop[4], tile[4];
        o->ntiles = 0;
        options_crop_rect(o, crop);
        if (frames_tile_rect(crop, o->bucket_size, sel->tile, sel->ntiles, tile) < 0) {
            fprintf(stderr, "rendrib: %s: error: --tile %d/%d: the %dx%d pixels of the frame%s "
                    "cannot be cut into %d tiles\n", rr->file, sel->tile, sel->ntiles,
                    crop[2] - crop[0] + 1, crop[3] - crop[1] + 1,
                    crop[2] - crop[0] + 1 < o->xres || crop[3] - crop[1] + 1 < o->yres
                        ? "'s crop window" : "", sel->ntiles);
            rr->failed = 1;
            return 0;
        }
        o->tile = sel->tile;
        o->ntiles = sel->ntiles;
    }
    if (!sel->outputs)
        return 1;
    for (int i = 0; i < o->displays.len; i++) {
        char name[4096];
        if (frames_image_name(o->displays.data[i].name, o->frame, o->tile, o->ntiles, name,
                              sizeof name) < 0)
            continue;
        if (o->have_frame)
            printf("%d\t%s\n", o->frame, name);
        else
            printf("-\t%s\n", name);
    }
    return 0;
}

/* After a file: the frames --frames asks for that it does not have. */
static void check_frames(Rendrib *rr)
{
    const RunFrames *sel = rr->sel;
    char want[256], have[256];
    if (!sel->have_range ||
        frames_missing(rr->seen.data, rr->seen.len, sel->first, sel->last, want, sizeof want) == 0)
        return;
    frames_describe(rr->seen.data, rr->seen.len, have, sizeof have);
    fprintf(stderr, "rendrib: %s: error: --frames %d-%d: frame%s %s %s not in the file (%s%s)\n",
            rr->file, sel->first, sel->last, strpbrk(want, "-,") ? "s" : "", want,
            strpbrk(want, "-,") ? "are" : "is",
            rr->seen.len ? "its frames: " : "it has no FrameBegin", have);
    rr->failed = 1;
}

/* Called by the RIB reader at each WorldEnd with the complete scene. */
static void render_world(Scene *scene, void *user)
{
    Rendrib *rr = user;
    double t_start = now_seconds();
    double t_parse = t_start - rr->parse_start;
    rr->frames++;
    if (scene->opt.have_frame)
        SL_PUSH(rr->seen, scene->opt.frame);
    if (!frame_selected(rr, scene)) {
        rr->parse_start = now_seconds();
        return;
    }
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
    int rendered = ok;
    Progress progress;
    int report = ok && (rr->progress || o->progress);
    Watchers watchers = {report ? &progress : NULL, ok ? frame_viewer(rr, o, o->xres, o->yres) : NULL,
                         NULL, 0.0};
    rr->display.viewer_served = watchers.fb != NULL;
    if (report)
        progress_begin(&progress, stderr, isatty(fileno(stderr)), rr->file);
    if (watchers.progress || watchers.fb) {
        film.watch.bucket = watch_bucket;
        film.watch.user = &watchers;
    }
    /* the film streams its rows to the displays and the page as its bands
     * complete: no copy of the whole image is held */
    watchers.displays = display_stream_new(&rr->display, o);
    film.sink.rows = sink_rows;
    film.sink.user = &watchers;
    if (ok && reyes_render(scene, ts, &film, &st) < 0) {
        fprintf(stderr, "rendrib: %s: error: rendering failed\n", rr->file);
        ok = rendered = 0;
    }
    if (report)
        progress_end(&progress);
    if (rendered && watchers.fb)
        webfb_final(watchers.fb);
    if (ok && st.shader_errors) {
        fprintf(stderr, "rendrib: %s: error: shaders reported %llu runtime error%s\n", rr->file,
                (unsigned long long)st.shader_errors, st.shader_errors == 1 ? "" : "s");
        ok = 0;
    }
    double t0 = now_seconds();
    if (display_stream_close(watchers.displays, !rendered) < 0)
        ok = 0;
    double t_output = watchers.t_output + (now_seconds() - t0);
    st.film_bytes = film.peak_bytes;
    st.film_band_rows = film.band_rows;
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
                 "               [--max-input BYTES] [--max-token BYTES] [--max-request BYTES]\n"
                 "               file.rib...\n"
                 "  (a file may be gzip-compressed or binary RIB; - reads the standard input)\n"
                 "  --stats            print counters and time per stage (stderr)\n"
                 "  --progress         report the buckets done while rendering (stderr)\n"
                 "  -t N               render with N threads (default: all cores)\n"
                 "  --searchpath DIR   look for shaders in DIR before the defaults\n"
                 "  --runaway N        stop a shader run after N units of work (each\n"
                 "                     instruction costs 1 + active points / 16; default 2e8)\n"
                 "  --max-input BYTES  refuse RIB input (a file, an archive, a program's\n"
                 "                     output) larger than BYTES (default 1 GiB)\n"
                 "  --max-token BYTES  refuse a token (word, number, string, comment) of RIB\n"
                 "                     longer than BYTES (default 1 MiB)\n"
                 "  --max-request BYTES refuse one request with its values larger than\n"
                 "                     BYTES (default 64 MiB)\n"
                 "  --frames A-B       render only the frames (FrameBegin n) numbered A to B\n"
                 "  --tile I/N         render tile I of N of each frame, to NAME.tileIofN.EXT\n"
                 "  --outputs          print the frame and name of each image, render nothing\n"
                 "       rendrib --merge OUT TILE...         join tile images into OUT\n"
                 "       rendrib --merge-tiles N [--remove] IMAGE...\n"
                 "                     join the N tiles of each IMAGE (--remove: then delete them)\n");
}

/* rendrib --merge OUT TILE... and --merge-tiles N [--remove] IMAGE...: the
 * exit status. */
static int merge_main(int argc, char **argv)
{
    DisplayCtx d;
    display_init(&d, stderr);
    int status = 0;
    if (strcmp(argv[1], "--merge") == 0) {
        if (argc < 4) {
            fprintf(stderr, "rendrib: error: '--merge' needs an output image and its tiles\n");
            return 1;
        }
        status = merge_images(&d, argv[2], (const char *const *)argv + 3, argc - 3) < 0;
    } else {
        char *end = NULL;
        long n = argc > 2 ? strtol(argv[2], &end, 10) : 0;
        if (argc < 4 || !end || *end || n < 1 || n > 65536) {
            fprintf(stderr, "rendrib: error: '--merge-tiles' needs a tile count (1 to 65536) "
                    "and images\n");
            return 1;
        }
        int remove_tiles = strcmp(argv[3], "--remove") == 0;
        if (argc < 4 + remove_tiles) {
            fprintf(stderr, "rendrib: error: '--merge-tiles' needs images\n");
            return 1;
        }
        char **tiles = sl_calloc((size_t)n, sizeof *tiles);
        for (int i = 3 + remove_tiles; i < argc; i++) {
            size_t len = strlen(argv[i]) + 32;
            for (int k = 0; k < n; k++) {
                tiles[k] = sl_malloc(len);
                frames_tile_name(argv[i], k + 1, (int)n, tiles[k], len);
            }
            int rc = merge_images(&d, argv[i], (const char *const *)tiles, (int)n);
            if (rc < 0)
                status = 1;
            for (int k = 0; k < n; k++) {
                if (rc == 0 && remove_tiles)
                    remove(tiles[k]);
                sl_free(tiles[k]);
            }
        }
        sl_free(tiles);
    }
    display_close(&d);
    return status;
}

int main(int argc, char **argv)
{
    int stats = 0, progress = 0, threads = 0, nfiles = 0;
    uint64_t runaway = 0, max_input = 0, max_token = 0, max_request = 0;
    const char *searchpath = NULL;
    RunFrames sel = {0};
    char err[256];
    if (argc > 1 && (strcmp(argv[1], "--merge") == 0 || strcmp(argv[1], "--merge-tiles") == 0))
        return merge_main(argc, argv);
    const char **files = calloc((size_t)argc, sizeof *files);
    if (!files)
        return 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--frames") == 0 || strcmp(a, "--tile") == 0) {
            int bad = i + 1 >= argc;
            if (bad)
                snprintf(err, sizeof err, "'%s' needs %s", a,
                         a[2] == 'f' ? "a range A-B" : "a tile I/N");
            else if (a[2] == 'f')
                bad = frames_parse_range(argv[i + 1], &sel.first, &sel.last, err, sizeof err) < 0;
            else
                bad = frames_parse_tile(argv[i + 1], &sel.tile, &sel.ntiles, err, sizeof err) < 0;
            if (bad) {
                fprintf(stderr, "rendrib: error: %s\n", err);
                free(files);
                return 1;
            }
            sel.have_range |= a[2] == 'f';
            i++;
        } else if (strcmp(a, "--outputs") == 0) {
            sel.outputs = 1;
        } else if (strcmp(a, "--merge") == 0 || strcmp(a, "--merge-tiles") == 0) {
            fprintf(stderr, "rendrib: error: '%s' comes first, before the images\n", a);
            free(files);
            return 1;
        } else if (strcmp(a, "--stats") == 0) {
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
        } else if (strcmp(a, "--runaway") == 0 || strcmp(a, "--max-input") == 0 ||
                   strcmp(a, "--max-token") == 0 || strcmp(a, "--max-request") == 0) {
            char *end = NULL;
            unsigned long long n = i + 1 < argc ? strtoull(argv[i + 1], &end, 10) : 0;
            if (i + 1 >= argc || !end || *end || argv[i + 1][0] == '-' || n < 1) {
                fprintf(stderr, "rendrib: error: '%s' needs a positive whole number\n", a);
                free(files);
                return 1;
            }
            *(a[2] == 'r' ? &runaway : a[6] == 'i' ? &max_input : a[6] == 't' ? &max_token
                                                                              : &max_request) = n;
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
    Viewer viewer = {0};
    for (int f = 0; f < nfiles; f++) {
        Rendrib rr;
        memset(&rr, 0, sizeof rr);
        rr.file = files[f];
        rr.stats = stats;
        rr.progress = progress;
        rr.viewer = &viewer;
        rr.runaway = runaway;
        rr.sel = &sel;
        rr.parse_start = now_seconds();
        display_init(&rr.display, stderr);

        RibConfig cfg;
        memset(&cfg, 0, sizeof cfg);
        cfg.diag = stderr;
        cfg.searchpath = searchpath;
        cfg.threads = threads;
        cfg.max_input = max_input;
        cfg.max_token = max_token;
        cfg.max_request = max_request;
        cfg.world_end = render_world;
        cfg.user = &rr;

        Scene scene;
        scene_init(&scene);
        int rc = rib_parse_file(&scene, files[f], &cfg);
        if (rc == 0 && rr.frames == 0)
            fprintf(stderr, "rendrib: %s: warning: no 'WorldBegin'/'WorldEnd': nothing rendered\n",
                    files[f]);
        check_frames(&rr);
        if (rc < 0 || rr.failed)
            status = 1;
        SL_BUF_FREE(rr.seen);
        scene_free(&scene);
        display_close(&rr.display);
    }
    if (viewer.fb) {
        if (viewer.wait > 0 && !webfb_wait_viewer(viewer.fb, viewer.wait))
            fprintf(stderr, "rendrib: no page received the last frame in %g s\n", viewer.wait);
        webfb_stop(viewer.fb);
    }
    free(files);
    return status;
}
