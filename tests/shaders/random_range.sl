// random() is varying, in [0,1), and differs between calls and points.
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
