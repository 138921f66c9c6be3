/* aocache.h: the hemisphere sampling of occlusion() and indirectdiffuse()
 * (vm/kernels_gi.c) as the interpolating cache of vm/aocache.c sees it:
 * the parameters of one call, the function that casts a chosen set of its
 * lanes' rays, the cache that chooses which lanes those are, and the
 * frame's store of occlusion records a host shares between its threads. */
#ifndef VM_AOCACHE_H
#define VM_AOCACHE_H

#include "kernels.h"

/* One call's sampling parameters, parsed from its optional arguments. */
typedef struct {
    int shade;                  /* 1: indirectdiffuse (the hits are shaded, colour
                                   result), 0: occlusion (float result) */
    int pointbased;             /* the call stands in for another form (a point-based
                                   parameter, Aqsis's map form): SL_STANDIN_SAMPLES
                                   rays where samples is below 1 */
    int uniform_dist;           /* "distribution" "uniform" */
    int lds;                    /* 1: the directions come from the low-discrepancy
                                   sequence (vm/sampling.h) whatever the grid's sampler */
    const VmSlab *maxdist, *cone, *bias, *samples;
} VmHemi;

/* The rays lane i of the call casts (0: none). */
int vm_hemi_samples(const VmCall *c, const VmHemi *h, int i);

/* A frame's occlusion records (vm/aocache.c), for a host to make before its
 * threads shade and free after they are done; every function is safe to
 * call from any thread. */
typedef struct VmAoStore VmAoStore;
VmAoStore *vm_aostore_new(void);
void vm_aostore_free(VmAoStore *s);

/* Cast the rays of the lanes sel selects (NULL: the call's mask) and set
 * out[0] (occlusion) or out[0..2] (indirectdiffuse) of each to the mean over
 * its rays, exactly as the uncached call does (with h->lds, from the
 * low-discrepancy directions). With rinv, also set rinv[i] to 2 / the
 * distance from lane i to the nearest surface its rays meet (0 when they
 * all miss): the inverse of the point's validity radius, half its nearest
 * hit (the rays then ask for nearest hits). */
void vm_hemi_trace(VmCall *c, const VmHemi *h, const unsigned char *sel, float *const out[3],
                   float *rinv);

/* The call's result through the cache (vm/aocache.c): each point
 * interpolated where it lies within the error bound ("maxerror" per lane;
 * "maxpixeldist" in raster pixels, NULL: 20) of the points it is
 * interpolated from, first the frame's records (occlusion of a camera
 * grid, where the host has a store), then sparse points of the grid's own
 * diced blocks, and traced where neither serves. "maxerror" is Ward's
 * (and Pixie's) a, the relative error the split-sphere model lets a value
 * carry over distance and turn of the normal; for the frame's records it
 * also bounds the error the records estimate for their bicubic blend at
 * maxerror / 100 in occlusion (or half their own noise, where larger). Returns 0 without
 * touching out when the cache does not apply: an active lane whose
 * maxerror is not > 0 (warned once when it is not a number >= 0), or a
 * grid without topology and no records. */
int vm_aocache(VmCall *c, const VmHemi *h, const VmSlab *maxerror, const VmSlab *maxpixeldist,
               float *const out[3]);

#endif
