// A void function has no value.
// expect error: 6:10 cannot convert 'void' to 'color' in assignment
void f() { }
surface err_function_void_value()
{
    Ci = f();
}
