// Reads and writes with a uniform variable index, in a loop.
// expect: 0 1 4 9 16
// expect: 30
surface array_uniform_index()
{
    float sq[5], i, sum = 0;
    for (i = 0; i < 5; i += 1)
        sq[i] = i * i;
    for (i = 0; i < 5; i += 1)
        sum += sq[i];
    printf("%g %g %g %g %g\n", sq[0], sq[1], sq[2], sq[3], sq[4]);
    printf("%g\n", sum);
}
