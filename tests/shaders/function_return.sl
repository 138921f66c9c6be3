// User functions with parameters and return; the chapter's vector2color.
// expect: 0.5 1 0
// expect: 9
color vector2color(vector v) {
    return ((color v) + 1) / 2;
}
float sq(float x) { return x * x; }
surface function_return()
{
    color c = vector2color(vector(0, 1, -1));
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    printf("%g\n", sq(3));
}
