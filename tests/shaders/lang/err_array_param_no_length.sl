// A shader parameter declared with '[]' takes its length from a default
// '{...}'; without one it is an error.
// expect error: 4:41 shader parameter 'k' needs an array length (or a default '{...}' that gives it)
surface err_array_param_no_length(float k[] = 1)
{
}
