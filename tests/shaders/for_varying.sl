// A loop whose trip count differs per point.
// grid: 3
// expect: 0
// expect: 5
// expect: 10
surface for_varying()
{
    float i, n = u * 10, count = 0;
    for (i = 0; i < n; i += 1)
        count += 1;
    printf("%g\n", count);
}
