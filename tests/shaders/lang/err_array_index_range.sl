// A constant index past the end.
// expect error: 6:12 index 3 is out of range for 'a' (0 to 2)
surface err_array_index_range()
{
    float a[3] = {1, 2, 3};
    Ci = a[3];
}
