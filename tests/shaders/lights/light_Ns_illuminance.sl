// Ns in a light is the normal the request passes: the axis of
// illuminance(P, axis, angle), here not the surface's N (0,0,-1).
// expect: 0 1 0
light ns_solid() { illuminate(Ps + Ns) Cl = color(xcomp(Ns), ycomp(Ns), zcomp(Ns)); }

surface lit()
{
    color c = 0;
    illuminance(P, vector(0, 1, 0), PI) c += Cl;
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
}
