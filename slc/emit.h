/* emit.h: what emit.c (the lowering to instructions and the layout into
 * a SloShader) shares with opt.c (the -O2 passes over the instruction
 * list): the instruction list, the loop and function contexts of the
 * lowering, and the emitter's state. Private to those two files. */
#ifndef SLC_EMIT_H
#define SLC_EMIT_H

#include "ast.h"
#include "../vm/opcodes.h"

typedef struct {
    int op, nops, ops;     /* operands at ops[ops .. ops+nops) */
    uint32_t file, line;
    int dead;
} Insn;

typedef struct ELoop ELoop;
struct ELoop {
    ELoop *up;
    int varying;
    int cont;              /* mask register of lanes that continued */
    int out;               /* lanes that left through it to an outer loop, -1 */
    int out_at;            /* the nop at entry that becomes `mask.zero out` */
    int l_exit, l_cont;
};

typedef struct EFn EFn;
struct EFn {
    int top;               /* the shader body itself */
    int vdepth;            /* enclosing varying constructs in this function */
    int gone;              /* mask register of returned lanes, -1 */
    int saved;             /* exec at entry (inlined functions), -1 */
    int entry;             /* two nops at entry, see gone_mask */
    int ret;               /* result register, -1 */
    int l_end;
};

typedef struct {
    Slc *c;
    Program *prog;
    int opt;
    SlShaderType stype;
    SL_BUF(SloReg) regs;
    SL_BUF(unsigned char) is_temp;   /* 1 temporary, 2 local variable, 0 other */
    SL_BUF(char *) strings;
    SL_BUF(int) imports;   /* builtin rows */
    SL_BUF(Insn) code;
    SL_BUF(uint32_t) ops;
    SL_BUF(int) labels;    /* label -> instruction index */
    int greg[GL_COUNT];
    uint32_t needs, written, services;
    uint32_t needs_kept;   /* globals kernels read from the grid (P for the
                              light rows): needed even when no register is */
    uint32_t file, line;
    EFn *fn;
    ELoop *loop;
    /* hash indexes over strings and constant registers, so interning stays
     * O(1) in shaders with tens of thousands of constants */
    int *str_ix, str_cap;      /* slot: string index + 1, 0 empty */
    int *const_ix, const_cap;  /* slot: register + 1, 0 empty */
} Emit;

/* The format letter of operand i of op ('R', 'L', 'K', 'B'; a call's
 * trailing operands are 'R'), '?' past the end. */
char emit_operand_format(int op, int i);

static inline uint32_t *operands(Emit *e, const Insn *in)
{
    return e->ops.data ? e->ops.data + in->ops : NULL;
}

/* opt.c: retarget moves, propagate copies, remove dead instructions and
 * jumps to the next instruction, reuse registers by liveness. */
void opt_passes(Emit *e);

#endif
