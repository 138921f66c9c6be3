/* webfb.c: the framebuffer display served as a web page (webfb.h), over
 * libmicrohttpd with a thread per connection.
 *
 * The frame's events are kept, in order, as the text of their server-sent
 * event; each page's stream (a Stream) is a cursor into that list, so a
 * page that connects late replays the frame from its start, and a new
 * frame (a new generation) sends every page back to the start of the new
 * list. A stream's reader blocks on the condition variable until there is
 * more to send, sending a comment line every few seconds to keep the
 * connection alive; stopping wakes every reader to end its stream. /done
 * blocks the same way until a page has the frame's final image.
 *
 * libmicrohttpd is loaded when the first framebuffer display starts, not
 * with the program: it and the TLS libraries it needs took about 5 ms of
 * every run's start to map and relocate, whether or not a frame was
 * served (a 400 x 300 frame renders in about 130 ms). */
#include <arpa/inet.h>
#include <dlfcn.h>
#include <errno.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../base/base.h"
#include "webfb.h"

/* The library's file name: its ABI has kept this soname since 0.9.x. */
#define MHD_SONAME "libmicrohttpd.so.12"

#define MHD_FUNCS(X)                                                                  \
    X(MHD_start_daemon) X(MHD_stop_daemon) X(MHD_get_daemon_info)                     \
    X(MHD_create_response_from_buffer) X(MHD_create_response_from_callback)           \
    X(MHD_add_response_header) X(MHD_queue_response) X(MHD_destroy_response)

static struct {
#define MHD_FIELD(f) __typeof__(f) *f;
    MHD_FUNCS(MHD_FIELD)
#undef MHD_FIELD
} mhd;
static pthread_once_t mhd_once = PTHREAD_ONCE_INIT;
static char mhd_error[256];   /* why it could not be loaded; "" once loaded */

static void mhd_load(void)
{
    void *h = dlopen(MHD_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *why = dlerror();
        snprintf(mhd_error, sizeof mhd_error, "cannot load %s: %s", MHD_SONAME,
                 why ? why : "not found");
        return;
    }
#define MHD_SYM(f)                                                                    \
    {                                                                                 \
        void *sym = dlsym(h, #f);                                                     \
        if (!sym) {                                                                   \
            snprintf(mhd_error, sizeof mhd_error, "%s has no %s", MHD_SONAME, #f);    \
            return;                                                                   \
        }                                                                             \
        memcpy(&mhd.f, &sym, sizeof sym);                                             \
    }
    MHD_FUNCS(MHD_SYM)
#undef MHD_SYM
}

typedef SL_BUF(char) Text;

/* base64 text built a piece at a time: up to two bytes wait for their group */
typedef struct {
    unsigned char group[3];
    int k;
} B64;

typedef struct {
    char *text;
    size_t len;
    int final;
} Event;

struct WebFb {
    struct MHD_Daemon *daemon;
    int port;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    SL_BUF(Event) events;
    int gen;          /* frames begun */
    int width, height;
    int pages;        /* streams opened */
    int done;         /* buckets of this frame sent */
    int final_seen;   /* pages that have received this frame's final image */
    int stopping;
    Text final;       /* the final event being built as the rows arrive */
    B64 final_b64;
    int final_rows;   /* rows of the frame in it */
};

typedef struct {
    WebFb *w;
    int gen, idx;
    size_t off;
} Stream;


static void text_printf(Text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void text_printf(Text *t, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    for (int i = 0; i < n && i < (int)sizeof buf - 1; i++)
        SL_PUSH(*t, buf[i]);
}

static const char b64_digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void b64_put(Text *t, B64 *b, const unsigned char *bytes, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        b->group[b->k++] = bytes ? bytes[i] : 0;
        if (b->k < 3)
            continue;
        SL_PUSH(*t, b64_digits[b->group[0] >> 2]);
        SL_PUSH(*t, b64_digits[(b->group[0] & 3) << 4 | b->group[1] >> 4]);
        SL_PUSH(*t, b64_digits[(b->group[1] & 15) << 2 | b->group[2] >> 6]);
        SL_PUSH(*t, b64_digits[b->group[2] & 63]);
        b->k = 0;
    }
}

static void b64_end(Text *t, B64 *b)
{
    if (b->k) {
        if (b->k == 1)
            b->group[1] = 0;
        SL_PUSH(*t, b64_digits[b->group[0] >> 2]);
        SL_PUSH(*t, b64_digits[(b->group[0] & 3) << 4 | b->group[1] >> 4]);
        SL_PUSH(*t, b->k == 2 ? b64_digits[(b->group[1] & 15) << 2] : '=');
        SL_PUSH(*t, '=');
    }
    b->k = 0;
}

/* The rectangle's float32 RGBA (little-endian, as x86 and ARM store it). */
static void b64_pixels(Text *t, B64 *b, const Film *f, int x0, int y0, int x1, int y1)
{
    for (int y = y0; y < y1; y++)
        b64_put(t, b, (const unsigned char *)film_rgba(f, x0, y), (size_t)(x1 - x0) * 4 * sizeof(float));
}

static void text_pixels(Text *t, const Film *f, int x0, int y0, int x1, int y1)
{
    B64 b = {{0}, 0};
    b64_pixels(t, &b, f, x0, y0, x1, y1);
    b64_end(t, &b);
}

/* Appends an event (taking the text) and wakes the streams; the lock is held. */
static void push_locked(WebFb *w, Text *t, int final)
{
    Event e = {t->data, (size_t)t->len, final};
    SL_PUSH(w->events, e);
    pthread_cond_broadcast(&w->changed);
}

static void push_event(WebFb *w, Text *t, int final)
{
    pthread_mutex_lock(&w->lock);
    push_locked(w, t, final);
    pthread_mutex_unlock(&w->lock);
}

static void clear_events(WebFb *w)
{
    for (int i = 0; i < w->events.len; i++)
        sl_free(w->events.data[i].text);
    w->events.len = 0;
}

static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    Stream *s = cls;
    WebFb *w = s->w;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        if (w->stopping) {
            pthread_mutex_unlock(&w->lock);
            return MHD_CONTENT_READER_END_OF_STREAM;
        }
        if (s->gen != w->gen) {
            s->gen = w->gen;
            s->idx = 0;
            s->off = 0;
        }
        if (s->idx < w->events.len)
            break;
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_sec += 5;
        if (pthread_cond_timedwait(&w->changed, &w->lock, &until) == ETIMEDOUT) {
            pthread_mutex_unlock(&w->lock);
            static const char keepalive[] = ": waiting\n\n";
            size_t n = sizeof keepalive - 1 < max ? sizeof keepalive - 1 : max;
            memcpy(buf, keepalive, n);
            return (ssize_t)n;
        }
    }
    const Event *e = &w->events.data[s->idx];
    size_t n = e->len - s->off < max ? e->len - s->off : max;
    memcpy(buf, e->text + s->off, n);
    s->off += n;
    if (s->off == e->len) {
        if (e->final) {
            w->final_seen++;
            pthread_cond_broadcast(&w->changed);
        }
        s->idx++;
        s->off = 0;
    }
    pthread_mutex_unlock(&w->lock);
    return (ssize_t)n;
}

static void stream_free(void *cls) { sl_free(cls); }

static const char done_image[] = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1\" height=\"1\"/>";

/* /done: the image, once a page has received the final image of the frame
 * in progress (or the server stops). */
static ssize_t done_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    WebFb *w = cls;
    pthread_mutex_lock(&w->lock);
    while (!w->final_seen && !w->stopping)
        pthread_cond_wait(&w->changed, &w->lock);
    pthread_mutex_unlock(&w->lock);
    size_t len = sizeof done_image - 1;
    if (pos >= len)
        return MHD_CONTENT_READER_END_OF_STREAM;
    size_t n = len - (size_t)pos < max ? len - (size_t)pos : max;
    memcpy(buf, done_image + pos, n);
    return (ssize_t)n;
}

static enum MHD_Result answer(void *cls, struct MHD_Connection *c, const char *url,
                              const char *method, const char *version, const char *upload,
                              size_t *upload_size, void **state)
{
    WebFb *w = cls;
    struct MHD_Response *r;
    unsigned status = MHD_HTTP_OK;
    if (strcmp(method, "GET") != 0) {
        static const char msg[] = "only GET\n";
        r = mhd.MHD_create_response_from_buffer(sizeof msg - 1, (void *)msg,
                                                MHD_RESPMEM_PERSISTENT);
        status = MHD_HTTP_METHOD_NOT_ALLOWED;
    } else if (strcmp(url, "/") == 0) {
        r = mhd.MHD_create_response_from_buffer(strlen(webfb_page), (void *)webfb_page,
                                            MHD_RESPMEM_PERSISTENT);
        mhd.MHD_add_response_header(r, "Content-Type", "text/html; charset=utf-8");
    } else if (strcmp(url, "/events") == 0) {
        Stream *s = sl_calloc(1, sizeof *s);
        s->w = w;
        s->gen = -1;
        pthread_mutex_lock(&w->lock);
        w->pages++;
        pthread_cond_broadcast(&w->changed);
        pthread_mutex_unlock(&w->lock);
        r = mhd.MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024, stream_read, s,
                                              stream_free);
        mhd.MHD_add_response_header(r, "Content-Type", "text/event-stream");
        mhd.MHD_add_response_header(r, "Cache-Control", "no-cache");
    } else if (strcmp(url, "/done") == 0) {
        r = mhd.MHD_create_response_from_callback(sizeof done_image - 1, 1024, done_read, w,
                                                  NULL);
        mhd.MHD_add_response_header(r, "Content-Type", "image/svg+xml");
        mhd.MHD_add_response_header(r, "Cache-Control", "no-cache");
    } else {
        static const char msg[] = "not found\n";
        r = mhd.MHD_create_response_from_buffer(sizeof msg - 1, (void *)msg,
                                                MHD_RESPMEM_PERSISTENT);
        status = MHD_HTTP_NOT_FOUND;
    }
    if (!r)
        return MHD_NO;
    enum MHD_Result ok = mhd.MHD_queue_response(c, status, r);
    mhd.MHD_destroy_response(r);
    return ok;
}

WebFb *webfb_start(int port, char *err, size_t errlen)
{
    if (port < 0 || port > 65535) {
        snprintf(err, errlen, "port %d is not one from 0 to 65535", port);
        return NULL;
    }
    pthread_once(&mhd_once, mhd_load);
    if (mhd_error[0]) {
        snprintf(err, errlen, "%s", mhd_error);
        return NULL;
    }
    WebFb *w = sl_calloc(1, sizeof *w);
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    w->gen = 0;
    struct sockaddr_in addr;
    memset(&addr, 0, sizeof addr);
    addr.sin_family = AF_INET;
    addr.sin_port = htons((uint16_t)port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    w->daemon = mhd.MHD_start_daemon(MHD_USE_THREAD_PER_CONNECTION |
                                         MHD_USE_INTERNAL_POLLING_THREAD,
                                     (uint16_t)port, NULL, NULL, answer, w, MHD_OPTION_SOCK_ADDR,
                                     &addr, MHD_OPTION_END);
    if (!w->daemon) {
        snprintf(err, errlen, "cannot serve on 127.0.0.1:%d: %s", port,
                 errno ? strerror(errno) : "libmicrohttpd refused");
        pthread_mutex_destroy(&w->lock);
        pthread_cond_destroy(&w->changed);
        sl_free(w);
        return NULL;
    }
    const union MHD_DaemonInfo *info =
        mhd.MHD_get_daemon_info(w->daemon, MHD_DAEMON_INFO_BIND_PORT);
    w->port = info ? info->port : port;
    return w;
}

int webfb_port(const WebFb *w) { return w->port; }

/* name as a JSON string: quotes, backslashes and control characters escaped */
static void text_json_string(Text *t, const char *s)
{
    SL_PUSH(*t, '"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            text_printf(t, "\\%c", c);
        else if (c < 0x20)
            text_printf(t, "\\u%04x", c);
        else
            SL_PUSH(*t, (char)c);
    }
    SL_PUSH(*t, '"');
}

void webfb_frame(WebFb *w, const char *name, int width, int height)
{
    Text t = {0};
    text_printf(&t, "event: frame\ndata: {\"name\": ");
    text_json_string(&t, name);
    text_printf(&t, ", \"width\": %d, \"height\": %d}\n\n", width, height);
    pthread_mutex_lock(&w->lock);
    clear_events(w);
    w->gen++;
    w->width = width;
    w->height = height;
    w->final_seen = 0;
    w->done = 0;
    SL_BUF_FREE(w->final);
    w->final_rows = 0;
    w->final_b64.k = 0;
    pthread_mutex_unlock(&w->lock);
    push_event(w, &t, 0);
}

void webfb_bucket(void *user, const Film *f, int x0, int y0, int x1, int y1, int done, int total,
                  double seconds)
{
    WebFb *w = user;
    Text px = {0}, t = {0};
    text_pixels(&px, f, x0, y0, x1, y1);
    pthread_mutex_lock(&w->lock);
    text_printf(&t, "event: bucket\ndata: {\"x0\": %d, \"y0\": %d, \"x1\": %d, \"y1\": %d, "
                "\"done\": %d, \"total\": %d, \"seconds\": %.6f, \"px\": \"", x0, y0, x1, y1,
                ++w->done, total, seconds);
    for (int i = 0; i < px.len; i++)
        SL_PUSH(t, px.data[i]);
    text_printf(&t, "\"}\n\n");
    push_locked(w, &t, 0);
    pthread_mutex_unlock(&w->lock);
    SL_BUF_FREE(px);
}

/* Rows that were never sent (outside the crop window) are zero. */
static void final_zero_rows(WebFb *w, int y1)
{
    for (; w->final_rows < y1; w->final_rows++)
        b64_put(&w->final, &w->final_b64, NULL, (size_t)w->width * 4 * sizeof(float));
}

int webfb_rows(void *user, const Film *f, int y0, int y1)
{
    WebFb *w = user;
    if (w->final_rows == 0 && w->final.len == 0)
        text_printf(&w->final, "event: final\ndata: {\"px\": \"");
    final_zero_rows(w, y0);
    b64_pixels(&w->final, &w->final_b64, f, 0, y0, f->width, y1);
    w->final_rows = y1;
    return 0;
}

void webfb_final(WebFb *w)
{
    if (w->final_rows == 0 && w->final.len == 0)
        text_printf(&w->final, "event: final\ndata: {\"px\": \"");
    final_zero_rows(w, w->height);
    b64_end(&w->final, &w->final_b64);
    text_printf(&w->final, "\"}\n\n");
    Text t = w->final;
    memset(&w->final, 0, sizeof w->final);
    w->final_rows = 0;
    push_event(w, &t, 1);
}

/* Waits up to seconds for *count to be positive. */
static int wait_for(WebFb *w, const int *count, double seconds)
{
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    long long ns = (long long)until.tv_nsec + (long long)((seconds - (long long)seconds) * 1e9);
    until.tv_sec += (time_t)seconds + (time_t)(ns / 1000000000);
    until.tv_nsec = (long)(ns % 1000000000);
    pthread_mutex_lock(&w->lock);
    while (*count <= 0 && pthread_cond_timedwait(&w->changed, &w->lock, &until) != ETIMEDOUT)
        ;
    int seen = *count > 0;
    pthread_mutex_unlock(&w->lock);
    return seen;
}

int webfb_wait_page(WebFb *w, double seconds) { return wait_for(w, &w->pages, seconds); }

int webfb_wait_viewer(WebFb *w, double seconds) { return wait_for(w, &w->final_seen, seconds); }

void webfb_stop(WebFb *w)
{
    if (!w)
        return;
    pthread_mutex_lock(&w->lock);
    w->stopping = 1;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    mhd.MHD_stop_daemon(w->daemon);
    clear_events(w);
    SL_BUF_FREE(w->events);
    SL_BUF_FREE(w->final);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->changed);
    sl_free(w);
}
