/* bake2tex.c: a bake file (bake() in a shader, render/bake.h) to a
 * MIP-mapped texture that texture() reads back, as PRMan's
 * `txmake -bake` does.
 *
 *   bake2tex [--size W [H]] [--keep IMAGE.exr] IN.bake... OUT.tx
 *
 *   --size W [H]   the texture's resolution (default: the smallest power
 *                  of two whose square holds the samples, at least 16 and
 *                  at most 4096; H defaults to W)
 *   --keep FILE    also write the filled image, before MIP-mapping, as a
 *                  float EXR
 *
 * Texel (i, j) has its centre at s = (i + .5) / W, t = (j + .5) / H, row 0
 * at t = 0 (the texture() convention). Samples outside [0, 1]^2 are
 * dropped and counted. The image is made by pull-push over a pyramid of
 * levels W x H, W/2 x H/2, ... 1 x 1: every sample (s, t, value) is added
 * to the four texel centres around it at every level, each by its
 * bilinear weight; then from the top level down a texel is its samples'
 * weighted mean, blended with the level above (bilinear at its centre)
 * where its weight is below 1, and taken wholly from above where no sample
 * reached. Dense samples so come back as their local mean, and gaps fill
 * smoothly from their surroundings; every texel is finite. The texture is made by OpenImageIO's make_texture with clamp
 * wrapping (no black creeps in from outside at the borders).
 *
 * Several bake files make one texture of all their channels side by side,
 * in the order given: `bake2tex occl.bake bent.bake m.tx` puts the
 * occlusion in channel 0 and the bent-normal offset in channels 1-3, the
 * layout of Landis's Listing 5.4 (texture(m[0], ...), texture(m[1], ...)).
 * Each file is filled on its own.
 *
 * Errors (a missing or malformed bake file, one without samples inside
 * [0, 1]^2, a bad size) name the file and exit 1; usage errors exit 2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"
#include "../render/bake.h"
#include "../render/bridge.h"
#include "../render/oiio_bridge.h"

#ifndef SL_BRIDGE_PATH
#define SL_BRIDGE_PATH "liboiiobridge.so"
#endif

/* One level of the pull-push pyramid: per texel the channel sums and the
 * weight (samples counted). */
typedef struct {
    int w, h;
    float *sum;              /* w * h * nch */
    float *wt;               /* w * h */
} Level;

static void usage(void)
{
    fprintf(stderr, "usage: bake2tex [--size W [H]] [--keep IMAGE.exr] IN.bake... OUT.tx\n");
}

static int parse_size(const char *s, int *v)
{
    char *end;
    long x = strtol(s, &end, 10);
    if (end == s || *end || x < 1 || x > 16384)
        return -1;
    *v = (int)x;
    return 0;
}

static void level_alloc(Level *l, int w, int h, int nch)
{
    l->w = w, l->h = h;
    l->sum = sl_calloc((size_t)w * (size_t)h * (size_t)nch, sizeof(float));
    l->wt = sl_calloc((size_t)w * (size_t)h, sizeof(float));
}

/* Bilinear, clamped, of the filled level l at pixel coordinates (x, y)
 * (centres at +0.5): l->sum holds values there, not sums. */
static void level_sample(const Level *l, int nch, float x, float y, float *out)
{
    x -= 0.5f, y -= 0.5f;
    float fx = floorf(x), fy = floorf(y), ax = x - fx, ay = y - fy;
    int x0 = (int)fx, y0 = (int)fy, x1 = x0 + 1, y1 = y0 + 1;
    x0 = x0 < 0 ? 0 : x0 >= l->w ? l->w - 1 : x0;
    x1 = x1 < 0 ? 0 : x1 >= l->w ? l->w - 1 : x1;
    y0 = y0 < 0 ? 0 : y0 >= l->h ? l->h - 1 : y0;
    y1 = y1 < 0 ? 0 : y1 >= l->h ? l->h - 1 : y1;
    for (int c = 0; c < nch; c++) {
#define V(xx, yy) l->sum[((size_t)(yy) * (size_t)l->w + (size_t)(xx)) * (size_t)nch + (size_t)c]
        float top = V(x0, y0) + ax * (V(x1, y0) - V(x0, y0));
        float bot = V(x0, y1) + ax * (V(x1, y1) - V(x0, y1));
#undef V
        out[c] = top + ay * (bot - top);
    }
}

/* Add a sample to the four texels of level l around (s, t), each by its
 * bilinear weight (texels past the border clamp to it). */
static void splat(Level *l, int nch, const float *r)
{
    float fx = r[0] * (float)l->w - 0.5f, fy = r[1] * (float)l->h - 0.5f;
    float x0f = floorf(fx), y0f = floorf(fy), ax = fx - x0f, ay = fy - y0f;
    for (int dy = 0; dy < 2; dy++)
        for (int dx = 0; dx < 2; dx++) {
            int x = (int)x0f + dx, y = (int)y0f + dy;
            x = x < 0 ? 0 : x >= l->w ? l->w - 1 : x;
            y = y < 0 ? 0 : y >= l->h ? l->h - 1 : y;
            float w = (dx ? ax : 1.0f - ax) * (dy ? ay : 1.0f - ay);
            size_t i = (size_t)y * (size_t)l->w + (size_t)x;
            l->wt[i] += w;
            for (int c = 0; c < nch; c++)
                l->sum[i * (size_t)nch + (size_t)c] += w * r[2 + c];
        }
}

/* From the top level down, each texel becomes its samples' weighted mean,
 * blended with the level above where its weight is below 1 (all of it
 * from above where no sample reached it); level 0 then holds the image. */
static void push(Level *lv, int nlev, int nch)
{
    for (int k = nlev - 1; k >= 0; k--) {
        Level *l = &lv[k];
        for (int y = 0; y < l->h; y++)
            for (int x = 0; x < l->w; x++) {
                size_t i = (size_t)y * (size_t)l->w + (size_t)x;
                float *v = l->sum + i * (size_t)nch, up[3] = {0, 0, 0};
                float w = l->wt[i], a = w < 1.0f ? w : 1.0f;
                if (k + 1 < nlev)
                    level_sample(&lv[k + 1], nch, ((float)x + 0.5f) * 0.5f, ((float)y + 0.5f) * 0.5f, up);
                else
                    a = 1.0f;
                for (int c = 0; c < nch; c++)
                    v[c] = (w > 0 ? a * v[c] / w : 0.0f) + (1.0f - a) * up[c];
            }
    }
}

#define MAX_INPUTS 8
#define MAX_CHANNELS 16

/* A bake file read, and its samples' extent. */
typedef struct {
    const char *path;
    int nch;
    float *rec;
    size_t n;
} Baked;

/* The W x H image of one bake file, filled, into img (W * H * nch floats,
 * sl_malloc'd). 0, or -1 after a message naming the file. */
static int fill_image(const Baked *b, int W, int H, float **img)
{
    int nch = b->nch, nlev = 1;
    for (int w = W, h = H; w > 1 || h > 1; w = (w + 1) / 2, h = (h + 1) / 2)
        nlev++;
    Level *lv = sl_calloc((size_t)nlev, sizeof *lv);
    for (int k = 0, w = W, h = H; k < nlev; k++, w = (w + 1) / 2, h = (h + 1) / 2)
        level_alloc(&lv[k], w, h, nch);
    size_t inside = 0, outside = 0;
    for (size_t i = 0; i < b->n; i++) {
        const float *r = b->rec + i * (size_t)(2 + nch);
        if (!(r[0] >= 0.0f && r[0] <= 1.0f && r[1] >= 0.0f && r[1] <= 1.0f)) {
            outside++;
            continue;
        }
        for (int k = 0; k < nlev; k++)
            splat(&lv[k], nch, r);
        inside++;
    }
    if (outside)
        fprintf(stderr, "bake2tex: %s: warning: %zu of %zu samples lie outside [0,1]^2 (dropped)\n",
                b->path, outside, b->n);
    if (inside) {
        push(lv, nlev, nch);
        *img = lv[0].sum;
        lv[0].sum = NULL;
    } else {
        fprintf(stderr, "bake2tex: %s: no samples inside [0,1]^2: nothing to make a texture of\n",
                b->path);
    }
    for (int k = 0; k < nlev; k++) {
        sl_free(lv[k].sum);
        sl_free(lv[k].wt);
    }
    sl_free(lv);
    return inside ? 0 : -1;
}

int main(int argc, char **argv)
{
    int W = 0, H = 0, nin = 0;
    const char *args[MAX_INPUTS + 1], *keep = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--size")) {
            if (i + 1 >= argc || parse_size(argv[i + 1], &W) < 0) {
                fprintf(stderr, "bake2tex: --size takes a width in 1..16384 (and a height)\n");
                return 1;
            }
            i++;
            H = W;
            if (i + 1 < argc && parse_size(argv[i + 1], &H) == 0)
                i++;
        } else if (!strcmp(argv[i], "--keep")) {
            if (++i >= argc) {
                usage();
                return 2;
            }
            keep = argv[i];
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "bake2tex: unknown option '%s'\n", argv[i]);
            usage();
            return 2;
        } else if (nin == MAX_INPUTS + 1) {
            fprintf(stderr, "bake2tex: at most %d bake files\n", MAX_INPUTS);
            return 1;
        } else {
            args[nin++] = argv[i];
        }
    }
    if (nin < 2) {
        usage();
        return 2;
    }
    const char *out = args[--nin];
    Baked in[MAX_INPUTS];
    int nb = 0, total = 0, rc = 1;
    size_t most = 0;
    float *img[MAX_INPUTS] = {NULL}, *all = NULL;
    void *dl = NULL;
    char err[512];
    for (; nb < nin; nb++) {
        in[nb].path = args[nb];
        if (bake_read(args[nb], &in[nb].nch, &in[nb].rec, &in[nb].n, err, sizeof err) < 0) {
            fprintf(stderr, "bake2tex: %s\n", err);
            goto done;
        }
        total += in[nb].nch;
        most = in[nb].n > most ? in[nb].n : most;
    }
    if (total > MAX_CHANNELS) {
        fprintf(stderr, "bake2tex: %d channels: at most %d in one texture\n", total, MAX_CHANNELS);
        goto done;
    }
    if (!W) {
        W = 16;
        while ((size_t)W * (size_t)W < most && W < 4096)
            W *= 2;
        H = W;
    }
    for (int k = 0; k < nb; k++)
        if (fill_image(&in[k], W, H, &img[k]) < 0)
            goto done;
    /* the files' channels side by side, in the order given */
    size_t np = (size_t)W * (size_t)H;
    all = sl_malloc(np * (size_t)total * sizeof(float));
    for (size_t p = 0, c0 = 0; p < np; p++, c0 = 0)
        for (int k = 0; k < nb; k++)
            for (int c = 0; c < in[k].nch; c++, c0++)
                all[p * (size_t)total + c0] = img[k][p * (size_t)in[k].nch + (size_t)c];
    OiioWriteFloatImageFn write_image;
    OiioMakeTextureFn make_texture;
    dl = bridge_open(SL_BRIDGE_PATH, err, sizeof err);
    if (!dl || !BRIDGE_SYM(dl, OIIO_BRIDGE_WRITE_FLOAT_IMAGE, write_image) ||
        !BRIDGE_SYM(dl, OIIO_BRIDGE_MAKE_TEXTURE, make_texture)) {
        fprintf(stderr, "bake2tex: %s\n", dl ? "the OpenImageIO bridge lacks its image functions" : err);
        goto done;
    }
    size_t len = strlen(out) + 16;
    char *tmp = sl_malloc(len);
    snprintf(tmp, len, "%s.filled.tif", out);
    if ((keep && write_image(keep, W, H, NULL, total, all, NULL, NULL, NULL, NULL, NULL, err, sizeof err) < 0) ||
        write_image(tmp, W, H, NULL, total, all, NULL, NULL, NULL, "tiff", NULL, err, sizeof err) < 0 ||
        make_texture(OIIO_MAKE_TEXTURE, tmp, out, NULL, "clamp", "clamp", err, sizeof err) < 0)
        fprintf(stderr, "bake2tex: %s\n", err);
    else
        rc = 0;
    remove(tmp);
    sl_free(tmp);
done:
    bridge_close(dl);
    for (int k = 0; k < nb; k++) {
        sl_free(in[k].rec);
        sl_free(img[k]);
    }
    sl_free(all);
    return rc;
}
