/* merge.c: joining tiles (see merge.h).
 *
 * Arranged as: reading where every tile lies (the EXR reader's windows, or
 * the OIIO bridge's), the check that the tiles share one frame and tile a
 * rectangle exactly, then the writing: EXR tiles are pasted here and written
 * by display.c's writer; other formats are pasted by the bridge in their own
 * pixel type. Either writes a temporary file renamed into place at the end. */
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "merge.h"
#include "bridge.h"
#include "../base/base.h"

/* The bridge's two functions for other formats, loaded on first use. */
typedef struct {
    void *dl;
    OiioImageGeometryFn geometry;
    OiioMergeImagesFn merge;
} MergeBridge;

static int merge_bridge(DisplayCtx *d, MergeBridge *b, char *err, size_t errlen)
{
    if (b->dl)
        return 0;
    b->dl = bridge_open(d->bridge_path, err, errlen);
    if (!b->dl)
        return -1;
    if (!BRIDGE_SYM(b->dl, OIIO_BRIDGE_IMAGE_GEOMETRY, b->geometry) ||
        !BRIDGE_SYM(b->dl, OIIO_BRIDGE_MERGE_IMAGES, b->merge)) {
        snprintf(err, errlen, "'%s' lacks the bridge functions", d->bridge_path);
        bridge_close(b->dl);
        b->dl = NULL;
        return -1;
    }
    return 0;
}

typedef struct {
    const char *path;
    int x, y, w, h;          /* the pixels, in the frame */
    int full_w, full_h;      /* the frame; 0 0 when the format does not keep it (PNG) */
    int nch;
    DisplayExrInfo info;     /* EXR tiles */
    float *px;               /* EXR tiles: interleaved floats */
} Tile;

__attribute__((format(printf, 3, 4)))
static void merge_msg(DisplayCtx *d, const char *name, const char *fmt, ...)
{
    FILE *out = d->diag ? d->diag : stderr;
    va_list ap;
    va_start(ap, fmt);
    fprintf(out, "%s: error: ", name);
    vfprintf(out, fmt, ap);
    fputc('\n', out);
    va_end(ap);
    d->nerrors++;
}

static int is_exr(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot && !strchr(dot, '/') && strcasecmp(dot, ".exr") == 0;
}

/* Where tile t lies, and for an EXR its pixels: 0, or -1 after a message. */
static int read_tile(DisplayCtx *d, MergeBridge *b, Tile *t, int exr)
{
    char err[512];
    if (exr) {
        if (display_read_exr_info(t->path, &t->info, &t->w, &t->h, &t->nch, &t->px, err,
                                  sizeof err) < 0) {
            merge_msg(d, t->path, "cannot read the tile: %s", err);
            return -1;
        }
        if (t->info.full_x || t->info.full_y) {
            merge_msg(d, t->path, "its display window starts at (%d, %d), not at (0, 0)",
                      t->info.full_x, t->info.full_y);
            return -1;
        }
        t->x = t->info.x;
        t->y = t->info.y;
        t->full_w = t->info.full_w;
        t->full_h = t->info.full_h;
        return 0;
    }
    int g[6];
    if (merge_bridge(d, b, err, sizeof err) < 0 ||
        b->geometry(t->path, g, &t->nch, err, sizeof err) < 0) {
        merge_msg(d, t->path, "cannot read the tile: %s", err);
        return -1;
    }
    t->x = g[0], t->y = g[1], t->w = g[2], t->h = g[3], t->full_w = g[4], t->full_h = g[5];
    return 0;
}

/* The tiles share a frame and channels, do not overlap and fill the
 * rectangle u (x y w h) exactly. 0, or -1 after a message naming out. */
static int check_tiles(DisplayCtx *d, const char *out, const Tile *t, int n, int exr, int u[4],
                       int full[2])
{
    int x0 = t[0].x, y0 = t[0].y, x1 = t[0].x + t[0].w, y1 = t[0].y + t[0].h;
    full[0] = full[1] = 0;
    long long area = 0;
    int rc = 0;
    for (int i = 0; i < n; i++) {
        const Tile *a = &t[i];
        if (a->full_w) {
            if (full[0] && (full[0] != a->full_w || full[1] != a->full_h)) {
                merge_msg(d, a->path, "its frame is %dx%d, another tile's %dx%d", a->full_w,
                          a->full_h, full[0], full[1]);
                rc = -1;
            }
            full[0] = a->full_w, full[1] = a->full_h;
        }
        if (a->nch != t[0].nch) {
            merge_msg(d, a->path, "%d channels, %s has %d", a->nch, t[0].path, t[0].nch);
            rc = -1;
        }
        if (exr)
            for (int c = 0; c < a->nch && c < t[0].nch; c++)
                if (strcmp(a->info.names[c], t[0].info.names[c]) ||
                    a->info.half[c] != t[0].info.half[c]) {
                    merge_msg(d, a->path, "channel '%s' (%s) where %s has '%s' (%s)",
                              a->info.names[c], a->info.half[c] ? "half" : "float", t[0].path,
                              t[0].info.names[c], t[0].info.half[c] ? "half" : "float");
                    rc = -1;
                    break;
                }
        for (int j = 0; j < i; j++) {
            const Tile *b = &t[j];
            if (a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h &&
                b->y < a->y + a->h) {
                merge_msg(d, a->path, "its pixels %d,%d-%d,%d overlap those of %s", a->x, a->y,
                          a->x + a->w - 1, a->y + a->h - 1, b->path);
                rc = -1;
            }
        }
        x0 = a->x < x0 ? a->x : x0;
        y0 = a->y < y0 ? a->y : y0;
        x1 = a->x + a->w > x1 ? a->x + a->w : x1;
        y1 = a->y + a->h > y1 ? a->y + a->h : y1;
        area += (long long)a->w * a->h;
    }
    if (rc < 0)
        return -1;
    if (full[0] && (x0 < 0 || y0 < 0 || x1 > full[0] || y1 > full[1])) {
        merge_msg(d, out, "the tiles reach outside their %dx%d frame", full[0], full[1]);
        return -1;
    }
    if (area != (long long)(x1 - x0) * (y1 - y0)) {
        merge_msg(d, out, "the %d tiles leave %lld of the %dx%d pixels from %d,%d uncovered: "
                  "a tile is missing", n, (long long)(x1 - x0) * (y1 - y0) - area, x1 - x0,
                  y1 - y0, x0, y0);
        return -1;
    }
    if (!full[0])
        full[0] = x1, full[1] = y1;
    u[0] = x0, u[1] = y0, u[2] = x1 - x0, u[3] = y1 - y0;
    return 0;
}

/* The EXR tiles pasted into one image written to path. */
static int write_exr(DisplayCtx *d, const char *path, const char *out, const Tile *t, int n,
                     const int u[4], const int full[2])
{
    int nch = t[0].nch, half = 0, float_z = 0;
    const char *names[DISPLAY_EXR_MAX_CHANNELS];
    for (int c = 0; c < nch; c++) {
        names[c] = t[0].info.names[c];
        if (t[0].info.half[c])
            half = 1;
        else if (strcmp(names[c], "Z") == 0)
            float_z = 1;
    }
    for (int c = 0; c < nch && half; c++)
        if (!t[0].info.half[c] && strcmp(names[c], "Z") != 0) {
            merge_msg(d, out, "channel '%s' is float and others half: not written", names[c]);
            return -1;
        }
    if (nch > DISPLAY_MAX_CHANNELS) {
        merge_msg(d, out, "%d channels (at most %d are written)", nch, DISPLAY_MAX_CHANNELS);
        return -1;
    }
    size_t np = (size_t)u[2] * (size_t)u[3] * (size_t)nch;
    float *px = sl_try_malloc(np * sizeof(float));
    if (!px) {
        merge_msg(d, out, "out of memory for its %dx%d pixels", u[2], u[3]);
        return -1;
    }
    for (int i = 0; i < n; i++)
        for (int y = 0; y < t[i].h; y++)
            memcpy(px + (((size_t)(t[i].y - u[1] + y) * (size_t)u[2]) + (size_t)(t[i].x - u[0])) *
                            (size_t)nch,
                   t[i].px + (size_t)y * (size_t)t[i].w * (size_t)nch,
                   (size_t)t[i].w * (size_t)nch * sizeof(float));
    int origin[4] = {u[0], u[1], full[0], full[1]};
    int whole = u[0] == 0 && u[1] == 0 && u[2] == full[0] && u[3] == full[1];
    char err[512];
    int rc = display_write_exr_named(path, u[2], u[3], whole ? NULL : origin, nch, names, px,
                                     half, float_z, t[0].info.compressed, err, sizeof err);
    sl_free(px);
    if (rc < 0)
        merge_msg(d, out, "cannot write the image: %s", err);
    return rc;
}

int merge_images(DisplayCtx *d, const char *out, const char *const *tiles, int n)
{
    if (n < 1) {
        merge_msg(d, out, "no tiles to join");
        return -1;
    }
    int exr = is_exr(out), rc = 0;
    MergeBridge b = {0};
    Tile *t = sl_calloc((size_t)n, sizeof *t);
    for (int i = 0; i < n; i++) {
        t[i].path = tiles[i];
        if (read_tile(d, &b, &t[i], exr) < 0)
            rc = -1;
    }
    int u[4], full[2];
    if (rc == 0)
        rc = check_tiles(d, out, t, n, exr, u, full);
    size_t len = strlen(out) + 16;
    char *tmp = sl_malloc(len);
    snprintf(tmp, len, "%s.part", out);
    if (rc == 0) {
        if (exr) {
            rc = write_exr(d, tmp, out, t, n, u, full);
        } else {
            char err[512];
            rc = b.merge(tmp, out, tiles, n, u, full, err, sizeof err);
            if (rc < 0)
                merge_msg(d, out, "cannot join the tiles: %s", err);
        }
        if (rc == 0 && rename(tmp, out) != 0) {
            merge_msg(d, out, "cannot rename '%s' to it: %s", tmp, strerror(errno));
            rc = -1;
        }
        if (rc < 0)
            remove(tmp);
    }
    if (rc < 0)
        fprintf(d->diag ? d->diag : stderr, "%s: error: not written (%d tile%s)\n", out, n,
                n == 1 ? "" : "s");
    sl_free(tmp);
    for (int i = 0; i < n; i++)
        sl_free(t[i].px);
    sl_free(t);
    bridge_close(b.dl);
    return rc;
}
