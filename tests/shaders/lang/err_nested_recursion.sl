// A nested function calling its enclosing function is recursion.
// expect error: 7:16 'outer' calls itself (recursion is not supported)
float outer(float n)
{
    float inner(float m)
    {
        return outer(m - 1);
    }
    return inner(n);
}
surface err_nested_recursion() { Ci = outer(3); }
