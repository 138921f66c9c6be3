// '[]' is only for function parameters.
// expect error: 5:11 array 'a' needs a length ('[]' is for function parameters, or an initialiser '{...}' gives it)
surface err_array_any_length_local()
{
    float a[];
}
