// An array declared with '[]' and an initialiser '{...}' takes its length
// from the initialiser, a local or a shader parameter (PRMan and Pixie read
// `color MColours[] = {...}` so); spline walks all of it.
// expect: 3 2 4 | 2 1.5
surface array_length_from_init(float knots[] = {0, 0, 1, 2, 3, 3};)
{
    color c[] = {color(1), color(2), color(3)};
    float f[] = {1, 2};
    printf("%g %g %g | %g %g\n", arraylength(c), arraylength(f), arraylength(knots) - 2,
           comp(c[1], 0), spline(0.5, knots));
}
