/* webfb.h: the framebuffer display as a local web page. When a scene has
 * a Display of type "framebuffer" (what PRMan opens `it` for), rendrib
 * serves the frame on http://127.0.0.1:PORT/ (localhost only) with
 * libmicrohttpd: the page (render/webfb_page.c) draws each bucket as it
 * lands, pushed by server-sent events on /events, then the finished frame;
 * it can show the time each bucket took as a heat map and the value of the
 * pixel under the mouse.
 *
 * Events, each "event: NAME" and one "data:" line of JSON:
 *   frame   {"name", "width", "height"}       a new frame begins
 *   bucket  {"x0", "y0", "x1", "y1", "done", "total", "seconds", "px"}
 *   final   {"px"}                            the frame as it is written
 * px is base64 of little-endian float32 RGBA, rows top to bottom, over the
 * rectangle (the whole frame for final). A page that connects late is sent
 * the frame's events from its start. /done is a 1x1 image answered once a
 * page has received the final image of the frame in progress: the page
 * shows it, so its load event (and a headless browser's screenshot) waits
 * for the finished frame. */
#ifndef RENDER_WEBFB_H
#define RENDER_WEBFB_H

#include <stddef.h>
#include "film.h"

typedef struct WebFb WebFb;

/* Serves on 127.0.0.1:port (0: a free port the system picks): NULL with a
 * reason in err when it cannot. */
WebFb *webfb_start(int port, char *err, size_t errlen);
int webfb_port(const WebFb *w);
/* A new frame: pages clear to its size. */
void webfb_frame(WebFb *w, const char *name, int width, int height);
/* The FilmWatch function (user is the WebFb); the buckets are numbered in
 * the order they are sent, whatever the thread. */
void webfb_bucket(void *user, const Film *f, int x0, int y0, int x1, int y1, int done, int total,
                  double seconds);
/* The FilmSink function (user is the WebFb): the frame's final rows, kept
 * for its final event. */
int webfb_rows(void *user, const Film *f, int y0, int y1);
/* The finished frame: the rows received (rows never sent are zero). */
void webfb_final(WebFb *w);
/* Waits up to seconds for a page to connect: 1 when one has. */
int webfb_wait_page(WebFb *w, double seconds);
/* Waits up to seconds for a page to have received the last frame's final
 * image (returns at once when one has): 1 when one has, 0 otherwise. */
int webfb_wait_viewer(WebFb *w, double seconds);
/* Ends every page's stream and stops serving. */
void webfb_stop(WebFb *w);

/* The page (webfb_page.c). */
extern const char webfb_page[];

#endif
