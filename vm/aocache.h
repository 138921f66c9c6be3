/* aocache.h: the hemisphere sampling of occlusion() and indirectdiffuse()
 * (vm/kernels_gi.c) as the interpolating cache of vm/aocache.c sees it:
 * the parameters of one call, the function that casts a chosen set of its
 * lanes' rays, and the cache that chooses which lanes those are. */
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

/* Cast the rays of the lanes sel selects (NULL: the call's mask) and set
 * out[0] (occlusion) or out[0..2] (indirectdiffuse) of each to the mean over
 * its rays, exactly as the uncached call does (with h->lds, from the
 * low-discrepancy directions). With rinv, also set rinv[i] to 2 / the
 * distance from lane i to the nearest surface its rays meet (0 when they
 * all miss): the inverse of the point's validity radius, half its nearest
 * hit (the rays then ask for nearest hits). */
void vm_hemi_trace(VmCall *c, const VmHemi *h, const unsigned char *sel, float *const out[3],
                   float *rinv);

/* The call's result through the cache, per diced block of the grid:
 * sparse points traced, the rest interpolated where each point lies
 * within the error bound of the points it is interpolated from
 * ("maxerror" per lane; "maxpixeldist" in raster pixels, NULL: 20) and
 * traced where not (vm/aocache.c). Returns 0 without touching out when
 * the cache does not apply: a grid without topology, or an active lane
 * whose maxerror is not > 0 (warned once when it is not a number >= 0). */
int vm_aocache(VmCall *c, const VmHemi *h, const VmSlab *maxerror, const VmSlab *maxpixeldist,
               float *const out[3]);

#endif
