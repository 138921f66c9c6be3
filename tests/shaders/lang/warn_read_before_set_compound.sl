// `x += 1` reads x.
// expect compile warning: 6:5 variable 'x' is read before it is set
surface warn_read_before_set_compound()
{
    float x;
    x += 1;
    Ci = x;
}
