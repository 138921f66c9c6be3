// distance, ptlined, faceforward with a reference normal, refract, fresnel
// in both forms, the set*comp family.
// expect: 5 1 1 1.41421
// expect: -0 -0 -1 0 0 1
// expect: 0 -1 0 0 0 0
// expect: 0.04 0.96 1 0
// expect: 0 1 0 0 -1 0
// expect: 7 2 9 5
surface geometry()
{
    printf("%g %g %g %g\n", distance(point(0), point(3, 4, 0)),
           ptlined(point(0), point(2, 0, 0), point(1, 1, 0)),
           ptlined(point(0), point(2, 0, 0), point(-1, 0, 0)),
           ptlined(point(1), point(1), point(2, 2, 1)));
    vector a = faceforward(vector(0, 0, 1), vector(0, 0, 1), vector(0, 0, 1));
    vector b = faceforward(vector(0, 0, 1), vector(0, 0, 1), vector(0, 0, -1));
    printf("%g %g %g %g %g %g\n", xcomp(a), ycomp(a), zcomp(a), xcomp(b), ycomp(b), zcomp(b));
    vector t = refract(vector(0, -1, 0), vector(0, 1, 0), 1 / 1.5);
    vector tir = refract(normalize(vector(1, -0.1, 0)), vector(0, 1, 0), 1.5);
    printf("%g %g %g %g %g %g\n", xcomp(t), ycomp(t), zcomp(t), xcomp(tir), ycomp(tir), zcomp(tir));
    float kr, kt, kr2, kt2;
    vector R, T;
    fresnel(vector(0, -1, 0), vector(0, 1, 0), 1 / 1.5, kr, kt);
    fresnel(normalize(vector(1, -0.1, 0)), vector(0, 1, 0), 1.5, kr2, kt2, R, T);
    printf("%.3g %.3g %g %g\n", kr, kt, kr2, kt2);
    fresnel(vector(0, -1, 0), vector(0, 1, 0), 1, kr, kt, R, T);
    printf("%g %g %g %g %g %g\n", xcomp(R), ycomp(R), zcomp(R), xcomp(T), ycomp(T), zcomp(T));
    point p = point(1, 2, 3);
    setxcomp(p, 7);
    setzcomp(p, 9);
    color c = color(1, 2, 3);
    setcomp(c, 2, 5);
    printf("%g %g %g %g\n", xcomp(p), ycomp(p), zcomp(p), comp(c, 2));
}
