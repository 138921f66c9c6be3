// Varying arrays: elements differ per point; sums over a uniform loop.
// grid: 3
// expect: 0
// expect: 1.5
// expect: 3
surface array_varying_elements()
{
    varying float a[3];
    float i, s = 0;
    for (i = 0; i < 3; i += 1)
        a[i] = u * i;
    for (i = 0; i < 3; i += 1)
        s += a[i];
    printf("%g\n", s);
}
