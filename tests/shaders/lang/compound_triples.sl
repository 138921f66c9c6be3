// Operator-assignments on colors.
// expect: 0.5 1.5 2.5
surface compound_triples()
{
    color c = color(1, 2, 3);
    c *= 2;
    c /= 4;
    c += color(1);
    c -= 1.5;
    c += color(0.5, 1, 1.5);
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
}
