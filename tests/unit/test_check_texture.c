/* test_check_texture.c: the texture-call syntax of BF_CHANNEL rows
 * (texture, environment, shadow): the [channel] after the map name (a
 * string literal, a string variable or parameter, an element of a string
 * array) becomes the call's second argument, 0 when none is written; the
 * result type follows the context; "name", value pairs pass through, their
 * string values checked against the sets the builtin table lists. */
#include <stdlib.h>
#include "check.h"
#include "slc_front.h"

static int have_channel_rows(void)
{
    for (int row = 0; row < sl_builtin_count; row++)
        if ((sl_builtins[row].flags & BF_CHANNEL) && !strcmp(sl_builtins[row].name, "texture"))
            return 1;
    printf("  (no BF_CHANNEL texture rows in this build)\n");
    return 0;
}

/* The key of the row the first call of `name` resolved to. */
static const char *chosen(C *k, const char *name, char *buf, size_t len)
{
    Node *c = find(shader(k)->body, ND_CALL, name);
    if (!c || c->row < 0)
        return "(none)";
    sl_builtin_key(c->row, buf, len);
    return buf;
}

TEST(channel_becomes_the_second_argument)
{
    if (!have_channel_rows())
        return;
    C k;
    front(&k, "surface s() { float a = texture(\"name\"[2], s, t, \"blur\", 0.1); }");
    CHECK(k.ok);
    if (k.ok)
        CHECK(body_has(&k, "(call texture \"name\" 2 s t \"blur\" 0.1)"));
    done(&k);
    front(&k, "surface s() { float a = texture(\"name\", s, t); }");
    CHECK(k.ok);
    if (k.ok)
        CHECK(body_has(&k, "(call texture \"name\" 0 s t)"));
    done(&k);
}

TEST(channel_after_variables_and_elements)
{
    if (!have_channel_rows())
        return;
    C k;
    front(&k, "surface s(string map = \"m\"; string maps[2] = {\"a\", \"b\"}) {\n"
              " string local = map;\n"
              " float a = texture(map[1], s, t);\n"
              " float b = texture(local[3 - 1], s, t);\n"
              " float c = texture(maps[1], s, t);\n"
              " float d = texture(maps[0][2], s, t); }");
    CHECK(k.ok);
    if (!k.ok)
        printf("%s", k.errs);
    if (k.ok) {
        CHECK(body_has(&k, "(call texture map 1 s t)"));
        CHECK(body_has(&k, "(call texture local (- 3 1) s t)"));
        CHECK(body_has(&k, "(call texture (index maps 1) 0 s t)"));
        CHECK(body_has(&k, "(call texture (index maps 0) 2 s t)"));
    }
    done(&k);
}

TEST(result_type_from_context)
{
    if (!have_channel_rows())
        return;
    char buf[128];
    C k;
    front(&k, "surface s() { color c = texture(\"m\"[1], s, t); }");
    CHECK(k.ok && !strcmp(chosen(&k, "texture", buf, sizeof buf), "texture c(sf*)"));
    done(&k);
    front(&k, "surface s() { Ci = float texture(\"m\", s, t); }");
    CHECK(k.ok && !strcmp(chosen(&k, "texture", buf, sizeof buf), "texture f(sf*)"));
    done(&k);
    front(&k, "surface s() { Ci = color environment(\"m\"[0], I, \"blur\", 0.1); }");
    CHECK(k.ok && !strcmp(chosen(&k, "environment", buf, sizeof buf), "environment c(sf*)"));
    done(&k);
    front(&k, "surface s() { float f = shadow(\"sh\"[0], P); }");
    CHECK(k.ok && !strcmp(chosen(&k, "shadow", buf, sizeof buf), "shadow f(sf*)"));
    done(&k);
}

TEST(channel_errors)
{
    C k;
    front(&k, "surface s() {\n  string m = \"x\"[1]; }");
    CHECK(errs_have(&k, "t.sl:2:17: error: '[...]' after a string is a texture channel, which "
                        "only texture, environment and shadow take"));
    done(&k);
    front(&k, "surface s() {\n  float f = sqrt(\"x\"[1]); }");
    CHECK(errs_have(&k, "'[...]' after a string is a texture channel"));
    done(&k);
    if (!have_channel_rows())
        return;
    front(&k, "surface s() {\n  float f = texture(\"x\"[\"y\"], s, t); }");
    CHECK(errs_have(&k, "cannot convert 'string' to 'float' in a channel"));
    done(&k);
    front(&k, "surface s() {\n  float f = texture(u[1], s, t); }");
    CHECK(errs_have(&k, "t.sl:2:22: error: 'u' is not an array"));
    done(&k);
    /* a colour's [1] is its component, a float, and no map name */
    front(&k, "surface s() {\n  float f = texture(Cs[1], s, t); }");
    CHECK(errs_have(&k, "t.sl:2:13: error: no version of 'texture' takes (float, float, float)"));
    done(&k);
}

/* Every filter the texture kernels honour (vm/kernels_texture.c:
 * parse_opts) and every distribution occlusion, indirectdiffuse and gather
 * honour (vm/kernels_gi.c) is a value the builtin table lists: each
 * compiles; a value outside the set does not. */
TEST(option_values_the_kernels_honour)
{
    static const char *const filters[] = {"box", "gaussian", "disk", "radial-bspline", "closest",
                                          "point"};
    static const char *const steps[] = {"box", "triangle", "gaussian", "catmull-rom"};
    static const char *const dists[] = {"uniform", "cosine"};
    char src[512];
    C k;
    for (size_t i = 0; i < sizeof filters / sizeof *filters; i++) {
        snprintf(src, sizeof src, "surface s() { Ci = texture(\"m\", s, t, \"filter\", \"%s\")"
                 " + environment(\"m\", I, \"filter\", \"%s\") + shadow(\"m\", P, \"filter\","
                 " \"%s\"); }", filters[i], filters[i], filters[i]);
        front(&k, src);
        CHECK(k.ok);
        if (!k.ok)
            printf("%s", k.errs);
        done(&k);
    }
    for (size_t i = 0; i < sizeof steps / sizeof *steps; i++) {
        snprintf(src, sizeof src, "surface s() { Ci = filterstep(0.5, s, \"filter\", \"%s\") +"
                 " filterstep(0.5, s, t, \"filter\", \"%s\"); }", steps[i], steps[i]);
        front(&k, src);
        CHECK(k.ok);
        done(&k);
    }
    for (size_t i = 0; i < sizeof dists / sizeof *dists; i++) {
        snprintf(src, sizeof src, "surface s() { float h = 0; Ci = occlusion(P, N, 4,"
                 " \"distribution\", \"%s\") + indirectdiffuse(P, N, 4, \"distribution\", \"%s\");"
                 " gather(\"\", P, N, 0.5, 4, \"distribution\", \"%s\") h += 1; }",
                 dists[i], dists[i], dists[i]);
        front(&k, src);
        CHECK(k.ok);
        if (!k.ok)
            printf("%s", k.errs);
        done(&k);
    }
    front(&k, "surface s() { Ci = filterstep(0.5, s, \"filter\", \"closest\"); }");
    CHECK(!k.ok && errs_have(&k, "'filterstep' parameter \"filter\" cannot be \"closest\""));
    done(&k);
    front(&k, "surface s() { float h = 0; gather(\"\", P, N, 0.5, 4, \"distribution\","
              " \"cosin\") h += 1; }");
    CHECK(!k.ok && errs_have(&k, "did you mean \"cosine\"?"));
    done(&k);
}

/* "irradiance" and "glossy" are environment()'s alone: texture() and
 * shadow() refuse them. */
TEST(irradiance_is_an_environment_option)
{
    C k;
    front(&k, "surface s() { Ci = color environment(\"m\", N, \"irradiance\", 1) +"
              " color environment(\"m\", N, \"glossy\", s); }");
    CHECK(k.ok);
    if (!k.ok)
        printf("%s", k.errs);
    done(&k);
    front(&k, "surface s() { Ci = texture(\"m\", s, t, \"irradiance\", 1); }");
    CHECK(!k.ok && errs_have(&k, "irradiance"));
    done(&k);
    front(&k, "surface s() { Ci = shadow(\"m\", P, \"irradiance\", 1); }");
    CHECK(!k.ok && errs_have(&k, "irradiance"));
    done(&k);
    front(&k, "surface s() { Ci = texture(\"m\", s, t, \"glossy\", 0.3); }");
    CHECK(!k.ok && errs_have(&k, "glossy"));
    done(&k);
}

int main(void)
{
    RUN(channel_becomes_the_second_argument);
    RUN(channel_after_variables_and_elements);
    RUN(result_type_from_context);
    RUN(channel_errors);
    RUN(option_values_the_kernels_honour);
    RUN(irradiance_is_an_environment_option);
    CHECK_EXIT();
}
