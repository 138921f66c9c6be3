// A misspelt parameter, reported with the others in one pass.
// expect error: 6:10 unknown identifier 'Kdd'; did you mean 'Kd'?
// expect error: 7:10 unknown identifier 'Kss'; did you mean 'Ks'?
surface err_dym_param(float Kd = 1, Ks = 0.5)
{
    Ci = Kdd;
    Ci = Kss;
}
// expect error count: 2
