// A varying if/else: each point takes its own branch.
// grid: 4
// expect: low 0
// expect: low 0.333333
// expect: high 0.666667
// expect: high 1
surface if_varying()
{
    if (u < 0.5) {
        printf("low %g\n", u);
    } else {
        printf("high %g\n", u);
    }
}
