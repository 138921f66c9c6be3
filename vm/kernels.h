/* kernels.h: what the interpreter (vm.c) and the builtin kernels
 * (kernels.c) share: the lane loop and masked-store helpers every op is
 * written with, and the call record a kernel receives.
 *
 * The exec mask is kept as int32 lanes, 0 (off) or -1 (on), so a masked
 * store is a bitwise blend that gcc vectorises at -O2 without if-conversion.
 * VM_FOR splits a loop into blocks of VM_LANES (an inner loop of a known
 * trip count, which the vectoriser's cheap cost model accepts even for
 * reductions and stores of a broadcast value) and a short scalar tail. The
 * vectorised block is unrolled: at SSE width a block is four vector
 * operations in a row, without the counter and branch of a loop of four,
 * which on a grid of 16 points is a third of a simple op's kernel. */
#ifndef VM_KERNELS_H
#define VM_KERNELS_H

#include <stdint.h>
#include <string.h>
#include "../base/base.h"
#include "vm.h"

#define VM_FOR(i, n, ...)                                                     \
    do {                                                                      \
        int vm_n_ = (n), vm_n16_ = vm_n_ & ~(VM_LANES - 1);                   \
        for (int vm_b_ = 0; vm_b_ < vm_n16_; vm_b_ += VM_LANES)               \
            _Pragma("GCC unroll 4")                                           \
            for (int vm_j_ = 0; vm_j_ < VM_LANES; vm_j_++) {                  \
                const int i = vm_b_ + vm_j_;                                  \
                __VA_ARGS__;                                                  \
            }                                                                 \
        for (int i = vm_n16_; i < vm_n_; i++) { __VA_ARGS__; }                \
    } while (0)

/* Every varying slab is VM_ALIGN-aligned (vm_run checks the host's), which
 * lets the vectoriser skip its alignment peeling. */
#define VM_ALIGNED(p) __builtin_assume_aligned((p), VM_ALIGN)

/* old where m is 0, new where m is -1, bit for bit. */
static inline float vm_blend(float old, float new_, int32_t m)
{
    uint32_t a, b;
    memcpy(&a, &old, 4);
    memcpy(&b, &new_, 4);
    uint32_t x = (b & (uint32_t)m) | (a & ~(uint32_t)m);
    float f;
    memcpy(&f, &x, 4);
    return f;
}

/* -1 when c holds, 0 otherwise: a lane mask from a comparison. */
static inline int32_t vm_lane(int c) { return -(int32_t)(c != 0); }

/* 1 when c holds, 0 otherwise: a comparison's result as a float. */
static inline float vm_truth(int c) { return (float)(c != 0); }

/* x / y, and 0 where y is 0: the VM's division, in a form that vectorises. */
static inline float vm_safe_div(float x, float y) { return vm_blend(0.0f, x / y, vm_lane(y != 0.0f)); }

/* One operand of a kernel: component k of lane i is p[k * cs + i] (varying;
 * cs is the grid stride) or p[k] (uniform, cs = 1 and lanes = 1). */
typedef struct {
    float *p;
    int cs;
    int varying;
    int ncomp;               /* floats per lane: 1, 3 or 16; 0 for a string */
    const char *s;           /* string operands */
} VmSlab;

typedef SL_BUF(char) VmText;

/* A builtin call as a kernel sees it. A wide call (varying result or
 * arguments, a void call that is not BF_PURE, or a BF_VARYING builtin)
 * runs over the grid's n lanes under the exec mask, every non-string argument given as a varying
 * slab (the VM broadcasts uniform ones, except to a BF_UNIFORM_ARGS kernel,
 * which reads a uniform argument's one value); a uniform call runs once, n = 1,
 * all_on = 1. A kernel writes its result and output arguments only in
 * lanes whose mask is on. In a wide call the mask and every slab are
 * VM_ALIGN-aligned (the kernels' vector loops rely on it). */
typedef struct VmCall {
    int n;
    int stride;
    const int32_t *mask;     /* n lanes, 0 or -1 */
    int all_on;
    VmSlab res;              /* res.p is NULL for a void call */
    VmSlab *args;
    int nargs;
    int row;                 /* the builtin's row in sl_builtins */
    uint32_t pc;             /* call site, for diagnostics */
    uint32_t stream;         /* call-site identity of random(), see vm.c */
    uint32_t count;          /* earlier runs of this site in this vm_run */
    int *warned;             /* the site's once-per-grid warning flag */
    const VmGrid *grid;
    VmLights *lights;        /* vm/lights.h; NULL: the host binds no lights */
    VmExec *parent;          /* a light's or an atmosphere's run: the surface exec */
    const VmExec *displaced; /* the exec of this grid's displacement, or NULL */
    const VmServices *svc;
    void *host;
    const SloShader *slo;
    float *scratch;          /* VM_KERNEL_SCRATCH * stride floats, per call */
    unsigned char *bytes;    /* stride bytes of scratch (service masks) */
    VmText *text;            /* reusable text buffer (printf) */
    SlArena *arena;          /* a string result lives here until the next grid;
                                the kernel points res.s at it */
} VmCall;

#define VM_KERNEL_SCRATCH 16

typedef void (*VmKernel)(VmCall *c);

/* One kernel per row of stdlib/builtins.def, indexed by row. */
extern const VmKernel vm_kernels[];
extern const int vm_kernel_count;

/* A kernel written as one lane body (KERNEL in kernels_lanes.h) is three
 * lane functions behind its VmKernel: all lanes on, masked, and one
 * unaligned lane for a uniform call. Each takes an array of 24 slots: the
 * components of the result and then of the output arguments (slots 0..7),
 * those of the input arguments in order (8..23); a lane function reads
 * only the slots of its row's signature. Then the mask, the lane count and
 * two constants, here 0. The VM calls them itself, without a VmCall, from
 * a plan of each call site's slots made at load. */
typedef int32_t (*VmLaneFn)(float *const *slots, const int32_t *mask, int n, float k0, uint32_t u0);
typedef struct {
    VmLaneFn on, masked, one;
} VmLanes;

/* Per row: its kernel's lane functions, NULL for a kernel written out. */
extern const VmLanes *const vm_kernel_lanes[];

/* The change of x between neighbouring points of the grid along u (axis
 * 0) or v, at every active lane, each block of the grid on its own
 * (vm.h): the central difference between active neighbours, one-sided at
 * a block's edge or a masked neighbour, 0 alone. With spacing (the du or
 * dv slab) it is divided by it, a derivative (0 where the spacing is 0 or
 * not finite); without, it is the step across one micropolygon (0 where
 * not finite). 0 everywhere for a grid without topology. */
void vm_call_grid_diff(const VmCall *c, int axis, const float *x, const float *spacing,
                       float *out);

/* Report a diagnostic at the call's source position. */
void vm_call_diag(VmCall *c, VmDiagLevel level, const char *msg);
/* The same, at most once per call site and grid. */
void vm_call_warn_once(VmCall *c, const char *msg);

/* float noise(point) at one point, the scalar function behind the kernel
 * (for the benchmark's native baseline and for tests). */
float vm_noise_p(float x, float y, float z);

#endif
