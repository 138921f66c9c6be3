// texture3d (PRMan's point-cloud lookup) compiles and runs with one
// warning: no point cloud is read, it returns 0 and leaves its output as
// it was.
// expect warning: 9 texture3d: point clouds are not read here; 'envlight.ptc' is not looked up (returns 0, the outputs keep their values)
// expect: 0 0.25
light envlight()
{
    color c = 0.25;
    float ok = texture3d("envlight.ptc", Ps, Ns, "Cl", c);
    Cl = c;
    printf("%g %g\n", ok, comp(Cl, 0));
}
