/* progress.c: the progress report of a frame (progress.h). Buckets are
 * counted here, under the lock, rather than by the number the renderer
 * passes, so the lines come in order and their number does not depend on
 * which thread finished first. The bar is redrawn at most ten times a
 * second, and always for the last bucket. */
#include <time.h>
#include "progress.h"

#define BAR_WIDTH 30

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* "4.2 s" under a minute, "m:ss" above */
static void fmt_time(char *s, size_t n, double t)
{
    if (t < 60)
        snprintf(s, n, "%.1f s", t);
    else
        snprintf(s, n, "%d:%02d", (int)(t / 60), (int)t % 60);
}

void progress_begin(Progress *p, FILE *out, int tty, const char *label)
{
    p->out = out;
    p->tty = tty;
    p->label = label;
    pthread_mutex_init(&p->lock, NULL);
    p->start = now_seconds();
    p->last_draw = -1;
    p->done = p->tenth = p->drawn = 0;
}

void progress_bucket(void *user, const Film *f, int x0, int y0, int x1, int y1, int done,
                     int total, double seconds)
{
    Progress *p = user;
    pthread_mutex_lock(&p->lock);
    int d = ++p->done;
    double t = now_seconds(), elapsed = t - p->start;
    double left = d < total ? elapsed * (double)(total - d) / (double)d : 0.0;
    int percent = total > 0 ? (int)(100.0 * d / total) : 100;
    char e[32], l[32];
    fmt_time(e, sizeof e, elapsed);
    fmt_time(l, sizeof l, left);
    if (p->tty) {
        if (d == total || p->last_draw < 0 || t - p->last_draw >= 0.1) {
            int fill = total > 0 ? BAR_WIDTH * d / total : BAR_WIDTH;
            char bar[BAR_WIDTH + 1];
            for (int i = 0; i < BAR_WIDTH; i++)
                bar[i] = i < fill ? '#' : '-';
            bar[BAR_WIDTH] = 0;
            fprintf(p->out, "\rrendrib: %s [%s] %3d%%  %d/%d buckets  %s elapsed  %s left \033[K%s",
                    p->label, bar, percent, d, total, e, l, d == total ? "\n" : "");
            fflush(p->out);
            p->last_draw = t;
            p->drawn = d < total;
        }
    } else {
        int tenth = total > 0 ? 10 * d / total : 10;
        if (tenth > p->tenth) {
            fprintf(p->out, "rendrib: %s: %d%% (%d of %d buckets), %s elapsed, about %s left\n",
                    p->label, percent, d, total, e, l);
            fflush(p->out);
            p->tenth = tenth;
        }
    }
    pthread_mutex_unlock(&p->lock);
}

void progress_end(Progress *p)
{
    if (p->tty && p->drawn)
        fputc('\n', p->out);
    pthread_mutex_destroy(&p->lock);
}
