// PI and trigonometry.
// expect: 3.14159
// expect: -1
// expect: 1
// expect: 1.5708
surface pi()
{
    printf("%g\n", PI);
    printf("%g\n", cos(PI));
    printf("%g\n", sin(PI / 2));
    printf("%g\n", acos(0));
}
