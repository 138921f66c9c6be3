// A misspelt local: the nearest name in scope.
// expect error: 6:10 unknown identifier 'totl'; did you mean 'total'?
surface err_dym_local()
{
    float total = 1;
    Ci = totl;
}
