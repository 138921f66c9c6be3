// A misspelt return.
// expect error: 5:5 unknown keyword 'retrun'; did you mean 'return'?
float f(float x)
{
    retrun x;
}
surface err_dym_return() { Ci = f(1); }
