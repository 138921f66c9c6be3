// A light reads Ns, the normal at the point being lit (Aqsis's occlusion
// lights call occlusion(map, Ps, Ns, ...)): for ambient(), which passes
// no normal, it is the surface's N.
// expect: 0 0 -1
light ns_amb() { Cl = color(xcomp(Ns), ycomp(Ns), zcomp(Ns)); }

surface lit()
{
    color a = ambient();
    printf("%g %g %g\n", comp(a, 0), comp(a, 1), comp(a, 2));
}
