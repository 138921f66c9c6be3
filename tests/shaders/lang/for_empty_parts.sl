// A for loop with no init, condition or step; left by break.
// expect: 4
surface for_empty_parts()
{
    float i = 0;
    for (;;) {
        i += 1;
        if (i >= 4)
            break;
    }
    printf("%g\n", i);
}
