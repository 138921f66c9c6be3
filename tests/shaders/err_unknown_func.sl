// expect error: 4:10 unknown function 'noize'
surface err_unknown_func()
{
    Ci = noize(P);
}
