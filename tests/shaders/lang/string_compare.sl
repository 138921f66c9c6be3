// Strings compare with == and !=, and steer uniform branches.
// expect: same
// expect: 1 0
surface string_compare(string mode = "fast")
{
    if (mode == "fast")
        printf("same\n");
    else
        printf("different\n");
    printf("%g %g\n", mode != "slow", mode == "slow");
}
