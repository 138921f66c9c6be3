// Array parameters with default values.
// expect: 3 1 2 3
// expect: 0.5 0.25
surface array_param(float weights[3] = {1, 2, 3};
                    color tints[2] = {0.5, color(0.25)};)
{
    printf("%g %g %g %g\n", arraylength(weights), weights[0], weights[1], weights[2]);
    printf("%g %g\n", comp(tints[0], 0), comp(tints[1], 2));
}
