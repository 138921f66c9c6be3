// break 2 leaves both loops; continue 2 goes on with the outer loop (uniform).
// expect: 12
// expect: 3 6
surface break_n_uniform()
{
    float i, j, n = 0, m = 0;
    for (i = 0; i < 10; i += 1)
        for (j = 0; j < 10; j += 1) {
            if (i * 10 + j >= 12)
                break 2;
            n += 1;
        }
    printf("%g\n", n);
    for (i = 0; i < 3; i += 1)
        for (j = 0; j < 10; j += 1) {
            if (j >= 2)
                continue 2;
            m += 1;
        }
    printf("%g %g\n", i, m);
}
