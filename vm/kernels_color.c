/* kernels_color.c: the colour family of builtins: ctransform between the
 * colour spaces of RISpec 3.2 (rgb, hsv, hsl, xyz, xyY, YIQ).
 *
 * Every conversion goes through rgb, the shading colour space (linear,
 * Rec. 709 primaries, D65 white). The spaces:
 *   hsv, hsl   hue in [0, 1) (a turn), saturation, value or lightness;
 *              a hue outside [0, 1) wraps; grey has hue 0, saturation 0
 *   xyz        CIE XYZ (the Rec. 709 matrix; "XYZ" is accepted too)
 *   xyY        chromaticity x, y and luminance Y; black (X+Y+Z = 0) has
 *              the white's chromaticity (0.3127, 0.3290); y = 0 reads as
 *              black (division by zero is 0)
 *   YIQ        the NTSC luma and chroma matrix ("yiq" is accepted too)
 * Colours out of the rgb gamut convert by the same formulas (an hsl
 * saturation may then be negative; the round trip still holds); a
 * conversion that overflows gives black. The space names are uniform
 * strings; an unknown name warns once per
 * call site and grid and leaves the colour unchanged. The lane loop
 * dispatches on the pair of spaces, fixed for the call. */
#include <math.h>
#include <string.h>
#include "kernels_lanes.h"

enum { CS_RGB, CS_HSV, CS_HSL, CS_XYZ, CS_XYY, CS_YIQ, CS_UNKNOWN };

static int space_of(const char *s)
{
    static const char *names[][2] = {{"rgb", "RGB"}, {"hsv", "HSV"}, {"hsl", "HSL"},
                                     {"xyz", "XYZ"}, {"xyY", "xyY"}, {"YIQ", "yiq"}};
    for (int k = 0; s && k < CS_UNKNOWN; k++)
        if (!strcmp(s, names[k][0]) || !strcmp(s, names[k][1]))
            return k;
    return CS_UNKNOWN;
}

static const float rgb_to_xyz[3][3] = {{0.412453f, 0.357580f, 0.180423f},
                                       {0.212671f, 0.715160f, 0.072169f},
                                       {0.019334f, 0.119193f, 0.950227f}};
static const float xyz_to_rgb[3][3] = {{3.240481343f, -1.537151516f, -0.498536326f},
                                       {-0.969254950f, 1.875990001f, 0.041555927f},
                                       {0.055646639f, -0.204041338f, 1.057311070f}};
static const float rgb_to_yiq[3][3] = {{0.299f, 0.587f, 0.114f},
                                       {0.596f, -0.274f, -0.322f},
                                       {0.211f, -0.523f, 0.312f}};
static const float yiq_to_rgb[3][3] = {{1.0f, 0.956170685f, 0.621432566f},
                                       {1.0f, -0.272688602f, -0.646813237f},
                                       {1.0f, -1.103744082f, 1.700623095f}};

#define WHITE_X 0.312731269f
#define WHITE_Y 0.329032874f

static void mat3(const float m[3][3], float *c)
{
    float a = c[0], b = c[1], d = c[2];
    for (int k = 0; k < 3; k++)
        c[k] = m[k][0] * a + m[k][1] * b + m[k][2] * d;
}

/* hue of rgb in [0, 1), and max - min */
static float hue_of(const float *c, float *mx, float *mn)
{
    float r = c[0], g = c[1], b = c[2];
    *mx = fmax_(r, fmax_(g, b));
    *mn = fmin_(r, fmin_(g, b));
    float d = *mx - *mn;
    if (!(d > 0.0f))
        return 0.0f;
    float h = *mx == r ? (g - b) / d : *mx == g ? 2.0f + (b - r) / d : 4.0f + (r - g) / d;
    h /= 6.0f;
    h -= floorf(h);
    return h < 1.0f ? h : 0.0f;
}

/* rgb of a hue (any real, wrapped) at full saturation, value 1 */
static void hue_rgb(float h, float *c)
{
    h = isfinite(h) ? (h - floorf(h)) * 6.0f : 0.0f;
    for (int k = 0; k < 3; k++) {
        float x = h + (float)(6 - 2 * k);         /* r: h, g: h + 4, b: h + 2 (mod 6) */
        x -= 6.0f * floorf(x / 6.0f);
        c[k] = clamp01(fabsf(x - 3.0f) - 1.0f);
    }
}

static void to_rgb(int from, float *c)
{
    float h = c[0], s = c[1], v = c[2], base[3];
    switch (from) {
    case CS_HSV:
        hue_rgb(h, base);
        for (int k = 0; k < 3; k++)
            c[k] = v * (1.0f - s + s * base[k]);
        break;
    case CS_HSL: {
        hue_rgb(h, base);
        float chroma = (1.0f - fabsf(2.0f * v - 1.0f)) * s;
        for (int k = 0; k < 3; k++)
            c[k] = v + chroma * (base[k] - 0.5f);
        break;
    }
    case CS_XYY: {
        float x = c[0], y = c[1], Y = c[2];
        float q = y != 0.0f ? Y / y : 0.0f;
        c[0] = x * q;
        c[1] = y != 0.0f ? Y : 0.0f;
        c[2] = (1.0f - x - y) * q;
        mat3(xyz_to_rgb, c);
        break;
    }
    case CS_XYZ:
        mat3(xyz_to_rgb, c);
        break;
    case CS_YIQ:
        mat3(yiq_to_rgb, c);
        break;
    default:
        break;
    }
}

static void from_rgb(int to, float *c)
{
    float mx, mn;
    switch (to) {
    case CS_HSV: {
        float h = hue_of(c, &mx, &mn);
        c[0] = h;
        c[1] = mx > 0.0f ? (mx - mn) / mx : 0.0f;
        c[2] = mx;
        break;
    }
    case CS_HSL: {
        float h = hue_of(c, &mx, &mn);
        float l = 0.5f * (mx + mn), d = mx - mn;
        float den = 1.0f - fabsf(2.0f * l - 1.0f);
        c[0] = h;
        c[1] = d > 0.0f && den != 0.0f ? d / den : 0.0f;
        c[2] = l;
        break;
    }
    case CS_XYY: {
        mat3(rgb_to_xyz, c);
        float sum = c[0] + c[1] + c[2], Y = c[1];
        c[0] = sum != 0.0f ? c[0] / sum : WHITE_X;
        c[1] = sum != 0.0f ? Y / sum : WHITE_Y;
        c[2] = Y;
        break;
    }
    case CS_XYZ:
        mat3(rgb_to_xyz, c);
        break;
    case CS_YIQ:
        mat3(rgb_to_yiq, c);
        break;
    default:
        break;
    }
}

/* u0 = from * 8 + to; the colour i0..i2 */
KERNEL_LANES(ctransform,
    float col[3] = {i0[i], i1[i], i2[i]};
    if (isfinite(col[0]) && isfinite(col[1]) && isfinite(col[2])) {
        to_rgb((int)(u0 >> 3), col);
        from_rgb((int)(u0 & 7), col);
        if (!(isfinite(col[0]) && isfinite(col[1]) && isfinite(col[2])))
            col[0] = col[1] = col[2] = 0.0f;
    }
    PUT(o0, i, col[0]); PUT(o1, i, col[1]); PUT(o2, i, col[2]))

void k_ctransform(VmCall *c)
{
    int two = c->nargs == 3;
    int from = two ? space_of(c->args[0].s) : CS_RGB, to = space_of(c->args[two].s);
    if (from == CS_UNKNOWN || to == CS_UNKNOWN) {
        vm_call_warn_once(c, "ctransform: unknown colour space; colour returned unchanged");
        from = to = CS_RGB;
    }
    RUN_LANES(c, ctransform, 0.0f, (uint32_t)(from * 8 + to));
}
