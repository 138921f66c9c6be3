/* slo.c: the .slo file: serialisation, the validating reader, the line
 * table query and the disassembler (slc -S).
 *
 * The writer appends little-endian words to a growable byte buffer in the
 * order slo.h documents. The reader is a cursor over the bytes that stops
 * at the first problem with "file: reason"; after the sections are read,
 * validate_code walks the instruction stream once and checks every operand
 * against the opcode's row of opcodes.h: its format, the kind of register
 * each operand must be and its role, which says how storage may flow, so
 * that the interpreter (vm.c) can run without a single check. The
 * disassembler prints one deterministic line per register, parameter,
 * import and instruction. */
#include <inttypes.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"
#include "opcodes.h"
#include "slo.h"

/* ---- writer ---------------------------------------------------------- */

typedef SL_BUF(unsigned char) Bytes;

static void put_u32(Bytes *b, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        SL_PUSH(*b, (unsigned char)(v >> (8 * i)));
}

static void put_f32(Bytes *b, float f)
{
    uint32_t v;
    memcpy(&v, &f, 4);
    put_u32(b, v);
}

static void put_str(Bytes *b, const char *s)
{
    size_t n = s ? strlen(s) : 0;
    put_u32(b, (uint32_t)n);
    for (size_t i = 0; i < n; i++)
        SL_PUSH(*b, (unsigned char)s[i]);
}

int slo_write_mem(const SloShader *s, unsigned char **buf, size_t *len)
{
    Bytes b = {0};
    for (int i = 0; i < 4; i++)
        SL_PUSH(b, (unsigned char)SLO_MAGIC[i]);
    put_u32(&b, SLO_VERSION);
    put_u32(&b, (uint32_t)s->type);
    put_str(&b, s->name);
    put_u32(&b, s->needs_globals);
    put_u32(&b, s->globals_written);
    put_u32(&b, s->needs_services);
    put_u32(&b, s->nstrings);
    for (uint32_t i = 0; i < s->nstrings; i++)
        put_str(&b, s->strings[i]);
    put_u32(&b, s->nregs);
    for (uint32_t i = 0; i < s->nregs; i++) {
        const SloReg *r = &s->regs[i];
        put_u32(&b, (uint32_t)r->type);
        put_u32(&b, (uint32_t)r->storage);
        put_u32(&b, (uint32_t)(r->global + 1));
        put_u32(&b, r->name);
        put_u32(&b, r->has_const ? 1u : 0u);
        if (!r->has_const)
            continue;
        SlKind k = sl_type_kind(r->type);
        if (k == SLK_STRING)
            put_u32(&b, r->cstr);
        else
            for (int c = 0; c < sl_kind_floats(k); c++)
                put_f32(&b, r->cval[c]);
    }
    put_u32(&b, s->nparams);
    for (uint32_t i = 0; i < s->nparams; i++) {
        const SloParam *p = &s->params[i];
        put_u32(&b, p->name);
        put_u32(&b, p->reg);
        put_u32(&b, (uint32_t)p->type);
        put_u32(&b, (uint32_t)p->storage);
        put_u32(&b, p->arraylen);
        put_u32(&b, p->is_output ? 1u : 0u);
        put_u32(&b, p->init_begin);
        put_u32(&b, p->init_end);
    }
    put_u32(&b, s->nimports);
    for (uint32_t i = 0; i < s->nimports; i++)
        put_str(&b, s->imports[i]);
    put_u32(&b, s->ncode);
    for (uint32_t i = 0; i < s->ncode; i++)
        put_u32(&b, s->code[i]);
    put_u32(&b, s->body_pc);
    put_u32(&b, s->nlines);
    uint32_t nfiles = 0;
    for (uint32_t i = 0; i < s->nlines; i++) {
        const SloLine *l = &s->lines[i];
        put_u32(&b, l->pc);
        put_u32(&b, l->file);
        put_u32(&b, l->line);
        int seen = 0;
        for (uint32_t j = 0; j < i && !seen; j++)
            seen = s->lines[j].file == l->file;
        nfiles += !seen;
    }
    put_u32(&b, nfiles);
    *buf = b.data;
    *len = (size_t)b.len;
    return 0;
}

int slo_write(const SloShader *s, const char *path, char *err, size_t errlen)
{
    unsigned char *buf;
    size_t len;
    slo_write_mem(s, &buf, &len);
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open for writing", path);
        sl_free(buf);
        return -1;
    }
    size_t w = fwrite(buf, 1, len, f);
    int bad = fclose(f) != 0 || w != len;
    sl_free(buf);
    if (bad) {
        snprintf(err, errlen, "%s: write failed", path);
        return -1;
    }
    return 0;
}

/* ---- reader ---------------------------------------------------------- */

typedef struct {
    const unsigned char *p, *end;
    const char *file;
    char *err;
    size_t errlen;
    int failed;
} Rd;

static void fail(Rd *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void fail(Rd *r, const char *fmt, ...)
{
    if (r->failed++)
        return;
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (r->err && r->errlen)
        snprintf(r->err, r->errlen, "%s: %s", r->file, msg);
}

static uint32_t rd_u32(Rd *r)
{
    if (r->failed)
        return 0;
    if (r->end - r->p < 4) {
        fail(r, "truncated file");
        r->p = r->end;
        return 0;
    }
    uint32_t v = (uint32_t)r->p[0] | (uint32_t)r->p[1] << 8 |
                 (uint32_t)r->p[2] << 16 | (uint32_t)r->p[3] << 24;
    r->p += 4;
    return v;
}

static float rd_f32(Rd *r)
{
    uint32_t v = rd_u32(r);
    float f;
    memcpy(&f, &v, 4);
    return f;
}

/* A count of elements of at least `size` bytes each: larger than what is
 * left means the file is truncated (and guards the allocation). */
static uint32_t rd_count(Rd *r, size_t size)
{
    uint32_t n = rd_u32(r);
    if (!r->failed && n > (size_t)(r->end - r->p) / size) {
        fail(r, "truncated file");
        return 0;
    }
    return n;
}

static char *rd_str(Rd *r)
{
    uint32_t n = rd_count(r, 1);
    if (r->failed)
        return NULL;
    char *s = sl_strndup((const char *)r->p, n);
    r->p += n;
    return s;
}

static int str_ok(const SloShader *s, uint32_t i) { return i < s->nstrings; }

static void read_regs(Rd *r, SloShader *s)
{
    s->nregs = rd_count(r, 20);
    s->regs = sl_calloc(s->nregs, sizeof *s->regs);
    for (uint32_t i = 0; i < s->nregs && !r->failed; i++) {
        SloReg *g = &s->regs[i];
        uint32_t type = rd_u32(r), storage = rd_u32(r), global = rd_u32(r);
        g->name = rd_u32(r);
        uint32_t has_const = rd_u32(r);
        if (r->failed)
            return;
        if (type >= SLT_COUNT || type == SLT_VOID)
            return fail(r, "register %" PRIu32 ": bad type %" PRIu32, i, type);
        if (storage > SLS_VARYING)
            return fail(r, "register %" PRIu32 ": bad storage %" PRIu32, i, storage);
        if (global > GL_COUNT)
            return fail(r, "register %" PRIu32 ": bad global %" PRIu32, i, global);
        if (has_const > 1)
            return fail(r, "register %" PRIu32 ": bad constant flag %" PRIu32, i, has_const);
        if (g->name != UINT32_MAX && !str_ok(s, g->name))
            return fail(r, "register %" PRIu32 ": name string %" PRIu32 " out of range", i, g->name);
        g->type = (SlType)type;
        g->storage = (SlStorage)storage;
        g->global = (int)global - 1;
        g->has_const = (int)has_const;
        g->cstr = UINT32_MAX;
        SlKind k = sl_type_kind(g->type);
        if (k == SLK_STRING && g->storage != SLS_UNIFORM && (g->global >= 0 || has_const))
            return fail(r, "register %" PRIu32 ": string globals and constants must be uniform", i);
        if (g->global >= 0) {
            SlType gt = sl_global_type((SlGlobal)g->global);
            if (sl_type_kind(gt) != k)
                return fail(r, "register %" PRIu32 ": global '%s' is %s, register is %s", i,
                            sl_global_name((SlGlobal)g->global), sl_type_name(gt),
                            sl_type_name(g->type));
            if (g->has_const)
                return fail(r, "register %" PRIu32 ": a global cannot be a constant", i);
        }
        if (!g->has_const)
            continue;
        if (g->storage != SLS_UNIFORM)
            return fail(r, "register %" PRIu32 ": constant registers must be uniform", i);
        if (k == SLK_STRING) {
            g->cstr = rd_u32(r);
            if (!r->failed && !str_ok(s, g->cstr))
                return fail(r, "register %" PRIu32 ": constant string %" PRIu32 " out of range",
                            i, g->cstr);
        } else {
            for (int c = 0; c < sl_kind_floats(k); c++)
                g->cval[c] = rd_f32(r);
        }
    }
}

static void read_params(Rd *r, SloShader *s)
{
    s->nparams = rd_count(r, 32);
    s->params = sl_calloc(s->nparams, sizeof *s->params);
    for (uint32_t i = 0; i < s->nparams && !r->failed; i++) {
        SloParam *p = &s->params[i];
        p->name = rd_u32(r);
        p->reg = rd_u32(r);
        uint32_t type = rd_u32(r), storage = rd_u32(r);
        p->arraylen = rd_u32(r);
        uint32_t out = rd_u32(r);
        p->init_begin = rd_u32(r);
        p->init_end = rd_u32(r);
        if (r->failed)
            return;
        if (!str_ok(s, p->name))
            return fail(r, "parameter %" PRIu32 ": name string %" PRIu32 " out of range", i, p->name);
        if (p->reg >= s->nregs)
            return fail(r, "parameter '%s': register %" PRIu32 " out of range",
                        s->strings[p->name], p->reg);
        if (type != (uint32_t)s->regs[p->reg].type || storage != (uint32_t)s->regs[p->reg].storage)
            return fail(r, "parameter '%s': type or storage differs from its register's",
                        s->strings[p->name]);
        if (out > 1)
            return fail(r, "parameter '%s': bad output flag %" PRIu32, s->strings[p->name], out);
        if (s->regs[p->reg].has_const || s->regs[p->reg].global >= 0)
            return fail(r, "parameter '%s': register is a constant or a global",
                        s->strings[p->name]);
        /* an array parameter's elements are the registers that follow, alike */
        if (p->arraylen > s->nregs - p->reg)
            return fail(r, "parameter '%s': %" PRIu32 " elements run past the registers",
                        s->strings[p->name], p->arraylen);
        for (uint32_t e = 1; e < p->arraylen; e++) {
            const SloReg *q = &s->regs[p->reg + e];
            if (q->type != s->regs[p->reg].type || q->storage != s->regs[p->reg].storage ||
                q->has_const || q->global >= 0)
                return fail(r, "parameter '%s': element %" PRIu32 " differs from the first",
                            s->strings[p->name], e);
        }
        p->type = (SlType)type;
        p->storage = (SlStorage)storage;
        p->is_output = (int)out;
    }
}

static char kind_letter(SlKind k)
{
    switch (k) {
    case SLK_FLOAT: return 'f';
    case SLK_TRIPLE: return 't';
    case SLK_STRING: return 's';
    case SLK_MATRIX: return 'm';
    default: return '?';
    }
}

static const char *kind_word(char letter)
{
    switch (letter) {
    case 'f': return "float";
    case 't': return "triple";
    case 's': return "string";
    case 'm': return "matrix";
    default: return "?";
    }
}

static SlKind reg_kind(const SloShader *s, uint32_t r) { return sl_type_kind(s->regs[r].type); }
static int reg_varying(const SloShader *s, uint32_t r) { return s->regs[r].storage == SLS_VARYING; }

static void check_call(Rd *r, const SloShader *s, uint32_t pc, const uint32_t *o, uint32_t n)
{
    if (n < 2)
        return fail(r, "code word %" PRIu32 ": 'call' needs an import and a result", pc);
    if (o[0] >= s->nimports)
        return fail(r, "code word %" PRIu32 ": import %" PRIu32 " out of range", pc, o[0]);
    const char *key = s->imports[o[0]];
    SlSignature sig;
    if (sl_builtin_signature(s->import_rows[o[0]], &sig) != 0)
        return fail(r, "code word %" PRIu32 ": bad signature of '%s'", pc, key);
    uint32_t nargs = n - 2;
    if (sig.variadic ? nargs < (uint32_t)sig.nargs : nargs != (uint32_t)sig.nargs)
        return fail(r, "code word %" PRIu32 ": '%s' takes %s%d argument%s, call passes %" PRIu32,
                    pc, key, sig.variadic ? "at least " : "", sig.nargs,
                    sig.nargs == 1 ? "" : "s", nargs);
    for (uint32_t i = 1; i < n; i++)
        if (!(i == 1 && o[i] == VM_NO_REG) && o[i] >= s->nregs)
            return fail(r, "code word %" PRIu32 ": register %" PRIu32 " out of range", pc, o[i]);
    uint32_t res = o[1];
    if (sig.ret == SLT_VOID) {
        if (res != VM_NO_REG)
            return fail(r, "code word %" PRIu32 ": '%s' returns nothing, call names a result", pc, key);
    } else {
        if (res == VM_NO_REG)
            return fail(r, "code word %" PRIu32 ": '%s' needs a result register", pc, key);
        SlKind want = sl_type_kind(sig.ret);
        if (reg_kind(s, res) != want)
            return fail(r, "code word %" PRIu32 ": result of '%s' is %s, register r%" PRIu32 " is %s",
                        pc, key, kind_word(kind_letter(want)), res,
                        kind_word(kind_letter(reg_kind(s, res))));
    }
    unsigned flags = sl_builtins[s->import_rows[o[0]]].flags;
    int wide = (res == VM_NO_REG ? !(flags & BF_PURE) : reg_varying(s, res)) || (flags & BF_VARYING);
    for (uint32_t i = 0; i < nargs; i++) {
        uint32_t a = o[2 + i];
        if (i < (uint32_t)sig.nargs) {
            SlKind want = sl_type_kind(sig.args[i]);
            if (reg_kind(s, a) != want)
                return fail(r, "code word %" PRIu32 ": argument %" PRIu32 " of '%s' is %s, expected %s",
                            pc, i + 1, key, kind_word(kind_letter(reg_kind(s, a))),
                            kind_word(kind_letter(want)));
        }
        wide |= reg_varying(s, a);
    }
    if (!wide)
        return;
    if (res != VM_NO_REG && !reg_varying(s, res))
        return fail(r, "code word %" PRIu32 ": varying value written to uniform register r%" PRIu32,
                    pc, res);
    for (uint32_t i = 0; i < (uint32_t)sig.nargs; i++)
        if (sig.is_output[i] && !reg_varying(s, o[2 + i]))
            return fail(r, "code word %" PRIu32 ": varying value written to uniform register r%" PRIu32,
                        pc, o[2 + i]);
}

static void check_insn(Rd *r, const SloShader *s, uint32_t pc, VmOpcode op, const uint32_t *o,
                       uint32_t n)
{
    const VmOpInfo *info = &vm_ops[op];
    const char *fmt = info->operands, *name = info->name;
    if (op == OP_CALL)
        return check_call(r, s, pc, o, n);
    if (n != strlen(fmt))
        return fail(r, "code word %" PRIu32 ": '%s' takes %zu operands, has %" PRIu32, pc, name,
                    strlen(fmt), n);
    int dest_uniform = 0;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t v = o[i];
        switch (fmt[i]) {
        case 'L':
            if (v >= s->ncode)
                return fail(r, "code word %" PRIu32 ": jump target %" PRIu32 " out of range", pc, v);
            break;
        case 'K':
            if (v > 2)
                return fail(r, "code word %" PRIu32 ": component %" PRIu32 " out of range 0..2", pc, v);
            break;
        case 'R': {
            if (v >= s->nregs)
                return fail(r, "code word %" PRIu32 ": register %" PRIu32 " out of range", pc, v);
            char want = info->kinds[i], have = kind_letter(reg_kind(s, v));
            if (want != have)
                return fail(r, "code word %" PRIu32 ": register r%" PRIu32 " is %s, '%s' expects %s",
                            pc, v, kind_word(have), name, kind_word(want));
            switch (info->roles[i]) {
            case 'd':
            case 'u':
                dest_uniform = !reg_varying(s, v);
                break;
            case 's':
                if (dest_uniform && reg_varying(s, v))
                    return fail(r, "code word %" PRIu32 ": varying value written to uniform register r%" PRIu32,
                                pc, o[0]);
                break;
            case 'c':
                if (reg_varying(s, v))
                    return fail(r, "code word %" PRIu32 ": '%s' condition r%" PRIu32 " must be uniform",
                                pc, name, v);
                break;
            case 'm':
            case 'w':
            case 'a':
                if (!reg_varying(s, v))
                    return fail(r, "code word %" PRIu32 ": mask operand r%" PRIu32 " must be a varying float",
                                pc, v);
                break;
            }
            break;
        }
        }
    }
}

/* Walks the code: instruction boundaries, formats, operands; then checks
 * that jump targets, the body start and the parameter ranges land on
 * instruction starts and that the last instruction is `end`. */
static void validate_code(Rd *r, SloShader *s)
{
    if (s->ncode == 0)
        return fail(r, "empty code (no 'end')");
    unsigned char *start = sl_calloc(s->ncode + 1, 1);
    uint32_t pc = 0, last = 0;
    while (pc < s->ncode && !r->failed) {
        uint32_t w = s->code[pc], op = VM_INSN_OP(w), n = VM_INSN_N(w);
        if (op >= OP_COUNT) {
            fail(r, "code word %" PRIu32 ": unknown opcode %" PRIu32, pc, op);
            break;
        }
        if (n > s->ncode - pc - 1) {
            fail(r, "code word %" PRIu32 ": instruction runs past the end of the code", pc);
            break;
        }
        start[pc] = 1;
        check_insn(r, s, pc, (VmOpcode)op, s->code + pc + 1, n);
        last = pc;
        pc += 1 + n;
    }
    start[s->ncode] = 1;
    for (pc = 0; pc < s->ncode && !r->failed; pc += 1 + VM_INSN_N(s->code[pc])) {
        const char *fmt = vm_opcode_format((VmOpcode)VM_INSN_OP(s->code[pc]));
        for (uint32_t i = 0; fmt[i] && fmt[i] != '*'; i++)
            if (fmt[i] == 'L' && !start[s->code[pc + 1 + i]])
                fail(r, "code word %" PRIu32 ": jump target %" PRIu32 " is not an instruction start",
                     pc, s->code[pc + 1 + i]);
    }
    if (!r->failed && VM_INSN_OP(s->code[last]) != OP_END)
        fail(r, "code does not end with 'end'");
    if (!r->failed && (s->body_pc >= s->ncode || !start[s->body_pc]))
        fail(r, "body start %" PRIu32 " is not an instruction start", s->body_pc);
    for (uint32_t i = 0; i < s->nparams && !r->failed; i++) {
        const SloParam *p = &s->params[i];
        if (p->init_begin > p->init_end || p->init_end > s->ncode || !start[p->init_begin] ||
            !start[p->init_end])
            fail(r, "parameter '%s': default code range %" PRIu32 "..%" PRIu32 " is not in the code",
                 s->strings[p->name], p->init_begin, p->init_end);
    }
    sl_free(start);
}

SloShader *slo_read_mem(const unsigned char *buf, size_t len, const char *name, char *err,
                        size_t errlen)
{
    Rd r = {buf, buf + len, name ? name : "(memory)", err, errlen, 0};
    if (len < 4 || memcmp(buf, SLO_MAGIC, 4) != 0) {
        fail(&r, len < 4 ? "truncated file" : "bad magic (not a .slo file)");
        return NULL;
    }
    r.p += 4;
    uint32_t version = rd_u32(&r);
    if (!r.failed && version != SLO_VERSION) {
        fail(&r, "version %" PRIu32 " not supported (this VM reads version %u)", version, SLO_VERSION);
        return NULL;
    }
    SloShader *s = sl_calloc(1, sizeof *s);
    uint32_t type = rd_u32(&r);
    if (!r.failed && type >= SL_SHADERTYPE_COUNT)
        fail(&r, "bad shader type %" PRIu32, type);
    s->type = (SlShaderType)type;
    s->name = rd_str(&r);
    s->needs_globals = rd_u32(&r);
    s->globals_written = rd_u32(&r);
    s->needs_services = rd_u32(&r);
    s->nstrings = rd_count(&r, 4);
    s->strings = sl_calloc(s->nstrings, sizeof *s->strings);
    for (uint32_t i = 0; i < s->nstrings && !r.failed; i++)
        s->strings[i] = rd_str(&r);
    if (!r.failed)
        read_regs(&r, s);
    if (!r.failed)
        read_params(&r, s);
    if (!r.failed) {
        s->nimports = rd_count(&r, 4);
        s->imports = sl_calloc(s->nimports, sizeof *s->imports);
        s->import_rows = sl_calloc(s->nimports, sizeof *s->import_rows);
        for (uint32_t i = 0; i < s->nimports && !r.failed; i++) {
            s->imports[i] = rd_str(&r);
            if (r.failed)
                break;
            s->import_rows[i] = sl_builtin_find_key(s->imports[i]);
            if (s->import_rows[i] < 0)
                fail(&r, "unknown builtin '%s'", s->imports[i]);
        }
    }
    if (!r.failed) {
        s->ncode = rd_count(&r, 4);
        s->code = sl_calloc(s->ncode, sizeof *s->code);
        for (uint32_t i = 0; i < s->ncode; i++)
            s->code[i] = rd_u32(&r);
        s->body_pc = rd_u32(&r);
    }
    if (!r.failed) {
        s->nlines = rd_count(&r, 12);
        s->lines = sl_calloc(s->nlines, sizeof *s->lines);
        for (uint32_t i = 0; i < s->nlines && !r.failed; i++) {
            SloLine *l = &s->lines[i];
            l->pc = rd_u32(&r);
            l->file = rd_u32(&r);
            l->line = rd_u32(&r);
            if (r.failed)
                break;
            if (l->pc >= s->ncode)
                fail(&r, "line table entry %" PRIu32 ": pc %" PRIu32 " out of range", i, l->pc);
            else if (!str_ok(s, l->file))
                fail(&r, "line table entry %" PRIu32 ": file string %" PRIu32 " out of range", i, l->file);
            else if (i > 0 && l->pc < s->lines[i - 1].pc)
                fail(&r, "line table entry %" PRIu32 ": not sorted by pc", i);
        }
        rd_u32(&r);
    }
    if (!r.failed && r.p != r.end)
        fail(&r, "%zu bytes of trailing data", (size_t)(r.end - r.p));
    if (!r.failed)
        validate_code(&r, s);
    if (r.failed) {
        slo_free(s);
        return NULL;
    }
    return s;
}

SloShader *slo_read(const char *path, char *err, size_t errlen)
{
    return slo_read_max(path, SLO_MAX_FILE_BYTES, err, errlen);
}

SloShader *slo_read_max(const char *path, uint64_t max, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open", path);
        return NULL;
    }
    size_t cap = 8192, len = 0, got;
    unsigned char *data = sl_malloc(cap);
    const char *why = NULL;
    while (!why && (got = fread(data + len, 1, cap - len, f)) > 0) {
        len += got;
        if (len >= 4 && len - got < 4 && memcmp(data, SLO_MAGIC, 4) != 0)
            why = "bad magic (not a .slo file)";
        else if (len > max)
            why = "too large";
        else if (len == cap)
            data = sl_realloc(data, cap *= 2);
    }
    if (!why && ferror(f))
        why = "read error";
    fclose(f);
    SloShader *s = NULL;
    if (why && strcmp(why, "too large") == 0)
        snprintf(err, errlen, "%s: more than %llu bytes, larger than any .slo file (the limit)",
                 path, (unsigned long long)max);
    else if (why)
        snprintf(err, errlen, "%s: %s", path, why);
    else
        s = slo_read_mem(data, len, path, err, errlen);
    sl_free(data);
    return s;
}

void slo_free(SloShader *s)
{
    if (!s)
        return;
    sl_free(s->name);
    for (uint32_t i = 0; s->strings && i < s->nstrings; i++)
        sl_free(s->strings[i]);
    sl_free(s->strings);
    sl_free(s->regs);
    sl_free(s->params);
    for (uint32_t i = 0; s->imports && i < s->nimports; i++)
        sl_free(s->imports[i]);
    sl_free(s->imports);
    sl_free(s->import_rows);
    sl_free(s->code);
    sl_free(s->lines);
    sl_free(s);
}

int slo_line_of(const SloShader *s, uint32_t pc, const char **file, uint32_t *line)
{
    uint32_t lo = 0, hi = s->nlines;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (s->lines[mid].pc <= pc)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo == 0 || s->lines[lo - 1].file >= s->nstrings) {
        if (file)
            *file = NULL;
        if (line)
            *line = 0;
        return -1;
    }
    if (file)
        *file = s->strings[s->lines[lo - 1].file];
    if (line)
        *line = s->lines[lo - 1].line;
    return 0;
}

/* ---- disassembler ---------------------------------------------------- */

/* Shortest %g spelling that reads back as the same float. */
static void put_float(FILE *out, float f)
{
    char buf[32];
    for (int prec = 6; prec <= 9; prec++) {
        snprintf(buf, sizeof buf, "%.*g", prec, (double)f);
        if (strtof(buf, NULL) == f)
            break;
    }
    fputs(buf, out);
}

static void put_quoted(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", out);
        else if (c == '\t')
            fputs("\\t", out);
        else if (c < 32 || c >= 127)
            fprintf(out, "\\x%02x", c);
        else
            fputc(c, out);
    }
    fputc('"', out);
}

static void put_const(FILE *out, const SloShader *s, const SloReg *g)
{
    SlKind k = sl_type_kind(g->type);
    if (k == SLK_STRING) {
        put_quoted(out, g->cstr < s->nstrings ? s->strings[g->cstr] : "");
        return;
    }
    int nf = sl_kind_floats(k);
    if (nf > 1)
        fputc('(', out);
    for (int c = 0; c < nf; c++) {
        if (c)
            fputc(' ', out);
        put_float(out, g->cval[c]);
    }
    if (nf > 1)
        fputc(')', out);
}

static const char *reg_name(const SloShader *s, uint32_t r)
{
    const SloReg *g = &s->regs[r];
    if (g->name != UINT32_MAX && g->name < s->nstrings)
        return s->strings[g->name];
    if (g->global >= 0)
        return sl_global_name((SlGlobal)g->global);
    return NULL;
}

static void put_reg(FILE *out, const SloShader *s, uint32_t r)
{
    if (r == VM_NO_REG) {
        fputc('-', out);
        return;
    }
    if (r >= s->nregs) {
        fprintf(out, "r%" PRIu32 "(?)", r);
        return;
    }
    if (s->regs[r].has_const) {
        put_const(out, s, &s->regs[r]);
        return;
    }
    const char *name = reg_name(s, r);
    fprintf(out, "r%" PRIu32, r);
    if (name)
        fprintf(out, "(%s)", name);
}

static void put_mask(FILE *out, const char *label, uint32_t bits, int nbits,
                     const char *(*name)(int))
{
    fprintf(out, "%s:", label);
    if (!bits)
        fputs(" none", out);
    for (int i = 0; i < nbits; i++)
        if (bits & (1u << i))
            fprintf(out, " %s", name(i));
    fputc('\n', out);
}

static const char *global_name_i(int i) { return sl_global_name((SlGlobal)i); }

static const char *service_name_i(int i)
{
    static const char *const names[] = {"trace", "texture", "derivatives", "lights", "print"};
    return i < 5 ? names[i] : "?";
}

void slo_disasm(const SloShader *s, FILE *out)
{
    fprintf(out, "%s %s\n", sl_shadertype_name(s->type), s->name ? s->name : "");
    put_mask(out, "needs globals", s->needs_globals, GL_COUNT, global_name_i);
    put_mask(out, "writes globals", s->globals_written, GL_COUNT, global_name_i);
    put_mask(out, "needs services", s->needs_services, 5, service_name_i);
    fprintf(out, "parameters: %" PRIu32 "\n", s->nparams);
    for (uint32_t i = 0; i < s->nparams; i++) {
        const SloParam *p = &s->params[i];
        fprintf(out, "  %s%s %s %s", p->is_output ? "output " : "",
                p->storage == SLS_VARYING ? "varying" : "uniform", sl_type_name(p->type),
                p->name < s->nstrings ? s->strings[p->name] : "?");
        if (p->arraylen)
            fprintf(out, "[%" PRIu32 "]", p->arraylen);
        fputs(" = ", out);
        put_reg(out, s, p->reg);
        fprintf(out, ", default pc %" PRIu32 "..%" PRIu32 "\n", p->init_begin, p->init_end);
    }
    fprintf(out, "registers: %" PRIu32 "\n", s->nregs);
    for (uint32_t i = 0; i < s->nregs; i++) {
        const SloReg *g = &s->regs[i];
        fprintf(out, "  r%" PRIu32 ": %c %s", i, g->storage == SLS_VARYING ? 'v' : 'u',
                sl_type_name(g->type));
        if (g->name != UINT32_MAX && g->name < s->nstrings)
            fprintf(out, " %s", s->strings[g->name]);
        if (g->global >= 0)
            fprintf(out, " (global %s)", sl_global_name((SlGlobal)g->global));
        if (g->has_const) {
            fputs(" = ", out);
            put_const(out, s, g);
        }
        fputc('\n', out);
    }
    fprintf(out, "imports: %" PRIu32 "\n", s->nimports);
    for (uint32_t i = 0; i < s->nimports; i++)
        fprintf(out, "  %" PRIu32 ": %s\n", i, s->imports[i]);
    fprintf(out, "code: %" PRIu32 " words, body at %" PRIu32 "\n", s->ncode, s->body_pc);
    const char *last_file = NULL;
    uint32_t last_line = 0;
    for (uint32_t pc = 0; pc < s->ncode;) {
        uint32_t w = s->code[pc], op = VM_INSN_OP(w), n = VM_INSN_N(w);
        if (n > s->ncode - pc - 1)
            n = s->ncode - pc - 1;
        const uint32_t *o = s->code + pc + 1;
        const char *fmt = vm_opcode_format((VmOpcode)op);
        fprintf(out, "  %" PRIu32 ": %s", pc, vm_opcode_name((VmOpcode)op));
        for (uint32_t i = 0; i < n; i++) {
            char f = fmt[0] == 'B' ? (i == 0 ? 'B' : 'R') : fmt[i < strlen(fmt) ? i : 0];
            fputs(i ? ", " : " ", out);
            if (f == 'R')
                put_reg(out, s, o[i]);
            else if (f == 'B')
                fputs(o[i] < s->nimports ? s->imports[o[i]] : "?", out);
            else
                fprintf(out, "%" PRIu32, o[i]);
        }
        const char *file;
        uint32_t line;
        if (slo_line_of(s, pc, &file, &line) == 0 &&
            (file != last_file || line != last_line)) {
            fprintf(out, "  ; %s:%" PRIu32, file, line);
            last_file = file;
            last_line = line;
        }
        fputc('\n', out);
        pc += 1 + n;
    }
}
