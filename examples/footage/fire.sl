/* fire.sl: one frame of a lat-long environment map with a fire in it
 * (examples/footage, run by slshade on a grid: s the longitude, t = 0 the
 * zenith, RISpec's layout, z up): a night sky over dark ground, and the
 * glow of a fire low on the horizon towards fireDir (radians of
 * longitude), its brightness flame and its spread (1: a quarter of the
 * sky) per frame, the "running footage" of the chapter's Figure 5.16. */
surface fire(float flame = 1; float fireDir = 0; float spread = 1;)
{
    float phi = 2 * PI * s - PI, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    vector f = vector(cos(fireDir), sin(fireDir), 0.15);
    float up = zcomp(d);
    color c = mix(color(0.05, 0.06, 0.12), color(0.01, 0.01, 0.04), clamp(up, 0, 1));
    if (up < 0)
        c = color(0.04, 0.03, 0.02);
    float g = max(0, normalize(f) . d);
    c += flame * color(4, 1.6, 0.4) * pow(g, 8 / max(spread, 0.05));
    Ci = c;
    Oi = 1;
}
