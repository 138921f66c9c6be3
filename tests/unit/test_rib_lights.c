/* test_rib_lights.c: the lights that shine on each primitive. LightSource
 * turns its light on in the current attributes, Illuminate turns one on or
 * off, AttributeEnd brings back the list of the block's start; the lists
 * are shared, so many lights cost memory in proportion to their number. */
#include <stdio.h>
#include <stdlib.h>
#include "check.h"
#include "rib_env.h"

/* The light handles on primitive i, in order, as "1 2 3". */
static const char *lights_of(const Env *e, int i, char *buf, size_t len)
{
    const Attributes *at = e->s.prims.data[i].attr;
    size_t n = 0;
    buf[0] = 0;
    for (int k = 0; k < at->nlights && n < len; k++)
        n += (size_t)snprintf(buf + n, len - n, k ? " %s" : "%s",
                              e->s.lights.data[at->lights[k]].handle);
    return buf;
}

TEST(lists_follow_attribute_blocks)
{
    Env e;
    env_parse(&e, "WorldBegin\n"
                  "LightSource \"ambientlight\" 1\n"
                  "AttributeBegin\n"
                  "  LightSource \"ambientlight\" 2\n"
                  "  Sphere 1 -1 1 360\n"                 /* 1 2 */
                  "AttributeEnd\n"
                  "Sphere 1 -1 1 360\n"                   /* 1 */
                  "LightSource \"ambientlight\" 3\n"
                  "Sphere 1 -1 1 360\n"                   /* 1 3 */
                  "AttributeBegin\n"
                  "  Illuminate 1 0\n"
                  "  LightSource \"ambientlight\" 4\n"
                  "  Sphere 1 -1 1 360\n"                 /* 3 4 */
                  "  Illuminate 2 1\n"
                  "  Illuminate 2 1\n"
                  "  Sphere 1 -1 1 360\n"                 /* 3 4 2 */
                  "AttributeEnd\n"
                  "LightSource \"ambientlight\" 5\n"
                  "Sphere 1 -1 1 360\n"                   /* 1 3 5 */
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 6);
    if (e.s.prims.len == 6) {
        char b[64];
        CHECK_STR(lights_of(&e, 0, b, sizeof b), "1 2");
        CHECK_STR(lights_of(&e, 1, b, sizeof b), "1");
        CHECK_STR(lights_of(&e, 2, b, sizeof b), "1 3");
        CHECK_STR(lights_of(&e, 3, b, sizeof b), "3 4");
        CHECK_STR(lights_of(&e, 4, b, sizeof b), "3 4 2");
        CHECK_STR(lights_of(&e, 5, b, sizeof b), "1 3 5");
    }
    env_free(&e);
}

/* The scene's memory after n lights in one block and a sphere. */
static size_t bytes_for_lights(int n, int *on)
{
    size_t len = 0;
    char *rib = NULL;
    FILE *f = open_memstream(&rib, &len);
    fprintf(f, "WorldBegin\n");
    for (int i = 0; i < n; i++)
        fprintf(f, "LightSource \"ambientlight\" %d\n", i);
    fprintf(f, "Sphere 1 -1 1 360\nWorldEnd\n");
    fclose(f);
    Env e;
    env_parse(&e, rib);
    size_t bytes = sl_arena_bytes(&e.s.arena);
    *on = e.s.prims.len == 1 ? e.s.prims.data[0].attr->nlights : -1;
    env_free(&e);
    free(rib);
    return bytes;
}

/* 16,000 lights: a list copied per light would hold 16000^2 / 2 ints (512
 * MB); shared lists stay within a few KB a light. */
TEST(many_lights_cost_linear_memory)
{
    int on = 0;
    size_t bytes = bytes_for_lights(16000, &on);
    CHECK(on == 16000);
    if (bytes >= (size_t)16000 * 4096)
        printf("  16000 lights: %zu bytes in the scene arena\n", bytes);
    CHECK(bytes < (size_t)16000 * 4096);
}

int main(void)
{
    RUN(lists_follow_attribute_blocks);
    RUN(many_lights_cost_linear_memory);
    CHECK_EXIT();
}
