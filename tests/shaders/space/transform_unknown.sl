// An unknown coordinate system warns once for the call site and returns
// the point unchanged.
// grid: 4
// expect warning: 8 unknown coordinate system
// expect: 1 2 3
surface transform_unknown()
{
    point p = transform("nowhere", point(1, 2, 3));
    if (u == 0)
        printf("%g %g %g\n", xcomp(p), ycomp(p), zcomp(p));
}
