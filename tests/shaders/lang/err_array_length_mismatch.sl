// Whole-array assignment needs the same type and length.
// expect error: 6:9 the assignment needs a 'float[3]', not 'float[2]'
surface err_array_length_mismatch()
{
    float a[3], b[2] = {1, 2};
    a = b;
    Ci = a[0];
}
