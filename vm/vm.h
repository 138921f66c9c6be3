/* vm.h: the SIMD-batched interpreter's public interface.
 *
 * Lifetimes:
 *   VmShader    a loaded, validated .slo with its kernels bound; immutable,
 *               shared by all threads.
 *   VmInstance  a shader plus parameter values (one RIB Surface call);
 *               immutable once built, shared by all threads.
 *   VmExec      one per thread: register storage and scratch arena, reset
 *               for every grid; holds the services and their host pointer.
 *   VmGrid      the points to shade, owned by the host.
 *
 * Grid layout (SoA): every global is a slab of `stride` floats (stride =
 * vm_pad(n), a multiple of VM_LANES), 64-byte aligned; a triple global is
 * three such slabs back to back (x at g, y at g + stride, z at g + 2*stride).
 * The host fills the globals the shader reads (vm_shader_globals) and reads
 * back what it writes (Ci, Oi, ...). Globals left NULL read as zero. */
#ifndef VM_VM_H
#define VM_VM_H

#include <stddef.h>
#include <stdint.h>
#include "slo.h"
#include "services.h"

#define VM_LANES 16
#define VM_ALIGN 64

typedef struct VmShader VmShader;
typedef struct VmInstance VmInstance;
typedef struct VmExec VmExec;

/* A primitive variable (RISpec's "primitive variables"): values the
 * primitive carries for the shader parameter of its name, which override
 * the parameter's default and the instance's value when the types agree
 * (point, vector and normal are interchangeable). Varying: component k of
 * element e at point i is v[(e * comps + k) * stride + i]; uniform: the
 * element's floats one after the other. Strings are uniform, one each
 * element in s. */
typedef struct {
    const char *name;
    SlType type;
    int arraylen;          /* 0: not an array */
    int varying;
    const float *v;
    const char *const *s;
} VmPrimvar;

/* One sub-grid of a grid that packs several (a mesh's small faces shaded
 * in one run): `n` = nu x nv points from lane `off` on, u fastest, with
 * their own topology, so derivatives never reach across into another
 * block; its random() and sampling streams seed from seed ^ the grid's
 * seed and each point's index within the block, so a point shades alike
 * whatever blocks it is packed with. `first` is the index its lane `off`
 * has in that sub-grid: 0, except in a grid without topology that gathers
 * some points of another (a light run on only the points a surface asks
 * about, vm/lights.c), whose blocks are runs of those points. */
typedef struct {
    int off, nu, nv;
    uint32_t seed;
    int first;
} VmBlock;

typedef struct {
    int n;                 /* number of points */
    int stride;            /* vm_pad(n) */
    int nu, nv;            /* topology when diced (n == nu*nv), 0 otherwise */
    const VmBlock *blocks; /* nblocks sub-grids covering lanes 0..n in order, or
                              NULL: one (nu x nv from lane 0, seed 0) */
    int nblocks;
    uint32_t seed;         /* identity of the grid's points for random() */
    int sampling;          /* VM_SAMPLING_INDEPENDENT (0): random() and the sample
                              directions of occlusion, gather and environment are
                              independent draws; VM_SAMPLING_LDS: a scrambled
                              low-discrepancy sequence per point and call site
                              (vm/sampling.h) */
    int raylevel;          /* 0 for camera-visible grids */
    int diffusedepth;      /* how many of the raylevel rays that led here were
                              diffuse (VmRayBatch.diffuse); the rest were specular */
    float *g[GL_COUNT];    /* global slabs, see above; NULL = not provided */
    unsigned char *lit;    /* light shaders: stride bytes the run marks for the
                              points an illuminate (1) or solar (2) body ran
                              for (vm/lights.c provides it); NULL otherwise */
    const float (*shader_space)[4][4]; /* [0] "shader" (= "object") to
                              current, [1] its inverse, for a run whose host
                              does not know them (a light on a surface's grid);
                              NULL: ask the host */
    const VmPrimvar *primvars; /* the primitive's variables, nprimvars of them */
    int nprimvars;
} VmGrid;

enum { VM_SAMPLING_INDEPENDENT = 0, VM_SAMPLING_LDS = 1 };

static inline int vm_pad(int n) { return (n + VM_LANES - 1) / VM_LANES * VM_LANES; }

/* The grid's blocks into *b (a grid without a table is one block, written
 * to *one): returns how many. */
static inline int vm_grid_blocks(const VmGrid *g, const VmBlock **b, VmBlock *one)
{
    if (g->blocks && g->nblocks > 0) {
        *b = g->blocks;
        return g->nblocks;
    }
    one->off = 0, one->nu = g->nu, one->nv = g->nv, one->seed = 0, one->first = 0;
    *b = one;
    return 1;
}

/* The seed of lane i's point (the grid's, mixed with its block's) and in
 * *local its index within its block. */
static inline uint32_t vm_lane_seed(const VmGrid *g, int i, int *local)
{
    if (!g->blocks || g->nblocks <= 0) {
        *local = i;
        return g->seed;
    }
    int lo = 0, hi = g->nblocks - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (g->blocks[mid].off <= i)
            lo = mid;
        else
            hi = mid - 1;
    }
    *local = i - g->blocks[lo].off + g->blocks[lo].first;
    return g->seed ^ g->blocks[lo].seed;
}
/* 64-byte aligned, zeroed allocation of nfloats floats; free with vm_free. */
float *vm_alloc_floats(size_t nfloats);
void vm_free(void *p);

/* Load and validate a .slo. NULL with "file: reason" in err. */
VmShader *vm_shader_load(const char *path, char *err, size_t errlen);
/* Take ownership of an already-read shader (slc tests, in-memory compiles):
 * it is validated as slo_read would and freed with slo_free, also on
 * failure, so every field must come from sl_malloc. */
VmShader *vm_shader_from_slo(SloShader *slo, char *err, size_t errlen);
void vm_shader_free(VmShader *s);
const SloShader *vm_shader_slo(const VmShader *s);
/* The globals (GL_BIT of each) a run of s may read from its grid: the
 * .slo's needs mask and those its builtins read without naming them
 * (derivatives: du, dv, Ng, dPdu, dPdv; texture: s, t; rays and lights: P;
 * the BF_READS_EYE rows, rayinfo's "origin" and "direction": E and I). A
 * host may leave the others NULL. */
uint32_t vm_shader_globals(const VmShader *s);

/* 1 when a run of s leaves Oi as the host gave it (Os) or sets it to Os
 * or to a constant of no component below 1, and never writes Os: no other
 * instruction or call writes either (a call that passes one of them counts
 * as writing it). */
int vm_shader_keeps_opacity(const VmShader *s);

VmInstance *vm_instance_new(const VmShader *s);
/* Override a parameter. The value's type must match the parameter's, with
 * float -> triple promotion allowed. nvals floats (or one string).
 * Returns 0, or -1 with a reason in err (unknown name, type mismatch). */
int vm_instance_set(VmInstance *inst, const char *name, SlType type,
                    const float *vals, int nvals, const char *str,
                    char *err, size_t errlen);
/* Override a string parameter, or every element of a string array (n must
 * be its length). Returns 0, or -1 with a reason in err. */
int vm_instance_set_strings(VmInstance *inst, const char *name, const char *const *strs, int n,
                            char *err, size_t errlen);
void vm_instance_free(VmInstance *inst);
const VmShader *vm_instance_shader(const VmInstance *inst);

/* The value of a uniform string parameter: its override, or its default
 * when that is a constant; NULL otherwise or when there is no such
 * parameter. */
const char *vm_instance_string(const VmInstance *inst, const char *name);
/* The value of a uniform float parameter, the same way, into *out: 0, or
 * -1 (out untouched) when it is not a constant or there is none. */
int vm_instance_float(const VmInstance *inst, const char *name, float *out);

typedef struct VmLights VmLights;   /* vm/lights.h */

VmExec *vm_exec_new(const VmServices *svc, void *host);
/* Attach the thread's light cache: the light kernels read it, and every
 * vm_run on e resets it (vm/lights.h). */
void vm_exec_set_lights(VmExec *e, VmLights *lights);
/* The exec whose run surface() reads the parameters of: the surface a
 * light exec runs lights for (set by vm_exec_set_lights), or the one an
 * atmosphere shades after. */
void vm_exec_set_parent(VmExec *e, VmExec *parent);
/* The exec that ran the displacement of the grid about to be shaded
 * (displacement() reads its output parameters), NULL for none. */
void vm_exec_set_displaced(VmExec *e, const VmExec *disp);
VmExec *vm_exec_parent(const VmExec *e);

/* A parameter's storage in the run in progress, or the last finished, on
 * an exec: one value (uniform) or stride values per component (varying);
 * valid until the next vm_run on that exec. */
typedef struct {
    SlType type;
    int varying, stride;
    const float *vals;       /* component k of lane i: vals[k * stride + i] */
    const char *str;         /* string parameters */
} VmParamView;
/* 0, or -1 when the instance has no such (output, when outputs_only)
 * scalar parameter. */
int vm_exec_param(const VmExec *e, const char *name, int outputs_only, VmParamView *out);
void vm_exec_free(VmExec *e);
/* The work one vm_run may do before it stops with a "runaway loop" error:
 * each instruction costs 1 + (active lanes / 16), so the limit bounds time
 * for any grid size (0 restores the default, 2e8). */
void vm_exec_set_insn_limit(VmExec *e, uint64_t limit);
/* How the host's user raises that limit (a static string, e.g. a command
 * line flag), named in the runaway error; NULL: only the limit is named. */
void vm_exec_set_limit_hint(VmExec *e, const char *hint);

/* Shade a grid. Returns 0, or -1 after reporting a runtime error through
 * services->diag (e.g. a runaway loop); outputs are then left finite. */
int vm_run(VmExec *e, const VmInstance *inst, VmGrid *grid);

/* Statistics of an exec since creation (for --stats). */
typedef struct {
    uint64_t grids, points, insns;
} VmStats;
VmStats vm_exec_stats(const VmExec *e);

#endif
