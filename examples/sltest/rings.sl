// Concentric rings in (s, t), antialiased by their filter width.
// image: 48 48
// golden: rings.exr fail 0.002 failpercent 1 max 0.05
#include "filterwidth.h"

surface rings(float freq = 6; color ink = color(0.1, 0.2, 0.5))
{
    float r = distance(point(s, t, 0), point(0.5, 0.5, 0)) * freq;
    float w = filterwidth(r);
    float x = mod(r, 1);
    float ring = smoothstep(0.5 - w, 0.5 + w, x) - smoothstep(1 - w, 1 + w, x);
    Ci = mix(Cs, ink, ring);
    Oi = 1;
}
