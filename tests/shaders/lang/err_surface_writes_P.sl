// A surface shader cannot move the surface.
// expect error: 5:5 cannot assign to read-only global 'P'
surface err_surface_writes_P()
{
    P = 0;
}
