// Nested varying ifs; a variable assigned in branches keeps each point's value.
// grid: 4
// expect: 10
// expect: 11
// expect: 20
// expect: 21
surface if_nested()
{
    float r = 0;
    if (u < 0.5) {
        if (u < 0.2) r = 10; else r = 11;
    } else {
        if (u < 0.8) r = 20; else r = 21;
    }
    printf("%g\n", r);
}
