// ctransform between colour spaces; comp and setcomp on colours.
// expect: 0 1 1
// expect: 0.333333 1 0.5
// expect: 1 0 0
// expect: 0.25 0.5 0.75
// expect: 0.2 0.9 0.75
surface color_spaces()
{
    color h = ctransform("hsv", color(1, 0, 0));
    printf("%g %g %g\n", comp(h, 0), comp(h, 1), comp(h, 2));
    h = ctransform("hsl", color(0, 1, 0));
    printf("%g %g %g\n", comp(h, 0), comp(h, 1), comp(h, 2));
    color r = ctransform("hsv", "rgb", color(0, 1, 1));
    printf("%g %g %g\n", comp(r, 0), comp(r, 1), comp(r, 2));
    color c = ctransform("YIQ", "rgb", ctransform("xyz", "YIQ", ctransform("xyz", color(0.25, 0.5, 0.75))));
    printf("%.3g %.3g %.3g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    setcomp(c, 0, 0.2);
    setcomp(c, 1, 0.9);
    printf("%.3g %.3g %.3g\n", comp(c, 0), comp(c, 1), comp(c, 2));
}
