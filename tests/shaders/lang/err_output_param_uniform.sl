// An output parameter is uniform unless declared varying.
// expect error: 5:9 uniform variable 'aov' is assigned a varying value
surface err_output_param_uniform(output float aov = 0;)
{
    aov = u;
}
