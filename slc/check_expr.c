/* check_expr.c: the types of expressions. Conversions (one rule,
 * check_conv_cost), assignability, arrays and their initialisers, the
 * operators by operand class, casts, the triple and matrix constructors
 * (lowered to transform/ctransform and the __matrix rows), and the
 * argument preparation of calls (arraylength, a texture map's [channel],
 * whole arrays spread to their elements) before overload.c picks the
 * function or builtin row. */
#include <string.h>
#include "../vm/opcodes.h"
#include "check.h"

/* ---- conversions ---- */

/* Cost of passing `from` where `to` is wanted implicitly, -1 if impossible. */
int check_conv_cost(SlType from, SlType to, int output)
{
    if (from == T_ERR || from == to)
        return 0;
    if (from == SLT_FLOAT && (is_triple(to) || to == SLT_MATRIX) && !output)
        return 1;
    if (is_spatial(from) && is_spatial(to))
        return 2;
    return -1;
}

/* A tuple-typed expression (Node.tuple) takes triple type `to`: the
 * tuples in it and the operators over them, and floats promoted to meet
 * them. */
static void retype_tuple(Node *n, SlType to)
{
    if (n->kind == ND_CAST && n->implicit && n->a->type == SLT_FLOAT && is_triple(n->type)) {
        n->ctype = n->type = to;
        return;
    }
    if (!n->tuple || !is_triple(n->type) || n->type == to)
        return;
    n->type = to;
    if (n->kind == ND_CTOR)
        n->ctype = to;
    Node *kids[] = {n->kind == ND_COND ? NULL : n->a, n->b, n->c};
    for (int i = 0; i < 3; i++)
        if (kids[i])
            retype_tuple(kids[i], to);
}

/* The cost of passing argument a where `to` is wanted: a tuple-typed
 * triple goes to any triple type as a float does. */
int check_arg_cost(const Node *a, SlType to, int output)
{
    if (a->tuple && !output && is_triple(a->type) && is_triple(to) && a->type != to)
        return 1;
    return check_conv_cost(a->type, to, output);
}

/* After both operands of n (a binary operator or '?:', operands x and y)
 * are checked: a tuple-typed one meeting a triple that is not takes its
 * type; n is tuple-typed when a tuple decided its triple type alone. */
static void meet_tuples(Node *n, Node *x, Node *y)
{
    int fx = is_triple(x->type) && !x->tuple, fy = is_triple(y->type) && !y->tuple;
    if (x->tuple && fy)
        retype_tuple(x, y->type);
    if (y->tuple && fx)
        retype_tuple(y, x->type);
    n->tuple = (x->tuple || y->tuple) && !fx && !fy;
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
Node *check_convert(Checker *k, Node *e, SlType to, const char *what)
{
    if (e->type == to || e->type == T_ERR || to == T_ERR)
        return e;
    if (e->tuple && is_triple(e->type) && is_triple(to)) {
        retype_tuple(e, to);
        return e;
    }
    if (check_conv_cost(e->type, to, 0) < 0) {
        if (is_triple(e->type) && is_triple(to))
            check_err(k, &e->loc, "cannot convert '%s' to '%s' in %s without a cast (write '(%s ...)')",
                tn(e->type), tn(to), what, tn(to));
        else
            check_err(k, &e->loc, "cannot convert '%s' to '%s' in %s", tn(e->type), tn(to), what);
        e->type = T_ERR;
        return e;
    }
    return make_cast(k, e, to, 1);
}

/* ---- expressions ---- */

/* May the code being checked write v? A global per the shader type's
 * access (stdlib/globals.h); inside a function, any global some shader
 * type may write (uv.c checks it where the function is inlined). */
static int writable(const Checker *k, const Var *v)
{
    if (v->global < 0)
        return 1;
    if (k->fn && k->fn->is_shader)
        return sl_global_access((SlGlobal)v->global, k->fn->stype) == SL_ACCESS_WRITE;
    for (int t = 0; t < SL_SHADERTYPE_COUNT; t++)
        if (sl_global_access((SlGlobal)v->global, (SlShaderType)t) == SL_ACCESS_WRITE)
            return 1;
    return 0;
}

/* Is v one of f's own parameters? */
static int param_of(const Func *f, const Var *v)
{
    for (int i = 0; i < f->npvars; i++)
        if (f->pvars[i] == v)
            return 1;
    return 0;
}

/* An expression a value can be stored into (a variable or an element of
 * an array variable); reports when it is not. */
int check_lvalue(Checker *k, const Node *e, const char *what)
{
    if (e->type == T_ERR)
        return 0;
    if ((e->kind != ND_IDENT && e->kind != ND_INDEX) || !e->var) {
        check_err(k, &e->loc, "%s is not assignable (it must be a variable)", what);
        return 0;
    }
    if (!writable(k, e->var)) {
        check_err(k, &e->loc, "cannot assign to read-only global '%s'", e->var->name);
        return 0;
    }
    if (e->var->is_param && !e->var->is_output && k->fn && !k->fn->is_shader &&
        param_of(k->fn, e->var)) {
        check_err(k, e->kind == ND_INDEX ? &e->a->loc : &e->loc, "parameter '%s' of '%s' is not an "
            "output and cannot be assigned (declare it 'output', or copy it into a local)",
            e->var->name, k->fn->name);
        return 0;
    }
    return 1;
}

/* An output argument: a variable, or (of a builtin) an array element, which
 * the call writes through a temporary. A function's output parameter is
 * bound to a whole variable when the function is inlined. */
int check_output_arg(Checker *k, const Node *e, const char *what, int element_ok)
{
    if (!element_ok && e->kind == ND_INDEX && e->type != T_ERR) {
        check_err(k, &e->loc, "%s is an output; pass a variable, not an array element", what);
        return 0;
    }
    return check_lvalue(k, e, what);
}

/* ---- arrays ---- */

/* The value of a constant index expression, for range checks. */
static int const_index(const Node *n, double *out)
{
    if (n->kind == ND_NUM) {
        *out = n->num;
        return 1;
    }
    if (n->kind == ND_UNARY && n->op == AOP_NEG && const_index(n->a, out)) {
        *out = -*out;
        return 1;
    }
    if (n->kind == ND_CAST && n->type == SLT_FLOAT)
        return const_index(n->a, out);
    return 0;
}

/* An expression that may be a whole array (the next check allows it). */
static Node *check_array_expr(Checker *k, Node *n, SlType want)
{
    k->array_ok = 1;
    return check_expr(k, n, want);
}

static Node *check_call(Checker *k, Node *n, SlType want);

/* Is index n (before it is checked) a component of a triple, as PRMan and
 * Aqsis read `c[1]`: a triple variable indexed once, or an element of an
 * array of triples indexed again? */
static int triple_component(Checker *k, const Node *n)
{
    const Node *base = n->a;
    int element = base->kind == ND_INDEX;
    if (element)
        base = base->a;
    if (base->kind != ND_IDENT)
        return 0;
    const Var *v = check_lookup(k, base->str);
    return v && is_triple(v->type) && (element ? v->arraylen != 0 : v->arraylen == 0);
}

/* The triple and the component index of component n, linked as the first
 * arguments of a comp or setcomp call; NULL (reported) when a constant
 * index lies outside 0 to 2. */
static Node *component_args(Checker *k, Node *n)
{
    double ix;
    if (const_index(n->b, &ix) && (ix < 0 || ix > 2 || ix != (double)(int)ix)) {
        check_err(k, &n->b->loc, "component %g is out of range for a triple (0 to 2)", ix);
        return NULL;
    }
    Node *triple = sl_arena_alloc(&k->c->arena, sizeof *triple);
    Node *index = sl_arena_alloc(&k->c->arena, sizeof *index);
    *triple = *n->a;
    *index = *n->b;
    triple->next = index;
    index->next = NULL;
    return triple;
}

/* n, a component index or an assignment to one, becomes a call of
 * builtin `name` (comp or setcomp) on args. */
static Node *component_call(Checker *k, Node *n, const char *name, Node *args)
{
    if (sl_builtin_next(name, 0) < 0) {
        check_err(k, &n->loc, "a triple's component '[i]' needs the builtin '%s', which this build lacks",
            name);
        n->type = T_ERR;
        return n;
    }
    n->kind = ND_CALL;
    n->str = name;
    n->list = args;
    n->op = AOP_NONE;
    n->a = n->b = NULL;
    n->row = -1;
    n->height++;
    return check_call(k, n, SLT_VOID);
}

static Node *check_index(Checker *k, Node *n)
{
    if (triple_component(k, n)) {
        Node *args = component_args(k, n);
        if (!args) {
            n->type = T_ERR;
            return n;
        }
        return component_call(k, n, "comp", args);
    }
    if (n->a->kind != ND_IDENT) {
        check_err(k, &n->loc, "'[...]' after %s is a texture channel, which only texture, environment "
            "and shadow take", n->a->kind == ND_STR ? "a string" : "an element");
        n->type = T_ERR;
        return n;
    }
    n->a = check_array_expr(k, n->a, SLT_VOID);
    n->b = check_expr(k, n->b, SLT_FLOAT);
    n->b = check_convert(k, n->b, SLT_FLOAT, "an array index");
    n->type = T_ERR;
    if (n->a->type == T_ERR)
        return n;
    Var *v = n->a->var;
    if (!v || !v->arraylen) {
        check_err(k, &n->loc, "'%s' is not an array", n->a->str);
        return n;
    }
    double ix;
    if (v->arraylen > 0 && n->b->type != T_ERR && const_index(n->b, &ix) &&
        (ix < 0 || ix >= v->arraylen || ix != (double)(int)ix)) {
        check_err(k, &n->b->loc, "index %g is out of range for '%s' (0 to %d)", ix, v->name,
            v->arraylen - 1);
        diag_note(&k->c->diag, &v->loc, "'%s' is declared here", v->name);
        return n;
    }
    n->var = v;
    n->type = v->type;
    return n;
}

/* The values of an array of `len` elements of type `ty`: an array of
 * values `{...}` or a whole array of the same type and length. */
static Node *check_array_value(Checker *k, Node *n, SlType ty, int len, const char *what)
{
    if (n->kind == ND_ARRAY) {
        int count = 0;
        Node **link = &n->list;
        while (*link) {
            Node *next = (*link)->next;
            Node *a = check_expr(k, *link, ty);
            a = check_convert(k, a, ty, what);
            a->next = next;
            *link = a;
            link = &a->next;
            count++;
        }
        if (count != len)
            check_err(k, &n->loc, "%s needs %d value%s, not %d", what, len, len == 1 ? "" : "s", count);
        n->type = ty;
        n->arraylen = len;
        return n;
    }
    n = check_array_expr(k, n, ty);
    if (n->type == T_ERR)
        return n;
    if (n->arraylen < 0 || len < 0) {
        check_err(k, &n->loc, "an array parameter declared with '[]' has no fixed length; copy its "
            "elements one by one");
        n->type = T_ERR;
        return n;
    }
    if (n->arraylen != len || n->type != ty) {
        char have[64];
        if (n->arraylen)
            snprintf(have, sizeof have, "'%s[%d]'", tn(n->type), n->arraylen);
        else
            snprintf(have, sizeof have, "'%s'", tn(n->type));
        check_err(k, &n->loc, "%s needs a '%s[%d]', not %s", what, tn(ty), len, have);
        n->type = T_ERR;
    }
    return n;
}

/* The initialiser of a variable or parameter of type ty[len]. */
Node *check_init(Checker *k, Node *init, SlType ty, int len, int ok, const char *what)
{
    if (len)
        return check_array_value(k, init, ok ? ty : T_ERR, len, what);
    if (init->kind == ND_ARRAY) {
        check_err(k, &init->loc, "%s is not an array; '{...}' cannot initialise it", what);
        init->type = T_ERR;
        return init;
    }
    init = check_expr(k, init, ty);
    return check_convert(k, init, ok ? ty : T_ERR, what);
}

/* Operand classes for the operator rules. */
typedef enum { C_FLOAT, C_SPATIAL, C_COLOR, C_STRING, C_MATRIX, C_OTHER } OpClass;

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
    if (t == SLT_MATRIX)
        return C_MATRIX;
    return C_OTHER;
}

/* Operators on matrices: m * m, m * f, f * m, m / m, m / f, f / m, and
 * == != (a float that meets a matrix in ==, != or as the dividend is that
 * float times the identity, so 1/m is the inverse, as RISpec 13.1 says).
 * emit.c lowers them to the matrix rows. */
static SlType matrix_binary_type(Checker *k, Node *n, OpClass cl, OpClass cr)
{
    int mm = cl == C_MATRIX && cr == C_MATRIX;
    int mf = cl == C_MATRIX && cr == C_FLOAT, fm = cl == C_FLOAT && cr == C_MATRIX;
    switch (n->op) {
    case AOP_MUL:
        if (mm || mf || fm)
            return SLT_MATRIX;
        break;
    case AOP_DIV:
        if (fm)
            n->a = make_cast(k, n->a, SLT_MATRIX, 1);
        if (mm || mf || fm)
            return SLT_MATRIX;
        break;
    case AOP_EQ:
    case AOP_NE:
        if (mf)
            n->b = make_cast(k, n->b, SLT_MATRIX, 1);
        if (fm)
            n->a = make_cast(k, n->a, SLT_MATRIX, 1);
        if (mm || mf || fm)
            return SLT_FLOAT;
        break;
    default:
        break;
    }
    check_err(k, &n->loc, "invalid operands to '%s' ('%s' and '%s')", ast_op_spelling(n->op),
        tn(n->a->type), tn(n->b->type));
    return T_ERR;
}

static SlType binary_type(Checker *k, Node *n)
{
    SlType l = n->a->type, r = n->b->type;
    if (l == T_ERR || r == T_ERR)
        return T_ERR;
    OpClass cl = op_class(l), cr = op_class(r);
    if (cl == C_MATRIX || cr == C_MATRIX)
        return matrix_binary_type(k, n, cl, cr);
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
    check_err(k, &n->loc, "invalid operands to '%s' ('%s' and '%s')", ast_op_spelling(n->op), tn(l), tn(r));
    return T_ERR;
}

/* Expressions used as if/loop conditions. */
Node *check_cond(Checker *k, Node *n)
{
    n = check_expr(k, n, SLT_FLOAT);
    if (n->type != SLT_FLOAT && n->type != T_ERR) {
        check_err(k, &n->loc, "a condition must be a float or a comparison, not '%s'", tn(n->type));
        n->type = T_ERR;
    }
    return n;
}

/* arraylength(a): the length of a fixed-length array, a constant. */
static Node *check_arraylength(Checker *k, Node *n)
{
    if (!n->list || n->list->next) {
        check_err(k, &n->loc, "'arraylength' takes one array");
        n->type = T_ERR;
        return n;
    }
    Node *a = check_array_expr(k, n->list, SLT_VOID);
    if (a->type == T_ERR) {
        n->type = T_ERR;
        return n;
    }
    if (!a->arraylen) {
        check_err(k, &a->loc, "'arraylength' needs an array, not a '%s'", tn(a->type));
        n->type = T_ERR;
        return n;
    }
    if (a->arraylen < 0)
        n->var = a->var;   /* known at each call: uv.c puts it in */
    if (a->var)
        a->var->reads++;   /* for the unused-parameter warning */
    n->kind = ND_NUM;
    n->num = a->arraylen;
    n->list = NULL;
    n->type = SLT_FLOAT;
    return n;
}

/* texture("map"[1], ...): the [channel] after a BF_CHANNEL call's map
 * name (a string literal, a string variable or an element of a string
 * array) is taken off the name and returned; NULL when there is none. An
 * index of a string array is its element, a second index the channel. */
static Node *take_channel(Checker *k, Node *n)
{
    Node *a0 = n->list;
    if (!a0 || a0->kind != ND_INDEX)
        return NULL;
    if (!(sl_builtin_name_flags(n->str) & BF_CHANNEL))
        return NULL;
    if (a0->a->kind == ND_IDENT) {
        Var *v = check_lookup(k, a0->a->str);
        if (!v || v->type != SLT_STRING || v->arraylen)
            return NULL;
    }
    Node *channel = a0->b;
    Node *name = a0->a;
    name->next = a0->next;
    n->list = name;
    channel->next = NULL;
    return channel;
}

/* A whole array given to a builtin stands for its elements, in order: the
 * array forms of spline (spline([basis,] x, values[]) is the control-point
 * form) and array outputs (textureinfo(name, "resolution", res[2]),
 * option("Format", f[3]) take one float output per element). No row takes
 * an array itself. */
static void spread_array_args(Checker *k, Node *n)
{
    Node **link = &n->list;
    int pos = 0;
    while (*link) {
        Node *a = *link;
        Var *v = a->kind == ND_IDENT ? check_lookup(k, a->str) : NULL;
        /* an a[] parameter (no length until its function is inlined) can
         * only be a BF_OPEN_ARRAY row's control points: check it as the
         * least spline takes, 4, and let uv.c spread it whole */
        int open = v && v->arraylen < 0 && (sl_builtin_name_flags(n->str) & BF_OPEN_ARRAY) &&
                   !n->spread;
        if (!v || (v->arraylen <= 0 && !open)) {
            link = &a->next;
            pos++;
            continue;
        }
        if (open) {
            n->spread = v;
            n->spread_at = pos;
        }
        int len = open ? 4 : v->arraylen;
        Node *next = a->next;
        pos += len;
        for (int e = 0; e < len; e++) {
            Node *ix = sl_arena_alloc(&k->c->arena, sizeof *ix);
            Node *base = sl_arena_alloc(&k->c->arena, sizeof *base);
            Node *num = sl_arena_alloc(&k->c->arena, sizeof *num);
            *base = *a;
            base->next = NULL;
            num->kind = ND_NUM;
            num->loc = a->loc;
            num->num = e;
            num->row = -1;
            num->height = 1;
            ix->kind = ND_INDEX;
            ix->loc = a->loc;
            ix->a = base;
            ix->b = num;
            ix->row = -1;
            ix->height = 2;
            *link = ix;
            link = &ix->next;
        }
        *link = next;
    }
}

static Node *check_call(Checker *k, Node *n, SlType want)
{
    int bad = 0, i = 0;
    Func *cands[32];
    int nc = check_find_funcs(k, n->str, cands, 32);
    Func *f = nc ? cands[0] : NULL;
    if (!f && !strcmp(n->str, "arraylength"))
        return check_arraylength(k, n);
    Node *channel = f ? NULL : take_channel(k, n);
    if (!f)
        spread_array_args(k, n);
    Node **link = &n->list;
    while (*link) {
        Node *next = (*link)->next;
        for (int c = 0; c < nc; c++)
            if (i < cands[c]->npvars && cands[c]->pvars[i]->arraylen)
                k->array_ok = 1;
        *link = check_expr(k, *link, SLT_VOID);
        (*link)->next = next;
        bad |= (*link)->type == T_ERR;
        link = &(*link)->next;
        i++;
    }
    if (channel) {
        channel = check_expr(k, channel, SLT_FLOAT);
        channel = check_convert(k, channel, SLT_FLOAT, "a channel");
        bad |= channel->type == T_ERR;
    }
    if (f && nc > 1 && !bad) {
        Func *chosen = check_choose_func(n, cands, nc, want);
        if (!chosen) {
            char buf[256];
            check_describe_args(n->list, buf, sizeof buf);
            check_err(k, &n->loc, "no function '%s' takes (%s)", n->str, buf);
            for (int c = 0; c < nc; c++)
                diag_note(&k->c->diag, &cands[c]->loc, "'%s' is defined here", n->str);
            n->type = T_ERR;
            return n;
        }
        f = chosen;
    }
    if (f)
        return check_user_call(k, n, f);
    if ((unsigned)i > VM_CALL_MAX_ARGS) {
        check_err(k, &n->loc, "'%s' is given %d arguments; a call passes at most %u", n->str, i,
                  VM_CALL_MAX_ARGS);
        n->type = T_ERR;
        return n;
    }
    Node *r = check_builtin_call(k, n, want, channel);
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
    if (from == T_ERR || from == to) {
        /* nothing to do */
    } else if (from == SLT_FLOAT && to == SLT_MATRIX) {
        /* the float times the identity */
    } else if (from == SLT_FLOAT && is_triple(to)) {
        /* promote */
    } else if (is_triple(from) && is_triple(to)) {
        /* free */
    } else {
        check_err(k, &n->loc, "cannot cast '%s' to '%s'", tn(from), tn(to));
        n->type = T_ERR;
    }
    return n;
}

static Node *str_node(Checker *k, const Node *at, const char *text)
{
    Node *s = sl_arena_alloc(&k->c->arena, sizeof *s);
    s->kind = ND_STR;
    s->loc = at->loc;
    s->str = text;
    s->row = -1;
    s->height = 1;
    return s;
}

/* `point "world" (x, y, z)`, `color "hsv" (h, s, v)`: the components are
 * in the named space; the value is them brought to "current" (or "rgb"):
 * transform("world", "current", point(x, y, z)), and ctransform,
 * vtransform, ntransform likewise. */
static Node *check_space_ctor(Checker *k, Node *n)
{
    const char *fname = n->ctype == SLT_POINT ? "transform" : n->ctype == SLT_VECTOR ? "vtransform"
                      : n->ctype == SLT_NORMAL ? "ntransform" : "ctransform";
    if (sl_builtin_next(fname, 0) < 0) {
        check_err(k, &n->loc, "'%s \"%s\" (...)' needs the builtin '%s', which this build lacks",
            tn(n->ctype), n->str, fname);
        n->type = T_ERR;
        return n;
    }
    Node *value = sl_arena_alloc(&k->c->arena, sizeof *value);
    *value = *n;
    value->str = NULL;
    value->next = NULL;
    Node *from = str_node(k, n, n->str);
    from->next = str_node(k, n, n->ctype == SLT_COLOR ? "rgb" : "current");
    from->next->next = value;
    n->kind = ND_CALL;
    n->str = fname;
    n->list = from;
    n->height++;
    return check_call(k, n, n->ctype);
}

/* n becomes a call of the (internal) row `key` with the checked args. */
static Node *row_call(Checker *k, Node *n, const char *key, Node *args)
{
    int row = sl_builtin_find_key(key);
    if (row < 0) {
        check_err(k, &n->loc, "'%s' needs the builtin '%s', which this build lacks", tn(n->ctype), key);
        n->type = T_ERR;
        return n;
    }
    SlSignature sig;
    sl_builtin_signature(row, &sig);
    n->kind = ND_CALL;
    n->str = sl_builtins[row].name;
    n->row = row;
    n->list = args;
    n->type = sig.ret;
    n->height++;
    return n;
}

/* `matrix (m00, ..., m33)`, `matrix "space" x` and `matrix "space" (m00,
 * ..., m33)`: the 16 values by rows, or x times the identity; a named
 * space brings the matrix to "current". */
static Node *check_matrix_ctor(Checker *k, Node *n)
{
    int count = 0;
    for (Node *a = n->list; a; a = a->next)
        count++;
    Node *value;
    if (count == 1) {
        value = check_expr(k, n->list, SLT_MATRIX);
        value = check_convert(k, value, SLT_MATRIX, "a matrix constructor");
    } else {
        Node **link = &n->list;
        int i = 0;
        while (*link) {
            Node *next = (*link)->next;
            char what[64];
            snprintf(what, sizeof what, "component %d of a matrix", ++i);
            Node *a = check_convert(k, check_expr(k, *link, SLT_FLOAT), SLT_FLOAT, what);
            a->next = next;
            *link = a;
            link = &a->next;
        }
        value = sl_arena_alloc(&k->c->arena, sizeof *value);
        *value = *n;
        value->next = NULL;
        value = row_call(k, value, "__matrix m(ffffffffffffffff)", n->list);
    }
    for (Node *a = n->list; a; a = a->next)
        if (a->type == T_ERR)
            value->type = T_ERR;
    if (!n->str || value->type == T_ERR) {
        if (value->type == T_ERR)
            n->type = T_ERR;
        return value;
    }
    Node *space = str_node(k, n, n->str);
    space->type = SLT_STRING;
    space->next = value;
    value->next = NULL;
    return row_call(k, n, "__matrix m(sm)", space);
}

static Node *check_ctor(Checker *k, Node *n)
{
    n->type = n->ctype;
    if (n->ctype == SLT_MATRIX)
        return check_matrix_ctor(k, n);
    if (!is_triple(n->ctype)) {
        check_err(k, &n->loc, "'%s' cannot be built from components", tn(n->ctype));
        n->type = T_ERR;
        return n;
    }
    if (n->str)
        return check_space_ctor(k, n);
    Node **link = &n->list;
    int i = 0;
    while (*link) {
        Node *next = (*link)->next;
        Node *a = check_expr(k, *link, SLT_FLOAT);
        char what[64];
        snprintf(what, sizeof what, "component %d of a %s", ++i, tn(n->ctype));
        a = check_convert(k, a, SLT_FLOAT, what);
        a->next = next;
        *link = a;
        link = &a->next;
    }
    return n;
}

/* c[i] op= x on a triple's component: setcomp(c, i, x), or for a compound
 * operator setcomp(c, i, comp(c, i) op x). */
static Node *check_component_assign(Checker *k, Node *n)
{
    static const AstOp base[] = {[AOP_ADDSET] = AOP_ADD, [AOP_SUBSET] = AOP_SUB,
                                 [AOP_MULSET] = AOP_MUL, [AOP_DIVSET] = AOP_DIV};
    Node *target = n->a, *args = component_args(k, target);
    if (!args) {
        n->type = T_ERR;
        return n;
    }
    Node *value = n->b;
    if (n->op != AOP_SET) {
        Node *read = sl_arena_alloc(&k->c->arena, sizeof *read);
        *read = *target;
        Node *bin = sl_arena_alloc(&k->c->arena, sizeof *bin);
        bin->kind = ND_BINARY;
        bin->loc = n->loc;
        bin->op = base[n->op];
        bin->a = read;
        bin->b = value;
        bin->row = -1;
        bin->height = (read->height > value->height ? read->height : value->height) + 1;
        value = bin;
    }
    value->next = NULL;
    args->next->next = value;
    return component_call(k, n, "setcomp", args);
}

static Node *check_assign(Checker *k, Node *n)
{
    if (n->a->kind == ND_INDEX && triple_component(k, n->a))
        return check_component_assign(k, n);
    k->set_target = n->op == AOP_SET && n->a->kind == ND_IDENT;
    n->a = check_array_expr(k, n->a, SLT_VOID);
    k->set_target = 0;
    SlType lt = n->a->type;
    int ok = check_lvalue(k, n->a, "the left side of the assignment");
    if (n->a->arraylen && lt != T_ERR) {
        if (n->op != AOP_SET) {
            check_err(k, &n->loc, "'%s' cannot apply to a whole array; assign its elements",
                ast_op_spelling(n->op));
            n->type = T_ERR;
            return n;
        }
        n->b = check_array_value(k, n->b, lt, n->a->arraylen, "the assignment");
        n->arraylen = n->a->arraylen;
        n->type = ok && n->b->type != T_ERR ? lt : T_ERR;
        return n;
    }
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
    n->b = check_convert(k, n->b, lt, "assignment");
    if (k->c->diag.nerrors != before && n->a->var && n->a->var->global < 0)
        diag_note(&k->c->diag, &n->a->var->loc, "'%s' is declared as '%s' here", n->a->var->name,
                  tn(lt));
    n->type = ok ? lt : T_ERR;
    return n;
}

static int scaling(AstOp op)
{
    return op == AOP_MUL || op == AOP_DIV;
}

/* Whether the type of n may follow the type its context wants: a call that
 * resolves by it, or a product, quotient, negation or '?:' holding one. */
static int follows_want(Checker *k, const Node *n)
{
    switch (n->kind) {
    case ND_CALL:
        return check_call_follows_want(k, n);
    case ND_UNARY:
        return n->op != AOP_NOT && follows_want(k, n->a);
    case ND_BINARY:
        return scaling(n->op) && (follows_want(k, n->a) || follows_want(k, n->b));
    case ND_COND:
        return follows_want(k, n->b) || follows_want(k, n->c);
    default:
        return 0;
    }
}

/* The operands of a binary operator. One whose type may follow the wanted
 * type is given the operator's wanted triple only when the operator is
 * '*' or '/' and the other operand is a float, so that the result is of
 * that operand's type: `c += environment(m, D) * w` reads the colour map
 * (PRMan's picture of IDtooledsteel), `P += N * noise(P)` keeps the float
 * noise, and so do an offset such as `1 - plankvary/2 + plankvary *
 * noise(x)` (PRMan's DWParquetTile varies its planks in brightness, not
 * hue) and `1 - shadow(m, Ps)`. The other operand is checked first; when
 * both or neither may follow, neither is given it. */
static void check_operands(Checker *k, Node *n, SlType want)
{
    int fa = 0, fb = 0;
    if (is_triple(want) && scaling(n->op)) {
        fa = follows_want(k, n->a);
        fb = follows_want(k, n->b);
    }
    if (fa && !fb) {
        n->b = check_expr(k, n->b, SLT_VOID);
        n->a = check_expr(k, n->a, n->b->type == SLT_FLOAT ? want : SLT_VOID);
    } else if (fb && !fa) {
        n->a = check_expr(k, n->a, SLT_VOID);
        n->b = check_expr(k, n->b, n->a->type == SLT_FLOAT ? want : SLT_VOID);
    } else {
        n->a = check_expr(k, n->a, SLT_VOID);
        n->b = check_expr(k, n->b, SLT_VOID);
    }
}

/* Check n; returns the node that replaces it (conversions may wrap it). */
Node *check_expr(Checker *k, Node *n, SlType want)
{
    int array_ok = k->array_ok;
    k->array_ok = 0;
    switch (n->kind) {
    case ND_NUM:
        n->type = SLT_FLOAT;
        break;
    case ND_STR:
        n->type = SLT_STRING;
        break;
    case ND_IDENT:
        if (!n->var)   /* else a piece of a long chain (parse_binary) */
            n->var = check_lookup(k, n->str);
        if (n->var && n->var->global >= 0 && k->fn->is_shader &&
            sl_global_alias((SlGlobal)n->var->global, k->fn->stype) < GL_COUNT)
            n->var = k->prog->globals[sl_global_alias((SlGlobal)n->var->global, k->fn->stype)];
        if (n->var && n->var->arraylen && !array_ok) {
            check_err(k, &n->loc, "'%s' is an array of %d; use one element, '%s[i]'", n->str,
                n->var->arraylen, n->str);
            n->type = T_ERR;
        } else if (n->var && n->var->global >= 0 && k->fn->is_shader &&
                   sl_global_access((SlGlobal)n->var->global, k->fn->stype) == SL_ACCESS_NONE) {
            check_err(k, &n->loc, "global '%s' is not defined in %s", n->str,
                ast_shader_kind(k->fn->stype));
            n->type = T_ERR;
        } else if (n->var && k->fn->is_shader && !k->light &&
                   ast_light_global(n->var->global, k->fn->stype) &&
                   !(k->set_target && k->fn->stype == SL_LIGHT)) {
            check_err(k, &n->loc, "'%s' is only available inside %s", n->str,
                k->fn->stype == SL_LIGHT ? "illuminate or solar" : "illuminance");
            n->type = T_ERR;
        } else if (n->var) {
            n->type = n->var->type;
            n->arraylen = n->var->arraylen;
        } else if (!strcmp(n->str, "PI")) {
            n->kind = ND_NUM;
            n->num = 3.14159265358979323846;
            n->type = SLT_FLOAT;
        } else {
            const char *near = check_suggest_name(k, n->str);
            Var *meant = near ? check_lookup(k, near) : NULL;
            if (meant)
                meant->reads++;   /* the slip meant it: no "unused" warning as well */
            if (near)
                check_err(k, &n->loc, "unknown identifier '%s'; did you mean '%s'?", n->str, near);
            else
                check_err(k, &n->loc, "unknown identifier '%s'", n->str);
            n->type = T_ERR;
        }
        break;
    case ND_UNARY:
        n->a = check_expr(k, n->a, want);
        n->type = n->a->type;
        n->tuple = n->a->tuple;
        if (n->type == T_ERR)
            break;
        if (n->op == AOP_NOT ? n->type != SLT_FLOAT
                             : n->type != SLT_FLOAT && !is_triple(n->type)) {
            check_err(k, &n->loc, "invalid operand to '%s' ('%s')", ast_op_spelling(n->op), tn(n->type));
            n->type = T_ERR;
        }
        break;
    case ND_BINARY:
        check_operands(k, n, want);
        meet_tuples(n, n->a, n->b);
        n->type = binary_type(k, n);
        n->tuple = n->tuple && is_triple(n->type);
        break;
    case ND_ASSIGN:
        return check_assign(k, n);
    case ND_INDEX:
        return check_index(k, n);
    case ND_ARRAY:
        check_err(k, &n->loc, "'{...}' can only initialise an array");
        n->type = T_ERR;
        break;
    case ND_COND: {
        n->a = check_cond(k, n->a);
        n->b = check_expr(k, n->b, want);
        n->c = check_expr(k, n->c, want);
        meet_tuples(n, n->b, n->c);
        SlType x = n->b->type, y = n->c->type;
        if (x == T_ERR || y == T_ERR) {
            n->type = T_ERR;
        } else if (x == y) {
            n->type = x;
        } else if (check_conv_cost(y, x, 0) >= 0) {
            n->type = x;
            n->c = check_convert(k, n->c, x, "'?:'");
        } else if (check_conv_cost(x, y, 0) >= 0) {
            n->type = y;
            n->b = check_convert(k, n->b, y, "'?:'");
        } else {
            check_err(k, &n->loc, "the branches of '?:' have different types ('%s' and '%s')", tn(x), tn(y));
            n->type = T_ERR;
        }
        n->tuple = n->tuple && is_triple(n->type);
        break;
    }
    case ND_CALL:
        return check_call(k, n, want);
    case ND_INLINE:
        /* a long chain of binary operators, in pieces (parse_binary): each
         * hidden variable takes its piece's type */
        for (Node *d = n->list; d; d = d->next) {
            d->a = check_expr(k, d->a, d->next ? SLT_VOID : want);
            d->var->type = d->a->type;
        }
        n->type = n->var->type;
        break;
    case ND_CAST:
        return check_cast(k, n);
    case ND_CTOR:
        if (n->tuple && n->ctype == SLT_VOID)
            n->ctype = is_triple(want) ? want : SLT_POINT;
        if (n->list && !n->list->next && !n->str) {
            n->kind = ND_CAST;
            n->a = n->list;
            n->list = NULL;
            return check_cast(k, n);
        }
        return check_ctor(k, n);
    default:
        check_err(k, &n->loc, "internal: unexpected %s node in an expression", ast_node_name(n->kind));
        n->type = T_ERR;
        break;
    }
    return n;
}

