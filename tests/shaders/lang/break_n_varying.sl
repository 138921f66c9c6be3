// break 2 under a varying condition: each point leaves both loops at its own count.
// grid: 3
// expect: 0 0
// expect: 5 1
// expect: 10 2
surface break_n_varying()
{
    float i, j, n = 0, limit = u * 10;
    for (i = 0; i < 4; i += 1) {
        for (j = 0; j < 4; j += 1) {
            if (n >= limit)
                break 2;
            n += 1;
        }
    }
    printf("%g %g\n", n, i);
}
