// A varying value into a uniform variable: the error names both places.
// expect error: 6:7 uniform variable 'x' is assigned a varying value
surface err_varying_to_uniform()
{
    uniform float x = 0;
    x = u;
    Ci = x;
}
