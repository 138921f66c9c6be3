// '{}' gives no length: an array declared with '[]' needs at least one value.
// expect error: 5:11 array 'a' needs a length ('[]' is for function parameters, or an initialiser '{...}' gives it)
surface err_array_empty_init()
{
    float a[] = {};
}
