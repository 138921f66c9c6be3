/* image_int.c: the PNG and TIFF writers of integer samples (see
 * image_int.h). Each writes row by row from the caller's pixels through one
 * row buffer: the PNG's rows are unpremultiplied there, the TIFF's copied
 * (libtiff's predictor changes the row it is given). A file is opened, given
 * its rows in order in as many calls as the caller likes, and closed; the
 * whole-image calls are the three in one. Errors from either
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

/* ---- the open file ------------------------------------------------------- */

typedef struct {
    char *err;
    size_t errlen;
    const char *path;
} PngErr;

typedef struct {
    char *err;
    size_t errlen;
    const char *path;
    int failed;
} TiffErr;

struct ImageIntOut {
    int tiff;                  /* 1: TIFF, 0: PNG */
    int failed;                /* a library call failed: the file is not finished */
    int w, h, nch, bits, next; /* next: the row the file takes next */
    size_t rowbytes;
    unsigned char *row;        /* one row as the library is handed it */
    char *path;
    FILE *f;                   /* PNG */
    png_structp png;
    png_infop info;
    PngErr pe;
    TIFF *tif;                 /* TIFF */
    TiffErr te;
};

static void out_free(ImageIntOut *o)
{
    if (o->png || o->info)
        png_destroy_write_struct(&o->png, &o->info);
    if (o->f)
        fclose(o->f);
    if (o->tif)
        TIFFClose(o->tif);
    sl_free(o->row);
    sl_free(o->path);
    sl_free(o);
}

/* ---- PNG --------------------------------------------------------------- */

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

static int png_open(ImageIntOut *o, char *err, size_t errlen)
{
    static const int color_types[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                       PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    o->f = fopen(o->path, "wb");
    if (!o->f) {
        snprintf(err, errlen, "%s: cannot open for writing: %s", o->path, strerror(errno));
        return -1;
    }
    o->pe = (PngErr){err, errlen, o->path};
    o->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &o->pe, png_on_error, png_on_warning);
    o->info = o->png ? png_create_info_struct(o->png) : NULL;
    if (!o->info) {
        snprintf(err, errlen, "%s: out of memory for the PNG writer", o->path);
        return -1;
    }
    if (setjmp(png_jmpbuf(o->png)))
        return -1;
    png_init_io(o->png, o->f);
    png_set_IHDR(o->png, o->info, (png_uint_32)o->w, (png_uint_32)o->h, o->bits,
                 color_types[o->nch - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(o->png, o->info);
    if (o->bits == 16)
        png_set_swap(o->png);
    return 0;
}

static int png_rows(ImageIntOut *o, int n, const unsigned char *data, char *err, size_t errlen)
{
    o->pe.err = err;
    o->pe.errlen = errlen;
    if (setjmp(png_jmpbuf(o->png)))
        return -1;
    for (int y = 0; y < n; y++) {
        png_row(o->row, data + (size_t)y * o->rowbytes, o->w, o->nch, o->bits);
        png_write_row(o->png, o->row);
    }
    return 0;
}

static int png_close(ImageIntOut *o, char *err, size_t errlen)
{
    o->pe.err = err;
    o->pe.errlen = errlen;
    if (setjmp(png_jmpbuf(o->png)))
        return -1;
    png_write_end(o->png, o->info);
    png_destroy_write_struct(&o->png, &o->info);
    FILE *f = o->f;
    o->f = NULL;
    if (fclose(f) != 0) {
        snprintf(err, errlen, "%s: %s", o->path, strerror(errno));
        return -1;
    }
    return 0;
}

/* ---- TIFF -------------------------------------------------------------- */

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

static int tiff_open(ImageIntOut *o, const char *compression, char *err, size_t errlen)
{
    uint16_t comp = COMPRESSION_LZW;
    if (compression) {
        size_t k = 0, n = sizeof tiff_compressions / sizeof tiff_compressions[0];
        while (k < n && strcmp(compression, tiff_compressions[k].name) != 0)
            k++;
        if (k == n) {
            snprintf(err, errlen, "%s: unknown TIFF compression '%s'", o->path, compression);
            return -1;
        }
        comp = tiff_compressions[k].code;
    }
    o->te = (TiffErr){err, errlen, o->path, 0};
    TIFFOpenOptions *opts = TIFFOpenOptionsAlloc();
    if (opts) {
        TIFFOpenOptionsSetErrorHandlerExtR(opts, tiff_on_error, &o->te);
        TIFFOpenOptionsSetWarningHandlerExtR(opts, tiff_on_warning, &o->te);
        o->tif = TIFFOpenExt(o->path, "w", opts);
        TIFFOpenOptionsFree(opts);
    }
    if (!o->tif) {
        if (!o->te.failed)
            snprintf(err, errlen, "%s: cannot open for writing: %s", o->path, strerror(errno));
        return -1;
    }
    TIFF *tif = o->tif;
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, (uint32_t)o->w);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, (uint32_t)o->h);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, (uint16_t)o->bits);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, (uint16_t)o->nch);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, comp);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, o->nch >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
    TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, (uint32_t)32);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_UINT);
    if (comp == COMPRESSION_ADOBE_DEFLATE || comp == COMPRESSION_LZW)
        TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
    if (o->nch == 4) {
        uint16_t extra = EXTRASAMPLE_ASSOCALPHA;
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, &extra);
    }
    return o->te.failed ? -1 : 0;
}

static int tiff_rows(ImageIntOut *o, int n, const unsigned char *data, char *err, size_t errlen)
{
    o->te.err = err;
    o->te.errlen = errlen;
    for (int y = 0; y < n && !o->te.failed; y++) {
        memcpy(o->row, data + (size_t)y * o->rowbytes, o->rowbytes);
        if (TIFFWriteScanline(o->tif, o->row, (uint32_t)(o->next + y), 0) < 0 && !o->te.failed) {
            snprintf(err, errlen, "%s: cannot write row %d", o->path, o->next + y);
            o->te.failed = 1;
        }
    }
    return o->te.failed ? -1 : 0;
}

static int tiff_close(ImageIntOut *o, char *err, size_t errlen)
{
    o->te.err = err;
    o->te.errlen = errlen;
    if (!o->te.failed && !TIFFFlush(o->tif) && !o->te.failed) {
        snprintf(err, errlen, "%s: cannot write the file", o->path);
        o->te.failed = 1;
    }
    TIFFClose(o->tif);
    o->tif = NULL;
    return o->te.failed ? -1 : 0;
}

/* ---- both -------------------------------------------------------------- */

ImageIntOut *image_int_open(const char *path, int tiff, int w, int h, int nchannels, int bits,
                            const char *compression, char *err, size_t errlen)
{
    if (bad_args(path, w, h, nchannels, bits, err, errlen))
        return NULL;
    ImageIntOut *o = sl_try_calloc(1, sizeof *o);
    if (o) {
        o->rowbytes = (size_t)w * (size_t)nchannels * (size_t)(bits / 8);
        o->row = sl_try_malloc(o->rowbytes);
    }
    if (!o || !o->row) {
        snprintf(err, errlen, "%s: out of memory for the %s writer", path, tiff ? "TIFF" : "PNG");
        if (o)
            sl_free(o);
        return NULL;
    }
    o->path = sl_strdup(path);
    o->tiff = tiff;
    o->w = w;
    o->h = h;
    o->nch = nchannels;
    o->bits = bits;
    if ((tiff ? tiff_open(o, compression, err, errlen) : png_open(o, err, errlen)) < 0) {
        out_free(o);
        return NULL;
    }
    return o;
}

int image_int_rows(ImageIntOut *o, int n, const void *data, char *err, size_t errlen)
{
    if (n < 0 || n > o->h - o->next) {
        snprintf(err, errlen, "%s: %d rows past the image's %d", o->path, n, o->h);
        return -1;
    }
    if (o->failed) {
        snprintf(err, errlen, "%s: not written after an earlier error", o->path);
        return -1;
    }
    int rc = o->tiff ? tiff_rows(o, n, data, err, errlen) : png_rows(o, n, data, err, errlen);
    o->next += n;
    o->failed = rc < 0;
    return rc;
}

int image_int_close(ImageIntOut *o, char *err, size_t errlen)
{
    int rc = 0;
    if (o->failed) {
        snprintf(err, errlen, "%s: not written after an earlier error", o->path);
        rc = -1;
    } else if (o->next != o->h) {
        snprintf(err, errlen, "%s: closed after %d of its %d rows", o->path, o->next, o->h);
        rc = -1;
    } else {
        rc = o->tiff ? tiff_close(o, err, errlen) : png_close(o, err, errlen);
    }
    out_free(o);
    return rc;
}

static int write_whole(const char *path, int tiff, int w, int h, int nchannels, const void *data,
                       int bits, const char *compression, char *err, size_t errlen)
{
    ImageIntOut *o = image_int_open(path, tiff, w, h, nchannels, bits, compression, err, errlen);
    if (!o)
        return -1;
    if (image_int_rows(o, h, data, err, errlen) < 0) {
        char ignored[8];
        image_int_close(o, ignored, sizeof ignored);
        return -1;
    }
    return image_int_close(o, err, errlen);
}

int image_png_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                    char *err, size_t errlen)
{
    return write_whole(path, 0, w, h, nchannels, data, bits, NULL, err, errlen);
}

int image_tiff_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                     const char *compression, char *err, size_t errlen)
{
    return write_whole(path, 1, w, h, nchannels, data, bits, compression, err, errlen);
}
