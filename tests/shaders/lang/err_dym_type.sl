// A misspelt type starting a declaration.
// expect error: 5:5 unknown keyword 'flaot'; did you mean 'float'?
surface err_dym_type()
{
    flaot x = 1;
    Ci = x;
}
// expect error count: 1
