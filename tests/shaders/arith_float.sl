// Float arithmetic and RSL precedence.
// expect: 7
// expect: -1
// expect: 2.5
// expect: 9
surface arith_float()
{
    printf("%g\n", 1 + 2 * 3);
    printf("%g\n", -1);
    printf("%g\n", 10 / 4);
    printf("%g\n", (1 + 2) * 3);
}
