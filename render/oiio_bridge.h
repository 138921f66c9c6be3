/* oiio_bridge.h: the C face of the one C++ file, a shared library over
 * OpenImageIO that rendrib loads with dlopen only when it needs OIIO (a
 * PNG or TIFF display). Linking OIIO costs every process ~0.35 s and
 * ~128 MB at start, so nothing links it directly: callers look the
 * functions up by the names below (OIIO_BRIDGE_*), typed by the *Fn
 * typedefs.
 *
 * Pixels are interleaved, rows top to bottom. Errors come back as -1 with
 * a message in err. */
#ifndef RENDER_OIIO_BRIDGE_H
#define RENDER_OIIO_BRIDGE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Write w x h pixels of nchannels, already quantised: bits 8 -> uint8_t,
 * 16 -> uint16_t per channel. The format follows the file name. */
int oiio_write_image(const char *path, int w, int h, int nchannels, const void *data,
                     int bits, char *err, size_t errlen);
/* Read any image OIIO knows as float; *pixels is malloc'd, free it with
 * oiio_free (the library's allocator). */
int oiio_read_image(const char *path, int *w, int *h, int *nchannels, float **pixels,
                    char *err, size_t errlen);
void oiio_free(void *p);

#ifdef __cplusplus
}
#endif

typedef int (*OiioWriteImageFn)(const char *, int, int, int, const void *, int, char *, size_t);
typedef int (*OiioReadImageFn)(const char *, int *, int *, int *, float **, char *, size_t);
typedef void (*OiioFreeFn)(void *);

#define OIIO_BRIDGE_WRITE_IMAGE "oiio_write_image"
#define OIIO_BRIDGE_READ_IMAGE "oiio_read_image"
#define OIIO_BRIDGE_FREE "oiio_free"

#endif
