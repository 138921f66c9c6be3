// A uniform array written at a varying index.
// expect error: 6:14 uniform variable 'a' is assigned a varying value
surface err_array_uniform_varying_index()
{
    uniform float a[2] = {0, 0};
    a[u * 2] = 1;
    Ci = a[0];
}
