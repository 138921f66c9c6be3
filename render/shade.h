/* shade.h: the shading host: running a primitive's shaders on its grids,
 * and the services (vm/services.h) rendrib offers the shaders.
 *
 * shade.c: filling the shading globals, running the displacement, surface
 * (or the built-in default) and imager shaders, and the services. */
#ifndef RENDER_SHADE_H
#define RENDER_SHADE_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include "camera.h"
#include "grid.h"
#include "trace.h"
#include "warn.h"
#include "../vm/lights.h"

/* What every thread's shading shares: the warning set, the output lock, the
 * lazily built BVH and the texture system. */
typedef struct {
    WarnSet warn;            /* warnings, each printed once */
    pthread_mutex_t lock;    /* the output lock */
    FILE *out;               /* stdout unless a test redirects it */
    atomic_int failed;       /* a shader stopped with an error: the render cannot
                                be right, so the workers take no more buckets */
    /* The BVH of a scene whose only tracing shaders are lights (which may
     * never trace, as a light whose shadows are off): built at the first
     * ray under trace_lock, freed with the shared state. */
    const Scene *lazy_scene;
    pthread_mutex_t trace_lock;
    int lazy_built;
    struct TraceScene *lazy_trace;
    double t_lazy_bvh;
    struct TexSystem *tex;   /* texture maps (render/texture.h), shared */
    struct BakeSet *bake;    /* bake() samples of the frame (render/bake.h) */
    struct VmAoStore *aostore; /* the frame's occlusion records (vm/aocache.h) */
} ShadeShared;

void shade_shared_init(ShadeShared *sh);
void shade_shared_free(ShadeShared *sh);
/* Write the frame's bake files: 0, or -1 after an error for each file
 * that cannot be written. */
int shade_shared_write_bakes(ShadeShared *sh);

/* Rays are shaded at most SHADE_DEPTH_LIMIT deep (scene.h); Option
 * "trace" "maxdepth" (default 4) sets how deep: trace() from a grid at that
 * ray level sees black. */
#define SHADE_MAX_DEPTH SHADE_DEPTH_LIMIT

/* What shading at one ray level needs for itself, since a level's run is
 * still live while its rays' hits are shaded one level down: the exec
 * (created at the first grid that has a shader), its light cache, the
 * lights bound to its grid, and an arena for the hit grids it shades. */
typedef struct {
    VmExec *exec;
    VmLights *lights;
    SL_BUF(VmLightDef) defs;
    SlArena arena;
    VmExec *aux;             /* displacement and atmosphere shaders: the surface
                                reads the displacement's outputs from it, and an
                                atmosphere the surface's parameters from exec */
    VmLights *aux_lights;
} ShadeLevel;

/* One per thread: the VmServices host pointer. */
typedef struct {
    ShadeShared *shared;
    const TraceScene *trace;
    const Scene *scene;      /* named spaces, world_to_camera */
    const Camera *cam;       /* screen, NDC, raster */
    const Prim *prim;        /* the primitive being shaded: "object", "shader" */
    ShadeLevel level[SHADE_MAX_DEPTH + 1]; /* per ray level: 0 camera grids,
                                1.. the hits of rays their shaders trace */
    struct TexThread *tex;   /* this thread's texture record, at its first lookup */
    float bias;              /* ray bias of the grid being shaded */
    /* where the rays of the grid being shaded start (trace.h's TraceStart),
     * made from the grid at its first ray: shade.c host_start */
    const Grid *start_grid;
    SlArena *start_arena;
    int start_ready;
    TraceStart start;
    int raylevel;
    int diffusedepth;        /* VmGrid's, of the grid being shaded */
    uint64_t rays, nonfinite;
    uint64_t shader_errors;  /* runtime errors the VM reported */
    double t_trace;
    double t_texture;        /* in texture(), environment() and shadow() map lookups */
} ShadeHost;

const VmServices *shade_services(void);
void shade_host_free(ShadeHost *h);

/* Shade the grid with the prim's surface (the built-in default when it has
 * none): fills Cs, Os, allocates and fills Ci, Oi. Non-finite Ci/Oi values
 * become 0, are counted in h->nonfinite and reported once per shader.
 * Returns the VM's result (0, or -1 after a reported runtime error). */
int shade_grid(ShadeHost *h, Grid *g, const Prim *p, SlArena *a);
/* Run an imager shader over the filtered pixels of rows [y_begin, y_end) of
 * an image of w x h_px (rgba: those rows, premultiplied), a row of up to
 * 256 pixels a grid, so a band of rows gets what the whole image would: P
 * is the pixel centre in raster space (z = 0), Ci its colour, Oi (grey) and
 * alpha its coverage (RISpec table 12.5); the Ci it leaves becomes the
 * pixel's colour and the mean of its Oi the pixel's alpha. Non-finite
 * results become 0 and are counted in h->nonfinite. Returns 0, or -1
 * after a runtime error. */
int shade_imager(ShadeHost *h, const VmInstance *inst, float *rgba, int w, int h_px, int y_begin,
                 int y_end);
/* The globals (GL_BIT of each) shading the prim's grids at the host's ray
 * level reads: its surface's (the default surface's N and I when it has
 * none), displacement's and atmosphere's (vm_shader_globals), and the
 * globals the Display's output variables name. Its lights add nothing:
 * a light runs on a grid of its own whose Ps is the position illuminance
 * passes, with the light's own P, N and E (vm/lights.c). */
uint32_t shade_globals(const ShadeHost *h, const Prim *p);
/* Run the prim's displacement shader on a diced grid, before it is
 * projected: P and N move in place, I follows P. Nothing without one. */
void shade_displace(ShadeHost *h, Grid *g, const Prim *p, SlArena *a);

#endif
