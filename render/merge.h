/* merge.h: joining the tiles of a frame into its image (rendrib --merge).
 *
 * Each tile image records where it lies in the frame (render/display.h:
 * an EXR's data window inside its display window, a TIFF's or PNG's
 * origin); the tiles, of any sizes, must not overlap and must cover a
 * rectangle exactly, and share the frame, the channels and their pixel
 * types. The joined image is that rectangle inside the same frame, written
 * as rendrib writes a whole render: an EXR through the same writer, with
 * the tiles' channels, pixel types and compression, so a frame joined
 * from its tiles has the bytes of the frame rendered whole; another format
 * through the OIIO bridge, pixel values unchanged (no requantising). The
 * image is written under a temporary name and renamed into place, so a
 * missing, unreadable or mismatched tile leaves nothing at the name. */
#ifndef RENDER_MERGE_H
#define RENDER_MERGE_H

#include <stdio.h>
#include "display.h"

/* Join tiles[0..n) into out. 0, or -1 after "name: error: ..." lines on
 * d's diagnostics (every bad tile is named). */
int merge_images(DisplayCtx *d, const char *out, const char *const *tiles, int n);

#endif
