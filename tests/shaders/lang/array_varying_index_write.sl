// A varying index writes one element per point; the others keep their values.
// grid: 4
// expect: 7 1 2 3
// expect: 0 7 2 3
// expect: 0 1 7 3
// expect: 0 1 2 7
surface array_varying_index_write()
{
    float a[4] = {0, 1, 2, 3};
    a[u * 3] = 7;
    printf("%g %g %g %g\n", a[0], a[1], a[2], a[3]);
}
