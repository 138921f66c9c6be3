/*
 * reflenvlight.sl: the reflection environment as a light, the second of
 * the three lights of Landis, "Production-Ready Global Illumination",
 * section 5.5 (key, reflection environment, ambient environment): every
 * surface that calls specular() reflects the environment map, attenuated
 * by the reflection occlusion of Listing 5.2 (shaders/refloctl.sl, section
 * 5.3), through the ordinary light loop.
 *
 * The lit point's normal comes from normalMap (channels 0-2, the normal N
 * as an output variable of a pass rendered with the beauty's camera,
 * current space), the reflection occlusion from reflOcclMap (channel 0:
 * Listing 5.2's pass, white where a reflection sees the environment), both
 * read at the point's NDC position; an empty reflOcclMap leaves every
 * reflection unoccluded. The mirror direction R = reflect(I, Nn), Nn faced
 * towards the eye, is looked up in envMap in environmentSpace with
 * envBlur. The light sits along R (illuminate(Ps + R)), so specular(Nf, V,
 * roughness) takes at full weight
 *     intensity * lightcolor * reflOccl * environment(R)
 * and __nondiffuse = 1 keeps it out of diffuse(): the surface's Ks and
 * specularcolor scale it as they scale its highlights.
 */
#include "occlpasses.h"

light reflenvlight(float intensity = 1;
                   color lightcolor = 1;
                   string envMap = "";
                   string environmentSpace = "world";
                   float envBlur = 0;
                   string normalMap = "";
                   string reflOcclMap = "";
                   output uniform float __nondiffuse = 1;)
{
    normal Nn = 0, bent = 0;
    float unused = 1;
    occlpasses(Ps, E, normalMap, "", "", 1, Nn, bent, unused);
    vector R = normalize(reflect(Ps - E, Nn));
    float refl = 1;
    if (reflOcclMap != "") {
        point Pndc = transform("NDC", Ps);
        refl = float texture(reflOcclMap[0], xcomp(Pndc), ycomp(Pndc));
    }
    color Cenv = 0;
    if (envMap != "")
        Cenv = color environment(envMap, normalize(vtransform(environmentSpace, R)),
                                 "blur", envBlur, "filter", "gaussian");
    illuminate(Ps + R)
        Cl = intensity * lightcolor * refl * Cenv;
}
