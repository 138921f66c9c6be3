// A user function called with the wrong number of arguments.
// expect error: 6:10 'f' takes 2 arguments, not 1
float f(float a, b) { return a + b; }
surface err_wrong_arg_count()
{
    Ci = f(1);
}
