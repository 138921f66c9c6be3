/* sky.sl: a lat-long environment map made on a grid (run by slshade): s is
 * the longitude, t = 0 the zenith (RISpec's lat-long layout, z up). A blue
 * sky brightening to the horizon, a warm sun, brown ground. */
surface sky(float sunTheta = 0.7; float sunPhi = 1.0;)
{
    float phi = 2 * PI * s - PI, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    vector sun = vector(sin(sunTheta) * cos(sunPhi), sin(sunTheta) * sin(sunPhi), cos(sunTheta));
    float up = zcomp(d);
    color c = mix(color(0.85, 0.9, 1.0), color(0.25, 0.45, 0.9), clamp(up, 0, 1));
    if (up < 0)
        c = mix(color(0.55, 0.45, 0.35), color(0.3, 0.22, 0.15), clamp(-up * 3, 0, 1));
    c += color(6, 5, 3.5) * pow(max(0, d . sun), 200);
    Ci = c;
    Oi = 1;
}
