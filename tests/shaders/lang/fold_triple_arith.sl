// Constant triple arithmetic gives the same values folded (-O2) or run (-O0),
// division by zero included (x/0 is 0).
// expect: 3 5 7 | -1 -2 -3 | 0 1 0.5
surface fold_triple_arith()
{
    color a = color(1, 2, 3) * 2 + 1;
    vector b = -vector(1, 2, 3);
    color c = color(0, 2, 1) / color(0, 2, 2);
    printf("%g %g %g | %g %g %g | %g %g %g\n", comp(a, 0), comp(a, 1), comp(a, 2),
           xcomp(b), ycomp(b), zcomp(b), comp(c, 0), comp(c, 1), comp(c, 2));
}
