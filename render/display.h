/* display.h: writing a Film to the scene's Displays, and reading EXR back.
 *
 * Displays are written row by row as the film's rows become final
 * (DisplayStream), so a frame never needs a copy of the image: EXR as
 * scanlines, chunk by chunk; TIFF and PNG scanline by scanline through the
 * bridge (PNG cannot be tiled, and scanlines in order suit all three).
 *
 * The format follows the image name's extension (then the Display type):
 * .exr goes through OpenEXR's C library (scanlines, the mode's channels
 * R,G,B / A / Z or an output variable's Y or R,G,B, half or float (Z
 * always float), zip or no compression); .png and .tif/.tiff through
 * libpng and libtiff (render/image_int.h), clamped to [0,1] and quantised
 * with round-to-nearest (8-bit PNG, 8- or 16-bit TIFF), or by the Quantize
 * option's one/min/max/dither; depth and unquantised TIFFs are floats,
 * written through the OIIO bridge. Exposure maps the colour channels first;
 * a CropWindow writes only its pixels, and records where they are in the
 * frame: an EXR's data window inside its display window of the whole
 * frame, a TIFF's and a PNG's origin (a TIFF also keeps the frame's size;
 * such a PNG or TIFF is written through the bridge). The bridge is a shared
 * library loaded on the first float TIFF, cropped PNG/TIFF or image read
 * only. No NaN or Inf is ever written: such values become 0
 * and are counted as a warning.
 *
 * Display types are display drivers, one row each in display.c's table:
 * "file" (PRMan's default, a TIFF), "tiff", "png", "openexr"/"exr", the depth
 * drivers "zfile" and "shadow", and the interactive viewers ("framebuffer",
 * "it", "piqsl", "x11", "windows"). With no viewer to show it, an
 * interactive display's image is written to a file, its name when that ends
 * in a known extension, else the name with ".tif" added, with a warning
 * naming the file: a render made for a window is not lost on a machine that
 * has none. An unknown type is written as the extension says, else as TIFF,
 * with a warning naming what was done. */
#ifndef RENDER_DISPLAY_H
#define RENDER_DISPLAY_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "film.h"
#include "oiio_bridge.h"
#include "scene.h"

typedef struct {
    FILE *diag;               /* messages; NULL: stderr */
    const char *bridge_path;  /* the OIIO bridge library (SL_BRIDGE_PATH by default) */
    void *bridge;             /* dlopen handle: NULL until a PNG/TIFF is written */
    int bridge_failed;        /* tried and failed: do not retry */
    OiioOpenImageFn open_image;   /* looked up in the bridge */
    OiioWriteRowsFn write_rows;
    OiioCloseImageFn close_image;
    OiioReadImageFn read_image;
    OiioFreeFn free_image;
    int nwarnings, nerrors;
    int viewer_served;        /* framebuffer displays are served as a web page
                                 (render/webfb.h): their file is written without
                                 the warning that there is no viewer */
} DisplayCtx;

typedef enum {
    DRIVER_UNKNOWN, DRIVER_FILE, DRIVER_TIFF, DRIVER_PNG, DRIVER_EXR, DRIVER_DEPTH,
    DRIVER_VIEWER
} DisplayDriver;

/* The driver a Display type names (DRIVER_UNKNOWN for none of the table). */
DisplayDriver display_driver(const char *type);

/* A Display mode of RISpec's "rgb", "a" and "z" in that order (empty: "rgb"):
 * which are present; 0 when it is no such combination (an output variable's
 * name). */
int display_mode_parts(const char *m, int *rgb, int *a, int *z);

void display_init(DisplayCtx *d, FILE *diag);
void display_close(DisplayCtx *d);      /* unloads the bridge */
int display_bridge_loaded(const DisplayCtx *d);

/* Write one display / every display of the options from a whole film. 0,
 * or -1 after a message "name: error: ..." (each failing display is
 * reported). */
int display_write(DisplayCtx *d, const DisplaySpec *spec, const Film *film);
/* display_write_all writes each image to the name its Display gives, with
 * the frame number and the tile of the run (frames_image_name). */
int display_write_all(DisplayCtx *d, const Options *opt, const Film *film);

/* The displays of a frame written as its rows arrive: display_stream_rows
 * is a FilmSink (user: the stream); the first rows open every display of
 * the options (with the film's size, output variables and view; one that
 * cannot be written is reported and left out), each row is converted and
 * written as it comes, and at most one EXR chunk (16 rows) is held per
 * display. display_stream_close finishes the files, or removes them when
 * discard (the frame failed): 0, or -1 when a display failed. */
typedef struct DisplayStream DisplayStream;
DisplayStream *display_stream_new(DisplayCtx *d, const Options *opt);
int display_stream_rows(void *user, const Film *film, int y0, int y1);
int display_stream_close(DisplayStream *s, int discard);

/* Where an image's pixels lie: a data window of w x h pixels at (x, y)
 * inside a display window of full_w x full_h at the origin. */
typedef struct {
    int full_w, full_h;
    int x, y, w, h;
} DisplayWindow;

/* An EXR written a few rows at a time, in order: nchannels (1 to 8) named
 * channels, half or float (float_z: a "Z" channel stays float), zip or no
 * compression. display_exr_rows takes the next nrows rows of interleaved
 * floats (non-finite values must already be gone); display_exr_close
 * finishes the file (an error when rows are missing) and frees it. NULL /
 * -1 with "path: reason" in err. */
typedef struct ExrOut ExrOut;
ExrOut *display_exr_open(const char *path, const DisplayWindow *win, int nchannels,
                         const char *const *names, int half, int float_z, int compress,
                         char *err, size_t errlen);
int display_exr_rows(ExrOut *o, const float *pixels, int nrows, char *err, size_t errlen);
int display_exr_close(ExrOut *o, char *err, size_t errlen);

/* An EXR of w x h pixels, nchannels (3: R,G,B, 4: R,G,B,A) interleaved
 * floats. Non-finite values must already be gone (display_write sees to
 * it). 0, or -1 with "path: reason" in err. */
int display_write_exr(const char *path, int w, int h, int nchannels, const float *pixels,
                      int half, int compress, char *err, size_t errlen);

/* The same with nchannels (1 to 8) named channels; float_z: a "Z"
 * channel is float even in a half file. origin (NULL: the image is the
 * whole frame) is x, y, width, height: the pixels are the data window
 * from (x, y) inside a display window of width x height. */
int display_write_exr_named(const char *path, int w, int h, const int origin[4], int nchannels,
                            const char *const *names, const float *pixels, int half,
                            int float_z, int compress, char *err, size_t errlen);

/* Read a scanline EXR: channels R, G, B, A (those present,
 * in that order) followed by any others in name order, as interleaved
 * floats in *pixels (free with sl_free). 0, or -1 with "path: reason". */
int display_read_exr(const char *path, int *w, int *h, int *nchannels, float **pixels,
                     char *err, size_t errlen);

/* The same, telling also where the pixels lie and how they are stored:
 * the data window's corner, the display window's corner and size, each
 * channel's name and pixel type (in the order of the pixels), and whether
 * the file is compressed (any compression but none). */
#define DISPLAY_EXR_MAX_CHANNELS 64
typedef struct {
    int x, y;
    int full_x, full_y, full_w, full_h;
    int compressed;
    char names[DISPLAY_EXR_MAX_CHANNELS][64];
    int half[DISPLAY_EXR_MAX_CHANNELS];
} DisplayExrInfo;
int display_read_exr_info(const char *path, DisplayExrInfo *info, int *w, int *h,
                          int *nchannels, float **pixels, char *err, size_t errlen);

/* Read a PNG/TIFF (any OIIO format) through the bridge, loading it. The
 * pixels are sl_malloc'd interleaved floats. */
int display_read_image(DisplayCtx *d, const char *path, int *w, int *h, int *nchannels,
                       float **pixels, char *err, size_t errlen);

/* Helpers exposed for tests: float <-> half (round to nearest even,
 * finite inputs beyond the half range clamp to +-65504), and the [0,1]
 * quantisers with round-to-nearest. */
uint16_t display_float_to_half(float f);
float display_half_to_float(uint16_t h);
uint8_t display_quantize8(float v);
uint16_t display_quantize16(float v);

#endif
