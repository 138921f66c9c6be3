// An unused shader parameter is a warning; the shader still runs.
// expect compile warning: 5:33 unused parameter 'Ks'
// expect: 1
surface warn_unused_param(float Kd = 1;
                          float Ks = 0.5;
                          output float aov = 0;)
{
    printf("%g\n", Kd);
}
