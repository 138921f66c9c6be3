// A shader is no function to call: a call of its name is one of a DSO
// shadeop in PRMan (RMR's bbox.sl calls its bbox.c so), which slc does
// not load, and the message says so.
// expect error: 8:5 'other' is a shader and cannot be called (PRMan would call a DSO shadeop of that name; slc loads none)
surface other() { Ci = 1; }
surface t_err_call_shader()
{
    other();
}
