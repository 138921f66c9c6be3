/* arealight.sl: a light for AreaLightSource. The renderer runs it at each
 * sample point P of the light's geometry, with that surface's normal N,
 * and averages the samples over the surface: each point emits into the
 * hemisphere N faces, with Lambert's cosine and the inverse square of the
 * distance, so far away the light is as bright as a pointlight of the
 * same intensity that faces the point.
 * shadowname: "" for none, or "raytrace" to trace a ray from the lit point
 * to each sample (soft shadows as the samples see more or less of it). A traced shadow is the
 * colour transmission() lets through: a surface of opacity Oi passes 1 - Oi
 * of the light, channel by channel (coloured glass casts coloured shadows). */
light arealight(float intensity = 1; color lightcolor = 1; string shadowname = "";)
{
    color unshadowed = 1;
    if (shadowname == "raytrace")
        unshadowed = transmission(Ps, P);
    illuminate(P, N, PI / 2) {
        float d2 = L . L;
        Cl = unshadowed * intensity * lightcolor * (normalize(N) . L) / (d2 * sqrt(d2));
    }
}
