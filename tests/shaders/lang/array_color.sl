// Arrays of triples: colors and points.
// grid: 2
// expect: 0 0 1 | 4 5 6
// expect: 0 1 0 | 4 5 6
surface array_color()
{
    color pal[3] = {color(1, 0, 0), color(0, 1, 0), color(0, 0, 1)};
    point pts[2];
    pts[0] = point(1, 2, 3);
    pts[1] = pts[0] + vector(3);
    color c = pal[2 - u];
    printf("%g %g %g | %g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2),
           xcomp(pts[1]), ycomp(pts[1]), zcomp(pts[1]));
}
