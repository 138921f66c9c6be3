// arraylength of a scalar.
// expect error: 6:22 'arraylength' needs an array, not a 'float'
surface err_arraylength_scalar()
{
    float x = 1;
    Ci = arraylength(x);
}
