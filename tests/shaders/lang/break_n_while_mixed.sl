// break 3 through a uniform middle loop, with a varying inner condition.
// grid: 2
// expect: 1
// expect: 3
surface break_n_while_mixed()
{
    float a = 0, b, c, n = 0;
    while (a < 5) {
        for (b = 0; b < 5; b += 1) {
            c = 0;
            while (c < 5) {
                n += 1;
                if (n > u * 2)
                    break 3;
                c += 1;
            }
        }
        a += 1;
    }
    printf("%g\n", n);
}
