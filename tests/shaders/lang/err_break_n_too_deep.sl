// break 2 inside one loop.
// expect error: 7:9 'break 2' is inside only 1 loop
surface err_break_n_too_deep()
{
    float i;
    for (i = 0; i < 2; i += 1)
        break 2;
    Ci = i;
}
