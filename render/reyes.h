/* reyes.h: render a scene into a film.
 *
 * Per bucket, in parallel: bound -> split -> dice into grids -> shade each
 * grid on the VM -> sample micropolygons -> filter into pixels. The trace
 * scene (NULL when no shader traces) is shared read-only.
 *
 * The film is used as it is when it already has the options' resolution
 * (its pixels are cleared), and initialised with film_init otherwise. The
 * renderer's own counters and stage times in stats are set; t_parse, t_bvh,
 * t_output and t_total are left to the caller. Returns 0, or -1 when the
 * film cannot be allocated; shader runtime errors are counted in
 * stats->shader_errors, not failures. */
#ifndef RENDER_REYES_H
#define RENDER_REYES_H

#include "scene.h"
#include "film.h"
#include "trace.h"

int reyes_render(const Scene *scene, const TraceScene *trace, Film *film,
                 RenderStats *stats);

#endif
