// mix, min, max, clamp on floats and colours; pow.
// expect: 2.5
// expect: 1 2
// expect: 0 1 0.5
// expect: 0.25 0.5 0.75
// expect: 8
surface mix_min_max_clamp()
{
    printf("%g\n", mix(0, 10, 0.25));
    printf("%g %g\n", min(1, 2), max(1, 2));
    printf("%g %g %g\n", clamp(-1, 0, 1), clamp(2, 0, 1), clamp(0.5, 0, 1));
    color c = mix(color(0), color(1, 2, 3), 0.25);
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    printf("%g\n", pow(2, 3));
}
