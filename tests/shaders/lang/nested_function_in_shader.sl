// A function nested in the shader body, with extern access to its locals
// under varying control.
// grid: 3
// expect: 1
// expect: 1
// expect: 5
surface nested_function_in_shader()
{
    float hits = 0;
    float bump(float by)
    {
        extern float hits;
        hits += by;
        return hits;
    }
    bump(1);
    if (u > 0.75)
        bump(4);
    printf("%g\n", hits);
}
