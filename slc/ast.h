/* ast.h: the syntax tree the back half of the compiler works on, and the
 * entry points of the stages after the preprocessor.
 *
 * One Node type serves every expression and statement; its kind (the
 * AST_NODE_LIST table) says which fields are used. Operators are one table
 * (AST_OP_LIST) with their spelling and binary precedence, read by the
 * parser, the checker and the dumper alike. The parser fills the syntax
 * fields; check.c fills type, var, row and func and inserts conversions as
 * ND_CAST nodes; uv.c replaces calls of user functions by ND_INLINE copies
 * of their bodies and sets the varying marks; emit.c lowers the result.
 *
 *   parse_program  tokens          -> Program        (parse.c)
 *   check_program  Program         -> typed Program  (check.c)
 *   uv_program     typed Program   -> inlined, uniform/varying marks (uv.c)
 *   emit_shader    one shader Func -> SloShader      (emit.c) */
#ifndef SLC_AST_H
#define SLC_AST_H

#include "slc.h"

/* X(enum, name in dumps) */
#define AST_NODE_LIST(X)                                                    \
    X(ND_NUM,      "num")      /* num; var: arraylength of that parameter */ \
    X(ND_STR,      "str")      /* str */                                     \
    X(ND_IDENT,    "ident")    /* str = name; var after check */            \
    X(ND_INDEX,    "index")    /* a[b]; a is an ND_IDENT; var = a's */       \
    X(ND_ARRAY,    "array")    /* { list }: an array's values (initialisers) */ \
    X(ND_UNARY,    "unary")    /* op a */                                    \
    X(ND_BINARY,   "binary")   /* a op b */                                  \
    X(ND_ASSIGN,   "assign")   /* a op= b; a is an ND_IDENT or ND_INDEX */  \
    X(ND_COND,     "cond")     /* a ? b : c */                               \
    X(ND_CALL,     "call")     /* str(list); row or func after check */      \
    X(ND_CAST,     "cast")     /* (ctype) a; implicit when `implicit` */     \
    X(ND_CTOR,     "ctor")     /* ctype [str space] (list of 1 or 3) */      \
    X(ND_INLINE,   "inline")   /* func's body a, bindings list, var = result */ \
    X(ND_BLOCK,    "block")    /* { list } */                                \
    X(ND_DECL,     "decl")     /* list of ND_VARDECL; is_extern: no new Vars */ \
    X(ND_FUNC,     "func")     /* a nested function definition: func */      \
    X(ND_LIGHTLOOP,"lightloop") /* str(list) a [else b]: illuminance, illuminate, \
                                   solar, gather */                          \
    X(ND_VARDECL,  "vardecl")  /* str = name, a = initialiser; var */        \
    X(ND_IF,       "if")       /* if (a) b else c */                         \
    X(ND_FOR,      "for")      /* for (a; b; c) d */                         \
    X(ND_WHILE,    "while")    /* while (a) b */                             \
    X(ND_RETURN,   "return")   /* return [a] */                              \
    X(ND_BREAK,    "break")    /* num = how many loops it leaves (1..) */    \
    X(ND_CONTINUE, "continue") /* num = which enclosing loop continues */    \
    X(ND_EXPR,     "expr")     /* a; */                                      \
    X(ND_EMPTY,    "empty")

typedef enum {
#define X(e, name) e,
    AST_NODE_LIST(X)
#undef X
    ND_COUNT
} NodeKind;

/* X(enum, spelling, binary precedence (0: not binary), right-assoc)
 * Precedence follows RISpec 3.2 (lowest to highest): assignment, ?:, ||,
 * &&, == !=, < > <= >=, + -, ^ (cross), * /, . (dot), then unary - and !. */
#define AST_OP_LIST(X)              \
    X(AOP_NONE,   "",   0, 0)       \
    X(AOP_SET,    "=",  1, 1)       \
    X(AOP_ADDSET, "+=", 1, 1)       \
    X(AOP_SUBSET, "-=", 1, 1)       \
    X(AOP_MULSET, "*=", 1, 1)       \
    X(AOP_DIVSET, "/=", 1, 1)       \
    X(AOP_COND,   "?",  2, 1)       \
    X(AOP_OR,     "||", 3, 0)       \
    X(AOP_AND,    "&&", 4, 0)       \
    X(AOP_EQ,     "==", 5, 0)       \
    X(AOP_NE,     "!=", 5, 0)       \
    X(AOP_LT,     "<",  6, 0)       \
    X(AOP_GT,     ">",  6, 0)       \
    X(AOP_LE,     "<=", 6, 0)       \
    X(AOP_GE,     ">=", 6, 0)       \
    X(AOP_ADD,    "+",  7, 0)       \
    X(AOP_SUB,    "-",  7, 0)       \
    X(AOP_CROSS,  "^",  8, 0)       \
    X(AOP_MUL,    "*",  9, 0)       \
    X(AOP_DIV,    "/",  9, 0)       \
    X(AOP_DOT,    ".",  10, 0)      \
    X(AOP_NEG,    "-",  0, 0)       \
    X(AOP_NOT,    "!",  0, 0)

typedef enum {
#define X(e, sp, prec, rassoc) e,
    AST_OP_LIST(X)
#undef X
    AOP_COUNT
} AstOp;

const char *ast_op_spelling(AstOp op);
const char *ast_node_name(NodeKind k);

/* Declared storage class. */
typedef enum { DS_NONE, DS_UNIFORM, DS_VARYING } DeclStorage;

typedef struct Var Var;
typedef struct Func Func;
typedef struct Node Node;

struct Var {
    const char *name;
    SlType type;
    int arraylen;          /* elements of a fixed-length array, 0 for a scalar,
                              -1 for a function parameter `a[]` (any length) */
    DeclStorage decl;      /* as written (parameters without one: DS_UNIFORM) */
    int global;            /* SlGlobal, or -1 */
    int is_param, is_output;
    int is_local;          /* declared in a function body */
    int resizable;         /* a local `type name[]`: RSL 2.0's resizable array,
                              which slc does not support (reported once) */
    SrcLoc loc;            /* declaration */
    int reads, set, warned; /* check: the warnings' use analysis */
    int varying;           /* uv result */
    int promoted;          /* uv: varying only through variables declared
                              uniform that varying control made varying */
    int written;           /* uv: assigned somewhere (a global never written
                              holds the renderer's value at every point) */
    int uv_reported;       /* an error about this variable was given */
    int lowered;           /* made by lower.c: a uniform one may step under masks */
    int inlined;           /* uv: a function's variable copied for one inlined call */
    int home;              /* uv: varying constructs around its declaration */
    const char *result_of; /* uv: the result of an inlined call of this function */
    int reg;               /* emit: register, -1 before */
};

struct Node {
    NodeKind kind;
    SrcLoc loc;
    AstOp op;
    Node *a, *b, *c, *d;   /* operands / condition, branches, loop parts */
    Node *list;            /* block statements, call arguments, declarators */
    Node *next;            /* sibling in a list */
    double num;
    const char *str;       /* identifier, string literal, call name, space */
    SlType ctype;          /* cast, constructor and declaration type */
    DeclStorage decl;      /* ND_DECL */
    int is_output;         /* ND_DECL in a parameter list */
    int is_extern;         /* ND_DECL: extern names of enclosing functions */
    int implicit;          /* ND_CAST made by the checker */
    int tuple;             /* a bare (a, b, c) (ND_CTOR, ctype SLT_VOID until
                              checked), or an operator over one and floats: its
                              triple type is the one its place wants */
    int height;            /* expression depth, bounded by the parser */
    int arraylen;          /* ND_VARDECL: declared array length (0 scalar);
                              expressions: the length of an array value */
    /* check */
    SlType type;
    Var *var;
    int row;               /* ND_CALL: builtin row, -1 */
    Var *spread;           /* ND_CALL: an a[] parameter given whole to spline,
                              checked as 4 elements from argument spread_at on;
                              uv.c gives it its length where it is inlined */
    int spread_at;
    Func *func;            /* ND_CALL: user function; ND_INLINE: inlined */
    /* uv */
    int varying;           /* expression varying / construct runs under masks */
};

struct Func {
    const char *name;
    SrcLoc loc;
    int is_shader;
    SlShaderType stype;
    SlType ret;
    DeclStorage ret_decl;  /* `uniform float f()`: the result's storage */
    Node *params;          /* ND_DECL list (is_output, decl, ctype, list) */
    Node *body;            /* ND_BLOCK */
    Var **pvars;           /* check: one Var per parameter name, in order */
    int npvars;
    Func *next;
    int visiting;          /* uv: inlining stack */
};

typedef struct {
    Func *funcs;           /* functions and shaders in source order */
    Var *globals[GL_COUNT];
} Program;

#define SLC_MAX_DEPTH 1000

Program *parse_program(Slc *c, Token *toks);
/* The tree as S-expressions, for tests: "(+ a (* b c))". sl_malloc'd. */
char *parse_dump(const Node *n);
int check_program(Slc *c, Program *prog);   /* number of new errors */
void check_warnings(Slc *c, Program *prog); /* warn.c, after the check */
int uv_program(Slc *c, Program *prog);      /* number of new errors */
void uv_hit_only(Func *shader);             /* uv_hit.c, after uv.c's inlining */
SloShader *emit_shader(Slc *c, Program *prog, Func *shader);
/* lower.c: rewrite checked light statement n (illuminance, illuminate,
 * solar) in place; role[] = category, position/from, axis, angle, checked
 * and converted, NULL when left out. -1 (reported) when a row is missing. */
int lower_light(Slc *c, Program *prog, Node *n, Node *const role[4]);
/* lower.c: if n is a checked call of a BF_NG_DEFAULT row (faceforward(N, I)),
 * make it faceforward(N, I, Ng), which RISpec 3.2 says it means where Ng
 * exists (the caller knows the shader type). Reports a missing row. */
void lower_faceforward(Slc *c, Program *prog, Node *n);
/* gather's "name", value pairs after its five arguments, checked. */
#define GATHER_MAX_PAIRS 16
typedef struct {
    const char *name;
    const Node *name_node;
    Node *value;
} GatherPair;
/* The type of gather output `name` ("surface:Ci" color, "ray:length"
 * float, ...), SLT_COUNT when it is not one. */
SlType gather_output_type(const char *name);
/* lower.c: rewrite checked gather statement n in place; role[] = category,
 * position, direction, angle, samples. */
void lower_gather(Slc *c, Node *n, Node *const role[5], const GatherPair *pairs, int npairs);
/* "a surface shader", "an imager shader", ... for messages. */
const char *ast_shader_kind(SlShaderType t);
/* "surface and volume", "light": the shader types of SL_STMT_IN bits. */
void ast_shader_kinds(unsigned types, char *buf, size_t len);
/* lower.c: is global `g` (an SlGlobal, or -1 for no global) one that a
 * shader of type t may use only inside a light statement? L, Cl and Ol in
 * surface and volume shaders (inside illuminance); L in light shaders
 * (inside illuminate or solar: a light may set Cl and Ol anywhere, as an
 * ambient light does). */
int ast_light_global(int g, SlShaderType t);

#endif
