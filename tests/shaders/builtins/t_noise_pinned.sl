// Pinned values of the 4-d and 2-d forms (the same bits on every platform).
// expect: 0.361878 0.573545
surface t_noise_pinned()
{
    printf("%g %g\n", noise(point(0.1, 0.2, 0.3), 1.5), pnoise(0.3, 0.7, 2, 3));
}
