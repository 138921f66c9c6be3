// Assignments to a triple's component, c[i] = x and c[i] op= x, on
// variables, on an element of an array of triples and under a varying if,
// as PRMan and Aqsis accept.
// grid: 2
// expect: 1 0.5 0 | 4 5 12 | 9 2 3 | 0 4 0 | 0 7 0
// expect: 1 0.5 0 | 4 5 12 | 9 2 3 | 0 4 0 | 0 0 7
surface t_triple_component_write(float j = 1)
{
    color c = 0;
    c[0] = 1;
    c[1] += 0.5;
    point p = point(4, 5, 6);
    p[2] *= 2;
    point pts[2] = {point(1, 2, 3), point(0)};
    pts[0][0] = 9;
    pts[j][1] = 4;
    vector w = 0;
    if (u > 0.5)
        w[2] = 7;
    else
        w[1] = 7;
    printf("%c | %p | %p | %p | %p\n", c, p, pts[0], pts[1], w);
}
