// extern of a name no enclosing function declares.
// expect error: 7:22 extern 'nothing' names no variable of an enclosing function
surface err_extern_unknown()
{
    float f()
    {
        extern float nothing;
        return 1;
    }
    Ci = f();
}
