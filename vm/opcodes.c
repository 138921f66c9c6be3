/* opcodes.c: the mnemonic and operand-format tables of the instruction set,
 * expanded from the one X-macro list in opcodes.h. */
#include "opcodes.h"

static const char *const op_names[OP_COUNT] = {
#define X(e, mn, fmt, doc) mn,
    VM_OPCODE_LIST(X)
#undef X
};

static const char *const op_formats[OP_COUNT] = {
#define X(e, mn, fmt, doc) fmt,
    VM_OPCODE_LIST(X)
#undef X
};

const char *vm_opcode_name(VmOpcode op)
{
    return (unsigned)op < OP_COUNT ? op_names[op] : "?";
}

const char *vm_opcode_format(VmOpcode op)
{
    return (unsigned)op < OP_COUNT ? op_formats[op] : "";
}
