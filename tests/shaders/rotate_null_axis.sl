// rotate about a null axis returns Q unchanged and warns once for the call
// site (not once per point).
// grid: 8
// expect warning: 8 rotate
// expect: 1 2 3
surface rotate_null_axis()
{
    vector q = rotate(vector(1, 2, 3), 1, point(0), point(0));
    if (u == 0)
        printf("%g %g %g\n", xcomp(q), ycomp(q), zcomp(q));
}
