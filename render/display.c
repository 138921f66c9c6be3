/* display.c: the display drivers (see display.h).
 *
 * Arranged as: the scalar conversions (half, quantisers); the EXR writer
 * and reader over OpenEXRCore, both working in per-channel planes (3.1.5
 * decodes 4-channel half files into interleaved float with the channels
 * reversed, and the library keeps channels sorted by name, so everything
 * is matched by name); the bridge loader (dlopen on first use); and
 * display_write, which picks the format, cleans non-finite values and
 * reports errors with the image name. */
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

int display_write_exr_named(const char *path, int w, int h, const int origin[4], int nchannels,
                            const char *const *names, const float *pixels, int half,
                            int float_z, int compress, char *err, size_t errlen)
{
    if (w <= 0 || h <= 0 || nchannels < 1 || nchannels > 8 ||
        (origin && (origin[0] < 0 || origin[1] < 0 || origin[0] + w > origin[2] ||
                    origin[1] + h > origin[3]))) {
        snprintf(err, errlen, "%s: bad image size or channel count", path);
        return -1;
    }
    size_t npix = (size_t)w * (size_t)h;
    /* every plane has room for floats; a half one uses the first half */
    unsigned char *planes = sl_try_malloc(npix * 4 * (size_t)nchannels);
    if (!planes) {
        snprintf(err, errlen, "%s: out of memory for its %zu-byte copy in EXR planes", path,
                 npix * 4 * (size_t)nchannels);
        return -1;
    }
    int chalf[8];
    for (int c = 0; c < nchannels; c++) {
        chalf[c] = half && !(float_z && strcmp(names[c], "Z") == 0);
        size_t bpe = chalf[c] ? 2 : 4;
        unsigned char *pl = planes + (size_t)c * npix * 4;
        for (size_t i = 0; i < npix; i++) {
            float v = pixels[i * (size_t)nchannels + (size_t)c];
            if (bpe == 2) {
                uint16_t hv = display_float_to_half(v);
                memcpy(pl + i * 2, &hv, 2);
            } else {
                memcpy(pl + i * 4, &v, 4);
            }
        }
    }

    ExrErr ee = {{0}};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_on_error;
    init.user_data = &ee;
    exr_context_t ctx = NULL;
    int part = 0, rc = -1;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    int enc_started = 0;
    exr_result_t rv = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS)
        goto fail;
    exr_attr_box2i_t data, display;
    data.min.x = origin ? origin[0] : 0;
    data.min.y = origin ? origin[1] : 0;
    data.max.x = data.min.x + w - 1;
    data.max.y = data.min.y + h - 1;
    display.min.x = display.min.y = 0;
    display.max.x = origin ? origin[2] - 1 : w - 1;
    display.max.y = origin ? origin[3] - 1 : h - 1;
    exr_attr_v2f_t center;
    center.x = center.y = 0.0f;
    exr_compression_t comp = compress ? EXR_COMPRESSION_ZIP : EXR_COMPRESSION_NONE;
    if ((rv = exr_add_part(ctx, "main", EXR_STORAGE_SCANLINE, &part)) != EXR_ERR_SUCCESS ||
        (rv = origin ? exr_initialize_required_attr(ctx, part, &display, &data, 1.0f, &center,
                                                    1.0f, EXR_LINEORDER_INCREASING_Y, comp)
                     : exr_initialize_required_attr_simple(ctx, part, w, h, comp)) !=
            EXR_ERR_SUCCESS)
        goto fail;
    for (int c = 0; c < nchannels; c++)
        if ((rv = exr_add_channel(ctx, part, names[c], chalf[c] ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT,
                                  strcmp(names[c], "Z") == 0 ? EXR_PERCEPTUALLY_LINEAR : EXR_PERCEPTUALLY_LOGARITHMIC,
                                  1, 1)) != EXR_ERR_SUCCESS)
            goto fail;
    if ((rv = exr_write_header(ctx)) != EXR_ERR_SUCCESS)
        goto fail;
    int32_t lines = 1;
    if ((rv = exr_get_scanlines_per_chunk(ctx, part, &lines)) != EXR_ERR_SUCCESS || lines < 1)
        goto fail;
    for (int y = 0; y < h; y += lines) {
        exr_chunk_info_t ci;
        if ((rv = exr_write_scanline_chunk_info(ctx, part, data.min.y + y, &ci)) !=
            EXR_ERR_SUCCESS)
            goto fail;
        rv = enc_started ? exr_encoding_update(ctx, part, &ci, &enc)
                         : exr_encoding_initialize(ctx, part, &ci, &enc);
        if (rv != EXR_ERR_SUCCESS)
            goto fail;
        for (int k = 0; k < enc.channel_count; k++) {
            exr_coding_channel_info_t *ch = &enc.channels[k];
            int c = 0;
            while (c < nchannels && strcmp(ch->channel_name, names[c]) != 0)
                c++;
            if (c == nchannels) {
                rv = EXR_ERR_INVALID_ARGUMENT;
                goto fail;
            }
            size_t bpe = chalf[c] ? 2 : 4;
            ch->user_bytes_per_element = (int16_t)bpe;
            ch->user_data_type = chalf[c] ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT;
            ch->user_pixel_stride = (int32_t)bpe;
            ch->user_line_stride = (int32_t)((size_t)w * bpe);
            ch->encode_from_ptr = planes + (size_t)c * npix * 4 + (size_t)y * (size_t)w * bpe;
        }
        if (!enc_started) {
            if ((rv = exr_encoding_choose_default_routines(ctx, part, &enc)) != EXR_ERR_SUCCESS)
                goto fail;
            enc_started = 1;
        }
        if ((rv = exr_encoding_run(ctx, part, &enc)) != EXR_ERR_SUCCESS)
            goto fail;
    }
    rc = 0;
fail:
    if (rc < 0)
        exr_report(path, rv, &ee, err, errlen);
    if (ctx) {
        exr_encoding_destroy(ctx, &enc);
        exr_result_t frv = exr_finish(&ctx);
        if (rc == 0 && frv != EXR_ERR_SUCCESS) {
            exr_report(path, frv, &ee, err, errlen);
            rc = -1;
        }
    }
    sl_free(planes);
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
    d->write_image = NULL;
    d->read_image = NULL;
    d->free_image = NULL;
    d->write_float = NULL;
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
    if (!BRIDGE_SYM(h, OIIO_BRIDGE_WRITE_IMAGE, d->write_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_READ_IMAGE, d->read_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_FREE, d->free_image) ||
        !BRIDGE_SYM(h, OIIO_BRIDGE_WRITE_FLOAT_IMAGE, d->write_float)) {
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

/* The pixels a display writes: the CropWindow's, else the whole image;
 * origin is where they sit in the frame (x, y, the frame's width and
 * height), returned for an image smaller than the frame, else NULL. */
static const int *display_rect(const DisplaySpec *spec, const Film *film, int rect[4],
                               int origin[4])
{
    if (spec->have_crop && spec->crop[2] >= spec->crop[0] && spec->crop[3] >= spec->crop[1] &&
        spec->crop[2] < film->width &&
        spec->crop[3] < film->height && spec->crop[0] >= 0 && spec->crop[1] >= 0) {
        memcpy(rect, spec->crop, sizeof spec->crop);
    } else {
        rect[0] = rect[1] = 0;
        rect[2] = film->width - 1;
        rect[3] = film->height - 1;
    }
    origin[0] = rect[0];
    origin[1] = rect[1];
    origin[2] = film->width;
    origin[3] = film->height;
    int whole = rect[0] == 0 && rect[1] == 0 && rect[2] == film->width - 1 &&
                rect[3] == film->height - 1;
    return whole ? NULL : origin;
}

/* A depth ("z") display: one float channel "Z", the camera-space depth of
 * the nearest opaque surface (1e30 where there is none), with the view's
 * worldtocamera and worldtoscreen matrices, as MakeShadow wants; written
 * through the OIIO bridge in the format the name says, or as TIFF for a
 * "zfile" or "shadow" display whatever its name ends in. */
static int display_write_z(DisplayCtx *d, const DisplaySpec *spec, const Film *film)
{
    char err[512];
    if (!film->z || film->width <= 0 || film->height <= 0) {
        display_msg(d, spec->name, "error", "no depth to write");
        d->nerrors++;
        return -1;
    }
    if (display_load_bridge(d, err, sizeof err) < 0) {
        display_msg(d, spec->name, "error", "%s", err);
        d->nerrors++;
        return -1;
    }
    int rc[4], org[4];
    const int *origin = display_rect(spec, film, rc, org);
    int w = rc[2] - rc[0] + 1, h = rc[3] - rc[1] + 1;
    float *z = sl_malloc((size_t)w * (size_t)h * sizeof *z);
    for (int y = 0; y < h; y++)
        memcpy(z + (size_t)y * w, film->z + (size_t)(y + rc[1]) * film->width + rc[0],
               (size_t)w * sizeof *z);
    static const char *const names[] = {"Z"};
    int tiff = spec->depth_file || display_format(spec) == FMT_TIFF;
    int r = d->write_float(spec->name, w, h, origin, 1, z, names,
                           film->have_view ? film->world_to_camera : NULL,
                           film->have_view ? film->world_to_screen : NULL,
                           spec->depth_file ? "tiff" : display_oiio_format(spec, display_format(spec)),
                           tiff ? spec->compression : NULL, err,
                           sizeof err);
    sl_free(z);
    if (r < 0) {
        display_msg(d, spec->name, "error", "%s", err);
        d->nerrors++;
        return -1;
    }
    return 0;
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

/* The place of value i of an image w pixels wide of nch channels, cut at
 * rect from a frame film_w wide, among the whole frame's values: a crop
 * window's or a tile's dither is the whole frame's. */
static size_t frame_value(size_t i, int nch, int w, const int rect[4], int film_w)
{
    size_t p = i / (size_t)nch;
    size_t x = p % (size_t)w + (size_t)rect[0], y = p / (size_t)w + (size_t)rect[1];
    return (y * (size_t)film_w + x) * (size_t)nch + i % (size_t)nch;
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
        if (aov[k] < 0 || !film->aov) {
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

int display_write(DisplayCtx *d, const DisplaySpec *spec, const Film *film)
{
    char err[512];
    if ((spec->mode && strcmp(spec->mode, "z") == 0) || spec->depth_file)
        return display_write_z(d, spec, film);
    int has_rgb, has_a, has_z;
    int standard = display_mode_parts(spec->mode, &has_rgb, &has_a, &has_z);
    /* the channels: rgb, a, z of the film, or the planes of output variables */
    const char *names[DISPLAY_MAX_CHANNELS];
    char vnames[DISPLAY_MAX_CHANNELS][72];
    int nch = 0, aov[DISPLAY_MAX_VARS], aov_nch[DISPLAY_MAX_VARS];
    if (standard) {
        if (has_rgb)
            names[nch++] = "R", names[nch++] = "G", names[nch++] = "B";
        if (has_a)
            names[nch++] = "A";
        if (has_z)
            names[nch++] = "Z";
    } else if (display_var_channels(d, spec, film, aov, aov_nch, names, vnames, &nch) < 0) {
        return -1;
    }
    DisplayDriver driver = display_driver(spec->type);
    if (driver == DRIVER_VIEWER && display_name_format(spec->name) == FMT_UNKNOWN) {
        /* no viewer: the image goes to a file of the display's name */
        DisplaySpec file = *spec;
        size_t len = strlen(spec->name) + 5;
        file.name = sl_malloc(len);
        snprintf(file.name, len, "%s.tif", spec->name);
        file.type = (char *)"tiff";
        if (!d->viewer_served) {
            display_msg(d, spec->name, "warning", "no viewer for display type '%s': the image is "
                        "written to '%s'", spec->type, file.name);
            d->nwarnings++;
        }
        int rc = display_write(d, &file, film);
        sl_free(file.name);
        return rc;
    }
    if (driver == DRIVER_UNKNOWN) {
        display_msg(d, spec->name, "warning", "unknown display type '%s': written as %s",
                    spec->type ? spec->type : "",
                    display_name_format(spec->name) != FMT_UNKNOWN ? "its extension says" : "TIFF");
        d->nwarnings++;
    }
    ImageFormat fmt = display_format(spec);
    if (!film->rgba || film->width <= 0 || film->height <= 0 || (has_z && !film->z)) {
        display_msg(d, spec->name, "error", "no image to write");
        d->nerrors++;
        return -1;
    }
    if (nch > 4 && fmt != FMT_EXR) {
        display_msg(d, spec->name, "error", "%d channels need an EXR (PNG and TIFF hold at most "
                    "4)", nch);
        d->nerrors++;
        return -1;
    }
    if (has_z && fmt == FMT_PNG) {
        display_msg(d, spec->name, "error", "a depth channel cannot be written to PNG (use .exr "
                    "or .tif)");
        d->nerrors++;
        return -1;
    }
    int rc4[4], org[4];
    const int *origin = display_rect(spec, film, rc4, org);
    int w = rc4[2] - rc4[0] + 1, h = rc4[3] - rc4[1] + 1;
    size_t npix = (size_t)w * (size_t)h;
    float *px = sl_try_malloc(npix * (size_t)nch * sizeof(float));
    if (!px) {
        display_msg(d, spec->name, "error", "out of memory for the %zu-byte copy of its %dx%d "
                    "pixels: not written", npix * (size_t)nch * sizeof(float), w, h);
        d->nerrors++;
        return -1;
    }
    size_t bad = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t fi = (size_t)(y + rc4[1]) * (size_t)film->width + (size_t)(x + rc4[0]);
            size_t o = ((size_t)y * (size_t)w + (size_t)x) * (size_t)nch;
            float v[DISPLAY_MAX_CHANNELS];
            int n = 0;
            if (!standard) {
                for (int k = 0; k < spec->nvars; k++) {
                    const float *src = film->aov + fi * (size_t)film->naov * 3 + (size_t)aov[k] * 3;
                    for (int c = 0; c < aov_nch[k]; c++)
                        v[n++] = src[c];
                }
            } else {
                const float *src = film->rgba + fi * 4;
                if (has_rgb)
                    for (int c = 0; c < 3; c++)
                        v[n++] = display_expose(spec, src[c]);
                if (has_a)
                    v[n++] = src[3];
                if (has_z)
                    v[n++] = film->z[fi];
            }
            for (int c = 0; c < nch; c++) {
                if (!isfinite(v[c])) {
                    v[c] = 0.0f;
                    bad++;
                }
                px[o + (size_t)c] = v[c];
            }
        }
    if (bad) {
        display_msg(d, spec->name, "warning", "%zu non-finite pixel value%s replaced by 0", bad,
                    bad == 1 ? "" : "s");
        d->nwarnings++;
    }
    int rc;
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
    const char *tiffc = fmt == FMT_TIFF ? spec->compression : NULL;
    if (fmt == FMT_EXR) {
        rc = display_write_exr_named(spec->name, w, h, origin, nch, names, px, spec->exr_half, 1,
                                     !spec->exr_uncompressed, err, sizeof err);
    } else if (has_z || (spec->have_quantize && spec->qone == 0 && fmt == FMT_TIFF)) {
        /* depth, or Quantize's "one" 0 (no quantising): float TIFF */
        rc = display_load_bridge(d, err, sizeof err);
        if (rc == 0)
            rc = d->write_float(spec->name, w, h, origin, nch, px, names, NULL, NULL,
                                display_oiio_format(spec, fmt), tiffc, err, sizeof err);
    } else {
        int bits = spec->bits ? spec->bits : fmt == FMT_TIFF ? 16 : 8;
        int quant = spec->have_quantize && spec->qone > 0;
        if (spec->have_quantize && spec->qone == 0) {
            display_msg(d, spec->name, "warning", "'Quantize' asks for floats, which PNG cannot "
                        "hold: quantised to 8 bits");
            d->nwarnings++;
            bits = 8;
        } else if (quant && !spec->bits) {
            bits = spec->qmax > 255 ? 16 : 8;
        }
        /* a CropWindow's origin is written by the bridge (OIIO's TIFF
         * position tags and PNG offsets) */
        rc = origin ? display_load_bridge(d, err, sizeof err) : 0;
        if (rc == 0) {
            size_t nv = npix * (size_t)nch, bytes = nv * (bits == 16 ? 2 : 1);
            void *q = sl_try_malloc(bytes);
            if (!q) {
                snprintf(err, sizeof err, "out of memory for its %zu-byte copy in %d bits", bytes,
                         bits);
                rc = -1;
            } else if (bits == 16) {
                uint16_t *b = q;
                for (size_t i = 0; i < nv; i++)
                    b[i] = quant ? (uint16_t)display_quantize(spec, px[i], frame_value(i, nch, w, rc4, film->width), 16)
                                 : display_quantize16(px[i]);
            } else {
                uint8_t *b = q;
                for (size_t i = 0; i < nv; i++)
                    b[i] = quant ? (uint8_t)display_quantize(spec, px[i], frame_value(i, nch, w, rc4, film->width), 8)
                                 : display_quantize8(px[i]);
            }
            if (q)
                rc = origin ? d->write_image(spec->name, w, h, origin, nch, q, bits,
                                             display_oiio_format(spec, fmt), tiffc, err, sizeof err)
                   : fmt == FMT_PNG ? image_png_write(spec->name, w, h, nch, q, bits, err, sizeof err)
                                    : image_tiff_write(spec->name, w, h, nch, q, bits, tiffc, err,
                                                       sizeof err);
            sl_free(q);
        }
    }
    sl_free(px);
    if (rc < 0) {
        /* The EXR writer and the bridge name the path themselves. */
        size_t nl = strlen(spec->name);
        const char *why = strncmp(err, spec->name, nl) == 0 && err[nl] == ':' ? err + nl + 2 : err;
        display_msg(d, spec->name, "error", "cannot write image: %s", why);
        d->nerrors++;
    }
    return rc;
}

int display_write_all(DisplayCtx *d, const Options *opt, const Film *film)
{
    int rc = 0;
    for (int i = 0; i < opt->displays.len; i++) {
        DisplaySpec spec = opt->displays.data[i];
        char name[4096];
        if (frames_image_name(spec.name, opt->frame, opt->tile, opt->ntiles, name,
                              sizeof name) < 0) {
            display_msg(d, spec.name, "error", "the image name of frame %d is too long",
                        opt->frame);
            d->nerrors++;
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
        if (display_write(d, &spec, film) < 0)
            rc = -1;
    }
    return rc;
}
