/* check.h: the checker's private interface, shared by check.c (entry
 * point, scopes, statements), check_expr.c (expressions, conversions,
 * arrays, constructors) and overload.c (calls of user functions and of
 * builtin rows). Nothing outside these three files includes it. */
#ifndef SLC_CHECK_H
#define SLC_CHECK_H

#include "ast.h"

/* The type of an expression that already produced an error. */
#define T_ERR SLT_COUNT

typedef struct Sym Sym;
struct Sym {
    Sym *next;
    Var *var;
    Func *func;            /* in Scope.funcs: a nested function */
};

typedef struct Scope Scope;
struct Scope {
    Scope *up;
    Sym *syms;
    int nsyms;
    Var **index;           /* open-addressed by name once the scope is large */
    int index_cap;
    Sym *funcs;            /* nested functions defined in this scope */
    int barrier;           /* a nested function's outermost scope: the
                              variables beyond it are reached through extern */
};

typedef struct {
    Slc *c;
    Program *prog;
    Scope *scope;
    Func *fn;
    int loops;
    int array_ok;          /* the next expression checked may be a whole array */
    int scope_barrier;     /* checking a nested function */
    const Node *light;     /* the light statement (illuminance, illuminate, solar)
                              around the code being checked, NULL outside one */
    int set_target;        /* checking the variable a plain `=` sets */
} Checker;

static inline int is_triple(SlType t) { return t < SLT_COUNT && sl_type_kind(t) == SLK_TRIPLE; }
static inline int is_spatial(SlType t) { return t == SLT_POINT || t == SLT_VECTOR || t == SLT_NORMAL; }
static inline const char *tn(SlType t) { return t == T_ERR ? "<error>" : sl_type_name(t); }

/* check.c */
__attribute__((format(printf, 3, 4)))
void check_err(Checker *k, const SrcLoc *loc, const char *fmt, ...);
Var *check_lookup(Checker *k, const char *name);
const char *check_suggest_name(Checker *k, const char *name);
const char *check_suggest_func(Checker *k, const char *name);

/* check_expr.c */
Node *check_expr(Checker *k, Node *n, SlType want);
int check_conv_cost(SlType from, SlType to, int output);
int check_arg_cost(const Node *a, SlType to, int output);
Node *check_convert(Checker *k, Node *e, SlType to, const char *what);
int check_lvalue(Checker *k, const Node *e, const char *what);
int check_output_arg(Checker *k, const Node *e, const char *what, int element_ok);
Node *check_init(Checker *k, Node *init, SlType ty, int len, int ok, const char *what);
Node *check_cond(Checker *k, Node *n);

/* overload.c */
int check_same_signature(const Func *a, const Func *b);
int check_find_funcs(Checker *k, const char *name, Func **out, int max);
Func *check_choose_func(const Node *n, Func *const *cands, int nc, SlType want);
int check_call_follows_want(Checker *k, const Node *n);
void check_describe_args(const Node *args, char *buf, size_t len);
Node *check_user_call(Checker *k, Node *n, Func *f);
Node *check_builtin_call(Checker *k, Node *n, SlType want, Node *channel);
void check_unknown_option(Checker *k, const char *fname, int row, const Node *name,
                          const char *const *extra, int nextra);
Node *check_option_value(Checker *k, const char *fname, int row, const Node *name,
                         Node *value);

#endif
