// illuminance(P), which passes no axis, leaves Ns the surface's N.
// expect: 0 0 -1
light ns_solid() { illuminate(Ps + Ns) Cl = color(xcomp(Ns), ycomp(Ns), zcomp(Ns)); }

surface lit()
{
    color c = 0;
    illuminance(P) c += Cl;
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
}
