// Normals transform by the inverse transpose: under a shear (the test
// host's "shear" space, x_camera = x + z) a normal stays perpendicular to
// the transformed surface's tangents, and a vector takes the shear itself.
// expect: 0 0
// expect: 1 0 1
// expect: 0 0 1
surface ntransform_shear()
{
    normal n = ntransform("shear", "current", normal(0, 0, 1));
    vector tx = vtransform("shear", "current", vector(1, 0, 0));
    vector ty = vtransform("shear", "current", vector(0, 1, 0));
    printf("%g %g\n", n . tx, n . ty);
    vector tz = vtransform("shear", "current", vector(0, 0, 1));
    printf("%g %g %g\n", xcomp(tz), ycomp(tz), zcomp(tz));
    printf("%g %g %g\n", xcomp(n), ycomp(n), zcomp(n));
}
