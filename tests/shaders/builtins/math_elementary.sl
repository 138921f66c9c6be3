// The elementary math builtins, with their edge cases defined.
// expect: 1 0.333333 1.5708 0.785398 -0.785398 2.35619
// expect: 180 3.14159 2.71828 0 2 3
// expect: -103.279 -149 0.5 0
// expect: 3 -1 0 1 -2 -1 2 -3
// expect: 1 1.5 0 0 0
// expect: 0 0 3.39318e+38 3.40282e+38
surface math_elementary()
{
    printf("%g %g %g %g %g %g\n", tan(PI / 4), asin(0.5) / asin(1) , asin(1.0000001),
           atan(1), atan(-1, 1), atan(1, -1));
    printf("%g %g %g %g %g %g\n", degrees(PI), radians(180), exp(1), log(1), log(100, 10),
           log(8, 2));
    printf("%g %g %g %g\n", log(0), log(0, 2), inversesqrt(4), inversesqrt(0));
    printf("%g %g %g %g %g %g %g %g\n", abs(-3), sign(-2), sign(0), sign(5), floor(-1.5),
           ceil(-1.5), round(1.5), round(-2.5));
    printf("%g %g %g %g %g\n", mod(5, 4), mod(-2.5, 4), mod(3, 0), mod(-4, 2), pow(-2, 0.5));
    printf("%g %g %g %g\n", sqrt(-1e-9), tan(1e30 * 1e30), exp(1000), pow(10, 100));
}
