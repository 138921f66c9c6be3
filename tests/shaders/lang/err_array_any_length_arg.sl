// An a[] parameter needs an array.
// expect error: 6:12 argument 1 of 'f' must be an array of 'float'
float f(float a[]) { return a[0]; }
surface err_array_any_length_arg()
{
    Ci = f(1);
}
