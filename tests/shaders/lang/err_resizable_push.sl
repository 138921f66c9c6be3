// RSL 2.0's resizable arrays (a local 'color c[]' grown by push, as a
// marble shader of a lecture's collection does) are not supported: the
// declaration and each push on it say so where they are, not "unknown
// function".
// expect error: 9:11 array 'c' has no length: RSL 2.0 resizable arrays (push, pop, resize) are not supported; give it a length, or an initialiser '{...}' ('[]' is for function parameters)
// expect error: 10:5 'push' of the resizable array 'c' (line 9): RSL 2.0 resizable arrays are not supported
surface err_resizable_push()
{
    color c[];
    push(c, color(1, 0, 0));
    Ci = 0;
}
