// indirectdiffuse accepts PRMan's point-based parameters with one warning
// per call and runs its ray-traced form (which the test host cannot shade).
// expect compile warning: 8:40 'indirectdiffuse' parameter "filename" is not honoured: the ray-traced form of 'indirectdiffuse' is used
// expect warning: 8 offers no ray tracing
// expect: 0
surface options_indirectdiffuse_pointbased()
{
    color c = indirectdiffuse(P, N, 0, "filename", "box.ptc", "maxsolidangle", 0.03,
                              "microbufres", 20);
    printf("%g\n", comp(c, 0));
}
