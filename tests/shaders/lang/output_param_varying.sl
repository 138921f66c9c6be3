// An output shader parameter is written by the shader; its default runs first.
// grid: 2
// expect: 1 0
// expect: 1 2
surface output_param_varying(output varying float aov = 1;
                             output float flag = 0;)
{
    float before = aov;
    aov = u * 2;
    flag = 1;
    printf("%g %g\n", before, aov);
}
