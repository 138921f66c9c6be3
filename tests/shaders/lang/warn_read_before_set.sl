// A local read before anything sets it (straight-line code); once only.
// expect compile warning: 7:15 variable 'x' is read before it is set
// expect: 2
surface warn_read_before_set()
{
    float x;
    float y = x + 1;
    x = 1;
    y = x + x;
    printf("%g\n", y);
}
