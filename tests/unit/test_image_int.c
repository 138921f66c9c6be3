/* test_image_int.c: the libpng/libtiff writers of render/image_int.h hold
 * the samples and layout that OpenImageIO's writers (through the bridge)
 * make of the same data: for 1 to 4 channels, 8 and 16 bits, every TIFF
 * compression (none named: LZW), each file is decoded raw with libpng or libtiff and compared
 * sample for sample and tag for tag with the bridge's file; every pair of
 * 8-bit colour and alpha is covered, so the PNG's unpremultiplication is
 * exact. A file written a few rows at a time is the same file. Errors name
 * the file. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <png.h>
#include <tiffio.h>
#include "check.h"
#include "../../base/base.h"
#include "../../render/bridge.h"
#include "../../render/image_int.h"
#include "../../render/oiio_bridge.h"

#ifndef SL_BRIDGE_PATH
#define SL_BRIDGE_PATH "liboiiobridge.so"
#endif

static char tmpdir[64];

static const char *tmp_path(const char *name)
{
    static char buf[2][256];
    static int k;
    k ^= 1;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

enum { W = 256, H = 256 };

/* Samples in which, for every pixel, the last channel plays alpha: with 8
 * bits pixel (x, y) has colour x and alpha y (every pair); with 16 bits a
 * fixed pseudo-random mix including alpha 0, 1 and the largest value. */
static void *make_samples(int nch, int bits)
{
    size_t n = (size_t)W * H * (size_t)nch;
    uint32_t s = 12345u;
    if (bits == 8) {
        uint8_t *p = sl_malloc(n);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < nch; c++) {
                    uint8_t v = c == nch - 1 && nch > 1 ? (uint8_t)y : (uint8_t)(c ? 255 - x : x);
                    p[((size_t)y * W + (size_t)x) * (size_t)nch + (size_t)c] = v;
                }
        return p;
    }
    uint16_t *p = sl_malloc(n * 2);
    for (size_t i = 0; i < n; i++) {
        s = s * 1664525u + 1013904223u;
        p[i] = (uint16_t)(s >> 16);
        if (i % 37 == 0)
            p[i] = (uint16_t)((s >> 8) % 3);
        else if (i % 41 == 0)
            p[i] = 65535;
    }
    return p;
}

/* The raw samples of a PNG (16-bit in host order) and its IHDR. */
static unsigned char *read_png(const char *path, int *w, int *h, int *bits, int *ctype)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    unsigned char *volatile px = NULL;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        free(px);
        return NULL;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    if (png_get_bit_depth(png, info) == 16)
        png_set_swap(png);
    png_read_update_info(png, info);
    *w = (int)png_get_image_width(png, info);
    *h = (int)png_get_image_height(png, info);
    *bits = png_get_bit_depth(png, info);
    *ctype = png_get_color_type(png, info);
    size_t rb = png_get_rowbytes(png, info);
    px = malloc(rb * (size_t)*h);
    for (int y = 0; y < *h; y++)
        png_read_row(png, px + rb * (size_t)y, NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return px;
}

typedef struct {
    uint32_t w, h, rows;
    uint16_t bits, spp, comp, photo, planar, predictor, nextra, extra;
} TiffTags;

static unsigned char *read_tiff(const char *path, TiffTags *t, size_t *bytes)
{
    TIFF *tif = TIFFOpen(path, "r");
    if (!tif)
        return NULL;
    memset(t, 0, sizeof *t);
    uint16_t *extra = NULL;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &t->w);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &t->h);
    TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &t->rows);
    TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &t->bits);
    TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &t->spp);
    TIFFGetField(tif, TIFFTAG_COMPRESSION, &t->comp);
    TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &t->photo);
    TIFFGetField(tif, TIFFTAG_PLANARCONFIG, &t->planar);
    TIFFGetField(tif, TIFFTAG_PREDICTOR, &t->predictor);
    if (TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &t->nextra, &extra) && t->nextra)
        t->extra = extra[0];
    tmsize_t sl = TIFFScanlineSize(tif);
    *bytes = (size_t)sl * t->h;
    unsigned char *px = malloc(*bytes ? *bytes : 1);
    for (uint32_t y = 0; y < t->h; y++)
        if (TIFFReadScanline(tif, px + (size_t)sl * y, y, 0) < 0) {
            free(px);
            TIFFClose(tif);
            return NULL;
        }
    TIFFClose(tif);
    return px;
}

static void quiet_tiff(const char *module, const char *fmt, va_list ap)
{
    (void)module;
    (void)fmt;
    (void)ap;
}

TEST(same_files_as_the_bridge)
{
    if (access(SL_BRIDGE_PATH, R_OK) != 0) {
        printf("SKIP same_files_as_the_bridge (no %s)\n", SL_BRIDGE_PATH);
        return;
    }
    char err[256];
    void *dl = bridge_open(SL_BRIDGE_PATH, err, sizeof err);
    OiioWriteImageFn write_image = NULL;
    CHECK(dl && BRIDGE_SYM(dl, OIIO_BRIDGE_WRITE_IMAGE, write_image));
    if (!write_image)
        return;
    static const char *const comps[] = {NULL, "none", "zip", "deflate", "lzw", "packbits"};
    for (int nch = 1; nch <= 4; nch++)
        for (int bits = 8; bits <= 16; bits += 8) {
            void *src = make_samples(nch, bits);
            size_t n = (size_t)W * H * (size_t)nch * (size_t)(bits / 8);
            const char *mine = tmp_path("mine.png"), *theirs = tmp_path("theirs.png");
            CHECK(image_png_write(mine, W, H, nch, src, bits, err, sizeof err) == 0);
            CHECK(write_image(theirs, W, H, NULL, nch, src, bits, NULL, NULL, err, sizeof err) == 0);
            int w1, h1, b1, c1, w2, h2, b2, c2;
            unsigned char *a = read_png(mine, &w1, &h1, &b1, &c1);
            unsigned char *b = read_png(theirs, &w2, &h2, &b2, &c2);
            CHECK(a && b && w1 == W && h1 == H && b1 == bits && w2 == W && h2 == H && b2 == bits &&
                  c1 == c2);
            CHECK(a && b && memcmp(a, b, n) == 0);
            free(a);
            free(b);
            for (size_t k = 0; k < sizeof comps / sizeof comps[0]; k++) {
                mine = tmp_path("mine.tif");
                theirs = tmp_path("theirs.tif");
                CHECK(image_tiff_write(mine, W, H, nch, src, bits, comps[k], err, sizeof err) == 0);
                CHECK(write_image(theirs, W, H, NULL, nch, src, bits, NULL,
                                  comps[k] ? comps[k] : "lzw", err, sizeof err) == 0);
                TiffTags t1, t2;
                size_t n1 = 0, n2 = 0;
                a = read_tiff(mine, &t1, &n1);
                b = read_tiff(theirs, &t2, &n2);
                CHECK(a && b && n1 == n && n2 == n && memcmp(a, b, n) == 0);
                CHECK(memcmp(&t1, &t2, sizeof t1) == 0);
                CHECK(comps[k] || t1.comp == COMPRESSION_LZW);
                if (memcmp(&t1, &t2, sizeof t1) != 0)
                    printf("  tags differ: %d channels, %d bits, compression %s\n", nch, bits,
                           comps[k] ? comps[k] : "default");
                free(a);
                free(b);
            }
            sl_free(src);
        }
    bridge_close(dl);
}

/* A PNG's colour is divided by its alpha; a TIFF's is kept. */
TEST(png_unpremultiplies)
{
    uint8_t px[8] = {64, 32, 16, 128, 200, 200, 200, 0};
    char err[256];
    CHECK(image_png_write(tmp_path("u.png"), 2, 1, 4, px, 8, err, sizeof err) == 0);
    int w, h, b, c;
    unsigned char *r = read_png(tmp_path("u.png"), &w, &h, &b, &c);
    CHECK(r && w == 2 && h == 1 && b == 8 && c == PNG_COLOR_TYPE_RGB_ALPHA);
    if (r) {
        CHECK(r[0] == 127 && r[1] == 63 && r[2] == 31 && r[3] == 128);
        CHECK(r[4] == 200 && r[7] == 0);
    }
    free(r);
    CHECK(image_tiff_write(tmp_path("u.tif"), 2, 1, 4, px, 8, "none", err, sizeof err) == 0);
    TiffTags t;
    size_t n = 0;
    r = read_tiff(tmp_path("u.tif"), &t, &n);
    CHECK(r && n == 8 && memcmp(r, px, 8) == 0 && t.extra == EXTRASAMPLE_ASSOCALPHA);
    free(r);
}

/* The bytes of a file (malloc'd), NULL when it cannot be read. */
static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    unsigned char *buf = NULL;
    size_t cap = 0;
    *n = 0;
    for (;;) {
        if (*n == cap) {
            cap = cap ? cap * 2 : 65536;
            buf = realloc(buf, cap);
        }
        size_t k = fread(buf + *n, 1, cap - *n, f);
        if (k == 0)
            break;
        *n += k;
    }
    fclose(f);
    return buf;
}

/* Rows given a few at a time, in uneven runs, make the bytes the
 * whole-image call makes; a file closed before its last row, or given
 * rows past it, is an error naming it. */
TEST(rows_in_pieces_same_file)
{
    char err[256];
    static const int runs[] = {1, 7, 32, 33, 0, 100, 83};
    for (int tiff = 0; tiff <= 1; tiff++)
        for (int bits = 8; bits <= 16; bits += 8) {
            int nch = 4;
            void *src = make_samples(nch, bits);
            size_t rowbytes = (size_t)W * (size_t)nch * (size_t)(bits / 8);
            const char *whole = tmp_path(tiff ? "whole.tif" : "whole.png");
            const char *parts = tmp_path(tiff ? "parts.tif" : "parts.png");
            CHECK((tiff ? image_tiff_write(whole, W, H, nch, src, bits, NULL, err, sizeof err)
                        : image_png_write(whole, W, H, nch, src, bits, err, sizeof err)) == 0);
            ImageIntOut *o = image_int_open(parts, tiff, W, H, nch, bits, NULL, err, sizeof err);
            CHECK(o != NULL);
            if (!o) {
                sl_free(src);
                continue;
            }
            int y = 0;
            for (size_t k = 0; k < sizeof runs / sizeof runs[0]; k++) {
                CHECK(image_int_rows(o, runs[k], (const unsigned char *)src + (size_t)y * rowbytes,
                                     err, sizeof err) == 0);
                y += runs[k];
            }
            CHECK(y == H);
            CHECK(image_int_close(o, err, sizeof err) == 0);
            size_t na = 0, nb = 0;
            unsigned char *a = slurp(whole, &na), *b = slurp(parts, &nb);
            CHECK(a && b && na == nb && memcmp(a, b, na) == 0);
            free(a);
            free(b);
            sl_free(src);
        }
    uint8_t px[6] = {1, 2, 3, 4, 5, 6};
    ImageIntOut *o = image_int_open(tmp_path("short.png"), 0, 1, 2, 3, 8, NULL, err, sizeof err);
    CHECK(o && image_int_rows(o, 1, px, err, sizeof err) == 0);
    CHECK(o && image_int_rows(o, 2, px, err, sizeof err) == -1);
    CHECK(strstr(err, "short.png: 2 rows past the image's 2") != NULL);
    CHECK(o && image_int_close(o, err, sizeof err) == -1);
    CHECK(strstr(err, "short.png: closed after 1 of its 2 rows") != NULL);
    o = image_int_open(tmp_path("short.tif"), 1, 1, 2, 3, 8, NULL, err, sizeof err);
    CHECK(o && image_int_rows(o, 1, px, err, sizeof err) == 0);
    CHECK(o && image_int_close(o, err, sizeof err) == -1);
    CHECK(strstr(err, "short.tif: closed after 1 of its 2 rows") != NULL);
}

TEST(errors_name_the_file)
{
    uint8_t px[3] = {1, 2, 3};
    char err[256];
    CHECK(image_png_write("/nonexistent-dir/x.png", 1, 1, 3, px, 8, err, sizeof err) == -1);
    CHECK(strstr(err, "/nonexistent-dir/x.png: cannot open for writing") != NULL);
    CHECK(image_tiff_write("/nonexistent-dir/x.tif", 1, 1, 3, px, 8, NULL, err, sizeof err) == -1);
    CHECK(strncmp(err, "/nonexistent-dir/x.tif: ", 24) == 0);
    CHECK(image_png_write(tmp_path("b.png"), 1, 1, 5, px, 8, err, sizeof err) == -1);
    CHECK(strstr(err, "b.png: bad image size, channel count or bit depth") != NULL);
    CHECK(image_tiff_write(tmp_path("b.tif"), 0, 1, 3, px, 8, NULL, err, sizeof err) == -1);
    CHECK(strstr(err, "b.tif: bad image size") != NULL);
    CHECK(image_tiff_write(tmp_path("b.tif"), 1, 1, 3, px, 8, "jpeg", err, sizeof err) == -1);
    CHECK(strstr(err, "b.tif: unknown TIFF compression 'jpeg'") != NULL);
}

int main(void)
{
    TIFFSetWarningHandler(quiet_tiff);
    snprintf(tmpdir, sizeof tmpdir, "/tmp/test_image_int_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    RUN(same_files_as_the_bridge);
    RUN(png_unpremultiplies);
    RUN(rows_in_pieces_same_file);
    RUN(errors_name_the_file);
    static const char *files[] = {"mine.png", "theirs.png", "mine.tif", "theirs.tif", "u.png",
                                  "u.tif", "b.png", "b.tif", "whole.png", "parts.png", "whole.tif",
                                  "parts.tif", "short.png", "short.tif"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        unlink(tmp_path(files[i]));
    rmdir(tmpdir);
    CHECK_EXIT();
}
