// No warning where some path sets the variable: a branch, a loop's later
// iteration, an output argument, a for's init.
// grid: 2
// expect: 1 3 1
// expect: 1 3 1
surface nowarn_set_paths()
{
    float a, b, i, c;
    if (u >= 0)
        a = 1;
    printf("");
    float carried = 0, prev;
    for (i = 0; i < 3; i += 1) {
        if (i > 0)
            carried += prev;
        prev = 1;
    }
    point Ph;
    normal Nh;
    c = rayhittest(P, vector(0, 0, 1), Ph, Nh) > 0;
    b = carried + comp(Nh, 2) * -1;
    printf("%g %g %g\n", a, b, c);
}
