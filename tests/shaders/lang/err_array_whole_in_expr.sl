// A whole array where a value is wanted.
// expect error: 6:10 'a' is an array of 3; use one element, 'a[i]'
surface err_array_whole_in_expr()
{
    float a[3] = {1, 2, 3};
    Ci = a + 1;
}
// expect error count: 1
