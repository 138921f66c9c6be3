/*
 * bentpointlight.sl: a point light that shades with the bent normal and
 * the ambient occlusion instead of a shadow (Landis, "Production-Ready
 * Global Illumination", section 5.4.5, Figure 5.12's right half): "pass
 * it the bent normal rather than the original surface normal and then
 * attenuate it with the occlusion channel": a soft fill light that needs
 * no shadow pass and casts no ray.
 *
 * The lit point's normal, accessibility and bent normal come from
 * Listing 5.3's screen-space passes (stdlib/include/occlpasses.h: normalMap,
 * ambOcclMap, bentNormalMap, ambOcclDensity). What it gives a surface's
 * diffuse() is what shaders/pointlight.sl gives with the bent normal bent
 * in place of N, scaled by the accessibility occ:
 *     intensity * lightcolor * occ * max(0, bent . Ln) / d^2
 * Ln the unit direction to `from`, d its distance. It shines along the
 * normal (illuminate(Ps + Nn)), so diffuse(Nf) takes that at full weight;
 * __nonspecular = 1 keeps it out of specular(), as a fill light. Without
 * passes (empty names, and a normal from calculatenormal) it is a point
 * light without shadows.
 */
#include "occlpasses.h"

light bentpointlight(float intensity = 1;
                     color lightcolor = 1;
                     point from = point "shader" (0, 0, 0);
                     string normalMap = "";
                     string ambOcclMap = "";
                     string bentNormalMap = "";
                     float ambOcclDensity = 1;
                     output uniform float __nonspecular = 1;)
{
    normal Nn = 0, bent = 0;
    float occ = 1;
    occlpasses(Ps, E, normalMap, ambOcclMap, bentNormalMap, ambOcclDensity, Nn, bent, occ);
    vector Lp = from - Ps;
    float d2 = Lp . Lp;
    float cosb = max(0, bent . normalize(Lp));
    illuminate(Ps + Nn)
        Cl = occ * cosb * intensity * lightcolor / d2;
}
