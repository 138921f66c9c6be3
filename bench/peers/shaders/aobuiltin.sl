/*
 * aobuiltin.sl: the occlusion() builtin for the peer benchmark, Ci the
 * open fraction of the hemisphere over N. Pixie's occlusion() casts
 * stratified rays in a grid (asked for 64, it casts 80) and by default
 * interpolates from its irradiance cache: "maxerror" 0 turns the cache off,
 * so both renderers trace every shading point with 80 rays.
 */
surface aobuiltin(float samples = 80;)
{
    normal NN = faceforward(normalize(N), I);
#ifdef SLRENDER
    float occ = occlusion(P, NN, samples);
#else
    float occ = occlusion(P, NN, samples * 0.8, "maxerror", 0);
#endif
    Ci = 1 - occ;
    Oi = 1;
}
