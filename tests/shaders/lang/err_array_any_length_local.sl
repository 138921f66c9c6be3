// '[]' is only for function parameters: a local 'type name[]' is RSL 2.0's
// resizable array, which slc does not support.
// expect error: 6:11 array 'a' has no length: RSL 2.0 resizable arrays (push, pop, resize) are not supported; give it a length, or an initialiser '{...}' ('[]' is for function parameters)
surface err_array_any_length_local()
{
    float a[];
}
