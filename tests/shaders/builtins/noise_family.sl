// noise, pnoise, cellnoise: pinned values, float and colour results.
// expect: 0.394562 0.271864 0.486926
// expect: 0.486926 0.401712 0.473258
// expect: 0.859858 0.859858 1
// expect: 0.5 1
surface noise_family()
{
    printf("%g %g %g\n", noise(0.5), noise(0.5, 0.25), noise(point(0.5, 0.25, 0.125)));
    color c = noise(point(0.5, 0.25, 0.125));
    printf("%g %g %g\n", comp(c, 0), comp(c, 1), comp(c, 2));
    printf("%g %g %g\n", cellnoise(1.5), cellnoise(1.01), pnoise(0.25, 4) == pnoise(4.25, 4));
    float n = noise(point(1, 2, 3));
    printf("%g %g\n", n, pnoise(point(0.375, 1.25, 2.5), point(2)) == pnoise(point(2.375, 3.25, 0.5), point(2)));
}
