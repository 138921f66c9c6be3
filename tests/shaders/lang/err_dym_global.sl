// A misspelt global.
// expect error: 5:10 unknown identifier 'Nn'; did you mean 'N'?
surface err_dym_global()
{
    Ci = Nn;
}
