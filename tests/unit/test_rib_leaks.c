/* test_rib_leaks.c: a RIB file that stops in the middle of a block frees
 * everything the reader held for it: the count of live allocations after
 * the scene is freed is the count before. */
#include "check.h"
#include "rib_env.h"

static long live_after(const char *text)
{
    long before = sl_alloc_count();
    Env e;
    env_parse(&e, text);
    env_free(&e);
    return sl_alloc_count() - before;
}

/* FrameBegin saves the options, output variables included, for its
 * FrameEnd to bring back; a file without the FrameEnd leaked the copy. */
TEST(frame_without_end)
{
    CHECK(live_after("Display \"+n.exr\" \"openexr\" \"N\"\nFrameBegin 1\n") == 0);
    CHECK(live_after("FrameBegin 1\nDisplay \"a.exr\" \"openexr\" \"rgba\"\nWorldBegin\n") == 0);
}

int main(void)
{
    RUN(frame_without_end);
    CHECK_EXIT();
}
