/* rib_lod.c: level of detail (RISpec 4.1.4): Detail gives a bound in
 * object space, whose area in raster pixels is the detail of what follows;
 * DetailRange [minvisible lowertransition uppertransition maxvisible]
 * keeps the primitives made after it only where the detail falls in its
 * range. Transitions are not blended: a representation is drawn from the
 * middle of its lower transition to the middle of its upper one, so the
 * ranges of one object, which share their transitions, draw it once. */
#include <math.h>
#include "rib_private.h"
#include "camera.h"

/* Raster area of an object-space box: the rectangle its corners project to;
 * a box reaching to or behind the eye is as detailed as can be. */
static float detail_area(Rib *r, const float b[6])
{
    Camera cam;
    cam_init(&cam, &r->scene->opt);
    float lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int k = 0; k < 8; k++) {
        float p[3] = {b[k & 1], b[2 + (k >> 1 & 1)], b[4 + (k >> 2)]}, c[3], ras[3];
        mat4_point(&r->xform, p, c);
        if (cam.proj == PROJ_PERSPECTIVE && !(c[2] > 0.0f))
            return RIB_DETAIL_MAX;
        cam_raster(&cam, c, ras);
        for (int i = 0; i < 2; i++) {
            lo[i] = fminf(lo[i], ras[i]);
            hi[i] = fmaxf(hi[i], ras[i]);
        }
    }
    float area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    return isfinite(area) ? fminf(area, RIB_DETAIL_MAX) : RIB_DETAIL_MAX;
}

/* Detail [xmin xmax ymin ymax zmin zmax] */
void req_detail(Rib *r, const RibArgs *a, int variant)
{
    (void)variant;
    float b[6];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, b, 6) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    Attributes *at = rib_attr_mut(r);
    at->have_detail = 1;
    at->detail = detail_area(r, b);
    at->detail_hidden = 0;
}

/* DetailRange [minvisible lowertransition uppertransition maxvisible] */
void req_detailrange(Rib *r, const RibArgs *a, int variant)
{
    (void)variant;
    float v[4];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 4) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] <= v[1] && v[1] <= v[2] && v[2] <= v[3])) {
        rib_error(r, r->req_line, "'DetailRange' %g %g %g %g: the four values must not decrease",
                  v[0], v[1], v[2], v[3]);
        return;
    }
    Attributes *at = rib_attr_mut(r);
    if (!at->have_detail) {
        rib_warning(r, r->req_line, "'DetailRange' without 'Detail': the detail is taken as the "
                    "finest");
        at->have_detail = 1;
        at->detail = RIB_DETAIL_MAX;
    }
    if ((v[0] != v[1] || v[2] != v[3]) && !r->lod_warned) {
        rib_warning(r, r->req_line, "'DetailRange' transitions are not blended: each "
                    "representation is drawn from the middle of one to the middle of the next");
        r->lod_warned = 1;
    }
    float lo = v[0] + 0.5f * (v[1] - v[0]), hi = v[2] + 0.5f * (v[3] - v[2]);
    at->detail_hidden = !(at->detail >= lo && at->detail <= hi);
}
