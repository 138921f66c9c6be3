/*
 * occlpasses.h: Listing 5.3's occlusion and bent-normal passes read back in
 * a light shader (Landis, "Production-Ready Global Illumination", section
 * 5.4.5), for the lights that shade with the bent normal and the occlusion
 * instead of a shadow (shaders/bentpointlight.sl, bentspotlight.sl).
 *
 * The passes are screen-space images rendered with the beauty's camera,
 * read at the lit point's NDC position: normalMap (channels 0-2) the normal
 * N of the occlusion pass (an output variable: Display "+n.exr" "openexr"
 * "N"), ambOcclMap (channel 0) the accessibility, bentNormalMap (channels
 * 0-2, encoded (offset + 1) / 2) the bent normal's offset from N, both in
 * current space as shaders/occlusion.sl writes them.
 *
 *   occlpasses(Ps, E, normalMap, ambOcclMap, bentNormalMap, density,
 *              Nn, bent, occ)
 * sets Nn to the unit normal faced towards E (calculatenormal(Ps) without a
 * normalMap, which a renderer that gives lights no derivatives leaves 0),
 * bent to the unit bent normal (Nn without a bentNormalMap) and occ to the
 * accessibility mixed towards 1 by 1 - density (1 without an ambOcclMap).
 */
#ifndef OCCLPASSES_H
#define OCCLPASSES_H

void occlpasses(point Ps; point E; string normalMap; string ambOcclMap;
                string bentNormalMap; float density;
                output normal Nn; output normal bent; output float occ)
{
    float ambS = 0, ambT = 0;
    Nn = calculatenormal(Ps);
    occ = 1;
    if (normalMap != "" || ambOcclMap != "" || bentNormalMap != "") {
        point Pndc = transform("NDC", Ps);
        ambS = xcomp(Pndc);
        ambT = ycomp(Pndc);
    }
    if (normalMap != "")
        Nn = normal color texture(normalMap[0], ambS, ambT);
    Nn = normalize(faceforward(Nn, Ps - E, Nn));
    bent = Nn;
    if (ambOcclMap != "")
        occ = mix(1, float texture(ambOcclMap[0], ambS, ambT), density);
    if (bentNormalMap != "") {
        color c = color texture(bentNormalMap[0], ambS, ambT);
        bent = normalize(Nn + (-1 + 2 * (normal c)));
    }
}

#endif
