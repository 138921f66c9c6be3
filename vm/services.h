/* services.h: what the host (the renderer, slshade, a test) offers shaders.
 *
 * The VM reaches everything outside itself through this struct: it never
 * includes a renderer header. Every call is batched: it receives a whole
 * grid's SoA arrays and the run mask, and fills results only for lanes whose
 * mask byte is non-zero. Arrays follow the VM layout: a triple is three
 * slabs x[], y[], z[], each of n floats. Positions and directions are in
 * "current" (camera) space; the host converts to whatever it traces in.
 *
 * `host` is the pointer given to vm_exec_new: one per thread, so a host can
 * hang per-thread state (ray statistics, caches) off it without locks. */
#ifndef VM_SERVICES_H
#define VM_SERVICES_H

#include <stdint.h>

typedef enum { VM_DIAG_WARNING, VM_DIAG_ERROR } VmDiagLevel;

/* A batch of rays in current space. */
typedef struct {
    int n;                      /* lanes */
    const unsigned char *mask;  /* mask[i] != 0: trace lane i */
    const float *org[3];        /* ray origins */
    const float *dir[3];        /* directions, not necessarily unit length */
    int raylevel;               /* level of the shading point issuing the rays */
    int any_hit;                /* the shader only asks whether each ray hits (it
                                   compares the distance against 1e20 or more and
                                   never reads Ph or Nh): the host may return any
                                   hit along the ray instead of the nearest */
} VmRayBatch;

/* Closest-hit results. A miss sets dist > 1e20 (VM_RAY_MISS) and leaves
 * Ph = org, Nh = 0. dist is measured along the unit direction. */
typedef struct {
    float *dist;
    float *ph[3];               /* hit point, current space */
    float *nh[3];               /* geometric normal at the hit, current space */
} VmRayHits;

#define VM_RAY_MISS 1.0e30f

typedef struct VmServices {
    /* Closest hit of each active ray; NULL when the host cannot trace (the
     * VM then reports every ray as a miss, with one warning). */
    void (*rayhittest)(void *host, const VmRayBatch *rays, VmRayHits *out);
    /* A runtime diagnostic at a shader source position. The VM calls this
     * once per (call site, grid) at most; the host de-duplicates across grids
     * so a user sees one line per site. */
    void (*diag)(void *host, VmDiagLevel level, const char *file, int line,
                 const char *msg);
    /* printf output, one whole line (or several) at a time, in point order. */
    void (*print)(void *host, const char *text);
    /* The 4x4 matrix m taking points from space `from` to space `to`, as row
     * vectors (p' = p m, then divide by w: screen, NDC and raster are
     * projective). Names: "current" (= "camera"), "camera", "world",
     * "object" and "shader" of the grid being shaded, "screen", "NDC",
     * "raster", and CoordinateSystem names. Returns 0, or -1 when a name is
     * unknown (the VM then warns once and leaves the value unchanged).
     * NULL: only "current"/"camera" are known. */
    int (*space)(void *host, const char *from, const char *to, float m[4][4]);
} VmServices;

#endif
