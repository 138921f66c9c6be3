// A loop count must be whole.
// expect error: 6:15 'break' takes a whole number of loops, 1 or more
surface err_break_n_fraction()
{
    while (1)
        break 1.5;
}
