// A light that depends on each point alone runs again only for the active
// points whose position changed: illuminance under a varying if runs it for
// those points, a later illuminance at the same positions for the others
// only, and ambient() does not run it at all. Its varying outputs
// (lightsource) and random() draws are those of each point, whichever
// points ran with it.
// grid: 4
// expect: ran 0.5 at 0.666667
// expect: ran 0.5 at 1
// expect: ran 0 at 0
// expect: ran 0 at 0.333333
// expect: ran 0 at 0
// expect: ran 0 at 0.666667
// expect: ran 0 at 1.33333
// expect: ran 0 at 2
// expect: 0 seen 0.5 same 1
// expect: 0.333333 seen 0.5 same 1
// expect: 0.666667 seen 1 same 1
// expect: 1 seen 1 same 1
light counted(output varying float seen = 0;)
{
    printf("ran %g at %g\n", comp(Ps, 1), comp(Ps, 0));
    seen = comp(Ps, 0) > 0.5 ? 1 : 0.5;
    solar(vector(0, 0, 1), 0) Cl = random();
}

surface lit()
{
    color a = ambient();
    vector up = vector(0, 0.5, 0);
    color c1 = 0, c2 = 0, c3 = 0;
    float seen = 0;
    if (u > 0.5)
        illuminance(P + up) c1 = Cl;
    illuminance(P + up * (u > 0.5 ? 1 : 0)) {
        c2 = Cl;
        lightsource("seen", seen);
    }
    illuminance(P * 2) c3 = Cl;
    color part = u > 0.5 ? c1 : c2;
    printf("%g seen %g same %g\n", u, seen, comp(c3, 0) == comp(part, 0) ? 1 : 0);
}
