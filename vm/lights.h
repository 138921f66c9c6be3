/* lights.h: the light protocol of the VM: light shaders run on the grid of
 * the surface they light, once per grid and light, and every illuminance
 * loop, ambient(), diffuse(), specular() and phong() of the surface reads
 * the cached results.
 *
 * A host gives each thread one VmLights (it owns a second VmExec, so a
 * light shader runs while the surface's registers stay live) and attaches
 * it to the thread's surface exec with vm_exec_set_lights. Before shading
 * a grid, the host binds the lights that shine on it (RiIlluminate's
 * active list of the primitive) with vm_lights_bind; vm_run forgets the
 * cached results of the previous grid by itself.
 *
 * A light is evaluated on the first request of a grid, over every point,
 * at the positions that request passes (the P of illuminance(P, ...), the
 * grid's P for ambient/diffuse/specular/phong): Ps = those positions,
 * Ns = the normal that request passes (the axis of illuminance(P, axis,
 * angle), the N of diffuse(N), specular(N, ...), phong(N, ...), as Aqsis
 * passes them), or where it passes none or (0,0,0) (ambient(),
 * illuminance(P)) the surface's N (zero when the host gave no N),
 * E = the eye (the origin of current space), P = the origin of the light's
 * shader space and N its z axis (a normal, as BMRT gives them, so a
 * shader's `#ifdef BMRT` path that aims a light along N works); L, Cl, Ol
 * start at 0. A light shader without illuminate or
 * solar (its .slo lacks SL_NEED_EMITS) is an ambient light: ambient() sums
 * its Cl, illuminance skips it. For the others, the points their
 * illuminate or solar body ran for are "lit"; the rest do not see them.
 * A later request at the same positions (and, for a light that reads Ns,
 * the same normals) reuses that evaluation; one at other positions runs
 * the light again there, as every illuminance statement does in Aqsis and
 * PRMan: a volume shader marching along the ray sees each step lit. A
 * light that takes no derivatives, reads no map and traces no ray runs
 * again only for the active points of the request whose position (or
 * normal) changed; the others keep their results. ambient() runs only the
 * ambient lights, illuminance, diffuse(), specular() and phong() only the
 * others. */
#ifndef VM_LIGHTS_H
#define VM_LIGHTS_H

#include "vm.h"

typedef struct {
    const VmInstance *inst;          /* light shader and its parameters */
    union {
        struct {
            float shader_to_current[4][4];   /* the light's "shader" (= "object")
                                                space, row vectors: p' = p M */
            float current_to_shader[4][4];   /* its inverse */
        };
        float spaces[2][4][4];               /* the two, as VmGrid.shader_space */
    };
    /* One sample of an area light (sample != 0): the light's P and N are
     * this point and normal (current space) instead of its shader-space
     * origin and z axis, and its Cl and Ol are scaled by weight (the sample's
     * share of the light's area, so the samples of a light sum to its mean
     * over the surface). A host lists each sample
     * as a light of its own, and illuminance visits them in turn. */
    int sample;
    float sample_P[3], sample_N[3], weight;
    /* BMRT's Attribute "light" "shadows" "on" for a light shader that
     * traces none itself: after each run, the Cl of every point it lights
     * is scaled by the light that passes the surfaces between the point and
     * the light (a transmission ray from Ps along -L, |L| long from an
     * illuminate position, without end along a solar direction), as
     * shadow("raytrace") finds it. */
    int shadows;
} VmLightDef;



/* The services (and host) the light shaders run with: normally the same
 * as the surface exec's. */
VmLights *vm_lights_new(const VmServices *svc, void *host);
void vm_lights_free(VmLights *l);
/* The lights of the next grids; the array is copied. */
void vm_lights_bind(VmLights *l, const VmLightDef *defs, int n);
/* Forget the cached evaluations (vm_run calls this for its exec's lights). */
void vm_lights_reset(VmLights *l);
/* Light-shader work done since creation, for statistics. */
VmStats vm_lights_stats(const VmLights *l);
/* The exec that runs the light shaders (to set its instruction limit). */
VmExec *vm_lights_exec(VmLights *l);

/* ---- for the light kernels (vm/kernels_light.c) -------------------------- */

typedef enum { VM_LIGHT_NONE, VM_LIGHT_AMBIENT, VM_LIGHT_SOLID } VmLightKind;

typedef struct {
    VmLightKind kind;
    const float *L[3];               /* from the light to the point (light's L) */
    const float *Ln[3];              /* unit vector from the point to the light,
                                        0 where L is 0 */
    const float *Cl[3], *Ol[3];
    const unsigned char *lit;        /* points the light reaches (SOLID only):
                                        1 from a position, 2 along a direction */
    const float *litf;               /* the same as 1 or 0, for vector loops */
} VmLightResult;

int vm_lights_count(const VmLights *l);
/* Whether light i asks to be left out of diffuse() (its uniform float
 * __nondiffuse is not 0) or of specular() and phong() (__nonspecular),
 * as PRMan and BMRT honour them. */
enum { VM_LIGHT_NONDIFFUSE = 1, VM_LIGHT_NONSPECULAR = 2 };
int vm_lights_skips(const VmLights *l, int i, int what);
/* The light whose illuminance body runs now (lightsource() reads it). */
void vm_lights_set_current(VmLights *l, int i);
/* An output parameter of that light after its run on this grid: 0, or -1
 * outside an illuminance body or when it has no such output. */
int vm_lights_output(const VmLights *l, const char *name, VmParamView *out);
/* Light i on the surface grid, evaluated at pos (three slabs of grid
 * stride) on first use, with Ns from nrm (NULL for none; see the top), for
 * the lanes of mask that are not 0 (NULL: every lane; the results of the
 * other lanes are left as they were). category: RISpec's __category test ("" = every
 * light; a leading '-' excludes the named category); a light that does not
 * match, an index out of range or a failed light shader give kind NONE.
 * Returns -1 when the light shader stopped with an error. */
int vm_lights_get(VmLights *l, int i, const char *category, const VmGrid *grid,
                  const float *const pos[3], const float *const nrm[3], const int32_t *mask,
                  VmLightResult *out);
/* The kind light i gives (AMBIENT or SOLID) without running it; NONE for
 * an index out of range. */
VmLightKind vm_lights_kind(const VmLights *l, int i);

#endif
