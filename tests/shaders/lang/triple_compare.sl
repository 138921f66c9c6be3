// == and != on triples compare every component; a float promotes.
// expect: 1 0 1 1
surface triple_compare()
{
    point a = point(1, 2, 3), b = point(1, 2, 4);
    color g = 0.5;
    printf("%g %g %g %g\n", a == a, a == b, a != b, g == 0.5);
}
