/* check.c: names, types and overloads of a parsed program.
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
 * it converts silently to anything so one mistake gives one message. */
#include <string.h>
#include "ast.h"

#define T_ERR SLT_COUNT

typedef struct Sym Sym;
struct Sym {
    Sym *next;
    Var *var;
};

typedef struct Scope Scope;
struct Scope {
    Scope *up;
    Sym *syms;
};

typedef struct {
    Slc *c;
    Program *prog;
    Scope *scope;
    Func *fn;
    int loops;
} Checker;

static Node *check_expr(Checker *k, Node *n, SlType want);
static void check_stmt(Checker *k, Node *n);

static int is_triple(SlType t) { return t < SLT_COUNT && sl_type_kind(t) == SLK_TRIPLE; }
static int is_spatial(SlType t) { return t == SLT_POINT || t == SLT_VECTOR || t == SLT_NORMAL; }
static const char *tn(SlType t) { return t == T_ERR ? "<error>" : sl_type_name(t); }

__attribute__((format(printf, 3, 4)))
static void err(Checker *k, const SrcLoc *loc, const char *fmt, ...)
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

static Var *lookup_in(const Scope *s, const char *name)
{
    for (const Sym *y = s->syms; y; y = y->next)
        if (!strcmp(y->var->name, name))
            return y->var;
    return NULL;
}

static Var *lookup(Checker *k, const char *name)
{
    for (const Scope *s = k->scope; s; s = s->up) {
        Var *v = lookup_in(s, name);
        if (v)
            return v;
    }
    SlGlobal g = sl_global_lookup(name);
    return g < GL_COUNT ? k->prog->globals[g] : NULL;
}

static Var *declare(Checker *k, const char *name, SlType type, DeclStorage ds, const SrcLoc *loc)
{
    Var *old = lookup_in(k->scope, name);
    if (old) {
        err(k, loc, "redeclaration of '%s'", name);
        diag_note(&k->c->diag, &old->loc, "'%s' was declared here", name);
    }
    Var *v = sl_arena_alloc(&k->c->arena, sizeof *v);
    v->name = name;
    v->type = type;
    v->decl = ds;
    v->global = -1;
    v->loc = *loc;
    v->reg = -1;
    Sym *y = sl_arena_alloc(&k->c->arena, sizeof *y);
    y->var = v;
    y->next = k->scope->syms;
    k->scope->syms = y;
    return v;
}

/* ---- conversions ---- */

/* Cost of passing `from` where `to` is wanted implicitly, -1 if impossible. */
static int conv_cost(SlType from, SlType to, int output)
{
    if (from == T_ERR || from == to)
        return 0;
    if (from == SLT_FLOAT && is_triple(to) && !output)
        return 1;
    if (is_spatial(from) && is_spatial(to))
        return 2;
    return -1;
}

static Node *make_cast(Checker *k, Node *e, SlType to, int implicit)
{
    Node *c = sl_arena_alloc(&k->c->arena, sizeof *c);
    c->kind = ND_CAST;
    c->loc = e->loc;
    c->ctype = to;
    c->type = to;
    c->a = e;
    c->row = -1;
    c->implicit = implicit;
    c->height = e->height + 1;
    return c;
}

/* e converted implicitly to `to`; an error naming `what` when impossible. */
static Node *convert(Checker *k, Node *e, SlType to, const char *what)
{
    if (e->type == to || e->type == T_ERR || to == T_ERR)
        return e;
    if (conv_cost(e->type, to, 0) < 0) {
        if (is_triple(e->type) && is_triple(to))
            err(k, &e->loc, "cannot convert '%s' to '%s' in %s without a cast (write '(%s ...)')",
                tn(e->type), tn(to), what, tn(to));
        else
            err(k, &e->loc, "cannot convert '%s' to '%s' in %s", tn(e->type), tn(to), what);
        e->type = T_ERR;
        return e;
    }
    return make_cast(k, e, to, 1);
}

/* ---- expressions ---- */

/* Globals a shader type may write beyond those a surface may
 * (stdlib/globals.h): a displacement moves P and N, a light sets its
 * colour, opacity and direction. */
static const struct { SlShaderType type; SlGlobal g; } extra_writable[] = {
    {SL_DISPLACEMENT, GL_P}, {SL_DISPLACEMENT, GL_N},
    {SL_LIGHT, GL_Cl}, {SL_LIGHT, GL_Ol}, {SL_LIGHT, GL_L},
    {SL_VOLUME, GL_Ci}, {SL_VOLUME, GL_Oi},
};

static int writable(const Checker *k, const Var *v)
{
    if (v->global < 0 || sl_global_writable((SlGlobal)v->global))
        return 1;
    if (!k->fn || !k->fn->is_shader)
        return 0;
    for (size_t i = 0; i < sizeof extra_writable / sizeof *extra_writable; i++)
        if (extra_writable[i].type == k->fn->stype && (int)extra_writable[i].g == v->global)
            return 1;
    return 0;
}

/* An expression a value can be stored into; reports when it is not. */
static int check_lvalue(Checker *k, const Node *e, const char *what)
{
    if (e->type == T_ERR)
        return 0;
    if (e->kind != ND_IDENT || !e->var) {
        err(k, &e->loc, "%s is not assignable (it must be a variable)", what);
        return 0;
    }
    if (!writable(k, e->var)) {
        err(k, &e->loc, "cannot assign to read-only global '%s'", e->var->name);
        return 0;
    }
    return 1;
}

/* Operand classes for the operator rules. */
typedef enum { C_FLOAT, C_SPATIAL, C_COLOR, C_STRING, C_OTHER } OpClass;

static OpClass op_class(SlType t)
{
    if (t == SLT_FLOAT)
        return C_FLOAT;
    if (is_spatial(t))
        return C_SPATIAL;
    if (t == SLT_COLOR)
        return C_COLOR;
    if (t == SLT_STRING)
        return C_STRING;
    return C_OTHER;
}

static SlType binary_type(Checker *k, Node *n)
{
    SlType l = n->a->type, r = n->b->type;
    if (l == T_ERR || r == T_ERR)
        return T_ERR;
    OpClass cl = op_class(l), cr = op_class(r);
    int triples = (cl == C_SPATIAL || cl == C_COLOR) && (cr == C_SPATIAL || cr == C_COLOR);
    int same_family = triples && (cl == cr);
    switch (n->op) {
    case AOP_ADD:
    case AOP_SUB:
    case AOP_MUL:
    case AOP_DIV:
        if (cl == C_FLOAT && cr == C_FLOAT)
            return SLT_FLOAT;
        if (same_family) {
            if (n->op == AOP_SUB && l == SLT_POINT && r == SLT_POINT)
                return SLT_VECTOR;
            if (r != l)
                n->b = make_cast(k, n->b, l, 1);
            return l;
        }
        if (triples)
            break;
        if ((cl == C_SPATIAL || cl == C_COLOR) && cr == C_FLOAT)
            return l;   /* triple op float: mul.tf / div.tf, or promote for + - */
        if (cl == C_FLOAT && (cr == C_SPATIAL || cr == C_COLOR))
            return r;
        break;
    case AOP_DOT:
        if (same_family)
            return SLT_FLOAT;
        break;
    case AOP_CROSS:
        if (cl == C_SPATIAL && cr == C_SPATIAL)
            return SLT_VECTOR;
        break;
    case AOP_LT:
    case AOP_GT:
    case AOP_LE:
    case AOP_GE:
        if (cl == C_FLOAT && cr == C_FLOAT)
            return SLT_FLOAT;
        break;
    case AOP_EQ:
    case AOP_NE:
        if ((cl == C_FLOAT && cr == C_FLOAT) || (cl == C_STRING && cr == C_STRING))
            return SLT_FLOAT;
        if (same_family) {
            if (r != l)
                n->b = make_cast(k, n->b, l, 1);
            return SLT_FLOAT;
        }
        if (cl == C_FLOAT && (cr == C_SPATIAL || cr == C_COLOR)) {
            n->a = make_cast(k, n->a, r, 1);
            return SLT_FLOAT;
        }
        if (cr == C_FLOAT && (cl == C_SPATIAL || cl == C_COLOR)) {
            n->b = make_cast(k, n->b, l, 1);
            return SLT_FLOAT;
        }
        break;
    case AOP_AND:
    case AOP_OR:
        if (cl == C_FLOAT && cr == C_FLOAT)
            return SLT_FLOAT;
        break;
    default:
        break;
    }
    err(k, &n->loc, "invalid operands to '%s' ('%s' and '%s')", ast_op_spelling(n->op), tn(l), tn(r));
    return T_ERR;
}

/* Expressions used as if/loop conditions. */
static Node *check_cond(Checker *k, Node *n)
{
    n = check_expr(k, n, SLT_FLOAT);
    if (n->type != SLT_FLOAT && n->type != T_ERR) {
        err(k, &n->loc, "a condition must be a float or a comparison, not '%s'", tn(n->type));
        n->type = T_ERR;
    }
    return n;
}

static Func *find_func(Checker *k, const char *name)
{
    for (Func *f = k->prog->funcs; f; f = f->next)
        if (!strcmp(f->name, name))
            return f;
    return NULL;
}

static void describe_args(const Node *args, char *buf, size_t len)
{
    size_t at = 0;
    buf[0] = 0;
    for (const Node *a = args; a && at + 1 < len; a = a->next)
        at += (size_t)snprintf(buf + at, len - at, "%s%s", at ? ", " : "", tn(a->type));
}

static Node *check_user_call(Checker *k, Node *n, Func *f)
{
    n->func = f;
    n->type = f->ret;
    if (f->is_shader) {
        err(k, &n->loc, "'%s' is a shader and cannot be called", f->name);
        n->type = T_ERR;
        return n;
    }
    int nargs = 0;
    for (Node *a = n->list; a; a = a->next)
        nargs++;
    if (nargs != f->npvars) {
        err(k, &n->loc, "'%s' takes %d argument%s, not %d", f->name, f->npvars,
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
        if (pv->is_output) {
            if (check_lvalue(k, a, what) && conv_cost(a->type, pv->type, 1) < 0)
                err(k, &a->loc, "%s is an output '%s' and cannot take a '%s' variable", what,
                    tn(pv->type), tn(a->type));
        } else {
            Node *next = a->next;
            a = convert(k, a, pv->type, what);
            a->next = next;
            *link = a;
        }
        link = &a->next;
    }
    return n;
}

static Node *check_builtin_call(Checker *k, Node *n, SlType want)
{
    int nargs = 0, known = 0;
    for (Node *a = n->list; a; a = a->next)
        nargs++;
    int best = -1, bestcost = 0;
    SlSignature sig;
    for (int row = 0; row < sl_builtin_count; row++) {
        if (strcmp(sl_builtins[row].name, n->str) != 0)
            continue;
        known = 1;
        if (sl_builtin_signature(row, &sig) != 0)
            continue;
        if (nargs < sig.nargs || (nargs > sig.nargs && !sig.variadic))
            continue;
        int cost = 0, i = 0;
        for (Node *a = n->list; a && i < sig.nargs && cost >= 0; a = a->next, i++) {
            int c = conv_cost(a->type, sig.args[i], sig.is_output[i]);
            cost = c < 0 ? -1 : cost + c;
        }
        if (cost < 0)
            continue;
        if (best >= 0 && cost == bestcost && want != SLT_VOID) {
            /* a tie: prefer the row whose return type the context wants */
            SlSignature bs;
            sl_builtin_signature(best, &bs);
            int cur = bs.ret == want ? 0 : conv_cost(bs.ret, want, 0) >= 0 ? 1 : 2;
            int cand = sig.ret == want ? 0 : conv_cost(sig.ret, want, 0) >= 0 ? 1 : 2;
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
        describe_args(n->list, buf, sizeof buf);
        if (!known)
            err(k, &n->loc, "unknown function '%s'", n->str);
        else
            err(k, &n->loc, "no version of '%s' takes (%s)", n->str, buf);
        n->type = T_ERR;
        return n;
    }
    sl_builtin_signature(best, &sig);
    n->row = best;
    n->type = sig.ret;
    Node **link = &n->list;
    for (int i = 0; *link; i++) {
        Node *a = *link;
        char what[160];
        snprintf(what, sizeof what, "argument %d of '%s'", i + 1, n->str);
        if (i < sig.nargs && sig.is_output[i]) {
            check_lvalue(k, a, what);
        } else if (i < sig.nargs) {
            Node *next = a->next;
            a = convert(k, a, sig.args[i], what);
            a->next = next;
            *link = a;
        }
        link = &a->next;
    }
    return n;
}

static Node *check_call(Checker *k, Node *n, SlType want)
{
    int bad = 0;
    Node **link = &n->list;
    while (*link) {
        Node *next = (*link)->next;
        *link = check_expr(k, *link, SLT_VOID);
        (*link)->next = next;
        bad |= (*link)->type == T_ERR;
        link = &(*link)->next;
    }
    Func *f = find_func(k, n->str);
    if (f)
        return check_user_call(k, n, f);
    Node *r = check_builtin_call(k, n, want);
    if (bad)
        r->type = T_ERR;
    return r;
}

/* Explicit cast (ctype) a, also the one-value constructors point(0). */
static Node *check_cast(Checker *k, Node *n)
{
    SlType to = n->ctype, from;
    n->a = check_expr(k, n->a, to);
    from = n->a->type;
    n->type = to;
    if (to == SLT_MATRIX) {
        err(k, &n->loc, "'matrix' is not supported yet");
        n->type = T_ERR;
    } else if (from == T_ERR || from == to) {
        /* nothing to do */
    } else if (from == SLT_FLOAT && is_triple(to)) {
        /* promote */
    } else if (is_triple(from) && is_triple(to)) {
        /* free */
    } else {
        err(k, &n->loc, "cannot cast '%s' to '%s'", tn(from), tn(to));
        n->type = T_ERR;
    }
    return n;
}

static Node *check_ctor(Checker *k, Node *n)
{
    n->type = n->ctype;
    if (!is_triple(n->ctype)) {
        err(k, &n->loc, "'%s' cannot be built from components", tn(n->ctype));
        n->type = T_ERR;
        return n;
    }
    if (n->str) {
        err(k, &n->loc, "coordinate-system transforms ('%s \"%s\" (...)') are not supported yet",
            tn(n->ctype), n->str);
        n->type = T_ERR;
        return n;
    }
    Node **link = &n->list;
    int i = 0;
    while (*link) {
        Node *next = (*link)->next;
        Node *a = check_expr(k, *link, SLT_FLOAT);
        char what[64];
        snprintf(what, sizeof what, "component %d of a %s", ++i, tn(n->ctype));
        a = convert(k, a, SLT_FLOAT, what);
        a->next = next;
        *link = a;
        link = &a->next;
    }
    return n;
}

static Node *check_assign(Checker *k, Node *n)
{
    n->a = check_expr(k, n->a, SLT_VOID);
    SlType lt = n->a->type;
    int ok = check_lvalue(k, n->a, "the left side of the assignment");
    if (n->op != AOP_SET) {
        static const AstOp base[] = {[AOP_ADDSET] = AOP_ADD, [AOP_SUBSET] = AOP_SUB,
                                     [AOP_MULSET] = AOP_MUL, [AOP_DIVSET] = AOP_DIV};
        n->b = check_expr(k, n->b, lt);
        Node *ref = sl_arena_alloc(&k->c->arena, sizeof *ref);
        *ref = *n->a;
        Node *bin = sl_arena_alloc(&k->c->arena, sizeof *bin);
        bin->kind = ND_BINARY;
        bin->loc = n->loc;
        bin->op = base[n->op];
        bin->a = ref;
        bin->b = n->b;
        bin->row = -1;
        bin->height = n->b->height + 1;
        bin->type = binary_type(k, bin);
        n->b = bin;
        n->op = AOP_SET;
    } else {
        n->b = check_expr(k, n->b, lt);
    }
    int before = k->c->diag.nerrors;
    n->b = convert(k, n->b, lt, "assignment");
    if (k->c->diag.nerrors != before && n->a->var && n->a->var->global < 0)
        diag_note(&k->c->diag, &n->a->var->loc, "'%s' is declared as '%s' here", n->a->var->name,
                  tn(lt));
    n->type = ok ? lt : T_ERR;
    return n;
}

/* Check n; returns the node that replaces it (conversions may wrap it). */
static Node *check_expr(Checker *k, Node *n, SlType want)
{
    switch (n->kind) {
    case ND_NUM:
        n->type = SLT_FLOAT;
        break;
    case ND_STR:
        n->type = SLT_STRING;
        break;
    case ND_IDENT:
        n->var = lookup(k, n->str);
        if (n->var) {
            n->type = n->var->type;
        } else if (!strcmp(n->str, "PI")) {
            n->kind = ND_NUM;
            n->num = 3.14159265358979323846;
            n->type = SLT_FLOAT;
        } else {
            err(k, &n->loc, "unknown identifier '%s'", n->str);
            n->type = T_ERR;
        }
        break;
    case ND_UNARY:
        n->a = check_expr(k, n->a, want);
        n->type = n->a->type;
        if (n->type == T_ERR)
            break;
        if (n->op == AOP_NOT ? n->type != SLT_FLOAT
                             : n->type != SLT_FLOAT && !is_triple(n->type)) {
            err(k, &n->loc, "invalid operand to '%s' ('%s')", ast_op_spelling(n->op), tn(n->type));
            n->type = T_ERR;
        }
        break;
    case ND_BINARY:
        n->a = check_expr(k, n->a, SLT_VOID);
        n->b = check_expr(k, n->b, SLT_VOID);
        n->type = binary_type(k, n);
        break;
    case ND_ASSIGN:
        return check_assign(k, n);
    case ND_COND: {
        n->a = check_cond(k, n->a);
        n->b = check_expr(k, n->b, want);
        n->c = check_expr(k, n->c, want);
        SlType x = n->b->type, y = n->c->type;
        if (x == T_ERR || y == T_ERR) {
            n->type = T_ERR;
        } else if (x == y) {
            n->type = x;
        } else if (conv_cost(y, x, 0) >= 0) {
            n->type = x;
            n->c = convert(k, n->c, x, "'?:'");
        } else if (conv_cost(x, y, 0) >= 0) {
            n->type = y;
            n->b = convert(k, n->b, y, "'?:'");
        } else {
            err(k, &n->loc, "the branches of '?:' have different types ('%s' and '%s')", tn(x), tn(y));
            n->type = T_ERR;
        }
        break;
    }
    case ND_CALL:
        return check_call(k, n, want);
    case ND_CAST:
        return check_cast(k, n);
    case ND_CTOR:
        if (n->list && !n->list->next && !n->str) {
            n->kind = ND_CAST;
            n->a = n->list;
            n->list = NULL;
            return check_cast(k, n);
        }
        return check_ctor(k, n);
    default:
        err(k, &n->loc, "internal: unexpected %s node in an expression", ast_node_name(n->kind));
        n->type = T_ERR;
        break;
    }
    return n;
}

/* ---- statements ---- */

static int type_ok(Checker *k, SlType t, const SrcLoc *loc)
{
    if (t == SLT_MATRIX) {
        err(k, loc, "'matrix' is not supported yet");
        return 0;
    }
    if (t == SLT_VOID) {
        err(k, loc, "a variable cannot have type 'void'");
        return 0;
    }
    return 1;
}

static void check_decl(Checker *k, Node *n)
{
    int ok = type_ok(k, n->ctype, &n->loc);
    for (Node *d = n->list; d; d = d->next) {
        if (d->a) {
            char what[160];
            snprintf(what, sizeof what, "the initialisation of '%s'", d->str);
            d->a = check_expr(k, d->a, n->ctype);
            d->a = convert(k, d->a, ok ? n->ctype : T_ERR, what);
        }
        d->var = declare(k, d->str, n->ctype, n->decl, &d->loc);
    }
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
        check_decl(k, n);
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
                err(k, &n->loc, "'%s' cannot return a value", k->fn->name);
        } else if (!n->a) {
            err(k, &n->loc, "'%s' must return a '%s'", k->fn->name, tn(k->fn->ret));
        } else {
            n->a = convert(k, n->a, k->fn->ret, "the return value");
        }
        break;
    case ND_BREAK:
    case ND_CONTINUE:
        if (!k->loops)
            err(k, &n->loc, "'%s' outside a loop", n->kind == ND_BREAK ? "break" : "continue");
        break;
    case ND_EXPR:
        n->a = check_expr(k, n->a, SLT_VOID);
        break;
    case ND_EMPTY:
        break;
    default:
        err(k, &n->loc, "internal: unexpected %s node in a statement", ast_node_name(n->kind));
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
            pv->loc = v->loc;
            pv->reg = -1;
            v->var = pv;
            f->pvars[i++] = pv;
        }
}

static void check_func(Checker *k, Func *f)
{
    k->fn = f;
    k->loops = 0;
    k->scope = NULL;
    push_scope(k);
    for (Node *d = f->params; d; d = d->next) {
        int ok = type_ok(k, d->ctype, &d->loc);
        for (Node *v = d->list; v; v = v->next) {
            if (v->a) {
                if (!f->is_shader) {
                    err(k, &v->a->loc, "a function parameter cannot have a default value");
                } else {
                    char what[160];
                    snprintf(what, sizeof what, "the default of '%s'", v->str);
                    v->a = check_expr(k, v->a, d->ctype);
                    v->a = convert(k, v->a, ok ? d->ctype : T_ERR, what);
                }
            }
            Var *old = lookup_in(k->scope, v->str);
            if (old) {
                err(k, &v->loc, "redeclaration of parameter '%s'", v->str);
                diag_note(&k->c->diag, &old->loc, "'%s' was declared here", v->str);
            }
            Sym *y = sl_arena_alloc(&k->c->arena, sizeof *y);
            y->var = v->var;
            y->next = k->scope->syms;
            k->scope->syms = y;
        }
    }
    check_stmt(k, f->body);
    pop_scope(k);
}

int check_program(Slc *c, Program *prog)
{
    int before = c->diag.nerrors;
    Checker k = {c, prog, NULL, NULL, 0};
    for (int g = 0; g < GL_COUNT; g++) {
        Var *v = sl_arena_alloc(&c->arena, sizeof *v);
        v->name = sl_global_name((SlGlobal)g);
        v->type = sl_global_type((SlGlobal)g);
        v->decl = DS_VARYING;
        v->global = g;
        v->varying = 1;
        v->reg = -1;
        prog->globals[g] = v;
    }
    for (Func *f = prog->funcs; f; f = f->next) {
        for (Func *g = prog->funcs; g != f; g = g->next)
            if (!strcmp(g->name, f->name)) {
                err(&k, &f->loc, "redefinition of '%s'", f->name);
                diag_note(&c->diag, &g->loc, "'%s' was first defined here", g->name);
                break;
            }
        declare_params(&k, f);
    }
    for (Func *f = prog->funcs; f; f = f->next)
        check_func(&k, f);
    return c->diag.nerrors - before;
}
