/* Seed for fuzz_slc (fuzz/README.md). */
displacement bumps(float Km = 0.1; float freq = 4)
{
    float h = Km * (noise(freq * transform("shader", P)) - 0.5);
    P += h * normalize(N);
    N = calculatenormal(P);
}
volume fog(float d = 0.1) { Ci = mix(Ci, color(0.5), 1 - exp(-d * length(I))); }
imager tint(color c = 1) { Ci *= c; }
