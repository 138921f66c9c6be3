/* test_diag.c: the diagnostic format (location, source line, caret and
 * span, tabs), levels and counts, and the error limit. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "../../slc/slc.h"

typedef struct {
    Slc c;
    FILE *out;
    char *buf;
    size_t size;
} Env;

static void env_init(Env *e)
{
    slc_init(&e->c);
    e->buf = NULL;
    e->size = 0;
    e->out = open_memstream(&e->buf, &e->size);
    e->c.diag.out = e->out;
}

static const char *env_text(Env *e)
{
    fflush(e->out);
    return e->buf;
}

static void env_free(Env *e)
{
    fclose(e->out);
    free(e->buf);
    slc_free(&e->c);
}

static SrcLoc loc_at(const SrcFile *f, int line, int col, int offset)
{
    SrcLoc l = {f, line, col, offset};
    return l;
}

static void verr(Diag *d, const char *level, const SrcLoc *loc, int span, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void verr(Diag *d, const char *level, const SrcLoc *loc, int span, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, level, loc, span, fmt, ap);
    va_end(ap);
}

TEST(diag_error_format)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "a.sl", "surface s()\n{ Ci = foo; }\n");
    SrcLoc l = loc_at(f, 2, 8, 19);
    diag_error(&e.c.diag, &l, "undefined variable '%s'", "foo");
    CHECK_STR(env_text(&e), "a.sl:2:8: error: undefined variable 'foo'\n"
                            "{ Ci = foo; }\n"
                            "       ^\n");
    CHECK(e.c.diag.nerrors == 1 && e.c.diag.nwarnings == 0);
    env_free(&e);
}

TEST(diag_span_tildes)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "a.sl", "x = foo + 1;");
    SrcLoc l = loc_at(f, 1, 5, 4);
    verr(&e.c.diag, "error", &l, 3, "bad %d", 7);
    CHECK_STR(env_text(&e), "a.sl:1:5: error: bad 7\nx = foo + 1;\n    ^~~\n");
    env_free(&e);
}

TEST(diag_span_clipped_at_line_end)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "a.sl", "ab\ncd");
    SrcLoc l = loc_at(f, 1, 2, 1);
    verr(&e.c.diag, "error", &l, 10, "m");
    CHECK_STR(env_text(&e), "a.sl:1:2: error: m\nab\n ^\n");
    env_free(&e);
}

TEST(diag_tabs_align)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "t.sl", "\tx =\t@;\n");
    SrcLoc l = loc_at(f, 1, 6, 5);
    diag_error(&e.c.diag, &l, "invalid character '@'");
    CHECK_STR(env_text(&e), "t.sl:1:6: error: invalid character '@'\n"
                            "\tx =\t@;\n"
                            "\t   \t^\n");
    env_free(&e);
}

TEST(diag_crlf_and_last_line)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "w.sl", "a;\r\nbb");
    SrcLoc l1 = loc_at(f, 1, 2, 1), l2 = loc_at(f, 2, 2, 5);
    diag_warning(&e.c.diag, &l1, "w");
    diag_note(&e.c.diag, &l2, "n");
    CHECK_STR(env_text(&e), "w.sl:1:2: warning: w\na;\n ^\n"
                            "w.sl:2:2: note: n\nbb\n ^\n");
    CHECK(e.c.diag.nerrors == 0 && e.c.diag.nwarnings == 1);
    env_free(&e);
}

TEST(diag_control_bytes_blanked)
{
    Env e;
    env_init(&e);
    static const char text[] = {'a', 0, 1, 'b'};
    SrcFile *f = slc_add_source_n(&e.c, "b.sl", text, sizeof text);
    SrcLoc l = loc_at(f, 1, 4, 3);
    diag_error(&e.c.diag, &l, "x");
    CHECK_STR(env_text(&e), "b.sl:1:4: error: x\na  b\n   ^\n");
    env_free(&e);
}

TEST(diag_utf8_and_bad_bytes)
{
    Env e;
    env_init(&e);
    SrcFile *f = slc_add_source(&e.c, "u.sl", "s = \"\xc3\xa9t\xff\xc3\" + x;");
    SrcLoc l = loc_at(f, 1, 14, 13);
    verr(&e.c.diag, "error", &l, 3, "m");
    CHECK_STR(env_text(&e), "u.sl:1:14: error: m\n"
                            "s = \"\xc3\xa9t??\" + x;\n"
                            "            ^~~\n");
    env_free(&e);
}

TEST(diag_long_line_window)
{
    Env e;
    env_init(&e);
    char line[400];
    for (int i = 0; i < 399; i++)
        line[i] = (char)('a' + i % 26);
    line[399] = 0;
    SrcFile *f = slc_add_source(&e.c, "l.sl", line);
    SrcLoc l = loc_at(f, 1, 201, 200);
    diag_error(&e.c.diag, &l, "m");
    char want[600];
    snprintf(want, sizeof want, "l.sl:1:201: error: m\n...%.160s...\n%64s\n", line + 140, "^");
    CHECK_STR(env_text(&e), want);
    env_free(&e);
}

TEST(diag_no_location)
{
    Env e;
    env_init(&e);
    diag_error(&e.c.diag, NULL, "cannot open '%s'", "x.sl");
    diag_plain(&e.c.diag, "no input files");
    diag_warning(&e.c.diag, NULL, "w");
    CHECK_STR(env_text(&e), "slc: error: cannot open 'x.sl'\n"
                            "slc: error: no input files\n"
                            "slc: warning: w\n");
    CHECK(e.c.diag.nerrors == 2 && e.c.diag.nwarnings == 1);
    env_free(&e);
}

TEST(diag_error_limit)
{
    Env e;
    env_init(&e);
    CHECK(e.c.diag.max_errors == 20);
    e.c.diag.max_errors = 2;
    for (int i = 0; i < 5; i++) {
        diag_error(&e.c.diag, NULL, "e%d", i);
        diag_note(&e.c.diag, NULL, "n%d", i);
    }
    CHECK_STR(env_text(&e), "slc: error: e0\nslc: note: n0\nslc: error: e1\nslc: note: n1\n");
    CHECK(e.c.diag.nerrors == 5);
    CHECK(e.c.diag.suppressed == 3);
    env_free(&e);
}

TEST(diag_init_defaults)
{
    Diag d;
    diag_init(&d, NULL);
    CHECK(d.out == stderr);
    CHECK(d.nerrors == 0 && d.nwarnings == 0 && d.suppressed == 0);
    CHECK(d.max_errors == 20);
}

static const char *suggest(const char *word, const char *const *cands)
{
    DiagSuggest s;
    diag_suggest_init(&s, word);
    for (; *cands; cands++)
        diag_suggest_offer(&s, *cands);
    return s.best;
}

TEST(diag_suggest_nearest)
{
    static const char *const names[] = {"Os", "Oi", "N", "Ng", "normalize", "float", NULL};
    CHECK(strcmp(suggest("0i", names), "Oi") == 0);
    CHECK(strcmp(suggest("Nn", names), "N") == 0);
    CHECK(strcmp(suggest("nromalize", names), "normalize") == 0);   /* a swap is one edit */
    CHECK(strcmp(suggest("flaot", names), "float") == 0);
    CHECK(strcmp(suggest("Ox", names), "Os") == 0);                  /* ties: the first offered */
}

TEST(diag_suggest_refuses_far_words)
{
    static const char *const names[] = {"u", "v", "Ci", "normalize", NULL};
    CHECK(suggest("x", names) == NULL);          /* a complete rewrite */
    CHECK(suggest("Ci", names) == NULL);         /* the word itself is no suggestion */
    CHECK(suggest("xyzzy", names) == NULL);
    CHECK(suggest("nrmlz", names) == NULL);      /* 4 edits away */
}

int main(void)
{
    RUN(diag_error_format);
    RUN(diag_span_tildes);
    RUN(diag_span_clipped_at_line_end);
    RUN(diag_tabs_align);
    RUN(diag_crlf_and_last_line);
    RUN(diag_control_bytes_blanked);
    RUN(diag_utf8_and_bad_bytes);
    RUN(diag_long_line_window);
    RUN(diag_no_location);
    RUN(diag_error_limit);
    RUN(diag_init_defaults);
    RUN(diag_suggest_nearest);
    RUN(diag_suggest_refuses_far_words);
    CHECK_EXIT();
}
