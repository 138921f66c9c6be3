// normalize of the zero vector is the zero vector; length and normalize.
// expect: 0 0 0
// expect: 5
// expect: 0.6 0.8 0
surface normalize_zero()
{
    vector z = normalize(vector(0));
    printf("%g %g %g\n", xcomp(z), ycomp(z), zcomp(z));
    vector v = vector(3, 4, 0);
    printf("%g\n", length(v));
    vector n = normalize(v);
    printf("%g %g %g\n", xcomp(n), ycomp(n), zcomp(n));
}
