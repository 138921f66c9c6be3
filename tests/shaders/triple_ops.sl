// Triple arithmetic, dot (.) and cross (^).
// expect: 5 7 9
// expect: 32
// expect: 0 0 1
// expect: 2 4 6
// expect: 0.5 1 1.5
surface triple_ops()
{
    vector a = vector(1, 2, 3), b = vector(4, 5, 6);
    vector c = a + b;
    printf("%g %g %g\n", xcomp(c), ycomp(c), zcomp(c));
    printf("%g\n", a . b);
    vector x = vector(1, 0, 0) ^ vector(0, 1, 0);
    printf("%g %g %g\n", xcomp(x), ycomp(x), zcomp(x));
    vector d = 2 * a;
    printf("%g %g %g\n", xcomp(d), ycomp(d), zcomp(d));
    vector e = a / 2;
    printf("%g %g %g\n", xcomp(e), ycomp(e), zcomp(e));
}
