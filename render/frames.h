/* frames.h: the frames and tiles of a run, and the names of their images.
 *
 * A RIB file's FrameBegin blocks are numbered; `rendrib --frames A-B`
 * renders those whose number lies in A..B. A Display name may carry the
 * frame number as printf does: "beauty.%04d.exr" of frame 7 is
 * "beauty.0007.exr" ("%d", "%4d", "%04d"; "%%" is a '%'; a world outside
 * any FrameBegin is frame 0).
 *
 * `rendrib --tile I/N` renders tile I (1 to N) of the frame: the pixels of
 * the CropWindow (the whole frame without one) are cut into a grid of N
 * rectangles, as near square as N allows, their edges on the bucket grid
 * when there are enough buckets, numbered row by row from the top left.
 * Tile I of image "NAME.EXT" is written as "NAME.tileIofN.EXT" (the tile's
 * pixels only, their place in the frame recorded: render/display.h), and
 * `rendrib --merge` (render/merge.h) joins the N of them back into NAME.EXT. */
#ifndef RENDER_FRAMES_H
#define RENDER_FRAMES_H

#include <stddef.h>

/* A --frames range: "A-B" or "A" (whole numbers, A <= B). 0, or -1 with
 * the reason in err. */
int frames_parse_range(const char *s, int *first, int *last, char *err, size_t errlen);

/* A --tile argument "I/N" (1 <= I <= N). 0, or -1 with the reason. */
int frames_parse_tile(const char *s, int *index, int *count, char *err, size_t errlen);

/* The pixels (x0 y0 x1 y1, inclusive) of tile index (1-based) of count
 * tiles of the rectangle area (inclusive), buckets of bucket pixels. 0, or
 * -1 when count tiles cannot all hold a pixel. */
int frames_tile_rect(const int area[4], int bucket, int index, int count, int rect[4]);

/* The file an image of a Display named pattern is written to in frame
 * number frame, as tile index of count (count 0: the whole image). 0, or
 * -1 when it does not fit in n bytes. */
int frames_image_name(const char *pattern, int frame, int index, int count, char *out,
                      size_t n);

/* The file tile index of count of the image name is written to. 0, or -1
 * when it does not fit in n bytes. */
int frames_tile_name(const char *name, int index, int count, char *out, size_t n);

/* "1-3, 7, 9-10": the sorted distinct numbers of list[n] as ranges. */
void frames_describe(const int *list, int n, char *out, size_t size);

/* How many numbers of first..last list[n] lacks, described as above in out. */
long long frames_missing(const int *list, int n, int first, int last, char *out, size_t size);

#endif
