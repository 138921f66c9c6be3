// rayhittest returns the hit distance and point, or more than 1e20 on a
// miss. (The test host's scene is the plane z = 2; P = (u, 0, 1).) Each
// printf prints once per point, in point order.
// grid: 2
// expect: hit 1 z 2
// expect: hit 1 z 2
// expect: miss
// expect: miss
#define BIG 1e20
surface rayhittest_test()
{
    point Ph;
    normal Nh;
    float d = rayhittest(P, vector(0, 0, 1), Ph, Nh);
    if (d > BIG) printf("miss\n"); else printf("hit %g z %g\n", d, zcomp(Ph));
    d = rayhittest(P, vector(0, 0, -1), Ph, Nh);
    if (d > BIG) printf("miss\n"); else printf("hit %g z %g\n", d, zcomp(Ph));
}
