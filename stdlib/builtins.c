/* builtins.c: the catalogue array expanded from builtins.def, and the small
 * queries slc and the VM make of it. */
#include <stdio.h>
#include <string.h>
#include "builtins.h"

/* A row is B(name, sig, kernel, flags) or B(name, sig, kernel, flags,
 * options): the options default to NULL. */
#define B_FLAGS(flags, ...) flags
#define B_OPTIONS(flags, options, ...) options
const SlBuiltin sl_builtins[] = {
#define B(name, sig, kernel, ...) {#name, sig, B_FLAGS(__VA_ARGS__, 0), B_OPTIONS(__VA_ARGS__, NULL, NULL)},
#include "builtins.def"
#undef B
};
const int sl_builtin_count = (int)(sizeof sl_builtins / sizeof sl_builtins[0]);

const SlStatementInfo sl_statements[SL_STMT_COUNT] = {
#define X(id, keyword, key, types, light) {keyword, key, types, light},
    SL_STATEMENTS(X)
#undef X
};

SlStatement sl_statement_lookup(const char *keyword)
{
    int s = 0;
    while (s < SL_STMT_COUNT && strcmp(sl_statements[s].keyword, keyword) != 0)
        s++;
    return (SlStatement)s;
}

SlStatement sl_statement_of_row(int row)
{
    char key[128];
    sl_builtin_key(row, key, sizeof key);
    int s = 0;
    while (s < SL_STMT_COUNT && strcmp(sl_statements[s].key, key) != 0)
        s++;
    return (SlStatement)s;
}

int sl_builtin_next(const char *name, int from)
{
    for (int row = from < 0 ? 0 : from; row < sl_builtin_count; row++)
        if (!strcmp(sl_builtins[row].name, name))
            return row;
    return -1;
}

unsigned sl_builtin_name_flags(const char *name)
{
    unsigned f = 0;
    for (int row = sl_builtin_next(name, 0); row >= 0; row = sl_builtin_next(name, row + 1))
        f |= sl_builtins[row].flags;
    return f;
}

int sl_builtin_ray_map(int row, const char *map)
{
    unsigned f = sl_builtins[row].flags;
    return map && (((f & BF_RAYMAP) && !strcmp(map, "raytrace")) ||
                   ((f & BF_REFLMAP) && !strcmp(map, "reflection")));
}

/* Option i of row `row` in its schema: the entry "name:t" or
 * "name:t(v|v|...)" and its length, NULL when there are not that many. */
static const char *option_entry(int row, int i, size_t *n)
{
    const char *p = row >= 0 && row < sl_builtin_count ? sl_builtins[row].options : NULL;
    while (p && *(p += strspn(p, " "))) {
        *n = strcspn(p, " ");
        if (i-- == 0)
            return p;
        p += *n;
    }
    return NULL;
}

int sl_builtin_option_at(int row, int i, char *buf, size_t len, SlType *type)
{
    size_t n;
    const char *p = option_entry(row, i, &n);
    if (!p)
        return 0;
    size_t nl = strcspn(p, ":");
    nl = nl < n ? nl : n;
    snprintf(buf, len, "%.*s", (int)nl, p);
    size_t at = nl + 2 < n && p[nl + 2] == '!' ? nl + 3 : nl + 2;
    int typed = nl + 1 < n && (at == n || p[at] == '(');
    *type = typed ? sl_type_from_code(p[nl + 1]) : SLT_COUNT;
    return 1;
}

/* The index of row `row`'s option `name`, -1. */
static int option_index(int row, const char *name)
{
    char buf[64];
    SlType t;
    for (int i = 0; sl_builtin_option_at(row, i, buf, sizeof buf, &t); i++)
        if (!strcmp(buf, name))
            return i;
    return -1;
}

SlType sl_builtin_option(int row, const char *name)
{
    char buf[64];
    SlType t;
    int i = option_index(row, name);
    return i >= 0 && sl_builtin_option_at(row, i, buf, sizeof buf, &t) ? t : SLT_COUNT;
}

int sl_builtin_option_value_at(int row, const char *name, int v, char *buf, size_t len)
{
    size_t n;
    int i = option_index(row, name);
    const char *p = i >= 0 ? option_entry(row, i, &n) : NULL;
    const char *open = p ? memchr(p, '(', n) : NULL;
    if (!open || p[n - 1] != ')')
        return 0;
    const char *end = p + n - 1;
    for (const char *q = open + 1; q < end; v--) {
        size_t k = strcspn(q, "|)");
        if (v == 0) {
            snprintf(buf, len, "%.*s", (int)k, q);
            return 1;
        }
        q += k + 1;
    }
    return 0;
}

int sl_builtin_option_ignored(int row, const char *name)
{
    size_t n;
    int i = name ? option_index(row, name) : -1;
    const char *p = i >= 0 ? option_entry(row, i, &n) : NULL;
    size_t nl = p ? strcspn(p, ":") : 0;
    return p && nl + 2 < n && p[nl + 2] == '!';
}

int sl_builtin_option_takes(int row, const char *name, const char *value)
{
    char buf[64];
    if (!sl_builtin_option_value_at(row, name, 0, buf, sizeof buf))
        return 1;
    for (int v = 0; sl_builtin_option_value_at(row, name, v, buf, sizeof buf); v++)
        if (!strcmp(buf, value))
            return 1;
    return 0;
}

void sl_builtin_key(int row, char *buf, size_t len)
{
    snprintf(buf, len, "%s %s", sl_builtins[row].name, sl_builtins[row].sig);
}

int sl_builtin_find_key(const char *key)
{
    char buf[128];
    for (int i = 0; i < sl_builtin_count; i++) {
        sl_builtin_key(i, buf, sizeof buf);
        if (strcmp(buf, key) == 0)
            return i;
    }
    return -1;
}

int sl_builtin_signature(int row, SlSignature *out)
{
    const char *p = sl_builtins[row].sig;
    memset(out, 0, sizeof *out);
    out->ret = sl_type_from_code(*p++);
    if (out->ret == SLT_COUNT || *p++ != '(')
        return -1;
    while (*p && *p != ')') {
        int output = 0;
        if (*p == '*') {
            out->variadic = 1;
            p++;
            continue;
        }
        if (*p == 'o') {
            output = 1;
            p++;
        }
        SlType t = sl_type_from_code(*p++);
        if (t == SLT_COUNT || out->nargs == 16)
            return -1;
        out->is_output[out->nargs] = output;
        out->args[out->nargs++] = t;
    }
    return *p == ')' ? 0 : -1;
}

unsigned sl_builtin_needs(int row)
{
    unsigned f = sl_builtins[row].flags, needs = 0;
    if (f & BF_TRACE)
        needs |= SL_NEED_TRACE;
    if (f & BF_TEXTURE)
        needs |= SL_NEED_TEXTURE;
    if (f & BF_DERIV)
        needs |= SL_NEED_DERIVS;
    if (f & BF_LIGHTS)
        needs |= SL_NEED_LIGHTS;
    if (f & BF_PRINT)
        needs |= SL_NEED_PRINT;
    if (f & BF_EMITS)
        needs |= SL_NEED_EMITS;
    return needs;
}
