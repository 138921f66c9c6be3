// '{...}' for a scalar.
// expect error: 5:15 the initialisation of 'x' is not an array; '{...}' cannot initialise it
surface err_array_braces_scalar()
{
    float x = {1, 2};
    Ci = x;
}
