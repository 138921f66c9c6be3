// A function parameter `a[]` takes arrays of any length; arraylength is per call.
// grid: 2
// expect: 6 4 | 2 3
// expect: 6 4 | 2 3
float sum(float a[])
{
    float i, s = 0;
    for (i = 0; i < arraylength(a); i += 1)
        s += a[i];
    return s;
}
float last(float a[]) { return a[arraylength(a) - 1]; }
void fill(output float a[]; float v) { float i; for (i = 0; i < arraylength(a); i += 1) a[i] = v; }
surface array_param_any_length()
{
    float three[3] = {1, 2, 3}, two[2] = {0, 4}, ones[2];
    fill(ones, 1);
    printf("%g %g | %g %g\n", sum(three), sum(two), sum(ones), last(three));
}
