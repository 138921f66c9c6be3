/* filters.c: the pixel filters, one switch over FilterType.
 *
 * Each weight is RISpec's (Appendix, "Standard Pixel Filters") for a filter
 * of total width xw x yw pixels, evaluated at the offset of a sample from
 * the pixel centre and zero outside the width:
 *   box          1
 *   triangle     (1 - |x| / (xw/2)) (1 - |y| / (yw/2))
 *   gaussian     exp(-2 (x'^2 + y'^2)), x' = x / (xw/2), y' = y / (yw/2)
 *   catmull-rom  the radial cubic in r = |(x, y)| (in pixels, unscaled by
 *                the width; its negative lobe lies between r = 1 and 2)
 * hider_filter normalises by the sum of the weights. */
#include <math.h>
#include "hider.h"

int filter_margin(const float width[2])
{
    float w = width[0] > width[1] ? width[0] : width[1];
    if (!(w > 0.0f))
        return 0;
    if (w > 64.0f)
        w = 64.0f;
    return (int)ceilf(0.5f * w);
}

float filter_weight(FilterType f, float xw, float yw, float dx, float dy)
{
    float hx = 0.5f * xw, hy = 0.5f * yw;
    float ax = fabsf(dx), ay = fabsf(dy);
    if (!(ax < hx) || !(ay < hy))
        return 0.0f;
    switch (f) {
    case FILTER_BOX:
        return 1.0f;
    case FILTER_TRIANGLE:
        return (1.0f - ax / hx) * (1.0f - ay / hy);
    case FILTER_GAUSSIAN: {
        float x = dx / hx, y = dy / hy;
        return expf(-2.0f * (x * x + y * y));
    }
    case FILTER_CATMULLROM: {
        float r2 = dx * dx + dy * dy, r = sqrtf(r2);
        if (r < 1.0f)
            return 1.5f * r * r2 - 2.5f * r2 + 1.0f;
        if (r < 2.0f)
            return -0.5f * r * r2 + 2.5f * r2 - 4.0f * r + 2.0f;
        return 0.0f;
    }
    }
    return 0.0f;
}
