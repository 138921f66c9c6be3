// Functions returning void: a statement call, an early return, output params.
// grid: 2
// expect: 1 2
// expect: 1 4
void set_pair(output float a, b; float v)
{
    a = 1;
    if (v < 0.5)
        return;
    b = 4;
}
void nothing() { }
surface function_void()
{
    float x = 0, y = 2;
    nothing();
    set_pair(x, y, u);
    printf("%g %g\n", x, y);
}
