// Compound assignment to elements.
// grid: 2
// expect: 3 20
// expect: 4 20
surface array_compound_assign()
{
    float a[2] = {2, 10};
    a[0] += 1 + u;
    a[1] *= 2;
    printf("%g %g\n", a[0], a[1]);
}
