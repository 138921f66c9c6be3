// An operator-assignment on a whole array.
// expect error: 6:7 '+=' cannot apply to a whole array; assign its elements
surface err_array_compound_whole()
{
    float a[2] = {1, 2}, b[2] = {3, 4};
    a += b;
    Ci = a[0];
}
