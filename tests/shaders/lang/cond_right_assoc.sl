// ?: groups to the right.
// expect: 3 2 5
surface cond_right_assoc()
{
    float a = 0 ? 1 : 0 ? 2 : 3;
    float b = 1 ? 2 : 0 ? 3 : 4;
    float c = 0 ? 1 : 1 ? 5 : 6;
    printf("%g %g %g\n", a, b, c);
}
