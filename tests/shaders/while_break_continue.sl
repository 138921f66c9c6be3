// while with break and continue under varying conditions.
// grid: 3
// expect: 0 0
// expect: 3 6
// expect: 3 6
surface while_break_continue()
{
    float i = 0, sum = 0, limit = u * 10;
    while (i < 100) {
        i += 1;
        if (i > limit)
            break;
        if (i > 3)
            continue;
        sum += 2;
    }
    printf("%g %g\n", sum / 2, sum);
}
