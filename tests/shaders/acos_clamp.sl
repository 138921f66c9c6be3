// acos and sqrt stay finite just outside their domains.
// expect: 0
// expect: 3.14159
// expect: 0
surface acos_clamp()
{
    printf("%g\n", acos(1.0000001));
    printf("%g\n", acos(-1.0000001));
    printf("%g\n", sqrt(-1e-9));
}
