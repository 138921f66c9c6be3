// Indexing a scalar.
// expect error: 6:11 'x' is not an array
surface err_array_not_array()
{
    float x = 1;
    Ci = x[0];
}
