// diffuse(N) passes its N to the lights as Ns: the light shines from just
// above the point along Ns, so the point is lit head-on (N.L = 1) with
// Cl = Ns.
// expect: 0.6 0.8 0
light ns_solid() { illuminate(Ps + Ns) Cl = color(xcomp(Ns), ycomp(Ns), zcomp(Ns)); }

surface lit()
{
    color d = diffuse(normal(0.6, 0.8, 0));
    printf("%g %g %g\n", comp(d, 0), comp(d, 1), comp(d, 2));
}
