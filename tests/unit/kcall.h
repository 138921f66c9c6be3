/* kcall.h: one builtin row called directly as a uniform call (one point),
 * for the kernel family tests: arguments are given as values, output
 * arguments come back in place, warnings are counted. */
#ifndef TESTS_KCALL_H
#define TESTS_KCALL_H

#include <stdio.h>
#include <string.h>
#include "../../vm/kernels.h"

typedef struct {
    const char *s;      /* a string argument, else NULL */
    float v[16];
    int n;              /* floats: 1, 3, 16; 0 for a string */
} KArg;

#define KF(x) ((KArg){NULL, {(x)}, 1})
#define KT(x, y, z) ((KArg){NULL, {(x), (y), (z)}, 3})
#define KS(str) ((KArg){(str), {0}, 0})

static void kc_diag_(void *host, VmDiagLevel l, const char *f, int line, const char *m)
{
    (void)l, (void)f, (void)line, (void)m;
    (*(int *)host)++;
}

/* Runs row `key` once; res gets the result's floats, sres (when not NULL)
 * a string result. Returns the number of warnings reported, or -1 for an
 * unknown key. */
static inline int kc_run_s(const char *key, KArg *args, int nargs, float *res, char *sres,
                           size_t slen)
{
    int row = sl_builtin_find_key(key);
    if (row < 0)
        return -1;
    static const SloShader slo;
    static const int32_t on = -1;
    VmServices svc = {0};
    svc.diag = kc_diag_;
    int ndiag = 0, warned = 0;
    VmSlab slabs[32];
    float scratch[VM_KERNEL_SCRATCH];
    unsigned char bytes[1];
    VmText text = {0};
    VmGrid grid = {0};
    for (int a = 0; a < nargs; a++)
        slabs[a] = (VmSlab){args[a].n ? args[a].v : NULL, 1, 0, args[a].n, args[a].s};
    int rc = sl_kind_floats(sl_type_kind(sl_type_from_code(sl_builtins[row].sig[0])));
    VmCall c = {.n = 1, .stride = 1, .mask = &on, .all_on = 1, .args = slabs, .nargs = nargs,
                .row = row, .warned = &warned, .grid = &grid, .svc = &svc, .host = &ndiag,
                .slo = &slo, .scratch = scratch, .bytes = bytes, .text = &text};
    c.res = (VmSlab){res, 1, 0, rc, NULL};
    SlArena arena = {0};
    c.arena = &arena;
    vm_kernels[row](&c);
    if (sres)
        snprintf(sres, slen, "%s", c.res.s ? c.res.s : "(null)");
    sl_arena_free(&arena);
    SL_BUF_FREE(text);
    return ndiag;
}

static inline int kc_run(const char *key, KArg *args, int nargs, float *res)
{
    return kc_run_s(key, args, nargs, res, NULL, 0);
}

/* The float result of a call with float arguments only. */
static inline float kc_f(const char *key, int nargs, float a, float b, float c)
{
    KArg args[3] = {KF(a), KF(b), KF(c)};
    float r[3] = {0};
    kc_run(key, args, nargs, r);
    return r[0];
}

#endif
