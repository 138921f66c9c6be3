/* base.h: memory for every part: the one allocation choke point, arenas
 * freed whole, and a typed growable array. It sits below the other parts:
 * slc, the VM, the renderer and the tools include it; it includes none of
 * them.
 *
 * All heap memory goes through sl_malloc/sl_realloc/sl_free so tests can
 * count live allocations (sl_alloc_count). Out of memory is reported and
 * aborts, except through sl_try_malloc and sl_try_calloc, which return NULL:
 * the few allocations whose size the user chooses (a film, an image copy)
 * use them and report what did not fit. sl_malloc_huge is for the few
 * large arrays a hot loop walks at random (a BVH's nodes and leaves). */
#ifndef BASE_BASE_H
#define BASE_BASE_H

#include <stddef.h>
#include <stdint.h>

void *sl_malloc(size_t n);
void *sl_calloc(size_t count, size_t size);
void *sl_realloc(void *p, size_t n);
void sl_free(void *p);
void *sl_try_malloc(size_t n);                /* NULL when out of memory */
void *sl_try_calloc(size_t count, size_t size);  /* NULL when out of memory */
/* n bytes, not zeroed, freed by sl_free: from 2 MiB on, 2 MiB aligned and
 * whole 2 MiB pages, advised as transparent huge pages (madvise
 * MADV_HUGEPAGE, where the system has it; silently 4 KiB pages where it
 * refuses), so a walk over tens of megabytes misses the TLB once per
 * 2 MiB instead of once per 4 KiB; below 2 MiB, 64-byte aligned. */
void *sl_malloc_huge(size_t n);
char *sl_strdup(const char *s);
char *sl_strndup(const char *s, size_t n);
/* Test hooks: count of live allocations since start; sl_try_malloc and
 * sl_try_calloc of more than `max` bytes fail from now on (0: no limit). */
long sl_alloc_count(void);
void sl_alloc_set_try_limit(size_t max);

/* Arena: bump allocation in chunks; freed or reset as a whole. */
typedef struct SlArenaChunk SlArenaChunk;
typedef struct {
    SlArenaChunk *head;
    size_t used, cap;
} SlArena;

void *sl_arena_alloc(SlArena *a, size_t n);          /* 16-byte aligned, zeroed */
void *sl_arena_alloc_aligned(SlArena *a, size_t n, size_t align); /* zeroed */
/* Not zeroed: for memory every byte of which is written before it is read. */
void *sl_arena_alloc_raw(SlArena *a, size_t n, size_t align);
char *sl_arena_strdup(SlArena *a, const char *s, size_t n);
void sl_arena_reset(SlArena *a);                    /* keep the first chunk */
void sl_arena_free(SlArena *a);
/* Bytes the arena holds from the heap (every chunk, used or not). */
size_t sl_arena_bytes(const SlArena *a);

/* Growable array: SL_BUF(int) xs = {0}; SL_PUSH(xs, 3); xs.len; xs.data[i] */
#define SL_BUF(T) struct { T *data; int len, cap; }
#define SL_PUSH(b, v)                                                        \
    do {                                                                     \
        if ((b).len == (b).cap) {                                            \
            (b).cap = (b).cap ? (b).cap * 2 : 8;                             \
            (b).data = sl_realloc((b).data, (size_t)(b).cap * sizeof *(b).data); \
        }                                                                    \
        (b).data[(b).len++] = (v);                                           \
    } while (0)
#define SL_BUF_FREE(b) (sl_free((b).data), (b).data = NULL, (b).len = (b).cap = 0)

#endif
