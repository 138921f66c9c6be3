// illuminate's position, axis and angle may each vary from point to point
// beside uniform ones: a cone whose angle narrows along u (50 degrees at
// u = 0, 10 at u = 1) misses the point at 45 degrees; a position below each
// point and an axis aimed at each point reach all three; the uniform 30
// degree cone misses the last. Each light's Cl is its own bit.
// grid: 3
// expect: 0: 4 lights, Cl 15
// expect: 0.5: 4 lights, Cl 15
// expect: 1: 2 lights, Cl 6
light narrowing() { illuminate(point(0, 0, 0), vector(0, 0, 1), radians(50 - 40 * xcomp(Ps))) Cl = 1; }
light below() { illuminate(point(xcomp(Ps), 0, 0), vector(0, 0, 1), radians(10)) Cl = 2; }
light aimed() { illuminate(point(0, 0, 0), vector(xcomp(Ps), 0, 1), radians(5)) Cl = 4; }
light fixed() { illuminate(point(0, 0, 0), vector(0, 0, 1), radians(30)) Cl = 8; }

surface lit()
{
    float n = 0;
    color c = 0;
    illuminance(P) {
        n += 1;
        c += Cl;
    }
    printf("%g: %g lights, Cl %g\n", u, n, comp(c, 0));
}
