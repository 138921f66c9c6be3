// Whole-array assignment copies every element.
// expect: 1 2 3
// expect: 9 2 3
surface array_whole_assign()
{
    float a[3] = {1, 2, 3}, b[3];
    b = a;
    a[0] = 9;
    printf("%g %g %g\n", b[0], b[1], b[2]);
    b = a;
    printf("%g %g %g\n", b[0], b[1], b[2]);
}
