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

#include <stddef.h>
#include <stdint.h>

typedef enum { VM_DIAG_WARNING, VM_DIAG_ERROR } VmDiagLevel;

/* The most rays occlusion() hands the host in one batch: as many samples
 * of every point of a grid as fit, each ray naming its point. */
enum { VM_RAY_BATCH_MAX = 16384 };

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
    int diffuse;                /* 1: diffuse rays (indirectdiffuse, a cosine-weighted
                                   gather), 0: specular (every other shaded ray);
                                   the hit grid's diffusedepth counts the former */
    int transmission;           /* 1: transmission rays (occlusion, transmission,
                                   visibility, shadow("raytrace"), rayhittest), which
                                   see what each primitive's transmission mode says;
                                   0: trace rays, which see what is visible to trace */
    const float *tmax;          /* per lane: hits at or beyond this distance do not
                                   count for VmRayHits.trans; NULL: none */
    int free_origin;            /* 1: the rays do not start on the grid being shaded
                                   (the frame's occlusion records, vm/aocache.c): no
                                   start surface, and the scene's own bias, not the
                                   grid's, so a ray's hit depends on the ray alone */
    int camera;                 /* 1: rays from the eye, which see what the camera
                                   sees (Attribute "visibility" "camera"), not what
                                   trace or transmission rays see */
    const int *point;           /* per lane: the point of the grid being shaded that
                                   the ray leaves (a batch may hold several samples
                                   of each point): the host finds the ray's start
                                   surface there and may trace a point's rays
                                   together; -1: none; NULL: lane i leaves point i */
} VmRayBatch;

/* Closest-hit results. A miss sets dist > 1e20 (VM_RAY_MISS) and leaves
 * Ph = org, Nh = 0. dist is measured along the unit direction.
 *
 * Surfaces that are not opaque to the ray (opacity o < 1) let 1 - o of it
 * through. With trans set, the host writes the colour fraction of the ray
 * that passes every surface before the lane's tmax, the product of their
 * 1 - o (1: nothing in the way, 0: blocked), and dist, Ph and Nh of the
 * nearest surface that takes anything from it. Without trans, each surface
 * is taken as the hit with a probability of its mean opacity (decided by a
 * hash of the ray, so the same ray gets the same answer), and the first one
 * taken is returned: a count of hits over many rays has the expectation of
 * the fractional answer. Surfaces of opacity 1 are always hit. */
typedef struct {
    float *dist;
    float *ph[3];               /* hit point, current space */
    float *nh[3];               /* geometric normal at the hit, current space */
    float *trans[3];            /* NULL, or the transmittance of the ray (above) */
} VmRayHits;

#define VM_RAY_MISS 1.0e30f

/* A batch of texture-map lookups (vm/kernels_texture.c builds them).
 *   VM_TEX_TEXTURE      st = (s, t) of each lane, t = 0 the map's top row
 *   VM_TEX_ENVIRONMENT  dir = a direction in "world" space (the kernel has
 *                       turned R from current space), lat-long as RISpec's
 *                       MakeLatLongEnvironment (z up, longitude 0 at the
 *                       left edge)
 *   VM_TEX_SHADOW       dir = a point in "world" space; the result is the
 *                       fraction of the footprint in shadow (1: occluded)
 * The footprint: dx and dy are the change of the coordinates (s, t, or
 * dir) across one micropolygon along the grid's u and v (already scaled by
 * "width"/"swidth"/"twidth"); NULL: a point lookup. sblur and tblur are
 * per-lane blurs in fractions of the map (NULL: 0), bias a per-lane shadow
 * bias in the map's depth units (NULL: the host's default). An
 * environment lookup with lobe VM_TEX_LOBE_IRRADIANCE returns E(dir)/pi,
 * the light of the whole map reflected by a white Lambertian surface of
 * normal dir, in place of the map's light along dir (footprint and blur
 * are then ignored); VM_TEX_LOBE_GLOSSY the map's light averaged over
 * the Phong lobe cos^n about dir as wide as a Beckmann distribution of
 * roughness[i] (n = 2 / m^2 - 2), normalised. */
typedef enum { VM_TEX_TEXTURE, VM_TEX_ENVIRONMENT, VM_TEX_SHADOW } VmTexKind;
typedef enum {
    VM_TEX_FILTER_BOX,          /* bilinear within a MIP level: the default */
    VM_TEX_FILTER_GAUSSIAN,     /* bicubic when magnifying, smoother */
    VM_TEX_FILTER_CLOSEST       /* the nearest texel */
} VmTexFilter;
typedef enum {
    VM_TEX_LOBE_NONE,           /* the map's light along dir */
    VM_TEX_LOBE_IRRADIANCE,     /* E(dir) / pi: "irradiance", 1 */
    VM_TEX_LOBE_GLOSSY          /* the map's light averaged over a glossy
                                   lobe of roughness[i] about dir */
} VmTexLobe;

typedef struct {
    VmTexKind kind;
    const char *name;           /* the map's file name */
    int n;                      /* lanes */
    const unsigned char *mask;  /* mask[i] != 0: look lane i up */
    int channel;                /* first channel of the map */
    int nchannels;              /* results: 1 (float) or 3 (color) */
    const float *st[2];         /* VM_TEX_TEXTURE */
    const float *dir[3];        /* VM_TEX_ENVIRONMENT, VM_TEX_SHADOW */
    const float *dx[3], *dy[3]; /* the footprint: 2 slabs (s, t) or 3 */
    const float *sblur, *tblur;
    const float *bias;
    float fill;                 /* missing channels, missing maps */
    VmTexFilter filter;
    int samples;                /* shadow samples per lane (>= 1) */
    VmTexLobe lobe;             /* VM_TEX_ENVIRONMENT */
    const float *roughness;     /* VM_TEX_LOBE_GLOSSY, per lane */
} VmTexBatch;

/* A batch of bake() samples: lane i is kept when mask[i] != 0. */
typedef struct {
    const char *name;           /* the bake file */
    int n;
    const unsigned char *mask;
    const float *s, *t;
    int nchannels;              /* 1 (float) or 3 (a triple) */
    const float *v[3];
} VmBakeBatch;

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
    /* Texture lookups: fills out[k][i] (k < b->nchannels) for every active
     * lane, always finite. Returns 0, or -1 with "name: reason" in err when
     * the map cannot be read (the lanes then hold b->fill; the VM warns at
     * the call site). NULL: every lookup gives the fill value, with one
     * warning. */
    int (*texture)(void *host, const VmTexBatch *b, float *const out[3], char *err,
                   size_t errlen);
    /* A fact about a map (textureinfo): "resolution" (2 floats: width,
     * height), "channels" (1), "type" (1: 0 texture, 1 lat-long
     * environment, 2 shadow), "viewingmatrix" and "projectionmatrix" (16:
     * world to the map's camera and to its screen, row vectors). Returns
     * the number of floats written (at most max), or -1 when the map or the
     * fact is unknown. NULL: nothing is known. */
    int (*textureinfo)(void *host, const char *name, const char *data, float *vals, int max);
    /* attribute() (kind VM_QUERY_ATTRIBUTE, of the primitive being shaded)
     * and option() (VM_QUERY_OPTION, of the render): the value of a named
     * fact into vals (at most max floats) or *str. Returns the number of
     * floats, 0 for a string, -1 when the name is unknown. NULL: nothing
     * is known. */
    int (*query)(void *host, int kind, const char *name, float *vals, int max, const char **str);
    /* Closest hit of each active ray as rayhittest gives it, and the colour
     * and opacity of the surface there (Ci and Oi as its shader leaves
     * them, Ci premultiplied): the shader runs at raylevel + 1 on a grid of
     * the hit points without topology, with the primitive's lights. Where
     * Oi < 1 the ray goes on through the surface and what it finds beyond is
     * composited under it (Ci += (1 - Oi) Ci', Oi += (1 - Oi) Oi'); dist, Ph
     * and Nh stay those of the nearest surface. A miss, or a ray past the
     * host's deepest level, gives Ci = Oi = 0. NULL: every ray misses. */
    void (*trace)(void *host, const VmRayBatch *rays, VmRayHits *hits, float *const ci[3],
                  float *const oi[3]);
    /* bake(): keep the samples (s[i], t[i], v[0..nchannels-1][i]) of the
     * active lanes for the bake file `name` (nchannels 1 or 3; the host
     * writes the file when the frame ends). Returns 0, or -1 with "name:
     * reason" in err (the VM warns at the call site). NULL: nothing is
     * kept, with one warning. */
    int (*bake)(void *host, const VmBakeBatch *b, char *err, size_t errlen);
    /* The frame's store of occlusion records (vm/aocache.h), shared by every
     * thread of the frame and made with vm_aostore_new; NULL where the host
     * has none (each grid's cache then stands alone). The host offers it
     * only where a ray's hit depends on the ray alone (free_origin rays). */
    struct VmAoStore *(*aostore)(void *host);
} VmServices;

enum { VM_QUERY_ATTRIBUTE, VM_QUERY_OPTION };

#endif
