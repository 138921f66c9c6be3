// A function with a type must return a value.
// expect error: 3:20 'f' must return a 'float'
float f(float n) { return; }
surface err_missing_return_value() { Ci = f(3); }
