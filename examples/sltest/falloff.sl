// A falloff curve, checked at three points of the test grid (u = 0, 0.5, 1).
// grid: 3
// expect: 1.000
// expect: 0.500
// expect: 0.000
float falloff(float x) { return 1 - smoothstep(0, 1, x); }

surface falloff_test()
{
    printf("%.3f\n", falloff(u));
}
