// Unary minus on floats and triples, ! on floats, unary plus.
// expect: -2 -1 -2 -3 0 1 2
surface unary_ops()
{
    float x = 2;
    vector v = vector(1, 2, 3);
    vector n = -v;
    printf("%g %g %g %g %g %g %g\n", -x, xcomp(n), ycomp(n), zcomp(n), !x, !0, +x);
}
