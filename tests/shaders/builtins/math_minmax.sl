// min and max of three or more values, floats and componentwise colours.
// expect: -1 7
// expect: 0 1 -2
// expect: 3 5 4
surface math_minmax()
{
    printf("%g %g\n", min(3, -1, 2, 5), max(3, -1, 7));
    color a = min(color(0, 1, 2), color(1, 1, -2), color(3));
    color b = max(color(0, 1, 2), color(1, 5, -2), color(3, 0, 4));
    printf("%g %g %g\n", comp(a, 0), comp(a, 1), comp(a, 2));
    printf("%g %g %g\n", comp(b, 0), comp(b, 1), comp(b, 2));
}
