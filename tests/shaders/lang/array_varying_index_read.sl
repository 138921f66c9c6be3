// A varying index reads a different element at each point.
// grid: 5
// expect: 10
// expect: 20
// expect: 30
// expect: 40
// expect: 40
surface array_varying_index_read()
{
    float a[4] = {10, 20, 30, 40};
    float i = u * 4;
    printf("%g\n", a[i]);
}
