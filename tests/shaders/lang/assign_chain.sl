// Assignment is an expression and groups to the right.
// expect: 3 3 3
surface assign_chain()
{
    float a, b, c;
    a = b = c = 3;
    printf("%g %g %g\n", a, b, c);
}
