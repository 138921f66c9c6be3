// Nothing near: no guess.
// expect error: 5:10 unknown identifier 'xyzzy'
surface err_dym_no_guess()
{
    Ci = xyzzy;
    Oi = xyzzy;
}
