/* diag.c: the compiler's diagnostics, printed as gcc prints them:
 *
 *   file:line:col: error: message
 *       the source line
 *            ^~~~
 *
 * The source line is found from the location's byte offset in its file, so
 * it is right whatever the token went through (#include, macros, spliced
 * lines). The caret line copies the tabs of the source line so the caret
 * stands under the column on any tab width. Errors and warnings are
 * counted; past max_errors, errors (and the notes that would follow them)
 * are counted in `suppressed` instead of printed. The "did you mean"
 * helper at the end ranks candidates by edit distance. */
#include <string.h>
#include "slc.h"

void diag_init(Diag *d, FILE *out)
{
    memset(d, 0, sizeof *d);
    d->out = out ? out : stderr;
    d->max_errors = 20;
}

static int over_limit(const Diag *d)
{
    return d->max_errors > 0 && d->nerrors > d->max_errors;
}

enum {
    LINE_MAX_SHOWN = 160,   /* longer lines are shown as a window ... */
    LINE_BEFORE = 60,       /* ... from this many bytes before the caret */
};

/* Bytes in the character at s (< end): a valid UTF-8 sequence is one
 * character; any other byte is one on its own. *shown says whether it is
 * printed as is (else as '?', or a blank for control bytes). */
static size_t char_len(const unsigned char *s, const unsigned char *end, int *shown)
{
    size_t n = *s < 0x80 ? 1 : *s >= 0xc2 && *s <= 0xdf ? 2 : *s >= 0xe0 && *s <= 0xef ? 3
             : *s >= 0xf0 && *s <= 0xf4 ? 4 : 0;
    for (size_t k = 1; k < n; k++)
        if (s + k >= end || (s[k] & 0xc0) != 0x80)
            n = 0;
    *shown = n != 0;
    return n ? n : 1;
}

/* Print the line holding loc and a caret under [col, col+span). */
static void show_line(FILE *out, const SrcLoc *loc, int span)
{
    const SrcFile *f = loc->file;
    if (!f->text || loc->offset < 0 || (size_t)loc->offset > f->len)
        return;
    size_t at = (size_t)loc->offset, start = at, end = at;
    while (start > 0 && f->text[start - 1] != '\n')
        start--;
    while (end < f->len && f->text[end] != '\n')
        end++;
    if (end > start && f->text[end - 1] == '\r')
        end--;
    if (at > end)
        at = end;
    int cut_left = 0, cut_right = 0;
    if (end - start > LINE_MAX_SHOWN) {
        if (at > start + LINE_BEFORE) {
            start = at - LINE_BEFORE;
            cut_left = 1;
        }
        if (end > start + LINE_MAX_SHOWN && at < start + LINE_MAX_SHOWN) {
            end = start + LINE_MAX_SHOWN;
            cut_right = 1;
        }
    }
    const unsigned char *text = (const unsigned char *)f->text;
    int shown;
    fputs(cut_left ? "..." : "", out);
    for (size_t i = start; i < end;) {
        size_t n = char_len(text + i, text + end, &shown);
        if (shown && text[i] >= 0x20 && text[i] != 0x7f)
            fwrite(text + i, 1, n, out);
        else
            fputc(text[i] == '\t' ? '\t' : text[i] >= 0x80 ? '?' : ' ', out);
        i += n;
    }
    fputs(cut_right ? "...\n" : "\n", out);
    fputs(cut_left ? "   " : "", out);
    size_t i = start;
    while (i < at) {
        fputc(text[i] == '\t' ? '\t' : ' ', out);
        i += char_len(text + i, text + end, &shown);
    }
    fputc('^', out);
    if (i < end)
        i += char_len(text + i, text + end, &shown);
    while (i < end && i < at + (size_t)(span > 1 ? span : 1)) {
        fputc('~', out);
        i += char_len(text + i, text + end, &shown);
    }
    fputc('\n', out);
}

void diag_verror(Diag *d, const char *level, const SrcLoc *loc, int span,
                 const char *fmt, va_list ap)
{
    if (!strcmp(level, "error")) {
        d->nerrors++;
        if (over_limit(d)) {
            d->suppressed++;
            return;
        }
    } else if (!strcmp(level, "warning")) {
        d->nwarnings++;
    } else if (over_limit(d)) {
        return;
    }
    if (loc && loc->file)
        fprintf(d->out, "%s:%d:%d: %s: ", loc->file->name, loc->line, loc->col, level);
    else
        fprintf(d->out, "slc: %s: ", level);
    vfprintf(d->out, fmt, ap);
    fputc('\n', d->out);
    if (loc && loc->file)
        show_line(d->out, loc, span);
}

void diag_error(Diag *d, const SrcLoc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, "error", loc, 1, fmt, ap);
    va_end(ap);
}

void diag_warning(Diag *d, const SrcLoc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, "warning", loc, 1, fmt, ap);
    va_end(ap);
}

void diag_note(Diag *d, const SrcLoc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, "note", loc, 1, fmt, ap);
    va_end(ap);
}

void diag_plain(Diag *d, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, "error", NULL, 1, fmt, ap);
    va_end(ap);
}

void diag_suggest_init(DiagSuggest *s, const char *word)
{
    s->word = word;
    s->best = NULL;
    s->dist = 0;
}

/* Edit distance with swaps of neighbours (optimal string alignment), or
 * limit + 1 when it exceeds limit. */
static int edit_distance(const char *a, const char *b, int limit)
{
    enum { MAXLEN = 64 };
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > MAXLEN || lb > MAXLEN || la - lb > limit || lb - la > limit)
        return limit + 1;
    int d[MAXLEN + 1][MAXLEN + 1];
    for (int i = 0; i <= la; i++)
        d[i][0] = i;
    for (int j = 0; j <= lb; j++)
        d[0][j] = j;
    for (int i = 1; i <= la; i++)
        for (int j = 1; j <= lb; j++) {
            int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < best)
                best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best)
                best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[la][lb];
}

void diag_suggest_offer(DiagSuggest *s, const char *cand)
{
    if (!cand || !*cand || !strcmp(cand, s->word))
        return;
    int len = (int)strlen(s->word), clen = (int)strlen(cand);
    int limit = len <= 3 ? 1 : len <= 6 ? 2 : 3;
    int d = edit_distance(s->word, cand, limit);
    if (d > limit || d >= (len > clen ? len : clen))
        return;
    if (!s->best || d < s->dist) {
        s->best = cand;
        s->dist = d;
    }
}
