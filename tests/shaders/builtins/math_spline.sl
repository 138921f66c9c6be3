// spline: catmull-rom by default through the inner values; the basis forms.
// expect: 1 2 1.5 1
// expect: 0 3 1.5
// expect: 1 2 3
// expect: 4 5 6
// expect: 0 1 2
// expect: 1 3
// expect: 1 2.5 4
surface math_spline()
{
    printf("%g %g %g %g\n", spline(0, 0, 1, 2, 3), spline(1, 0, 1, 2, 3), spline(0.5, 0, 1, 2, 3),
           spline(-5, 0, 1, 2, 3));
    printf("%g %g %g\n", spline("bezier", 0, 0, 1, 2, 3), spline("bezier", 1, 0, 1, 2, 3),
           spline("bezier", 0.5, 0, 1, 2, 3));
    color c = spline(0, color(0), color(1, 2, 3), color(4, 5, 6), color(7));
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    c = spline(1, color(0), color(1, 2, 3), color(4, 5, 6), color(7));
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    point p = spline("linear", 0.5, point(9), point(0, 1, 2), point(0, 1, 2), point(9));
    printf("%g %g %g\n", xcomp(p), ycomp(p), zcomp(p));
    printf("%g %g\n", spline("b-spline", 0, 0, 1, 2, 3, 4) * 1, spline("b-spline", 1, 0, 1, 2, 3, 4));
    printf("%g %g %g\n", spline("linear", 0, 0, 1, 2.5, 4, 5), spline("linear", 0.5, 0, 1, 2.5, 4, 5),
           spline("linear", 1, 0, 1, 2.5, 4, 5));
}
