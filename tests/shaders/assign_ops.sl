// Compound assignment.
// expect: 5
// expect: 3
// expect: 12
// expect: 4
surface assign_ops()
{
    float x = 2;
    x += 3;
    printf("%g\n", x);
    x -= 2;
    printf("%g\n", x);
    x *= 4;
    printf("%g\n", x);
    x /= 3;
    printf("%g\n", x);
}
