/* image_int.h: PNG and TIFF files of 8- or 16-bit integer samples, written
 * through libpng and libtiff directly, so that a render writing one never
 * loads OpenImageIO (which stays for textures, float TIFF and reading).
 *
 * The files hold what the OpenImageIO writers made of the same samples
 * (tests/unit/test_image_int.c compares them): a PNG's colour is divided
 * by its alpha (PNG alpha is unassociated; the film's is premultiplied) as
 * round-down integer arithmetic, clamped to the largest sample; a TIFF
 * keeps the samples as they are, one strip every 32 rows, the horizontal
 * predictor with LZW and deflate, and marks a fourth channel as
 * associated alpha. */
#ifndef RENDER_IMAGE_INT_H
#define RENDER_IMAGE_INT_H

#include <stddef.h>

/* w x h pixels of nchannels (1 to 4) interleaved samples, uint8_t when
 * bits is 8, host-order uint16_t when 16. compression (TIFF only): NULL
 * (LZW, the default of PRMan's and Pixie's TIFF displays: on a rendered
 * frame as small as deflate's file at a fifth of its time), "none", "zip",
 * "deflate", "lzw" or "packbits". 0, or -1 with "path: reason" in err. */
int image_png_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                    char *err, size_t errlen);
int image_tiff_write(const char *path, int w, int h, int nchannels, const void *data, int bits,
                     const char *compression, char *err, size_t errlen);

/* The same written a few rows at a time, in order, as a render's rows become
 * final: image_int_open (tiff 1: a TIFF, 0: a PNG; NULL with err set when
 * it cannot be opened), image_int_rows (the next n rows, interleaved as
 * above), image_int_close (finishes the file and frees the handle, even on
 * failure; a file closed before its last row, or after a failed write, is
 * an error). */
typedef struct ImageIntOut ImageIntOut;
ImageIntOut *image_int_open(const char *path, int tiff, int w, int h, int nchannels, int bits,
                            const char *compression, char *err, size_t errlen);
int image_int_rows(ImageIntOut *o, int n, const void *data, char *err, size_t errlen);
int image_int_close(ImageIntOut *o, char *err, size_t errlen);

#endif
