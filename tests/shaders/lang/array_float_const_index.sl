// A float array: declaration with values, reads and writes at constant indices.
// expect: 1 2 3
// expect: 1 5 3
surface array_float_const_index()
{
    float a[3] = {1, 2, 3};
    printf("%g %g %g\n", a[0], a[1], a[2]);
    a[1] = a[0] + 4;
    printf("%g %g %g\n", a[0], a[1], a[2]);
}
