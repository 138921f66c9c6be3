/* opcodes.h: the VM instruction set, the one list of it, and every
 * per-op fact: the loader's validation (slo.c), the disassembler, the
 * interpreter's dispatch and register analyses (vm.c), the compiler's
 * optimiser (slc/opt.c) and every constant folder read the columns below.
 *
 * Instruction format: a stream of 32-bit little-endian words.
 *
 *     word 0            word 1 .. n
 *   +--------+--------+----------+----------+----
 *   | op:16  | n:16   | operand  | operand  | ...
 *   +--------+--------+----------+----------+----
 *
 * n is the number of operand words that follow.
 *
 * Registers are uniform (one value) or varying (one value per point); the
 * register table says which. An arithmetic op's destination is varying iff one
 * of its sources is; only MOV_* may broadcast a uniform source into a varying
 * destination. Ops writing varying registers write only the lanes of the run
 * mask (exec). Uniform ops run once whatever the mask.
 *
 * Varying control flow is compiled to mask operations: exec is the run-state
 * mask, mask registers are varying floats holding 0 or 1. The compiler's
 * patterns (slc/emit.c) for if/else, loops, break, continue and return are
 * documented there; the VM only provides the primitives below.
 *
 * X(enum, mnemonic, operands, kinds, roles, flags, fn, meaning)
 *   operands  one letter per operand word:
 *               R register index (constants are uniform registers preloaded
 *                 at load)
 *               L code address (index of an instruction's word 0)
 *               K immediate unsigned integer
 *               B builtin import index (the .slo's import table)
 *               * any number of further R operands (calls only)
 *   kinds     what each operand's register holds: f float, t triple,
 *             s string, m matrix; - not a register; * as the builtin's
 *             signature says (calls)
 *   roles     what the op does with each operand's register:
 *               d destination, written (if uniform, every s must be uniform)
 *               u destination written in part, so also read (same rule)
 *               s source, read
 *               c uniform condition, read
 *               m varying mask, read
 *               w varying mask, written
 *               a varying mask, read and written
 *               * a call's arguments: read, and written where the
 *                 signature marks an output
 *               - not a register
 *   flags     OPF_* below
 *   fn        the scalar function (VM_FN_LIST) the op applies to each
 *             component of its sources (a float source of a triple op to
 *             every component); FN_NONE if it has none
 * The three strings of a row have one letter per operand word (opcodes.c
 * asserts it at compile time). */
#ifndef VM_OPCODES_H
#define VM_OPCODES_H

#include <stdint.h>

#define VM_OPCODE_LIST(X)                                                                    \
    X(OP_NOP,            "nop",           "",    "",    "",    0,                   FN_NONE, \
      "do nothing")                                                                          \
    X(OP_MOV_F,          "mov.f",         "RR",  "ff",  "ds",  OPF_PURE | OPF_MOVE, FN_NONE, \
      "R[A] := R[B]  (float; may broadcast)")                                                \
    X(OP_MOV_T,          "mov.t",         "RR",  "tt",  "ds",  OPF_PURE | OPF_MOVE, FN_NONE, \
      "R[A] := R[B]  (triple; may broadcast)")                                               \
    X(OP_MOV_S,          "mov.s",         "RR",  "ss",  "ds",  OPF_PURE | OPF_MOVE, FN_NONE, \
      "R[A] := R[B]  (string, uniform)")                                                     \
    X(OP_MOV_M,          "mov.m",         "RR",  "mm",  "ds",  OPF_PURE | OPF_MOVE, FN_NONE, \
      "R[A] := R[B]  (matrix; may broadcast)")                                               \
    X(OP_TRIPLE,         "triple",        "RRRR","tfff","dsss",OPF_PURE,            FN_NONE, \
      "R[A] := (R[B], R[C], R[D])")                                                          \
    X(OP_PROMOTE,        "promote",       "RR",  "tf",  "ds",  OPF_PURE,            FN_NONE, \
      "R[A] := (R[B], R[B], R[B])")                                                          \
    X(OP_COMP,           "comp",          "RRK", "ft-", "ds-", OPF_PURE,            FN_NONE, \
      "R[A] := R[B][K]  (K in 0..2)")                                                        \
    X(OP_SETCOMP,        "setcomp",       "RKR", "t-f", "u-s", 0,                   FN_NONE, \
      "R[A][K] := R[C]  (K in 0..2)")                                                        \
    X(OP_ADD_F,          "add.f",         "RRR", "fff", "dss", OPF_PURE,            FN_ADD,  \
      "R[A] := R[B] + R[C]")                                                                 \
    X(OP_SUB_F,          "sub.f",         "RRR", "fff", "dss", OPF_PURE,            FN_SUB,  \
      "R[A] := R[B] - R[C]")                                                                 \
    X(OP_MUL_F,          "mul.f",         "RRR", "fff", "dss", OPF_PURE,            FN_MUL,  \
      "R[A] := R[B] * R[C]")                                                                 \
    X(OP_DIV_F,          "div.f",         "RRR", "fff", "dss", OPF_PURE,            FN_DIV,  \
      "R[A] := R[B] / R[C]  (x/0 := 0)")                                                     \
    X(OP_NEG_F,          "neg.f",         "RR",  "ff",  "ds",  OPF_PURE,            FN_NEG,  \
      "R[A] := -R[B]")                                                                       \
    X(OP_ADD_T,          "add.t",         "RRR", "ttt", "dss", OPF_PURE,            FN_ADD,  \
      "R[A] := R[B] + R[C]  (componentwise)")                                                \
    X(OP_SUB_T,          "sub.t",         "RRR", "ttt", "dss", OPF_PURE,            FN_SUB,  \
      "R[A] := R[B] - R[C]  (componentwise)")                                                \
    X(OP_MUL_T,          "mul.t",         "RRR", "ttt", "dss", OPF_PURE,            FN_MUL,  \
      "R[A] := R[B] * R[C]  (componentwise)")                                                \
    X(OP_DIV_T,          "div.t",         "RRR", "ttt", "dss", OPF_PURE,            FN_DIV,  \
      "R[A] := R[B] / R[C]  (componentwise)")                                                \
    X(OP_MUL_TF,         "mul.tf",        "RRR", "ttf", "dss", OPF_PURE,            FN_MUL,  \
      "R[A] := R[B] * R[C]  (triple * float)")                                               \
    X(OP_DIV_TF,         "div.tf",        "RRR", "ttf", "dss", OPF_PURE,            FN_DIV,  \
      "R[A] := R[B] / R[C]  (triple / float)")                                               \
    X(OP_NEG_T,          "neg.t",         "RR",  "tt",  "ds",  OPF_PURE,            FN_NEG,  \
      "R[A] := -R[B]")                                                                       \
    X(OP_DOT,            "dot",           "RRR", "ftt", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := R[B] . R[C]")                                                                 \
    X(OP_CROSS,          "cross",         "RRR", "ttt", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := R[B] ^ R[C]")                                                                 \
    X(OP_LT_F,           "lt.f",          "RRR", "fff", "dss", OPF_PURE,            FN_LT,   \
      "R[A] := R[B] <  R[C]")                                                                \
    X(OP_LE_F,           "le.f",          "RRR", "fff", "dss", OPF_PURE,            FN_LE,   \
      "R[A] := R[B] <= R[C]")                                                                \
    X(OP_GT_F,           "gt.f",          "RRR", "fff", "dss", OPF_PURE,            FN_GT,   \
      "R[A] := R[B] >  R[C]")                                                                \
    X(OP_GE_F,           "ge.f",          "RRR", "fff", "dss", OPF_PURE,            FN_GE,   \
      "R[A] := R[B] >= R[C]")                                                                \
    X(OP_EQ_F,           "eq.f",          "RRR", "fff", "dss", OPF_PURE,            FN_EQ,   \
      "R[A] := R[B] == R[C]")                                                                \
    X(OP_NE_F,           "ne.f",          "RRR", "fff", "dss", OPF_PURE,            FN_NE,   \
      "R[A] := R[B] != R[C]")                                                                \
    X(OP_EQ_T,           "eq.t",          "RRR", "ftt", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := R[B] == R[C]  (all components)")                                              \
    X(OP_NE_T,           "ne.t",          "RRR", "ftt", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := R[B] != R[C]  (any component)")                                               \
    X(OP_EQ_S,           "eq.s",          "RRR", "fss", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := strcmp(R[B], R[C]) == 0")                                                     \
    X(OP_NE_S,           "ne.s",          "RRR", "fss", "dss", OPF_PURE,            FN_NONE, \
      "R[A] := strcmp(R[B], R[C]) != 0")                                                     \
    X(OP_AND,            "and",           "RRR", "fff", "dss", OPF_PURE,            FN_AND,  \
      "R[A] := R[B] != 0 && R[C] != 0")                                                      \
    X(OP_OR,             "or",            "RRR", "fff", "dss", OPF_PURE,            FN_OR,   \
      "R[A] := R[B] != 0 || R[C] != 0")                                                      \
    X(OP_NOT,            "not",           "RR",  "ff",  "ds",  OPF_PURE,            FN_NOT,  \
      "R[A] := R[B] == 0")                                                                   \
    X(OP_JMP,            "jmp",           "L",   "-",   "-",   OPF_JUMP,            FN_NONE, \
      "pc := L")                                                                             \
    X(OP_JMP_IF,         "jmp.if",        "RL",  "f-",  "c-",  OPF_JUMP,            FN_NONE, \
      "if uniform R[A] != 0: pc := L")                                                       \
    X(OP_JMP_IFNOT,      "jmp.ifnot",     "RL",  "f-",  "c-",  OPF_JUMP,            FN_NONE, \
      "if uniform R[A] == 0: pc := L")                                                       \
    X(OP_JMP_NONE,       "jmp.none",      "L",   "-",   "-",   OPF_JUMP,            FN_NONE, \
      "if no lane of exec is on: pc := L")                                                   \
    X(OP_MASK_GET,       "mask.get",      "R",   "f",   "w",   OPF_MASK,            FN_NONE, \
      "R[A] := exec")                                                                        \
    X(OP_MASK_SET,       "mask.set",      "R",   "f",   "m",   OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := R[A]")                                                                        \
    X(OP_MASK_AND,       "mask.and",      "R",   "f",   "m",   OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := exec & (R[A] != 0)")                                                          \
    X(OP_MASK_ANDNOT,    "mask.andnot",   "R",   "f",   "m",   OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := exec & (R[A] == 0)")                                                          \
    X(OP_MASK_OR,        "mask.or",       "R",   "f",   "m",   OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := exec | R[A]")                                                                 \
    X(OP_MASK_SETANDNOT, "mask.setandnot","RR",  "ff",  "mm",  OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := R[A] & (R[B] == 0)")                                                          \
    X(OP_MASK_ADDTO,     "mask.addto",    "R",   "f",   "a",   OPF_MASK,            FN_NONE, \
      "R[A] := R[A] | exec")                                                                 \
    X(OP_MASK_CLEAR,     "mask.clear",    "",    "",    "",    OPF_MASK | OPF_EXEC, FN_NONE, \
      "exec := no lane")                                                                     \
    X(OP_MASK_ZERO,      "mask.zero",     "R",   "f",   "w",   OPF_MASK,            FN_NONE, \
      "R[A] := no lane (all points)")                                                        \
    X(OP_CALL,           "call",          "BR*", "-**", "-d*", 0,                   FN_NONE, \
      "R[A] := builtin B(R[...]); A = 0xffffffff for void")                                  \
    X(OP_END,            "end",           "",    "",    "",    OPF_END,             FN_NONE, \
      "stop this run")

/* The scalar functions of the arithmetic ops, one component at a time: x
 * and y are the sources (y unused by a unary one). The VM's kernels (vm.c)
 * and vm_fold are both expanded from these expressions, so a constant
 * folder computes exactly what the VM does; vm_truth and vm_safe_div (the
 * x/0 = 0 rule) are in kernels.h.
 *
 * F(id, name, arity, expression) */
#define VM_FN_LIST(F)                                      \
    F(FN_ADD, add, 2, x + y)                               \
    F(FN_SUB, sub, 2, x - y)                               \
    F(FN_MUL, mul, 2, x * y)                               \
    F(FN_DIV, div, 2, vm_safe_div(x, y))                   \
    F(FN_LT,  lt,  2, vm_truth(x < y))                     \
    F(FN_LE,  le,  2, vm_truth(x <= y))                    \
    F(FN_GT,  gt,  2, vm_truth(x > y))                     \
    F(FN_GE,  ge,  2, vm_truth(x >= y))                    \
    F(FN_EQ,  eq,  2, vm_truth(x == y))                    \
    F(FN_NE,  ne,  2, vm_truth(x != y))                    \
    F(FN_AND, and, 2, vm_truth((x != 0.0f) & (y != 0.0f))) \
    F(FN_OR,  or,  2, vm_truth((x != 0.0f) | (y != 0.0f))) \
    F(FN_NEG, neg, 1, -x)                                  \
    F(FN_NOT, not, 1, vm_truth(x == 0.0f))

typedef enum {
    FN_NONE,
#define F(id, name, arity, expr) id,
    VM_FN_LIST(F)
#undef F
    FN_COUNT
} VmFn;

/* The flags column. */
enum {
    OPF_PURE = 1 << 0, /* writes only its d operand, from its sources alone:
                        * dead when nothing reads the result */
    OPF_MOVE = 1 << 1, /* R[A] := R[B], a plain copy */
    OPF_JUMP = 1 << 2, /* may continue at its L operand */
    OPF_END = 1 << 3,  /* stops the run */
    OPF_MASK = 1 << 4, /* a mask op: reads or sets exec, or writes its mask
                        * register in every lane whatever exec */
    OPF_EXEC = 1 << 5, /* sets exec */
};

typedef enum {
#define X(e, mn, opnds, kinds, roles, flags, fn, doc) e,
    VM_OPCODE_LIST(X)
#undef X
    OP_COUNT
} VmOpcode;

/* One row of the list; vm_ops is indexed by opcode. */
typedef struct {
    const char *name, *operands, *kinds, *roles;
    unsigned flags;
    VmFn fn;
} VmOpInfo;

extern const VmOpInfo vm_ops[OP_COUNT];

#define VM_NO_REG 0xffffffffu
#define VM_INSN_OP(w) ((w) & 0xffffu)
#define VM_INSN_N(w) ((w) >> 16)
#define VM_INSN(op, n) ((unsigned)(op) | ((unsigned)(n) << 16))
/* A call's operands are its import, its result and its arguments, so the
 * 16-bit operand count bounds the arguments one call can pass. */
#define VM_CALL_MAX_ARGS (0xffffu - 2)

const char *vm_opcode_name(VmOpcode op);
const char *vm_opcode_format(VmOpcode op);

/* What an instruction does with the register of operand word k: reads it,
 * writes it, both, or neither (0: not a register). A call's arguments read,
 * conservatively: the builtin's signature says which it also writes. */
enum { VM_OPND_WRITE = 1, VM_OPND_READ = 2 };
unsigned vm_operand_access(VmOpcode op, uint32_t k);

/* Index of the operand word op writes as its whole result (role d), or -1. */
int vm_op_dest(VmOpcode op);

/* Folds op over constant sources as the VM computes it: b and c hold one
 * float or three, as the op's kinds say (c is unused by a unary op); out
 * gets the destination's components. 0, or -1 when op has no scalar
 * function. out may be b or c. */
int vm_fold(VmOpcode op, const float *b, const float *c, float *out);

#endif
