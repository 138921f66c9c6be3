/* film.h: the rendered image and the statistics of a render.
 *
 * A Film holds the filtered pixels, 4 floats (r, g, b, a) per pixel, row 0 at
 * the top of the image. reyes.c fills it; display.c writes it. A watcher
 * (FilmWatch: rendrib's progress bar) is told of each bucket as it lands. */
#ifndef RENDER_FILM_H
#define RENDER_FILM_H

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

typedef struct Film {
    int width, height;
    float *rgba;             /* width * height * 4 */
    float *z;                /* width * height: the nearest opaque camera-space
                                depth among the pixel's own samples, 1e30 where
                                none is (a "z" display writes it) */
    int naov;                /* arbitrary output variables: */
    const char *const *aov_names;  /* their names (Options.aovs) */
    float *aov;              /* width * height * naov * 3, filtered like rgba */
    int have_view;           /* the two matrices below are set (reyes.c) */
    float world_to_camera[16], world_to_screen[16]; /* row vectors; screen maps the
                                image to [-1,1]^2 (a shadow map's matrices) */
    FilmWatch watch;         /* set by the caller after film_init; kept by reyes_render */
} Film;

/* 0, or -1 (nothing held) when the size is bad or does not fit in memory. */
int film_init(Film *f, int width, int height);
void film_free(Film *f);

#define STATS_DICED_SETS 8

/* What --stats prints. Times are wall-clock seconds summed over threads
 * (so with 2 threads they can add up to twice the elapsed time). */
typedef struct {
    uint64_t grids, micropolygons, shaded_points, samples_hit;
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
    int lazy_bvh;                  /* the BVH was built at the first ray (render/reyes.c) */
    size_t lazy_triangles;
} RenderStats;

#endif
