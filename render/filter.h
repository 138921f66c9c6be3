/* filter.h: the pixel filters, one list. FILTER_LIST(X) has a row per
 * filter, X(ID, name, alias, reach, nonneg): FilterType's FILTER_ID, the
 * name PixelFilter takes (and another it accepts; "" for none), how far
 * beyond the samples' spacing the filter must reach so every pixel sees a
 * sample (1, or more for a filter that is zero in its corners), and 1 when
 * no weight of it is negative (a pixel that sees only empty samples is
 * then exactly 0, whatever its weights: hider_filter skips them). The
 * weight of FILTER_ID is filter_ID in render/filters.c, whose header gives
 * each formula; everything else (the enum, the names PixelFilter looks up,
 * the weight's dispatch) is generated from the list. */
#ifndef RENDER_FILTER_H
#define RENDER_FILTER_H

#include <math.h>

/*      ID               name                      alias         reach  nonneg */
#define FILTER_LIST(X)                                                         \
    X(BOX,             "box",                    "",           1.0f,  1)      \
    X(GAUSSIAN,        "gaussian",               "",           1.0f,  1)      \
    X(TRIANGLE,        "triangle",               "",           1.0f,  1)      \
    X(CATMULLROM,      "catmull-rom",            "catmullrom", 1.0f,  0)      \
    X(SINC,            "sinc",                   "",           1.0f,  0)      \
    X(MITCHELL,        "mitchell",               "",           1.0f,  0)      \
    X(SEPCATMULLROM,   "separable-catmull-rom",  "",           1.0f,  0)      \
    X(BLACKMANHARRIS,  "blackman-harris",        "",           1.0f,  0)      \
    X(DISK,            "disk",                   "",           1.5f,  1)

typedef enum {
#define FILTER_ENUM(id, name, alias, reach, nonneg) FILTER_##id,
    FILTER_LIST(FILTER_ENUM)
#undef FILTER_ENUM
    FILTER_COUNT
} FilterType;

/* The widest PixelFilter accepted; wider ones are clamped with a warning. */
#define FILTER_MAX_WIDTH 16.0f

/* The filter PixelFilter names `name` (or its alias); -1 when none does. */
int filter_lookup(const char *name);
const char *filter_name(FilterType f);
/* The list's reach and nonneg columns. */
float filter_reach(FilterType f);
int filter_nonneg(FilterType f);
/* Pixels of samples beyond a pixel's edge that its filter reaches. */
int filter_margin(const float width[2]);
/* Weight of a sample at offset (dx, dy) from the pixel centre, for a filter
 * of total widths (xw, yw) in pixels; 0 outside. hider_filter normalises
 * by the sum of the weights. */
float filter_weight(FilterType f, float xw, float yw, float dx, float dy);

/* The Gaussian's weight inside the half widths (hx, hy), inline for the
 * filter loop (filter_weight gives the same bits). */
static inline float filter_gaussian_in(float dx, float dy, float hx, float hy)
{
    float x = dx / hx, y = dy / hy;
    return expf(-2.0f * (x * x + y * y));
}

#endif
