/* overload.c: which function a call means. A call of user functions
 * picks, of those visible by that name, the one taking the arguments at
 * the least conversion cost (check_conv_cost); a call of a builtin picks
 * the row of stdlib/builtins.def likewise, a tie broken by the return type
 * the context wants. Then each argument is converted, or checked as an
 * output, per the chosen parameters, and the optional "name", value
 * parameters against the options the row lists (gather's too, check.c). */
#include <string.h>
#include "check.h"

static int check_options(Checker *k, Node *n, int row, int nfixed);

/* Same result and parameters (count, types, array lengths, outputs). */
int check_same_signature(const Func *a, const Func *b)
{
    if (a->ret != b->ret || a->npvars != b->npvars)
        return 0;
    for (int i = 0; i < a->npvars; i++) {
        const Var *x = a->pvars[i], *y = b->pvars[i];
        if (x->type != y->type || x->arraylen != y->arraylen || x->is_output != y->is_output)
            return 0;
    }
    return 1;
}

/* The functions named `name` visible here, innermost first. */
int check_find_funcs(Checker *k, const char *name, Func **out, int max)
{
    int n = 0;
    for (const Scope *s = k->scope; s; s = s->up)
        for (const Sym *y = s->funcs; y; y = y->next)
            if (!strcmp(y->func->name, name) && n < max)
                out[n++] = y->func;
    for (Func *f = k->prog->funcs; f; f = f->next)
        if (!strcmp(f->name, name) && n < max)
            out[n++] = f;
    return n;
}

/* Of several functions of one name, the one whose parameters take the
 * checked arguments of n at the least conversion cost, a result of the
 * wanted type breaking ties; NULL when none takes them. */
Func *check_choose_func(const Node *n, Func *const *cands, int nc, SlType want)
{
    if (nc == 1)
        return cands[0];
    Func *best = NULL;
    int bestcost = 0;
    for (int c = 0; c < nc; c++) {
        const Func *f = cands[c];
        int cost = 0, i = 0, ok = !f->is_shader;
        const Node *a = n->list;
        for (; a && ok && i < f->npvars; a = a->next, i++) {
            const Var *pv = f->pvars[i];
            if (pv->arraylen)
                ok = a->type == pv->type && (pv->arraylen < 0 ? a->arraylen > 0
                                                              : a->arraylen == pv->arraylen);
            else {
                int cc = a->arraylen ? -1 : check_arg_cost(a, pv->type, pv->is_output);
                ok = cc >= 0;
                cost += cc;
            }
        }
        if (!ok || a || i != f->npvars)
            continue;
        cost = 2 * cost + (want != SLT_VOID && f->ret != want);
        if (!best || cost < bestcost) {
            best = cands[c];
            bestcost = cost;
        }
    }
    return best;
}

/* Whether the call n may resolve by the type its context wants: the
 * functions, or else the callable builtin rows, of its name return more
 * than one type (noise, texture, environment). Nothing is checked. */
int check_call_follows_want(Checker *k, const Node *n)
{
    Func *cands[32];
    int nc = check_find_funcs(k, n->str, cands, 32);
    for (int c = 1; c < nc; c++)
        if (cands[c]->ret != cands[0]->ret)
            return 1;
    if (nc)
        return 0;
    int first = -1;
    SlSignature sig;
    for (int row = sl_builtin_next(n->str, 0); row >= 0; row = sl_builtin_next(n->str, row + 1)) {
        if ((sl_builtins[row].flags & BF_INTERNAL) || sl_builtin_signature(row, &sig) != 0)
            continue;
        if (first < 0)
            first = (int)sig.ret;
        else if ((int)sig.ret != first)
            return 1;
    }
    return 0;
}

void check_describe_args(const Node *args, char *buf, size_t len)
{
    size_t at = 0;
    buf[0] = 0;
    for (const Node *a = args; a && at + 1 < len; a = a->next)
        at += (size_t)snprintf(buf + at, len - at, "%s%s", at ? ", " : "", tn(a->type));
}

Node *check_user_call(Checker *k, Node *n, Func *f)
{
    n->func = f;
    n->type = f->ret;
    if (f->is_shader) {
        check_err(k, &n->loc, "'%s' is a shader and cannot be called (PRMan would call a "
                  "DSO shadeop of that name; slc loads none)", f->name);
        n->type = T_ERR;
        return n;
    }
    int nargs = 0;
    for (Node *a = n->list; a; a = a->next)
        nargs++;
    if (nargs != f->npvars) {
        check_err(k, &n->loc, "'%s' takes %d argument%s, not %d", f->name, f->npvars,
            f->npvars == 1 ? "" : "s", nargs);
        diag_note(&k->c->diag, &f->loc, "'%s' is defined here", f->name);
        n->type = T_ERR;
        return n;
    }
    Node **link = &n->list;
    for (int i = 0; i < nargs; i++) {
        Node *a = *link;
        Var *pv = f->pvars[i];
        char what[160];
        snprintf(what, sizeof what, "argument %d of '%s'", i + 1, f->name);
        if (pv->arraylen < 0) {
            if (a->type != T_ERR && (a->arraylen <= 0 || a->type != pv->type))
                check_err(k, &a->loc, "%s must be an array of '%s'", what, tn(pv->type));
            else if (pv->is_output)
                check_lvalue(k, a, what);
        } else if (pv->arraylen) {
            if (a->type != T_ERR && (a->arraylen != pv->arraylen || a->type != pv->type))
                check_err(k, &a->loc, "%s must be a '%s[%d]' array", what, tn(pv->type), pv->arraylen);
            else if (pv->is_output)
                check_lvalue(k, a, what);
        } else if (pv->is_output) {
            if (check_output_arg(k, a, what, 0) && check_conv_cost(a->type, pv->type, 1) < 0)
                check_err(k, &a->loc, "%s is an output '%s' and cannot take a '%s' variable", what,
                    tn(pv->type), tn(a->type));
        } else {
            Node *next = a->next;
            a = check_convert(k, a, pv->type, what);
            a->next = next;
            *link = a;
        }
        link = &a->next;
    }
    return n;
}

/* The cost of argument i of call n as a row sees it: a BF_CHANNEL row
 * (`with`) takes the map's channel second, 0 when none was written. */
static int arg_cost(const Node *n, const Node *channel, int with, int i, SlType to, int output)
{
    if (with && i == 1)
        return check_conv_cost(channel ? channel->type : SLT_FLOAT, to, output);
    const Node *a = n->list;
    for (int j = with && i > 1 ? i - 1 : i; a && j > 0; j--)
        a = a->next;
    return a ? check_arg_cost(a, to, output) : check_conv_cost(T_ERR, to, output);
}

/* A call of builtin rows. `channel` is the [channel] written after the
 * first argument (check_call took it off), NULL when none was. */
Node *check_builtin_call(Checker *k, Node *n, SlType want, Node *channel)
{
    int nargs = 0, known = 0;
    for (Node *a = n->list; a; a = a->next)
        nargs++;
    int best = -1, bestcost = 0;
    SlSignature sig;
    for (int row = sl_builtin_next(n->str, 0); row >= 0; row = sl_builtin_next(n->str, row + 1)) {
        if (sl_builtins[row].flags & BF_INTERNAL)
            continue;
        known = 1;
        if (sl_builtin_signature(row, &sig) != 0)
            continue;
        int with = (sl_builtins[row].flags & BF_CHANNEL) != 0 && nargs > 0;
        int have = nargs + with;
        if (have < sig.nargs || (have > sig.nargs && !sig.variadic) || (channel && !with))
            continue;
        int cost = 0;
        for (int i = 0; i < have && i < sig.nargs && cost >= 0; i++) {
            int c = arg_cost(n, channel, with, i, sig.args[i], sig.is_output[i]);
            cost = c < 0 ? -1 : cost + c;
        }
        if (cost < 0)
            continue;
        if (best >= 0 && cost == bestcost && want != SLT_VOID) {
            /* a tie: prefer the row whose return type the context wants */
            SlSignature bs;
            sl_builtin_signature(best, &bs);
            int cur = bs.ret == want ? 0 : check_conv_cost(bs.ret, want, 0) >= 0 ? 1 : 2;
            int cand = sig.ret == want ? 0 : check_conv_cost(sig.ret, want, 0) >= 0 ? 1 : 2;
            if (cand < cur)
                best = row;
        } else if (best < 0 || cost < bestcost) {
            best = row;
            bestcost = cost;
        }
    }
    if (best < 0) {
        for (Node *a = n->list; a; a = a->next)
            if (a->type == T_ERR) {
                n->type = T_ERR;
                return n;
            }
        char buf[256];
        check_describe_args(n->list, buf, sizeof buf);
        const char *near = known ? NULL : check_suggest_func(k, n->str);
        /* the first argument, an array spread into its elements */
        const Node *a0 = n->list && n->list->kind == ND_INDEX ? n->list->a : n->list;
        if (!known && a0 && a0->kind == ND_IDENT && a0->var && a0->var->resizable)
            check_err(k, &n->loc, "'%s' of the resizable array '%s' (line %d): RSL 2.0 resizable "
                      "arrays are not supported", n->str, a0->str, a0->var->loc.line);
        else if (near)
            check_err(k, &n->loc, "unknown function '%s'; did you mean '%s'?", n->str, near);
        else if (!known)
            check_err(k, &n->loc, "unknown function '%s'", n->str);
        else
            check_err(k, &n->loc, "no version of '%s' takes (%s)", n->str, buf);
        n->type = T_ERR;
        return n;
    }
    sl_builtin_signature(best, &sig);
    n->row = best;
    n->type = sig.ret;
    if ((sl_builtins[best].flags & BF_CHANNEL) && n->list) {
        if (!channel) {
            channel = sl_arena_alloc(&k->c->arena, sizeof *channel);
            channel->kind = ND_NUM;
            channel->loc = n->list->loc;
            channel->type = SLT_FLOAT;
            channel->row = -1;
            channel->height = 1;
        }
        channel->next = n->list->next;
        n->list->next = channel;
    }
    Node **link = &n->list;
    for (int i = 0; *link; i++) {
        Node *a = *link;
        char what[160];
        snprintf(what, sizeof what, "argument %d of '%s'", i + 1, n->str);
        if (i < sig.nargs && sig.is_output[i]) {
            check_output_arg(k, a, what, 1);
        } else if (i < sig.nargs) {
            Node *next = a->next;
            a = check_convert(k, a, sig.args[i], what);
            a->next = next;
            *link = a;
        }
        link = &a->next;
    }
    if (sl_builtins[best].options && !check_options(k, n, best, sig.nargs))
        n->type = T_ERR;
    return n;
}

/* ---- optional parameters ---- */

/* `extra` (gather's outputs) and the optional parameters row `row`
 * honours (not those it accepts and ignores), as a list for a message. */
static void option_list(int row, const char *const *extra, int nextra, char *buf, size_t len)
{
    size_t at = 0;
    char name[64];
    SlType t;
    buf[0] = 0;
    for (int i = 0; i < nextra && at + 1 < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%s", at ? ", " : "", extra[i]);
    for (int i = 0; sl_builtin_option_at(row, i, name, sizeof name, &t) && at + 1 < len; i++)
        if (!sl_builtin_option_ignored(row, name))
            at += (size_t)snprintf(buf + at, len - at, "%s%s", at ? ", " : "", name);
}

/* `name` (a string literal) is none of row `row`'s optional parameters
 * nor of `extra`: an error at it, with the nearest name, else the list. */
void check_unknown_option(Checker *k, const char *fname, int row, const Node *name,
                          const char *const *extra, int nextra)
{
    DiagSuggest s;
    diag_suggest_init(&s, name->str);
    for (int i = 0; i < nextra; i++)
        diag_suggest_offer(&s, extra[i]);
    char opt[64];
    SlType t;
    for (int i = 0; sl_builtin_option_at(row, i, opt, sizeof opt, &t); i++) {
        size_t n = strlen(opt) + 1;
        char *copy = sl_arena_alloc(&k->c->arena, n);
        memcpy(copy, opt, n);
        diag_suggest_offer(&s, copy);
    }
    if (s.best) {
        check_err(k, &name->loc, "'%s' has no parameter \"%s\"; did you mean \"%s\"?", fname,
                  name->str, s.best);
        return;
    }
    char list[512];
    option_list(row, extra, nextra, list, sizeof list);
    check_err(k, &name->loc, "'%s' has no parameter \"%s\" (it knows %s)", fname, name->str, list);
}

/* The value of row `row`'s optional parameter `name`, converted to its
 * type; a string literal must be one of the values it lists, if any. */
Node *check_option_value(Checker *k, const char *fname, int row, const Node *name,
                         Node *value)
{
    char what[160];
    snprintf(what, sizeof what, "the value of '%s' parameter \"%s\"", fname, name->str);
    value = check_convert(k, value, sl_builtin_option(row, name->str), what);
    if (value->kind != ND_STR || sl_builtin_option_takes(row, name->str, value->str))
        return value;
    DiagSuggest s;
    diag_suggest_init(&s, value->str);
    char v[64], list[256];
    size_t at = 0;
    list[0] = 0;
    for (int i = 0; sl_builtin_option_value_at(row, name->str, i, v, sizeof v); i++) {
        size_t n = strlen(v) + 1;
        char *copy = sl_arena_alloc(&k->c->arena, n);
        memcpy(copy, v, n);
        diag_suggest_offer(&s, copy);
        if (at + 1 < sizeof list)
            at += (size_t)snprintf(list + at, sizeof list - at, "%s\"%s\"", at ? ", " : "", v);
    }
    if (s.best)
        check_err(k, &value->loc, "'%s' parameter \"%s\" cannot be \"%s\"; did you mean \"%s\"?",
                  fname, name->str, value->str, s.best);
    else
        check_err(k, &value->loc, "'%s' parameter \"%s\" cannot be \"%s\" (it takes %s)", fname,
                  name->str, value->str, list);
    value->type = T_ERR;
    return value;
}

/* The optional parameters of call n of row `row`: the pairs from the
 * first string after the row's `nfixed` arguments (the coordinates of a
 * texture call come before it). A name written as a literal must be one
 * the row lists and its value of that option's type; a name in a string
 * variable is left to the kernel. 0 when one is wrong (reported). */
static int check_options(Checker *k, Node *n, int row, int nfixed)
{
    Node **link = &n->list;
    int none = !*sl_builtins[row].options;
    for (int i = 0; *link && (i < nfixed || (!none && (*link)->type != SLT_STRING)); i++)
        link = &(*link)->next;
    if (*link && none) {
        check_err(k, &(*link)->loc, "'%s' takes no optional parameters", n->str);
        return 0;
    }
    int ok = 1, warned = 0;
    while (*link) {
        Node *name = *link, **vlink = &name->next;
        if (name->type == T_ERR)
            return 0;
        if (name->type != SLT_STRING) {
            check_err(k, &name->loc, "'%s' expects a parameter name (a string) here", n->str);
            return 0;
        }
        if (!*vlink) {
            if (name->kind == ND_STR)
                check_err(k, &name->loc, "'%s' parameter \"%s\" has no value", n->str, name->str);
            else
                check_err(k, &name->loc, "'%s' parameter has no value", n->str);
            return 0;
        }
        if (name->kind == ND_STR) {
            if (sl_builtin_option(row, name->str) == SLT_COUNT) {
                check_unknown_option(k, n->str, row, name, NULL, 0);
                ok = 0;
            } else {
                if (!warned && sl_builtin_option_ignored(row, name->str)) {
                    diag_warning(&k->c->diag, &name->loc,
                                 "'%s' parameter \"%s\" is not honoured: the ray-traced form of "
                                 "'%s' is used (%d rays where samples is below 1)", n->str,
                                 name->str, n->str, SL_STANDIN_SAMPLES);
                    warned = 1;
                }
                Node *next = (*vlink)->next;
                *vlink = check_option_value(k, n->str, row, name, *vlink);
                (*vlink)->next = next;
                ok &= (*vlink)->type != T_ERR;
            }
        }
        link = &(*vlink)->next;
    }
    return ok;
}
