// A nested function reads and writes its enclosing function's variables
// through extern; each call of the enclosing function has its own copy.
// grid: 2
// expect: 11 21
// expect: 12 22
float outer(float base)
{
    float acc = base;
    void add(float x)
    {
        extern float acc;
        acc += x;
    }
    add(1);
    add(u);
    return acc;
}
surface nested_function_extern()
{
    float a = outer(10), b = outer(20);
    printf("%g %g\n", a, b);
}
