/* film.c: the film's pixels (film.h): a whole film, one band allocated at
 * once (zeroed, depth 1e30; -1 when it does not fit), or a streamed film
 * whose bands are held while their buckets are in flight.
 *
 * A streamed film keeps, under one lock, the buckets still to land in
 * each band and the oldest band not yet sent. A bucket that would start
 * too far past the oldest band waits on a condition variable: the buckets
 * of the older bands were all taken before it, by threads that are not
 * waiting, so they land and it goes on. Whoever lands the last bucket of
 * the oldest band sends it, and every complete band after it, to the sink
 * with the lock released (one sender at a time, the `sending` flag), so
 * the other threads keep rendering while rows are written. */
#include <pthread.h>
#include <stdint.h>
#include <string.h>
#include "film.h"
#include "../base/base.h"

struct FilmFlow {
    pthread_mutex_t lock;
    pthread_cond_t moved;
    int *pending;            /* buckets still to land, per band */
    int oldest;              /* the first band not yet sent */
    int ahead;
    int sending, stopped, failed;
    size_t held;             /* bytes of the bands held */
    FilmPrepareFn prepare;
    void *prepare_user;
};

static size_t band_floats(const Film *f, int k, int per_pixel)
{
    int y0 = k * f->band_rows;
    int rows = f->height - y0 < f->band_rows ? f->height - y0 : f->band_rows;
    return (size_t)rows * (size_t)f->width * (size_t)per_pixel;
}

/* Allocates band k's planes, zeroed and the depth at 1e30: 0, or -1. */
static int band_alloc(Film *f, int k)
{
    FilmBand *b = &f->bands[k];
    size_t n = band_floats(f, k, 1);
    b->rgba = sl_try_calloc(n * 4, sizeof(float));
    b->z = sl_try_malloc(n * sizeof(float));
    b->aov = f->naov ? sl_try_calloc(n * (size_t)f->naov * 3, sizeof(float)) : NULL;
    if (!b->rgba || !b->z || (f->naov && !b->aov)) {
        sl_free(b->rgba);
        sl_free(b->z);
        sl_free(b->aov);
        memset(b, 0, sizeof *b);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        b->z[i] = 1e30f;
    return 0;
}

static size_t band_bytes(const Film *f, int k)
{
    return band_floats(f, k, 5 + 3 * f->naov) * sizeof(float);
}

static void band_free(Film *f, int k)
{
    FilmBand *b = &f->bands[k];
    sl_free(b->rgba);
    sl_free(b->z);
    sl_free(b->aov);
    memset(b, 0, sizeof *b);
}

int film_init(Film *f, int width, int height)
{
    memset(f, 0, sizeof *f);
    if (width <= 0 || height <= 0 || (size_t)width > SIZE_MAX / 16 / (size_t)height)
        return -1;
    f->width = width;
    f->height = height;
    f->band_rows = height;
    f->nbands = 1;
    f->bands = sl_try_calloc(1, sizeof *f->bands);
    if (!f->bands || band_alloc(f, 0) < 0) {
        film_free(f);
        return -1;
    }
    f->rgba = f->bands[0].rgba;
    f->z = f->bands[0].z;
    return 0;
}

int film_alloc_aov(Film *f, int naov)
{
    FilmBand *b = &f->bands[0];
    sl_free(b->aov);
    b->aov = NULL;
    f->aov = NULL;
    f->naov = 0;
    if (naov <= 0)
        return 0;
    b->aov = sl_try_calloc((size_t)f->width * (size_t)f->height * (size_t)naov * 3, sizeof(float));
    if (!b->aov)
        return -1;
    f->aov = b->aov;
    f->naov = naov;
    return 0;
}

void film_free(Film *f)
{
    for (int k = 0; f->bands && k < f->nbands; k++)
        band_free(f, k);
    sl_free(f->bands);
    if (f->flow) {
        pthread_mutex_destroy(&f->flow->lock);
        pthread_cond_destroy(&f->flow->moved);
        sl_free(f->flow->pending);
        sl_free(f->flow);
    }
    memset(f, 0, sizeof *f);
}

int film_stream_begin(Film *f, int width, int height, int band_rows, int naov,
                      const char *const *aov_names, const int *expect, int ahead,
                      FilmPrepareFn prepare, void *prepare_user)
{
    FilmWatch watch = f->watch;
    FilmSink sink = f->sink;
    film_free(f);
    f->watch = watch;
    f->sink = sink;
    if (width <= 0 || height <= 0 || band_rows <= 0)
        return -1;
    f->width = width;
    f->height = height;
    f->band_rows = band_rows;
    f->nbands = (height + band_rows - 1) / band_rows;
    f->naov = naov;
    f->aov_names = aov_names;
    f->bands = sl_try_calloc((size_t)f->nbands, sizeof *f->bands);
    struct FilmFlow *fl = sl_try_calloc(1, sizeof *fl);
    int *pending = sl_try_malloc((size_t)f->nbands * sizeof *pending);
    if (!f->bands || !fl || !pending) {
        sl_free(fl);
        sl_free(pending);
        film_free(f);
        return -1;
    }
    memcpy(pending, expect, (size_t)f->nbands * sizeof *pending);
    fl->pending = pending;
    fl->ahead = ahead > 0 ? ahead : 1;
    fl->prepare = prepare;
    fl->prepare_user = prepare_user;
    pthread_mutex_init(&fl->lock, NULL);
    pthread_cond_init(&fl->moved, NULL);
    f->flow = fl;
    return 0;
}

/* Bands that hold no bucket of the crop window are skipped, unsent. */
static void skip_empty(struct FilmFlow *fl, const Film *f)
{
    while (fl->oldest < f->nbands && fl->pending[fl->oldest] == 0 && !f->bands[fl->oldest].rgba) {
        fl->oldest++;
        pthread_cond_broadcast(&fl->moved);
    }
}

int film_band_take(Film *f, int k)
{
    struct FilmFlow *fl = f->flow;
    pthread_mutex_lock(&fl->lock);
    if (!fl->sending)
        skip_empty(fl, f);
    while (!fl->stopped && k >= fl->oldest + fl->ahead)
        pthread_cond_wait(&fl->moved, &fl->lock);
    int rc = fl->stopped ? -1 : 0;
    if (rc == 0 && !f->bands[k].rgba) {
        if (band_alloc(f, k) < 0) {
            rc = -2;
            fl->failed = 1;
        } else {
            fl->held += band_bytes(f, k);
            if (fl->held > f->peak_bytes)
                f->peak_bytes = fl->held;
        }
    }
    pthread_mutex_unlock(&fl->lock);
    return rc;
}

/* Sends the oldest band (allocated as zero when it was never held) and
 * frees it; the lock is held on entry and on return, released meanwhile. */
static int send_oldest(Film *f)
{
    struct FilmFlow *fl = f->flow;
    int k = fl->oldest;
    if (!f->bands[k].rgba) {
        if (band_alloc(f, k) < 0)
            return -1;
        fl->held += band_bytes(f, k);
        if (fl->held > f->peak_bytes)
            f->peak_bytes = fl->held;
    }
    pthread_mutex_unlock(&fl->lock);
    int y0 = k * f->band_rows, y1 = y0 + f->band_rows < f->height ? y0 + f->band_rows : f->height;
    if (fl->prepare)
        fl->prepare(fl->prepare_user, f, y0, y1);
    if (f->sink.rows && f->sink.rows(f->sink.user, f, y0, y1) < 0)
        f->sink.rows = NULL;
    pthread_mutex_lock(&fl->lock);
    band_free(f, k);
    fl->held -= band_bytes(f, k);
    fl->oldest++;
    pthread_cond_broadcast(&fl->moved);
    return 0;
}

void film_band_done(Film *f, int k)
{
    struct FilmFlow *fl = f->flow;
    pthread_mutex_lock(&fl->lock);
    fl->pending[k]--;
    if (!fl->sending) {
        fl->sending = 1;
        for (;;) {
            skip_empty(fl, f);
            if (fl->oldest >= f->nbands || fl->pending[fl->oldest] > 0)
                break;
            if (send_oldest(f) < 0) {
                fl->failed = fl->stopped = 1;
                pthread_cond_broadcast(&fl->moved);
                break;
            }
        }
        fl->sending = 0;
    }
    pthread_mutex_unlock(&fl->lock);
}

void film_stream_stop(Film *f)
{
    struct FilmFlow *fl = f->flow;
    pthread_mutex_lock(&fl->lock);
    fl->stopped = 1;
    pthread_cond_broadcast(&fl->moved);
    pthread_mutex_unlock(&fl->lock);
}

int film_stream_end(Film *f)
{
    struct FilmFlow *fl = f->flow;
    pthread_mutex_lock(&fl->lock);
    while (!fl->failed && fl->oldest < f->nbands) {
        if (fl->pending[fl->oldest] == 0 && !f->bands[fl->oldest].rgba) {
            fl->oldest++;
            continue;
        }
        if (send_oldest(f) < 0)
            fl->failed = 1;
    }
    int rc = fl->failed ? -1 : 0;
    pthread_mutex_unlock(&fl->lock);
    return rc;
}
