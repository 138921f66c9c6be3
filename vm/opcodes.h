/* opcodes.h: the VM instruction set, the one list of it.
 *
 * Instruction format: a stream of 32-bit little-endian words.
 *
 *     word 0            word 1 .. n
 *   +--------+--------+----------+----------+----
 *   | op:16  | n:16   | operand  | operand  | ...
 *   +--------+--------+----------+----------+----
 *
 * n is the number of operand words that follow. Operand formats, one letter
 * per operand in the list below:
 *   R  register index (constants are uniform registers preloaded at load)
 *   L  code address (index of an instruction's word 0 in the code array)
 *   K  immediate unsigned integer
 *   B  builtin import index (the .slo's import table)
 *   *  any number of further R operands (calls only)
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
 * X(enum, mnemonic, operand formats, meaning) */
#ifndef VM_OPCODES_H
#define VM_OPCODES_H

#define VM_OPCODE_LIST(X)                                                          \
    X(OP_NOP,        "nop",        "",     "do nothing")                              \
    X(OP_MOV_F,      "mov.f",      "RR",   "R[A] := R[B]  (float; may broadcast)")    \
    X(OP_MOV_T,      "mov.t",      "RR",   "R[A] := R[B]  (triple; may broadcast)")   \
    X(OP_MOV_S,      "mov.s",      "RR",   "R[A] := R[B]  (string, uniform)")         \
    X(OP_MOV_M,      "mov.m",      "RR",   "R[A] := R[B]  (matrix; may broadcast)")   \
    X(OP_TRIPLE,     "triple",     "RRRR", "R[A] := (R[B], R[C], R[D])")              \
    X(OP_PROMOTE,    "promote",    "RR",   "R[A] := (R[B], R[B], R[B])")              \
    X(OP_COMP,       "comp",       "RRK",  "R[A] := R[B][K]  (K in 0..2)")            \
    X(OP_SETCOMP,    "setcomp",    "RKR",  "R[A][K] := R[C]  (K in 0..2)")            \
    X(OP_ADD_F,      "add.f",      "RRR",  "R[A] := R[B] + R[C]")                     \
    X(OP_SUB_F,      "sub.f",      "RRR",  "R[A] := R[B] - R[C]")                     \
    X(OP_MUL_F,      "mul.f",      "RRR",  "R[A] := R[B] * R[C]")                     \
    X(OP_DIV_F,      "div.f",      "RRR",  "R[A] := R[B] / R[C]  (x/0 := 0)")         \
    X(OP_NEG_F,      "neg.f",      "RR",   "R[A] := -R[B]")                           \
    X(OP_ADD_T,      "add.t",      "RRR",  "R[A] := R[B] + R[C]  (componentwise)")    \
    X(OP_SUB_T,      "sub.t",      "RRR",  "R[A] := R[B] - R[C]  (componentwise)")    \
    X(OP_MUL_T,      "mul.t",      "RRR",  "R[A] := R[B] * R[C]  (componentwise)")    \
    X(OP_DIV_T,      "div.t",      "RRR",  "R[A] := R[B] / R[C]  (componentwise)")    \
    X(OP_MUL_TF,     "mul.tf",     "RRR",  "R[A] := R[B] * R[C]  (triple * float)")   \
    X(OP_DIV_TF,     "div.tf",     "RRR",  "R[A] := R[B] / R[C]  (triple / float)")   \
    X(OP_NEG_T,      "neg.t",      "RR",   "R[A] := -R[B]")                           \
    X(OP_DOT,        "dot",        "RRR",  "R[A] := R[B] . R[C]")                     \
    X(OP_CROSS,      "cross",      "RRR",  "R[A] := R[B] ^ R[C]")                     \
    X(OP_LT_F,       "lt.f",       "RRR",  "R[A] := R[B] <  R[C]")                    \
    X(OP_LE_F,       "le.f",       "RRR",  "R[A] := R[B] <= R[C]")                    \
    X(OP_GT_F,       "gt.f",       "RRR",  "R[A] := R[B] >  R[C]")                    \
    X(OP_GE_F,       "ge.f",       "RRR",  "R[A] := R[B] >= R[C]")                    \
    X(OP_EQ_F,       "eq.f",       "RRR",  "R[A] := R[B] == R[C]")                    \
    X(OP_NE_F,       "ne.f",       "RRR",  "R[A] := R[B] != R[C]")                    \
    X(OP_EQ_T,       "eq.t",       "RRR",  "R[A] := R[B] == R[C]  (all components)")  \
    X(OP_NE_T,       "ne.t",       "RRR",  "R[A] := R[B] != R[C]  (any component)")   \
    X(OP_EQ_S,       "eq.s",       "RRR",  "R[A] := strcmp(R[B], R[C]) == 0")         \
    X(OP_NE_S,       "ne.s",       "RRR",  "R[A] := strcmp(R[B], R[C]) != 0")         \
    X(OP_AND,        "and",        "RRR",  "R[A] := R[B] != 0 && R[C] != 0")          \
    X(OP_OR,         "or",         "RRR",  "R[A] := R[B] != 0 || R[C] != 0")          \
    X(OP_NOT,        "not",        "RR",   "R[A] := R[B] == 0")                       \
    X(OP_JMP,        "jmp",        "L",    "pc := L")                                 \
    X(OP_JMP_IF,     "jmp.if",     "RL",   "if uniform R[A] != 0: pc := L")           \
    X(OP_JMP_IFNOT,  "jmp.ifnot",  "RL",   "if uniform R[A] == 0: pc := L")           \
    X(OP_JMP_NONE,   "jmp.none",   "L",    "if no lane of exec is on: pc := L")       \
    X(OP_MASK_GET,   "mask.get",   "R",    "R[A] := exec")                            \
    X(OP_MASK_SET,   "mask.set",   "R",    "exec := R[A]")                            \
    X(OP_MASK_AND,   "mask.and",   "R",    "exec := exec & (R[A] != 0)")              \
    X(OP_MASK_ANDNOT,"mask.andnot","R",    "exec := exec & (R[A] == 0)")              \
    X(OP_MASK_OR,    "mask.or",    "R",    "exec := exec | R[A]")                     \
    X(OP_MASK_SETANDNOT,"mask.setandnot","RR","exec := R[A] & (R[B] == 0)")           \
    X(OP_MASK_ADDTO, "mask.addto", "R",    "R[A] := R[A] | exec")                     \
    X(OP_MASK_CLEAR, "mask.clear", "",     "exec := no lane")                         \
    X(OP_MASK_ZERO,  "mask.zero",  "R",    "R[A] := no lane (all points)")            \
    X(OP_CALL,       "call",       "BR*",  "R[A] := builtin B(R[...]); A = 0xffffffff for void") \
    X(OP_END,        "end",        "",     "stop this run")

typedef enum {
#define X(e, mn, fmt, doc) e,
    VM_OPCODE_LIST(X)
#undef X
    OP_COUNT
} VmOpcode;

#define VM_NO_REG 0xffffffffu
#define VM_INSN_OP(w) ((w) & 0xffffu)
#define VM_INSN_N(w) ((w) >> 16)
#define VM_INSN(op, n) ((unsigned)(op) | ((unsigned)(n) << 16))

const char *vm_opcode_name(VmOpcode op);
const char *vm_opcode_format(VmOpcode op);

#endif
