/* spotlight.sl: the standard spot light: a point light restricted to a cone
 * about the line from `from` to `to`, fully bright inside coneangle -
 * conedeltaangle of it and fading smoothly to dark at coneangle, with the
 * falloff cos(angle)^beamdistribution towards the edge and the inverse
 * square of the distance. Angles are in radians. shadowname: "" for
 * none, "raytrace" to trace a shadow ray to the light (transmission()), or
 * a shadow map, read with shadowbias (world units, added to the depth
 * change across one map texel) and shadowsamples. A traced shadow is the
 * colour transmission() lets through: a surface of opacity Oi passes 1 - Oi
 * of the light, channel by channel (coloured glass casts coloured shadows). */
light spotlight(float intensity = 1; color lightcolor = 1;
                point from = point "shader" (0, 0, 0);
                point to = point "shader" (0, 0, 1);
                float coneangle = radians(30);
                float conedeltaangle = radians(5);
                float beamdistribution = 2; string shadowname = "";
                float shadowbias = 0.01; float shadowsamples = 16;)
{
    uniform vector A = normalize(to - from);
    float cosoutside = cos(coneangle);
    float cosinside = cos(coneangle - conedeltaangle);
    color unshadowed = 1;
    if (shadowname == "raytrace")
        unshadowed = transmission(Ps, from);
    else if (shadowname != "")
        unshadowed = 1 - shadow(shadowname, Ps, "bias", shadowbias, "samples", shadowsamples);
    illuminate(from, A, coneangle) {
        float d2 = L . L;
        float cosangle = (L . A) / sqrt(d2);
        float atten = pow(cosangle, beamdistribution) / d2;
        atten *= smoothstep(cosoutside, cosinside, cosangle);
        Cl = unshadowed * atten * intensity * lightcolor;
    }
}
