/* env.sl: the environment map of the figures, made on a grid by slshade
 * (a stand-in for section 5.2's unwrapped chrome sphere):
 *   slshade -g 256 128 -o Ci env.exr env.slo
 * RISpec's lat-long layout, z up: s is the longitude (0 at the left
 * edge), t = 0 the zenith. A blue sky brightening to the horizon, a warm
 * sun, a white soft box high on one side, a red wall and a yellow one low
 * on others, a green ground: light that differs with direction, so that
 * lookups along the normal and the reflection show where it comes from. */
surface env(float sunTheta = 0.75; float sunPhi = 0.6;)
{
    float phi = 2 * PI * s, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    vector sun = vector(sin(sunTheta) * cos(sunPhi), sin(sunTheta) * sin(sunPhi), cos(sunTheta));
    float up = zcomp(d);
    color c = mix(color(0.9, 0.92, 1.0), color(0.2, 0.4, 0.95), clamp(up, 0, 1));
    if (up < 0)
        c = mix(color(0.35, 0.5, 0.25), color(0.15, 0.3, 0.1), clamp(-up * 3, 0, 1));
    /* walls from the ground to 25 degrees up */
    float el = asin(clamp(up, -1, 1));
    if (el > -0.05 && el < 0.45) {
        if (phi > 2.4 && phi < 3.4)
            c = color(0.9, 0.2, 0.1);
        else if (phi > 4.3 && phi < 5.0)
            c = color(0.95, 0.8, 0.2);
    }
    /* a soft box: a bright square 40 degrees up, opposite the sun */
    if (el > 0.55 && el < 0.95 && phi > 3.6 && phi < 4.2)
        c = color(3, 3, 3);
    c += color(12, 9, 6) * pow(max(0, d . sun), 400);
    Ci = c;
    Oi = 1;
}
