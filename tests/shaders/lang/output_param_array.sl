// An output array parameter.
// expect: 0 1 2
surface output_param_array(output float ramp[3] = {9, 9, 9};)
{
    float i;
    for (i = 0; i < 3; i += 1)
        ramp[i] = i;
    printf("%g %g %g\n", ramp[0], ramp[1], ramp[2]);
}
