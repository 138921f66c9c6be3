// A call may pass any number of arguments (the classic strata shaders give
// color spline 34 control points): the loader takes it and the spline
// walks every segment (its 40 knots lie on the line 39 t).
// expect: 0 14.625 29.25 36.5625 39
surface many()
{
    float a = spline(0, 0,0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,39);
    float b = spline(0.375, 0,0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,39);
    color c = spline(0.75, color 0,color 0,color 1,color 2,color 3,color 4,color 5,color 6,color 7,color 8,color 9,color 10,color 11,color 12,color 13,color 14,color 15,color 16,color 17,color 18,color 19,color 20,color 21,color 22,color 23,color 24,color 25,color 26,color 27,color 28,color 29,color 30,color 31,color 32,color 33,color 34,color 35,color 36,color 37,color 38,color 39,color 39);
    printf("%g %g %g %g %g\n", a, b, comp(c, 1), spline(0.9375, 0,0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,39), spline(1, 0,0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,39));
}
