// A triple has components 0 to 2.
// expect error: 6:12 component 3 is out of range for a triple (0 to 2)
surface t_err_triple_component_range()
{
    color c = 1;
    Ci = c[3];
}
