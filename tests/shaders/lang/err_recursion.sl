// Recursion is rejected.
// expect error: 3:39 'f' calls itself (recursion is not supported)
float f(float n) { return n < 1 ? 0 : f(n - 1); }
surface err_recursion() { Ci = f(3); }
