/* Seed for fuzz_slc (fuzz/README.md). */
surface occl(float samples = 8; float maxdist = 1e30)
{
    normal Nf = faceforward(normalize(N), I);
    float hits = 0;
    gather("illuminance", P, Nf, PI / 2, samples, "maxdist", maxdist) hits += 1;
    Ci = 1 - hits / samples + occlusion(P, Nf, samples) * 0 + Du(s) * Dv(t) * area(P);
    Oi = 1;
}
