// A uniform for loop.
// expect: 45
surface for_uniform()
{
    float i, sum = 0;
    for (i = 0; i < 10; i = i + 1)
        sum += i;
    printf("%g\n", sum);
}
