// transform, vtransform and ntransform between named spaces (the test
// host's "world" is camera space shifted by (1,2,3): p_camera = p_world +
// (1,2,3); its "double" scales by 2, so going to it halves points and
// doubles normals: normals take the inverse transpose).
// expect: -1 -2 -2
// expect: 1 0 1
// expect: 2 4 6
// expect: 0 0 1
// expect: 0.5 0.5 0.5
// expect: 2 2 2
surface transform_named()
{
    point p = transform("world", point(0, 0, 1));
    printf("%g %g %g\n", xcomp(p), ycomp(p), zcomp(p));
    vector v = vtransform("world", vector(1, 0, 1));
    printf("%g %g %g\n", xcomp(v), ycomp(v), zcomp(v));
    point q = transform("world", "current", point(1, 2, 3));
    printf("%g %g %g\n", xcomp(q) - 0, ycomp(q), zcomp(q));
    normal n = ntransform("world", "current", normal(0, 0, 1));
    printf("%g %g %g\n", xcomp(n), ycomp(n), zcomp(n));
    point d = transform("double", point(1, 1, 1));
    printf("%g %g %g\n", xcomp(d), ycomp(d), zcomp(d));
    normal nd = ntransform("double", normal(1, 1, 1));
    printf("%g %g %g\n", xcomp(nd), ycomp(nd), zcomp(nd));
}
