/* oiio_bridge.h: the C face of the one C++ file, a shared library over
 * OpenImageIO that rendrib loads with dlopen only when it needs OIIO (a
 * PNG or TIFF display, a texture lookup). Linking OIIO costs every process
 * ~0.35 s and ~128 MB at start, so nothing links it directly: callers look
 * the functions up by the names below (OIIO_BRIDGE_*), typed by the *Fn
 * typedefs.
 *
 * Pixels are interleaved, rows top to bottom. Errors come back as -1 with
 * a message in err. A writer's origin (NULL: the image is the whole
 * frame) is x, y, width, height: the pixels start at (x, y) of a frame of
 * width x height (a TIFF keeps all four, a PNG the position only).
 *
 * Textures (used by render/texture.c): one TextureSystem (oiio_tex_new) is
 * shared by every thread; each thread makes its own per-thread record
 * (oiio_tex_thread_new) and resolves file names to handles once
 * (oiio_tex_handle). A lookup (oiio_tex_lookup) takes a whole batch of
 * lanes and loops inside the library. Coordinates follow our conventions
 * and are converted here, once: t = 0 is the top row (as in OIIO); a
 * lat-long environment map is RISpec's (z up, longitude 0 at the left
 * edge: s = atan2(y, x) / 2pi, t = acos(z) / pi) whatever up axis the file
 * declares; environment blur is a fraction of the map (pi * blur radians
 * of filter angle; render/texture.c blurs environment lookups itself). Scanline files are read as textures too (autotile 64,
 * automip), so an EXR the renderer wrote is a texture as it stands. */
#ifndef RENDER_OIIO_BRIDGE_H
#define RENDER_OIIO_BRIDGE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Write w x h pixels of nchannels, already quantised: bits 8 -> uint8_t,
 * 16 -> uint16_t per channel. format names the file format ("tiff",
 * "png"; NULL: the name's extension says); compression (NULL: the
 * format's default) is a TIFF's "none", "lzw", "packbits", "zip" or
 * "deflate" (the same as zip). */
int oiio_write_image(const char *path, int w, int h, const int *origin, int nchannels,
                     const void *data,
                     int bits, const char *format, const char *compression, char *err,
                     size_t errlen);
/* Read any image OIIO knows as float; *pixels is malloc'd, free it with
 * oiio_free (the library's allocator). */
int oiio_read_image(const char *path, int *w, int *h, int *nchannels, float **pixels,
                    char *err, size_t errlen);
void oiio_free(void *p);

/* Write w x h pixels of nchannels floats, channels named by chnames (NULL:
 * R, G, B, A, then the EXR defaults). A non-NULL worldtocamera and
 * worldtoscreen (4x4, row vectors: p' = p m) are stored as the file's
 * matrices, as a shadow map needs them. format names the file format
 * ("tiff"; NULL: the name's extension says); compression as above. */
int oiio_write_float_image(const char *path, int w, int h, const int *origin, int nchannels,
                           const float *data,
                           const char *const *chnames, const float *worldtocamera,
                           const float *worldtoscreen, const char *format,
                           const char *compression, char *err, size_t errlen);

/* Where an image's pixels lie: geom = x, y, width, height of the pixels,
 * then the frame's width and height (0 0 for a format that keeps no frame
 * size, as PNG). */
int oiio_image_geometry(const char *path, int geom[6], int *nchannels, char *err,
                        size_t errlen);
/* Paste the tiles (each at its own origin, in its own pixel type) into
 * one image of the pixels rect (x, y, width, height) of a frame of full[0] x
 * full[1], written to path in the format of the name `format` with the
 * first tile's pixel type and attributes. The caller has checked that the
 * tiles cover rect. */
int oiio_merge_images(const char *path, const char *format, const char *const *tiles, int n,
                      const int rect[4], const int full[2], char *err, size_t errlen);
/* A file written a few rows at a time, in order, as a render's rows
 * become final (rendrib's displays): w x h pixels of nchannels, bits 8
 * (uint8_t), 16 (uint16_t) or 32 (float) per channel; origin, chnames,
 * the matrices, format and compression as above (with chnames NULL and 8 or
 * 16 bits, the file is what oiio_write_image writes; with 32, what
 * oiio_write_float_image writes). NULL with err set when it cannot be
 * opened. oiio_write_rows writes rows [y0, y1) of the image (0 its first
 * row, wherever origin puts it), interleaved;
 * oiio_close_image finishes the file and frees the handle (even on
 * failure). */
void *oiio_open_image(const char *path, int w, int h, const int *origin, int nchannels, int bits,
                      const char *const *chnames, const float *worldtocamera,
                      const float *worldtoscreen, const char *format, const char *compression,
                      char *err, size_t errlen);
int oiio_write_rows(void *out, int y0, int y1, const void *data, char *err, size_t errlen);
int oiio_close_image(void *out, char *err, size_t errlen);

/* Compare two images of one size and channel count as idiff does
 * (ImageBufAlgo::compare): a pixel fails when any channel differs by more
 * than failthresh. oiio_write_difference writes |a - b| per channel to
 * path as float (the format its extension names). */
typedef struct {
    double meanerror, rms, psnr, maxerror;
    int maxx, maxy, maxc;           /* where the largest difference is */
    long long nfail, npixels;
} OiioCompare;
int oiio_compare_images(const char *a, const char *b, double failthresh, OiioCompare *out,
                        char *err, size_t errlen);
int oiio_write_difference(const char *a, const char *b, const char *path, char *err,
                          size_t errlen);

/* Convert any image into a tiled, MIP-mapped texture file (OIIO's
 * make_texture, as maketx does): mode OIIO_MAKE_TEXTURE, _SHADOW or
 * _LATLONG; filter names the MIP downsampling filter ("box", "gaussian",
 * ...; NULL: OIIO's default); swrap/twrap "black", "clamp", "periodic" or
 * NULL. The output format follows the name (.tx/.tif: TIFF, .exr). */
#define OIIO_MAKE_TEXTURE 0
#define OIIO_MAKE_SHADOW 1
#define OIIO_MAKE_LATLONG 2
int oiio_make_texture(int mode, const char *in, const char *out, const char *filter,
                      const char *swrap, const char *twrap, char *err, size_t errlen);

/* The texture system. oiio_tex_new: NULL with a reason on failure. */
void *oiio_tex_new(char *err, size_t errlen);
void oiio_tex_free(void *ts);
void *oiio_tex_thread_new(void *ts);
void oiio_tex_thread_free(void *ts, void *thread);
/* The handle of a file, NULL (with "name: reason") when it cannot be read
 * as an image. */
void *oiio_tex_handle(void *ts, void *thread, const char *name, char *err, size_t errlen);

/* Filters of a lookup. */
#define OIIO_INTERP_CLOSEST 0
#define OIIO_INTERP_BILINEAR 1
#define OIIO_INTERP_BICUBIC 2   /* bicubic when magnifying, bilinear otherwise */

#define OIIO_LOOKUP_TEXTURE 0
#define OIIO_LOOKUP_ENVIRONMENT 1

/* A batch of lookups: lane i is looked up when mask[i] != 0. texture:
 * coord[0], coord[1] are s, t and dx[0..1], dy[0..1] their change along
 * the footprint's two axes; environment: coord[0..2] a direction (not
 * necessarily unit) and dx, dy its change. NULL dx/dy: a point lookup.
 * Results: nchannels slabs out[k], channels past the file's get fill. */
typedef struct {
    int kind;
    int n;
    const unsigned char *mask;
    int firstchannel, nchannels;
    const float *coord[3];
    const float *dx[3], *dy[3];
    const float *sblur, *tblur;   /* per lane, NULL: 0 */
    float fill;
    int interp;
    float *out[4];
} OiioLookup;

/* 0, or -1 with "name: reason" (the lanes then hold fill). */
int oiio_tex_lookup(void *ts, void *thread, void *handle, const OiioLookup *q, char *err,
                    size_t errlen);
/* Facts about a file: "resolution" (2), "channels" (1), "type" (1: 0
 * plain, 1 lat-long environment, 2 shadow), "worldtocamera" and
 * "worldtoscreen" (16, row vectors). Returns the number of floats written,
 * or -1 when the file does not have it. */
int oiio_tex_info(void *ts, void *thread, void *handle, const char *data, float *vals, int max);
/* Reads every pixel of a map stored in scanlines (the texture system reads
 * them with no word when a strip is missing) and 0 when all of it is
 * there, or -1 with "path: reason". Tiled maps, whose missing tiles the
 * lookups report, are not read: 0 at once. */
int oiio_check_file(const char *path, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

typedef int (*OiioWriteImageFn)(const char *, int, int, const int *, int, const void *, int,
                                const char *, const char *, char *, size_t);
typedef int (*OiioReadImageFn)(const char *, int *, int *, int *, float **, char *, size_t);
typedef void (*OiioFreeFn)(void *);
typedef int (*OiioWriteFloatImageFn)(const char *, int, int, const int *, int, const float *,
                                     const char *const *, const float *, const float *,
                                     const char *, const char *, char *, size_t);
typedef int (*OiioImageGeometryFn)(const char *, int *, int *, char *, size_t);
typedef int (*OiioMergeImagesFn)(const char *, const char *, const char *const *, int,
                                 const int *, const int *, char *, size_t);
typedef void *(*OiioOpenImageFn)(const char *, int, int, const int *, int, int, const char *const *,
                                 const float *, const float *, const char *, const char *,
                                 char *, size_t);
typedef int (*OiioWriteRowsFn)(void *, int, int, const void *, char *, size_t);
typedef int (*OiioCloseImageFn)(void *, char *, size_t);
typedef int (*OiioCompareImagesFn)(const char *, const char *, double, OiioCompare *, char *,
                                   size_t);
typedef int (*OiioWriteDifferenceFn)(const char *, const char *, const char *, char *, size_t);
typedef int (*OiioMakeTextureFn)(int, const char *, const char *, const char *, const char *,
                                 const char *, char *, size_t);
typedef void *(*OiioTexNewFn)(char *, size_t);
typedef void (*OiioTexFreeFn)(void *);
typedef void *(*OiioTexThreadNewFn)(void *);
typedef void (*OiioTexThreadFreeFn)(void *, void *);
typedef void *(*OiioTexHandleFn)(void *, void *, const char *, char *, size_t);
typedef int (*OiioTexLookupFn)(void *, void *, void *, const OiioLookup *, char *, size_t);
typedef int (*OiioTexInfoFn)(void *, void *, void *, const char *, float *, int);
typedef int (*OiioCheckFileFn)(const char *, char *, size_t);

#define OIIO_BRIDGE_WRITE_IMAGE "oiio_write_image"
#define OIIO_BRIDGE_READ_IMAGE "oiio_read_image"
#define OIIO_BRIDGE_FREE "oiio_free"
#define OIIO_BRIDGE_WRITE_FLOAT_IMAGE "oiio_write_float_image"
#define OIIO_BRIDGE_IMAGE_GEOMETRY "oiio_image_geometry"
#define OIIO_BRIDGE_MERGE_IMAGES "oiio_merge_images"
#define OIIO_BRIDGE_OPEN_IMAGE "oiio_open_image"
#define OIIO_BRIDGE_WRITE_ROWS "oiio_write_rows"
#define OIIO_BRIDGE_CLOSE_IMAGE "oiio_close_image"
#define OIIO_BRIDGE_COMPARE_IMAGES "oiio_compare_images"
#define OIIO_BRIDGE_WRITE_DIFFERENCE "oiio_write_difference"
#define OIIO_BRIDGE_MAKE_TEXTURE "oiio_make_texture"
#define OIIO_BRIDGE_TEX_NEW "oiio_tex_new"
#define OIIO_BRIDGE_TEX_FREE "oiio_tex_free"
#define OIIO_BRIDGE_TEX_THREAD_NEW "oiio_tex_thread_new"
#define OIIO_BRIDGE_TEX_THREAD_FREE "oiio_tex_thread_free"
#define OIIO_BRIDGE_TEX_HANDLE "oiio_tex_handle"
#define OIIO_BRIDGE_TEX_LOOKUP "oiio_tex_lookup"
#define OIIO_BRIDGE_TEX_INFO "oiio_tex_info"
#define OIIO_BRIDGE_CHECK_FILE "oiio_check_file"

#endif
