// A light that reads the eye only through rayinfo("origin") and
// rayinfo("direction") sees the E and I of the point being lit (E is the
// origin here, I = Ps - E = P): the builtin table says those rows read
// them, so the light is given them though its code names neither.
// grid: 3
// expect: 1 1
// expect: 1 1
// expect: 1 1
light eyeray()
{
    point o = point(9);
    vector d = vector(9);
    rayinfo("origin", o);
    rayinfo("direction", d);
    Cl = color(xcomp(d), ycomp(d), zcomp(d)) + color(xcomp(o), ycomp(o), zcomp(o));
}

surface lit()
{
    color a = ambient();
    vector seen = vector(comp(a, 0), comp(a, 1), comp(a, 2));
    printf("%g %g\n", length(seen - I) < 1e-6, length(I) > 0);
}
