// arraylength is a constant.
// expect: 4 2
// expect: 10
surface array_arraylength()
{
    float w[4] = {1, 2, 3, 4};
    color c[2];
    float i, s = 0;
    printf("%g %g\n", arraylength(w), arraylength(c));
    for (i = 0; i < arraylength(w); i += 1)
        s += w[i];
    printf("%g\n", s);
}
