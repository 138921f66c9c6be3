// continue 2 under a varying condition: the rest of the inner loop is skipped,
// the outer loop goes on; statements after the inner loop are skipped too.
// grid: 3
// expect: 0 0 3
// expect: 9 0 3
// expect: 15 3 3
surface continue_n_varying()
{
    float i, j, n = 0, after = 0, limit = u * 6;
    for (i = 0; i < 3; i += 1) {
        for (j = 0; j < 5; j += 1) {
            if (j >= limit)
                continue 2;
            n += 1;
        }
        after += 1;
    }
    printf("%g %g %g\n", n, after, i);
}
