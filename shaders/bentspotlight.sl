/*
 * bentspotlight.sl: the standard spot light (shaders/spotlight.sl) shading
 * with the bent normal and the ambient occlusion instead of a shadow
 * (Landis, "Production-Ready Global Illumination", section 5.4.5, Figure
 * 5.12's right half, beside the spot light with ray-traced shadows on the
 * left): a soft fill that needs no shadow pass and casts no ray.
 *
 * The lit point's normal, accessibility and bent normal come from
 * Listing 5.3's screen-space passes (stdlib/include/occlpasses.h: normalMap,
 * ambOcclMap, bentNormalMap, ambOcclDensity). The cone, its soft edge and
 * the falloff are spotlight.sl's; what it gives a surface's diffuse() is
 * spotlight.sl's light with the bent normal in place of N, scaled by the
 * accessibility occ:
 *     intensity * lightcolor * occ * max(0, bent . Ln) * atten
 * atten = cos(angle)^beamdistribution / d^2, smoothed to 0 at coneangle
 * (angles in radians). It shines along the normal (illuminate(Ps + Nn)),
 * so diffuse(Nf) takes that at full weight; __nonspecular = 1 keeps it out
 * of specular(). Without passes it is the spot light without shadows.
 */
#include "occlpasses.h"

light bentspotlight(float intensity = 1;
                    color lightcolor = 1;
                    point from = point "shader" (0, 0, 0);
                    point to = point "shader" (0, 0, 1);
                    float coneangle = radians(30);
                    float conedeltaangle = radians(5);
                    float beamdistribution = 2;
                    string normalMap = "";
                    string ambOcclMap = "";
                    string bentNormalMap = "";
                    float ambOcclDensity = 1;
                    output uniform float __nonspecular = 1;)
{
    uniform vector A = normalize(to - from);
    float cosoutside = cos(coneangle);
    float cosinside = cos(coneangle - conedeltaangle);
    normal Nn = 0, bent = 0;
    float occ = 1;
    occlpasses(Ps, E, normalMap, ambOcclMap, bentNormalMap, ambOcclDensity, Nn, bent, occ);
    vector Lp = Ps - from;
    float d2 = Lp . Lp;
    float cosangle = (Lp . A) / sqrt(d2);
    float atten = 0;
    if (cosangle > cosoutside)
        atten = pow(cosangle, beamdistribution) / d2 * smoothstep(cosoutside, cosinside, cosangle);
    float cosb = max(0, bent . normalize(-Lp));
    illuminate(Ps + Nn)
        Cl = occ * cosb * atten * intensity * lightcolor;
}
