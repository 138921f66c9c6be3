/* base.c: the allocation choke point and the arena. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__unix__)
#include <sys/mman.h>
#endif
#include "base.h"

static _Atomic long live_allocs;  /* for tests: allocations not yet freed */
static _Atomic size_t try_limit;  /* for tests: sl_try_* above it fail; 0 none */

static void *check(void *p, size_t n)
{
    if (!p && n) {
        fprintf(stderr, "fatal: out of memory allocating %zu bytes\n", n);
        abort();
    }
    return p;
}

void *sl_malloc(size_t n) { live_allocs++; return check(malloc(n ? n : 1), n); }
void *sl_calloc(size_t c, size_t s) { live_allocs++; return check(calloc(c ? c : 1, s ? s : 1), c * s); }
void *sl_realloc(void *p, size_t n)
{
    if (!p)
        live_allocs++;
    return check(realloc(p, n ? n : 1), n);
}
void sl_alloc_set_try_limit(size_t max) { try_limit = max; }

void *sl_try_malloc(size_t n)
{
    size_t lim = try_limit;
    void *p = lim && n > lim ? NULL : malloc(n ? n : 1);
    if (p)
        live_allocs++;
    return p;
}
void *sl_try_calloc(size_t c, size_t s)
{
    size_t lim = try_limit;
    void *p = lim && (s && c > lim / s) ? NULL : calloc(c ? c : 1, s ? s : 1);
    if (p)
        live_allocs++;
    return p;
}
void sl_free(void *p)
{
    if (p) {
        live_allocs--;
        free(p);
    }
}
enum { HUGE_PAGE = 2 << 20 };

void *sl_malloc_huge(size_t n)
{
    size_t align = n >= HUGE_PAGE ? HUGE_PAGE : 64;
    /* whole pages: the kernel maps a huge page only where the allocation
     * covers all of it, so an array ending part way through its last
     * 2 MiB would keep that tail in 4 KiB pages */
    size_t bytes = n >= HUGE_PAGE ? (n + HUGE_PAGE - 1) & ~(size_t)(HUGE_PAGE - 1) : n ? n : 1;
    void *p = NULL;
    if (posix_memalign(&p, align, bytes) != 0)
        p = NULL;
    check(p, bytes);
    live_allocs++;
#if defined(MADV_HUGEPAGE)
    if (align == HUGE_PAGE)
        (void)madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

char *sl_strdup(const char *s) { return sl_strndup(s, strlen(s)); }
char *sl_strndup(const char *s, size_t n)
{
    char *d = sl_malloc(n + 1);
    memcpy(d, s, n);
    d[n] = 0;
    return d;
}
long sl_alloc_count(void) { return live_allocs; }

struct SlArenaChunk {
    SlArenaChunk *next;
    size_t cap;
    unsigned char mem[];
};

/* Offset of the first address at or past mem + used that is align-aligned
 * (the chunk itself is only as aligned as malloc makes it). */
static size_t aligned_offset(const SlArenaChunk *c, size_t used, size_t align)
{
    uintptr_t p = (uintptr_t)(c->mem + used);
    return used + (size_t)((align - (p & (align - 1))) & (align - 1));
}

void *sl_arena_alloc_raw(SlArena *a, size_t n, size_t align)
{
    size_t off = a->head ? aligned_offset(a->head, a->used, align) : 0;
    if (!a->head || off + n > a->cap) {
        size_t cap = a->head ? a->cap * 2 : 64 * 1024;
        if (cap < n + align)
            cap = n + align;
        SlArenaChunk *c = sl_malloc(sizeof *c + cap);
        c->next = a->head;
        c->cap = cap;
        a->head = c;
        a->cap = cap;
        off = aligned_offset(c, 0, align);
    }
    a->used = off + n;
    return a->head->mem + off;
}

void *sl_arena_alloc_aligned(SlArena *a, size_t n, size_t align)
{
    void *p = sl_arena_alloc_raw(a, n, align);
    memset(p, 0, n);
    return p;
}

void *sl_arena_alloc(SlArena *a, size_t n) { return sl_arena_alloc_aligned(a, n, 16); }

char *sl_arena_strdup(SlArena *a, const char *s, size_t n)
{
    char *d = sl_arena_alloc_aligned(a, n + 1, 1);
    memcpy(d, s, n);
    return d;
}

void sl_arena_reset(SlArena *a)
{
    /* keep the newest (largest) chunk, free the rest */
    if (!a->head)
        return;
    SlArenaChunk *c = a->head->next;
    while (c) {
        SlArenaChunk *next = c->next;
        sl_free(c);
        c = next;
    }
    a->head->next = NULL;
    a->cap = a->head->cap;
    a->used = 0;
}

void sl_arena_free(SlArena *a)
{
    SlArenaChunk *c = a->head;
    while (c) {
        SlArenaChunk *next = c->next;
        sl_free(c);
        c = next;
    }
    a->head = NULL;
    a->used = a->cap = 0;
}

size_t sl_arena_bytes(const SlArena *a)
{
    size_t n = 0;
    for (const SlArenaChunk *c = a->head; c; c = c->next)
        n += c->cap;
    return n;
}
