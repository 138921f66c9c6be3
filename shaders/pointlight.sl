/* pointlight.sl: the standard point light: light from one point in every
 * direction, falling off as the inverse square of the distance.
 * shadowname: "" for none, "raytrace" to trace a shadow ray to the light
 * (transmission()), or a shadow map, read with shadowbias (world units,
 * added to the depth change across one map texel) and shadowsamples. A traced shadow is the
 * colour transmission() lets through: a surface of opacity Oi passes 1 - Oi
 * of the light, channel by channel (coloured glass casts coloured shadows). */
light pointlight(float intensity = 1; color lightcolor = 1;
                 point from = point "shader" (0, 0, 0); string shadowname = ""; float shadowbias = 0.01;
                 float shadowsamples = 16;)
{
    color unshadowed = 1;
    if (shadowname == "raytrace")
        unshadowed = transmission(Ps, from);
    else if (shadowname != "")
        unshadowed = 1 - shadow(shadowname, Ps, "bias", shadowbias, "samples", shadowsamples);
    illuminate(from)
        Cl = unshadowed * intensity * lightcolor / (L . L);
}
