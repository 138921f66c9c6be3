// A uniform local of a function called with a varying value: the error is
// in the function, with a note at the call.
// expect error: 8:7 uniform variable 'k' is assigned a varying value
// expect error count: 1
float scale(float x)
{
    uniform float k;
    k = x * 2;
    return k;
}
surface err_uniform_in_function()
{
    Ci = scale(1) + scale(u);
}
