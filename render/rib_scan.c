/* rib_scan.c: the watch kept on RIB input while it is read (rib_private.h).
 *
 * A file, an archive or a program's output is read whole before it is
 * parsed, so input that never ends a token (/dev/zero: NUL bytes without a
 * space) or a request (numbers without end) would be read up to the input
 * limit. This scanner follows the text as it arrives, in pieces of any
 * size, far enough to know where tokens and requests begin: a token is a
 * run of bytes up to a space or bracket, a quoted string, or a comment to
 * the end of its line; a request begins at a word that starts with a
 * letter (or '_') or at a binary request code. Binary tokens (rib_args.c's
 * table of the encoding) are stepped over by their lengths: their payload
 * counts towards the request, not as one long token, so a large encoded
 * array is no runaway. A token or a request past its limit stops the read
 * with the line where it began. */
#include <stdio.h>
#include <string.h>
#include "rib.h"
#include "rib_private.h"

enum { SC_SPACE, SC_WORD, SC_STRING, SC_ESCAPE, SC_COMMENT, SC_BIN_LEN, SC_BIN_SKIP };

/* What follows a binary lead byte: a length field of `len_bytes` bytes
 * (its value times `unit` more bytes), then `fixed` bytes. */
typedef struct {
    int len_bytes, unit, fixed, request;
} BinShape;

static BinShape bin_shape(int c)
{
    BinShape s = {0, 0, 0, 0};
    if (c <= 0217)
        s.fixed = (c & 3) + 1;                     /* integer with a fraction */
    else if (c <= 0237)
        s.fixed = c - 0220;                        /* short string */
    else if (c <= 0243)
        s.len_bytes = c - 0240 + 1, s.unit = 1;    /* counted string */
    else if (c == 0244)
        s.fixed = 4;
    else if (c == 0245)
        s.fixed = 8;
    else if (c == 0246)
        s.fixed = 1, s.request = 1;                /* a request by its code */
    else if (c >= 0310 && c <= 0313)
        s.len_bytes = c - 0310 + 1, s.unit = 4;    /* float array */
    else if (c == 0314)
        s.fixed = 1;                               /* code, then a string token */
    else if (c == 0315 || c == 0316)
        s.fixed = c - 0315 + 1;                    /* token number, then a string */
    else if (c == 0317 || c == 0320)
        s.fixed = c - 0317 + 1;                    /* a defined string */
    return s;                                      /* reserved bytes: one byte */
}

void rib_scan_init(RibScan *s, uint64_t max_token, uint64_t max_request)
{
    memset(s, 0, sizeof *s);
    s->max_token = max_token ? max_token : RIB_DEFAULT_MAX_TOKEN;
    s->max_request = max_request ? max_request : RIB_DEFAULT_MAX_REQUEST;
    s->line = 1;
    s->token_line = s->request_line = 1;
}

static void scan_token_start(RibScan *s, int state)
{
    s->state = state;
    s->token = 0;
    s->token_line = s->line;
}

static void scan_request_start(RibScan *s)
{
    s->request = 0;
    s->request_line = s->line;
}

static int is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

static int is_name_start(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

/* A binary token's lead byte c: its fixed part or length field next. */
static void scan_binary(RibScan *s, int c)
{
    BinShape b = bin_shape(c);
    if (b.request)
        scan_request_start(s);
    s->state = SC_SPACE;
    s->skip = (uint64_t)b.fixed;
    s->len_left = b.len_bytes;
    s->unit = b.unit;
    s->len_value = 0;
    if (s->len_left)
        s->state = SC_BIN_LEN;
    else if (s->skip)
        s->state = SC_BIN_SKIP;
}

int rib_scan(RibScan *s, const char *text, size_t n, char *err, size_t errlen)
{
    const unsigned char *p = (const unsigned char *)text, *end = p + n;
    while (p < end) {
        int c = *p;
        switch (s->state) {
        case SC_BIN_LEN:
            s->len_value = s->len_value << 8 | (uint64_t)c;
            p++, s->request++;
            if (--s->len_left == 0) {
                s->skip = s->len_value * (uint64_t)s->unit;
                s->state = s->skip ? SC_BIN_SKIP : SC_SPACE;
            }
            continue;
        case SC_BIN_SKIP: {
            uint64_t take = (uint64_t)(end - p) < s->skip ? (uint64_t)(end - p) : s->skip;
            p += take, s->skip -= take, s->request += take;
            if (s->skip == 0)
                s->state = SC_SPACE;
            break;
        }
        case SC_STRING:
        case SC_ESCAPE:
            if (c == '\n')
                s->line++;
            if (s->state == SC_ESCAPE)
                s->state = SC_STRING;
            else if (c == '\\')
                s->state = SC_ESCAPE;
            else if (c == '"')
                s->state = SC_SPACE;
            p++, s->token++, s->request++;
            break;
        case SC_COMMENT:
            if (c == '\n') {
                s->line++;
                s->state = SC_SPACE;
            }
            p++, s->token++, s->request++;
            break;
        case SC_WORD:
            if (is_space(c) || c == '#' || c == '"' || c == '[' || c == ']' || c >= 0200) {
                s->state = SC_SPACE;
                continue;
            }
            p++, s->token++, s->request++;
            break;
        default:                                   /* between tokens */
            p++, s->request++;
            if (c == '\n')
                s->line++;
            if (is_space(c) || c == '[' || c == ']')
                break;
            if (c >= 0200) {
                scan_binary(s, c);
                break;
            }
            if (is_name_start(c)) {
                scan_request_start(s);
                s->request = 1;
            }
            scan_token_start(s, c == '#' ? SC_COMMENT : c == '"' ? SC_STRING : SC_WORD);
            s->token = 1;
            break;
        }
        if (s->token > s->max_token &&
            (s->state == SC_WORD || s->state == SC_STRING || s->state == SC_ESCAPE ||
             s->state == SC_COMMENT)) {
            snprintf(err, errlen, "a token of more than %llu bytes (from line %zu), the token "
                     "limit (rendrib --max-token BYTES or Option \"limits\" \"tokensize\" [bytes] "
                     "raises it)", (unsigned long long)s->max_token, s->token_line);
            return -1;
        }
        if (s->request > s->max_request) {
            snprintf(err, errlen, "a request of more than %llu bytes (from line %zu), the request "
                     "limit (rendrib --max-request BYTES or Option \"limits\" \"requestsize\" "
                     "[bytes] raises it)", (unsigned long long)s->max_request, s->request_line);
            return -1;
        }
    }
    return 0;
}
