/* image_int.c: the PNG and TIFF writers of integer samples (see
 * image_int.h). Each writes row by row from the caller's pixels through one
 * row buffer: the PNG's rows are unpremultiplied there, the TIFF's copied
 * (libtiff's predictor changes the row it is given). Errors from either
 * library are caught per file (libpng's longjmp, libtiff's per-file error
 * handler) and returned with the path. */
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <png.h>
#include <tiffio.h>
#include "image_int.h"
#include "../base/base.h"

static int bad_args(const char *path, int w, int h, int nchannels, int bits, char *err,
                    size_t errlen)
{
    if (w > 0 && h > 0 && nchannels >= 1 && nchannels <= 4 && (bits == 8 || bits == 16))
        return 0;
    snprintf(err, errlen, "%s: bad image size, channel count or bit depth", path);
    return 1;
}

/* ---- PNG --------------------------------------------------------------- */

typedef struct {
    char *err;
    size_t errlen;
    const char *path;
} PngErr;

static void png_on_error(png_structp png, png_const_charp msg)
{
    PngErr *e = png_get_error_ptr(png);
    snprintf(e->err, e->errlen, "%s: %s", e->path, msg ? msg : "PNG library error");
    png_longjmp(png, 1);
}

static void png_on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* One row of premultiplied samples as PNG's unassociated ones: each colour
 * sample times the largest sample over alpha, rounded down and clamped;
 * pixels of alpha 0 keep their colour. */
static void png_row(void *dst, const void *src, int w, int nch, int bits)
{
    size_t n = (size_t)w * (size_t)nch;
    if (bits == 8) {
        const uint8_t *s = src;
        uint8_t *d = dst;
        memcpy(d, s, n);
        if (nch == 2 || nch == 4)
            for (size_t i = 0; i < n; i += (size_t)nch) {
                unsigned a = s[i + (size_t)nch - 1];
                if (a)
                    for (int c = 0; c < nch - 1; c++) {
                        unsigned v = s[i + (size_t)c] * 255u / a;
                        d[i + (size_t)c] = (uint8_t)(v > 255u ? 255u : v);
                    }
            }
    } else {
        const uint16_t *s = src;
        uint16_t *d = dst;
        memcpy(d, s, n * 2);
        if (nch == 2 || nch == 4)
            for (size_t i = 0; i < n; i += (size_t)nch) {
                uint32_t a = s[i + (size_t)nch - 1];
                if (a)
                    for (int c = 0; c < nch - 1; c++) {
                        uint32_t v = s[i + (size_t)c] * 65535u / a;
                        d[i + (size_t)c] = (uint16_t)(v > 65535u ? 65535u : v);
                    }
            }
    }
}

int image_png_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                    char *err, size_t errlen)
{
    if (bad_args(path, w, h, nchannels, bits, err, errlen))
        return -1;
    static const int color_types[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                       PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    size_t rowbytes = (size_t)w * (size_t)nchannels * (size_t)(bits / 8);
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open for writing: %s", path, strerror(errno));
        return -1;
    }
    unsigned char *row = sl_try_malloc(rowbytes);
    PngErr pe = {err, errlen, path};
    png_structp png = row ? png_create_write_struct(PNG_LIBPNG_VER_STRING, &pe, png_on_error,
                                                    png_on_warning) : NULL;
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        snprintf(err, errlen, "%s: out of memory for the PNG writer", path);
        png_destroy_write_struct(png ? &png : NULL, NULL);
        sl_free(row);
        fclose(f);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        sl_free(row);
        fclose(f);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, bits, color_types[nchannels - 1],
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    if (bits == 16)
        png_set_swap(png);
    for (int y = 0; y < h; y++) {
        png_row(row, (const unsigned char *)data + (size_t)y * rowbytes, w, nchannels, bits);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    sl_free(row);
    if (fclose(f) != 0) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* ---- TIFF -------------------------------------------------------------- */

typedef struct {
    char *err;
    size_t errlen;
    const char *path;
    int failed;
} TiffErr;

static int tiff_on_error(TIFF *tif, void *user, const char *module, const char *fmt, va_list ap)
{
    (void)tif;
    (void)module;
    TiffErr *e = user;
    if (!e->failed) {
        char msg[256];
        vsnprintf(msg, sizeof msg, fmt, ap);
        snprintf(e->err, e->errlen, "%s: %s", e->path, msg);
    }
    e->failed = 1;
    return 1;
}

static int tiff_on_warning(TIFF *tif, void *user, const char *module, const char *fmt,
                           va_list ap)
{
    (void)tif;
    (void)user;
    (void)module;
    (void)fmt;
    (void)ap;
    return 1;
}

static const struct { const char *name; uint16_t code; } tiff_compressions[] = {
    {"none", COMPRESSION_NONE},
    {"zip", COMPRESSION_ADOBE_DEFLATE},
    {"deflate", COMPRESSION_ADOBE_DEFLATE},
    {"lzw", COMPRESSION_LZW},
    {"packbits", COMPRESSION_PACKBITS},
};

int image_tiff_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                     const char *compression, char *err, size_t errlen)
{
    if (bad_args(path, w, h, nchannels, bits, err, errlen))
        return -1;
    uint16_t comp = COMPRESSION_ADOBE_DEFLATE;
    if (compression) {
        size_t k = 0, n = sizeof tiff_compressions / sizeof tiff_compressions[0];
        while (k < n && strcmp(compression, tiff_compressions[k].name) != 0)
            k++;
        if (k == n) {
            snprintf(err, errlen, "%s: unknown TIFF compression '%s'", path, compression);
            return -1;
        }
        comp = tiff_compressions[k].code;
    }
    size_t rowbytes = (size_t)w * (size_t)nchannels * (size_t)(bits / 8);
    unsigned char *row = sl_try_malloc(rowbytes);
    if (!row) {
        snprintf(err, errlen, "%s: out of memory for the TIFF writer", path);
        return -1;
    }
    TiffErr te = {err, errlen, path, 0};
    TIFFOpenOptions *opts = TIFFOpenOptionsAlloc();
    TIFF *tif = NULL;
    if (opts) {
        TIFFOpenOptionsSetErrorHandlerExtR(opts, tiff_on_error, &te);
        TIFFOpenOptionsSetWarningHandlerExtR(opts, tiff_on_warning, &te);
        tif = TIFFOpenExt(path, "w", opts);
        TIFFOpenOptionsFree(opts);
    }
    if (!tif) {
        if (!te.failed)
            snprintf(err, errlen, "%s: cannot open for writing: %s", path, strerror(errno));
        sl_free(row);
        return -1;
    }
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, (uint32_t)w);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, (uint32_t)h);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, (uint16_t)bits);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, (uint16_t)nchannels);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, comp);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, nchannels >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
    TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, (uint32_t)32);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_UINT);
    if (comp == COMPRESSION_ADOBE_DEFLATE || comp == COMPRESSION_LZW)
        TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
    if (nchannels == 4) {
        uint16_t extra = EXTRASAMPLE_ASSOCALPHA;
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, &extra);
    }
    for (int y = 0; y < h && !te.failed; y++) {
        memcpy(row, (const unsigned char *)data + (size_t)y * rowbytes, rowbytes);
        if (TIFFWriteScanline(tif, row, (uint32_t)y, 0) < 0 && !te.failed) {
            snprintf(err, errlen, "%s: cannot write row %d", path, y);
            te.failed = 1;
        }
    }
    if (!te.failed && !TIFFFlush(tif) && !te.failed) {
        snprintf(err, errlen, "%s: cannot write the file", path);
        te.failed = 1;
    }
    TIFFClose(tif);
    sl_free(row);
    return te.failed ? -1 : 0;
}
