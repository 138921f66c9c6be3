/* reyes.h: render a scene into a film.
 *
 * Per bucket, in parallel: bound -> split -> dice into grids -> shade each
 * grid on the VM -> sample micropolygons -> filter into pixels. The trace
 * scene (NULL when no shader traces) is shared read-only. */
#ifndef RENDER_REYES_H
#define RENDER_REYES_H

#include "scene.h"
#include "film.h"
#include "trace.h"

int reyes_render(const Scene *scene, const TraceScene *trace, Film *film,
                 RenderStats *stats);

#endif
