// A misspelt user function.
// expect error: 6:10 unknown function 'brightnes'; did you mean 'brightness'?
float brightness(float x) { return x * 2; }
surface err_dym_userfunc()
{
    Ci = brightnes(u);
}
