// Comparison and logical operators give 1 or 0.
// expect: 1 0 1 1 0 1
// expect: 1 0 0 1
surface compare_logic()
{
    printf("%g %g %g %g %g %g\n", 1 < 2, 2 < 1, 2 <= 2, 3 > 2, 3 >= 4, 1 != 2);
    printf("%g %g %g %g\n", 1 && 1, 1 && 0, 0 || 0, !0);
}
