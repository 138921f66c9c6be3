// return under a varying condition inside a function.
// grid: 4
// expect: -1
// expect: -1
// expect: 2
// expect: 3
float f(float x) {
    if (x < 0.5)
        return -1;
    return x * 3;
}
surface function_varying_return()
{
    printf("%g\n", f(u));
}
