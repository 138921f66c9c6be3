/* test_lex.c: tokens, their values and locations, line splices, comments,
 * the lexer's diagnostics, and that no input (garbage, NULs, empty) makes
 * it crash or hang. */
#include <stdlib.h>
#include <unistd.h>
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

static Token *lex(Env *e, const char *text)
{
    return lex_file(&e->c, slc_add_source(&e->c, "t.sl", text));
}

static int count(const Token *t)
{
    int n = 0;
    for (; t && t->kind != TK_EOF; t = t->next)
        n++;
    return n;
}

static Token *nth(Token *t, int i)
{
    while (i-- > 0 && t && t->kind != TK_EOF)
        t = t->next;
    return t;
}

TEST(lex_empty_file)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "");
    CHECK(t && t->kind == TK_EOF && t->next == NULL);
    CHECK(t->loc.line == 1 && t->loc.col == 1);
    t = lex(&e, "  \n\t// c\n/* x */\n");
    CHECK(t && t->kind == TK_EOF);
    CHECK(e.c.diag.nerrors == 0);
    env_free(&e);
}

TEST(lex_idents_and_locations)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "surface occ_1 (\n\t_x2 Ci)");
    CHECK(count(t) == 6);
    CHECK(t->kind == TK_IDENT && tok_is(t, "surface") && t->len == 7);
    CHECK(t->loc.line == 1 && t->loc.col == 1 && t->loc.offset == 0 && t->at_bol && !t->has_space);
    Token *u = nth(t, 1);
    CHECK(tok_is(u, "occ_1") && u->loc.col == 9 && !u->at_bol && u->has_space);
    u = nth(t, 2);
    CHECK(u->kind == TK_PUNCT && tok_is(u, "(") && u->loc.col == 15);
    u = nth(t, 3);
    CHECK(tok_is(u, "_x2") && u->loc.line == 2 && u->loc.col == 2 && u->at_bol && u->has_space);
    CHECK(u->loc.offset == 17);
    u = nth(t, 5);
    CHECK(tok_is(u, ")") && !u->has_space && u->loc.col == 8);
    CHECK(!tok_is(t, "surfac") && !tok_is(t, "surfaces"));
    CHECK(tok_span(t) == 7 && tok_span(nth(t, 6)) == 1 && tok_span(NULL) == 1);
    CHECK(nth(t, 6)->kind == TK_EOF);
    env_free(&e);
}

TEST(lex_punctuators_longest_match)
{
    static const char *const want[] = {
        "(", ")", "{", "}", "[", "]", ";", ",", ".", "?", ":", "+", "-", "*", "/",
        "^", "!", "<", ">", "=", "==", "!=", "<=", ">=", "&&", "||", "+=", "-=",
        "*=", "/=", "++", "--", "##", "%", "<<", ">>", "&", "|", "~", "#",
    };
    Env e;
    env_init(&e);
    Token *t = lex(&e, "( ) { } [ ] ; , . ? : + - * / ^ ! < > = == != <= >= && || += -= *= /= "
                       "++ -- ## % << >> & | ~ #");
    int n = (int)(sizeof want / sizeof *want);
    CHECK(count(t) == n);
    for (int i = 0; i < n; i++) {
        Token *u = nth(t, i);
        CHECK(u->kind == TK_PUNCT && tok_is(u, want[i]));
    }
    t = lex(&e, "a+++b==!c<=-d");
    static const char *const want2[] = {"a", "++", "+", "b", "==", "!", "c", "<=", "-", "d"};
    CHECK(count(t) == 10);
    for (int i = 0; i < 10; i++)
        CHECK(tok_is(nth(t, i), want2[i]));
    CHECK(e.c.diag.nerrors == 0);
    env_free(&e);
}

TEST(lex_numbers)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "1 1.5 .5 1e20 1.5e-3 2. 1E+2 007 0.25e1");
    static const double want[] = {1, 1.5, .5, 1e20, 1.5e-3, 2., 1e2, 7, 2.5};
    CHECK(count(t) == 9);
    for (int i = 0; i < 9; i++) {
        Token *u = nth(t, i);
        CHECK(u->kind == TK_NUMBER);
        CHECK(u->num == want[i]);
    }
    CHECK(nth(t, 4)->len == 6 && !memcmp(nth(t, 4)->text, "1.5e-3", 6));
    CHECK(e.c.diag.nerrors == 0);
    t = lex(&e, "x.y a[1]");
    CHECK(count(t) == 7 && nth(t, 5)->kind == TK_NUMBER && nth(t, 5)->num == 1);
    t = lex(&e, "1-2");
    CHECK(count(t) == 3);
    env_free(&e);
}

TEST(lex_bad_numbers)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "a = 1e;\nb = 1.2.3 + 4x;");
    CHECK(count(t) == 10);
    CHECK(nth(t, 2)->kind == TK_NUMBER && nth(t, 2)->len == 2);
    CHECK(nth(t, 6)->kind == TK_NUMBER && nth(t, 6)->len == 5);
    CHECK(e.c.diag.nerrors == 3);
    CHECK_STR(env_text(&e), "t.sl:1:5: error: invalid number '1e'\n"
                            "a = 1e;\n"
                            "    ^~\n"
                            "t.sl:2:5: error: invalid number '1.2.3'\n"
                            "b = 1.2.3 + 4x;\n"
                            "    ^~~~~\n"
                            "t.sl:2:13: error: invalid number '4x'\n"
                            "b = 1.2.3 + 4x;\n"
                            "            ^~\n");
    env_free(&e);
}

TEST(lex_strings_and_escapes)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "\"a\\nb\\tc\\\\d\\\"e\\'f\\rg\\ah\\bi\\fj\\vk\" \"\\101\\0610\\7\" \"\"");
    CHECK(count(t) == 3);
    CHECK(t->kind == TK_STRING);
    CHECK_STR(t->str, "a\nb\tc\\d\"e'f\rg\ah\bi\fj\vk");
    CHECK(t->text[0] == '"' && t->text[t->len - 1] == '"');
    CHECK_STR(nth(t, 1)->str, "A10\a");
    CHECK(nth(t, 2)->kind == TK_STRING && nth(t, 2)->str && nth(t, 2)->str[0] == 0);
    CHECK(e.c.diag.nerrors == 0 && e.c.diag.nwarnings == 0);
    t = lex(&e, "\"\\q\"");
    CHECK(e.c.diag.nwarnings == 1 && e.c.diag.nerrors == 0);
    CHECK_STR(t->str, "q");
    env_free(&e);
}

TEST(lex_unterminated_string)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "x = \"abc");
    CHECK(count(t) == 3 && nth(t, 2)->kind == TK_STRING);
    CHECK_STR(nth(t, 2)->str, "abc");
    CHECK_STR(env_text(&e), "t.sl:1:5: error: unterminated string\nx = \"abc\n    ^\n");
    env_free(&e);
}

TEST(lex_newline_in_string)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "s = \"ab\ny = 2;");
    CHECK(e.c.diag.nerrors == 1);
    CHECK_STR(env_text(&e), "t.sl:1:5: error: newline inside string\ns = \"ab\n    ^~~\n");
    CHECK(count(t) == 7);
    Token *y = nth(t, 3);
    CHECK(tok_is(y, "y") && y->at_bol && y->loc.line == 2 && y->loc.col == 1);
    env_free(&e);
}

TEST(lex_comments)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "a/*x\ny*/b // c */ d\n c/**/d e//\n");
    CHECK(count(t) == 5);
    Token *b = nth(t, 1);
    CHECK(tok_is(b, "b") && b->has_space && !b->at_bol && b->loc.line == 2 && b->loc.col == 4);
    CHECK(tok_is(nth(t, 2), "c") && nth(t, 2)->at_bol);
    CHECK(tok_is(nth(t, 3), "d") && nth(t, 3)->has_space && !nth(t, 3)->at_bol);
    CHECK(e.c.diag.nerrors == 0);
    env_free(&e);
}

TEST(lex_unterminated_comment)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "a\n  /* never\nclosed");
    CHECK(count(t) == 1);
    CHECK_STR(env_text(&e), "t.sl:2:3: error: unterminated comment\n  /* never\n  ^~\n");
    env_free(&e);
}

TEST(lex_line_splices)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "ab\\\ncd x\\\n = 1\\\r\n.5; y");
    CHECK(count(t) == 6);
    CHECK(tok_is(t, "abcd") && t->loc.line == 1 && t->loc.col == 1);
    Token *x = nth(t, 1);
    CHECK(tok_is(x, "x") && x->loc.line == 2 && x->loc.col == 4);
    Token *eq = nth(t, 2);
    CHECK(tok_is(eq, "=") && eq->loc.line == 3 && eq->loc.col == 2 && eq->loc.offset == 11);
    CHECK(nth(t, 3)->kind == TK_NUMBER && nth(t, 3)->num == 1.5);
    Token *y = nth(t, 5);
    CHECK(tok_is(y, "y") && y->loc.line == 4 && y->loc.col == 5 && !y->at_bol);
    t = lex(&e, "// comment \\\nstill comment\nz");
    CHECK(count(t) == 1 && tok_is(t, "z") && t->loc.line == 3);
    t = lex(&e, "\"a\\\nb\"");
    CHECK(count(t) == 1 && t->kind == TK_STRING);
    CHECK_STR(t->str, "ab");
    CHECK(e.c.diag.nerrors == 0);
    env_free(&e);
}

TEST(lex_hash_tokens)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "#define A(x) #x ## y\n  # include\nq #");
    CHECK(t->kind == TK_PP_HASH && t->at_bol);
    CHECK(nth(t, 6)->kind == TK_PUNCT && tok_is(nth(t, 6), "#"));
    CHECK(nth(t, 8)->kind == TK_PUNCT && tok_is(nth(t, 8), "##"));
    CHECK(nth(t, 10)->kind == TK_PP_HASH && nth(t, 10)->loc.col == 3);
    CHECK(nth(t, 13)->kind == TK_PUNCT && tok_is(nth(t, 13), "#"));
    t = lex(&e, "x /* y\n */ #a");
    CHECK(nth(t, 1)->kind == TK_PUNCT && tok_is(nth(t, 1), "#"));
    env_free(&e);
}

TEST(lex_invalid_characters)
{
    Env e;
    env_init(&e);
    /* the lexer keeps each run as a TK_INVALID token; pp reports it */
    Token *t = lex(&e, "a @ b$$ \\ c");
    CHECK(count(t) == 6);
    CHECK(nth(t, 1)->kind == TK_INVALID && nth(t, 3)->kind == TK_INVALID && nth(t, 3)->len == 2);
    CHECK(e.c.diag.nerrors == 0);
    t = pp_run(&e.c, t);
    CHECK(count(t) == 3);
    CHECK(e.c.diag.nerrors == 3);
    CHECK_STR(env_text(&e), "t.sl:1:3: error: invalid character '@'\na @ b$$ \\ c\n  ^\n"
                            "t.sl:1:6: error: invalid character '$'\na @ b$$ \\ c\n     ^~\n"
                            "t.sl:1:9: error: invalid character '\\'\na @ b$$ \\ c\n        ^\n");
    env_free(&e);
}

TEST(lex_invalid_bytes)
{
    Env e;
    env_init(&e);
    static const char text[] = {'a', ' ', (char)0xff, ' ', 'b', 0, 'c', '\n'};
    Token *t = pp_run(&e.c, lex_file(&e.c, slc_add_source_n(&e.c, "b.sl", text, sizeof text)));
    CHECK(count(t) == 3);
    CHECK(tok_is(nth(t, 2), "c"));
    CHECK(e.c.diag.nerrors == 2);
    const char *out = env_text(&e);
    CHECK(strstr(out, "b.sl:1:3: error: invalid byte 0xff\n") == out);
    CHECK(strstr(out, "b.sl:1:6: error: invalid byte 0x00\n") != NULL);
    pp_run(&e.c, lex(&e, "x = \xc3\xa9;"));
    CHECK(strstr(env_text(&e), "t.sl:1:5: error: invalid character '\xc3\xa9'\nx = \xc3\xa9;\n    ^\n"));
    env_free(&e);
}

TEST(lex_crlf)
{
    Env e;
    env_init(&e);
    Token *t = lex(&e, "a\r\n#b\r\n");
    CHECK(count(t) == 3);
    CHECK(nth(t, 1)->kind == TK_PP_HASH && nth(t, 1)->loc.line == 2);
    CHECK(e.c.diag.nerrors == 0);
    env_free(&e);
}

static int locs_sane(const Token *t, const SrcFile *f)
{
    for (; t; t = t->next) {
        if (t->loc.file != f || t->loc.line < 1 || t->loc.col < 1 || t->loc.offset < 0 ||
            (size_t)t->loc.offset > f->len || t->len < 0)
            return 0;
        if (t->kind == TK_EOF)
            return t->next == NULL;
    }
    return 0;
}

TEST(lex_garbage_terminates)
{
    Env e;
    env_init(&e);
    unsigned seed = 12345;
    for (int round = 0; round < 20; round++) {
        char buf[2000];
        for (size_t i = 0; i < sizeof buf; i++) {
            seed = seed * 1103515245u + 12345u;
            buf[i] = (char)(seed >> 16);
            if (round & 1)   /* a mix of source-like bytes */
                buf[i] = "ab1.e+\"\\\n/*#@ \t\r\0"[(seed >> 16) % 18];
        }
        SrcFile *f = slc_add_source_n(&e.c, "g.sl", buf, sizeof buf);
        Token *t = lex_file(&e.c, f);
        CHECK(locs_sane(t, f));
    }
    char ff[4096];
    memset(ff, 0xff, sizeof ff);
    SrcFile *f = slc_add_source_n(&e.c, "ff.sl", ff, sizeof ff);
    Token *t = lex_file(&e.c, f);
    CHECK(t->kind == TK_INVALID && t->next->kind == TK_EOF && locs_sane(t, f));
    char nul[64] = {0};
    f = slc_add_source_n(&e.c, "nul.sl", nul, sizeof nul);
    t = lex_file(&e.c, f);
    CHECK(t->kind == TK_INVALID && t->next->kind == TK_EOF && locs_sane(t, f));
    pp_run(&e.c, t);
    CHECK(e.c.diag.nerrors > 0);
    CHECK(lex_file(&e.c, NULL) == NULL);
    env_free(&e);
}

TEST(lex_load_file)
{
    Env e;
    env_init(&e);
    char dir[] = "/tmp/slc_lex_XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char path[300];
    snprintf(path, sizeof path, "%s/f.sl", dir);
    FILE *fp = fopen(path, "wb");
    fputs("float x;\n", fp);
    fclose(fp);
    SrcFile *f = slc_load_file(&e.c, path);
    CHECK(f && f->len == 9 && !strcmp(f->text, "float x;\n") && !strcmp(f->name, path));
    CHECK(f && e.c.files.len == 1 && e.c.files.data[f->id] == f);
    CHECK(count(lex_file(&e.c, f)) == 3);
    CHECK(slc_load_file(&e.c, dir) == NULL);
    snprintf(path, sizeof path, "%s/missing.sl", dir);
    CHECK(slc_load_file(&e.c, path) == NULL);
    CHECK(e.c.diag.nerrors == 0 && e.size == 0);
    snprintf(path, sizeof path, "%s/f.sl", dir);
    unlink(path);
    rmdir(dir);
    env_free(&e);
}

int main(void)
{
    RUN(lex_empty_file);
    RUN(lex_idents_and_locations);
    RUN(lex_punctuators_longest_match);
    RUN(lex_numbers);
    RUN(lex_bad_numbers);
    RUN(lex_strings_and_escapes);
    RUN(lex_unterminated_string);
    RUN(lex_newline_in_string);
    RUN(lex_comments);
    RUN(lex_unterminated_comment);
    RUN(lex_line_splices);
    RUN(lex_hash_tokens);
    RUN(lex_invalid_characters);
    RUN(lex_invalid_bytes);
    RUN(lex_crlf);
    RUN(lex_garbage_terminates);
    RUN(lex_load_file);
    CHECK_EXIT();
}
