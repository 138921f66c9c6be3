/* display.c: the display drivers (see display.h).
 *
 * Arranged as: the scalar conversions (half, quantisers); the EXR writer
 * (rows in order, one chunk of them held in per-channel planes) and reader
 * over OpenEXRCore (3.1.5 decodes 4-channel half files into interleaved
 * float with the channels reversed, and the library keeps channels sorted
 * by name, so everything is matched by name); the bridge loader (dlopen on
 * first use); and the displays of a frame, each opened when the film's
 * first rows arrive, fed row by row (the format picked, exposure applied,
 * non-finite values cleaned, quantised) and closed at the end, with errors
 * reported under the image name. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <openexr.h>
#include "display.h"
#include "bridge.h"
#include "image_int.h"
#include "oiio_bridge.h"
#include "../base/base.h"
#include "frames.h"

#ifndef SL_BRIDGE_PATH
#define SL_BRIDGE_PATH "liboiiobridge.so"
#endif

/* ---- conversions ------------------------------------------------------- */

uint16_t display_float_to_half(float f)
{
    uint32_t x;
    memcpy(&x, &f, sizeof x);
    uint16_t sign = (uint16_t)((x >> 16) & 0x8000u);
    uint32_t ax = x & 0x7fffffffu;
    if (ax > 0x7f800000u)
        return sign | 0x7e00u;                 /* NaN stays NaN (callers clean first) */
    if (ax >= 0x477fe000u)
        return sign | 0x7bffu;                 /* >= 65504 (and Inf): the largest half */
    if (ax < 0x38800000u) {
        /* Below 2^-14: a subnormal half, m * 2^-24, rounded to nearest even;
         * 1024 comes out as the smallest normal, which is the right code. */
        float m = nearbyintf(fabsf(f) * 16777216.0f);
        return sign | (uint16_t)m;
    }
    uint32_t e = (ax >> 23) - 127 + 15;
    uint32_t m = ax & 0x7fffffu;
    uint32_t h = (e << 10) | (m >> 13);
    uint32_t rem = m & 0x1fffu;
    if (rem > 0x1000u || (rem == 0x1000u && (h & 1u)))
        h++;
    return sign | (uint16_t)h;
}

float display_half_to_float(uint16_t h)
{
    uint32_t sign = (uint32_t)(h & 0x8000u) << 16;
    uint32_t e = (h >> 10) & 0x1fu, m = h & 0x3ffu;
    uint32_t x;
    if (e == 0) {
        float v = ldexpf((float)m, -24);
        return (h & 0x8000u) ? -v : v;
    } else if (e == 31) {
        x = sign | 0x7f800000u | (m << 13);
    } else {
        x = sign | ((e - 15 + 127) << 23) | (m << 13);
    }
    float f;
    memcpy(&f, &x, sizeof f);
    return f;
}

uint8_t display_quantize8(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return (uint8_t)(v * 255.0f + 0.5f);
}

uint16_t display_quantize16(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 65535;
    return (uint16_t)(v * 65535.0f + 0.5f);
}

/* ---- EXR --------------------------------------------------------------- */

typedef struct {
    char msg[256];
} ExrErr;

static void exr_on_error(exr_const_context_t ctx, exr_result_t code, const char *msg)
{
    void *ud = NULL;
    if (ctx && exr_get_user_data(ctx, &ud) == EXR_ERR_SUCCESS && ud) {
        ExrErr *e = ud;
        if (!e->msg[0])
            snprintf(e->msg, sizeof e->msg, "%s", msg ? msg : exr_get_default_error_message(code));
    }
}

static void exr_report(const char *path, exr_result_t rv, const ExrErr *e, char *err, size_t errlen)
{
    snprintf(err, errlen, "%s: %s", path, e->msg[0] ? e->msg : exr_get_default_error_message(rv));
}

static const char *const exr_rgba_names[4] = {"R", "G", "B", "A"};

int display_write_exr(const char *path, int w, int h, int nchannels, const float *pixels,
                      int half, int compress, char *err, size_t errlen)
{
    if (nchannels != 3 && nchannels != 4) {
        snprintf(err, errlen, "%s: bad image size or channel count", path);
        return -1;
    }
    return display_write_exr_named(path, w, h, NULL, nchannels, exr_rgba_names, pixels, half, 0,
                                   compress, err, errlen);
}

struct ExrOut {
    char *path;
    exr_context_t ctx;
    ExrErr ee;
    exr_encode_pipeline_t enc;
    int enc_started;
    int w, h, nchannels, lines, row, failed;
    int x0, y0;                /* the data window's origin */
    const char *names[8];
    int chalf[8];
    unsigned char *planes;     /* a chunk of rows, per channel, room for floats */
};

static int exr_out_fail(ExrOut *o, exr_result_t rv, char *err, size_t errlen)
{
    exr_report(o->path, rv, &o->ee, err, errlen);
    o->failed = 1;
    return -1;
}

ExrOut *display_exr_open(const char *path, const DisplayWindow *win, int nchannels,
                         const char *const *names, int half, int float_z, int compress,
                         char *err, size_t errlen)
{
    int w = win->w, h = win->h;
    if (w <= 0 || h <= 0 || nchannels < 1 || nchannels > 8 || win->x < 0 || win->y < 0 ||
        win->x + w > win->full_w || win->y + h > win->full_h) {
        snprintf(err, errlen, "%s: bad image size or channel count", path);
        return NULL;
    }
    ExrOut *o = sl_calloc(1, sizeof *o);
    o->path = sl_strdup(path);
    o->w = w, o->h = h, o->nchannels = nchannels;
    o->x0 = win->x, o->y0 = win->y;
    for (int c = 0; c < nchannels; c++) {
        o->names[c] = names[c];
        o->chalf[c] = half && !(float_z && strcmp(names[c], "Z") == 0);
    }
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_on_error;
    init.user_data = &o->ee;
    int part = 0;
    exr_result_t rv = exr_start_write(&o->ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS)
        goto fail;
    if ((rv = exr_add_part(o->ctx, "main", EXR_STORAGE_SCANLINE, &part)) != EXR_ERR_SUCCESS)
        goto fail;
    exr_compression_t comp = compress ? EXR_COMPRESSION_ZIP : EXR_COMPRESSION_NONE;
    if (win->x == 0 && win->y == 0 && win->full_w == w && win->full_h == h) {
        rv = exr_initialize_required_attr_simple(o->ctx, part, w, h, comp);
    } else {
        exr_attr_box2i_t dataw, dispw;
        dataw.min.x = win->x, dataw.min.y = win->y;
        dataw.max.x = win->x + w - 1, dataw.max.y = win->y + h - 1;
        dispw.min.x = dispw.min.y = 0;
        dispw.max.x = win->full_w - 1, dispw.max.y = win->full_h - 1;
        exr_attr_v2f_t swc;
        swc.x = swc.y = 0.0f;
        rv = exr_initialize_required_attr(o->ctx, part, &dispw, &dataw, 1.0f, &swc, 1.0f,
                                          EXR_LINEORDER_INCREASING_Y, comp);
    }
    if (rv != EXR_ERR_SUCCESS)
        goto fail;
    for (int c = 0; c < nchannels; c++)
        if ((rv = exr_add_channel(o->ctx, part, names[c], o->chalf[c] ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT,
                                  strcmp(names[c], "Z") == 0 ? EXR_PERCEPTUALLY_LINEAR : EXR_PERCEPTUALLY_LOGARITHMIC,
                                  1, 1)) != EXR_ERR_SUCCESS)
            goto fail;
    if ((rv = exr_write_header(o->ctx)) != EXR_ERR_SUCCESS)
        goto fail;
    int32_t lines = 1;
    if ((rv = exr_get_scanlines_per_chunk(o->ctx, part, &lines)) != EXR_ERR_SUCCESS || lines < 1)
        goto fail;
    o->lines = lines;
    /* every plane has room for floats; a half one uses the first half */
    size_t bytes = (size_t)lines * (size_t)w * 4 * (size_t)nchannels;
    o->planes = sl_try_malloc(bytes);
    if (!o->planes) {
        snprintf(err, errlen, "%s: out of memory for its %zu-byte chunk of %d rows in EXR planes",
                 path, bytes, lines);
        o->failed = 1;
        display_exr_close(o, NULL, 0);
        remove(path);
        return NULL;
    }
    return o;
fail:
    exr_report(path, rv, &o->ee, err, errlen);
    o->failed = 1;
    int started = o->ctx != NULL;
    display_exr_close(o, NULL, 0);
    if (started)
        remove(path);
    return NULL;
}

/* Encodes the rows held (a chunk, or the short last one). */
static int exr_out_chunk(ExrOut *o, int nrows, char *err, size_t errlen)
{
    int y = o->row - nrows;
    exr_chunk_info_t ci;
    exr_result_t rv = exr_write_scanline_chunk_info(o->ctx, 0, o->y0 + y, &ci);
    if (rv != EXR_ERR_SUCCESS)
        return exr_out_fail(o, rv, err, errlen);
    rv = o->enc_started ? exr_encoding_update(o->ctx, 0, &ci, &o->enc)
                        : exr_encoding_initialize(o->ctx, 0, &ci, &o->enc);
    if (rv != EXR_ERR_SUCCESS)
        return exr_out_fail(o, rv, err, errlen);
    size_t plane = (size_t)o->lines * (size_t)o->w * 4;
    for (int k = 0; k < o->enc.channel_count; k++) {
        exr_coding_channel_info_t *ch = &o->enc.channels[k];
        int c = 0;
        while (c < o->nchannels && strcmp(ch->channel_name, o->names[c]) != 0)
            c++;
        if (c == o->nchannels)
            return exr_out_fail(o, EXR_ERR_INVALID_ARGUMENT, err, errlen);
        size_t bpe = o->chalf[c] ? 2 : 4;
        ch->user_bytes_per_element = (int16_t)bpe;
        ch->user_data_type = o->chalf[c] ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT;
        ch->user_pixel_stride = (int32_t)bpe;
        ch->user_line_stride = (int32_t)((size_t)o->w * bpe);
        ch->encode_from_ptr = o->planes + (size_t)c * plane;
    }
    if (!o->enc_started) {
        if ((rv = exr_encoding_choose_default_routines(o->ctx, 0, &o->enc)) != EXR_ERR_SUCCESS)
            return exr_out_fail(o, rv, err, errlen);
        o->enc_started = 1;
    }
    if ((rv = exr_encoding_run(o->ctx, 0, &o->enc)) != EXR_ERR_SUCCESS)
        return exr_out_fail(o, rv, err, errlen);
    return 0;
}

int display_exr_rows(ExrOut *o, const float *pixels, int nrows, char *err, size_t errlen)
{
    if (o->failed || o->row + nrows > o->h) {
        snprintf(err, errlen, "%s: rows past the image", o->path);
        return -1;
    }
    size_t plane = (size_t)o->lines * (size_t)o->w * 4;
    for (int r = 0; r < nrows; r++) {
        int at = o->row % o->lines;
        const float *src = pixels + (size_t)r * (size_t)o->w * (size_t)o->nchannels;
        for (int c = 0; c < o->nchannels; c++) {
            unsigned char *pl = o->planes + (size_t)c * plane;
            if (o->chalf[c]) {
                uint16_t *dst = (uint16_t *)(void *)pl + (size_t)at * (size_t)o->w;
                for (int x = 0; x < o->w; x++)
                    dst[x] = display_float_to_half(src[(size_t)x * (size_t)o->nchannels + (size_t)c]);
            } else {
                float *dst = (float *)(void *)pl + (size_t)at * (size_t)o->w;
                for (int x = 0; x < o->w; x++)
                    dst[x] = src[(size_t)x * (size_t)o->nchannels + (size_t)c];
            }
        }
        o->row++;
        if (o->row % o->lines == 0 || o->row == o->h) {
            int n = o->row % o->lines ? o->row % o->lines : o->lines;
            if (exr_out_chunk(o, n, err, errlen) < 0)
                return -1;
        }
    }
    return 0;
}

int display_exr_close(ExrOut *o, char *err, size_t errlen)
{
    int rc = o->failed ? -1 : 0;
    if (rc == 0 && o->row < o->h) {
        if (err)
            snprintf(err, errlen, "%s: %d of its %d rows were written", o->path, o->row, o->h);
        rc = -1;
    }
    if (o->ctx) {
        exr_encoding_destroy(o->ctx, &o->enc);
        exr_result_t frv = exr_finish(&o->ctx);
        if (rc == 0 && frv != EXR_ERR_SUCCESS && err) {
            exr_report(o->path, frv, &o->ee, err, errlen);
            rc = -1;
        }
    }
    sl_free(o->planes);
    sl_free(o->path);
    sl_free(o);
    return rc;
}

int display_write_exr_named(const char *path, int w, int h, const int origin[4], int nchannels,
                            const char *const *names, const float *pixels, int half,
                            int float_z, int compress, char *err, size_t errlen)
{
    DisplayWindow win = {w, h, 0, 0, w, h};
    if (origin) {
        win.x = origin[0], win.y = origin[1];
        win.full_w = origin[2], win.full_h = origin[3];
    }
    ExrOut *o = display_exr_open(path, &win, nchannels, names, half, float_z, compress, err,
                                 errlen);
    if (!o)
        return -1;
    int rc = display_exr_rows(o, pixels, h, err, errlen);
    char cerr[512] = "";
    if (display_exr_close(o, cerr, sizeof cerr) < 0 && rc == 0) {
        snprintf(err, errlen, "%s", cerr);
        rc = -1;
    }
    return rc;
}

/* Output position of a channel: R, G, B, A first, then the rest. */
static int exr_channel_rank(const char *name)
{
    for (int i = 0; i < 4; i++)
        if (strcmp(name, exr_rgba_names[i]) == 0)
            return i;
    return 4;
}

int display_read_exr(const char *path, int *w, int *h, int *nchannels, float **pixels,
                     char *err, size_t errlen)
{
    return display_read_exr_info(path, NULL, w, h, nchannels, pixels, err, errlen);
}

int display_read_exr_info(const char *path, DisplayExrInfo *info, int *w, int *h,
                          int *nchannels, float **pixels, char *err, size_t errlen)
{
    *pixels = NULL;
    ExrErr ee = {{0}};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_on_error;
    init.user_data = &ee;
    exr_context_t ctx = NULL;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    int dec_started = 0, rc = -1, nch = 0;
    float *planes = NULL;
    int *order = NULL;       /* file channel index -> output channel */
    const exr_attr_chlist_t *chl = NULL;
    exr_attr_box2i_t dw;
    exr_storage_t storage;
    size_t npix = 0;
    int W = 0, H = 0;
    exr_result_t rv = exr_start_read(&ctx, path, &init);
    if (rv != EXR_ERR_SUCCESS)
        goto fail;
    if ((rv = exr_get_storage(ctx, 0, &storage)) != EXR_ERR_SUCCESS)
        goto fail;
    if (storage != EXR_STORAGE_SCANLINE) {
        snprintf(ee.msg, sizeof ee.msg, "only scanline EXR files can be read");
        goto fail;
    }
    if ((rv = exr_get_data_window(ctx, 0, &dw)) != EXR_ERR_SUCCESS ||
        (rv = exr_get_channels(ctx, 0, &chl)) != EXR_ERR_SUCCESS)
        goto fail;
    W = dw.max.x - dw.min.x + 1;
    H = dw.max.y - dw.min.y + 1;
    nch = chl->num_channels;
    if (W <= 0 || H <= 0 || W > 65536 || H > 65536 || nch <= 0 ||
        nch > DISPLAY_EXR_MAX_CHANNELS) {
        snprintf(ee.msg, sizeof ee.msg, "unsupported image size %dx%d with %d channels", W, H, nch);
        goto fail;
    }
    order = sl_malloc(sizeof(int) * (size_t)nch);
    /* Ranked order: R G B A, then the others, keeping the file's (sorted) order. */
    {
        int next = 0;
        for (int rank = 0; rank <= 4; rank++)
            for (int i = 0; i < nch; i++) {
                const exr_attr_chlist_entry_t *e = &chl->entries[i];
                if (exr_channel_rank(e->name.str) == rank)
                    order[i] = next++;
                if (rank == 0 && (e->x_sampling != 1 || e->y_sampling != 1)) {
                    snprintf(ee.msg, sizeof ee.msg, "subsampled channel '%s' is not supported",
                             e->name.str);
                    goto fail;
                }
            }
    }
    if (info) {
        exr_attr_box2i_t disp;
        exr_compression_t comp;
        if ((rv = exr_get_display_window(ctx, 0, &disp)) != EXR_ERR_SUCCESS ||
            (rv = exr_get_compression(ctx, 0, &comp)) != EXR_ERR_SUCCESS)
            goto fail;
        info->x = dw.min.x;
        info->y = dw.min.y;
        info->full_x = disp.min.x;
        info->full_y = disp.min.y;
        info->full_w = disp.max.x - disp.min.x + 1;
        info->full_h = disp.max.y - disp.min.y + 1;
        info->compressed = comp != EXR_COMPRESSION_NONE;
        for (int i = 0; i < nch; i++) {
            snprintf(info->names[order[i]], sizeof info->names[0], "%s", chl->entries[i].name.str);
            info->half[order[i]] = chl->entries[i].pixel_type == EXR_PIXEL_HALF;
        }
    }
    npix = (size_t)W * (size_t)H;
    planes = sl_calloc(npix * (size_t)nch, sizeof(float));
    int32_t lines = 1;
    if ((rv = exr_get_scanlines_per_chunk(ctx, 0, &lines)) != EXR_ERR_SUCCESS || lines < 1)
        goto fail;
    for (int y = dw.min.y; y <= dw.max.y; y += lines) {
        exr_chunk_info_t ci;
        if ((rv = exr_read_scanline_chunk_info(ctx, 0, y, &ci)) != EXR_ERR_SUCCESS)
            goto fail;
        rv = dec_started ? exr_decoding_update(ctx, 0, &ci, &dec)
                         : exr_decoding_initialize(ctx, 0, &ci, &dec);
        if (rv != EXR_ERR_SUCCESS)
            goto fail;
        int row = ci.start_y - dw.min.y;
        if (row < 0 || row + ci.height > H) {
            snprintf(ee.msg, sizeof ee.msg, "chunk outside the data window");
            goto fail;
        }
        for (int k = 0; k < dec.channel_count; k++) {
            exr_coding_channel_info_t *ch = &dec.channels[k];
            int c = -1;
            for (int i = 0; i < nch; i++)
                if (strcmp(chl->entries[i].name.str, ch->channel_name) == 0)
                    c = order[i];
            if (c < 0) {
                ch->decode_to_ptr = NULL;
                continue;
            }
            ch->user_bytes_per_element = 4;
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_pixel_stride = 4;
            ch->user_line_stride = W * 4;
            ch->decode_to_ptr = (uint8_t *)(planes + (size_t)c * npix + (size_t)row * (size_t)W);
        }
        if (!dec_started) {
            if ((rv = exr_decoding_choose_default_routines(ctx, 0, &dec)) != EXR_ERR_SUCCESS)
                goto fail;
            dec_started = 1;
        }
        if ((rv = exr_decoding_run(ctx, 0, &dec)) != EXR_ERR_SUCCESS)
            goto fail;
    }
    {
        float *out = sl_malloc(npix * (size_t)nch * sizeof(float));
        for (int c = 0; c < nch; c++)
            for (size_t i = 0; i < npix; i++)
                out[i * (size_t)nch + (size_t)c] = planes[(size_t)c * npix + i];
        *pixels = out;
        *w = W;
        *h = H;
        *nchannels = nch;
    }
    rc = 0;
fail:
    if (rc < 0)
        exr_report(path, rv, &ee, err, errlen);
    if (ctx) {
        exr_decoding_destroy(ctx, &dec);
        exr_finish(&ctx);
    }
    sl_free(planes);
    sl_free(order);
    return rc;
}

/* ---- the bridge -------------------------------------------------------- */

void display_init(DisplayCtx *d, FILE *diag)
{
    memset(d, 0, sizeof *d);
    d->diag = diag;
    d->bridge_path = SL_BRIDGE_PATH;
}

void display_close(DisplayCtx *d)
{
    bridge_close(d->bridge);
    d->bridge = NULL;
    d->open_image = NULL;
    d->write_rows = NULL;
    d->close_image = NULL;
    d->read_image = NULL;
    d->free_image = NULL;
}

int display_bridge_loaded(const DisplayCtx *d) { return d->bridge != NULL; }

static int display_load_bridge(DisplayCtx *d, char *err, size_t errlen)
{
    if (d->bridge)
        return 0;
    if (d->bridge_failed) {
        snprintf(err, errlen, "the OpenImageIO bridge '%s' is unavailable", d->bridge_path);
        return -1;
    }
    void *h = bridge_open(d->bridge_path, err, errlen);
    if (!h) {
        d->bridge_failed = 1;
        return -1;
    }
    if (!BRIDGE_SYM(h, OIIO_BRIDGE_OPEN_IMAGE, d->open_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_WRITE_ROWS, d->write_rows) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_CLOSE_IMAGE, d->close_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_READ_IMAGE, d->read_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_FREE, d->free_image)) {
        snprintf(err, errlen, "'%s' lacks the bridge functions", d->bridge_path);
        bridge_close(h);
        d->bridge_failed = 1;
        return -1;
    }
    d->bridge = h;
    return 0;
}

int display_read_image(DisplayCtx *d, const char *path, int *w, int *h, int *nchannels,
                       float **pixels, char *err, size_t errlen)
{
    *pixels = NULL;
    if (display_load_bridge(d, err, errlen) < 0)
        return -1;
    float *p = NULL;
    if (d->read_image(path, w, h, nchannels, &p, err, errlen) < 0)
        return -1;
    size_t n = (size_t)*w * (size_t)*h * (size_t)*nchannels;
    *pixels = sl_malloc(n * sizeof(float));
    memcpy(*pixels, p, n * sizeof(float));
    d->free_image(p);
    return 0;
}

/* ---- writing displays -------------------------------------------------- */

typedef enum { FMT_UNKNOWN, FMT_EXR, FMT_PNG, FMT_TIFF } ImageFormat;

static const struct { const char *type; DisplayDriver driver; } display_drivers[] = {
    {"file", DRIVER_FILE},         {"tiff", DRIVER_TIFF},      {"png", DRIVER_PNG},
    {"openexr", DRIVER_EXR},       {"exr", DRIVER_EXR},        {"zfile", DRIVER_DEPTH},
    {"shadow", DRIVER_DEPTH},      {"framebuffer", DRIVER_VIEWER}, {"it", DRIVER_VIEWER},
    {"piqsl", DRIVER_VIEWER},      {"x11", DRIVER_VIEWER},     {"windows", DRIVER_VIEWER},
};

DisplayDriver display_driver(const char *type)
{
    for (size_t i = 0; type && i < sizeof display_drivers / sizeof display_drivers[0]; i++)
        if (strcmp(display_drivers[i].type, type) == 0)
            return display_drivers[i].driver;
    return DRIVER_UNKNOWN;
}

/* The format the name's extension says, else FMT_UNKNOWN. */
static ImageFormat display_name_format(const char *name)
{
    const char *dot = strrchr(name, '.');
    if (dot && !strchr(dot, '/')) {
        if (strcasecmp(dot, ".exr") == 0)
            return FMT_EXR;
        if (strcasecmp(dot, ".png") == 0)
            return FMT_PNG;
        if (strcasecmp(dot, ".tif") == 0 || strcasecmp(dot, ".tiff") == 0)
            return FMT_TIFF;
    }
    return FMT_UNKNOWN;
}

/* The extension's format, else the driver's ("file", unknown drivers and
 * viewers: TIFF). */
static ImageFormat display_format(const DisplaySpec *spec)
{
    ImageFormat f = display_name_format(spec->name);
    if (f != FMT_UNKNOWN)
        return f;
    switch (display_driver(spec->type)) {
    case DRIVER_EXR: return FMT_EXR;
    case DRIVER_PNG: return FMT_PNG;
    default: return FMT_TIFF;
    }
}

/* The format OIIO must write when the name's extension does not say it
 * ("dof.0154" of type "tiff"): its name, else NULL (the extension says). */
static const char *display_oiio_format(const DisplaySpec *spec, ImageFormat fmt)
{
    if (display_name_format(spec->name) != FMT_UNKNOWN)
        return NULL;
    return fmt == FMT_TIFF ? "tiff" : fmt == FMT_PNG ? "png" : fmt == FMT_EXR ? "openexr" : NULL;
}

__attribute__((format(printf, 4, 5)))
static void display_msg(DisplayCtx *d, const char *name, const char *level, const char *fmt, ...)
{
    FILE *out = d->diag ? d->diag : stderr;
    va_list ap;
    va_start(ap, fmt);
    fprintf(out, "%s: %s: ", name, level);
    vfprintf(out, fmt, ap);
    fputc('\n', out);
    va_end(ap);
}

/* The pixels a display writes: the CropWindow's, else the whole image. */
static void display_rect(const DisplaySpec *spec, int width, int height, int rect[4])
{
    if (spec->have_crop && spec->crop[2] >= spec->crop[0] && spec->crop[3] >= spec->crop[1] &&
        spec->crop[2] < width && spec->crop[3] < height && spec->crop[0] >= 0 &&
        spec->crop[1] >= 0) {
        memcpy(rect, spec->crop, sizeof spec->crop);
    } else {
        rect[0] = rect[1] = 0;
        rect[2] = width - 1;
        rect[3] = height - 1;
    }
}

/* Exposure on a colour component, sign kept (filter lobes go negative). */
static float display_expose(const DisplaySpec *spec, float v)
{
    if (!spec->have_exposure || (spec->gain == 1.0f && spec->gamma == 1.0f))
        return v;
    float g = v * spec->gain;
    if (spec->gamma == 1.0f)
        return g;
    return g >= 0.0f ? powf(g, 1.0f / spec->gamma) : -powf(-g, 1.0f / spec->gamma);
}

/* Quantize "rgba": round(one * v + dither * r), r in [-1, 1) from a hash of
 * the pixel and channel (the same every run), clamped to min..max and to
 * what `bits` hold. */
static unsigned display_quantize(const DisplaySpec *spec, float v, size_t i, int bits)
{
    uint32_t hsh = (uint32_t)i * 0x9e3779b1u;
    hsh ^= hsh >> 15;
    hsh *= 0x85ebca6bu;
    hsh ^= hsh >> 13;
    double r = (double)(hsh >> 8) / 8388608.0 - 1.0;
    double q = nearbyint((double)spec->qone * v + spec->qdither * r);
    double lo = spec->qmin > 0 ? spec->qmin : 0, top = bits == 16 ? 65535.0 : 255.0;
    double hi = spec->qmax < top ? spec->qmax : top;
    q = q < lo ? lo : q > hi ? hi : q;
    return (unsigned)q;
}

int display_mode_parts(const char *m, int *rgb, int *a, int *z)
{
    *rgb = *a = *z = 0;
    if (!m || !*m)
        m = "rgb";
    if (!strncmp(m, "rgb", 3))
        *rgb = 1, m += 3;
    if (*m == 'a')
        *a = 1, m++;
    if (*m == 'z')
        *z = 1, m++;
    return *m == 0 && (*rgb || *a || *z);
}

/* The film planes and channel names of a display of output variables:
 * one float is "Y", one triple "R", "G", "B"; several side by side take
 * "R", "G", "B", "A" in order while they fit in four (the chapter's
 * occlusion map: its occlusion in R, the bent normal in G, B and A), and
 * beyond that each its own name ("occl", "bent.R", ...). */
static int display_var_channels(DisplayCtx *d, const DisplaySpec *spec, const Film *film,
                                int aov[], int aov_nch[], const char *names[],
                                char vnames[][72], int *nch)
{
    static const char *const rgba[4] = {"R", "G", "B", "A"}, *const rgb[3] = {"R", "G", "B"};
    int total = 0;
    for (int k = 0; k < spec->nvars; k++) {
        aov[k] = -1;
        for (int i = 0; i < film->naov && film->aov_names; i++)
            if (!strcmp(film->aov_names[i], spec->vars[k]))
                aov[k] = i;
        if (aov[k] < 0) {
            display_msg(d, spec->name, "error", "no output variable '%s' was rendered",
                        spec->vars[k]);
            d->nerrors++;
            return -1;
        }
        aov_nch[k] = spec->var_channels[k] == 1 ? 1 : 3;
        total += aov_nch[k];
    }
    if (spec->nvars == 0 || total > DISPLAY_MAX_CHANNELS) {
        display_msg(d, spec->name, "error", "%d channels of output variables (1 to %d can be "
                    "written)", total, DISPLAY_MAX_CHANNELS);
        d->nerrors++;
        return -1;
    }
    int n = 0;
    for (int k = 0; k < spec->nvars; k++)
        for (int c = 0; c < aov_nch[k]; c++, n++) {
            if (total == 1)
                names[n] = "Y";
            else if (total <= 4)
                names[n] = rgba[n];
            else if (aov_nch[k] == 1)
                names[n] = spec->vars[k];
            else {
                snprintf(vnames[n], sizeof vnames[n], "%.63s.%s", spec->vars[k], rgb[c]);
                names[n] = vnames[n];
            }
        }
    *nch = n;
    return 0;
}

/* One display being written as the film's rows arrive: its channels, the
 * rectangle it writes, one row converted at a time, and the open file (an
 * EXR through OpenEXRCore, anything else through the bridge). */
typedef enum { OUT_EXR, OUT_QUANT, OUT_FLOAT } OutKind;

typedef struct {
    DisplaySpec spec;
    char *name;               /* the file written (a viewer's gets ".tif") */
    OutKind kind;
    int depth;                /* a depth display: Z alone with the view's matrices */
    int standard, has_rgb, has_a, has_z;
    int aov[DISPLAY_MAX_VARS], aov_nch[DISPLAY_MAX_VARS];
    int nch;
    const char *names[DISPLAY_MAX_CHANNELS];
    char vnames[DISPLAY_MAX_CHANNELS][72];
    int rect[4], w, h;
    int origin[4];            /* where the pixels sit in the frame (x, y, width, height) */
    const int *org;           /* origin, or NULL when they are the whole frame */
    int bits, quant;
    size_t bad;               /* non-finite values replaced by 0 */
    float *row;               /* one row, w * nch floats */
    void *qrow;               /* the row quantised */
    ExrOut *exr;
    ImageIntOut *ints;        /* an integer PNG/TIFF with no origin: libpng, libtiff */
    void *oiio;
    int failed;
} DisplayOut;

struct DisplayStream {
    DisplayCtx *d;
    const Options *opt;
    int opened, open_failed;
    SL_BUF(DisplayOut *) out;
};

static void display_fail(DisplayCtx *d, DisplayOut *o, const char *err)
{
    /* The EXR writer and the bridge name the path themselves. */
    size_t nl = strlen(o->spec.name);
    const char *why = strncmp(err, o->spec.name, nl) == 0 && err[nl] == ':' ? err + nl + 2 : err;
    display_msg(d, o->spec.name, "error", "cannot write image: %s", why);
    d->nerrors++;
    o->failed = 1;
}

static int display_out_bridge(DisplayCtx *d, DisplayOut *o)
{
    char err[512];
    if (display_load_bridge(d, err, sizeof err) < 0) {
        if (o->depth) {
            display_msg(d, o->spec.name, "error", "%s", err);
            d->nerrors++;
        } else {
            display_fail(d, o, err);
        }
        return -1;
    }
    return 0;
}

static void display_out_free(DisplayOut *o)
{
    if (o->exr)
        display_exr_close(o->exr, NULL, 0);
    if (o->ints) {
        char ignored[8];
        image_int_close(o->ints, ignored, sizeof ignored);
    }
    sl_free(o->name);
    sl_free(o->row);
    sl_free(o->qrow);
    sl_free(o);
}

/* Opens the display for the film (its size, output variables and view):
 * NULL after a message when it cannot be written. */
static DisplayOut *display_out_open(DisplayCtx *d, const DisplaySpec *spec_in, const Film *film)
{
    char err[512];
    DisplayOut *o = sl_calloc(1, sizeof *o);
    o->spec = *spec_in;
    o->name = sl_strdup(spec_in->name);
    DisplaySpec *spec = &o->spec;
    spec->name = o->name;
    o->depth = (spec->mode && strcmp(spec->mode, "z") == 0) || spec->depth_file;
    DisplayDriver driver = display_driver(spec->type);
    if (!o->depth) {
        o->standard = display_mode_parts(spec->mode, &o->has_rgb, &o->has_a, &o->has_z);
        if (o->standard) {
            if (o->has_rgb)
                o->names[o->nch++] = "R", o->names[o->nch++] = "G", o->names[o->nch++] = "B";
            if (o->has_a)
                o->names[o->nch++] = "A";
            if (o->has_z)
                o->names[o->nch++] = "Z";
        } else if (display_var_channels(d, spec, film, o->aov, o->aov_nch, o->names, o->vnames,
                                        &o->nch) < 0) {
            display_out_free(o);
            return NULL;
        }
        if (driver == DRIVER_VIEWER && display_name_format(spec->name) == FMT_UNKNOWN) {
            /* no viewer: the image goes to a file of the display's name */
            size_t len = strlen(spec->name) + 5;
            char *file = sl_malloc(len);
            snprintf(file, len, "%s.tif", spec->name);
            if (!d->viewer_served) {
                display_msg(d, spec->name, "warning", "no viewer for display type '%s': the image is "
                            "written to '%s'", spec->type, file);
                d->nwarnings++;
            }
            sl_free(o->name);
            o->name = file;
            spec->name = file;
            spec->type = (char *)"tiff";
            driver = DRIVER_TIFF;
        }
        if (driver == DRIVER_UNKNOWN) {
            display_msg(d, spec->name, "warning", "unknown display type '%s': written as %s",
                        spec->type ? spec->type : "",
                        display_name_format(spec->name) != FMT_UNKNOWN ? "its extension says" : "TIFF");
            d->nwarnings++;
        }
    }
    ImageFormat fmt = display_format(spec);
    if (film->width <= 0 || film->height <= 0) {
        display_msg(d, spec->name, "error", o->depth ? "no depth to write" : "no image to write");
        d->nerrors++;
        display_out_free(o);
        return NULL;
    }
    if (!o->depth && o->nch > 4 && fmt != FMT_EXR) {
        display_msg(d, spec->name, "error", "%d channels need an EXR (PNG and TIFF hold at most "
                    "4)", o->nch);
        d->nerrors++;
        display_out_free(o);
        return NULL;
    }
    if (!o->depth && o->has_z && fmt == FMT_PNG) {
        display_msg(d, spec->name, "error", "a depth channel cannot be written to PNG (use .exr "
                    "or .tif)");
        d->nerrors++;
        display_out_free(o);
        return NULL;
    }
    display_rect(spec, film->width, film->height, o->rect);
    o->w = o->rect[2] - o->rect[0] + 1;
    o->h = o->rect[3] - o->rect[1] + 1;
    o->origin[0] = o->rect[0], o->origin[1] = o->rect[1];
    o->origin[2] = film->width, o->origin[3] = film->height;
    o->org = o->w == film->width && o->h == film->height ? NULL : o->origin;
    if (o->depth) {
        static const char *const znames[] = {"Z"};
        o->nch = 1;
        o->names[0] = znames[0];
        o->kind = OUT_FLOAT;
        if (display_out_bridge(d, o) < 0) {
            display_out_free(o);
            return NULL;
        }
        int tiff = spec->depth_file || fmt == FMT_TIFF;
        o->oiio = d->open_image(spec->name, o->w, o->h, o->org, 1, 32, znames,
                                film->have_view ? film->world_to_camera : NULL,
                                film->have_view ? film->world_to_screen : NULL,
                                spec->depth_file ? "tiff" : display_oiio_format(spec, fmt),
                                tiff ? spec->compression : NULL, err, sizeof err);
        if (!o->oiio) {
            display_msg(d, spec->name, "error", "%s", err);
            d->nerrors++;
            display_out_free(o);
            return NULL;
        }
        o->row = sl_malloc((size_t)o->w * sizeof(float));
        return o;
    }
    if (spec->compression && fmt == FMT_PNG) {
        display_msg(d, spec->name, "warning", "'compression' '%s' is for TIFF and EXR (a PNG is "
                    "always deflated)", spec->compression);
        d->nwarnings++;
    } else if (spec->compression && fmt == FMT_EXR && (!strcmp(spec->compression, "lzw") ||
                                                          !strcmp(spec->compression, "packbits"))) {
        display_msg(d, spec->name, "warning", "'compression' '%s' is for TIFF: the EXR is written "
                    "with zip", spec->compression);
        d->nwarnings++;
    }
    o->row = sl_try_malloc((size_t)o->w * (size_t)o->nch * sizeof(float));
    if (!o->row) {
        display_msg(d, spec->name, "error", "out of memory for a row of its %dx%d pixels: not "
                    "written", o->w, o->h);
        d->nerrors++;
        display_out_free(o);
        return NULL;
    }
    const char *tiffc = fmt == FMT_TIFF ? spec->compression : NULL;
    if (fmt == FMT_EXR) {
        o->kind = OUT_EXR;
        DisplayWindow win = {film->width, film->height, o->rect[0], o->rect[1], o->w, o->h};
        o->exr = display_exr_open(spec->name, &win, o->nch, o->names, spec->exr_half, 1,
                                  !spec->exr_uncompressed, err, sizeof err);
        if (!o->exr) {
            display_fail(d, o, err);
            display_out_free(o);
            return NULL;
        }
        return o;
    }
    if (o->has_z || (spec->have_quantize && spec->qone == 0 && fmt == FMT_TIFF)) {
        /* depth, or Quantize's "one" 0 (no quantising): float TIFF */
        if (display_out_bridge(d, o) < 0) {
            display_out_free(o);
            return NULL;
        }
        o->kind = OUT_FLOAT;
        o->oiio = d->open_image(spec->name, o->w, o->h, o->org, o->nch, 32, o->names, NULL, NULL,
                                display_oiio_format(spec, fmt), tiffc, err, sizeof err);
    } else {
        o->kind = OUT_QUANT;
        o->bits = spec->bits ? spec->bits : fmt == FMT_TIFF ? 16 : 8;
        o->quant = spec->have_quantize && spec->qone > 0;
        if (spec->have_quantize && spec->qone == 0) {
            display_msg(d, spec->name, "warning", "'Quantize' asks for floats, which PNG cannot "
                        "hold: quantised to 8 bits");
            d->nwarnings++;
            o->bits = 8;
        } else if (o->quant && !spec->bits) {
            o->bits = spec->qmax > 255 ? 16 : 8;
        }
        o->qrow = sl_malloc((size_t)o->w * (size_t)o->nch * (o->bits == 16 ? 2 : 1));
        if (!o->org) {
            o->ints = image_int_open(spec->name, fmt != FMT_PNG, o->w, o->h, o->nch, o->bits, tiffc,
                                     err, sizeof err);
            if (!o->ints) {
                display_fail(d, o, err);
                display_out_free(o);
                return NULL;
            }
            return o;
        }
        /* a CropWindow's origin is written by the bridge (OIIO's TIFF
         * position tags and PNG offsets) */
        if (display_out_bridge(d, o) < 0) {
            display_out_free(o);
            return NULL;
        }
        o->oiio = d->open_image(spec->name, o->w, o->h, o->org, o->nch, o->bits, NULL, NULL, NULL,
                                display_oiio_format(spec, fmt), tiffc, err, sizeof err);
    }
    if (!o->oiio) {
        display_fail(d, o, err);
        display_out_free(o);
        return NULL;
    }
    return o;
}

/* Row y of the film (inside the display's rectangle) into the file. */
static void display_out_row(DisplayCtx *d, DisplayOut *o, const Film *film, int y)
{
    char err[512];
    const DisplaySpec *spec = &o->spec;
    int row = y - o->rect[1], nch = o->nch;
    if (o->depth) {
        memcpy(o->row, film_z(film, o->rect[0], y), (size_t)o->w * sizeof(float));
    } else {
        for (int x = 0; x < o->w; x++) {
            int fx = x + o->rect[0];
            float v[DISPLAY_MAX_CHANNELS];
            int n = 0;
            if (!o->standard) {
                for (int k = 0; k < spec->nvars; k++) {
                    const float *src = film_aov(film, fx, y) + (size_t)o->aov[k] * 3;
                    for (int c = 0; c < o->aov_nch[k]; c++)
                        v[n++] = src[c];
                }
            } else {
                const float *src = film_rgba(film, fx, y);
                if (o->has_rgb)
                    for (int c = 0; c < 3; c++)
                        v[n++] = display_expose(spec, src[c]);
                if (o->has_a)
                    v[n++] = src[3];
                if (o->has_z)
                    v[n++] = *film_z(film, fx, y);
            }
            float *out = o->row + (size_t)x * (size_t)nch;
            for (int c = 0; c < nch; c++) {
                if (!isfinite(v[c])) {
                    v[c] = 0.0f;
                    o->bad++;
                }
                out[c] = v[c];
            }
        }
    }
    int rc;
    if (o->kind == OUT_EXR) {
        rc = display_exr_rows(o->exr, o->row, 1, err, sizeof err);
    } else if (o->kind == OUT_FLOAT) {
        rc = d->write_rows(o->oiio, row, row + 1, o->row, err, sizeof err);
    } else {
        /* the dither of a crop window or tile is the whole frame's */
        size_t nv = (size_t)o->w * (size_t)nch;
        size_t base = ((size_t)y * (size_t)film->width + (size_t)o->rect[0]) * (size_t)nch;
        if (o->bits == 16) {
            uint16_t *b = o->qrow;
            for (size_t i = 0; i < nv; i++)
                b[i] = o->quant ? (uint16_t)display_quantize(spec, o->row[i], base + i, 16)
                                : display_quantize16(o->row[i]);
        } else {
            uint8_t *b = o->qrow;
            for (size_t i = 0; i < nv; i++)
                b[i] = o->quant ? (uint8_t)display_quantize(spec, o->row[i], base + i, 8)
                                : display_quantize8(o->row[i]);
        }
        rc = o->ints ? image_int_rows(o->ints, 1, o->qrow, err, sizeof err)
                     : d->write_rows(o->oiio, row, row + 1, o->qrow, err, sizeof err);
    }
    if (rc < 0) {
        if (o->depth) {
            display_msg(d, spec->name, "error", "%s", err);
            d->nerrors++;
            o->failed = 1;
        } else {
            display_fail(d, o, err);
        }
    }
}

/* Finishes the file (removed when discard): 0, or -1 after a message. */
static int display_out_close(DisplayCtx *d, DisplayOut *o, int discard)
{
    char err[512] = "";
    int rc = o->failed ? -1 : 0;
    if (o->bad && !discard) {
        display_msg(d, o->spec.name, "warning", "%zu non-finite pixel value%s replaced by 0",
                    o->bad, o->bad == 1 ? "" : "s");
        d->nwarnings++;
    }
    int crc = 0;
    if (o->exr) {
        crc = display_exr_close(o->exr, err, sizeof err);
        o->exr = NULL;
    } else if (o->ints) {
        crc = image_int_close(o->ints, err, sizeof err);
        o->ints = NULL;
    } else if (o->oiio) {
        crc = d->close_image(o->oiio, err, sizeof err);
        o->oiio = NULL;
    }
    if (crc < 0 && rc == 0 && !discard) {
        if (o->depth) {
            display_msg(d, o->spec.name, "error", "%s", err);
            d->nerrors++;
        } else {
            display_fail(d, o, err);
        }
        rc = -1;
    }
    if (discard)
        remove(o->name);
    display_out_free(o);
    return rc;
}

DisplayStream *display_stream_new(DisplayCtx *d, const Options *opt)
{
    DisplayStream *s = sl_calloc(1, sizeof *s);
    s->d = d;
    s->opt = opt;
    return s;
}

/* The displays of the options with their crop, exposure and quantising,
 * opened for the film; a display whose file a later one of the frame
 * writes again is left out, as the later one would replace it. */
static int display_stream_open(DisplayStream *s, const Film *film)
{
    const Options *opt = s->opt;
    int rc = 0;
    s->opened = 1;
    for (int i = 0; i < opt->displays.len; i++) {
        DisplaySpec spec = opt->displays.data[i];
        int later = 0;
        for (int j = i + 1; j < opt->displays.len && !later; j++)
            later = strcmp(opt->displays.data[j].name, spec.name) == 0 &&
                    display_driver(opt->displays.data[j].type) ==
                        display_driver(spec.type);
        if (later)
            continue;
        char name[4096];
        if (frames_image_name(spec.name, opt->frame, opt->tile, opt->ntiles, name,
                              sizeof name) < 0) {
            display_msg(s->d, spec.name, "error", "the image name of frame %d is too long",
                        opt->frame);
            s->d->nerrors++;
            rc = -1;
            continue;
        }
        spec.name = name;
        options_crop_rect(opt, spec.crop);
        spec.have_crop = 1;
        spec.have_exposure = 1;
        spec.gain = opt->exposure[0];
        spec.gamma = opt->exposure[1];
        spec.have_quantize = opt->have_quantize;
        spec.qone = opt->quantize[0];
        spec.qmin = opt->quantize[1];
        spec.qmax = opt->quantize[2];
        spec.qdither = opt->quantize[3];
        DisplayOut *o = display_out_open(s->d, &spec, film);
        if (o)
            SL_PUSH(s->out, o);
        else
            rc = -1;
    }
    return rc;
}

static void display_rows(DisplayCtx *d, DisplayOut *o, const Film *film, int y0, int y1)
{
    int a = y0 > o->rect[1] ? y0 : o->rect[1], b = y1 < o->rect[3] + 1 ? y1 : o->rect[3] + 1;
    for (int y = a; y < b && !o->failed; y++)
        display_out_row(d, o, film, y);
}

int display_stream_rows(void *user, const Film *film, int y0, int y1)
{
    DisplayStream *s = user;
    if (!s->opened && display_stream_open(s, film) < 0)
        s->open_failed = 1;
    for (int i = 0; i < s->out.len; i++)
        display_rows(s->d, s->out.data[i], film, y0, y1);
    return 0;
}

int display_stream_close(DisplayStream *s, int discard)
{
    int rc = s->open_failed ? -1 : 0;
    for (int i = 0; i < s->out.len; i++)
        if (display_out_close(s->d, s->out.data[i], discard) < 0)
            rc = -1;
    SL_BUF_FREE(s->out);
    sl_free(s);
    return rc;
}

int display_write(DisplayCtx *d, const DisplaySpec *spec, const Film *film)
{
    DisplayOut *o = display_out_open(d, spec, film);
    if (!o)
        return -1;
    display_rows(d, o, film, 0, film->height);
    return display_out_close(d, o, 0);
}

int display_write_all(DisplayCtx *d, const Options *opt, const Film *film)
{
    DisplayStream *s = display_stream_new(d, opt);
    display_stream_rows(s, film, 0, film->height);
    return display_stream_close(s, 0);
}
