// An else-if chain under varying conditions.
// grid: 4
// expect: low
// expect: mid
// expect: mid
// expect: high
surface if_else_chain_varying()
{
    if (u < 0.2)
        printf("low\n");
    else if (u < 0.8)
        printf("mid\n");
    else
        printf("high\n");
}
