// A misspelt builtin function.
// expect error: 5:10 unknown function 'nromalize'; did you mean 'normalize'?
surface err_dym_builtin()
{
    Ci = nromalize(N);
}
