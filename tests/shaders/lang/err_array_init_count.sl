// The wrong number of values for an array.
// expect error: 5:18 the initialisation of 'a' needs 3 values, not 2
surface err_array_init_count()
{
    float a[3] = {1, 2};
    Ci = a[0];
}
