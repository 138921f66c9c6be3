// A displacement shader may write P and N.
// grid: 2
// expect: 0 0.5 1
// expect: 1 0.5 1
displacement displacement_moves_P(float Km = 0.5)
{
    P = P + N * Km;
    N = normal(0, 1, 0);
    printf("%g %g %g\n", xcomp(P), zcomp(P), ycomp(N));
}
