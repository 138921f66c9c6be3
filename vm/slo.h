/* slo.h: the compiled shader, in memory and as a .slo file.
 *
 * slc builds an SloShader and writes it with slo_write; the VM reads one with
 * slo_read, which validates everything once (register indices, operand
 * formats, jump targets, import signatures against the builtin table, string
 * offsets) so the interpreter never checks again.
 *
 * File layout (all integers little-endian u32 unless noted, strings as u32
 * length + bytes, no terminator):
 *
 *   magic "SLO1" | version (SLO_VERSION) | shader type | name
 *   needs_globals (bit per SlGlobal read or written) | globals_written
 *   needs_services (SL_NEED_* bits, stdlib/builtins.h)
 *   nstrings  { string }                       string pool
 *   nregs     { type, storage, global+1 (0 = none), name string index
 *               (UINT32_MAX = none), has_const, and when has_const is 1:
 *               const floats[kind floats] (f32) or a string index }
 *   nparams   { name string index, reg, type, storage, arraylen, is_output,
 *               init_begin, init_end }            (pc range of default code)
 *   nimports  { builtin signature key, e.g. "normalize v(v)" }
 *   ncode     { word }  body_pc
 *   nlines    { pc, file string index, line }     sorted by pc
 *   nfiles    (count of distinct source files in the pool, informational)
 *
 * Code layout: each parameter's default initialiser is a pc range inside the
 * code array ending in nothing special; the shader body starts at body_pc and
 * ends with OP_END. The VM runs, per grid: the initialisers of parameters the
 * instance did not override (in parameter order), then the body. */
#ifndef VM_SLO_H
#define VM_SLO_H

#include <stddef.h>
#include <stdio.h>
#include <stdint.h>
#include "../stdlib/types.h"
#include "../stdlib/globals.h"
#include "../stdlib/builtins.h"

#define SLO_MAGIC "SLO1"
#define SLO_VERSION 1u


typedef struct {
    SlType type;
    SlStorage storage;
    int global;          /* SlGlobal bound to this register, or -1 */
    uint32_t name;       /* string index of a name for -S output, or UINT32_MAX */
    int has_const;       /* preloaded constant (uniform only) */
    float cval[16];      /* constant value for float/triple/matrix */
    uint32_t cstr;       /* constant string index (SLT_STRING) */
} SloReg;

typedef struct {
    uint32_t name;       /* string index */
    uint32_t reg;
    SlType type;
    SlStorage storage;
    uint32_t arraylen;   /* 0 for scalars */
    int is_output;
    uint32_t init_begin, init_end; /* pc range of the default initialiser */
} SloParam;

typedef struct {
    uint32_t pc;
    uint32_t file;       /* string index of the source file name */
    uint32_t line;
} SloLine;

typedef struct {
    SlShaderType type;
    char *name;
    uint32_t needs_globals, globals_written, needs_services;
    uint32_t nstrings;  char **strings;
    uint32_t nregs;     SloReg *regs;
    uint32_t nparams;   SloParam *params;
    uint32_t nimports;  char **imports;   /* builtin keys, see stdlib/builtins.h */
    uint32_t ncode;     uint32_t *code;
    uint32_t body_pc;
    uint32_t nlines;    SloLine *lines;
    /* Filled by slo_read: import i's row in the builtin table. */
    int *import_rows;
} SloShader;

/* Serialise to a file; returns 0 on success, -1 with a message in err. */
int slo_write(const SloShader *s, const char *path, char *err, size_t errlen);
/* Serialise to a malloc'd buffer. */
int slo_write_mem(const SloShader *s, unsigned char **buf, size_t *len);

/* Read and validate. On failure returns NULL with "path: reason" in err.
 * A file of more than `max` bytes (slo_read: SLO_MAX_FILE_BYTES) is
 * refused, so an endless stream (/dev/zero) ends with an error. */
SloShader *slo_read(const char *path, char *err, size_t errlen);
SloShader *slo_read_max(const char *path, uint64_t max, char *err, size_t errlen);
/* Far beyond any shader slc writes (the standard ones are a few KB). */
#define SLO_MAX_FILE_BYTES ((uint64_t)64 << 20)
SloShader *slo_read_mem(const unsigned char *buf, size_t len, const char *name,
                        char *err, size_t errlen);
void slo_free(SloShader *s);

/* Source position of a pc (nearest line entry at or before it). */
int slo_line_of(const SloShader *s, uint32_t pc, const char **file, uint32_t *line);

/* The text form (slc -S): header, registers, parameters, imports, code with
 * mnemonics and one instruction per line. Deterministic. */
void slo_disasm(const SloShader *s, FILE *out);

#endif
