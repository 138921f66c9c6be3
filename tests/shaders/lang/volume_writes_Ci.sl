// A volume shader writes Ci and Oi.
// expect: 0.25 1
volume volume_writes_Ci()
{
    Ci = Ci * 0 + 0.25;
    Oi = 1;
    printf("%g %g\n", comp(Ci, 1), comp(Oi, 2));
}
