/* check.h: the unit tests' few macros. Each TEST is a function; main() runs
 * them with RUN. Every CHECK prints the first failure of its test with file
 * and line; each test prints one "PASS name" or "FAIL name" line, which
 * tests/run.sh counts. The exit status is non-zero when any test failed. */
#ifndef TESTS_CHECK_H
#define TESTS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_failed_ = 0;   /* failures in the current test */
static int check_total_failed_ = 0;

#define TEST(name) static void name(void)

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) {                                                     \
            if (!check_failed_++)                                          \
                printf("  %s:%d: check failed: %s\n", __FILE__, __LINE__,  \
                       #cond);                                             \
        }                                                                  \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                              \
    do {                                                                   \
        double a_ = (a), b_ = (b);                                         \
        if (!(fabs(a_ - b_) <= (tol))) {                                   \
            if (!check_failed_++)                                          \
                printf("  %s:%d: %s = %.9g, expected %s = %.9g (tol %g)\n",\
                       __FILE__, __LINE__, #a, a_, #b, b_, (double)(tol)); \
        }                                                                  \
    } while (0)

#define CHECK_STR(a, b)                                                    \
    do {                                                                   \
        const char *a_ = (a), *b_ = (b);                                   \
        if (!a_ || !b_ || strcmp(a_, b_) != 0) {                           \
            if (!check_failed_++)                                          \
                printf("  %s:%d: %s = \"%s\", expected \"%s\"\n", __FILE__,\
                       __LINE__, #a, a_ ? a_ : "(null)", b_ ? b_ : "(null)");\
        }                                                                  \
    } while (0)

#define RUN(name)                                                          \
    do {                                                                   \
        check_failed_ = 0;                                                 \
        name();                                                            \
        printf("%s %s\n", check_failed_ ? "FAIL" : "PASS", #name);         \
        if (check_failed_)                                                 \
            check_total_failed_++;                                         \
    } while (0)

#define CHECK_EXIT() return check_total_failed_ ? 1 : 0

#endif
