/* check.c: names, types and overloads of a parsed program: the entry
 * point, the scopes and the statements. check_expr.c checks expressions,
 * overload.c resolves calls; check.h is their private interface.
 *
 * check_program resolves every identifier to a Var (locals, parameters and
 * the shader globals, which are Vars too, made once per program from
 * stdlib/globals.h), gives every expression its type, resolves each call
 * to a user function or to one row of the builtin table, and makes every
 * implicit conversion explicit as an ND_CAST node marked `implicit`, so the
 * later passes never reason about conversions again.
 *
 * Conversions are one rule (conv_cost): exact, then float -> triple
 * promotion, then the free interchange among point, vector and normal; a
 * color meets the other triples only through an explicit cast. The same
 * costs rank builtin overloads; ties between rows that differ only in
 * their return type are broken by the type the context wants (a cast, an
 * initialiser, an assignment target), else the first row wins. Operators
 * are checked by operand class (float, spatial triple, color, string)
 * rather than case by case.
 *
 * The type SLT_COUNT marks an expression that already produced an error;
 * it converts silently to anything so one mistake gives one message.
 *
 * Arrays: a Var has an arraylen; an array name may stand alone only where
 * a whole array is meant (an index's base, whole-array assignment and
 * initialisation, an array argument, arraylength, which becomes a
 * constant); anywhere else it is an error. A nested function is checked
 * where it is defined, in a scope whose variables beyond its own are
 * reached only through extern. `color "hsv" (...)` and its kin become
 * calls of ctransform (transform, vtransform, ntransform); matrix
 * constructors become calls of the internal __matrix rows (emit.c lowers
 * the matrix operators likewise). The light statements are checked by
 * their arguments' roles and rewritten by lower.c. A global exists, and
 * may be written, per the shader type (stdlib/globals.h); inside a
 * function uv.c checks that where the function is inlined. Rows flagged
 * BF_INTERNAL are not callable by name. A BF_CHANNEL call's map name may
 * carry a [channel], passed as the second argument (0 without one).
 *
 * Then warn.c gives the warnings (unused shader parameters, locals read
 * before they are set), after errors too, as gcc does. Misspelt names get
 * a "did you mean" from the names in scope, the globals, the functions and
 * the builtin table. */
#include <string.h>
#include "check.h"

static void check_stmt(Checker *k, Node *n);
static void check_extern(Checker *k, Node *n);
static void check_nested(Checker *k, Node *n);

void check_err(Checker *k, const SrcLoc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(&k->c->diag, "error", loc, 1, fmt, ap);
    va_end(ap);
}

/* ---- scopes ---- */

static void push_scope(Checker *k)
{
    Scope *s = sl_arena_alloc(&k->c->arena, sizeof *s);
    s->up = k->scope;
    k->scope = s;
}

static void pop_scope(Checker *k) { k->scope = k->scope->up; }

static uint32_t name_hash(const char *s)
{
    uint32_t h = 2166136261u;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

static Var *lookup_in(const Scope *s, const char *name)
{
    if (s->index) {
        for (uint32_t i = name_hash(name) & (uint32_t)(s->index_cap - 1);; i = (i + 1) & (uint32_t)(s->index_cap - 1)) {
            if (!s->index[i])
                return NULL;
            if (!strcmp(s->index[i]->name, name))
                return s->index[i];
        }
    }
    for (const Sym *y = s->syms; y; y = y->next)
        if (!strcmp(y->var->name, name))
            return y->var;
    return NULL;
}

static Var *lookup_in_index_only(const Scope *s, const char *name)
{
    uint32_t m = (uint32_t)(s->index_cap - 1);
    for (uint32_t i = name_hash(name) & m;; i = (i + 1) & m) {
        if (!s->index[i])
            return NULL;
        if (!strcmp(s->index[i]->name, name))
            return s->index[i];
    }
}

/* Put v in the index (the latest declaration of a name wins). */
static void index_put(Scope *s, Var *v)
{
    uint32_t m = (uint32_t)(s->index_cap - 1);
    for (uint32_t i = name_hash(v->name) & m;; i = (i + 1) & m)
        if (!s->index[i] || !strcmp(s->index[i]->name, v->name)) {
            s->index[i] = v;
            return;
        }
}

/* Add a symbol to the current scope. A scope with many names (generated
 * shaders declare thousands) gets a hash index, so lookups stay O(1). */
static void scope_add(Checker *k, Var *v)
{
    Scope *s = k->scope;
    Sym *y = sl_arena_alloc(&k->c->arena, sizeof *y);
    y->var = v;
    y->next = s->syms;
    s->syms = y;
    s->nsyms++;
    if (s->nsyms > 32 && s->nsyms * 2 > s->index_cap) {
        s->index_cap = s->index_cap ? s->index_cap * 4 : 256;
        s->index = sl_arena_alloc(&k->c->arena, (size_t)s->index_cap * sizeof *s->index);
        for (const Sym *q = s->syms; q; q = q->next)  /* newest first: keep the first seen */
            if (!lookup_in_index_only(s, q->var->name))
                index_put(s, q->var);
    } else if (s->index) {
        index_put(s, v);
    }
}

Var *check_lookup(Checker *k, const char *name)
{
    for (const Scope *s = k->scope; s; s = s->up) {
        Var *v = lookup_in(s, name);
        if (v)
            return v;
        if (s->barrier)
            break;
    }
    SlGlobal g = sl_global_lookup(name);
    return g < GL_COUNT ? k->prog->globals[g] : NULL;
}

static Var *declare(Checker *k, const char *name, SlType type, DeclStorage ds, const SrcLoc *loc)
{
    Var *old = lookup_in(k->scope, name);
    if (old) {
        check_err(k, loc, "redeclaration of '%s'", name);
        diag_note(&k->c->diag, &old->loc, "'%s' was declared here", name);
    }
    Var *v = sl_arena_alloc(&k->c->arena, sizeof *v);
    v->name = name;
    v->type = type;
    v->decl = ds;
    v->global = -1;
    v->loc = *loc;
    v->reg = -1;
    scope_add(k, v);
    return v;
}

/* ---- "did you mean" ---- */

/* A variable near `name`: those in scope (innermost first), the globals. */
const char *check_suggest_name(Checker *k, const char *name)
{
    DiagSuggest s;
    diag_suggest_init(&s, name);
    for (const Scope *sc = k->scope; sc; sc = sc->up)
        for (const Sym *y = sc->syms; y; y = y->next)
            diag_suggest_offer(&s, y->var->name);
    for (int g = 0; g < GL_COUNT; g++)
        diag_suggest_offer(&s, sl_global_name((SlGlobal)g));
    diag_suggest_offer(&s, "PI");
    diag_suggest_offer(&s, "return");
    diag_suggest_offer(&s, "break");
    diag_suggest_offer(&s, "continue");
    return s.best;
}

/* A function near `name`: the user's functions, then the builtins. */
const char *check_suggest_func(Checker *k, const char *name)
{
    DiagSuggest s;
    diag_suggest_init(&s, name);
    for (const Scope *sc = k->scope; sc; sc = sc->up)
        for (const Sym *y = sc->funcs; y; y = y->next)
            diag_suggest_offer(&s, y->func->name);
    for (const Func *f = k->prog->funcs; f; f = f->next)
        if (!f->is_shader)
            diag_suggest_offer(&s, f->name);
    for (int row = 0; row < sl_builtin_count; row++)
        if (!(sl_builtins[row].flags & BF_INTERNAL))
            diag_suggest_offer(&s, sl_builtins[row].name);
    return s.best;
}

/* ---- statements ---- */

static int type_ok(Checker *k, SlType t, const SrcLoc *loc)
{
    if (t == SLT_VOID) {
        check_err(k, loc, "a variable cannot have type 'void'");
        return 0;
    }
    return 1;
}

/* The length an array declared with '[]' takes from its initialiser,
 * '{...}' with at least one value (float a[] = {1, 2, 3}, as PRMan and
 * Pixie read it), else -1. */
static int init_length(const Node *init)
{
    int count = 0;
    if (!init || init->kind != ND_ARRAY)
        return -1;
    for (const Node *a = init->list; a; a = a->next)
        count++;
    return count ? count : -1;
}

static void check_decl(Checker *k, Node *n)
{
    int ok = type_ok(k, n->ctype, &n->loc);
    for (Node *d = n->list; d; d = d->next) {
        if (d->arraylen < 0)
            d->arraylen = init_length(d->a);
        int resizable = d->arraylen < 0;
        if (resizable) {
            check_err(k, &d->loc, "array '%s' has no length: RSL 2.0 resizable arrays (push, pop, "
                      "resize) are not supported; give it a length, or an initialiser '{...}' "
                      "('[]' is for function parameters)", d->str);
            d->arraylen = 1;
        } else if (d->a) {
            char what[160];
            snprintf(what, sizeof what, "the initialisation of '%s'", d->str);
            d->a = check_init(k, d->a, n->ctype, d->arraylen, ok, what);
        }
        d->var = declare(k, d->str, n->ctype, n->decl, &d->loc);
        d->var->is_local = 1;
        d->var->arraylen = d->arraylen;
        if (resizable)
            d->var->resizable = d->var->warned = 1;
    }
}

/* illuminance([category,] position [, axis, angle]) stmt,
 * illuminate(from [, axis, angle]) stmt, solar([axis, angle]) stmt: the
 * arguments by their roles, then lower.c rewrites the statement. Inside
 * a function the shader type is known only where it is inlined (uv.c). */
static void check_light(Checker *k, Node *n)
{
    int nargs = 0, bad = 0;
    Node *args[8];
    for (Node *a = n->list; a; a = a->next) {
        Node *next = a->next;
        a = check_expr(k, a, SLT_VOID);
        a->next = next;
        if (nargs < 8)
            args[nargs] = a;
        nargs++;
        bad |= a->type == T_ERR;
    }
    Node *role[4] = {NULL, NULL, NULL, NULL};
    SlStatement st = sl_statement_lookup(n->str);
    int illum = st == SL_STMT_ILLUMINANCE, solar = st == SL_STMT_SOLAR;
    int first = illum && nargs > 0 && args[0]->type == SLT_STRING ? 1 : 0;
    int rest = nargs - first, ok;
    if (illum)
        ok = rest == 1 || rest == 3;
    else if (solar)
        ok = nargs == 0 || nargs == 2;
    else
        ok = nargs == 1 || nargs == 3;
    if (!ok && !bad)
        check_err(k, &n->loc, "'%s' takes %s, not %d argument%s", n->str,
            illum ? "([category,] position [, axis, angle])"
            : solar ? "() or (axis, angle)" : "(from [, axis, angle])",
            nargs, nargs == 1 ? "" : "s");
    if (ok) {
        static const SlType types[4] = {SLT_STRING, SLT_POINT, SLT_VECTOR, SLT_FLOAT};
        static const char *const names[4] = {"category", "position", "axis", "angle"};
        int at = solar ? 2 : 1 - first;
        for (int i = 0; i < nargs; i++, at++) {
            char what[64];
            snprintf(what, sizeof what, "the %s of '%s'",
                     !illum && at == 1 ? "light position" : names[at], n->str);
            role[at] = check_convert(k, args[i], types[at], what);
            bad |= role[at]->type == T_ERR;
        }
    }
    if (k->fn->is_shader && !k->scope_barrier && st < SL_STMT_COUNT &&
        !(sl_statements[st].types & SL_STMT_IN(k->fn->stype))) {
        char kinds[64];
        ast_shader_kinds(sl_statements[st].types, kinds, sizeof kinds);
        check_err(k, &n->loc, "'%s' is allowed only in %s shaders, not in %s", n->str, kinds,
            ast_shader_kind(k->fn->stype));
        bad = 1;
    } else if (k->light) {
        check_err(k, &n->loc, "'%s' cannot be nested inside '%s'", n->str, k->light->str);
        diag_note(&k->c->diag, &k->light->loc, "the enclosing '%s' is here", k->light->str);
        bad = 1;
    }
    const Node *outer = k->light;
    k->light = n;
    k->loops += illum;
    push_scope(k);
    check_stmt(k, n->a);
    pop_scope(k);
    k->loops -= illum;
    k->light = outer;
    if (ok && !bad)
        lower_light(k->c, k->prog, n, role);
}

/* gather(category, P, dir, angle, samples, ["name", value]...) hit [else
 * miss]: the five arguments by their roles, then pairs whose names are
 * gather's outputs ("surface:Ci", "ray:length", ...: the value must be a
 * variable of the output's type) or the optional parameters of its row
 * (__gather: "maxdist", "bias", "distribution"); lower.c rewrites the
 * statement. */
static void check_gather(Checker *k, Node *n)
{
    static const char *const outputs[] = {
#define X(name, type, shades) name,
        SL_GATHER_OUTPUTS(X)
#undef X
    };
    int row = sl_builtin_find_key(sl_statements[SL_STMT_GATHER].key);
    static const SlType types[5] = {SLT_STRING, SLT_POINT, SLT_VECTOR, SLT_FLOAT, SLT_FLOAT};
    static const char *const names[5] = {"category", "position", "direction", "cone angle",
                                         "sample count"};
    Node *role[5] = {NULL, NULL, NULL, NULL, NULL};
    GatherPair pairs[GATHER_MAX_PAIRS];
    int npairs = 0, nargs = 0, bad = 0;
    for (Node *a = n->list; a; a = a->next, nargs++) {
        Node *next = a->next;
        a = check_expr(k, a, SLT_VOID);
        a->next = next;
        bad |= a->type == T_ERR;
        if (nargs < 5) {
            char what[64];
            snprintf(what, sizeof what, "the %s of 'gather'", names[nargs]);
            role[nargs] = check_convert(k, a, types[nargs], what);
            bad |= role[nargs]->type == T_ERR;
            continue;
        }
        if ((nargs - 5) % 2 == 0) {
            if (a->kind != ND_STR) {
                if (a->type != T_ERR)
                    check_err(k, &a->loc, "'gather' expects a parameter name (a string literal) here");
                bad = 1;
            } else if (npairs == GATHER_MAX_PAIRS) {
                check_err(k, &a->loc, "'gather' takes at most %d parameters", GATHER_MAX_PAIRS);
                bad = 1;
            } else {
                pairs[npairs].name = a->str;
                pairs[npairs].name_node = a;
                pairs[npairs++].value = NULL;
            }
            continue;
        }
        if (npairs == 0 || pairs[npairs - 1].value || a->type == T_ERR)
            continue;
        GatherPair *g = &pairs[npairs - 1];
        g->value = a;
        SlType out = gather_output_type(g->name);
        if (out != SLT_COUNT) {
            char what[96];
            snprintf(what, sizeof what, "the output of \"%s\"", g->name);
            if (!check_output_arg(k, a, what, 0))
                bad = 1;
            else if (a->type != out) {
                check_err(k, &a->loc, "'gather' output \"%s\" is %s, but '%s' is %s", g->name,
                    sl_type_name(out), a->var ? a->var->name : "it", tn(a->type));
                bad = 1;
            }
        } else if (sl_builtin_option(row, g->name) != SLT_COUNT) {
            g->value = check_option_value(k, "gather", row, g->name_node, a);
            bad |= g->value->type == T_ERR;
        } else {
            check_unknown_option(k, "gather", row, g->name_node, outputs, SL_GATHER_NOUTPUTS);
            bad = 1;
        }
    }
    if (nargs < 5 && !bad) {
        check_err(k, &n->loc, "'gather' takes (category, P, dir, angle, samples, ...), not %d argument%s",
            nargs, nargs == 1 ? "" : "s");
        bad = 1;
    }
    if (npairs && !pairs[npairs - 1].value && !bad) {
        check_err(k, &pairs[npairs - 1].name_node->loc, "'gather' parameter \"%s\" has no value",
            pairs[npairs - 1].name);
        bad = 1;
    }
    k->loops++;
    push_scope(k);
    check_stmt(k, n->a);
    pop_scope(k);
    if (n->b) {
        push_scope(k);
        check_stmt(k, n->b);
        pop_scope(k);
    }
    k->loops--;
    if (!bad)
        lower_gather(k->c, n, role, pairs, npairs);
}

static void check_stmt(Checker *k, Node *n)
{
    switch (n->kind) {
    case ND_BLOCK:
        push_scope(k);
        for (Node *s = n->list; s; s = s->next)
            check_stmt(k, s);
        pop_scope(k);
        break;
    case ND_DECL:
        if (n->is_extern)
            check_extern(k, n);
        else
            check_decl(k, n);
        break;
    case ND_FUNC:
        check_nested(k, n);
        break;
    case ND_LIGHTLOOP:
        if (sl_statement_lookup(n->str) == SL_STMT_GATHER)
            check_gather(k, n);
        else
            check_light(k, n);
        break;
    case ND_IF:
        n->a = check_cond(k, n->a);
        check_stmt(k, n->b);
        if (n->c)
            check_stmt(k, n->c);
        break;
    case ND_WHILE:
        n->a = check_cond(k, n->a);
        k->loops++;
        check_stmt(k, n->b);
        k->loops--;
        break;
    case ND_FOR:
        if (n->a)
            n->a = check_expr(k, n->a, SLT_VOID);
        if (n->b)
            n->b = check_cond(k, n->b);
        if (n->c)
            n->c = check_expr(k, n->c, SLT_VOID);
        k->loops++;
        check_stmt(k, n->d);
        k->loops--;
        break;
    case ND_RETURN:
        if (n->a)
            n->a = check_expr(k, n->a, k->fn->ret);
        if (k->fn->is_shader || k->fn->ret == SLT_VOID) {
            if (n->a)
                check_err(k, &n->loc, "'%s' cannot return a value", k->fn->name);
        } else if (!n->a) {
            check_err(k, &n->loc, "'%s' must return a '%s'", k->fn->name, tn(k->fn->ret));
        } else {
            n->a = check_convert(k, n->a, k->fn->ret, "the return value");
        }
        break;
    case ND_BREAK:
    case ND_CONTINUE:
        if (!k->loops)
            check_err(k, &n->loc, "'%s' outside a loop", n->kind == ND_BREAK ? "break" : "continue");
        else if (n->num > k->loops)
            check_err(k, &n->loc, "'%s %g' is inside only %d loop%s",
                n->kind == ND_BREAK ? "break" : "continue", n->num, k->loops,
                k->loops == 1 ? "" : "s");
        break;
    case ND_EXPR:
        n->a = check_expr(k, n->a, SLT_VOID);
        break;
    case ND_EMPTY:
        break;
    default:
        check_err(k, &n->loc, "internal: unexpected %s node in a statement", ast_node_name(n->kind));
        break;
    }
}

/* Parameter Vars of f, in order; defaults are checked with the body. */
static void declare_params(Checker *k, Func *f)
{
    int n = 0;
    for (Node *d = f->params; d; d = d->next)
        for (Node *v = d->list; v; v = v->next)
            n++;
    f->pvars = sl_arena_alloc(&k->c->arena, sizeof *f->pvars * (size_t)(n ? n : 1));
    f->npvars = n;
    int i = 0;
    for (Node *d = f->params; d; d = d->next)
        for (Node *v = d->list; v; v = v->next) {
            Var *pv = sl_arena_alloc(&k->c->arena, sizeof *pv);
            pv->name = v->str;
            pv->type = d->ctype;
            pv->decl = d->decl != DS_NONE ? d->decl : f->is_shader ? DS_UNIFORM : DS_NONE;
            pv->global = -1;
            pv->is_param = 1;
            pv->is_output = d->is_output;
            pv->arraylen = v->arraylen;
            pv->loc = v->loc;
            pv->reg = -1;
            v->var = pv;
            f->pvars[i++] = pv;
        }
}

static void declare_params(Checker *k, Func *f);

/* extern names: variables of the enclosing functions (inside a nested
 * function) or globals, made visible in this scope. */
static void check_extern(Checker *k, Node *n)
{
    for (Node *d = n->list; d; d = d->next) {
        Var *v = NULL;
        for (const Scope *s = k->scope; s && !v && k->scope_barrier; s = s->up)
            v = lookup_in(s, d->str);
        if (!v) {
            SlGlobal g = sl_global_lookup(d->str);
            v = g < GL_COUNT ? k->prog->globals[g] : NULL;
        }
        if (!v) {
            check_err(k, &d->loc, "extern '%s' names no variable of an enclosing function", d->str);
            continue;
        }
        if (v->type != n->ctype || v->arraylen) {
            check_err(k, &d->loc, "extern '%s' is declared '%s' but the variable is '%s%s'", d->str,
                tn(n->ctype), tn(v->type), v->arraylen ? "[]" : "");
            if (v->global < 0)
                diag_note(&k->c->diag, &v->loc, "'%s' is declared here", d->str);
            continue;
        }
        d->var = v;
        scope_add(k, v);
    }
}

static void check_func(Checker *k, Func *f);

/* A function defined inside another: its name is visible from here to
 * the end of the enclosing block; its body sees the enclosing variables
 * only through extern. */
static void check_nested(Checker *k, Node *n)
{
    Func *f = n->func;
    declare_params(k, f);
    Sym *y = sl_arena_alloc(&k->c->arena, sizeof *y);
    y->func = f;
    y->next = k->scope->funcs;
    k->scope->funcs = y;
    Func *fn = k->fn;
    Scope *scope = k->scope;
    const Node *light = k->light;
    int loops = k->loops, barrier = k->scope_barrier;
    k->scope_barrier = 1;
    k->light = NULL;   /* the body is checked for where it is inlined (uv.c) */
    check_func(k, f);
    k->fn = fn;
    k->scope = scope;
    k->light = light;
    k->loops = loops;
    k->scope_barrier = barrier;
}

/* Does statement n contain a return (at any depth, not counting nested
 * function definitions)? */
static int has_return(const Node *n)
{
    if (!n || n->kind == ND_FUNC)
        return 0;
    if (n->kind == ND_RETURN)
        return 1;
    if (has_return(n->b) || has_return(n->c) || has_return(n->d))
        return 1;
    for (const Node *s = n->list; s; s = s->next)
        if (has_return(s))
            return 1;
    return 0;
}

static void check_func(Checker *k, Func *f)
{
    k->fn = f;
    k->loops = 0;
    if (!k->scope_barrier)
        k->scope = NULL;
    push_scope(k);
    k->scope->barrier = k->scope_barrier;
    for (Node *d = f->params; d; d = d->next) {
        int ok = type_ok(k, d->ctype, &d->loc);
        for (Node *v = d->list; v; v = v->next) {
            if (v->arraylen < 0 && f->is_shader)
                v->var->arraylen = v->arraylen = init_length(v->a);
            if (v->arraylen < 0 && f->is_shader) {
                check_err(k, &v->loc, "shader parameter '%s' needs an array length (or a default "
                          "'{...}' that gives it)", v->str);
                v->var->arraylen = v->arraylen = 1;
                v->a = NULL;
            }
            if (v->a) {
                if (!f->is_shader) {
                    check_err(k, &v->a->loc, "a function parameter cannot have a default value");
                } else {
                    char what[160];
                    snprintf(what, sizeof what, "the default of '%s'", v->str);
                    v->a = check_init(k, v->a, d->ctype, v->arraylen, ok, what);
                }
            }
            Var *old = lookup_in(k->scope, v->str);
            if (old) {
                check_err(k, &v->loc, "redeclaration of parameter '%s'", v->str);
                diag_note(&k->c->diag, &old->loc, "'%s' was declared here", v->str);
            }
            scope_add(k, v->var);
        }
    }
    check_stmt(k, f->body);
    if (!f->is_shader && f->ret != SLT_VOID && !has_return(f->body))
        check_err(k, &f->loc, "'%s' returns a '%s' but has no return statement", f->name, tn(f->ret));
    pop_scope(k);
}

int check_program(Slc *c, Program *prog)
{
    int before = c->diag.nerrors;
    Checker k = {c, prog, NULL, NULL, 0, 0, 0, NULL, 0};
    for (int g = 0; g < GL_COUNT; g++) {
        Var *v = sl_arena_alloc(&c->arena, sizeof *v);
        v->name = sl_global_name((SlGlobal)g);
        v->type = sl_global_type((SlGlobal)g);
        v->varying = sl_global_storage((SlGlobal)g) == SLS_VARYING;
        v->decl = v->varying ? DS_VARYING : DS_UNIFORM;
        v->global = g;
        v->reg = -1;
        prog->globals[g] = v;
    }
    for (Func *f = prog->funcs; f; f = f->next)
        declare_params(&k, f);
    /* functions may share a name when their parameters or results differ
     * (RISpec 3.2 14.2); shaders may not */
    for (Func *f = prog->funcs; f; f = f->next)
        for (Func *g = prog->funcs; g != f; g = g->next)
            if (!strcmp(g->name, f->name) && (f->is_shader || g->is_shader || check_same_signature(f, g))) {
                check_err(&k, &f->loc, "redefinition of '%s'", f->name);
                diag_note(&c->diag, &g->loc, "'%s' was first defined here", g->name);
                break;
            }
    for (Func *f = prog->funcs; f; f = f->next)
        check_func(&k, f);
    check_warnings(c, prog);
    return c->diag.nerrors - before;
}

