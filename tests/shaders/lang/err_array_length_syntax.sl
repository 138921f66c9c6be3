// An array length must be a whole number.
// expect error: 5:13 expected an array length (a whole number from 1 to 4096) before 'n'
surface err_array_length_syntax()
{
    float a[n];
}
