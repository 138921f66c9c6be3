// A triple's component read as c[i], as PRMan and Aqsis accept: colours,
// points, vectors and normals, constant and varying indices, and an element
// of an array of triples indexed again.
// grid: 3
// expect: 0.25 0.5 0.75 | 4 5 6 | 6 | 2 | 0.25
// expect: 0.25 0.5 0.75 | 4 5 6 | 6 | 2 | 0.5
// expect: 0.25 0.5 0.75 | 4 5 6 | 6 | 2 | 0.75
surface t_triple_component_read(color Colour1 = color(0.25, 0.5, 0.75))
{
    point p = point(4, 5, 6);
    vector pts[2] = {vector(1, 2, 3), vector(7, 8, 6)};
    normal n = normal(0, 2, 0);
    float i = u * 2;
    printf("%g %g %g | %g %g %g | %g | %g | %g\n", Colour1[0], Colour1[1], Colour1[2],
           p[0], p[1], p[2], pts[1][2], n[1], Colour1[i]);
}
