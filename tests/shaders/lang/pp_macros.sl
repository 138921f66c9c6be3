// The preprocessor: function-like macros, #if arithmetic, #elif, #undef.
// expect: 9 2 yes
#define SQ(x) ((x) * (x))
#define LEVEL 3
#if LEVEL * 2 == 6
#define PICK 2
#elif LEVEL > 1
#define PICK 1
#else
#define PICK 0
#endif
#define GONE 1
#undef GONE
surface pp_macros()
{
    printf("%g %g ", SQ(3), PICK);
#ifndef GONE
    printf("yes\n");
#endif
}
