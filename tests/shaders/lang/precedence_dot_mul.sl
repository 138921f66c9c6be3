// Dot binds tighter than * and +; cross tighter than + but looser than *.
// expect: 28 15
// expect: 0 0 0
surface precedence_dot_mul()
{
    vector a = vector(1, 2, 3);
    float d = a . a * 2;
    float e = 1 + a . a;
    vector c = a ^ a * 2;
    printf("%g %g\n", d, e);
    printf("%g %g %g\n", xcomp(c), ycomp(c), zcomp(c));
}
