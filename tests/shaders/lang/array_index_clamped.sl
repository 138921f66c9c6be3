// Variable indices are truncated and clamped to the array.
// expect: 1 1 3 3 2
surface array_index_clamped()
{
    float a[3] = {1, 2, 3};
    float lo = -2, hi = 7, mid = 1.75;
    printf("%g %g %g %g %g\n", a[lo], a[mid - 1], a[hi], a[2], a[mid]);
}
