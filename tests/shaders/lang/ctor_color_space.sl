// A color built in a named color space is brought to rgb.
// expect: 1 0 0
// expect: 1 1 1
// expect: 0.25 0.5 0.75
surface ctor_color_space()
{
    color red = color "hsv" (0, 1, 1);
    color white = color "hsv" (0.5, 0, 1);
    color same = color "rgb" (0.25, 0.5, 0.75);
    printf("%g %g %g\n", comp(red, 0), comp(red, 1), comp(red, 2));
    printf("%g %g %g\n", comp(white, 0), comp(white, 1), comp(white, 2));
    printf("%g %g %g\n", comp(same, 0), comp(same, 1), comp(same, 2));
}
