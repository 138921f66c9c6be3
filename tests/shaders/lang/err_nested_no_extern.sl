// Without extern a nested function does not see the enclosing variables.
// expect error: 8:16 unknown identifier 'secret'
surface err_nested_no_extern()
{
    float secret = 1;
    float peek()
    {
        return secret;
    }
    Ci = peek();
}
