/* frames.c: frame ranges, the tile grid and image names (see frames.h).
 *
 * A tile grid's edges fall on bucket edges of the frame when the area spans
 * at least as many buckets as the grid has columns (rows), so no bucket is
 * rendered by two tiles; otherwise the pixels are shared out evenly. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "frames.h"
#include "../base/base.h"

/* A whole number at *s, advancing it: 0, or -1 when there is none. */
static int take_int(const char **s, int *v)
{
    char *end = NULL;
    long n = strtol(*s, &end, 10);
    if (end == *s || n < INT_MIN / 2 || n > INT_MAX / 2)
        return -1;
    *v = (int)n;
    *s = end;
    return 0;
}

int frames_parse_range(const char *s, int *first, int *last, char *err, size_t errlen)
{
    const char *p = s;
    if (take_int(&p, first) == 0) {
        *last = *first;
        if (*p == '-') {
            p++;
            if (take_int(&p, last) < 0)
                p = "?";
        }
        if (*p == 0 && *first <= *last)
            return 0;
    }
    snprintf(err, errlen, "'--frames %s': give a frame number or a range FIRST-LAST of whole "
             "numbers with FIRST <= LAST", s);
    return -1;
}

int frames_parse_tile(const char *s, int *index, int *count, char *err, size_t errlen)
{
    const char *p = s;
    if (take_int(&p, index) == 0 && *p == '/') {
        p++;
        if (take_int(&p, count) == 0 && *p == 0 && *index >= 1 && *index <= *count &&
            *count <= 65536)
            return 0;
    }
    snprintf(err, errlen, "'--tile %s': give I/N, tile I of N (1 <= I <= N <= 65536)", s);
    return -1;
}

/* Part k of parts of the pixels lo..hi (inclusive) into a[0]..a[1]. */
static void split_axis(int lo, int hi, int bucket, int parts, int k, int a[2])
{
    int b0 = lo / bucket, nb = hi / bucket - b0 + 1;
    int edge[2];
    for (int e = 0; e < 2; e++) {
        int j = k + e;
        if (j == 0)
            edge[e] = lo;
        else if (j == parts)
            edge[e] = hi + 1;
        else if (nb >= parts)
            edge[e] = (b0 + (int)((long long)j * nb / parts)) * bucket;
        else
            edge[e] = lo + (int)((long long)j * (hi - lo + 1) / parts);
    }
    a[0] = edge[0];
    a[1] = edge[1] - 1;
}

int frames_tile_rect(const int area[4], int bucket, int index, int count, int rect[4])
{
    int w = area[2] - area[0] + 1, h = area[3] - area[1] + 1;
    if (bucket < 1)
        bucket = 1;
    if (w < 1 || h < 1 || count < 1 || index < 1 || index > count)
        return -1;
    int cols = 0;
    double best = 0.0;
    for (int c = 1; c <= count; c++) {
        int r = count / c;
        if (r * c != count || c > w || r > h)
            continue;
        double skew = fabs(log(((double)w / c) / ((double)h / r)));
        if (!cols || skew < best)
            cols = c, best = skew;
    }
    if (!cols)
        return -1;
    int rows = count / cols, col = (index - 1) % cols, row = (index - 1) / cols;
    int x[2], y[2];
    split_axis(area[0], area[2], bucket, cols, col, x);
    split_axis(area[1], area[3], bucket, rows, row, y);
    rect[0] = x[0];
    rect[1] = y[0];
    rect[2] = x[1];
    rect[3] = y[1];
    return 0;
}

/* Append len bytes of s to out at *o (room n): 0, or -1 when full. */
static int put(char *out, size_t n, size_t *o, const char *s, size_t len)
{
    if (*o + len >= n)
        return -1;
    memcpy(out + *o, s, len);
    *o += len;
    out[*o] = 0;
    return 0;
}

int frames_image_name(const char *pattern, int frame, int index, int count, char *out,
                      size_t n)
{
    size_t o = 0;
    if (n == 0)
        return -1;
    out[0] = 0;
    for (const char *p = pattern; *p;) {
        if (p[0] == '%' && p[1] == '%') {
            if (put(out, n, &o, "%", 1) < 0)
                return -1;
            p += 2;
            continue;
        }
        if (p[0] == '%') {
            const char *q = p + 1;
            int zero = *q == '0';
            q += zero;
            int width = 0;
            while (*q >= '0' && *q <= '9' && width < 100)
                width = width * 10 + (*q++ - '0');
            if (*q == 'd') {
                char num[128];
                int len = snprintf(num, sizeof num, zero ? "%0*d" : "%*d", width, frame);
                if (len < 0 || (size_t)len >= sizeof num || put(out, n, &o, num, (size_t)len) < 0)
                    return -1;
                p = q + 1;
                continue;
            }
        }
        if (put(out, n, &o, p, 1) < 0)
            return -1;
        p++;
    }
    if (count <= 0)
        return 0;
    char *whole = sl_malloc(o + 1);
    memcpy(whole, out, o + 1);
    int rc = frames_tile_name(whole, index, count, out, n);
    sl_free(whole);
    return rc;
}

int frames_tile_name(const char *name, int index, int count, char *out, size_t n)
{
    size_t len = strlen(name);
    const char *slash = strrchr(name, '/');
    const char *dot = strrchr(name, '.');
    if (dot && ((slash && dot < slash) || dot == name || dot[-1] == '/'))
        dot = NULL;
    size_t at = dot ? (size_t)(dot - name) : len;
    int r = snprintf(out, n, "%.*s.tile%dof%d%s", (int)at, name, index, count, name + at);
    return r < 0 || (size_t)r >= n ? -1 : 0;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

/* Append the range a..b to out (", " before all but the first). */
static void add_range(char *out, size_t size, size_t *o, long long a, long long b)
{
    char part[64];
    int len = a == b ? snprintf(part, sizeof part, "%s%lld", *o ? ", " : "", a)
                     : snprintf(part, sizeof part, "%s%lld-%lld", *o ? ", " : "", a, b);
    if (len > 0 && *o + (size_t)len < size) {
        memcpy(out + *o, part, (size_t)len + 1);
        *o += (size_t)len;
    }
}

static int *sorted_copy(const int *list, int n)
{
    int *s = sl_malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    if (n > 0) {
        memcpy(s, list, sizeof(int) * (size_t)n);
        qsort(s, (size_t)n, sizeof(int), cmp_int);
    }
    return s;
}

void frames_describe(const int *list, int n, char *out, size_t size)
{
    size_t o = 0;
    if (size == 0)
        return;
    out[0] = 0;
    int *s = sorted_copy(list, n);
    for (int i = 0; i < n;) {
        int j = i;
        while (j + 1 < n && (s[j + 1] == s[j] || s[j + 1] == s[j] + 1))
            j++;
        add_range(out, size, &o, s[i], s[j]);
        i = j + 1;
    }
    sl_free(s);
}

long long frames_missing(const int *list, int n, int first, int last, char *out, size_t size)
{
    size_t o = 0;
    long long count = 0, next = first;
    if (size)
        out[0] = 0;
    int *s = sorted_copy(list, n);
    for (int i = 0; i <= n && next <= last; i++) {
        long long upto = i < n ? (long long)s[i] - 1 : last;
        if (upto > last)
            upto = last;
        if (upto >= next) {
            add_range(out, size, &o, next, upto);
            count += upto - next + 1;
        }
        if (i < n && s[i] + 1LL > next)
            next = s[i] + 1LL;
    }
    sl_free(s);
    return count;
}
