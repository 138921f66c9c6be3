/* skies.sl: the lat-long maps the diffuse light of an environment is
 * measured on (tests/scripts/irradiance.sh, the report), made on a grid
 * by slshade in RISpec's layout (z up, s the longitude, t = 0 the zenith):
 *   slshade -g 256 128 -param kind K -o Ci sky.exr skies.slo
 * kind 0: a smooth sky, L = 1 + z (its irradiance has a closed form,
 *         E(n)/pi = 1 + 2/3 n.z);
 *      1: that sky and a sun 5 degrees across, 50 times the sky's zenith
 *         radiance, 40 degrees above the horizon;
 *      2: the same sun at 1000 times;
 *      3: a detailed outdoor map as a photograph holds one: a blue sky
 *         with clouds of turbulent noise, a warm sun 3 degrees across at
 *         400, a ragged tree line, a textured field below with a bright
 *         wall of windows on one side. */
surface skies(float kind = 0;)
{
    float phi = 2 * PI * s - PI, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    float z = zcomp(d);
    vector sun = vector(sin(0.87) * cos(0.6), sin(0.87) * sin(0.6), cos(0.87));
    color c = 1 + z;
    if (kind == 1 || kind == 2) {
        if (d . sun > cos(radians(2.5)))
            c = kind == 1 ? 50 : 1000;
    } else if (kind == 3) {
        point q = point(d) * 6;
        float turb = 0, f = 1;
        uniform float o;
        for (o = 0; o < 5; o += 1) {
            turb += abs(noise(q * f) - 0.5) / f;
            f *= 2;
        }
        float cloud = smoothstep(0.35, 0.75, turb) * smoothstep(0.0, 0.25, z);
        c = mix(color(0.75, 0.85, 1.1), color(0.15, 0.35, 0.9), clamp(z, 0, 1));
        c = mix(c, color(1.6, 1.6, 1.7) * (0.7 + 0.6 * noise(q * 3)), cloud);
        vector sun3 = vector(sin(1.05) * cos(2.2), sin(1.05) * sin(2.2), cos(1.05));
        float cs = d . sun3;
        if (cs > cos(radians(1.5)))
            c = color(400, 360, 300);
        else
            c += color(3, 2.4, 1.6) * pow(max(0, cs), 200);
        float trees = 0.06 + 0.05 * noise(phi * 8) + 0.03 * noise(phi * 40);
        if (z < trees && z > -0.02)
            c = color(0.05, 0.08, 0.04) * (0.5 + noise(q * 12));
        if (z <= -0.02) {
            float g = noise(q * 10) * 0.6 + noise(q * 40) * 0.4;
            c = mix(color(0.12, 0.1, 0.05), color(0.3, 0.35, 0.12), g);
            if (phi > 3.8 && phi < 4.6 && z > -0.35) {
                float win = step(0.5, mod(phi * 30, 1)) * step(0.4, mod(z * 25, 1));
                c = mix(color(0.4, 0.38, 0.35), color(6, 5.5, 4.5), win);
            }
        }
    }
    Ci = c;
    Oi = 1;
}
