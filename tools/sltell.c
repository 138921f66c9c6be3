/* sltell.c: what a compiled shader offers, read from its .slo alone.
 *
 *   sltell [--json] [--max-size BYTES] file.slo...
 *
 * Prints the shader type and name, then each parameter: storage, type,
 * array length, output flag and default value, in the layout of aqsltell
 * (or one JSON object per file with --json, for scripts). A default is
 * recovered from the parameter's initialiser code by running it on
 * constants only: moves, promotions, component builds and the ops with a
 * scalar function (arithmetic, negation, comparisons: vm_fold computes
 * them as the VM does) whose sources are known give the value; anything
 * else (a call, a jump, a read of a global or of another parameter) makes
 * the default `<computed>`.
 * An array parameter occupies consecutive registers from its `reg`, one
 * per element. Exit status: 0, 1 when a file is missing or not a valid
 * .slo (the message names it), 2 on a usage error. A file larger than
 * --max-size BYTES (default 64 MiB) is refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../vm/opcodes.h"
#include "../vm/slo.h"

/* What the constant evaluation knows about one register. */
typedef struct {
    int known;
    float v[16];
    const char *s;
} Known;

/* Only the preloaded constants are known. */
static void known_reset(const SloShader *s, Known *k)
{
    memset(k, 0, sizeof *k * (s->nregs ? s->nregs : 1));
    for (uint32_t r = 0; r < s->nregs; r++) {
        const SloReg *g = &s->regs[r];
        if (!g->has_const)
            continue;
        k[r].known = 1;
        memcpy(k[r].v, g->cval, sizeof g->cval);
        if (sl_type_kind(g->type) == SLK_STRING)
            k[r].s = g->cstr < s->nstrings ? s->strings[g->cstr] : "";
    }
}

static int reg_ok(const SloShader *s, uint32_t r) { return r < s->nregs; }

/* Run the code in [begin, end) on constants. 0, or -1 when the code does
 * something a constant evaluation cannot follow (a jump, a mask change). */
static int fold_range(const SloShader *s, uint32_t begin, uint32_t end, Known *k)
{
    for (uint32_t pc = begin; pc < end && pc < s->ncode;) {
        uint32_t w = s->code[pc];
        VmOpcode op = (VmOpcode)VM_INSN_OP(w);
        uint32_t n = VM_INSN_N(w);
        if (op >= OP_COUNT || pc + 1 + n > s->ncode)
            return -1;
        const uint32_t *o = s->code + pc + 1;
        const char *fmt = vm_opcode_format(op);
        for (uint32_t i = 0; i < n; i++) {
            char f = i < strlen(fmt) ? fmt[i] : '*';
            if (f == 'L')
                return -1;
            if ((f == 'R' || f == '*') && o[i] != VM_NO_REG && !reg_ok(s, o[i]))
                return -1;
        }
        unsigned flags = vm_ops[op].flags;
        if (flags & (OPF_JUMP | OPF_END | OPF_EXEC))
            return -1;
        uint32_t dst = n ? o[0] : VM_NO_REG;
        Known val = {0};
        int ok = 0;
        if (flags & OPF_MOVE) {
            if (k[o[1]].known) {
                val = k[o[1]];
                ok = 1;
            }
        } else if (vm_ops[op].fn != FN_NONE) {
            int known = 1;
            for (uint32_t i = 1; i < n; i++)
                known &= k[o[i]].known;
            if (known) {
                val.known = 1;
                ok = vm_fold(op, k[o[1]].v, n > 2 ? k[o[2]].v : NULL, val.v) == 0;
            }
        }
        switch (op) {
        case OP_PROMOTE:
            if (k[o[1]].known) {
                val.known = 1;
                val.v[0] = val.v[1] = val.v[2] = k[o[1]].v[0];
                ok = 1;
            }
            break;
        case OP_TRIPLE:
            if (k[o[1]].known && k[o[2]].known && k[o[3]].known) {
                val.known = 1;
                for (int c = 0; c < 3; c++)
                    val.v[c] = k[o[1 + c]].v[0];
                ok = 1;
            }
            break;
        case OP_NOP:
            break;
        case OP_CALL:
            /* the result and every argument may change */
            for (uint32_t i = 1; i < n; i++)
                if (o[i] != VM_NO_REG && !s->regs[o[i]].has_const)
                    k[o[i]].known = 0;
            dst = VM_NO_REG;
            break;
        default:
            break;
        }
        if (dst != VM_NO_REG && op != OP_CALL && op != OP_NOP) {
            if (ok && !s->regs[dst].has_const)
                k[dst] = val;
            else if (!s->regs[dst].has_const)
                k[dst].known = 0;
        }
        pc += 1 + n;
    }
    return 0;
}

/* A float in the fewest digits that read back as the same float. */
static void put_float(FILE *out, float f)
{
    char buf[32];
    if (!isfinite(f)) {
        fputs(isnan(f) ? "nan" : f > 0 ? "inf" : "-inf", out);
        return;
    }
    for (int prec = 6; prec <= 9; prec++) {
        snprintf(buf, sizeof buf, "%.*g", prec, (double)f);
        if (strtof(buf, NULL) == f)
            break;
    }
    fputs(buf, out);
}

static void put_string(FILE *out, const char *str)
{
    fputc('"', out);
    for (const unsigned char *c = (const unsigned char *)str; *c; c++) {
        if (*c == '"' || *c == '\\')
            fprintf(out, "\\%c", *c);
        else if (*c == '\n')
            fputs("\\n", out);
        else if (*c < 32 || *c == 127)
            fprintf(out, "\\u%04x", *c);
        else
            fputc(*c, out);
    }
    fputc('"', out);
}

/* One element's value: "0.5", "[1 0 0]" (triples, matrices), "\"str\"";
 * with json, arrays use commas. */
static void put_value(FILE *out, SlType type, const Known *v, int json)
{
    SlKind kind = sl_type_kind(type);
    if (kind == SLK_STRING) {
        put_string(out, v->s ? v->s : "");
        return;
    }
    int nf = sl_kind_floats(kind);
    if (nf > 1)
        fputc('[', out);
    for (int c = 0; c < nf; c++) {
        if (c)
            fputs(json ? ", " : " ", out);
        put_float(out, v->v[c]);
    }
    if (nf > 1)
        fputc(']', out);
}

/* The default of parameter p into vals (arraylen or 1 entries); 1 when
 * every element is a constant, 0 when computed, -1 without any code. */
static int param_default(const SloShader *s, const SloParam *p, Known *k, Known *vals)
{
    uint32_t count = p->arraylen ? p->arraylen : 1;
    if (p->init_begin >= p->init_end)
        return -1;
    if (p->reg + (uint64_t)count > s->nregs)
        return 0;
    known_reset(s, k);
    if (fold_range(s, p->init_begin, p->init_end, k) != 0)
        return 0;
    for (uint32_t e = 0; e < count; e++) {
        if (!k[p->reg + e].known)
            return 0;
        vals[e] = k[p->reg + e];
    }
    return 1;
}

static const char *storage_name(SlStorage st) { return st == SLS_VARYING ? "varying" : "uniform"; }

static void tell_text(FILE *out, const SloShader *s, Known *k, Known *vals)
{
    fprintf(out, "%s \"%s\"\n", sl_shadertype_name(s->type), s->name);
    for (uint32_t i = 0; i < s->nparams; i++) {
        const SloParam *p = &s->params[i];
        fprintf(out, "    \"%s\" \"%sparameter %s %s", s->strings[p->name],
                p->is_output ? "output " : "", storage_name(p->storage), sl_type_name(p->type));
        if (p->arraylen)
            fprintf(out, "[%u]", (unsigned)p->arraylen);
        fputs("\"\n\t\tDefault value: ", out);
        int d = param_default(s, p, k, vals);
        if (d < 0) {
            fputs("<none>", out);
        } else if (d == 0) {
            fputs("<computed>", out);
        } else {
            uint32_t count = p->arraylen ? p->arraylen : 1;
            if (p->arraylen)
                fputs("{", out);
            for (uint32_t e = 0; e < count; e++) {
                if (e)
                    fputs(", ", out);
                put_value(out, p->type, &vals[e], 0);
            }
            if (p->arraylen)
                fputs("}", out);
        }
        fputc('\n', out);
    }
}

static void tell_json(FILE *out, const SloShader *s, Known *k, Known *vals)
{
    fprintf(out, "{\"type\": \"%s\", \"name\": ", sl_shadertype_name(s->type));
    put_string(out, s->name);
    fputs(", \"parameters\": [", out);
    for (uint32_t i = 0; i < s->nparams; i++) {
        const SloParam *p = &s->params[i];
        fputs(i ? ",\n    {\"name\": " : "\n    {\"name\": ", out);
        put_string(out, s->strings[p->name]);
        fprintf(out, ", \"storage\": \"%s\", \"type\": \"%s\", \"arraylen\": %u, \"output\": %s, ",
                storage_name(p->storage), sl_type_name(p->type), (unsigned)p->arraylen,
                p->is_output ? "true" : "false");
        int d = param_default(s, p, k, vals);
        if (d <= 0) {
            fprintf(out, "\"default\": null, \"computed\": %s}", d == 0 ? "true" : "false");
            continue;
        }
        fputs("\"default\": ", out);
        uint32_t count = p->arraylen ? p->arraylen : 1;
        if (p->arraylen)
            fputc('[', out);
        for (uint32_t e = 0; e < count; e++) {
            if (e)
                fputs(", ", out);
            put_value(out, p->type, &vals[e], 1);
        }
        if (p->arraylen)
            fputc(']', out);
        fputs(", \"computed\": false}", out);
    }
    fputs(s->nparams ? "\n]}\n" : "]}\n", out);
}

static int tell(const char *path, int json, uint64_t maxsize)
{
    char err[512];
    SloShader *s = slo_read_max(path, maxsize, err, sizeof err);
    if (!s) {
        fprintf(stderr, "sltell: error: %s\n", err);
        return 1;
    }
    uint32_t maxlen = 1;
    for (uint32_t i = 0; i < s->nparams; i++)
        if (s->params[i].arraylen > maxlen)
            maxlen = s->params[i].arraylen;
    Known *k = calloc(s->nregs ? s->nregs : 1, sizeof *k);
    Known *vals = calloc(maxlen, sizeof *vals);
    if (!k || !vals) {
        fprintf(stderr, "sltell: error: %s: out of memory\n", path);
        free(k);
        free(vals);
        slo_free(s);
        return 1;
    }
    if (json)
        tell_json(stdout, s, k, vals);
    else
        tell_text(stdout, s, k, vals);
    free(k);
    free(vals);
    slo_free(s);
    return 0;
}

static void usage(FILE *out)
{
    fputs("usage: sltell [--json] [--max-size BYTES] file.slo...\n"
          "  prints each shader's type, name and parameters (storage, type,\n"
          "  array length, output flag, default value)\n"
          "  --json             one JSON object per file\n"
          "  --max-size BYTES   refuse a file larger than BYTES (default 64 MiB)\n",
          out);
}

int main(int argc, char **argv)
{
    int json = 0, nfiles = 0, status = 0;
    uint64_t maxsize = SLO_MAX_FILE_BYTES;
    const char **files = calloc((size_t)argc, sizeof *files);
    if (!files)
        return 1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) {
            json = 1;
        } else if (!strcmp(argv[i], "--max-size")) {
            char *end = NULL;
            unsigned long long n = i + 1 < argc ? strtoull(argv[i + 1], &end, 10) : 0;
            if (i + 1 >= argc || !end || *end || argv[i + 1][0] == '-' || n < 1) {
                fprintf(stderr, "sltell: error: '--max-size' needs a positive whole number\n");
                free(files);
                return 2;
            }
            maxsize = n;
            i++;
        } else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            free(files);
            return 0;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "sltell: error: unknown option '%s'\n", argv[i]);
            usage(stderr);
            free(files);
            return 2;
        } else {
            files[nfiles++] = argv[i];
        }
    }
    if (!nfiles) {
        fprintf(stderr, "sltell: error: no .slo file given\n");
        usage(stderr);
        free(files);
        return 2;
    }
    for (int i = 0; i < nfiles; i++)
        status |= tell(files[i], json, maxsize);
    free(files);
    return status;
}
