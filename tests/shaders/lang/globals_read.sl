// The test grid's globals: P = (u, 0, 1), s = t = u, N = (0, 0, -1).
// grid: 2
// expect: 0 0 0 -1
// expect: 1 1 1 -1
surface globals_read()
{
    printf("%g %g %g %g\n", xcomp(P), s, t, zcomp(N));
}
