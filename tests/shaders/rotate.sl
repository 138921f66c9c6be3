// rotate follows the right-hand rule about the axis from P0 to P1, and the
// axis need not be unit length or pass through the origin.
// expect: 1
// expect: 1
// expect: 1
surface rotate_test()
{
    point q = rotate(point(1, 0, 0), PI / 2, point(0), point(0, 0, 1));
    printf("%g\n", length(q - point(0, 1, 0)) < 1e-6);
    vector r = rotate(vector(0, 1, 0), PI / 2, point(0), point(5, 0, 0));
    printf("%g\n", length(r - vector(0, 0, 1)) < 1e-6);
    point s = rotate(point(2, 0, 0), PI, point(1, 0, 0), point(1, 0, 3));
    printf("%g\n", length(s - point(0, 0, 0)) < 1e-6);
}
