// A polymorphic call under '*' or '/' takes the type the context wants
// only when the other operand is a float: `1 * noise(p)` assigned to a
// colour is colour noise, as `1 * color noise(p)` is, while `v * noise(p)`
// with a vector v stays float noise, so `q += v * noise(q)` moves q along
// v (the displacement shaders' P += N * noise(P)). A sum or difference
// keeps it float (`c *= 1 - a + a * noise(x)`: a brightness, not a hue).
// Nested products and '?:' carry the wanted type down; two polymorphic
// operands both stay float.
// expect: 1 1
// expect: 1 1
// expect: 1
// expect: 1 1
// expect: 1 1
surface poly_arith()
{
    point p = point(0.31, 0.77, 1.13);
    color c = 1 * noise(p);
    color cc = 1 * color noise(p);
    printf("%g %g\n", comp(c, 0) != comp(c, 1) ? 1 : 0, c == cc ? 1 : 0);
    vector v = vector(1, 1, 1);
    point q = p;
    q += v * noise(q);
    float n = noise(p);
    printf("%g %g\n", xcomp(q) - xcomp(p) == ycomp(q) - ycomp(p) ? 1 : 0,
           xcomp(q) == xcomp(p) + n ? 1 : 0);
    color nested = (u > 2 ? noise(p) : 2 * noise(p)) * 0.5 / 1;
    printf("%g\n", nested == color noise(p) ? 1 : 0);
    color both = noise(p) * noise(p);
    printf("%g %g\n", comp(both, 0) == comp(both, 2) ? 1 : 0, comp(both, 0) == n * n ? 1 : 0);
    color wood = 1;
    wood *= 1 - 0.4 + 0.8 * noise(p);
    printf("%g %g\n", comp(wood, 0) == comp(wood, 1) ? 1 : 0, comp(wood, 0) == 0.6 + 0.8 * n ? 1 : 0);
}
