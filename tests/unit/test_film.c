/* test_film.c: the streamed film: rows reach the sink in order and once,
 * whatever order the buckets land in; bands without a bucket of the crop
 * window are skipped; no more than `ahead` bands are held (a bucket too far
 * ahead waits, and stopping wakes it); a band that does not fit is an
 * error; the bands never rendered go out as zero at the end. */
#include <pthread.h>
#include <stdatomic.h>
#include <time.h>
#include "check.h"
#include "../../base/base.h"
#include "../../render/film.h"

typedef struct {
    int calls, y0[16], y1[16];
    float first[16];          /* the red of each call's first pixel */
    float depth[16];
} Seen;

static int record(void *user, const Film *f, int y0, int y1)
{
    Seen *s = user;
    if (s->calls < 16) {
        s->y0[s->calls] = y0;
        s->y1[s->calls] = y1;
        s->first[s->calls] = film_rgba(f, 0, y0)[0];
        s->depth[s->calls] = *film_z(f, 0, y0);
    }
    s->calls++;
    return 0;
}

/* A bucket of band k "renders": its first pixel's red is its row. */
static void paint(Film *f, int k)
{
    film_rgba(f, 0, k * f->band_rows)[0] = (float)(k * f->band_rows);
    *film_z(f, 0, k * f->band_rows) = 2.0f;
}

TEST(rows_in_order_whatever_the_buckets)
{
    Film f;
    memset(&f, 0, sizeof f);
    Seen s;
    memset(&s, 0, sizeof s);
    f.sink.rows = record;
    f.sink.user = &s;
    int expect[5] = {2, 2, 0, 2, 1};         /* band 2 lies outside the crop window */
    CHECK(film_stream_begin(&f, 8, 18, 4, 1, NULL, expect, 2, NULL, NULL) == 0);
    CHECK(f.nbands == 5 && f.rgba == NULL);
    CHECK(film_band_take(&f, 0) == 0 && film_band_take(&f, 1) == 0);
    paint(&f, 0);
    paint(&f, 1);
    film_band_done(&f, 1);
    film_band_done(&f, 1);
    CHECK(s.calls == 0);                      /* band 1 is done, band 0 is not */
    film_band_done(&f, 0);
    CHECK(s.calls == 0);
    film_band_done(&f, 0);
    CHECK(s.calls == 2);                      /* 0 then 1 */
    CHECK(f.bands[0].rgba == NULL && f.bands[1].rgba == NULL);
    CHECK(film_band_take(&f, 4) == 0 && film_band_take(&f, 3) == 0);
    paint(&f, 3);
    paint(&f, 4);
    film_band_done(&f, 4);
    film_band_done(&f, 3);
    film_band_done(&f, 3);
    CHECK(film_stream_end(&f) == 0);
    CHECK(s.calls == 4);
    int want[4][2] = {{0, 4}, {4, 8}, {12, 16}, {16, 18}};
    for (int i = 0; i < 4 && i < s.calls; i++) {
        CHECK(s.y0[i] == want[i][0] && s.y1[i] == want[i][1]);
        CHECK(s.first[i] == (float)want[i][0] && s.depth[i] == 2.0f);
    }
    /* two bands of 8 x 4 pixels, 5 floats and 3 of one output variable each */
    CHECK(f.peak_bytes == 2 * 8 * 4 * 8 * sizeof(float));
    film_free(&f);
}

TEST(unrendered_bands_sent_as_zero)
{
    Film f;
    memset(&f, 0, sizeof f);
    Seen s;
    memset(&s, 0, sizeof s);
    f.sink.rows = record;
    f.sink.user = &s;
    int expect[3] = {1, 1, 1};
    CHECK(film_stream_begin(&f, 4, 6, 2, 0, NULL, expect, 3, NULL, NULL) == 0);
    CHECK(film_band_take(&f, 1) == 0);
    paint(&f, 1);
    film_band_done(&f, 1);
    CHECK(s.calls == 0);
    CHECK(film_stream_end(&f) == 0);          /* a stopped render: 0 and 2 never ran */
    CHECK(s.calls == 3);
    CHECK(s.first[0] == 0.0f && s.depth[0] == 1e30f);
    CHECK(s.first[1] == 2.0f && s.first[2] == 0.0f && s.depth[2] == 1e30f);
    film_free(&f);
}

typedef struct {
    Film *f;
    int k, rc;
    atomic_int returned;
} Taker;

static void *take_band(void *arg)
{
    Taker *t = arg;
    t->rc = film_band_take(t->f, t->k);
    atomic_store(&t->returned, 1);
    return NULL;
}

static void pause_ms(int ms)
{
    struct timespec ts = {0, ms * 1000000L};
    nanosleep(&ts, NULL);
}

TEST(bucket_too_far_ahead_waits)
{
    Film f;
    memset(&f, 0, sizeof f);
    Seen s;
    memset(&s, 0, sizeof s);
    f.sink.rows = record;
    f.sink.user = &s;
    int expect[4] = {1, 1, 1, 1};
    CHECK(film_stream_begin(&f, 4, 8, 2, 0, NULL, expect, 2, NULL, NULL) == 0);
    CHECK(film_band_take(&f, 0) == 0 && film_band_take(&f, 1) == 0);
    Taker t = {&f, 2, 99, 0};
    pthread_t th;
    CHECK(pthread_create(&th, NULL, take_band, &t) == 0);
    pause_ms(50);
    CHECK(!atomic_load(&t.returned));         /* two bands are held: band 2 waits */
    film_band_done(&f, 0);                    /* band 0 goes: band 2 may start */
    pthread_join(th, NULL);
    CHECK(t.rc == 0 && s.calls == 1);
    Taker u = {&f, 3, 99, 0};
    CHECK(pthread_create(&th, NULL, take_band, &u) == 0);
    pause_ms(20);
    film_stream_stop(&f);                     /* a failed render wakes it with -1 */
    pthread_join(th, NULL);
    CHECK(u.rc == -1);
    film_band_done(&f, 1);
    film_band_done(&f, 2);
    CHECK(film_stream_end(&f) == 0 && s.calls == 4);
    film_free(&f);
}

TEST(band_that_does_not_fit)
{
    Film f;
    memset(&f, 0, sizeof f);
    Seen s;
    memset(&s, 0, sizeof s);
    f.sink.rows = record;
    f.sink.user = &s;
    int expect[2] = {1, 1};
    CHECK(film_stream_begin(&f, 64, 64, 32, 0, NULL, expect, 2, NULL, NULL) == 0);
    sl_alloc_set_try_limit(1000);             /* a band's 8 KB of rgba fails */
    CHECK(film_band_take(&f, 0) == -2);
    sl_alloc_set_try_limit(0);
    CHECK(film_stream_end(&f) == -1 && s.calls == 0);
    film_free(&f);
}

int main(void)
{
    RUN(rows_in_order_whatever_the_buckets);
    RUN(unrendered_bands_sent_as_zero);
    RUN(bucket_too_far_ahead_waits);
    RUN(band_that_does_not_fit);
    CHECK_EXIT();
}
