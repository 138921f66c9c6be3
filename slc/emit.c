/* emit.c: one checked, inlined shader -> SloShader (vm/slo.h, vm/opcodes.h).
 *
 * Lowering writes a list of instructions whose jump operands are label
 * numbers; layout() then drops deleted instructions, turns labels into
 * code addresses and builds the line table, so the -O2 passes can delete
 * and rewrite instructions freely. Every value lives in a register:
 * variables and parameters get one each (named, for -S), a global one
 * register bound to its SlGlobal, constants one uniform preloaded register
 * per distinct value, and every intermediate result a fresh temporary whose
 * storage follows the VM's rule (varying iff a source is).
 *
 * Control flow. A uniform condition is a plain conditional jump. A varying
 * one runs under the run mask exec (mask registers are varying 0/1 floats):
 *
 *   if (c) A else B          c = cond; mask.get s
 *                            mask.and c; jmp.none Lelse; A
 *                    Lelse:  mask.get t; mask.setandnot s c; jmp.none Lend; B
 *                    Lend:   mask.or t
 *
 * Lanes that left A (break, continue, return) are off at Lelse, so t lacks
 * them; s & !c are exactly the lanes that take B; the final or brings back
 * the lanes that finished A. Without an else the tail is
 * `Lelse: mask.get t; mask.setandnot s c; mask.or t`.
 *
 *   loop                     init; mask.get sloop; mask.zero cont
 *                    Ltop:   c = cond; mask.and c; jmp.none Lexit; body
 *                    Lcont:  mask.or cont; mask.zero cont; step; jmp Ltop
 *                    Lexit:  mask.setandnot sloop gone   (mask.set sloop if
 *                                                         nothing returns)
 *
 * continue is `mask.addto cont; mask.clear`, break is `mask.clear` (those
 * lanes stay off until Lexit restores the loop's entry lanes), return is
 * `mask.addto gone; mask.clear` after storing the result. An inlined
 * function saves exec at its entry and restores it at its end; lanes that
 * return from the shader body itself just stay off. The gone mask (and
 * the saved exec) are made at a function's first varying return, in two
 * placeholder nops left at its entry; unused placeholders are dropped.
 * Returns, breaks and continues under uniform control are plain jumps (a
 * top-level return is `end`).
 *
 * Matrices have no arithmetic opcodes: their operators and the float to
 * matrix conversion are calls of the internal matrix rows (builtins.def).
 * A call of a BF_LIGHTS row puts P in the needs mask even when no
 * register reads it: the light kernels read it from the grid.
 *
 * -O2 adds constant folding of float arithmetic and of triple arithmetic
 * (+ - * / and negation, through vm_fold: the VM's own values, x/0 = 0)
 * here, the passes over the finished instruction list in opt.c
 * (retargeting moves, copy propagation, dead code, jumps to the next
 * instruction, register reuse), and, in layout(), compaction of the
 * register table and of the needs mask to what live code uses. */
#include <string.h>
#include "emit.h"

static int ex(Emit *e, Node *n);
static void st(Emit *e, Node *n);

/* ---- strings, registers, constants ---- */

static uint32_t hash_bytes(const void *p, size_t n, uint32_t h)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 16777619u;
    return h;
}

static uint32_t str_hash(const char *s) { return hash_bytes(s, strlen(s), 2166136261u); }

static uint32_t const_hash(SlType type, const float *v, int nf)
{
    return hash_bytes(v, sizeof(float) * (size_t)nf, 2166136261u ^ (uint32_t)type);
}

/* A new index of newcap slots holding old's entries, placed by key. */
static int *index_grow(int *old, int oldcap, int newcap, uint32_t (*key)(Emit *, int), Emit *e)
{
    int *ix = sl_calloc((size_t)newcap, sizeof *ix);
    for (int i = 0; i < oldcap; i++)
        if (old[i]) {
            uint32_t j = key(e, old[i] - 1) & (uint32_t)(newcap - 1);
            while (ix[j])
                j = (j + 1) & (uint32_t)(newcap - 1);
            ix[j] = old[i];
        }
    sl_free(old);
    return ix;
}

static uint32_t str_key(Emit *e, int i) { return str_hash(e->strings.data[i]); }

static uint32_t const_key(Emit *e, int r)
{
    const SloReg *g = &e->regs.data[r];
    return const_hash(g->type, g->cval, sl_kind_floats(sl_type_kind(g->type)));
}

static uint32_t intern(Emit *e, const char *s)
{
    if ((e->strings.len + 1) * 2 > e->str_cap) {
        int cap = e->str_cap ? e->str_cap * 2 : 64;
        e->str_ix = index_grow(e->str_ix, e->str_cap, cap, str_key, e);
        e->str_cap = cap;
    }
    uint32_t m = (uint32_t)(e->str_cap - 1), j = str_hash(s) & m;
    for (; e->str_ix[j]; j = (j + 1) & m)
        if (!strcmp(e->strings.data[e->str_ix[j] - 1], s))
            return (uint32_t)(e->str_ix[j] - 1);
    SL_PUSH(e->strings, sl_strdup(s));
    e->str_ix[j] = e->strings.len;
    return (uint32_t)e->strings.len - 1;
}

static int new_reg(Emit *e, SlType type, int varying, uint32_t name, int global, int temp)
{
    SloReg r;
    memset(&r, 0, sizeof r);
    r.type = type;
    r.storage = varying ? SLS_VARYING : SLS_UNIFORM;
    r.global = global;
    r.name = name;
    r.cstr = UINT32_MAX;
    SL_PUSH(e->regs, r);
    SL_PUSH(e->is_temp, (unsigned char)temp);
    return e->regs.len - 1;
}

static int temp(Emit *e, SlType type, int varying)
{
    return new_reg(e, type, varying, UINT32_MAX, -1, 1);
}

static int mask_reg(Emit *e) { return temp(e, SLT_FLOAT, 1); }

static int varying(const Emit *e, int r) { return r >= 0 && e->regs.data[r].storage == SLS_VARYING; }

static SlKind kind_of(const Emit *e, int r) { return sl_type_kind(e->regs.data[r].type); }

static int global_reg(Emit *e, int g)
{
    if (e->greg[g] < 0)
        e->greg[g] = new_reg(e, sl_global_type((SlGlobal)g),
                             sl_global_storage((SlGlobal)g) == SLS_VARYING,
                             intern(e, sl_global_name((SlGlobal)g)), g, 0);
    e->needs |= GL_BIT(g);
    return e->greg[g];
}

/* A variable's register; an array's elements are consecutive registers
 * from it, named "a[1]" ... for -S. */
static int var_reg(Emit *e, Var *v)
{
    if (v->global >= 0)
        return global_reg(e, v->global);
    if (v->reg < 0) {
        v->reg = new_reg(e, v->type, v->varying, intern(e, v->name), -1, v->is_param ? 0 : 2);
        for (int i = 1; i < v->arraylen; i++) {
            char name[300];
            snprintf(name, sizeof name, "%.280s[%d]", v->name, i);
            new_reg(e, v->type, v->varying, intern(e, name), -1, v->is_param ? 0 : 2);
        }
    }
    return v->reg;
}

static void mark_written(Emit *e, const Var *v)
{
    if (v && v->global >= 0)
        e->written |= GL_BIT(v->global);
}

static int const_reg(Emit *e, SlType type, const float *vals)
{
    int nf = sl_kind_floats(sl_type_kind(type));
    if ((e->regs.len + 1) * 2 > e->const_cap) {
        int cap = e->const_cap ? e->const_cap * 2 : 256;
        e->const_ix = index_grow(e->const_ix, e->const_cap, cap, const_key, e);
        e->const_cap = cap;
    }
    uint32_t m = (uint32_t)(e->const_cap - 1), j = const_hash(type, vals, nf) & m;
    for (; e->const_ix[j]; j = (j + 1) & m) {
        const SloReg *r = &e->regs.data[e->const_ix[j] - 1];
        if (r->has_const && r->type == type && !memcmp(r->cval, vals, sizeof(float) * (size_t)nf))
            return e->const_ix[j] - 1;
    }
    int r = new_reg(e, type, 0, UINT32_MAX, -1, 0);
    e->regs.data[r].has_const = 1;
    memcpy(e->regs.data[r].cval, vals, sizeof(float) * (size_t)nf);
    e->const_ix[j] = r + 1;
    return r;
}

static int const_float(Emit *e, float f)
{
    return const_reg(e, SLT_FLOAT, &f);   /* -0 keeps its sign: atan(-0, -1) is -PI */
}

static int const_string(Emit *e, const char *s)
{
    uint32_t idx = intern(e, s);
    for (int i = 0; i < e->regs.len; i++)
        if (e->regs.data[i].has_const && e->regs.data[i].type == SLT_STRING &&
            e->regs.data[i].cstr == idx)
            return i;
    int r = new_reg(e, SLT_STRING, 0, UINT32_MAX, -1, 0);
    e->regs.data[r].has_const = 1;
    e->regs.data[r].cstr = idx;
    return r;
}

/* ---- instructions and labels ---- */

static void set_loc(Emit *e, const SrcLoc *loc)
{
    e->file = intern(e, loc->file && loc->file->name ? loc->file->name : "<input>");
    e->line = (uint32_t)loc->line;
}

static void insn(Emit *e, VmOpcode op, int n, const uint32_t *ops)
{
    Insn in = {op, n, e->ops.len, e->file, e->line, 0};
    for (int i = 0; i < n; i++)
        SL_PUSH(e->ops, ops[i]);
    SL_PUSH(e->code, in);
}

static void op0(Emit *e, VmOpcode op) { insn(e, op, 0, NULL); }
static void op1(Emit *e, VmOpcode op, int a) { uint32_t o[] = {(uint32_t)a}; insn(e, op, 1, o); }
static void op2(Emit *e, VmOpcode op, int a, int b)
{
    uint32_t o[] = {(uint32_t)a, (uint32_t)b};
    insn(e, op, 2, o);
}
static void op3(Emit *e, VmOpcode op, int a, int b, int c)
{
    uint32_t o[] = {(uint32_t)a, (uint32_t)b, (uint32_t)c};
    insn(e, op, 3, o);
}

static int new_label(Emit *e)
{
    SL_PUSH(e->labels, -1);
    return e->labels.len - 1;
}

static void place(Emit *e, int label) { e->labels.data[label] = e->code.len; }

static void mov(Emit *e, int dst, int src)
{
    if (dst == src || src < 0)
        return;
    SlKind k = kind_of(e, dst);
    op2(e, k == SLK_FLOAT ? OP_MOV_F : k == SLK_TRIPLE ? OP_MOV_T : k == SLK_STRING ? OP_MOV_S : OP_MOV_M,
        dst, src);
}

/* r, or a fresh copy of it when it is a variable the code after may change. */
static int stable(Emit *e, int r, int want_varying)
{
    if (e->is_temp.data[r] == 1 && (varying(e, r) || !want_varying))
        return r;
    int t = temp(e, e->regs.data[r].type, want_varying || varying(e, r));
    mov(e, t, r);
    return t;
}

/* ---- constant folding (-O2) ---- */

/* Every fold is vm_fold (vm/opcodes.h) of the opcode the expression would
 * compile to, so a folded constant is the value the VM would compute. */
static VmOpcode arith_op(AstOp op, int triple)
{
    switch (op) {
    case AOP_ADD: return triple ? OP_ADD_T : OP_ADD_F;
    case AOP_SUB: return triple ? OP_SUB_T : OP_SUB_F;
    case AOP_MUL: return triple ? OP_MUL_T : OP_MUL_F;
    default: return triple ? OP_DIV_T : OP_DIV_F;
    }
}

/* The opcode of a binary operator on two floats, or OP_NOP. */
static VmOpcode float_op(AstOp op)
{
    switch (op) {
    case AOP_ADD: case AOP_SUB: case AOP_MUL: case AOP_DIV: return arith_op(op, 0);
    case AOP_LT: return OP_LT_F;
    case AOP_GT: return OP_GT_F;
    case AOP_LE: return OP_LE_F;
    case AOP_GE: return OP_GE_F;
    case AOP_EQ: return OP_EQ_F;
    case AOP_NE: return OP_NE_F;
    case AOP_AND: return OP_AND;
    case AOP_OR: return OP_OR;
    default: return OP_NOP;
    }
}

static int fold_float(const Node *n, float *out)
{
    float a, b;
    switch (n->kind) {
    case ND_NUM:
        *out = (float)n->num;
        return 1;
    case ND_CAST:
        return n->type == SLT_FLOAT && n->a->type == SLT_FLOAT && fold_float(n->a, out);
    case ND_UNARY:
        if (n->type != SLT_FLOAT || !fold_float(n->a, &a))
            return 0;
        return vm_fold(n->op == AOP_NEG ? OP_NEG_F : OP_NOT, &a, NULL, out) == 0;
    case ND_BINARY:
        if (n->a->type != SLT_FLOAT || n->b->type != SLT_FLOAT)
            return 0;
        if (!fold_float(n->a, &a) || !fold_float(n->b, &b))
            return 0;
        return vm_fold(float_op(n->op), &a, &b, out) == 0;
    default:
        return 0;
    }
}

static int fold_operand(const Node *n, float out[3]);

static int fold_triple(const Node *n, float out[3])
{
    if (n->kind == ND_CAST && sl_type_kind(n->type) == SLK_TRIPLE) {
        if (n->a->type == SLT_FLOAT && fold_float(n->a, &out[0])) {
            out[1] = out[2] = out[0];
            return 1;
        }
        return sl_type_kind(n->a->type) == SLK_TRIPLE && fold_triple(n->a, out);
    }
    if (n->kind == ND_CTOR) {
        int i = 0;
        for (const Node *a = n->list; a; a = a->next, i++)
            if (i > 2 || !fold_float(a, &out[i]))
                return 0;
        return i == 3;
    }
    if (n->kind == ND_UNARY && n->op == AOP_NEG && sl_type_kind(n->type) == SLK_TRIPLE &&
        fold_triple(n->a, out))
        return vm_fold(OP_NEG_T, out, NULL, out) == 0;
    if (n->kind == ND_BINARY && sl_type_kind(n->type) == SLK_TRIPLE &&
        (n->op == AOP_ADD || n->op == AOP_SUB || n->op == AOP_MUL || n->op == AOP_DIV)) {
        float a[3], b[3];
        if (!fold_operand(n->a, a) || !fold_operand(n->b, b))
            return 0;
        return vm_fold(arith_op(n->op, 1), a, b, out) == 0;
    }
    return 0;
}

/* A constant matrix: `matrix x` of a constant x, or the 16 constants of
 * `matrix (...)` (a call of the __matrix m(ffffffffffffffff) row). */
static int fold_matrix(const Node *n, float out[16])
{
    if (n->kind == ND_CAST && n->type == SLT_MATRIX && n->a->type == SLT_FLOAT) {
        float x;
        if (!fold_float(n->a, &x))
            return 0;
        for (int k = 0; k < 16; k++)
            out[k] = k % 5 == 0 ? x : 0.0f;
        return 1;
    }
    if (n->kind != ND_CALL || n->row < 0 || n->row != sl_builtin_find_key("__matrix m(ffffffffffffffff)"))
        return 0;
    int k = 0;
    for (const Node *a = n->list; a; a = a->next, k++)
        if (k >= 16 || !fold_float(a, &out[k]))
            return 0;
    return k == 16;
}

/* A constant float (as three equal components) or triple. */
static int fold_operand(const Node *n, float out[3])
{
    if (n->type == SLT_FLOAT) {
        if (!fold_float(n, &out[0]))
            return 0;
        out[1] = out[2] = out[0];
        return 1;
    }
    return sl_type_kind(n->type) == SLK_TRIPLE && fold_triple(n, out);
}

/* ---- expressions ---- */

static int promote(Emit *e, int r, SlType to)
{
    if (kind_of(e, r) != SLK_FLOAT)
        return r;
    int t = temp(e, to, varying(e, r));
    op2(e, OP_PROMOTE, t, r);
    return t;
}

static int binop(Emit *e, VmOpcode op, SlType type, int a, int b)
{
    int t = temp(e, type, varying(e, a) || varying(e, b));
    op3(e, op, t, a, b);
    return t;
}

static int import_index(Emit *e, int row);

/* A call of row `key` (which the table must have) on registers args. */
static int call_row(Emit *e, const char *key, const int *args, int nargs)
{
    int row = sl_builtin_find_key(key);
    SlSignature sig;
    if (row < 0 || sl_builtin_signature(row, &sig) != 0)
        return const_float(e, 0);
    int vary = (sl_builtins[row].flags & BF_VARYING) != 0;
    uint32_t ops[2 + 16];
    for (int i = 0; i < nargs && i < 16; i++) {
        vary |= varying(e, args[i]);
        ops[2 + i] = (uint32_t)args[i];
    }
    int dst = temp(e, sig.ret, vary);
    ops[0] = (uint32_t)import_index(e, row);
    ops[1] = (uint32_t)dst;
    insn(e, OP_CALL, 2 + nargs, ops);
    return dst;
}

/* Matrix operators, as calls of the matrix rows (builtins.def): the
 * checker has made a compared float a matrix already. */
static int matrix_binary(Emit *e, Node *n, int a, int b)
{
    int ka = kind_of(e, a), kb = kind_of(e, b);
    switch (n->op) {
    case AOP_MUL:
        if (ka == SLK_MATRIX && kb == SLK_MATRIX)
            return call_row(e, "__mmul m(mm)", (int[]){a, b}, 2);
        return ka == SLK_MATRIX ? call_row(e, "__mmul m(mf)", (int[]){a, b}, 2)
                                : call_row(e, "__mmul m(mf)", (int[]){b, a}, 2);
    case AOP_DIV:
        if (kb == SLK_MATRIX)
            return call_row(e, "__mdiv m(mm)", (int[]){a, b}, 2);
        return call_row(e, "__mmul m(mf)",
                        (int[]){a, binop(e, OP_DIV_F, SLT_FLOAT, const_float(e, 1), b)}, 2);
    case AOP_EQ:
        return call_row(e, "__meq f(mm)", (int[]){a, b}, 2);
    case AOP_NE:
        return call_row(e, "__mne f(mm)", (int[]){a, b}, 2);
    default:
        return const_float(e, 0);
    }
}

static int ex_binary(Emit *e, Node *n)
{
    int a = ex(e, n->a), b = ex(e, n->b);
    if (a < 0 || b < 0)
        return const_float(e, 0);
    SlKind ka = kind_of(e, a), kb = kind_of(e, b);
    if (ka == SLK_MATRIX || kb == SLK_MATRIX)
        return matrix_binary(e, n, a, b);
    switch (n->op) {
    case AOP_ADD:
    case AOP_SUB:
    case AOP_MUL:
    case AOP_DIV:
        if (ka == SLK_FLOAT && kb == SLK_FLOAT)
            return binop(e, arith_op(n->op, 0), SLT_FLOAT, a, b);
        if (ka == SLK_TRIPLE && kb == SLK_FLOAT && (n->op == AOP_MUL || n->op == AOP_DIV))
            return binop(e, n->op == AOP_MUL ? OP_MUL_TF : OP_DIV_TF, n->type, a, b);
        if (ka == SLK_FLOAT && kb == SLK_TRIPLE && n->op == AOP_MUL)
            return binop(e, OP_MUL_TF, n->type, b, a);
        return binop(e, arith_op(n->op, 1), n->type, promote(e, a, n->type), promote(e, b, n->type));
    case AOP_DOT: return binop(e, OP_DOT, SLT_FLOAT, a, b);
    case AOP_CROSS: return binop(e, OP_CROSS, SLT_VECTOR, a, b);
    case AOP_LT:
    case AOP_GT:
    case AOP_LE:
    case AOP_GE:
    case AOP_AND:
    case AOP_OR:
        return binop(e, float_op(n->op), SLT_FLOAT, a, b);
    case AOP_EQ:
    case AOP_NE: {
        int ne = n->op == AOP_NE;
        VmOpcode op = ka == SLK_STRING ? (ne ? OP_NE_S : OP_EQ_S)
                    : ka == SLK_TRIPLE ? (ne ? OP_NE_T : OP_EQ_T) : float_op(n->op);
        return binop(e, op, SLT_FLOAT, a, b);
    }
    default: return const_float(e, 0);
    }
}

static int import_index(Emit *e, int row)
{
    for (int i = 0; i < e->imports.len; i++)
        if (e->imports.data[i] == row)
            return i;
    SL_PUSH(e->imports, row);
    e->services |= sl_builtin_needs(row);
    if (sl_builtins[row].flags & BF_LIGHTS)
        e->needs_kept |= GL_BIT(GL_P);
    return e->imports.len - 1;
}

/* comp(x, K), xcomp(x) ... with a constant index: the comp instruction. */
static int component_read(Emit *e, Node *n)
{
    unsigned flags = sl_builtins[n->row].flags;
    int k = -1;
    if (!n->list || sl_type_kind(n->list->type) != SLK_TRIPLE)
        return -1;   /* comp(m, row, column) is the matrix row's */
    if (flags & BF_COMP_X)
        k = 0;
    else if (flags & BF_COMP_Y)
        k = 1;
    else if (flags & BF_COMP_Z)
        k = 2;
    else if ((flags & BF_COMP_K) && n->list->next) {
        float f;
        if (fold_float(n->list->next, &f) && (f == 0 || f == 1 || f == 2))
            k = (int)f;
    }
    if (k < 0)
        return -1;
    int a = ex(e, n->list);
    int t = temp(e, SLT_FLOAT, varying(e, a));
    op3(e, OP_COMP, t, a, k);
    return t;
}

static void index_write(Emit *e, Node *target, int r);
static int const_element(const Node *ix, int len, int *k);
static int ex_index(Emit *e, Node *n);

static int ex_call(Emit *e, Node *n)
{
    set_loc(e, &n->loc);
    if (n->row < 0)
        return const_float(e, 0);
    int r = component_read(e, n);
    if (r >= 0)
        return r;
    SlSignature sig;
    sl_builtin_signature(n->row, &sig);
    SL_BUF(uint32_t) args = {0};
    SL_BUF(Node *) elems = {0};     /* array elements given as outputs, and */
    SL_BUF(int) elem_regs = {0};    /* the temporaries the call writes them to */
    int vary = (sl_builtins[n->row].flags & BF_VARYING) != 0, i = 0;
    for (Node *a = n->list; a; a = a->next, i++) {
        int out = i < sig.nargs && sig.is_output[i];
        int elem = out && a->kind == ND_INDEX && a->var, k;
        /* an element output holds the element's value before the call (setcomp
         * reads it); one of a variable index is written back after it */
        int reg = elem ? ex_index(e, a) : out && a->var ? var_reg(e, a->var) : ex(e, a);
        if (elem && !const_element(a->b, a->var->arraylen, &k)) {
            SL_PUSH(elems, a);
            SL_PUSH(elem_regs, reg);
        }
        if (reg < 0)
            reg = const_float(e, 0);
        if (out && (!(sl_builtins[n->row].flags & BF_INTERNAL) || !a->var || a->var->global < 0 ||
                    sl_global_access((SlGlobal)a->var->global, e->stype) == SL_ACCESS_WRITE))
            mark_written(e, a->var);   /* not the light loop's L, Cl, Ol in a surface */
        vary |= varying(e, reg);       /* a varying output makes the call wide too */
        SL_PUSH(args, (uint32_t)reg);
    }
    set_loc(e, &n->loc);
    int dst = sig.ret == SLT_VOID ? -1 : temp(e, sig.ret, vary);
    SL_BUF(uint32_t) ops = {0};
    SL_PUSH(ops, (uint32_t)import_index(e, n->row));
    SL_PUSH(ops, dst < 0 ? VM_NO_REG : (uint32_t)dst);
    for (int j = 0; j < args.len; j++)
        SL_PUSH(ops, args.data[j]);
    insn(e, OP_CALL, ops.len, ops.data);
    for (int j = 0; j < elems.len; j++)
        index_write(e, elems.data[j], elem_regs.data[j]);
    SL_BUF_FREE(elems);
    SL_BUF_FREE(elem_regs);
    SL_BUF_FREE(ops);
    SL_BUF_FREE(args);
    return dst;
}

/* ---- arrays ----
 *
 * An array is a run of registers. A constant index names its register; a
 * variable index is truncated and clamped to the array (below 1 reads
 * element 0, at or past the last reads the last) and lowered to a chain
 * over the elements: with a uniform index, compares and jumps; with a
 * varying one, a narrowing run mask (ascending for a read: lanes with
 * index >= i take element i; descending for a write, each lane written
 * once, at its own element). */

static int const_element(const Node *ix, int len, int *k)
{
    float f;
    if (!fold_float(ix, &f))
        return 0;
    *k = f < 1 ? 0 : f >= (float)(len - 1) ? len - 1 : (int)f;
    return 1;
}

static int ex_index(Emit *e, Node *n)
{
    Var *v = n->var;
    int base = var_reg(e, v), len = v->arraylen, k;
    if (const_element(n->b, len, &k))
        return base + k;
    int ix = ex(e, n->b);
    int t = temp(e, v->type, varying(e, ix) || varying(e, base));
    mov(e, t, base);
    if (!varying(e, ix)) {
        int l_end = new_label(e);
        for (int i = 1; i < len; i++) {
            op2(e, OP_JMP_IFNOT, binop(e, OP_GE_F, SLT_FLOAT, ix, const_float(e, (float)i)), l_end);
            mov(e, t, base + i);
        }
        place(e, l_end);
        return t;
    }
    int s = mask_reg(e);
    op1(e, OP_MASK_GET, s);
    for (int i = 1; i < len; i++) {
        op1(e, OP_MASK_AND, binop(e, OP_GE_F, SLT_FLOAT, ix, const_float(e, (float)i)));
        mov(e, t, base + i);
    }
    op1(e, OP_MASK_SET, s);
    return t;
}

/* a[ix] = r */
static void index_write(Emit *e, Node *target, int r)
{
    Var *v = target->var;
    int base = var_reg(e, v), len = v->arraylen, k;
    if (const_element(target->b, len, &k)) {
        mov(e, base + k, r);
        return;
    }
    int ix = ex(e, target->b);
    if (!varying(e, ix)) {
        int l_end = new_label(e);
        for (int i = len - 1; i >= 1; i--) {
            int l_next = new_label(e);
            op2(e, OP_JMP_IFNOT, binop(e, OP_GE_F, SLT_FLOAT, ix, const_float(e, (float)i)), l_next);
            mov(e, base + i, r);
            op1(e, OP_JMP, l_end);
            place(e, l_next);
        }
        mov(e, base, r);
        place(e, l_end);
        return;
    }
    int s = mask_reg(e), rem = mask_reg(e);
    op1(e, OP_MASK_GET, s);
    for (int i = len - 1; i >= 1; i--) {
        op1(e, OP_MASK_GET, rem);
        int c = binop(e, OP_GE_F, SLT_FLOAT, ix, const_float(e, (float)i));
        op1(e, OP_MASK_AND, c);
        mov(e, base + i, r);
        op2(e, OP_MASK_SETANDNOT, rem, c);
    }
    mov(e, base, r);
    op1(e, OP_MASK_SET, s);
}

/* Every element of array variable dst from src: a '{...}' or an array. */
static void array_copy(Emit *e, Var *dst, Node *src)
{
    int base = var_reg(e, dst);
    if (src->kind == ND_ARRAY) {
        int i = 0;
        for (Node *a = src->list; a && i < dst->arraylen; a = a->next, i++)
            mov(e, base + i, ex(e, a));
        return;
    }
    int from = ex(e, src);
    for (int i = 0; i < dst->arraylen; i++)
        mov(e, base + i, from + i);
}

static int ex_cond(Emit *e, Node *n)
{
    int c = ex(e, n->a);
    int r = temp(e, n->type, n->varying);
    if (!varying(e, c)) {
        int l_else = new_label(e), l_end = new_label(e);
        op2(e, OP_JMP_IFNOT, c, l_else);
        mov(e, r, ex(e, n->b));
        op1(e, OP_JMP, l_end);
        place(e, l_else);
        mov(e, r, ex(e, n->c));
        place(e, l_end);
        return r;
    }
    c = stable(e, c, 1);
    int s = mask_reg(e), l1 = new_label(e), l2 = new_label(e);
    op1(e, OP_MASK_GET, s);
    op1(e, OP_MASK_AND, c);
    op1(e, OP_JMP_NONE, l1);
    mov(e, r, ex(e, n->b));
    place(e, l1);
    op2(e, OP_MASK_SETANDNOT, s, c);
    op1(e, OP_JMP_NONE, l2);
    mov(e, r, ex(e, n->c));
    place(e, l2);
    op1(e, OP_MASK_SET, s);
    return r;
}

/* Rewrite the placeholder nop at instruction i into `op r`. */
static void patch(Emit *e, int i, VmOpcode op, int r)
{
    Insn *in = &e->code.data[i];
    in->op = op;
    in->nops = 1;
    in->ops = e->ops.len;
    SL_PUSH(e->ops, (uint32_t)r);
}

/* The function's mask of returned lanes, made on its first varying return:
 * the nops left at the function's entry become `mask.get saved` (inlined
 * functions only) and `mask.zero gone`. */
static int gone_mask(Emit *e)
{
    EFn *fn = e->fn;
    if (fn->gone < 0) {
        fn->gone = mask_reg(e);
        if (!fn->top) {
            fn->saved = mask_reg(e);
            patch(e, fn->entry, OP_MASK_GET, fn->saved);
        }
        patch(e, fn->entry + 1, OP_MASK_ZERO, fn->gone);
    }
    return fn->gone;
}

static int ex_inline(Emit *e, Node *n)
{
    for (Node *d = n->list; d; d = d->next) {
        if (d->var->arraylen) {
            array_copy(e, d->var, d->a);
            continue;
        }
        int r = ex(e, d->a);
        mov(e, var_reg(e, d->var), r);
    }
    EFn fn = {0, 0, -1, -1, e->code.len, n->var ? var_reg(e, n->var) : -1, new_label(e)};
    op0(e, OP_NOP);
    op0(e, OP_NOP);
    EFn *up = e->fn;
    ELoop *loops = e->loop;
    e->fn = &fn;
    e->loop = NULL;
    st(e, n->a);
    place(e, fn.l_end);
    if (fn.saved >= 0)
        op1(e, OP_MASK_SET, fn.saved);
    e->fn = up;
    e->loop = loops;
    return fn.ret;
}

static int ex(Emit *e, Node *n)
{
    float fv[3];
    if (e->opt >= 2) {
        if (n->type == SLT_FLOAT && n->kind != ND_NUM && fold_float(n, fv))
            return const_float(e, fv[0]);
        if (sl_type_kind(n->type) == SLK_TRIPLE && fold_triple(n, fv))
            return const_reg(e, n->type, fv);
        float mv[16];
        if (n->type == SLT_MATRIX && fold_matrix(n, mv))
            return const_reg(e, SLT_MATRIX, mv);
    }
    switch (n->kind) {
    case ND_NUM:
        return const_float(e, (float)n->num);
    case ND_STR:
        return const_string(e, n->str);
    case ND_IDENT:
        return n->var ? var_reg(e, n->var) : const_float(e, 0);
    case ND_UNARY: {
        int a = ex(e, n->a);
        int t = temp(e, n->type, varying(e, a));
        op2(e, n->op == AOP_NOT ? OP_NOT : kind_of(e, a) == SLK_TRIPLE ? OP_NEG_T : OP_NEG_F, t, a);
        return t;
    }
    case ND_BINARY:
        return ex_binary(e, n);
    case ND_INDEX:
        return ex_index(e, n);
    case ND_ASSIGN: {
        set_loc(e, &n->loc);
        if (n->arraylen) {
            array_copy(e, n->a->var, n->b);
            return var_reg(e, n->a->var);
        }
        int r = ex(e, n->b);
        if (n->a->kind == ND_INDEX) {
            if (!e->regs.data[r].has_const)
                r = stable(e, r, varying(e, r));
            index_write(e, n->a, r);
            return r;
        }
        int dst = var_reg(e, n->a->var);
        mark_written(e, n->a->var);
        mov(e, dst, r);
        return dst;
    }
    case ND_COND:
        return ex_cond(e, n);
    case ND_CALL:
        return ex_call(e, n);
    case ND_CAST: {
        int a = ex(e, n->a);
        if (a >= 0 && sl_type_kind(n->type) == SLK_TRIPLE && kind_of(e, a) == SLK_FLOAT)
            return promote(e, a, n->type);
        if (a >= 0 && n->type == SLT_MATRIX && kind_of(e, a) == SLK_FLOAT)
            return call_row(e, "__matrix m(f)", &a, 1);
        return a;
    }
    case ND_CTOR: {
        int r[3] = {0, 0, 0}, i = 0, vary = 0;
        for (Node *a = n->list; a && i < 3; a = a->next, i++) {
            r[i] = ex(e, a);
            vary |= varying(e, r[i]);
        }
        int t = temp(e, n->type, vary);
        uint32_t o[] = {(uint32_t)t, (uint32_t)r[0], (uint32_t)r[1], (uint32_t)r[2]};
        insn(e, OP_TRIPLE, 4, o);
        return t;
    }
    case ND_INLINE:
        return ex_inline(e, n);
    default:
        return const_float(e, 0);
    }
}

/* ---- statements ---- */

static void st_if(Emit *e, Node *n)
{
    int c = ex(e, n->a);
    if (!varying(e, c) && !n->varying) {
        int l_else = new_label(e), l_end = new_label(e);
        op2(e, OP_JMP_IFNOT, c, l_else);
        st(e, n->b);
        if (n->c)
            op1(e, OP_JMP, l_end);
        place(e, l_else);
        if (n->c)
            st(e, n->c);
        place(e, l_end);
        return;
    }
    c = stable(e, c, 1);
    int s = mask_reg(e), t = mask_reg(e);
    int l_else = new_label(e), l_end = new_label(e);
    op1(e, OP_MASK_GET, s);
    op1(e, OP_MASK_AND, c);
    op1(e, OP_JMP_NONE, l_else);
    e->fn->vdepth++;
    st(e, n->b);
    place(e, l_else);
    op1(e, OP_MASK_GET, t);
    op2(e, OP_MASK_SETANDNOT, s, c);
    if (n->c) {
        op1(e, OP_JMP_NONE, l_end);
        st(e, n->c);
    }
    e->fn->vdepth--;
    place(e, l_end);
    op1(e, OP_MASK_OR, t);
}

static void st_loop(Emit *e, Node *n)
{
    Node *init = n->kind == ND_FOR ? n->a : NULL;
    Node *cond = n->kind == ND_FOR ? n->b : n->a;
    Node *step = n->kind == ND_FOR ? n->c : NULL;
    Node *body = n->kind == ND_FOR ? n->d : n->b;
    ELoop lp = {e->loop, n->varying, -1, -1, -1, new_label(e), new_label(e)};
    int l_top = new_label(e), sloop = -1;
    if (init)
        ex(e, init);
    if (lp.varying) {
        sloop = mask_reg(e);
        lp.cont = mask_reg(e);
        op1(e, OP_MASK_GET, sloop);
        op1(e, OP_MASK_ZERO, lp.cont);
        lp.out_at = e->code.len;
        op0(e, OP_NOP);
    }
    place(e, l_top);
    if (cond) {
        set_loc(e, &cond->loc);
        int c = ex(e, cond);
        if (lp.varying) {
            if (!varying(e, c))
                c = stable(e, c, 1);
            op1(e, OP_MASK_AND, c);
            op1(e, OP_JMP_NONE, lp.l_exit);
        } else {
            op2(e, OP_JMP_IFNOT, c, lp.l_exit);
        }
    } else if (lp.varying) {
        op1(e, OP_JMP_NONE, lp.l_exit);
    }
    e->loop = &lp;
    e->fn->vdepth += lp.varying;
    st(e, body);
    e->fn->vdepth -= lp.varying;
    e->loop = lp.up;
    place(e, lp.l_cont);
    if (lp.varying) {
        op1(e, OP_MASK_OR, lp.cont);
        op1(e, OP_MASK_ZERO, lp.cont);
    }
    if (step) {
        set_loc(e, &step->loc);
        ex(e, step);
    }
    op1(e, OP_JMP, l_top);
    place(e, lp.l_exit);
    if (lp.varying) {
        if (e->fn->gone >= 0)
            op2(e, OP_MASK_SETANDNOT, sloop, e->fn->gone);
        else
            op1(e, OP_MASK_SET, sloop);
        if (lp.out >= 0)
            op1(e, OP_MASK_ANDNOT, lp.out);
    }
}

/* The mask of lanes that left loop l for an outer one, made on first use. */
static int out_mask(Emit *e, ELoop *l)
{
    if (l->out < 0) {
        l->out = mask_reg(e);
        patch(e, l->out_at, OP_MASK_ZERO, l->out);
    }
    return l->out;
}

/* break k / continue k: the k-th enclosing loop is the target. Through
 * uniform loops only, a jump; else the lanes go off, are kept off at the
 * exits of the loops they cross (their `out` masks) and, for continue,
 * join the target's continue mask. */
static void st_break(Emit *e, Node *n)
{
    ELoop *target = e->loop;
    for (int k = 1; k < (int)n->num && target->up; k++)
        target = target->up;
    int uniform = 1;
    for (ELoop *l = e->loop; l; l = l->up) {
        uniform &= !l->varying;
        if (l == target)
            break;
    }
    if (uniform) {
        op1(e, OP_JMP, n->kind == ND_BREAK ? target->l_exit : target->l_cont);
        return;
    }
    for (ELoop *l = e->loop; l && l != target; l = l->up)
        if (l->varying)
            op1(e, OP_MASK_ADDTO, out_mask(e, l));
    if (n->kind == ND_CONTINUE && target->varying)
        op1(e, OP_MASK_ADDTO, target->cont);
    op0(e, OP_MASK_CLEAR);
}

static void st(Emit *e, Node *n)
{
    if (!n)
        return;
    if (n->kind != ND_BLOCK)
        set_loc(e, &n->loc);
    switch (n->kind) {
    case ND_BLOCK:
        for (Node *s = n->list; s; s = s->next)
            st(e, s);
        break;
    case ND_DECL:
        for (Node *d = n->is_extern ? NULL : n->list; d; d = d->next) {
            int reg = var_reg(e, d->var);
            if (d->a) {
                set_loc(e, &d->loc);
                if (d->var->arraylen)
                    array_copy(e, d->var, d->a);
                else
                    mov(e, reg, ex(e, d->a));
            }
        }
        break;
    case ND_IF:
        st_if(e, n);
        break;
    case ND_FOR:
    case ND_WHILE:
        st_loop(e, n);
        break;
    case ND_RETURN:
        if (n->a) {
            int r = ex(e, n->a);
            if (e->fn->ret >= 0)
                mov(e, e->fn->ret, r);
        }
        if (e->fn->vdepth > 0) {
            op1(e, OP_MASK_ADDTO, gone_mask(e));
            op0(e, OP_MASK_CLEAR);
        } else if (e->fn->top) {
            op0(e, OP_END);
        } else {
            op1(e, OP_JMP, e->fn->l_end);
        }
        break;
    case ND_BREAK:
    case ND_CONTINUE:
        if (e->loop)
            st_break(e, n);
        break;
    case ND_EXPR:
        ex(e, n->a);
        break;
    default:
        break;
    }
}

/* ---- operands (the -O2 passes are in opt.c) ---- */

char emit_operand_format(int op, int i)
{
    const char *f = vm_opcode_format((VmOpcode)op);
    size_t len = strlen(f);
    if ((size_t)i < len)
        return f[i] == '*' ? 'R' : f[i];
    return len && f[len - 1] == '*' ? 'R' : '?';
}

/* ---- layout into the SloShader ---- */

typedef struct {
    Var *var;
    int begin, end;        /* instruction indices of the default's code */
} ParamCode;

static SloShader *layout(Emit *e, Func *f, const ParamCode *pc_params, int body_at)
{
    int nin = e->code.len;
    /* register compaction: keep what live code or a parameter uses */
    int *remap = sl_malloc(sizeof *remap * (size_t)(e->regs.len + 1));
    for (int r = 0; r < e->regs.len; r++)
        remap[r] = e->opt >= 2 ? -1 : r;
    if (e->opt >= 2) {
        for (int i = 0; i < f->npvars; i++) {
            const Var *pv = pc_params[i].var;
            for (int k = 0; k < (pv->arraylen ? pv->arraylen : 1); k++)
                remap[pv->reg + k] = 0;   /* an array parameter stays one run */
        }
        for (int i = 0; i < nin; i++) {
            const Insn *in = &e->code.data[i];
            if (in->dead)
                continue;
            const uint32_t *o = operands(e, in);
            for (int j = 0; j < in->nops; j++)
                if (emit_operand_format(in->op, j) == 'R' && o[j] != VM_NO_REG)
                    remap[o[j]] = 0;
        }
        int n = 0;
        for (int r = 0; r < e->regs.len; r++)
            if (remap[r] == 0)
                remap[r] = n++;
            else
                remap[r] = -1;
        for (int g = 0; g < GL_COUNT; g++)
            if (e->greg[g] >= 0 && remap[e->greg[g]] < 0)
                e->needs &= ~GL_BIT(g);   /* only dead code used it */
        e->written &= e->needs;
    }
    uint32_t *pc = sl_malloc(sizeof *pc * (size_t)(nin + 1));
    uint32_t at = 0;
    for (int i = 0; i < nin; i++) {
        pc[i] = at;
        if (!e->code.data[i].dead)
            at += 1u + (uint32_t)e->code.data[i].nops;
    }
    pc[nin] = at;

    SloShader *s = sl_calloc(1, sizeof *s);
    s->type = f->stype;
    s->name = sl_strdup(f->name);
    s->ncode = at;
    s->code = sl_malloc(sizeof *s->code * (size_t)(at ? at : 1));
    SL_BUF(SloLine) lines = {0};
    uint32_t w = 0;
    for (int i = 0; i < nin; i++) {
        const Insn *in = &e->code.data[i];
        if (in->dead)
            continue;
        if (!lines.len || lines.data[lines.len - 1].file != in->file ||
            lines.data[lines.len - 1].line != in->line) {
            SloLine ln = {w, in->file, in->line};
            SL_PUSH(lines, ln);
        }
        s->code[w++] = VM_INSN(in->op, in->nops);
        const uint32_t *o = operands(e, in);
        for (int j = 0; j < in->nops; j++) {
            char fmt = emit_operand_format(in->op, j);
            uint32_t v = o[j];
            if (fmt == 'L')
                v = pc[e->labels.data[v]];
            else if (fmt == 'R' && v != VM_NO_REG)
                v = (uint32_t)remap[v];
            s->code[w++] = v;
        }
    }
    s->body_pc = pc[body_at];
    s->nlines = (uint32_t)lines.len;
    s->lines = lines.data ? lines.data : sl_calloc(1, sizeof *s->lines);

    int nregs = 0;
    for (int r = 0; r < e->regs.len; r++)
        if (remap[r] >= 0)
            nregs++;
    s->nregs = (uint32_t)nregs;
    s->regs = sl_calloc((size_t)(nregs ? nregs : 1), sizeof *s->regs);
    for (int r = 0; r < e->regs.len; r++)
        if (remap[r] >= 0)
            s->regs[remap[r]] = e->regs.data[r];

    s->nparams = (uint32_t)f->npvars;
    s->params = sl_calloc((size_t)(f->npvars ? f->npvars : 1), sizeof *s->params);
    for (int i = 0; i < f->npvars; i++) {
        SloParam *p = &s->params[i];
        const Var *v = pc_params[i].var;
        p->name = intern(e, v->name);
        p->reg = (uint32_t)remap[v->reg];
        p->type = v->type;
        p->storage = v->varying ? SLS_VARYING : SLS_UNIFORM;
        p->is_output = v->is_output;
        p->arraylen = (uint32_t)v->arraylen;
        p->init_begin = pc[pc_params[i].begin];
        p->init_end = pc[pc_params[i].end];
    }
    s->nimports = (uint32_t)e->imports.len;
    s->imports = sl_calloc((size_t)(e->imports.len ? e->imports.len : 1), sizeof *s->imports);
    for (int i = 0; i < e->imports.len; i++) {
        char key[128];
        sl_builtin_key(e->imports.data[i], key, sizeof key);
        s->imports[i] = sl_strdup(key);
    }
    s->nstrings = (uint32_t)e->strings.len;
    s->strings = e->strings.data ? e->strings.data : sl_calloc(1, sizeof *s->strings);
    e->strings.data = NULL;
    e->strings.len = e->strings.cap = 0;
    s->needs_globals = e->needs | e->needs_kept;
    s->globals_written = e->written;
    s->needs_services = e->services;
    sl_free(pc);
    sl_free(remap);
    return s;
}

SloShader *emit_shader(Slc *c, Program *prog, Func *f)
{
    Emit e;
    memset(&e, 0, sizeof e);
    e.c = c;
    e.prog = prog;
    e.opt = c->opt_level;
    e.stype = f->stype;
    for (int g = 0; g < GL_COUNT; g++)
        e.greg[g] = -1;
    set_loc(&e, &f->loc);
    EFn top = {1, 0, -1, -1, 0, -1, -1};
    e.fn = &top;

    ParamCode *params = sl_calloc((size_t)(f->npvars ? f->npvars : 1), sizeof *params);
    int i = 0;
    for (Node *d = f->params; d; d = d->next)
        for (Node *v = d->list; v; v = v->next, i++) {
            params[i].var = v->var;
            int reg = var_reg(&e, v->var);
            params[i].begin = e.code.len;
            if (v->a) {
                set_loc(&e, &v->loc);
                if (v->var->arraylen)
                    array_copy(&e, v->var, v->a);
                else
                    mov(&e, reg, ex(&e, v->a));
            }
            params[i].end = e.code.len;
        }
    int body_at = e.code.len;
    set_loc(&e, &f->body->loc);
    top.entry = e.code.len;
    op0(&e, OP_NOP);
    op0(&e, OP_NOP);
    st(&e, f->body);
    op0(&e, OP_END);
    for (int k = 0; k < e.code.len; k++)
        if (e.code.data[k].op == OP_NOP)
            e.code.data[k].dead = 1;   /* unused placeholders */
    if (e.opt >= 2) {
        opt_passes(&e);
    }
    SloShader *s = layout(&e, f, params, body_at);
    sl_free(params);
    for (int k = 0; k < e.strings.len; k++)
        sl_free(e.strings.data[k]);
    SL_BUF_FREE(e.strings);
    sl_free(e.str_ix);
    sl_free(e.const_ix);
    SL_BUF_FREE(e.regs);
    SL_BUF_FREE(e.is_temp);
    SL_BUF_FREE(e.imports);
    SL_BUF_FREE(e.code);
    SL_BUF_FREE(e.ops);
    SL_BUF_FREE(e.labels);
    return s;
}
