/* filters.c: the pixel filters of filter.h's FILTER_LIST, a weight
 * function filter_ID per row, and the lookups generated from the list.
 *
 * Each weight is RISpec's (Appendix, "Standard Pixel Filters") for a filter
 * of total width xw x yw pixels, evaluated at the offset of a sample from
 * the pixel centre and zero outside the width:
 *   box          1
 *   triangle     (1 - |x| / (xw/2)) (1 - |y| / (yw/2))
 *   gaussian     exp(-2 (x'^2 + y'^2)), x' = x / (xw/2), y' = y / (yw/2)
 *   catmull-rom  the radial cubic in r = |(x, y)| (in pixels, unscaled by
 *                the width; its negative lobe lies between r = 1 and 2)
 *   sinc         RISpec's windowed sinc, per axis sin(pi x)/(pi x) times
 *                cos(pi x / (2 xw)) (x in pixels)
 * and PRMan's separable ones, per axis over t = x / (xw/2) in (-1, 1):
 *   mitchell     Mitchell-Netravali (B = C = 1/3) over 2t
 *   separable-catmull-rom  the same cubic with B = 0, C = 1/2
 *   blackman-harris  the 4-term Blackman-Harris window
 *   disk         1 inside the ellipse of the widths (radial, not separable)
 * hider_filter normalises by the sum of the weights. */
#include <math.h>
#include <string.h>
#include "filter.h"

/* The Mitchell-Netravali cubic at |x| in [0, 2). */
static float mitchell_1d(float x, float B, float C)
{
    x = fabsf(x);
    float x2 = x * x, x3 = x2 * x;
    if (x < 1.0f)
        return ((12.0f - 9.0f * B - 6.0f * C) * x3 + (-18.0f + 12.0f * B + 6.0f * C) * x2 +
                (6.0f - 2.0f * B)) * (1.0f / 6.0f);
    if (x < 2.0f)
        return ((-B - 6.0f * C) * x3 + (6.0f * B + 30.0f * C) * x2 + (-12.0f * B - 48.0f * C) * x +
                (8.0f * B + 24.0f * C)) * (1.0f / 6.0f);
    return 0.0f;
}

static float sinc_1d(float x, float width)
{
    if (x == 0.0f)
        return 1.0f;
    float px = (float)M_PI * x;
    return cosf(0.5f * px / width) * sinf(px) / px;
}

/* t in (-1, 1) across the window */
static float blackman_harris_1d(float t)
{
    float u = 2.0f * (float)M_PI * (0.5f * t + 0.5f);
    return 0.35875f - 0.48829f * cosf(u) + 0.14128f * cosf(2.0f * u) - 0.01168f * cosf(3.0f * u);
}

int filter_margin(const float width[2])
{
    float w = width[0] > width[1] ? width[0] : width[1];
    if (!(w > 0.0f))
        return 0;
    if (w > FILTER_MAX_WIDTH)
        w = FILTER_MAX_WIDTH;
    return (int)ceilf(0.5f * w);
}

/* The weights, at an offset (dx, dy) inside the half widths (hx, hy). */
static float filter_BOX(float dx, float dy, float hx, float hy) { return 1.0f; }

static float filter_TRIANGLE(float dx, float dy, float hx, float hy)
{
    return (1.0f - fabsf(dx) / hx) * (1.0f - fabsf(dy) / hy);
}

static float filter_GAUSSIAN(float dx, float dy, float hx, float hy)
{
    return filter_gaussian_in(dx, dy, hx, hy);
}

static float filter_CATMULLROM(float dx, float dy, float hx, float hy)
{
    float r2 = dx * dx + dy * dy, r = sqrtf(r2);
    if (r < 1.0f)
        return 1.5f * r * r2 - 2.5f * r2 + 1.0f;
    if (r < 2.0f)
        return -0.5f * r * r2 + 2.5f * r2 - 4.0f * r + 2.0f;
    return 0.0f;
}

static float filter_SINC(float dx, float dy, float hx, float hy)
{
    return sinc_1d(dx, 2.0f * hx) * sinc_1d(dy, 2.0f * hy);
}

static float filter_MITCHELL(float dx, float dy, float hx, float hy)
{
    return mitchell_1d(2.0f * dx / hx, 1.0f / 3.0f, 1.0f / 3.0f) *
           mitchell_1d(2.0f * dy / hy, 1.0f / 3.0f, 1.0f / 3.0f);
}

static float filter_SEPCATMULLROM(float dx, float dy, float hx, float hy)
{
    return mitchell_1d(2.0f * dx / hx, 0.0f, 0.5f) * mitchell_1d(2.0f * dy / hy, 0.0f, 0.5f);
}

static float filter_BLACKMANHARRIS(float dx, float dy, float hx, float hy)
{
    return blackman_harris_1d(dx / hx) * blackman_harris_1d(dy / hy);
}

static float filter_DISK(float dx, float dy, float hx, float hy)
{
    float x = dx / hx, y = dy / hy;
    return x * x + y * y < 1.0f ? 1.0f : 0.0f;
}

static const struct { const char *name, *alias; float reach; int nonneg; } filter_rows[FILTER_COUNT] = {
#define FILTER_ROW(id, name, alias, reach, nonneg) [FILTER_##id] = {name, alias, reach, nonneg},
    FILTER_LIST(FILTER_ROW)
#undef FILTER_ROW
};

int filter_lookup(const char *name)
{
    for (int f = 0; f < FILTER_COUNT; f++)
        if (strcmp(name, filter_rows[f].name) == 0 ||
            (filter_rows[f].alias[0] && strcmp(name, filter_rows[f].alias) == 0))
            return f;
    return -1;
}

const char *filter_name(FilterType f)
{
    return (unsigned)f < FILTER_COUNT ? filter_rows[f].name : "?";
}

float filter_reach(FilterType f)
{
    return (unsigned)f < FILTER_COUNT ? filter_rows[f].reach : 1.0f;
}

int filter_nonneg(FilterType f)
{
    return (unsigned)f < FILTER_COUNT && filter_rows[f].nonneg;
}

float filter_weight(FilterType f, float xw, float yw, float dx, float dy)
{
    float hx = 0.5f * xw, hy = 0.5f * yw;
    if (!(fabsf(dx) < hx) || !(fabsf(dy) < hy))
        return 0.0f;
    switch (f) {
#define FILTER_CASE(id, name, alias, reach, nonneg) case FILTER_##id: return filter_##id(dx, dy, hx, hy);
    FILTER_LIST(FILTER_CASE)
#undef FILTER_CASE
    case FILTER_COUNT:
        break;
    }
    return 0.0f;
}
