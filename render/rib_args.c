/* rib_args.c: the RIB reader's input side: diagnostics with file:line, the
 * lexer (numbers, strings, brackets, names, comments), a request's
 * arguments, and typed parameter lists with their inline declarations,
 * Declare and the standard names. rib.c calls it request by request.
 *
 * Grammar of the input (informally):
 *   file     := { request }
 *   request  := NAME { value }
 *   value    := NUMBER | STRING | '[' { NUMBER } ']' | '[' { STRING } ']'
 * Comments run from '#' to the end of the line; a request's values live in
 * a per-request arena reset after every request. Bytes 0200 to 0377 are
 * RISpec's binary encoding (Appendix C), read into the same tokens and
 * mixable with the text:
 *   0200 + 4d + w     a signed (w+1)-byte integer with d bytes of fraction
 *   0220 + w          a string of w bytes (w < 16)
 *   0240 + l          a string whose length is an (l+1)-byte integer
 *   0244, 0245        a 32- or 64-bit IEEE float
 *   0246 c            the request defined as code c
 *   0310 + l          an array of floats counted by an (l+1)-byte integer
 *   0314 c string     defines request code c
 *   0315 + w t string defines string token t ((w+1) bytes)
 *   0317 + w t        the string of token t
 * all big-endian. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include "rib.h"
#include "rib_private.h"

static const struct { const char *name; RibType type; int floats; } rib_types[] = {
    {"float", RT_FLOAT, 1},   {"integer", RT_INT, 1},  {"int", RT_INT, 1},
    {"color", RT_COLOR, 3},   {"point", RT_POINT, 3},  {"vector", RT_VECTOR, 3},
    {"normal", RT_NORMAL, 3}, {"hpoint", RT_HPOINT, 4}, {"matrix", RT_MATRIX, 16},
    {"mpoint", RT_MPOINT, 16}, /* PRMan's: a point with its own frame (Blobby's Pref) */
    {"string", RT_STRING, 1},
};

static const struct { const char *name; RibClass cls; } rib_classes[] = {
    {"constant", RC_CONSTANT}, {"uniform", RC_UNIFORM}, {"varying", RC_VARYING},
    {"vertex", RC_VERTEX}, {"facevarying", RC_FACEVARYING}, {"facevertex", RC_FACEVARYING},
};

/* Names every renderer knows without a declaration, with RISpec's class
 * on primitives for the geometric ones (P vertex; N, Cs, Os, s, t, st
 * varying; a ribbon's width varying, constantwidth constant); RC_NONE
 * reads as uniform. */
static const struct { const char *name; RibType type; int arraylen; RibClass cls; } rib_std_params[] = {
    {"P", RT_POINT, 1, RC_VERTEX},     {"N", RT_NORMAL, 1, RC_VARYING},
    {"Cs", RT_COLOR, 1, RC_VARYING},   {"Os", RT_COLOR, 1, RC_VARYING},
    {"st", RT_FLOAT, 2, RC_VARYING},   {"s", RT_FLOAT, 1, RC_VARYING},
    {"t", RT_FLOAT, 1, RC_VARYING},    {"Pw", RT_HPOINT, 1, RC_VERTEX},
    {"Pz", RT_FLOAT, 1, RC_VERTEX},    {"fov", RT_FLOAT, 1, RC_NONE},
    {"bias", RT_FLOAT, 1, RC_NONE},    {"camera", RT_INT, 1, RC_NONE},
    {"trace", RT_INT, 1, RC_NONE},     {"transmission", RT_INT, 1, RC_NONE},
    {"diffuse", RT_INT, 1, RC_NONE},   {"specular", RT_INT, 1, RC_NONE},
    {"photon", RT_INT, 1, RC_NONE},    {"shader", RT_STRING, 1, RC_NONE},
    {"texture", RT_STRING, 1, RC_NONE}, {"archive", RT_STRING, 1, RC_NONE},
    {"procedural", RT_STRING, 1, RC_NONE}, {"display", RT_STRING, 1, RC_NONE},
    {"bucketsize", RT_INT, 2, RC_NONE}, {"threads", RT_INT, 1, RC_NONE},
    {"exrpixeltype", RT_STRING, 1, RC_NONE}, {"compression", RT_STRING, 1, RC_NONE},
    {"name", RT_STRING, 1, RC_NONE},   {"bits", RT_INT, 1, RC_NONE},
    {"Ka", RT_FLOAT, 1, RC_NONE},      {"Kd", RT_FLOAT, 1, RC_NONE},
    {"Ks", RT_FLOAT, 1, RC_NONE},      {"roughness", RT_FLOAT, 1, RC_NONE},
    {"specularcolor", RT_COLOR, 1, RC_NONE}, {"intensity", RT_FLOAT, 1, RC_NONE},
    {"lightcolor", RT_COLOR, 1, RC_NONE}, {"from", RT_POINT, 1, RC_NONE},
    {"to", RT_POINT, 1, RC_NONE},      {"maxdist", RT_FLOAT, 1, RC_NONE},
    {"samples", RT_FLOAT, 1, RC_NONE}, {"texturename", RT_STRING, 1, RC_NONE},
    {"width", RT_FLOAT, 1, RC_VARYING}, {"constantwidth", RT_FLOAT, 1, RC_CONSTANT},
};

/* ---- diagnostics ----------------------------------------------------- */

static void rib_say(Rib *r, int line, int is_error, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void rib_vmsg(Rib *r, int line, int is_error, const char *fmt, va_list ap)
{
    if (r->report) {
        char msg[1024];
        vsnprintf(msg, sizeof msg, fmt, ap);
        r->report(r->user, r->file, line, is_error, msg);
        return;
    }
    fprintf(r->diag, "%s:%d: %s: ", r->file, line, is_error ? "error" : "warning");
    vfprintf(r->diag, fmt, ap);
    fputc('\n', r->diag);
}

static void rib_say(Rib *r, int line, int is_error, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rib_vmsg(r, line, is_error, fmt, ap);
    va_end(ap);
}

__attribute__((format(printf, 3, 4)))
void rib_error(Rib *r, int line, const char *fmt, ...)
{
    if (r->stop)
        return;
    va_list ap;
    va_start(ap, fmt);
    rib_vmsg(r, line, 1, fmt, ap);
    va_end(ap);
    if (++r->scene->nerrors >= r->max_errors) {
        rib_say(r, line, 1, "too many errors, giving up");
        r->stop = 1;
    }
}

__attribute__((format(printf, 3, 4)))
void rib_warning(Rib *r, int line, const char *fmt, ...)
{
    if (r->stop)
        return;
    r->scene->nwarnings++;
    if (r->nwarnings_shown >= RIB_MAX_WARNINGS) {
        if (r->nwarnings_shown++ == RIB_MAX_WARNINGS)
            rib_say(r, line, 0, "more than %d warnings: further warnings not shown",
                    RIB_MAX_WARNINGS);
        return;
    }
    r->nwarnings_shown++;
    va_list ap;
    va_start(ap, fmt);
    rib_vmsg(r, line, 0, fmt, ap);
    va_end(ap);
}

/* ---- lexer ----------------------------------------------------------- */

static int lex_is_name_start(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

static int lex_is_digit(int c) { return c >= '0' && c <= '9'; }

static int lex_is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/* "NaN" as C's printf writes it (nan, -nan, NaN), which exporters put
 * where a computation failed: the length of such a word, or 0. */
static size_t lex_nan_len(const char *p, size_t avail)
{
    size_t i = avail && (p[0] == '-' || p[0] == '+');
    if (avail < i + 3 || (p[i] | 040) != 'n' || (p[i + 1] | 040) != 'a' || (p[i + 2] | 040) != 'n')
        return 0;
    if (avail > i + 3 && (lex_is_name_start((unsigned char)p[i + 3]) || lex_is_digit(p[i + 3])))
        return 0;
    return i + 3;
}

/* Length of a number at p: [+-] (digits [. digits] | . digits) [e [+-] digits];
 * 0 when there is none. */
static size_t lex_number_len(const char *p, size_t avail)
{
    size_t i = 0, digits = 0;
    if (i < avail && (p[i] == '+' || p[i] == '-'))
        i++;
    while (i < avail && lex_is_digit(p[i]))
        i++, digits++;
    if (i < avail && p[i] == '.') {
        i++;
        while (i < avail && lex_is_digit(p[i]))
            i++, digits++;
    }
    if (!digits)
        return 0;
    if (i < avail && (p[i] == 'e' || p[i] == 'E')) {
        size_t j = i + 1;
        if (j < avail && (p[j] == '+' || p[j] == '-'))
            j++;
        if (j < avail && lex_is_digit(p[j])) {
            while (j < avail && lex_is_digit(p[j]))
                j++;
            i = j;
        }
    }
    return i;
}

/* A string body after the opening quote; escapes as in C (\n \t \r \b \f
 * \\ \" \ooo), a backslash-newline continues the line. */
static void lex_string(Rib *r, Token *t)
{
    SL_BUF(char) out = {0};
    int open_line = r->line, nul = 0;
    for (;;) {
        if (r->pos >= r->len) {
            rib_error(r, open_line, "unterminated string");
            t->kind = TK_EOF;
            SL_BUF_FREE(out);
            return;
        }
        char c = r->src[r->pos++];
        if (c == '"')
            break;
        if (c == '\n')
            r->line++;
        if (c == '\\' && r->pos < r->len) {
            char e = r->src[r->pos++];
            switch (e) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case '\n': r->line++; continue;
            default:
                if (e >= '0' && e <= '7') {
                    int v = e - '0';
                    for (int k = 0; k < 2 && r->pos < r->len && r->src[r->pos] >= '0' &&
                                    r->src[r->pos] <= '7'; k++)
                        v = v * 8 + (r->src[r->pos++] - '0');
                    c = (char)v;
                } else {
                    c = e;
                }
            }
        }
        nul |= c == 0;
        SL_PUSH(out, c);
    }
    if (nul) {
        /* a name cut at the NUL would name another file: the request goes */
        rib_error(r, open_line, "a string holds a NUL byte, which would cut it short");
        t->kind = TK_BAD;
        SL_BUF_FREE(out);
        return;
    }
    t->kind = TK_STR;
    t->str = sl_arena_strdup(&r->req, out.len ? out.data : "", (size_t)out.len);
    SL_BUF_FREE(out);
}

/* ---- binary RIB ---------------------------------------------------- */

/* n big-endian bytes as an unsigned integer; -1 past the end. */
static int64_t lex_bin_uint(Rib *r, int n)
{
    if (r->len - r->pos < (size_t)n)
        return -1;
    uint64_t v = 0;
    for (int i = 0; i < n; i++)
        v = v << 8 | (unsigned char)r->src[r->pos++];
    return (int64_t)v;
}

/* An encoded string at the reader's position (0220..0243, or a defined
 * token 0317/0320), in the request arena; NULL (after an error) when there
 * is none. */
static char *lex_bin_string(Rib *r, int line)
{
    if (r->pos >= r->len) {
        rib_error(r, line, "binary RIB: a string is cut short by the end of the file");
        return NULL;
    }
    int c = (unsigned char)r->src[r->pos++];
    int64_t n;
    if (c >= 0220 && c <= 0237) {
        n = c - 0220;
    } else if (c >= 0240 && c <= 0243) {
        n = lex_bin_uint(r, c - 0240 + 1);
    } else if (c == 0317 || c == 0320) {
        int64_t tok = lex_bin_uint(r, c - 0317 + 1);
        if (tok < 0 || tok >= r->bin_strings.len || !r->bin_strings.data[tok]) {
            rib_error(r, line, "binary RIB: string token %lld is not defined", (long long)tok);
            return NULL;
        }
        const char *d = r->bin_strings.data[tok];
        return sl_arena_strdup(&r->req, d, strlen(d));
    } else {
        rib_error(r, line, "binary RIB: expected a string, found byte 0%o", (unsigned)c);
        return NULL;
    }
    if (n < 0 || (size_t)n > r->len - r->pos) {
        rib_error(r, line, "binary RIB: a string is cut short by the end of the file");
        r->pos = r->len;
        return NULL;
    }
    if (memchr(r->src + r->pos, 0, (size_t)n)) {
        rib_error(r, line, "a string holds a NUL byte, which would cut it short");
        r->pos += (size_t)n;
        return NULL;
    }
    char *str = sl_arena_strdup(&r->req, r->src + r->pos, (size_t)n);
    r->pos += (size_t)n;
    return str;
}

static float lex_bin_float(Rib *r)
{
    int64_t b = lex_bin_uint(r, 4);
    uint32_t u = (uint32_t)(b < 0 ? 0 : b);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* One binary token, the byte c at r->pos - 1 having started it: a number,
 * a string, an array's '[' (its floats follow through bin_floats_left), a
 * request name, or TK_BAD after an error; 0 for a definition, which makes
 * no token. */
static int lex_binary(Rib *r, int c, Token *t)
{
    t->kind = TK_BAD;
    if (c <= 0217) {
        int w = (c & 3) + 1, d = (c >> 2) & 3;
        int64_t u = lex_bin_uint(r, w);
        if (u < 0) {
            rib_error(r, t->line, "binary RIB: a number is cut short by the end of the file");
            return 1;
        }
        if (u & ((int64_t)1 << (8 * w - 1)))
            u -= (int64_t)1 << (8 * w);
        t->kind = TK_NUM;
        t->num = ldexp((double)u, -8 * d);
    } else if (c <= 0243 || c == 0317 || c == 0320) {
        r->pos--;
        char *s = lex_bin_string(r, t->line);
        if (s) {
            t->kind = TK_STR;
            t->str = s;
        }
    } else if (c == 0244 || c == 0245) {
        int n = c == 0244 ? 4 : 8;
        if (r->len - r->pos < (size_t)n) {
            rib_error(r, t->line, "binary RIB: a number is cut short by the end of the file");
            r->pos = r->len;
            return 1;
        }
        double v;
        if (n == 4) {
            v = lex_bin_float(r);
        } else {
            uint64_t u = (uint64_t)lex_bin_uint(r, 8);
            memcpy(&v, &u, sizeof v);
        }
        if (!isfinite(v) || fabs(v) > 3.0e38) {
            rib_error(r, t->line, "binary RIB: number %g out of range", v);
            return 1;
        }
        t->kind = TK_NUM;
        t->num = v;
    } else if (c == 0246) {
        int64_t code = lex_bin_uint(r, 1);
        const char *name = code >= 0 ? r->bin_requests[code] : NULL;
        if (!name) {
            rib_error(r, t->line, "binary RIB: request code %lld is not defined", (long long)code);
            return 1;
        }
        t->kind = TK_NAME;
        snprintf(t->name, sizeof t->name, "%s", name);
    } else if (c >= 0310 && c <= 0313) {
        int64_t n = lex_bin_uint(r, c - 0310 + 1);
        if (n < 0 || (size_t)n > (r->len - r->pos) / 4) {
            rib_error(r, t->line, "binary RIB: a float array is cut short by the end of the file");
            r->pos = r->len;
            return 1;
        }
        r->bin_floats_left = (int)n + 1;     /* the floats, then ']' */
        t->kind = TK_LBRACK;
        return 1;
    } else if (c == 0314) {
        int64_t code = lex_bin_uint(r, 1);
        char *name = code >= 0 ? lex_bin_string(r, t->line) : NULL;
        if (!name)
            return 1;
        r->bin_requests[code] = sl_arena_strdup(&r->scene->arena, name, strlen(name));
        return 0;
    } else if (c == 0315 || c == 0316) {
        int64_t tok = lex_bin_uint(r, c - 0315 + 1);
        char *str = tok >= 0 ? lex_bin_string(r, t->line) : NULL;
        if (!str)
            return 1;
        while (r->bin_strings.len <= tok)
            SL_PUSH(r->bin_strings, NULL);
        r->bin_strings.data[tok] = sl_arena_strdup(&r->scene->arena, str, strlen(str));
        return 0;
    } else {
        rib_error(r, t->line, "binary RIB: reserved byte 0%o", (unsigned)c);
    }
    return 1;
}

/* One token; *again when the input held only a binary definition. */
static Token lex_token(Rib *r, int *again)
{
    Token t;
    memset(&t, 0, sizeof t);
    *again = 0;
    if (r->bin_floats_left > 0) {
        t.line = r->line;
        t.kind = --r->bin_floats_left ? TK_NUM : TK_RBRACK;
        if (t.kind == TK_NUM)
            t.num = lex_bin_float(r);
        return t;
    }
    for (;;) {
        while (r->pos < r->len && lex_is_space((unsigned char)r->src[r->pos])) {
            if (r->src[r->pos] == '\n')
                r->line++;
            r->pos++;
        }
        if (r->pos < r->len && r->src[r->pos] == '#') {
            while (r->pos < r->len && r->src[r->pos] != '\n')
                r->pos++;
            continue;
        }
        break;
    }
    t.line = r->line;
    if (r->pos >= r->len) {
        t.kind = TK_EOF;
        return t;
    }
    const char *p = r->src + r->pos;
    size_t avail = r->len - r->pos;
    int c = (unsigned char)*p;
    if (c == '[' || c == ']') {
        r->pos++;
        t.kind = c == '[' ? TK_LBRACK : TK_RBRACK;
        return t;
    }
    if (c == '"') {
        r->pos++;
        lex_string(r, &t);
        return t;
    }
    if (c >= 0200) {
        r->pos++;
        *again = !lex_binary(r, c, &t);
        return t;
    }
    size_t n = lex_number_len(p, avail);
    size_t nan = lex_nan_len(p, avail);
    if (nan) {
        rib_warning(r, t.line, "number '%.*s' read as 0", (int)nan, p);
        r->pos += nan;
        t.num = 0.0;
        t.kind = TK_NUM;
        return t;
    }
    if (n) {
        char buf[64];
        if (n >= sizeof buf) {
            rib_error(r, t.line, "number too long");
            r->pos += n;
            t.kind = TK_BAD;
            return t;
        }
        memcpy(buf, p, n);
        buf[n] = 0;
        r->pos += n;
        t.num = strtod(buf, NULL);
        if (!isfinite(t.num) || fabs(t.num) > 3.0e38) {
            rib_error(r, t.line, "number '%s' out of range", buf);
            t.num = 0.0;
        }
        t.kind = TK_NUM;
        return t;
    }
    if (lex_is_name_start(c)) {
        size_t i = 0;
        while (i < avail && (lex_is_name_start((unsigned char)p[i]) || lex_is_digit(p[i])))
            i++;
        r->pos += i;
        t.kind = TK_NAME;
        size_t keep = i < sizeof t.name ? i : sizeof t.name - 1;
        memcpy(t.name, p, keep);
        t.name[keep] = 0;
        return t;
    }
    /* A run of bytes that start no token: one message for the whole run. */
    size_t i = 0;
    while (i < avail) {
        int d = (unsigned char)p[i];
        if (lex_is_space(d) || d == '#' || d == '"' || d == '[' || d == ']' || d >= 0200 ||
            lex_is_name_start(d) || lex_number_len(p + i, avail - i) || lex_nan_len(p + i, avail - i))
            break;
        i++;
    }
    if (c >= 0x21 && c < 0x7f)
        rib_error(r, t.line, "unexpected character '%c'", c);
    else
        rib_error(r, t.line, "unexpected byte 0x%02x", c);
    r->pos += i ? i : 1;
    t.kind = TK_BAD;
    return t;
}

static Token lex_next(Rib *r)
{
    for (;;) {
        int again;
        Token t = lex_token(r, &again);
        if (!again || r->stop)
            return t;
    }
}

Token rib_lex_peek(Rib *r)
{
    if (!r->have_look) {
        r->look = lex_next(r);
        r->have_look = 1;
    }
    return r->look;
}

Token rib_lex_take(Rib *r)
{
    Token t = rib_lex_peek(r);
    r->have_look = 0;
    return t;
}

/* ---- arguments ------------------------------------------------------- */


/* value := NUMBER | STRING | '[' { NUMBER } ']' | '[' { STRING } ']'
 * Collects values up to the next request name or the end. */
void rib_read_args(Rib *r, RibArgs *args)
{
    for (;;) {
        if (r->stop)
            return;
        Token t = rib_lex_peek(r);
        if (t.kind == TK_EOF || t.kind == TK_NAME)
            return;
        rib_lex_take(r);
        if (t.kind == TK_BAD)
            continue;
        if (t.kind == TK_RBRACK) {
            rib_error(r, t.line, "unexpected ']'");
            continue;
        }
        RibVal v;
        memset(&v, 0, sizeof v);
        v.line = t.line;
        if (t.kind == TK_NUM || t.kind == TK_STR) {
            v.n = 1;
            v.is_str = t.kind == TK_STR;
            if (v.is_str) {
                v.s = sl_arena_alloc(&r->req, sizeof *v.s);
                v.s[0] = t.str;
            } else {
                v.f = sl_arena_alloc(&r->req, sizeof *v.f);
                v.f[0] = (float)t.num;
            }
            SL_PUSH(*args, v);
            continue;
        }
        /* An array. */
        SL_BUF(float) nums = {0};
        SL_BUF(char *) strs = {0};
        v.bracketed = 1;
        int closed = 0, mixed = 0;
        for (;;) {
            Token e = rib_lex_peek(r);
            if (e.kind == TK_EOF || e.kind == TK_NAME || r->stop)
                break;
            rib_lex_take(r);
            if (e.kind == TK_RBRACK) {
                closed = 1;
                break;
            }
            if (e.kind == TK_BAD)
                continue;
            if (e.kind == TK_LBRACK) {
                rib_error(r, e.line, "nested '[' in an array");
                continue;
            }
            if (e.kind == TK_NUM) {
                if (strs.len)
                    mixed = 1;
                SL_PUSH(nums, (float)e.num);
            } else {
                if (nums.len)
                    mixed = 1;
                SL_PUSH(strs, e.str);
            }
        }
        if (!closed)
            rib_error(r, t.line, "unterminated array ('[' at line %d has no ']')", t.line);
        if (mixed)
            rib_error(r, t.line, "array mixes numbers and strings");
        if (closed && !mixed) {
            v.is_str = strs.len > 0;
            v.n = v.is_str ? strs.len : nums.len;
            if (v.is_str) {
                v.s = sl_arena_alloc(&r->req, sizeof(char *) * (size_t)v.n);
                memcpy(v.s, strs.data, sizeof(char *) * (size_t)v.n);
            } else if (v.n) {
                v.f = sl_arena_alloc(&r->req, sizeof(float) * (size_t)v.n);
                memcpy(v.f, nums.data, sizeof(float) * (size_t)v.n);
            }
            SL_PUSH(*args, v);
        }
        SL_BUF_FREE(nums);
        SL_BUF_FREE(strs);
    }
}

/* Leading positional numbers (bare or bracketed, flattened) from *pos into
 * out; exactly `want` of them, else an error naming the request. */
int rib_take_nums(Rib *r, const RibArgs *a, int *pos, float *out, int want)
{
    int got = 0;
    int i = *pos;
    while (i < a->len && !a->data[i].is_str && got < want) {
        const RibVal *v = &a->data[i];
        if (got + v->n > want)
            break;
        if (v->n > 0)           /* an empty [] has no numbers to copy */
            memcpy(out + got, v->f, sizeof(float) * (size_t)v->n);
        got += v->n;
        i++;
        if (v->bracketed)
            break;
    }
    if (got != want) {
        rib_error(r, r->req_line, "'%s' expects %d number%s", r->req_name, want,
                  want == 1 ? "" : "s");
        return -1;
    }
    *pos = i;
    return 0;
}

const char *rib_take_str(Rib *r, const RibArgs *a, int *pos, const char *what)
{
    if (*pos >= a->len || !a->data[*pos].is_str || a->data[*pos].n != 1) {
        rib_error(r, r->req_line, "'%s' expects a string (%s)", r->req_name, what);
        return NULL;
    }
    return a->data[(*pos)++].s[0];
}

int rib_no_more(Rib *r, const RibArgs *a, int pos)
{
    if (pos < a->len) {
        rib_error(r, a->data[pos].line, "too many arguments to '%s'", r->req_name);
        return -1;
    }
    return 0;
}

/* ---- parameters ------------------------------------------------------ */

int rib_type_floats(RibType t)
{
    for (size_t i = 0; i < sizeof rib_types / sizeof rib_types[0]; i++)
        if (rib_types[i].type == t)
            return rib_types[i].floats;
    return 0;
}

const char *rib_type_name(RibType t)
{
    for (size_t i = 0; i < sizeof rib_types / sizeof rib_types[0]; i++)
        if (rib_types[i].type == t)
            return rib_types[i].name;
    return "unknown";
}

/* decl := [class] type ['[' n ']'] name  |  name
 * Fills *t (RT_UNKNOWN when only a name is given) and *name. Returns -1 with
 * an error for an unknown class or type word. */
int rib_parse_decl(Rib *r, int line, const char *decl, RibDeclType *t, const char **name,
                          int want_name)
{
    char *words[4];
    int nw = 0;
    char *copy = sl_arena_strdup(&r->req, decl, strlen(decl));
    for (char *p = copy; *p && nw < 4;) {
        while (*p && lex_is_space((unsigned char)*p))
            p++;
        if (!*p)
            break;
        words[nw++] = p;
        while (*p && !lex_is_space((unsigned char)*p))
            p++;
        if (*p)
            *p++ = 0;
    }
    t->type = RT_UNKNOWN;
    t->arraylen = 1;
    t->cls = RC_NONE;
    *name = NULL;
    int need = want_name ? 1 : 0;
    if (nw == 0 || nw > 3) {
        rib_error(r, line, "malformed parameter declaration '%s'", decl);
        return -1;
    }
    if (nw == need) {
        *name = words[0];
        return 0;
    }
    int w = 0;
    if (nw - need == 2) {
        int ok = 0;
        for (size_t i = 0; i < sizeof rib_classes / sizeof rib_classes[0]; i++)
            if (strcmp(words[0], rib_classes[i].name) == 0)
                ok = 1, t->cls = rib_classes[i].cls;
        if (!ok) {
            rib_error(r, line, "unknown storage class '%s' in '%s'", words[0], decl);
            return -1;
        }
        w = 1;
    } else if (nw - need != 1) {
        rib_error(r, line, "malformed parameter declaration '%s'", decl);
        return -1;
    }
    char *ty = words[w];
    char *br = strchr(ty, '[');
    /* "float[3] w" (RISpec) or, as shader writers spell it, "float w[3]" */
    char *nbr = want_name && !br ? strchr(words[w + 1], '[') : NULL;
    if (nbr) {
        char *end = NULL;
        long n = strtol(nbr + 1, &end, 10);
        if (!end || *end != ']' || end[1] || n < 1 || n > 4096) {
            rib_error(r, line, "malformed array size in '%s'", decl);
            return -1;
        }
        t->arraylen = (int)n;
        *nbr = 0;
    }
    if (br) {
        char *end = NULL;
        long n = strtol(br + 1, &end, 10);
        if (!end || *end != ']' || end[1] || n < 1 || n > 4096) {
            rib_error(r, line, "malformed array size in '%s'", decl);
            return -1;
        }
        t->arraylen = (int)n;
        *br = 0;
    }
    for (size_t i = 0; i < sizeof rib_types / sizeof rib_types[0]; i++)
        if (strcmp(ty, rib_types[i].name) == 0)
            t->type = rib_types[i].type;
    if (t->type == RT_UNKNOWN) {
        rib_error(r, line, "unknown parameter type '%s' in '%s'", ty, decl);
        return -1;
    }
    if (want_name)
        *name = words[w + 1];
    return 0;
}

/* The type of a bare parameter name: Declare first, then the standard names. */
void rib_lookup_name(Rib *r, const char *name, RibDeclType *t)
{
    for (int i = r->decls.len - 1; i >= 0; i--)
        if (strcmp(r->decls.data[i].name, name) == 0) {
            *t = r->decls.data[i].t;
            return;
        }
    for (size_t i = 0; i < sizeof rib_std_params / sizeof rib_std_params[0]; i++)
        if (strcmp(rib_std_params[i].name, name) == 0) {
            t->type = rib_std_params[i].type;
            t->arraylen = rib_std_params[i].arraylen;
            t->cls = rib_std_params[i].cls;
            return;
        }
    t->type = RT_UNKNOWN;
    t->arraylen = 1;
}


/* params := { STRING value }
 * Names without a known type keep RT_UNKNOWN for the caller to resolve
 * (Surface asks the shader) or reject. With `bare_unchecked`, values of
 * bare names are not checked against their type (the caller resolves). */
int rib_take_params_ex(Rib *r, const RibArgs *a, int pos, RibParams *out,
                              int bare_unchecked)
{
    int bad = 0;
    while (pos < a->len) {
        const RibVal *k = &a->data[pos];
        if (!k->is_str || k->n != 1 || k->bracketed) {
            rib_error(r, k->line, "'%s': expected a parameter name, found %s", r->req_name,
                      k->is_str ? "an array of strings" : k->bracketed ? "an array" : "a number");
            return -1;
        }
        if (pos + 1 >= a->len) {
            rib_error(r, k->line, "'%s': parameter '%s' has no value", r->req_name, k->s[0]);
            return -1;
        }
        RibParam p;
        memset(&p, 0, sizeof p);
        p.line = k->line;
        p.val = &a->data[pos + 1];
        if (rib_parse_decl(r, k->line, k->s[0], &p.t, &p.name, 1) < 0) {
            bad = 1;
        } else {
            p.bare = p.t.type == RT_UNKNOWN;
            if (p.bare)
                rib_lookup_name(r, p.name, &p.t);
            if (p.t.type != RT_UNKNOWN && !(p.bare && bare_unchecked) &&
                (p.t.type == RT_STRING) != (p.val->is_str != 0) && p.val->n > 0) {
                rib_error(r, k->line, "'%s': parameter '%s' is a %s but its value is %s",
                          r->req_name, p.name, rib_type_name(p.t.type),
                          p.val->is_str ? "a string" : "a number");
                bad = 1;
            } else {
                SL_PUSH(*out, p);
            }
        }
        pos += 2;
    }
    return bad ? -1 : 0;
}

int rib_take_params(Rib *r, const RibArgs *a, int pos, RibParams *out)
{
    return rib_take_params_ex(r, a, pos, out, 0);
}

/* Exactly `want` floats from a uniform parameter. */
int rib_param_floats(Rib *r, const RibParam *p, float *out, int want)
{
    if (p->val->is_str || p->val->n != want) {
        rib_error(r, p->line, "'%s': parameter '%s' expects %d number%s", r->req_name, p->name,
                  want, want == 1 ? "" : "s");
        return -1;
    }
    memcpy(out, p->val->f, sizeof(float) * (size_t)want);
    return 0;
}

const char *rib_param_str(Rib *r, const RibParam *p)
{
    if (!p->val->is_str || p->val->n != 1) {
        rib_error(r, p->line, "'%s': parameter '%s' expects one string", r->req_name, p->name);
        return NULL;
    }
    return p->val->s[0];
}

