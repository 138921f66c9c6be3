// A function that declares a value but never returns one is an error.
// expect error: 3:7 'half' returns a 'float' but has no return statement
float half(float x) { x = x / 2; }
surface err_missing_return() { Ci = half(1); }
