/* film.h: the rendered image and the statistics of a render.
 *
 * A Film holds the filtered pixels, 4 floats (r, g, b, a) per pixel, a
 * depth, and the output variables, row 0 at the top of the image, in bands
 * of rows (a bucket's height). reyes.c fills it bucket by bucket; what
 * reads it goes through film_rgba, film_z and film_aov. A whole film
 * (film_init) is one band that stays: its pixels are also f->rgba, f->z
 * and f->aov. A streamed film (film_stream_begin, used when a sink is set)
 * holds only the bands whose buckets are in flight: as the oldest band's
 * last bucket lands, its rows go to the sink (the display drivers, the
 * framebuffer page) in order and the band is freed, so memory follows the
 * buckets in flight, not the frame. A watcher (FilmWatch: rendrib's
 * progress bar, the framebuffer page) is told of each bucket as it lands. */
#ifndef RENDER_FILM_H
#define RENDER_FILM_H

#include <stddef.h>
#include <stdint.h>

struct Film;

/* Called by reyes_render as each bucket's pixels land in the film, from the
 * worker thread that filtered them (concurrently: the callee serialises):
 * done of total buckets (those inside the crop window), the bucket's pixels
 * [x0, x1) x [y0, y1), and the seconds it took. */
typedef struct {
    void (*bucket)(void *user, const struct Film *f, int x0, int y0, int x1, int y1, int done,
                   int total, double seconds);
    void *user;
} FilmWatch;

/* Rows [y0, y1) are final: called in increasing order of rows, each row at
 * most once, by one thread at a time; rows of bands that hold no bucket of
 * the crop window are never sent (they were never rendered: zero, depth
 * 1e30). 0, or -1 when the sink can take no more rows (it is not called
 * again). */
typedef struct {
    int (*rows)(void *user, const struct Film *f, int y0, int y1);
    void *user;
} FilmSink;

typedef struct {
    float *rgba, *z, *aov;   /* rows * width * (4, 1, naov * 3) floats */
} FilmBand;

struct FilmFlow;

typedef struct Film {
    int width, height;
    float *rgba;             /* whole films: width * height * 4, else NULL */
    float *z;                /* whole films: width * height: the nearest opaque
                                camera-space depth among the pixel's own samples,
                                1e30 where none is (a "z" display writes it) */
    int naov;                /* arbitrary output variables: */
    const char *const *aov_names;  /* their names (Options.aovs) */
    float *aov;              /* whole films: width * height * naov * 3, filtered like rgba */
    int band_rows;           /* rows per band (height for a whole film) */
    int nbands;
    FilmBand *bands;         /* band k holds rows [k * band_rows, ...); NULL while
                                not held (a streamed film) */
    int have_view;           /* the two matrices below are set (reyes.c) */
    float world_to_camera[16], world_to_screen[16]; /* row vectors; screen maps the
                                image to [-1,1]^2 (a shadow map's matrices) */
    FilmWatch watch;         /* set by the caller after film_init; kept by reyes_render */
    FilmSink sink;           /* set by the caller: reyes_render streams the film to it */
    struct FilmFlow *flow;   /* a streamed film's bookkeeping (film.c) */
    size_t peak_bytes;       /* the most pixel memory a streamed film held at once */
} Film;

/* 0, or -1 (nothing held) when the size is bad or does not fit in memory. */
int film_init(Film *f, int width, int height);
/* The output variables' planes of a whole film (naov of them, zeroed):
 * 0, or -1 when they do not fit (none are then held). */
int film_alloc_aov(Film *f, int naov);
void film_free(Film *f);

static inline float *film_rgba(const Film *f, int x, int y)
{
    const FilmBand *b = &f->bands[y / f->band_rows];
    return b->rgba + ((size_t)(y % f->band_rows) * (size_t)f->width + (size_t)x) * 4;
}

static inline float *film_z(const Film *f, int x, int y)
{
    const FilmBand *b = &f->bands[y / f->band_rows];
    return b->z + (size_t)(y % f->band_rows) * (size_t)f->width + (size_t)x;
}

static inline float *film_aov(const Film *f, int x, int y)
{
    const FilmBand *b = &f->bands[y / f->band_rows];
    return b->aov + ((size_t)(y % f->band_rows) * (size_t)f->width + (size_t)x) *
                        (size_t)f->naov * 3;
}

/* A streamed film of width x height in bands of band_rows rows, naov
 * output variables: expect[k] buckets will land in band k, and a bucket may
 * start in band k only while k is less than ahead bands past the oldest
 * band not yet sent (so at most ahead bands are held). prepare, when
 * set, is called on each band's rows just before they go to the sink (the
 * imager; the same one-thread-at-a-time rule). The watch and sink stay. 0,
 * or -1 when even the bookkeeping does not fit. */
typedef void (*FilmPrepareFn)(void *user, struct Film *f, int y0, int y1);
int film_stream_begin(Film *f, int width, int height, int band_rows, int naov,
                      const char *const *aov_names, const int *expect, int ahead,
                      FilmPrepareFn prepare, void *prepare_user);
/* Before a bucket of band k is rendered: waits while k is too far ahead,
 * then holds the band (zeroed, depth 1e30). 0; -1 when the film was
 * stopped (film_stream_stop), -2 when the band does not fit in memory:
 * the bucket is not rendered. */
int film_band_take(Film *f, int k);
/* After a bucket of band k has landed: sends every band that is now
 * complete, oldest first, to the sink, and frees it. */
void film_band_done(Film *f, int k);
/* Wakes every waiting bucket with -1: the render stops. */
void film_stream_stop(Film *f);
/* Sends the bands still held or still expected, in order (those not
 * rendered as they are: zero), then frees the bookkeeping. -1 when a band
 * could not be held (the rows after it are not sent), else 0. */
int film_stream_end(Film *f);

#define STATS_DICED_SETS 8

/* What --stats prints. Times are wall-clock seconds summed over threads
 * (so with 2 threads they can add up to twice the elapsed time). */
typedef struct {
    uint64_t grids, micropolygons, shaded_points, samples_hit;
    uint64_t diced_points;         /* grid points diced, shaded or then found hidden */
    uint64_t rays;                 /* rays cast by shaders */
    uint64_t prims_split, prims_culled;
    uint64_t hidden_pieces;        /* pieces and diced grids culled unshaded behind
                                    * what their bucket had drawn (render/reyes.c) */
    uint64_t pixel_samples;        /* image pixels x samples per pixel */
    uint64_t shader_errors;        /* runtime errors shaders reported (VM_DIAG_ERROR): the
                                    * image is still written, but rendrib exits 1 */
    uint64_t nonfinite_shaded;     /* non-finite Ci/Oi values replaced by 0 */
    uint64_t nonfinite_pixels;     /* non-finite film values written as 0 */
    double t_parse, t_bvh, t_dice, t_shade, t_trace, t_texture, t_hide, t_filter, t_output, t_total;
    struct {
        uint32_t globals;          /* GL_BIT of each global diced */
        uint64_t grids;
    } diced[STATS_DICED_SETS];     /* camera grids by the globals their shaders read,
                                    * in increasing order of the mask */
    int ndiced;
    uint64_t diced_other;          /* grids of further sets */
    int threads;
    size_t film_bytes;             /* the most pixel memory the film held at once */
    size_t cache_peak_bytes;       /* the most shaded-grid data kept for other buckets */
    int cache_peak_grids;          /* the most grids kept for other buckets at once */
    int cache_left;                /* grids still kept when the last bucket finished */
    int film_band_rows;
    int env_convolved;             /* environment maps convolved at a first lookup */
    int env_stored;                /* stored convolved tables read instead (texture.h) */
    int lazy_bvh;                  /* the BVH was built at the first ray (render/reyes.c) */
    size_t lazy_triangles;
} RenderStats;

#endif
