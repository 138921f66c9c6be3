/* test_base.c: the allocation choke point, arenas and growable arrays. */
#include <stdint.h>
#include "check.h"
#include "../../base/base.h"

TEST(arena_alignment_is_by_address)
{
    SlArena a = {0};
    for (int i = 0; i < 200; i++) {
        sl_arena_alloc_aligned(&a, (size_t)(i * 7 + 1), 1);
        void *p = sl_arena_alloc_aligned(&a, 100, 64);
        CHECK(((uintptr_t)p & 63) == 0);
        void *q = sl_arena_alloc(&a, 3);
        CHECK(((uintptr_t)q & 15) == 0);
    }
    /* a request larger than a chunk still comes back aligned */
    void *big = sl_arena_alloc_aligned(&a, 1 << 20, 64);
    CHECK(((uintptr_t)big & 63) == 0);
    sl_arena_free(&a);
}

TEST(arena_memory_is_zeroed_and_reset_reuses)
{
    SlArena a = {0};
    unsigned char *p = sl_arena_alloc(&a, 256);
    int zero = 1;
    for (int i = 0; i < 256; i++)
        zero &= p[i] == 0;
    CHECK(zero);
    memset(p, 0xab, 256);
    sl_arena_reset(&a);
    unsigned char *q = sl_arena_alloc(&a, 256);
    CHECK(q[0] == 0 && q[255] == 0);
    sl_arena_free(&a);
}

TEST(arena_raw_memory_is_aligned_and_follows_the_last_allocation)
{
    SlArena a = {0};
    unsigned char *p = sl_arena_alloc(&a, 3);
    unsigned char *q = sl_arena_alloc_raw(&a, 100, 64);
    CHECK(((uintptr_t)q & 63) == 0);
    CHECK(q >= p + 3 && q < p + 3 + 64);
    memset(q, 0xcd, 100);
    unsigned char *r = sl_arena_alloc(&a, 16);
    CHECK(r >= q + 100 && r[0] == 0 && r[15] == 0);
    unsigned char *big = sl_arena_alloc_raw(&a, 1 << 20, 16);
    big[(1 << 20) - 1] = 1;
    CHECK(((uintptr_t)big & 15) == 0);
    sl_arena_free(&a);
}

TEST(allocations_are_counted)
{
    long before = sl_alloc_count();
    void *p = sl_malloc(10);
    CHECK(sl_alloc_count() == before + 1);
    sl_free(p);
    CHECK(sl_alloc_count() == before);
}

TEST(huge_allocations_are_aligned_usable_zeroable_and_counted)
{
    long before = sl_alloc_count();
    size_t big = (5u << 20) + 123;  /* not a whole number of 2 MiB pages */
    unsigned char *p = sl_malloc_huge(big);
    CHECK(((uintptr_t)p & ((2u << 20) - 1)) == 0);
    memset(p, 0xa5, big);
    CHECK(p[0] == 0xa5 && p[big - 1] == 0xa5);
    memset(p, 0, big);
    int zero = 1;
    for (size_t i = 0; i < big; i += 4093)
        zero &= p[i] == 0;
    CHECK(zero && p[big - 1] == 0);
    unsigned char *q = sl_malloc_huge(1000);
    CHECK(((uintptr_t)q & 63) == 0);
    memset(q, 0, 1000);
    unsigned char *e = sl_malloc_huge(0);
    CHECK(e != NULL);
    CHECK(sl_alloc_count() == before + 3);
    sl_free(p);
    sl_free(q);
    sl_free(e);
    CHECK(sl_alloc_count() == before);
}

TEST(growable_array)
{
    SL_BUF(int) xs = {0};
    for (int i = 0; i < 1000; i++)
        SL_PUSH(xs, i * 2);
    CHECK(xs.len == 1000 && xs.data[999] == 1998);
    SL_BUF_FREE(xs);
    CHECK(xs.len == 0 && xs.data == NULL);
}

int main(void)
{
    RUN(arena_alignment_is_by_address);
    RUN(arena_memory_is_zeroed_and_reset_reuses);
    RUN(arena_raw_memory_is_aligned_and_follows_the_last_allocation);
    RUN(allocations_are_counted);
    RUN(huge_allocations_are_aligned_usable_zeroable_and_counted);
    RUN(growable_array);
    CHECK_EXIT();
}
