/* distantlight.sl: the standard distant light: parallel rays from `from`
 * towards `to` (in the light's shader space), of one colour everywhere.
 * shadowname: "" for none, "raytrace" to trace a shadow ray against the
 * light's direction, or a shadow map, read with shadowbias (world units,
 * added to the depth change across one map texel) and shadowsamples. A traced shadow is the
 * colour transmission() lets through: a surface of opacity Oi passes 1 - Oi
 * of the light, channel by channel (coloured glass casts coloured shadows). */
light distantlight(float intensity = 1; color lightcolor = 1;
                   point from = point "shader" (0, 0, 0);
                   point to = point "shader" (0, 0, 1); string shadowname = ""; float shadowbias = 0.01;
                 float shadowsamples = 16;)
{
    color unshadowed = 1;
    if (shadowname == "raytrace")
        unshadowed = transmission(Ps, Ps - 1e9 * normalize(to - from));
    else if (shadowname != "")
        unshadowed = 1 - shadow(shadowname, Ps, "bias", shadowbias, "samples", shadowsamples);
    solar(to - from, 0)
        Cl = unshadowed * intensity * lightcolor;
}
