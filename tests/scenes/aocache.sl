/* The occlusion cache's shader for tests/scenes/golden_aocache.rib:
 * accessibility through occlusion() with "maxerror". */
surface aocache(float samples = 16; float maxerror = 0)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples, "maxerror", maxerror);
    Oi = 1;
}
