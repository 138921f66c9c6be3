/* vm.c: the interpreter: loading a validated .slo and binding its kernels,
 * shader instances with parameter overrides, per-thread exec contexts, and
 * vm_run, which executes the bytecode once per instruction over a whole grid.
 *
 * Arrangement: memory helpers; the shader (register layout computed once at
 * load); instances; exec contexts; then the op implementations and the
 * dispatch loop. Register storage for a grid comes from the exec's arena,
 * reset per grid: a uniform register holds its floats once (triple 3,
 * matrix 16), a varying register `stride` floats per component, every
 * varying slab 64-byte aligned; registers bound to globals point straight
 * into the host's slabs. String registers hold `const char *` in a separate
 * array.
 *
 * Performance facts: dispatch is a switch paid once per instruction per
 * grid. Each arithmetic op is a counted loop over restrict slabs, reached
 * through the op's scalar function (the fn column of opcodes.h) and
 * generated from that function's expression by macro families for the
 * operand storages (k_add_f_vvu: varying destination, varying first
 * source, uniform second) with a masked twin (k_add_f_vvu_masked) that
 * blends under the exec mask; the unmasked one runs while all n lanes are
 * on (r->all_on, recomputed by every mask op).
 * Ops on triples run the float loop once per component. Less common ops
 * with uniform sources and a varying destination first broadcast the
 * uniform source into scratch. The helpers between the dispatch and a
 * kernel (mov_f, run_binary, run_unary, vview) are inlined into it: on a
 * grid of 16 points their calls cost as much as the kernel's work. The
 * loader turns the mask ops that only lead into an `end` into a jump to
 * it (skip_dead_tails), decodes every instruction once (VmDecoded: the
 * opcode, the next pc, which operands vary, the kernel row), so a run
 * does not decode them again, and runs the three mask ops
 * at each end of a varying `if`'s arm as one instruction (fuse_masks). A
 * call of a kernel of one lane body goes from the dispatch loop straight
 * to its lane function (call_plan) with a slot table the exec keeps from
 * run to run (VmShader.nplans): on 16 points working out 24 slots at every
 * call cost as much as the kernel. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "kernels.h"
#include "lights.h"
#include "opcodes.h"
#include "vm.h"

/* Work one vm_run may do before it is stopped as a runaway loop. Each
 * instruction costs 1 + (active lanes / 16), so the budget bounds time
 * whatever the grid size: a uniform while(1) stops after 2e8 dispatches
 * (well under a second), a varying loop on a 4096-point grid after ~8e5
 * instructions (~3e9 lane operations, a few seconds). A 1024-sample
 * occlusion loop on 4096 points costs 7e6 for its instructions; each ray
 * a shader traces adds 16 (op_call), so 1024 samples on 256 points add
 * 4e6 and a loop that traces forever stops after ~1e7 rays. */
#define VM_DEFAULT_INSN_LIMIT 200000000u

/* ---- memory ----------------------------------------------------------- */

float *vm_alloc_floats(size_t nfloats)
{
    size_t bytes = (nfloats * sizeof(float) + VM_ALIGN - 1) / VM_ALIGN * VM_ALIGN;
    unsigned char *raw = sl_calloc(1, bytes + VM_ALIGN + sizeof(void *));
    uintptr_t a = ((uintptr_t)(raw + sizeof(void *)) + VM_ALIGN - 1) & ~(uintptr_t)(VM_ALIGN - 1);
    ((void **)a)[-1] = raw;
    return (float *)a;
}

void vm_free(void *p)
{
    if (p)
        sl_free(((void **)p)[-1]);
}

/* ---- shaders ---------------------------------------------------------- */

/* A call site's facts that depend only on the code: the builtin's row and
 * kernel, whether the call runs over the grid (wide: a varying result or
 * argument, a void call that is not pure, an always-varying builtin),
 * whether it is given strings that vary per point (split) and then once
 * per point (per_point), whether it traces rays, whether any string
 * goes in or out (strs), and whether the kernel takes uniform arguments
 * unbroadcast (uargs, BF_UNIFORM_ARGS). */
enum { VM_PLAN_BCAST = 8 };   /* the most broadcast arguments a call with a plan has */

typedef struct {
    VmKernel kernel;
    int row;
    unsigned char wide, split, per_point, trace, strs, uargs;
    const unsigned char *pass;   /* per argument: how it is passed (ARG_*) | floats << 2 */
    /* A kernel of one lane body with no string in or out: its lane
     * functions (else NULL) and the plan of their slots, which
     * vm_run_lanes would work out from the row's signature on every call:
     * for k < nslot, slot slot[k] is component comp[k] of register reg[k],
     * a whole slab apart when vary[k] (a varying operand of a call over the
     * grid), one float apart otherwise; the uniform arguments broadcast
     * into the run's scratch (nbcast of them: register breg[b], bfloats[b]
     * components) are read from there, component comp[k] of bcast slab
     * bslab[k]. Slots 0..7 are the outputs o0..o7, slots 8..23 the inputs
     * i0..i15; a slot of none is never read. */
    const VmLanes *lanes;
    unsigned char plain;         /* lanes, and no ray traced: call_plan runs it */
    uint32_t plan;               /* its slot table's index among the exec's (lanes only) */
    unsigned char nslot, nbcast;
    unsigned char slot[24], comp[24], vary[24];
    signed char bslab[24];
    uint32_t reg[24];
    uint32_t breg[VM_PLAN_BCAST];
    unsigned char bfloats[VM_PLAN_BCAST];
} VmSite;

/* How a call passes an argument, fixed by the code: a string; its own
 * slab (varying, or a uniform one to a call of one lane or a kernel that
 * takes it as it is); a uniform value broadcast into slabs. */
enum { ARG_STRING, ARG_VARYING, ARG_UNIFORM, ARG_BROADCAST };

/* An instruction as the loader decodes it once, at its pc: its opcode (or
 * a fused one, fuse_masks), the pc after it and that pc's record (nextp),
 * its operand words (o), a jump's target record, whether each of its first
 * eight register operands varies (bit k for operand k), and for an op with
 * a scalar function the function's kernel row (a BinaryOp or UnaryOp). The
 * dispatch loop reads these instead of decoding the instruction word and
 * looking up each operand's storage on every run, and it walks from record
 * to record by pointer: the chain from one instruction to the next is two
 * loads, with no pc to keep (gcc keeps the loop's pc and counters in
 * memory when the handlers' calls leave too few registers, and a counter
 * updated in memory at every instruction chains the instructions through
 * store-to-load forwarding). */
typedef struct VmDecoded VmDecoded;
struct VmDecoded {
    union {
        const void *fns;         /* an op's kernel row; a call's VmSite */
        const VmDecoded *jump;   /* jmp, jmp.if, jmp.ifnot, jmp.none, OPX_IF, OPX_ELSE */
    };
    const VmDecoded *nextp;
    const uint32_t *o;
    uint32_t next;
    uint16_t op;
    uint8_t vary;
};

struct VmShader {
    SloShader *slo;
    uint64_t serial;          /* this load's number, unique in the process */
    VmKernel *kernels;        /* per import */
    unsigned char *varying;   /* per register: 1 when varying */
    unsigned char *floats;    /* per register: floats per lane (0 for strings) */
    uint32_t *offset;         /* per register: varying component index or uniform float index */
    uint32_t vcomps, ufloats; /* per-grid storage: varying components, uniform floats */
    uint32_t *site;           /* per pc of a call: its call-site index */
    uint32_t nsites;
    /* The slot tables of the sites with a plan live in the exec's block:
     * made whole when the block's layout changes (another shader or
     * stride), and every run only the slots of a varying global (the
     * host's slabs change from grid to grid), listed in patch as site << 5
     * | slot k. A call then passes its table as it is, in a loop or not. */
    uint32_t nplans;
    uint32_t *patch, npatch;
    uint32_t *stream;         /* per pc of a call: its ordinal among the calls of
                               * always-varying builtins (random), the call-site
                               * identity random() seeds from: it survives any
                               * change of code layout that keeps those calls
                               * in order, so images stay put across compilers */
    VmSite *sites;            /* per call site: what its call does that the code fixes */
    unsigned char *pass;      /* the sites' VmSite.pass, one after another */
    VmDecoded *dec;           /* per pc of an instruction */
    uint32_t globals;         /* the globals its calls read unnamed (BF_READS_EYE) */
    uint32_t bcast_comps;     /* broadcast scratch needed by the widest instruction */
    uint32_t max_args;        /* arguments of the call that passes most */
    /* what every run binds the same way, worked out once: */
    uint32_t *vlocal, nvlocal;/* varying registers in the run's block */
    uint32_t *ulocal, nulocal;/* uniform registers (each in the block) */
    uint32_t *vglob, nvglob;  /* varying registers bound to a global's slab */
    unsigned char *vglob_gl;  /* the global of each, one load nearer the slab */
    uint32_t *uglob, nuglob;  /* uniform registers bound to a global, no constant */
    uint32_t *vconst, nvconst;/* varying registers holding a constant */
    uint32_t *vstrs, nvstrs;  /* varying string registers */
    float *uimage;            /* ufloats: the uniform registers' constants and the
                                 parameter defaults that are one move of a constant */
    const char **simage;      /* nregs: the string registers' constants */
    unsigned char *pfolded;   /* per parameter: its default is in uimage */
    /* component views (view_components): register nregs + i reads
     * component view_comp[i] of varying triple view_of[i] in place */
    uint32_t *view_of, *view_comp, nviews;
};

/* A parameter's default that is one move of a constant into a uniform
 * register needs no code at run time: its value goes into the image. */
static int default_is_constant(const VmShader *s, const SloParam *p)
{
    const SloShader *v = s->slo;
    uint32_t pc = p->init_begin, w = v->code[pc];
    int op = (int)VM_INSN_OP(w);
    if (p->arraylen || s->varying[p->reg] || s->floats[p->reg] == 0 ||
        pc + 1 + VM_INSN_N(w) != p->init_end || VM_INSN_N(w) != 2 ||
        (op != OP_MOV_F && op != OP_MOV_T && op != OP_MOV_M))
        return 0;
    uint32_t d = v->code[pc + 1], src = v->code[pc + 2];
    return d == p->reg && !s->varying[src] && v->regs[src].has_const &&
           s->floats[src] == s->floats[d];
}

/* The per-run binding lists and the images of uniform registers. */
static void layout_images(VmShader *s)
{
    const SloShader *v = s->slo;
    s->vlocal = sl_calloc(v->nregs + 1, sizeof *s->vlocal);
    s->ulocal = sl_calloc(v->nregs + 1, sizeof *s->ulocal);
    s->vglob = sl_calloc(v->nregs + 1, sizeof *s->vglob);
    s->vglob_gl = sl_calloc(v->nregs + 1, 1);
    s->uglob = sl_calloc(v->nregs + 1, sizeof *s->uglob);
    s->vconst = sl_calloc(v->nregs + 1, sizeof *s->vconst);
    s->vstrs = sl_calloc(v->nregs + 1, sizeof *s->vstrs);
    s->uimage = sl_calloc(s->ufloats + 1, sizeof *s->uimage);
    s->simage = sl_calloc(v->nregs + 1, sizeof *s->simage);
    s->pfolded = sl_calloc(v->nparams + 1, 1);
    for (uint32_t g = 0; g < v->nregs; g++) {
        const SloReg *reg = &v->regs[g];
        if (reg->global >= 0 && s->varying[g]) {
            s->vglob_gl[s->nvglob] = (unsigned char)reg->global;
            s->vglob[s->nvglob++] = g;
            continue;
        }
        if (s->varying[g])
            s->vlocal[s->nvlocal++] = g;
        else
            s->ulocal[s->nulocal++] = g;
        if (s->floats[g] == 0 && s->varying[g])
            s->vstrs[s->nvstrs++] = g;
        if (reg->global >= 0 && !reg->has_const)
            s->uglob[s->nuglob++] = g;
        if (!reg->has_const)
            continue;
        if (s->floats[g] == 0)
            s->simage[g] = v->strings[reg->cstr];
        else if (s->varying[g])
            s->vconst[s->nvconst++] = g;
        else
            memcpy(s->uimage + s->offset[g], reg->cval, s->floats[g] * sizeof(float));
    }
    for (uint32_t i = 0; i < v->nparams; i++) {
        const SloParam *p = &v->params[i];
        if (!default_is_constant(s, p))
            continue;
        const SloReg *src = &v->regs[v->code[p->init_begin + 2]];
        memcpy(s->uimage + s->offset[p->reg], src->cval, s->floats[p->reg] * sizeof(float));
        s->pfolded[i] = 1;
    }
}

/* cs->lanes and its slot plan, in vm_run_lanes' order: the result's
 * components, then each argument the row declares, an output's to the
 * outputs, an input's to the inputs (at most 8 and 16). */
enum { VM_PLAN_ARGS = 16 };   /* the most arguments a call with a plan passes */

static void lane_plan(const VmShader *s, VmSite *cs, const uint32_t *o, int nargs)
{
    const VmLanes *ln = vm_kernel_lanes[cs->row];
    SlSignature sig;
    if (!ln || cs->split || cs->strs || nargs > VM_PLAN_ARGS || sl_builtin_signature(cs->row, &sig) != 0)
        return;
    int no = 0, ni = 0, ns = 0, nb = 0, bslab = 0;
    uint32_t res = o[1];
    for (int k = 0; res != VM_NO_REG && k < s->floats[res] && no < 8; k++, ns++) {
        cs->slot[ns] = (unsigned char)no++;
        cs->reg[ns] = res;
        cs->comp[ns] = (unsigned char)k;
        cs->vary[ns] = s->varying[res] && cs->wide;
        cs->bslab[ns] = -1;
    }
    for (int a = 0; a < nargs && a < sig.nargs; a++) {
        uint32_t g = o[2 + a];
        unsigned how = cs->pass[a] & 3u;
        int first = bslab;
        if (how == ARG_BROADCAST) {
            if (nb == VM_PLAN_BCAST)
                return;         /* no plan: the general path */
            cs->breg[nb] = g;
            cs->bfloats[nb++] = s->floats[g];
            bslab += s->floats[g];
        }
        for (int k = 0; k < s->floats[g]; k++) {
            int j = sig.is_output[a] ? (no < 8 ? no++ : -1) : (ni < 16 ? 8 + ni++ : -1);
            if (j < 0)
                continue;
            cs->slot[ns] = (unsigned char)j;
            cs->reg[ns] = g;
            cs->comp[ns] = (unsigned char)k;
            cs->vary[ns] = how == ARG_VARYING;
            cs->bslab[ns++] = (signed char)(how == ARG_BROADCAST ? first + k : -1);
        }
    }
    cs->nslot = (unsigned char)ns;
    cs->nbcast = (unsigned char)nb;
    cs->lanes = ln;
    cs->plain = !cs->trace;
}

static void site_facts(const VmShader *s, VmSite *cs, const uint32_t *o, int nargs,
                       unsigned char *pass)
{
    uint32_t res = o[1];
    int row = s->slo->import_rows[o[0]];
    unsigned flags = sl_builtins[row].flags;
    int res_str = res != VM_NO_REG && s->floats[res] == 0;
    cs->kernel = s->kernels[o[0]];
    cs->row = row;
    cs->wide = (res == VM_NO_REG ? !(flags & BF_PURE) : s->varying[res]) || (flags & BF_VARYING);
    cs->split = res_str && s->varying[res];
    cs->strs = res_str;
    for (int i = 0; i < nargs; i++) {
        uint32_t g = o[2 + i];
        cs->wide |= s->varying[g];
        cs->strs |= s->floats[g] == 0;
        cs->split |= s->floats[g] == 0 && s->varying[g];
    }
    cs->per_point = (flags & BF_PRINT) || res_str;
    cs->trace = (flags & BF_TRACE) != 0;
    cs->uargs = (flags & BF_UNIFORM_ARGS) != 0;
    for (int i = 0; i < nargs; i++) {
        uint32_t g = o[2 + i];
        int how = s->floats[g] == 0                               ? ARG_STRING
                  : !cs->wide || (cs->uargs && !s->varying[g]) ? ARG_UNIFORM
                  : s->varying[g]                                 ? ARG_VARYING
                                                                  : ARG_BROADCAST;
        pass[i] = (unsigned char)(how | s->floats[g] << 2);
    }
    cs->pass = pass;
    lane_plan(s, cs, o, nargs);
}

/* Whether the instruction at pc only leads into an `end`: after a run
 * nobody reads the exec mask or a register that is neither a global nor a
 * parameter, so a mask op that sets only exec, or a mask.get into such a
 * register, right before an `end` has no effect anyone sees (an if's mask
 * restored at the close of the body, as every illuminate's is). */
static int dead_before_end(const SloShader *v, const unsigned char *kept, uint32_t pc)
{
    uint32_t w = v->code[pc];
    VmOpcode op = (VmOpcode)VM_INSN_OP(w);
    if (op == OP_NOP)
        return 1;
    if (op == OP_MASK_GET)
        return !kept[v->code[pc + 1]];
    if (!(vm_ops[op].flags & OPF_EXEC))
        return 0;
    for (uint32_t k = 0; k < VM_INSN_N(w); k++)
        if (vm_operand_access(op, k) & VM_OPND_WRITE)
            return 0;
    return 1;
}

/* The straight runs of such instructions before each `end` of the body
 * are skipped: the first of a run with one operand word becomes a jump to
 * the `end` (the rest stay as they were, for a jump that lands among
 * them). The loader's code stays valid .slo code. */
static void skip_dead_tails(SloShader *v)
{
    unsigned char *kept = sl_calloc(v->nregs + 1, 1);
    for (uint32_t g = 0; g < v->nregs; g++)
        kept[g] = v->regs[g].global >= 0;
    for (uint32_t i = 0; i < v->nparams; i++)
        for (uint32_t e = 0; e < (v->params[i].arraylen ? v->params[i].arraylen : 1); e++)
            if (v->params[i].reg + e < v->nregs)
                kept[v->params[i].reg + e] = 1;
    uint32_t *start = sl_malloc((v->ncode + 1) * sizeof *start), ninsn = 0;
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc]))
        start[ninsn++] = pc;
    for (uint32_t j = 0; j < ninsn; j++) {
        if (VM_INSN_OP(v->code[start[j]]) != OP_END)
            continue;
        uint32_t first = j;
        while (first > 0 && start[first - 1] >= v->body_pc && dead_before_end(v, kept, start[first - 1]))
            first--;
        for (uint32_t q = first; q < j; q++)
            if (VM_INSN_N(v->code[start[q]]) == 1) {
                v->code[start[q]] = VM_INSN(OP_JMP, 1);
                v->code[start[q] + 1] = start[j];
                break;
            }
    }
    sl_free(start);
    sl_free(kept);
}

static void decode(VmShader *s);

VmShader *vm_shader_from_slo(SloShader *slo, char *err, size_t errlen)
{
    /* Re-validate through the serialised form so hand-built and compiled
     * shaders get exactly the loader's checks. */
    unsigned char *buf;
    size_t len;
    slo_write_mem(slo, &buf, &len);
    char name[160];
    snprintf(name, sizeof name, "%s.slo", slo->name ? slo->name : "shader");
    SloShader *v = slo_read_mem(buf, len, name, err, errlen);
    sl_free(buf);
    slo_free(slo);
    if (!v)
        return NULL;

    static uint64_t loads;
    VmShader *s = sl_calloc(1, sizeof *s);
    s->slo = v;
    s->serial = __atomic_add_fetch(&loads, 1, __ATOMIC_RELAXED);
    s->kernels = sl_calloc(v->nimports, sizeof *s->kernels);
    for (uint32_t i = 0; i < v->nimports; i++)
        s->kernels[i] = vm_kernels[v->import_rows[i]];
    s->varying = sl_calloc(v->nregs + v->ncode / 4 + 1, 1);   /* and the views (a comp is 4 words) */
    s->floats = sl_calloc(v->nregs + v->ncode / 4 + 1, 1);
    s->offset = sl_calloc(v->nregs, sizeof *s->offset);
    for (uint32_t r = 0; r < v->nregs; r++) {
        const SloReg *g = &v->regs[r];
        s->varying[r] = g->storage == SLS_VARYING;
        s->floats[r] = (unsigned char)sl_kind_floats(sl_type_kind(g->type));
        if (g->global >= 0 && s->varying[r])
            continue;                 /* lives in the host's slab */
        if (s->varying[r]) {
            s->offset[r] = s->vcomps;
            s->vcomps += s->floats[r];
        } else {
            s->offset[r] = s->ufloats;
            s->ufloats += s->floats[r];
        }
    }
    layout_images(s);
    skip_dead_tails(v);
    s->site = sl_calloc(v->ncode, sizeof *s->site);
    s->stream = sl_calloc(v->ncode, sizeof *s->stream);
    s->sites = sl_calloc(v->ncode / 3 + 1, sizeof *s->sites);   /* a call is >= 3 words */
    s->pass = sl_calloc(v->ncode + 1, 1);   /* an argument is >= 1 word */
    uint32_t npass = 0;
    uint32_t nstreams = 0;
    s->bcast_comps = 6;
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc])) {
        if (VM_INSN_OP(v->code[pc]) != OP_CALL)
            continue;
        VmSite *cs = &s->sites[s->nsites];
        s->site[pc] = s->nsites++;
        if (VM_INSN_N(v->code[pc]) - 2 > s->max_args)
            s->max_args = VM_INSN_N(v->code[pc]) - 2;
        int row = v->import_rows[v->code[pc + 1]];
        site_facts(s, cs, v->code + pc + 1, (int)VM_INSN_N(v->code[pc]) - 2, s->pass + npass);
        npass += VM_INSN_N(v->code[pc]) - 2;
        if (sl_builtins[row].flags & (BF_VARYING | BF_RANDOM))
            s->stream[pc] = nstreams++;
        if (sl_builtins[row].flags & BF_READS_EYE)
            s->globals |= GL_BIT(GL_E) | GL_BIT(GL_I);
        uint32_t comps = 0;
        for (uint32_t i = 2; i < VM_INSN_N(v->code[pc]); i++)
            comps += s->floats[v->code[pc + 1 + i]];
        if (comps > s->bcast_comps)
            s->bcast_comps = comps;
    }
    s->patch = sl_calloc(24 * (size_t)s->nsites + 1, sizeof *s->patch);
    for (uint32_t i = 0; i < s->nsites; i++) {
        VmSite *cs = &s->sites[i];
        if (!cs->lanes)
            continue;
        cs->plan = s->nplans++;
        for (int k = 0; k < cs->nslot; k++)
            if (cs->bslab[k] < 0 && v->regs[cs->reg[k]].global >= 0 && s->varying[cs->reg[k]])
                s->patch[s->npatch++] = i << 5 | (uint32_t)k;
    }
    decode(s);
    return s;
}

VmShader *vm_shader_load(const char *path, char *err, size_t errlen)
{
    SloShader *slo = slo_read(path, err, errlen);
    if (!slo)
        return NULL;
    VmShader *s = vm_shader_from_slo(slo, err, errlen);
    if (!s)
        return NULL;
    return s;
}

void vm_shader_free(VmShader *s)
{
    if (!s)
        return;
    slo_free(s->slo);
    sl_free(s->kernels);
    sl_free(s->varying);
    sl_free(s->floats);
    sl_free(s->view_of);
    sl_free(s->view_comp);
    sl_free(s->offset);
    sl_free(s->site);
    sl_free(s->stream);
    sl_free(s->sites);
    sl_free(s->pass);
    sl_free(s->patch);
    sl_free(s->dec);
    sl_free(s->vlocal);
    sl_free(s->ulocal);
    sl_free(s->vglob);
    sl_free(s->vglob_gl);
    sl_free(s->uglob);
    sl_free(s->vconst);
    sl_free(s->vstrs);
    sl_free(s->uimage);
    sl_free(s->simage);
    sl_free(s->pfolded);
    sl_free(s);
}

const SloShader *vm_shader_slo(const VmShader *s) { return s->slo; }

uint32_t vm_shader_globals(const VmShader *s)
{
    uint32_t m = s->globals | s->slo->needs_globals, svc = s->slo->needs_services;
    if (svc & SL_NEED_DERIVS)       /* the spacing, and calculatenormal's orientation */
        m |= GL_BIT(GL_du) | GL_BIT(GL_dv) | GL_BIT(GL_Ng) | GL_BIT(GL_dPdu) | GL_BIT(GL_dPdv);
    if (svc & SL_NEED_TEXTURE)      /* texture(map) at the default coordinates */
        m |= GL_BIT(GL_s) | GL_BIT(GL_t);
    if (svc & (SL_NEED_TRACE | SL_NEED_LIGHTS))   /* ray origins, illuminance's P */
        m |= GL_BIT(GL_P);
    return m;
}

int vm_shader_keeps_opacity(const VmShader *s)
{
    const SloShader *v = s->slo;
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc])) {
        VmOpcode op = (VmOpcode)VM_INSN_OP(v->code[pc]);
        for (uint32_t k = 0; k < VM_INSN_N(v->code[pc]); k++) {
            uint32_t g = v->code[pc + 1 + k];
            unsigned acc = vm_operand_access(op, k);
            if (!acc || g >= v->nregs || (v->regs[g].global != GL_Oi && v->regs[g].global != GL_Os))
                continue;
            if (!(acc & VM_OPND_WRITE) && op != OP_CALL)
                continue;    /* read; a call may write any argument */
            const SloReg *src = op == OP_MOV_T ? &v->regs[v->code[pc + 2]] : NULL;
            if (src && k == 0 && v->regs[g].global == GL_Oi &&
                (src->global == GL_Os || (src->has_const && !s->varying[v->code[pc + 2]] &&
                                          src->cval[0] >= 1.0f && src->cval[1] >= 1.0f &&
                                          src->cval[2] >= 1.0f)))
                continue;    /* Oi = Os, or Oi = an opaque constant */
            return 0;
        }
    }
    return 1;
}

/* ---- instances -------------------------------------------------------- */

typedef struct {
    int set;
    float *v;                 /* elements x floats per element (an array
                                 parameter's elements are consecutive registers) */
    char *s;
    char **sa;                /* a string array's elements, arraylen of them */
} VmOverride;

struct VmInstance {
    const VmShader *shader;
    VmOverride *ov;           /* per parameter */
    float *uimage;            /* the shader's image with the uniform overrides */
    unsigned char *inimage;   /* per parameter: its value is in uimage */
    uint32_t first_run;       /* the first parameter not in uimage (nparams: none) */
};

/* A run on a grid without primitive variables starts binding parameters
 * at the first one whose value is not in the image. */
static void find_first_run(VmInstance *inst)
{
    uint32_t i = 0, n = inst->shader->slo->nparams;
    while (i < n && inst->inimage[i])
        i++;
    inst->first_run = i;
}

const char *vm_instance_string(const VmInstance *inst, const char *name)
{
    const SloShader *slo = inst->shader->slo;
    for (uint32_t i = 0; i < slo->nparams; i++) {
        const SloParam *p = &slo->params[i];
        if (p->type != SLT_STRING || p->arraylen || strcmp(slo->strings[p->name], name) != 0)
            continue;
        if (inst->ov[i].set)
            return inst->ov[i].s;
        /* a constant default is one string move from a preloaded register */
        uint32_t pc = p->init_begin;
        if (p->init_end - pc != 3 || VM_INSN_OP(slo->code[pc]) != OP_MOV_S)
            return NULL;
        const SloReg *src = &slo->regs[slo->code[pc + 2]];
        return src->has_const ? slo->strings[src->cstr] : NULL;
    }
    return NULL;
}

int vm_instance_float(const VmInstance *inst, const char *name, float *out)
{
    const SloShader *slo = inst->shader->slo;
    for (uint32_t i = 0; i < slo->nparams; i++) {
        const SloParam *p = &slo->params[i];
        if (p->type != SLT_FLOAT || p->arraylen || strcmp(slo->strings[p->name], name) != 0)
            continue;
        if (inst->ov[i].set && inst->ov[i].v) {
            *out = inst->ov[i].v[0];
            return 0;
        }
        uint32_t pc = p->init_begin;
        if (p->init_end - pc != 3 || VM_INSN_OP(slo->code[pc]) != OP_MOV_F)
            return -1;
        const SloReg *src = &slo->regs[slo->code[pc + 2]];
        if (!src->has_const)
            return -1;
        *out = src->cval[0];
        return 0;
    }
    return -1;
}

VmInstance *vm_instance_new(const VmShader *s)
{
    VmInstance *inst = sl_calloc(1, sizeof *inst);
    inst->shader = s;
    inst->ov = sl_calloc(s->slo->nparams, sizeof *inst->ov);
    inst->uimage = sl_malloc((s->ufloats + 1) * sizeof *inst->uimage);
    memcpy(inst->uimage, s->uimage, (s->ufloats + 1) * sizeof *inst->uimage);
    inst->inimage = sl_malloc(s->slo->nparams + 1);
    memcpy(inst->inimage, s->pfolded, s->slo->nparams + 1);
    find_first_run(inst);
    return inst;
}

int vm_instance_set(VmInstance *inst, const char *name, SlType type, const float *vals,
                    int nvals, const char *str, char *err, size_t errlen)
{
    const SloShader *slo = inst->shader->slo;
    uint32_t i = 0;
    while (i < slo->nparams && strcmp(slo->strings[slo->params[i].name], name) != 0)
        i++;
    if (i == slo->nparams) {
        snprintf(err, errlen, "shader '%s' has no parameter '%s'", slo->name, name);
        return -1;
    }
    const SloParam *p = &slo->params[i];
    VmOverride *o = &inst->ov[i];
    SlKind want = sl_type_kind(p->type), have = sl_type_kind(type);
    int promote = want == SLK_TRIPLE && have == SLK_FLOAT;
    if (type >= SLT_COUNT || (want != have && !promote)) {
        snprintf(err, errlen, "parameter '%s' is %s, value is %s", name, sl_type_name(p->type),
                 sl_type_name(type));
        return -1;
    }
    int elems = p->arraylen ? (int)p->arraylen : 1, per = sl_kind_floats(want);
    int need = (promote ? 1 : per) * elems;
    if (want == SLK_STRING && p->arraylen) {
        snprintf(err, errlen, "parameter '%s' is a string array of %u: give %u strings", name,
                 p->arraylen, p->arraylen);
        return -1;
    }
    if (want == SLK_STRING ? !str : (!vals || nvals != need)) {
        snprintf(err, errlen, "parameter '%s' needs %d value%s, got %d", name,
                 want == SLK_STRING ? 1 : need, need == 1 ? "" : "s", want == SLK_STRING ? 0 : nvals);
        return -1;
    }
    sl_free(o->s);
    sl_free(o->v);
    o->s = NULL;
    o->v = NULL;
    if (want == SLK_STRING) {
        o->s = sl_strdup(str);
    } else {
        o->v = sl_malloc((size_t)(per * elems) * sizeof *o->v);
        for (int e = 0; e < elems; e++)
            for (int k = 0; k < per; k++)
                o->v[e * per + k] = promote ? vals[e] : vals[e * per + k];
    }
    o->set = 1;
    const VmShader *sh = inst->shader;
    int uniform = want != SLK_STRING && !sh->varying[p->reg];
    inst->inimage[i] = (unsigned char)uniform;
    find_first_run(inst);
    if (uniform)
        for (int e = 0; e < elems; e++)
            memcpy(inst->uimage + sh->offset[p->reg + (uint32_t)e], o->v + e * per,
                   (size_t)per * sizeof(float));
    return 0;
}

static void free_strings(VmOverride *o, uint32_t n)
{
    for (uint32_t e = 0; o->sa && e < n; e++)
        sl_free(o->sa[e]);
    sl_free(o->sa);
    o->sa = NULL;
}

int vm_instance_set_strings(VmInstance *inst, const char *name, const char *const *strs, int n,
                            char *err, size_t errlen)
{
    const SloShader *slo = inst->shader->slo;
    uint32_t i = 0;
    while (i < slo->nparams && strcmp(slo->strings[slo->params[i].name], name) != 0)
        i++;
    if (i == slo->nparams) {
        snprintf(err, errlen, "shader '%s' has no parameter '%s'", slo->name, name);
        return -1;
    }
    const SloParam *p = &slo->params[i];
    if (sl_type_kind(p->type) != SLK_STRING) {
        snprintf(err, errlen, "parameter '%s' is %s, value is string", name, sl_type_name(p->type));
        return -1;
    }
    uint32_t elems = p->arraylen ? p->arraylen : 1;
    if (n != (int)elems) {
        snprintf(err, errlen, "parameter '%s' needs %u string%s, got %d", name, elems,
                 elems == 1 ? "" : "s", n);
        return -1;
    }
    if (!p->arraylen)
        return vm_instance_set(inst, name, SLT_STRING, NULL, 0, strs[0], err, errlen);
    VmOverride *o = &inst->ov[i];
    free_strings(o, elems);
    o->sa = sl_calloc(elems, sizeof *o->sa);
    for (uint32_t e = 0; e < elems; e++)
        o->sa[e] = sl_strdup(strs[e]);
    o->set = 1;
    return 0;
}

void vm_instance_free(VmInstance *inst)
{
    if (!inst)
        return;
    for (uint32_t i = 0; i < inst->shader->slo->nparams; i++) {
        sl_free(inst->ov[i].s);
        sl_free(inst->ov[i].v);
        free_strings(&inst->ov[i], inst->shader->slo->params[i].arraylen);
    }
    sl_free(inst->ov);
    sl_free(inst->uimage);
    sl_free(inst->inimage);
    sl_free(inst);
}

const VmShader *vm_instance_shader(const VmInstance *inst) { return inst->shader; }

/* ---- exec contexts ---------------------------------------------------- */

struct VmExec {
    VmServices svc;
    void *host;
    VmLights *lights;         /* the light protocol's cache, or NULL */
    VmExec *parent;           /* the exec whose parameters surface() reads (the
                                 surface a light or an atmosphere runs for) */
    const VmExec *displaced;  /* the exec that ran this grid's displacement, whose
                                 output parameters displacement() reads, or NULL */
    /* the run in progress or last finished, for vm_exec_param: its
     * register storage lives in the arena until the next vm_run */
    const VmInstance *run_inst;
    float **run_rp;
    const char **run_rs;
    const char ***run_rsv;
    int run_stride;
    SlArena arena;            /* per grid, reset by vm_run */
    float *block;             /* a run's registers, scratch and register tables */
    size_t block_cap;         /* floats in block; it grows with the largest run */
    uint64_t bound;           /* the serial of the shader whose local registers the
                                 block's table points at (0: none), at stride: */
    int bound_stride;
    VmStats stats;
    uint64_t limit;
    const char *limit_hint;   /* how the host raises the limit, for the error */
    VmText text;
};

VmExec *vm_exec_new(const VmServices *svc, void *host)
{
    VmExec *e = sl_calloc(1, sizeof *e);
    if (svc)
        e->svc = *svc;
    e->host = host;
    e->limit = VM_DEFAULT_INSN_LIMIT;
    return e;
}

void vm_exec_free(VmExec *e)
{
    if (!e)
        return;
    sl_arena_free(&e->arena);
    vm_free(e->block);
    SL_BUF_FREE(e->text);
    sl_free(e);
}

void vm_exec_set_lights(VmExec *e, VmLights *lights)
{
    e->lights = lights;
    if (lights)
        vm_exec_set_parent(vm_lights_exec(lights), e);
}
void vm_exec_set_parent(VmExec *e, VmExec *parent) { e->parent = parent; }
void vm_exec_set_displaced(VmExec *e, const VmExec *disp) { e->displaced = disp; }
VmExec *vm_exec_parent(const VmExec *e) { return e->parent; }

int vm_exec_param(const VmExec *e, const char *name, int outputs_only, VmParamView *out)
{
    memset(out, 0, sizeof *out);
    if (!e || !e->run_inst || !e->run_rp)
        return -1;
    const VmShader *sh = e->run_inst->shader;
    const SloShader *slo = sh->slo;
    for (uint32_t i = 0; i < slo->nparams; i++) {
        const SloParam *p = &slo->params[i];
        if (strcmp(slo->strings[p->name], name) != 0 || p->arraylen || (outputs_only && !p->is_output))
            continue;
        out->type = p->type;
        out->varying = sh->varying[p->reg];
        out->stride = out->varying ? e->run_stride : 1;
        out->vals = e->run_rp[p->reg];
        out->str = NULL;
        if (sh->floats[p->reg] == 0)   /* a string that varies: the first point's */
            out->str = sh->varying[p->reg] ? e->run_rsv[p->reg][0] : e->run_rs[p->reg];
        return 0;
    }
    return -1;
}

void vm_exec_set_insn_limit(VmExec *e, uint64_t limit) { e->limit = limit ? limit : VM_DEFAULT_INSN_LIMIT; }
void vm_exec_set_limit_hint(VmExec *e, const char *hint) { e->limit_hint = hint; }

VmStats vm_exec_stats(const VmExec *e) { return e->stats; }

/* ---- the run state ---------------------------------------------------- */

typedef struct {
    VmExec *e;
    const VmShader *sh;
    const SloShader *slo;
    VmGrid *grid;
    int n, stride;
    float **rp;               /* per register: its storage */
    const char **rs;          /* per register: string value */
    const char ***rsv;        /* per varying string register: stride strings */
    int32_t *exec;            /* run mask, stride lanes of 0 / -1 */
    int active, all_on;
    int lo, hi;               /* the 16-lane blocks [lo, hi) hold every active lane */
    float *bcast;             /* bcast_comps * stride floats */
    float *kscratch;          /* VM_KERNEL_SCRATCH * stride floats */
    unsigned char *bytes;     /* stride bytes */
    uint32_t *site_count;
    int *site_warned;
    uint64_t insns;
    uint64_t work;            /* the runaway budget's measure, see above */
    int32_t *gmask;           /* stride lanes: the points of one split call */
    unsigned char *gdone;     /* stride bytes: the points a split call has run */
    VmSlab *args;             /* max_args: the arguments of the call being made */
    float **slots;            /* 24 per site with a plan (VmShader.nplans) */
    const char **passed;      /* max_args: a split call's string arguments */
} Run;

static const int32_t one_lane_on = -1;

/* Register g's string at lane i, whether it varies or not ("" for none). */
static const char *lane_str(const Run *r, uint32_t g, int i)
{
    const char *s = r->sh->varying[g] ? r->rsv[g][i] : r->rs[g];
    return s ? s : "";
}

static void exec_all_on(Run *r)
{
    int32_t *restrict m = r->exec;
    VM_FOR(i, r->n, m[i] = -1);
    r->active = r->n;
    r->all_on = 1;
    r->lo = 0;
    r->hi = r->n;
}

/* Component stride of register g. */
static inline int cstride(const Run *r, uint32_t g) { return r->sh->varying[g] ? r->stride : 1; }
static inline float *comp(const Run *r, uint32_t g, int k) { return r->rp[g] + k * cstride(r, g); }

/* ---- op families ------------------------------------------------------ */

/* Long copies go to memcpy, whose wider moves win beyond a few hundred
 * lanes; short ones are inlined (a call costs more than 16 lanes' copy). */
static void copy_v(float *restrict d_, const float *restrict s_, int n)
{
    if (n > 256) {
        memcpy(d_, s_, (size_t)n * sizeof(float));
        return;
    }
    float *d = VM_ALIGNED(d_);
    const float *s = VM_ALIGNED(s_);
    VM_FOR(i, n, d[i] = s[i]);
}
static void copy_v_masked(float *restrict d_, const float *restrict s_, const int32_t *restrict m_, int n)
{
    float *d = VM_ALIGNED(d_);
    const float *s = VM_ALIGNED(s_);
    const int32_t *m = VM_ALIGNED(m_);
    VM_FOR(i, n, d[i] = vm_blend(d[i], s[i], m[i]));
}
static void fill_v(float *restrict d_, float u, int n)
{
    float *d = VM_ALIGNED(d_);
    VM_FOR(i, n, d[i] = u);
}
static void fill_v_masked(float *restrict d_, float u, const int32_t *restrict m_, int n)
{
    float *d = VM_ALIGNED(d_);
    const int32_t *m = VM_ALIGNED(m_);
    VM_FOR(i, n, d[i] = vm_blend(d[i], u, m[i]));
}

/* d := s for one float component, honouring storage and the mask. A
 * masked op runs over the blocks holding active lanes only: the others
 * would keep every value (a varying loop's last rays). */
static inline __attribute__((always_inline)) void
mov_f(const Run *r, float *d, int dv, const float *s, int sv)
{
    int lo = r->lo, len = r->hi - r->lo;
    if (!dv)
        d[0] = s[0];
    else if (sv)
        r->all_on ? copy_v(d, s, r->n) : copy_v_masked(d + lo, s + lo, r->exec + lo, len);
    else
        r->all_on ? fill_v(d, s[0], r->n) : fill_v_masked(d + lo, s[0], r->exec + lo, len);
}

/* x, y: the source values; the expression computes the result. The
 * pointer parameters are restrict and re-declared aligned (VM_ALIGNED). */
#define AL(T, p) T p = VM_ALIGNED(p##_)
#define BINARY_FAMILY(name, expr)                                                        \
    static float k_##name##_f_uuu(float x, float y) { return (expr); }                   \
    static void k_##name##_f_vvv(float *restrict d_, const float *restrict b_,           \
                                 const float *restrict c_, int n)                        \
    {                                                                                    \
        AL(float *, d); AL(const float *, b); AL(const float *, c);                     \
        VM_FOR(i, n, float x = b[i]; float y = c[i]; d[i] = (expr));                     \
    }                                                                                    \
    static void k_##name##_f_vvv_masked(float *restrict d_, const float *restrict b_,    \
                                        const float *restrict c_,                        \
                                        const int32_t *restrict m_, int n)               \
    {                                                                                    \
        AL(float *, d); AL(const float *, b); AL(const float *, c);                     \
        AL(const int32_t *, m);                                                          \
        VM_FOR(i, n, float x = b[i]; float y = c[i]; d[i] = vm_blend(d[i], (expr), m[i])); \
    }                                                                                    \
    static void k_##name##_f_vvu(float *restrict d_, const float *restrict b_, float y,  \
                                 int n)                                                  \
    {                                                                                    \
        AL(float *, d); AL(const float *, b);                                           \
        VM_FOR(i, n, float x = b[i]; d[i] = (expr));                                     \
    }                                                                                    \
    static void k_##name##_f_vvu_masked(float *restrict d_, const float *restrict b_,    \
                                        float y, const int32_t *restrict m_, int n)      \
    {                                                                                    \
        AL(float *, d); AL(const float *, b); AL(const int32_t *, m);                   \
        VM_FOR(i, n, float x = b[i]; d[i] = vm_blend(d[i], (expr), m[i]));              \
    }                                                                                    \
    static void k_##name##_f_vuv(float *restrict d_, float x, const float *restrict c_,  \
                                 int n)                                                  \
    {                                                                                    \
        AL(float *, d); AL(const float *, c);                                           \
        VM_FOR(i, n, float y = c[i]; d[i] = (expr));                                     \
    }                                                                                    \
    static void k_##name##_f_vuv_masked(float *restrict d_, float x,                     \
                                        const float *restrict c_,                        \
                                        const int32_t *restrict m_, int n)               \
    {                                                                                    \
        AL(float *, d); AL(const float *, c); AL(const int32_t *, m);                   \
        VM_FOR(i, n, float y = c[i]; d[i] = vm_blend(d[i], (expr), m[i]));              \
    }

#define UNARY_FAMILY(name, expr)                                                         \
    static float k_##name##_f_uu(float x) { return (expr); }                             \
    static void k_##name##_f_vv(float *restrict d_, const float *restrict b_, int n)     \
    {                                                                                    \
        AL(float *, d); AL(const float *, b);                                           \
        VM_FOR(i, n, float x = b[i]; d[i] = (expr));                                     \
    }                                                                                    \
    static void k_##name##_f_vv_masked(float *restrict d_, const float *restrict b_,     \
                                       const int32_t *restrict m_, int n)                \
    {                                                                                    \
        AL(float *, d); AL(const float *, b); AL(const int32_t *, m);                   \
        VM_FOR(i, n, float x = b[i]; d[i] = vm_blend(d[i], (expr), m[i]));              \
    }

/* The kernel families of every scalar function of opcodes.h. */
#define FAMILY_2 BINARY_FAMILY
#define FAMILY_1 UNARY_FAMILY
#define F(id, name, arity, expr) FAMILY_##arity(name, expr)
VM_FN_LIST(F)
#undef F

typedef struct {
    float (*uuu)(float, float);
    void (*vvv)(float *, const float *, const float *, int);
    void (*vvv_masked)(float *, const float *, const float *, const int32_t *, int);
    void (*vvu)(float *, const float *, float, int);
    void (*vvu_masked)(float *, const float *, float, const int32_t *, int);
    void (*vuv)(float *, float, const float *, int);
    void (*vuv_masked)(float *, float, const float *, const int32_t *, int);
} BinaryOp;

#define BINARY_ROW(name)                                                                 \
    {k_##name##_f_uuu, k_##name##_f_vvv, k_##name##_f_vvv_masked, k_##name##_f_vvu,      \
     k_##name##_f_vvu_masked, k_##name##_f_vuv, k_##name##_f_vuv_masked}

/* Indexed by VmFn: an op reaches its kernels through its fn column. */
#define OPS_ROW_2(id, name) [id] = BINARY_ROW(name),
#define OPS_ROW_1(id, name)
static const BinaryOp binary_ops[FN_COUNT] = {
#define F(id, name, arity, expr) OPS_ROW_##arity(id, name)
    VM_FN_LIST(F)
#undef F
};
#undef OPS_ROW_2
#undef OPS_ROW_1

static inline __attribute__((always_inline)) void
run_binary(const Run *r, const BinaryOp *f, float *d, int dv, const float *b, int bv, const float *c,
           int cv)
{
    int n = r->n, lo = r->lo, len = r->hi - r->lo;
    const int32_t *m = r->exec + lo;
    if (!dv) {
        d[0] = f->uuu(b[0], c[0]);
    } else if (bv && cv) {
        r->all_on ? f->vvv(d, b, c, n) : f->vvv_masked(d + lo, b + lo, c + lo, m, len);
    } else if (bv) {
        r->all_on ? f->vvu(d, b, c[0], n) : f->vvu_masked(d + lo, b + lo, c[0], m, len);
    } else if (cv) {
        r->all_on ? f->vuv(d, b[0], c, n) : f->vuv_masked(d + lo, b[0], c + lo, m, len);
    } else {
        float u = f->uuu(b[0], c[0]);
        r->all_on ? fill_v(d, u, n) : fill_v_masked(d + lo, u, m, len);
    }
}

typedef struct {
    float (*uu)(float);
    void (*vv)(float *, const float *, int);
    void (*vv_masked)(float *, const float *, const int32_t *, int);
} UnaryOp;

#define OPS_ROW_2(id, name)
#define OPS_ROW_1(id, name) [id] = {k_##name##_f_uu, k_##name##_f_vv, k_##name##_f_vv_masked},
static const UnaryOp unary_ops[FN_COUNT] = {
#define F(id, name, arity, expr) OPS_ROW_##arity(id, name)
    VM_FN_LIST(F)
#undef F
};
#undef OPS_ROW_2
#undef OPS_ROW_1

/* The mask sequences slc emits around the body of a varying `if` (see
 * slc/emit.c), each run as one instruction in one pass over the lanes:
 *   OPX_IF     mask.get A; mask.and C; jmp.none L
 *   OPX_ELSE   mask.get T; mask.setandnot S, C; jmp.none L
 *   OPX_ENDIF  mask.get T; mask.setandnot S, C; mask.or T
 * The first instruction's record takes the fused op and the pc after the
 * third; the records of the other two stay, so a jump that lands on one of
 * them runs the code as written. Fused only when every register is varying
 * and the one written is none of those read (a lane's result then depends
 * on that lane alone, as in the sequence). */
enum { OPX_IF = OP_COUNT, OPX_ELSE, OPX_ENDIF };

static void fuse_masks(VmShader *s)
{
    const SloShader *v = s->slo;
    const uint32_t *code = v->code;
    for (uint32_t pc = 0; pc < v->ncode; pc = s->dec[pc].next) {
        VmDecoded *d = &s->dec[pc];
        uint32_t p1 = d->next, p2 = p1 < v->ncode ? s->dec[p1].next : v->ncode;
        if (d->op != OP_MASK_GET || !(d->vary & 1) || p2 >= v->ncode)
            continue;
        uint32_t a = code[pc + 1];
        int op1 = s->dec[p1].op, op2 = s->dec[p2].op;
        if (op1 == OP_MASK_AND && op2 == OP_JMP_NONE && (s->dec[p1].vary & 1) && code[p1 + 1] != a) {
            d->op = OPX_IF;
        } else if (op1 == OP_MASK_SETANDNOT && (s->dec[p1].vary & 3) == 3 && code[p1 + 1] != a &&
                   code[p1 + 2] != a) {
            if (op2 == OP_JMP_NONE)
                d->op = OPX_ELSE;
            else if (op2 == OP_MASK_OR && code[p2 + 1] == a)
                d->op = OPX_ENDIF;
            else
                continue;
        } else {
            continue;
        }
        d->next = s->dec[p2].next;
    }
}

/* Component views. `comp T, X, k` copies component k of a varying triple
 * into a varying float, most often a temporary that the next instructions
 * read once (luminance from three comps of a colour). Where the copy's
 * value dies within its straight run of code, its readers can read
 * component k of X in place instead: each such comp gets a view register
 * (nregs + i, bound each run to X's slab k), the instructions that read T
 * before T is written again read the view, and the comp is stepped over
 * (a run or a jump that starts at the comp still copies, which is the same
 * value). Conditions, checked over the instructions after the comp in the
 * run: no jump target or run entry (a parameter's code range, the body),
 * no jump, mask change or end, no write of X, no call that names T or X
 * (a call's slots were planned from its operands as written), and T
 * written again (the same lanes as the comp's: no mask change between)
 * before any of those. T is no global and no parameter, and no run stops
 * at the comp (a jump may land there too). The readers then see the values
 * the copy would have held, lane by lane. SL_VM_VIEWS=0 in the
 * environment turns the pass off. Returns the comps stepped over, by pc. */
static unsigned char *view_components(VmShader *s)
{
    SloShader *v = s->slo;
    uint32_t *code = v->code, n = v->ncode;
    unsigned char *elided = sl_calloc(n + 1, 1);
    const char *env = getenv("SL_VM_VIEWS");   /* "0": every comp copies (a check, or a doubt) */
    if (env && !strcmp(env, "0"))
        return elided;
    /* entry: where a run starts or a jump lands (bit 1), where a run
     * stops (bit 2: the walk must reach that record) */
    unsigned char *entry = sl_calloc(n + 1, 1);
    entry[v->body_pc < n ? v->body_pc : n] |= 1;
    for (uint32_t i = 0; i < v->nparams; i++) {
        entry[v->params[i].init_begin < n ? v->params[i].init_begin : n] |= 1;
        entry[v->params[i].init_end < n ? v->params[i].init_end : n] |= 3;
    }
    for (uint32_t pc = 0; pc < n; pc += 1 + VM_INSN_N(code[pc])) {
        VmOpcode op = (VmOpcode)VM_INSN_OP(code[pc]);
        const char *fmt = vm_opcode_format(op);
        for (uint32_t k = 0; fmt[k] && k < VM_INSN_N(code[pc]); k++)
            if (fmt[k] == 'L' && code[pc + 1 + k] < n)
                entry[code[pc + 1 + k]] |= 1;
    }
    unsigned char *param = sl_calloc(v->nregs + 1, 1);
    for (uint32_t i = 0; i < v->nparams; i++)
        for (uint32_t e = 0; e < (v->params[i].arraylen ? v->params[i].arraylen : 1); e++)
            if (v->params[i].reg + e < v->nregs)
                param[v->params[i].reg + e] = 1;
    uint32_t cap = n / 4 + 1, *uses = sl_malloc(2 * n * sizeof *uses);
    s->view_of = sl_malloc(cap * sizeof *s->view_of);
    s->view_comp = sl_malloc(cap * sizeof *s->view_comp);
    for (uint32_t pc = 0; pc < n; pc += 1 + VM_INSN_N(code[pc])) {
        if (VM_INSN_OP(code[pc]) != OP_COMP || VM_INSN_N(code[pc]) != 3 || (entry[pc] & 2))
            continue;
        uint32_t t = code[pc + 1], x = code[pc + 2], k = code[pc + 3];
        if (t == x || !s->varying[t] || s->floats[t] != 1 || !s->varying[x] || s->floats[x] != 3 ||
            k > 2 || v->regs[t].global >= 0 || param[t])
            continue;
        uint32_t nuses = 0;
        int dead = 0;
        for (uint32_t q = pc + 1 + VM_INSN_N(code[pc]); q < n && !dead; q += 1 + VM_INSN_N(code[q])) {
            VmOpcode qop = (VmOpcode)VM_INSN_OP(code[q]);
            const char *fmt = vm_opcode_format(qop);
            uint32_t nw = VM_INSN_N(code[q]);
            if (entry[q] || (vm_ops[qop].flags & (OPF_JUMP | OPF_END)) ||
                ((vm_ops[qop].flags & OPF_MASK) && qop != OP_MASK_GET))
                break;
            int touches = 0, writes_x = 0, writes_t = 0;
            size_t nf = strlen(fmt);
            for (uint32_t j = 0; j < nw; j++) {
                /* a call's '*' stands for all its arguments */
                char f = j < nf ? fmt[j] : nf && fmt[nf - 1] == '*' ? '*' : 0;
                if (f != 'R' && f != '*')
                    continue;
                uint32_t g = code[q + 1 + j];
                touches |= g == t || g == x;
                unsigned acc = vm_operand_access(qop, j);
                writes_x |= g == x && (acc & VM_OPND_WRITE);
                writes_t |= g == t && (acc & VM_OPND_WRITE);
            }
            if (qop == OP_CALL) {
                if (touches)
                    break;
                continue;
            }
            if (writes_x)
                break;
            for (uint32_t j = 0; j < nw && fmt[j]; j++)
                if (fmt[j] == 'R' && code[q + 1 + j] == t && (vm_operand_access(qop, j) & VM_OPND_READ))
                    uses[nuses++] = q + 1 + j;
            dead = writes_t;
        }
        if (!dead || s->nviews == cap)
            continue;
        uint32_t vr = v->nregs + s->nviews;
        s->view_of[s->nviews] = x;
        s->view_comp[s->nviews++] = k;
        s->varying[vr] = 1;
        s->floats[vr] = 1;
        for (uint32_t u = 0; u < nuses; u++)
            code[uses[u]] = vr;
        elided[pc] = 1;
    }
    sl_free(uses);
    sl_free(param);
    sl_free(entry);
    return elided;
}

static void decode(VmShader *s)
{
    const SloShader *v = s->slo;
    s->dec = sl_calloc(v->ncode + 1, sizeof *s->dec);
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc])) {
        VmDecoded *d = &s->dec[pc];
        VmOpcode op = (VmOpcode)VM_INSN_OP(v->code[pc]);
        const char *fmt = vm_opcode_format(op);
        d->op = (uint16_t)op;
        d->next = pc + 1 + VM_INSN_N(v->code[pc]);
        for (uint32_t k = 0; k < VM_INSN_N(v->code[pc]) && k < 8 && fmt[k] && fmt[k] != '*'; k++) {
            uint32_t g = v->code[pc + 1 + k];
            if (fmt[k] == 'R' && g < v->nregs && s->varying[g])
                d->vary |= (uint8_t)(1u << k);
        }
        VmFn fn = vm_ops[op].fn;
        if (fn != FN_NONE)
            d->fns = binary_ops[fn].uuu ? (const void *)&binary_ops[fn] : (const void *)&unary_ops[fn];
        if (op == OP_CALL)
            d->fns = &s->sites[s->site[pc]];
    }
    fuse_masks(s);
    unsigned char *elided = view_components(s);
    /* the walk's pointers, after fusing (which changes next); every record
     * that begins an instruction, the middles of fused sequences too (a jump
     * may land there). Targets were checked when the code was loaded. */
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc])) {
        VmDecoded *d = &s->dec[pc];
        const uint32_t *o = v->code + pc + 1;
        d->o = o;
        d->nextp = &s->dec[d->next];
        int t = d->op == OP_JMP || d->op == OP_JMP_NONE ? 0
                : d->op == OP_JMP_IF || d->op == OP_JMP_IFNOT ? 1
                : d->op == OPX_IF ? 4 : d->op == OPX_ELSE ? 5 : -1;
        if (t >= 0)
            d->jump = &s->dec[o[t]];
    }
    /* a walk steps over the comps whose value is read in place; none of
     * them is a jump's target or where a run starts or stops */
    for (uint32_t pc = 0; pc < v->ncode; pc += 1 + VM_INSN_N(v->code[pc]))
        while ((uint32_t)(s->dec[pc].nextp - s->dec) < v->ncode && elided[s->dec[pc].nextp - s->dec])
            s->dec[pc].nextp = s->dec[pc].nextp->nextp;
    sl_free(elided);
}

static inline __attribute__((always_inline)) void
run_unary(const Run *r, const UnaryOp *f, float *d, int dv, const float *b, int bv)
{
    int lo = r->lo, len = r->hi - r->lo;
    if (!dv) {
        d[0] = f->uu(b[0]);
    } else if (bv) {
        r->all_on ? f->vv(d, b, r->n) : f->vv_masked(d + lo, b + lo, r->exec + lo, len);
    } else {
        float u = f->uu(b[0]);
        r->all_on ? fill_v(d, u, r->n) : fill_v_masked(d + lo, u, r->exec + lo, len);
    }
}

/* Varying view of register g (component stride r->stride): its own
 * storage, or its uniform value broadcast into dst. */
static inline __attribute__((always_inline)) float *
vview(const Run *r, uint32_t g, float *dst)
{
    if (r->sh->varying[g])
        return r->rp[g];
    for (int k = 0; k < r->sh->floats[g]; k++)
        fill_v(dst + (size_t)k * r->stride, r->rp[g][k], r->n);
    return dst;
}

/* Ops on whole triples written once per lane: dot, cross, eq.t, ne.t. The
 * sources are read into locals before the lane's destination is written,
 * so a destination may be one of its sources. */
#define TRIPLE_LANES(r, ...)                                                          \
    do {                                                                                 \
        const int32_t *m = (r)->exec;                                                    \
        int st = (r)->stride;                                                            \
        if (!(r)->sh->varying[o[0]]) {                                                   \
            const int i = 0, on = -1, bst = 1, cst = 1;                                  \
            (void)m; (void)st;                                                           \
            __VA_ARGS__;                                                                 \
        } else {                                                                         \
            b = vview(r, o[1], (r)->bcast);                                              \
            c = vview(r, o[2], (r)->bcast + 3 * st);                                     \
            const int bst = st, cst = st;                                                \
            if ((r)->all_on)                                                             \
                VM_FOR(i, (r)->n, const int32_t on = -1; __VA_ARGS__);                   \
            else                                                                         \
                VM_FOR(i, (r)->n, const int32_t on = m[i]; __VA_ARGS__);                 \
        }                                                                                \
    } while (0)

/* dot over varying triples at b and c (component stride st) into d, under
 * the mask m or with every lane on (m NULL): restrict, aligned slabs, so
 * that it vectorises (d, a float register, is never a part of b or c). */
static void dot_lanes(float *restrict d_, const float *restrict b_, const float *restrict c_,
                      const int32_t *restrict m_, int st, int n)
{
    float *d = VM_ALIGNED(d_);
    const float *bx = VM_ALIGNED(b_), *by = VM_ALIGNED(b_ + st), *bz = VM_ALIGNED(b_ + 2 * st);
    const float *cx = VM_ALIGNED(c_), *cy = VM_ALIGNED(c_ + st), *cz = VM_ALIGNED(c_ + 2 * st);
    if (!m_) {
        VM_FOR(i, n, d[i] = bx[i] * cx[i] + by[i] * cy[i] + bz[i] * cz[i]);
        return;
    }
    const int32_t *m = VM_ALIGNED(m_);
    VM_FOR(i, n, d[i] = vm_blend(d[i], bx[i] * cx[i] + by[i] * cy[i] + bz[i] * cz[i], m[i]));
}

static void op_dot(Run *r, const uint32_t *o)
{
    float *d = r->rp[o[0]];
    if (r->sh->varying[o[0]]) {
        const float *bv = vview(r, o[1], r->bcast), *cv = vview(r, o[2], r->bcast + 3 * r->stride);
        dot_lanes(d, bv, cv, r->all_on ? NULL : r->exec, r->stride, r->n);
        return;
    }
    const float *b = r->rp[o[1]], *c = r->rp[o[2]];
    TRIPLE_LANES(r, {
        float v = b[i] * c[i] + b[bst + i] * c[cst + i] + b[2 * bst + i] * c[2 * cst + i];
        d[i] = vm_blend(d[i], v, on);
    });
}

static void op_cross(Run *r, const uint32_t *o)
{
    float *d = r->rp[o[0]];
    int dst = cstride(r, o[0]);
    const float *b = r->rp[o[1]], *c = r->rp[o[2]];
    TRIPLE_LANES(r, {
        float bx = b[i], by = b[bst + i], bz = b[2 * bst + i];
        float cx = c[i], cy = c[cst + i], cz = c[2 * cst + i];
        d[i] = vm_blend(d[i], by * cz - bz * cy, on);
        d[dst + i] = vm_blend(d[dst + i], bz * cx - bx * cz, on);
        d[2 * dst + i] = vm_blend(d[2 * dst + i], bx * cy - by * cx, on);
    });
}

static void op_eq_t(Run *r, const uint32_t *o, int want_equal)
{
    float *d = r->rp[o[0]];
    const float *b = r->rp[o[1]], *c = r->rp[o[2]];
    TRIPLE_LANES(r, {
        int eq = (b[i] == c[i]) & (b[bst + i] == c[cst + i]) & (b[2 * bst + i] == c[2 * cst + i]);
        d[i] = vm_blend(d[i], vm_truth(eq == want_equal), on);
    });
}

/* ---- calls ------------------------------------------------------------ */

/* A call given strings that vary per point: a kernel takes one string an
 * argument, so the call runs once for each set of active points that agree
 * on all of them, under a mask of those points (once a point where it
 * prints, so lines come out in the points' order, or makes a string that
 * varies). A string the kernel returns, or leaves in an output argument,
 * goes to that call's points. */
static void split_call(Run *r, VmCall *c, const uint32_t *o, int nargs, uint32_t res, int per_point,
                       VmKernel kernel)
{
    const VmShader *sh = r->sh;
    const char **passed = r->passed;
    memset(r->gdone, 0, (size_t)r->n);
    for (int i0 = 0; i0 < r->n; i0++) {
        if (!r->exec[i0] || r->gdone[i0])
            continue;
        for (int j = 0; j < r->n; j++) {
            int in = r->exec[j] && !r->gdone[j] && (!per_point || j == i0);
            for (int a = 0; in && a < nargs; a++) {
                uint32_t g = o[2 + a];
                if (sh->floats[g] == 0 && sh->varying[g])
                    in = strcmp(lane_str(r, g, j), lane_str(r, g, i0)) == 0;
            }
            r->gmask[j] = in ? -1 : 0;
            r->gdone[j] |= (unsigned char)in;
        }
        for (int a = 0; a < nargs; a++) {
            uint32_t g = o[2 + a];
            if (sh->floats[g] == 0)
                c->args[a].s = sh->varying[g] ? lane_str(r, g, i0) : r->rs[g];
            passed[a] = c->args[a].s;
        }
        c->mask = r->gmask;
        c->all_on = 0;
        kernel(c);
        for (int a = -1; a < nargs; a++) {
            uint32_t g = a < 0 ? res : o[2 + a];
            if (g == VM_NO_REG || sh->floats[g] != 0)
                continue;
            const char *v = a < 0 ? c->res.s : c->args[a].s;
            if (a >= 0 && v == passed[a])
                continue;           /* an input, or an output left alone */
            if (!sh->varying[g])
                r->rs[g] = v;
            else
                for (int j = 0; j < r->n; j++)
                    if (r->gmask[j])
                        r->rsv[g][j] = v;
        }
    }
}

/* A call of a kernel of one lane body (cs->lanes): its lane function
 * called directly with the slots of the site's plan, what vm_run_lanes
 * does after the kernel's VmCall is made, with the same slabs. The
 * dispatch loop calls it straight from the call's decoded record, which
 * points at the site: no site lookup, no budget bookkeeping (such a call
 * traces no ray) and no call counter (only a VmCall passes it on). */
/* Slot k of the plan of site cs, with this run's storage. */
static inline float *plan_slot(const Run *r, const VmSite *cs, int k)
{
    size_t st = (size_t)r->stride;
    float *p = r->rp[cs->reg[k]] + (size_t)cs->comp[k] * (cs->vary[k] ? st : 1);
    return cs->bslab[k] < 0 ? p : r->bcast + (size_t)cs->bslab[k] * st;
}

/* The whole slot table of site cs: the plan's slots, the others NULL, as
 * vm_run_lanes leaves them (a lane function reads only its own, but takes
 * every slot as aligned). */
static void plan_table(const Run *r, const VmSite *cs)
{
    float **s = r->slots + (size_t)cs->plan * 24;
    for (int j = 0; j < 24; j++)
        s[j] = NULL;
    for (int k = 0; k < cs->nslot; k++)
        s[cs->slot[k]] = plan_slot(r, cs, k);
}

static __attribute__((noinline)) void call_plan(Run *r, const VmSite *cs)
{
    float **rp = r->rp;
    size_t st = (size_t)r->stride;
    int wide = cs->wide;
    float *bc = r->bcast;     /* the plan's broadcast slabs, one after another */
    for (int b = 0; b < cs->nbcast; b++)
        for (unsigned k = 0; k < cs->bfloats[b]; k++, bc += st)
            fill_v(bc, rp[cs->breg[b]][k], r->n);
    VmLaneFn f = !wide ? cs->lanes->one : r->all_on ? cs->lanes->on : cs->lanes->masked;
    f(r->slots + (size_t)cs->plan * 24, wide ? r->exec : &one_lane_on, wide ? r->n : 1, 0.0f, 0);
}

static void op_call(Run *r, uint32_t pc, const uint32_t *o, int nops)
{
    const VmShader *sh = r->sh;
    uint32_t site = sh->site[pc];
    const VmSite *cs = &sh->sites[site];
    uint32_t res = o[1];
    int nargs = nops - 2;
    int wide = cs->wide;
    if (wide && r->active == 0)
        return;
    /* a traced ray costs the runaway budget about what 16 lane-instructions do */
    if (cs->trace)
        r->work += 16u * (unsigned)r->active;
    if (cs->lanes) {
        call_plan(r, cs);
        return;
    }
    VmSlab *args = r->args;
    float *bc = r->bcast;
    for (int i = 0; i < nargs; i++) {
        uint32_t g = o[2 + i];
        VmSlab *a = &args[i];
        unsigned how = cs->pass[i] & 3u, nf = cs->pass[i] >> 2;
        a->ncomp = (int)nf;
        a->s = NULL;
        a->p = r->rp[g];
        a->cs = 1;
        a->varying = 0;
        if (how == ARG_VARYING) {
            a->cs = r->stride;
            a->varying = 1;
        } else if (how == ARG_BROADCAST) {
            for (unsigned k = 0; k < nf; k++)
                fill_v(bc + (size_t)k * r->stride, r->rp[g][k], r->n);
            a->p = bc;
            bc += (size_t)nf * r->stride;
            a->cs = r->stride;
            a->varying = 1;
        } else if (how == ARG_STRING) {
            a->p = NULL;
            a->s = r->rs[g];
        }
    }
    VmCall c;                 /* every field assigned: no block clear per call */
    c.n = wide ? r->n : 1;
    c.stride = wide ? r->stride : 1;
    c.mask = wide ? r->exec : &one_lane_on;
    c.all_on = wide ? r->all_on : 1;
    c.args = args;
    c.nargs = nargs;
    c.row = cs->row;
    c.pc = pc;
    c.stream = sh->stream[pc];
    c.count = r->site_count[site]++;
    c.warned = &r->site_warned[site];
    c.grid = r->grid;
    c.lights = r->e->lights;
    c.parent = r->e->parent;
    c.displaced = r->e->displaced;
    c.svc = &r->e->svc;
    c.host = r->e->host;
    c.slo = r->slo;
    c.scratch = r->kscratch;
    c.bytes = r->bytes;
    c.text = &r->e->text;
    c.arena = &r->e->arena;
    c.res.s = NULL;
    if (res != VM_NO_REG) {
        c.res.p = r->rp[res];
        c.res.cs = cstride(r, res);
        c.res.varying = sh->varying[res];
        c.res.ncomp = sh->floats[res];
    } else {
        c.res.p = NULL;
        c.res.cs = 0;
        c.res.varying = 0;
        c.res.ncomp = 0;
    }
    if (cs->split) {
        split_call(r, &c, o, nargs, res, cs->per_point, cs->kernel);
        return;
    }
    cs->kernel(&c);
    if (!cs->strs)
        return;
    if (res != VM_NO_REG && sh->floats[res] == 0)
        r->rs[res] = c.res.s;
    /* a kernel sets an output string argument by pointing its slab at it */
    for (int i = 0; i < nargs; i++)
        if (args[i].ncomp == 0 && args[i].s != r->rs[o[2 + i]])
            r->rs[o[2 + i]] = args[i].s;
}

/* ---- the dispatch loop ------------------------------------------------ */

/* Threaded dispatch: each op's body ends in a fetch of the next op and a
 * jump to its code (VM_NEXT), with no loop test between them. gcc merges
 * most of those tails into a few shared jumps (run_code has 5 indirect
 * jumps; -fno-crossjumping keeps 36 and measured no faster). */
#define VM_DISPATCH(op) goto *vm_labels_[op];
#define VM_CASE(op) L_##op:
#define VM_GOTO(target)                                                       \
    do {                                                                      \
        di = (target);                                                        \
        VM_FETCH();                                                           \
        goto *vm_labels_[di->op];                                             \
    } while (0)
#define VM_NEXT() VM_GOTO(di->nextp)

static int runaway(Run *r, uint32_t pc)
{
    char msg[400];
    const char *hint = r->e->limit_hint;
    snprintf(msg, sizeof msg,
             "runaway loop: stopped after %llu instructions on a grid of %d points (limit %llu%s%s)",
             (unsigned long long)r->insns, r->n, (unsigned long long)r->e->limit,
             hint ? "; raise it with " : "", hint ? hint : "");
    const char *file = NULL;
    uint32_t line = 0;
    slo_line_of(r->slo, pc, &file, &line);
    if (r->e->svc.diag)
        r->e->svc.diag(r->e->host, VM_DIAG_ERROR, file, (int)line, msg);
    else
        fprintf(stderr, "%s:%u: error: %s\n", file ? file : "?", (unsigned)line, msg);
    return -1;
}

/* An op on varying triples (whose three slabs lie back to back, vm.h) as
 * one pass over 3n lanes: when every lane is on and the grid has no
 * padding lanes between the slabs. */
#define WHOLE_TRIPLES(varying) ((varying) && r->all_on && r->n == r->stride)

/* r->lo and r->hi from the run mask: the first block with an active lane
 * and the end of the last (empty when none is active). */
static void active_span(Run *r)
{
    const int32_t *m = r->exec;
    int n = r->n, lo = 0, hi = n;
    if (r->active == 0 || r->active == n) {   /* none, or all (the end of an if) */
        r->lo = 0;
        r->hi = r->active ? n : 0;
        return;
    }
    while (lo < n && !m[lo])
        lo++;
    while (hi > lo && !m[hi - 1])
        hi--;
    r->lo = lo & ~(VM_LANES - 1);
    r->hi = (hi + VM_LANES - 1) & ~(VM_LANES - 1);
    if (r->hi > n)
        r->hi = n;
}

/* A mask op: the new mask lane by lane, counted in the same pass, and the
 * work of the instructions that follow (step) from the count. */
#define MASK_OP(...)                                                          \
    do {                                                                      \
        int32_t *restrict m = r->exec;                                        \
        int c_ = 0;                                                           \
        VM_FOR(i, r->n, __VA_ARGS__; c_ += m[i] & 1);                         \
        r->active = c_;                                                       \
        r->all_on = c_ == r->n;                                               \
        step = 1u + ((unsigned)c_ >> 4);                                      \
        active_span(r);                                                       \
    } while (0)

/* The lanes of OPX_IF: d := exec; exec &= (a != 0); the lanes left on. */
static int mask_if_lanes(float *restrict d, int32_t *restrict m, const float *restrict a, int n)
{
    int c = 0;
    VM_FOR(i, n, int32_t old = m[i]; int32_t e = old & vm_lane(a[i] != 0.0f);
           d[i] = (float)(old & 1); m[i] = e; c += e & 1);
    return c;
}

/* The lanes of OPX_ELSE (keep 0) and OPX_ENDIF (keep -1): d := exec;
 * exec := (a != 0 && b == 0) | (exec & keep); the lanes of the first part
 * (returned) and of the new exec (*on). */
static int mask_else_lanes(float *restrict d, int32_t *restrict m, const float *restrict a,
                           const float *restrict b, int32_t keep, int n, int *on)
{
    int c1 = 0, c2 = 0;
    VM_FOR(i, n, int32_t old = m[i]; int32_t e = vm_lane(a[i] != 0.0f) & vm_lane(b[i] == 0.0f);
           int32_t f = e | (old & keep); d[i] = (float)(old & 1); m[i] = f; c1 += e & 1; c2 += f & 1);
    *on = c2;
    return c1;
}

/* Runs from pc until `stop` is reached (a parameter's default) or an
 * `end` executes. The budget left, room = limit - work, counts down
 * in a register. What the loop keeps across the handlers' calls is the
 * run, its register table, the record, room, the count and the step: the
 * six registers a call leaves alone on x86-64 and AArch64 alike hold them
 * all; the operands (o) are read again through the record and the limit
 * from the exec wherever a call came between. */
#define VM_LIMIT() (r->e->limit < (uint64_t)INT64_MAX ? (int64_t)r->e->limit : INT64_MAX)
static int run_code(Run *r, uint32_t pc, uint32_t stop)
{
    const VmDecoded *stopd = stop < r->slo->ncode ? &r->sh->dec[stop] : NULL;
    float **rp = r->rp;
#define o (di->o)
#define RP(k) rp[o[k]]
#define RV(k) ((di->vary >> (k)) & 1)
#define RC(k, c) (rp[o[k]] + (c) * (RV(k) ? r->stride : 1))
    static const void *const vm_labels_[] = {
#define X(e, ...) [e] = &&L_##e,
        VM_OPCODE_LIST(X)
#undef X
        [OPX_IF] = &&L_OPX_IF,
        [OPX_ELSE] = &&L_OPX_ELSE,
        [OPX_ENDIF] = &&L_OPX_ENDIF,
    };
    uint64_t insns = r->insns;   /* kept in registers, stored on the way out */
    int64_t room = VM_LIMIT() - (int64_t)r->work;
    unsigned step = 1u + ((unsigned)r->active >> 4);   /* an instruction's work; mask ops change it */
    const VmDecoded *di = &r->sh->dec[pc];
#define VM_FETCH()                                                            \
    do {                                                                      \
        if (di == stopd)                                                      \
            goto done;                                                        \
        if (room <= 0)                                                        \
            goto stopped;                                                     \
        insns++;                                                              \
        room -= step;                                                         \
    } while (0)
    {
        VM_FETCH();
        VM_DISPATCH(di->op) {
        VM_CASE(OP_NOP)
            VM_NEXT();
        VM_CASE(OP_MOV_F)
            mov_f(r, RP(0), RV(0), RP(1), RV(1));
            VM_NEXT();
        VM_CASE(OP_MOV_T)
            if (WHOLE_TRIPLES(RV(0) && RV(1)))
                copy_v(RP(0), RP(1), 3 * r->n);
            else
                for (int c = 0; c < 3; c++)
                    mov_f(r, RC(0, c), RV(0), RC(1, c), RV(1));
            VM_NEXT();
        VM_CASE(OP_MOV_S)
            if (r->sh->varying[o[0]]) {
                for (int i = 0; i < r->n; i++)
                    if (r->exec[i])
                        r->rsv[o[0]][i] = lane_str(r, o[1], i);
            } else {
                r->rs[o[0]] = r->rs[o[1]];
            }
            VM_NEXT();
        VM_CASE(OP_MOV_M)
            for (int c = 0; c < 16; c++)
                mov_f(r, RC(0, c), RV(0), RC(1, c), RV(1));
            VM_NEXT();
        VM_CASE(OP_TRIPLE)
            for (int c = 0; c < 3; c++)
                mov_f(r, RC(0, c), RV(0), RP(1 + c), RV(1 + c));
            VM_NEXT();
        VM_CASE(OP_PROMOTE)
            for (int c = 0; c < 3; c++)
                mov_f(r, RC(0, c), RV(0), RP(1), RV(1));
            VM_NEXT();
        VM_CASE(OP_COMP)
            mov_f(r, RP(0), RV(0), RC(1, (int)o[2]), RV(1));
            VM_NEXT();
        VM_CASE(OP_SETCOMP)
            mov_f(r, RC(0, (int)o[1]), RV(0), RP(2), RV(2));
            VM_NEXT();
        VM_CASE(OP_ADD_F)
        VM_CASE(OP_SUB_F)
        VM_CASE(OP_MUL_F)
        VM_CASE(OP_DIV_F)
        VM_CASE(OP_LT_F)
        VM_CASE(OP_LE_F)
        VM_CASE(OP_GT_F)
        VM_CASE(OP_GE_F)
        VM_CASE(OP_EQ_F)
        VM_CASE(OP_NE_F)
        VM_CASE(OP_AND)
        VM_CASE(OP_OR)
            run_binary(r, di->fns, RP(0), RV(0), RP(1), RV(1), RP(2), RV(2));
            VM_NEXT();
        VM_CASE(OP_NEG_F)
        VM_CASE(OP_NOT)
            run_unary(r, di->fns, RP(0), RV(0), RP(1), RV(1));
            VM_NEXT();
        VM_CASE(OP_ADD_T)
        VM_CASE(OP_SUB_T)
        VM_CASE(OP_MUL_T)
        VM_CASE(OP_DIV_T) {
            const BinaryOp *f = di->fns;
            if (WHOLE_TRIPLES(RV(0) && RV(1) && RV(2)))
                f->vvv(RP(0), RP(1), RP(2), 3 * r->n);
            else
                for (int c = 0; c < 3; c++)
                    run_binary(r, f, RC(0, c), RV(0), RC(1, c), RV(1), RC(2, c), RV(2));
            VM_NEXT();
        }
        VM_CASE(OP_MUL_TF)
        VM_CASE(OP_DIV_TF) {
            const BinaryOp *f = di->fns;
            if (WHOLE_TRIPLES(RV(0) && RV(1) && !RV(2)))
                f->vvu(RP(0), RP(1), RP(2)[0], 3 * r->n);
            else
                for (int c = 0; c < 3; c++)
                    run_binary(r, f, RC(0, c), RV(0), RC(1, c), RV(1), RP(2), RV(2));
            VM_NEXT();
        }
        VM_CASE(OP_NEG_T) {
            const UnaryOp *f = di->fns;
            if (WHOLE_TRIPLES(RV(0) && RV(1)))
                f->vv(RP(0), RP(1), 3 * r->n);
            else
                for (int c = 0; c < 3; c++)
                    run_unary(r, f, RC(0, c), RV(0), RC(1, c), RV(1));
            VM_NEXT();
        }
        VM_CASE(OP_DOT)
            op_dot(r, o);
            VM_NEXT();
        VM_CASE(OP_CROSS)
            op_cross(r, o);
            VM_NEXT();
        VM_CASE(OP_EQ_T)
            op_eq_t(r, o, 1);
            VM_NEXT();
        VM_CASE(OP_NE_T)
            op_eq_t(r, o, 0);
            VM_NEXT();
        VM_CASE(OP_EQ_S)
        VM_CASE(OP_NE_S) {
            int want = di->op == OP_EQ_S;
            if (r->sh->varying[o[1]] || r->sh->varying[o[2]]) {
                float *d = RP(0);
                for (int i = 0; i < r->n; i++)
                    if (r->exec[i])
                        d[i] = vm_truth((strcmp(lane_str(r, o[1], i), lane_str(r, o[2], i)) == 0) == want);
            } else {
                const char *a = r->rs[o[1]], *b = r->rs[o[2]];
                int eq = strcmp(a ? a : "", b ? b : "") == 0;
                float u = vm_truth(eq == want);
                mov_f(r, RP(0), RV(0), &u, 0);
            }
            VM_NEXT();
        }
        VM_CASE(OP_JMP)
            VM_GOTO(di->jump);
        VM_CASE(OP_JMP_IF)
            VM_GOTO(RP(0)[0] != 0.0f ? di->jump : di->nextp);
        VM_CASE(OP_JMP_IFNOT)
            VM_GOTO(RP(0)[0] == 0.0f ? di->jump : di->nextp);
        VM_CASE(OP_JMP_NONE)
            VM_GOTO(r->active == 0 ? di->jump : di->nextp);
        VM_CASE(OP_MASK_GET) {
            float *restrict d = RP(0);
            const int32_t *restrict m = r->exec;
            VM_FOR(i, r->n, d[i] = (float)(m[i] & 1));
            VM_NEXT();
        }
        VM_CASE(OPX_IF)
        VM_CASE(OPX_ELSE)
        VM_CASE(OPX_ENDIF) {
            float *restrict d = RP(0);
            int32_t *restrict m = r->exec;
            if (room <= (int64_t)step) {   /* the runaway stop falls inside: one at a time */
                VM_FOR(i, r->n, d[i] = (float)(m[i] & 1));
                VM_GOTO(di + 2);   /* the record of the sequence's second op */
            }
            int c1, c2;
            if (di->op == OPX_IF)
                c1 = c2 = mask_if_lanes(d, m, rp[o[2]], r->n);
            else
                c1 = mask_else_lanes(d, m, rp[o[2]], rp[o[3]], di->op == OPX_ENDIF ? -1 : 0, r->n, &c2);
            insns += 2;
            room -= step + 1u + ((unsigned)c1 >> 4);
            r->active = c2;
            r->all_on = c2 == r->n;
            step = 1u + ((unsigned)c2 >> 4);
            active_span(r);
            VM_GOTO(di->op != OPX_ENDIF && c2 == 0 ? di->jump : di->nextp);
        }
        VM_CASE(OP_MASK_SET) {
            const float *restrict a = RP(0);
            MASK_OP(m[i] = vm_lane(a[i] != 0.0f));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_AND) {
            const float *restrict a = RP(0);
            MASK_OP(m[i] &= vm_lane(a[i] != 0.0f));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_ANDNOT) {
            const float *restrict a = RP(0);
            MASK_OP(m[i] &= vm_lane(a[i] == 0.0f));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_OR) {
            const float *restrict a = RP(0);
            MASK_OP(m[i] |= vm_lane(a[i] != 0.0f));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_SETANDNOT) {
            const float *a = RP(0), *b = RP(1);
            MASK_OP(m[i] = vm_lane(a[i] != 0.0f) & vm_lane(b[i] == 0.0f));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_ADDTO) {
            float *restrict d = RP(0);
            const int32_t *restrict m = r->exec;
            VM_FOR(i, r->n, d[i] = vm_truth((d[i] != 0.0f) | (m[i] & 1)));
            VM_NEXT();
        }
        VM_CASE(OP_MASK_CLEAR)
            memset(r->exec, 0, (size_t)r->n * sizeof *r->exec);
            r->active = 0;
            step = 1u;
            r->all_on = r->n == 0;
            r->lo = r->hi = 0;
            VM_NEXT();
        VM_CASE(OP_MASK_ZERO)
            memset(RP(0), 0, (size_t)r->n * sizeof(float));
            VM_NEXT();
        VM_CASE(OP_CALL) {
            const VmSite *cs = di->fns;
            if (cs->plain) {
                if (!cs->wide || r->active)
                    call_plan(r, cs);
                VM_NEXT();
            }
            r->work = (uint64_t)(VM_LIMIT() - room);
            op_call(r, (uint32_t)(di - r->sh->dec), o, (int)(di->next - (uint32_t)(di - r->sh->dec) - 1));
            room = VM_LIMIT() - (int64_t)r->work;
            VM_NEXT();
        }
        VM_CASE(OP_END)
            goto done;
        }
    }
stopped:
    r->insns = insns;
    r->work = (uint64_t)(VM_LIMIT() - room);
    return runaway(r, (uint32_t)(di - r->sh->dec));
done:
    r->insns = insns;
    r->work = (uint64_t)(VM_LIMIT() - room);
    return 0;
#undef VM_FETCH
#undef RP
#undef RV
#undef RC
#undef o
}



/* ---- vm_run ----------------------------------------------------------- */

/* Zeroed, VM_ALIGN-aligned arena memory for slabs. */
static void *arena_slab(SlArena *a, size_t bytes) { return sl_arena_alloc_aligned(a, bytes, VM_ALIGN); }

/* Whether the host's slab of global gl is given but not VM_ALIGN-aligned
 * (reported). */
static int misaligned(const Run *r, int gl)
{
    const float *p = r->grid->g[gl];
    if (!p || (uintptr_t)p % VM_ALIGN == 0)
        return 0;
    char msg[96];
    snprintf(msg, sizeof msg, "grid slab of global '%s' is not %d-byte aligned",
             sl_global_name((SlGlobal)gl), VM_ALIGN);
    if (r->e->svc.diag)
        r->e->svc.diag(r->e->host, VM_DIAG_ERROR, NULL, 0, msg);
    return 1;
}

/* Binds registers to storage for this grid: globals to the host's slabs
 * (a zeroed slab for one the host left NULL; a uniform register bound to a
 * global reads the first point), the rest into the exec's block, which
 * persists from run to run, as do the slot tables of the calls with a plan
 * (only their slots of the host's slabs are set again). Only what a run may read before it writes is
 * cleared: the varying registers (a lane a shader never assigns reads 0)
 * and the call sites' counters; the uniform registers come from the
 * instance's image, and the scratch, the exec mask and the register
 * tables are written before they are read. The table's entries for the
 * registers in the block stay from the last run when it was of the same
 * shader at the same stride. -1 (reported) when a slab of a global the
 * shader reads is not VM_ALIGN-aligned. */
static int bind_registers(Run *r, const VmInstance *inst)
{
    const VmShader *sh = r->sh;
    const SloShader *slo = r->slo;
    VmExec *e = r->e;
    SlArena *a = &e->arena;
    size_t st = (size_t)r->stride;
    /* one block: the varying registers, the uniform ones, then the run's
     * scratch, the register tables and the argument records of a call */
    size_t nv = sh->vcomps * st, nu = (sh->ufloats + VM_LANES) / VM_LANES * VM_LANES;
    size_t nscratch = st /* exec */ + sh->bcast_comps * st + VM_KERNEL_SCRATCH * st +
                      st /* gmask */ + st / 4 /* bytes */ + st / 4 /* gdone */;
    size_t nsite = ((size_t)sh->nsites + 2) & ~(size_t)1;   /* keeps the tables 8-byte aligned */
    size_t ntab = (3 * ((size_t)slo->nregs + 1) + sh->nviews + 24 * (size_t)sh->nplans) * sizeof(void *) /
                  sizeof(float) + 2 * nsite;
    size_t ncall = ((size_t)sh->max_args + 1) * (sizeof(VmSlab) + sizeof(void *)) / sizeof(float);
    size_t total = nv + nu + nscratch + ntab + ncall;
    if (total > e->block_cap) {
        vm_free(e->block);
        e->block = vm_alloc_floats(total);
        e->block_cap = total;
        e->bound = 0;
    }
    float *vblock = e->block;
    float *ublock = vblock + nv, *q = ublock + nu;
    memset(vblock, 0, nv * sizeof(float));
    memcpy(ublock, inst->uimage, sh->ufloats * sizeof(float));
    r->exec = (int32_t *)q, q += st;
    r->bcast = q, q += sh->bcast_comps * st;
    r->kscratch = q, q += VM_KERNEL_SCRATCH * st;
    r->gmask = (int32_t *)q, q += st;
    r->bytes = (unsigned char *)q, q += st / 4;
    r->gdone = (unsigned char *)q, q += st / 4;
    memset(q, 0, 2 * nsite * sizeof(float));
    r->site_count = (uint32_t *)q, q += nsite;
    r->site_warned = (int *)q, q += nsite;
    r->rp = (float **)q;
    r->rs = (const char **)(r->rp + slo->nregs + 1 + sh->nviews);
    r->rsv = (const char ***)(r->rs + slo->nregs + 1);
    r->args = (VmSlab *)(r->rsv + slo->nregs + 1);
    r->passed = (const char **)(r->args + sh->max_args + 1);
    r->slots = (float **)(r->passed + sh->max_args + 1);
    float *zero_slab[GL_COUNT];   /* valid where the bit of made is set */
    uint32_t made = 0;
    memcpy(r->rs, sh->simage, slo->nregs * sizeof *r->rs);
    int relaid = e->bound != sh->serial || e->bound_stride != r->stride;
    if (relaid) {
        for (uint32_t k = 0; k < sh->nvlocal; k++)
            r->rp[sh->vlocal[k]] = vblock + sh->offset[sh->vlocal[k]] * st;
        for (uint32_t k = 0; k < sh->nulocal; k++)
            r->rp[sh->ulocal[k]] = ublock + sh->offset[sh->ulocal[k]];
        e->bound = sh->serial;
        e->bound_stride = r->stride;
    }
    uintptr_t addr = 0;       /* the host's slabs' addresses or'ed: one alignment test */
    int holes = 0;            /* globals the host left NULL */
    for (uint32_t k = 0; k < sh->nvglob; k++) {
        int gl = sh->vglob_gl[k];
        float *p = gl == GL_ncomps ? NULL : r->grid->g[gl];
        addr |= (uintptr_t)p;
        holes |= p == NULL;
        r->rp[sh->vglob[k]] = p;
    }
    for (uint32_t k = 0; holes && k < sh->nvglob; k++) {
        uint32_t g = sh->vglob[k];
        int gl = sh->vglob_gl[k];
        if (r->rp[g])
            continue;
        if (!(made & GL_BIT(gl))) {
            made |= GL_BIT(gl);
            zero_slab[gl] = arena_slab(a, sh->floats[g] * st * sizeof(float) + 4);
            if (gl == GL_ncomps)
                for (size_t i = 0; i < st; i++)
                    zero_slab[gl][i] = 3.0f;
        }
        r->rp[g] = zero_slab[gl];
    }
    for (uint32_t k = 0; k < sh->nuglob; k++) {
        uint32_t g = sh->uglob[k];
        int gl = slo->regs[g].global;
        addr |= (uintptr_t)r->grid->g[gl];
        if (gl == GL_ncomps)
            r->rp[g][0] = 3.0f;     /* colours have 3 components, whatever the host */
        else if (r->grid->g[gl])
            for (int c = 0; c < sh->floats[g]; c++)
                r->rp[g][c] = r->grid->g[gl][c * st];
    }
    if (addr % VM_ALIGN) {
        for (uint32_t k = 0; k < sh->nvglob; k++)
            if (misaligned(r, slo->regs[sh->vglob[k]].global))
                return -1;
        for (uint32_t k = 0; k < sh->nuglob; k++)
            if (misaligned(r, slo->regs[sh->uglob[k]].global))
                return -1;
    }
    for (uint32_t k = 0; k < sh->nviews; k++)
        r->rp[slo->nregs + k] = r->rp[sh->view_of[k]] + sh->view_comp[k] * st;
    for (uint32_t k = 0; k < sh->nvconst; k++) {
        uint32_t g = sh->vconst[k];
        memcpy(r->rp[g], slo->regs[g].cval, sh->floats[g] * sizeof(float));
    }
    for (uint32_t k = 0; k < sh->nvstrs; k++)
        r->rsv[sh->vstrs[k]] = sl_arena_alloc(a, st * sizeof **r->rsv);
    if (relaid) {
        for (uint32_t i = 0; i < sh->nsites; i++)
            if (sh->sites[i].lanes)
                plan_table(r, &sh->sites[i]);
    } else {
        for (uint32_t j = 0; j < sh->npatch; j++) {
            const VmSite *cs = &sh->sites[sh->patch[j] >> 5];
            int k = (int)(sh->patch[j] & 31u);
            r->slots[(size_t)cs->plan * 24 + cs->slot[k]] = plan_slot(r, cs, k);
        }
    }
    return 0;
}

static void set_param(Run *r, const SloParam *p, const VmOverride *ov)
{
    uint32_t g0 = p->reg;
    int nf = r->sh->floats[g0];
    if (nf == 0) {
        uint32_t elems = p->arraylen ? p->arraylen : 1;
        for (uint32_t e = 0; e < elems; e++) {
            const char *v = ov->sa ? ov->sa[e] : ov->s;
            if (r->sh->varying[g0 + e])
                for (int i = 0; i < r->n; i++)
                    r->rsv[g0 + e][i] = v;
            else
                r->rs[g0 + e] = v;
        }
        return;
    }
    uint32_t elems = p->arraylen ? p->arraylen : 1;
    for (uint32_t e = 0; e < elems; e++) {
        uint32_t g = g0 + e;
        for (int k = 0; k < nf; k++) {
            if (r->sh->varying[g])
                fill_v(comp(r, g, k), ov->v[e * (uint32_t)nf + (uint32_t)k], r->n);
            else
                r->rp[g][k] = ov->v[e * (uint32_t)nf + (uint32_t)k];
        }
    }
}

/* The grid's primitive variable for parameter p, NULL when it has none.
 * A variable of another type or length is left unused with a warning. */
static const VmPrimvar *find_primvar(Run *r, const SloParam *p)
{
    const char *name = r->slo->strings[p->name];
    for (int i = 0; i < r->grid->nprimvars; i++) {
        const VmPrimvar *pv = &r->grid->primvars[i];
        if (strcmp(pv->name, name) != 0)
            continue;
        int pt = sl_type_kind(p->type) == SLK_TRIPLE && p->type != SLT_COLOR;
        int vt = sl_type_kind(pv->type) == SLK_TRIPLE && pv->type != SLT_COLOR;
        if ((pv->type == p->type || (pt && vt)) && (uint32_t)pv->arraylen == p->arraylen &&
            (pv->type != SLT_STRING || !pv->varying))
            return pv;
        char msg[256];
        snprintf(msg, sizeof msg, "primitive variable '%s' (%s%s) does not fit parameter '%s' "
                 "(%s%s) of shader '%s' (ignored)", pv->name, sl_type_name(pv->type),
                 pv->arraylen ? "[]" : "", name, sl_type_name(p->type), p->arraylen ? "[]" : "",
                 r->slo->name);
        if (r->e->svc.diag)
            r->e->svc.diag(r->e->host, VM_DIAG_WARNING, NULL, 0, msg);
        return NULL;
    }
    return NULL;
}

/* Parameter p from primitive variable pv: a varying variable fills a
 * varying register point by point (a uniform register takes its first
 * point, with a warning); a uniform one fills or broadcasts. */
static void set_primvar(Run *r, const SloParam *p, const VmPrimvar *pv)
{
    uint32_t g0 = p->reg;
    int nf = r->sh->floats[g0];
    uint32_t elems = p->arraylen ? p->arraylen : 1;
    if (nf == 0) {
        for (uint32_t e = 0; e < elems; e++)
            r->rs[g0 + e] = pv->s[e];
        return;
    }
    size_t st = (size_t)r->stride;
    if (pv->varying && !r->sh->varying[g0] && r->e->svc.diag) {
        char msg[256];
        snprintf(msg, sizeof msg, "primitive variable '%s' varies over the surface but parameter "
                 "'%s' of shader '%s' is uniform: it takes the value at one point",
                 pv->name, pv->name, r->slo->name);
        r->e->svc.diag(r->e->host, VM_DIAG_WARNING, NULL, 0, msg);
    }
    for (uint32_t e = 0; e < elems; e++) {
        uint32_t g = g0 + e;
        for (int k = 0; k < nf; k++) {
            size_t c = e * (size_t)nf + (size_t)k;
            if (!pv->varying) {
                if (r->sh->varying[g])
                    fill_v(comp(r, g, k), pv->v[c], r->n);
                else
                    r->rp[g][k] = pv->v[c];
            } else if (r->sh->varying[g]) {
                memcpy(comp(r, g, k), pv->v + c * st, sizeof(float) * (size_t)r->n);
            } else {
                r->rp[g][k] = pv->v[c * st];
            }
        }
    }
}

/* After an error: no NaN or infinity left in what the host reads back. */
static void scrub_outputs(Run *r)
{
    for (uint32_t g = 0; g < r->slo->nregs; g++) {
        int gl = r->slo->regs[g].global;
        if (gl < 0 || !r->sh->varying[g] || !r->grid->g[gl])
            continue;
        for (int k = 0; k < r->sh->floats[g]; k++) {
            float *p = comp(r, g, k);
            for (int i = 0; i < r->n; i++)
                if (!isfinite(p[i]))
                    p[i] = 0.0f;
        }
    }
}

int vm_run(VmExec *e, const VmInstance *inst, VmGrid *grid)
{
    const VmShader *sh = inst->shader;
    const SloShader *slo = sh->slo;
    Run r;                    /* bind_registers sets the storage fields */
    r.e = e;
    r.sh = sh;
    r.slo = slo;
    r.grid = grid;
    r.n = grid->n;
    r.stride = grid->stride;
    r.active = r.all_on = 0;
    r.lo = r.hi = 0;
    r.insns = r.work = 0;
    e->stats.grids++;
    if (r.n <= 0)
        return 0;
    if (r.stride < r.n || r.stride % VM_LANES) {
        if (e->svc.diag)
            e->svc.diag(e->host, VM_DIAG_ERROR, NULL, 0, "grid stride is not vm_pad(n)");
        return -1;
    }
    sl_arena_reset(&e->arena);
    if (bind_registers(&r, inst) != 0) {
        e->run_inst = NULL;     /* the block no longer holds the last run's registers */
        return -1;
    }
    e->stats.points += (uint64_t)r.n;
    if (e->lights)
        vm_lights_reset(e->lights);
    e->run_inst = inst;
    e->run_rp = r.rp;
    e->run_rs = r.rs;
    e->run_rsv = r.rsv;
    e->run_stride = r.stride;
    int rc = 0;
    for (uint32_t i = grid->nprimvars ? 0 : inst->first_run; i < slo->nparams && rc == 0; i++) {
        const SloParam *p = &slo->params[i];
        const VmPrimvar *pv = grid->nprimvars ? find_primvar(&r, p) : NULL;
        if (pv) {
            set_primvar(&r, p, pv);
        } else if (inst->inimage[i]) {
            continue;           /* bound with the uniform image */
        } else if (inst->ov[i].set) {
            set_param(&r, p, &inst->ov[i]);
        } else {
            exec_all_on(&r);
            rc = run_code(&r, p->init_begin, p->init_end);
        }
    }
    if (rc == 0) {
        exec_all_on(&r);
        rc = run_code(&r, slo->body_pc, UINT32_MAX);
    }
    e->stats.insns += r.insns;
    if (rc != 0)
        scrub_outputs(&r);
    return rc;
}
