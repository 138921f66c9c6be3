// Division by zero gives zero, never Inf or NaN.
// expect: 0
// expect: 0 0 0
surface divide_zero(float z = 0;)
{
    printf("%g\n", 1 / z);
    vector v = vector(1, 2, 3) / z;
    printf("%g %g %g\n", xcomp(v), ycomp(v), zcomp(v));
}
