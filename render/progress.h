/* progress.h: rendrib's progress report (--progress, Option "statistics"
 * "progress"), a FilmWatch that counts the buckets of a frame as they land.
 * On a terminal it redraws one bar in place: percent of buckets, elapsed
 * time and an estimate of what is left (the elapsed time scaled by the
 * buckets still to come). Elsewhere (a log, a pipe) it prints a plain line
 * each time another tenth of the buckets is done. */
#ifndef RENDER_PROGRESS_H
#define RENDER_PROGRESS_H

#include <pthread.h>
#include <stdio.h>
#include "film.h"

typedef struct {
    FILE *out;
    int tty;                  /* draw the bar in place */
    const char *label;        /* the file rendered */
    pthread_mutex_t lock;
    double start, last_draw;
    int done, tenth, drawn;
} Progress;

/* Starts a frame's report on out (a terminal when tty). */
void progress_begin(Progress *p, FILE *out, int tty, const char *label);
/* The FilmWatch function: user is the Progress. */
void progress_bucket(void *user, const Film *f, int x0, int y0, int x1, int y1, int done,
                     int total, double seconds);
/* Ends the frame's report (closes the bar's line). */
void progress_end(Progress *p);

#endif
