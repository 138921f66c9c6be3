// A nested function is visible only inside its enclosing function.
// expect error: 10:10 unknown function 'inner'
float outer()
{
    float inner() { return 2; }
    return inner();
}
surface err_nested_scope()
{
    Ci = inner() + outer();
}
