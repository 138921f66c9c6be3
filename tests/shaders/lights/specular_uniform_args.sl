// specular() and phong() take a uniform N, V and exponent as they are
// (BF_UNIFORM_ARGS in the builtin table): the kernel broadcasts N and V
// itself and works the exponent out once, and gives the same bits as for
// the same values in varying registers.
// grid: 2
// expect: 1 1 1 1 1
// expect: 1 1 1 1 1
light along_z() { solar(vector(0, 0, 1), 0) Cl = 1; }

surface lit()
{
    normal Nu = normal(0.3, 0.2, -0.9);
    vector Vu = vector(0.1, -0.2, -0.95);
    normal Nv = N * 0 + Nu;
    vector Vv = vector(N) * 0 + Vu;
    float rv = s * 0 + 0.3, sv = s * 0 + 12;
    color su = specular(Nu, Vu, 0.3), sp = specular(Nv, Vv, rv);
    color pu = phong(Nu, Vu, 12), pp = phong(Nv, Vv, sv);
    color mixed = specular(Nv, Vu, 0.3);
    printf("%g %g %g %g %g\n", comp(su, 0) == comp(sp, 0), comp(pu, 0) == comp(pp, 0),
           comp(mixed, 0) == comp(sp, 0), comp(su, 0) > 0.01, comp(pu, 0) > 0.001);
}
