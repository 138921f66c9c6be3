// step, smoothstep and filterstep; without an interval filterstep filters
// over the change of its argument on the grid, none here: a step.
// expect: 0 1 1
// expect: 0 0.5 1 0 1
// expect: 0.25 0.5 0 1 1
// expect: 0.5 0.5 0.5 0.5 0.375
// expect: 1 0 0
surface math_steps()
{
    printf("%g %g %g\n", step(1, 0.5), step(1, 1), step(1, 2));
    printf("%g %g %g %g %g\n", smoothstep(0, 1, -1), smoothstep(0, 1, 0.5), smoothstep(0, 1, 1),
           smoothstep(2, 2, 1.9), smoothstep(2, 2, 2));
    printf("%g %g %g %g %g\n", filterstep(0.75, 0, 1, "filter", "box"),
           filterstep(0.5, 0, 1, "filter", "box"), filterstep(2, 0, 1), filterstep(-1, 0, 1),
           filterstep(0.5, 0.5, 0.5));
    printf("%g %g %g %g %g\n", filterstep(0.5, 0, 1), filterstep(0.5, 0, 1, "filter", "triangle"),
           filterstep(0.5, 0, 1, "filter", "gaussian", "width", 2),
           filterstep(0.5, 0, 1, "width", 0.5), filterstep(0.75, 0, 1, "filter", "box", "width", 2));
    printf("%g %g %g\n", filterstep(0.5, 0.7), filterstep(0.5, 0.3, "filter", "box"),
           filterstep(0.5, 0.3, "width", 2));
}
