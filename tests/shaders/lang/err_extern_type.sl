// extern with the wrong type.
// expect error: 8:22 extern 'c' is declared 'float' but the variable is 'color'
surface err_extern_type()
{
    color c = 1;
    float f()
    {
        extern float c;
        return c;
    }
    Ci = f();
}
