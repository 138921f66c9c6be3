// environment("reflection", R, "blur", b, "samples", n) is the fraction of
// n rays in a cone about R that hit something. The test host's scene is
// the plane z = 2 in front of P = (u, 0, 1): rays towards +z hit it.
// expect: 1 0
// expect: 1
// expect: 0.5
// expect: 0
surface environment_reflection()
{
    float towards = environment("reflection", vector(0, 0, 1));
    float away = environment("reflection", vector(0, 0, -1), "samples", 8);
    printf("%g %g\n", towards, away);
    /* a hemisphere about +z: every ray heads for the plane */
    printf("%g\n", environment("reflection", vector(0, 0, 1), "blur", 0.999, "samples", 32));
    /* a hemisphere about +x: half of it (stratified samples) reaches z = 2 */
    float side = environment("reflection", vector(1, 0, 0), "blur", 1, "samples", 256);
    printf("%g\n", side > 0.4 && side < 0.6 ? 0.5 : side);
    printf("%g\n", raylevel());
}
