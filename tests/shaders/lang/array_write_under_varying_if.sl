// An element assigned under a varying condition: only those points change.
// grid: 3
// expect: 1 0
// expect: 1 0
// expect: 1 5
surface array_write_under_varying_if()
{
    float a[2] = {1, 0};
    if (u > 0.75)
        a[1] = 5;
    printf("%g %g\n", a[0], a[1]);
}
