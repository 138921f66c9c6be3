// Object-like and function-like macros, conditionals, the Entropy header.
// expect: 12
// expect: entropy
// expect: two
#include "entropy.h"
#define SCALE 3
#define TIMES(a, b) ((a) * (b))
#define LEVEL 2
surface preprocessor()
{
    printf("%g\n", TIMES(SCALE, 4));
#ifdef ENTROPY
    printf("entropy\n");
#endif
#if LEVEL == 1
    printf("one\n");
#elif LEVEL == 2
    printf("two\n");
#else
    printf("other\n");
#endif
}
