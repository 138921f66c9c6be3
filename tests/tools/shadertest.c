/* shadertest.c: runs the shader tests, each a .sl file whose expectations
 * are written inside it (tools/sltest/expect.h lists the directives and
 * describes the grid the shader is run on; the users' bin/sltest reads the
 * same ones):
 *
 *   // expect: TEXT            the next line the shader prints (printf) must be TEXT
 *   // expect error: L:C MSG   compiling must fail with "FILE:L:C: error: MSG..."
 *   // expect error count: N   exactly N errors (no cascades)
 *   // expect compile warning: L:C MSG
 *   // expect warning: L MSG   running must report a warning at line L
 *   // grid: N                 shade N points (default 1)
 *   // param: NAME VALUE       override a float parameter
 *
 * Options: -I DIR (the include path), -O0 or -O2 (the optimisation level;
 * default that of slc_init, 0; results are then named "-O2 FILE"), -runaway
 * N (the VM's runaway budget for every run, vm_exec_set_insn_limit; a run
 * that exhausts it fails its test).
 *
 * One "PASS file" or "FAIL file" line per test, with the first difference. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../tools/sltest/expect.h"

static int run_test(const char *path, const StOptions *o)
{
    StExpect e;
    char why[4096] = "";
    int ok = st_read(path, &e, why, sizeof why) == 0 && st_check(path, &e, o, NULL, why, sizeof why);
    st_free(&e);
    printf("%s %s%s\n", ok ? "PASS" : "FAIL", o->opt == 2 ? "-O2 " : o->opt == 0 ? "-O0 " : "", path);
    if (!ok)
        printf("  %s\n", why);
    return ok;
}

int main(int argc, char **argv)
{
    StOptions o = {.incdir = "stdlib/include", .opt = -1, .limit_hint = "shadertest -runaway N"};
    int failed = 0, first = 1;
    for (;;) {
        if (argc > first + 1 && strcmp(argv[first], "-I") == 0) {
            o.incdir = argv[first + 1];
            first += 2;
        } else if (argc > first && (!strcmp(argv[first], "-O0") || !strcmp(argv[first], "-O2"))) {
            o.opt = argv[first][2] - '0';
            first++;
        } else if (argc > first + 1 && strcmp(argv[first], "-runaway") == 0) {
            char *end = NULL;
            o.runaway = strtoull(argv[first + 1], &end, 10);
            if (!end || *end || argv[first + 1][0] == '-' || o.runaway < 1) {
                fprintf(stderr, "shadertest: -runaway needs a positive whole number\n");
                return 2;
            }
            first += 2;
        } else {
            break;
        }
    }
    for (int i = first; i < argc; i++)
        failed += !run_test(argv[i], &o);
    return failed ? 1 : 0;
}
