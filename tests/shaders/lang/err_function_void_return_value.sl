// return with a value from a void function.
// expect error: 3:12 'f' cannot return a value
void f() { return 1; }
surface err_function_void_return_value() { f(); }
