// A rim glow over plastic, rendered in its own scene (glow.rib).
// scene: glow.rib
// golden: glow.exr fail 0.004 failpercent 0.5 rms 0.001
surface glow(float Ka = 1, Kd = 0.6, Ks = 0.4, roughness = 0.1; color rim = color(1, 0.6, 0.2))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    float edge = pow(1 - abs(Nf . V), 3);
    Oi = Os;
    Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * specular(Nf, V, roughness)
               + rim * edge);
}
