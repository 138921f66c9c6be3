// random() is in [0,1) and two calls at one point differ. (That points
// differ, and that values repeat on any thread, is test_kernels'
// random_determinism.)
// grid: 64
// expect: ok
surface random_range()
{
    float a = random(), b = random();
    if (a < 0 || a >= 1 || b < 0 || b >= 1 || a == b)
        printf("bad %g %g\n", a, b);
    if (u == 0)
        printf("ok\n");
}
