/*
 * ambenvlight.sl: the Ambient Environment as a light (Landis, "Production-
 * Ready Global Illumination", sections 5.4.3-5.4.4): one light that gives
 * every surface its fill from an environment map, looked up along the
 * surface's bent normal with a wide blur and attenuated by the ambient
 * occlusion, through the ordinary light loop: any surface that calls
 * diffuse() (matte, plastic, ...) takes it with no change to its shader.
 *
 * The surface's normal, the occlusion and the bent-normal offset come from
 * three screen-space passes rendered with the beauty's camera, read at the
 * lit point's NDC position: normalMap (channels 0-2) the normal N of the
 * occlusion pass (an output variable: Display "+n.exr" "openexr" "N"),
 * ambOcclMap (channel 0) the occlusion and bentNormalMap (channels 0-2,
 * encoded (offset + 1) / 2) the offset, as Listing 5.3 writes them
 * (shaders/occlusion.sl, once plain and once with doBendNormal), in
 * current space, where this light adds them; the normal is faced towards
 * the eye as a surface's Nf is. Without normalMap the light takes
 * calculatenormal(Ps), which needs a renderer that gives a light the
 * lit grid's derivatives (rendrib gives none: the light is then black).
 * An empty ambOcclMap or bentNormalMap skips it (occlusion 1, the normal
 * unbent).
 *
 * The light shines along the normal, illuminate(Ps + Nn): diffuse(Nf)
 * takes its colour at full weight, intensity * lightcolor * occlusion *
 * environment(bent normal, "blur", envBlur) in environmentSpace, or with
 * envIrradiance 1 the map's exact diffuse light along the bent normal,
 * environment(..., "irradiance", 1) = E/pi, in place of the blurred
 * lookup that stands in for it (make report measures both). Its
 * output parameters pass the occlusion and the bent normal (current
 * space) to a surface that asks with lightsource() inside illuminance
 * (__ambOcclusion, __bentNormal); __nonspecular = 1 asks renderers that
 * honour it to leave the light out of specular().
 */
light ambenvlight(float intensity = 1;
                  color lightcolor = 1;
                  string envMap = "";
                  string environmentSpace = "world";
                  float envBlur = 0.3;
                  float envIrradiance = 0;
                  string normalMap = "";
                  string ambOcclMap = "";
                  string bentNormalMap = "";
                  float ambOcclDensity = 1;
                  output varying float __ambOcclusion = 1;
                  output varying normal __bentNormal = 0;
                  output uniform float __nonspecular = 1;)
{
    normal Nn = calculatenormal(Ps);
    float occ = 1, ambS = 0, ambT = 0;
    if (normalMap != "" || ambOcclMap != "" || bentNormalMap != "") {
        point Pndc = transform("NDC", Ps);
        ambS = xcomp(Pndc);
        ambT = ycomp(Pndc);
    }
    if (normalMap != "")
        Nn = normal color texture(normalMap[0], ambS, ambT);
    Nn = normalize(faceforward(Nn, Ps - E, Nn));
    normal bent = Nn;
    if (ambOcclMap != "") {
        occ = float texture(ambOcclMap[0], ambS, ambT);
        occ = mix(1, occ, ambOcclDensity);
    }
    if (bentNormalMap != "") {
        color c = color texture(bentNormalMap[0], ambS, ambT);
        bent = normalize(Nn + (-1 + 2 * (normal c)));
    }
    color Cenv = 0;
    if (envMap != "" && envIrradiance != 0)
        Cenv = color environment(envMap, normalize(vtransform(environmentSpace, bent)),
                                 "irradiance", 1);
    else if (envMap != "")
        Cenv = color environment(envMap, normalize(vtransform(environmentSpace, bent)),
                                 "blur", envBlur, "filter", "gaussian");
    __ambOcclusion = occ;
    __bentNormal = bent;
    illuminate(Ps + Nn)
        Cl = intensity * lightcolor * occ * Cenv;
}
