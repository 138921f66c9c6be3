// '{}' gives no length: an array declared with '[]' needs at least one value.
// expect error: 5:11 array 'a' has no length: RSL 2.0 resizable arrays (push, pop, resize) are not supported; give it a length, or an initialiser '{...}' ('[]' is for function parameters)
surface err_array_empty_init()
{
    float a[] = {};
}
