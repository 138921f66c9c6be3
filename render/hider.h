/* hider.h: stochastic sampling of micropolygons into a bucket's sample
 * buffer, and the pixel filter that turns samples into film pixels.
 *
 * The buffer covers a rectangle of raster pixels (the bucket plus the
 * filter's reach) with xs x ys jittered stratified samples per pixel, whose
 * positions are a hash of (pixel x, pixel y, sample index): the same pixel
 * has the same samples in every bucket and on any number of threads.
 *
 * Each micropolygon is two triangles, (00, 10, 11) and (00, 11, 01), over
 * which depth, colour and opacity are interpolated linearly in raster space
 * (Gouraud: smoother than PRMan's default of one colour per micropolygon,
 * at the cost of the small bias of interpolating z rather than 1/z). A
 * sample keeps its nearest opaque fragment (a plain z-buffer) and a short
 * list of the transparent fragments in front of it, sorted near to far;
 * resolving composites them front to back over the opaque one. Colours are
 * premultiplied by opacity, as a shader's Ci is. */
#ifndef RENDER_HIDER_H
#define RENDER_HIDER_H

#include <stdint.h>
#include "grid.h"
#include "film.h"

/* Longest transparent list per sample; beyond it the two farthest
 * fragments are composited into one. */
#define HIDER_MAX_FRAGS 16
#define HIDER_PAD 8

typedef struct {
    float z;
    float c[3], o[3];
    int next;                /* index in the fragment pool, -1 at the end */
    int matte;               /* a Matte object's: hides, adds no colour or alpha */
} HiderFrag;

typedef struct {
    float x, y;              /* raster position */
    float z;                 /* nearest opaque depth (INFINITY: none) */
    float c[3];              /* its colour */
    int head, count;         /* transparent fragments in front of z */
    int matte;               /* the opaque fragment is a Matte object's */
    uint64_t order;          /* HiderBuf.order of the opaque fragment's grid */
} HiderSample;

/* Or'ed into hider_grid's `sides`: the grid is a Matte object's. */
#define HIDER_MATTE 4

typedef struct {
    int x0, y0, w, h;        /* raster pixels covered */
    int xs, ys, spp;
    float near_clip, far_clip;
    HiderSample *samples;    /* (py * w + px) * spp + k, from the bucket arena */
    float *sx, *sy;          /* the samples' x and y again, in one run each (the
                                hider tests them four at a time), readable
                                HIDER_PAD floats past the end */
    SL_BUF(HiderFrag) frags; /* kept across buckets, emptied by hider_begin */
    int free_frag;           /* fragments dropped or merged, for reuse; -1: none */
    uint64_t samples_hit;
    int naov;                /* set before hider_begin: AOV triples per sample */
    uint64_t order;          /* set before sampling a grid: its place in the order
                                the scene lists primitives and splits them (the
                                group, then the piece). Of two opaque fragments at
                                one depth the earlier grid's wins, in whatever order
                                they come (a bucket of opaque primitives is drawn
                                front to back, render/reyes.c) */
    float *aov;              /* per sample, the nearest opaque fragment's AOVs */
} HiderBuf;

/* Raster position of sample k of pixel (px, py) with xs x ys strata. */
void hider_sample_pos(int px, int py, int k, int xs, int ys, float *x, float *y);

void hider_begin(HiderBuf *hb, SlArena *a, int x0, int y0, int w, int h, int xs, int ys,
                 float near_clip, float far_clip);
/* Sample every micropolygon of a projected, shaded grid (of each of its
 * blocks, in order, for a packed one). Sides 1 culls the
 * micropolygons whose geometric normal faces away from the eye (seen in
 * their raster winding and the grid's `facing`); with HIDER_MATTE or'ed in,
 * its fragments hide what lies behind them but resolve to 0 colour and 0
 * alpha (RISpec's RiMatte). */
void hider_grid(HiderBuf *hb, const Grid *g, int sides);
/* One fragment-level entry point for tests and for the grid loop. */
void hider_add(HiderBuf *hb, int sample, float z, const float c[3], const float o[3]);
void hider_add_matte(HiderBuf *hb, int sample, float z, const float c[3], const float o[3],
                     int matte);
/* Composite sample i front to back: premultiplied rgb and alpha. */
void hider_resolve(const HiderBuf *hb, int sample, float rgba[4]);
/* Filter pixels [px0,px1) x [py0,py1) (inside the buffer's rectangle, shrunk
 * by the filter's reach) into the film. Returns the number of non-finite
 * values written as 0. */
uint64_t hider_filter(const HiderBuf *hb, SlArena *a, FilterType f, const float width[2],
                      int px0, int py0, int px1, int py1, Film *film);
void hider_free(HiderBuf *hb);

#endif
