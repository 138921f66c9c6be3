// Typecasts in both forms and triple constructors.
// expect: 1 2 3
// expect: 4 4 4
// expect: 0 0 0
// expect: 7 7 7
surface casts()
{
    vector v = vector(1, 2, 3);
    color c = (color v);
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    color d = color 4;
    printf("%g %g %g\n", comp(d, 0), comp(d, 1), comp(d, 2));
    point o = point(0);
    printf("%g %g %g\n", xcomp(o), ycomp(o), zcomp(o));
    vector w = 7;
    printf("%g %g %g\n", xcomp(w), ycomp(w), zcomp(w));
}
