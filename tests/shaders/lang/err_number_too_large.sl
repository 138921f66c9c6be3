// Numbers are floats: one beyond the float range is an error, not infinity.
// expect error: 5:10 number '1e99999' is too large for a float
surface err_number_too_large()
{
    Ci = 1e99999;
}
