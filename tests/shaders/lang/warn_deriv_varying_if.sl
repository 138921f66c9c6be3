// Du under a varying condition is a warning (once, though the function is
// inlined twice); outside one it is not.
// grid: 3
// expect compile warning: 6:38 'Du' takes derivatives inside varying control flow
float slope(float x) { return Du(x); }
float slope_masked(float x) { return Du(x); }
surface warn_deriv_varying_if()
{
    float a = slope(u), b = 0;
    if (u > 0.25) {
        b = slope_masked(u);
        b += slope_masked(u * 2);
    }
    printf("");
    Ci = a + b;
}
