/* vm_compile.h: compile a shader source in process and load it on the VM,
 * for the tests that run whole shaders (test_deriv.c, test_hit_only.c).
 * The compiler's diagnostics go to a scratch file; a failure is printed. */
#ifndef TESTS_VM_COMPILE_H
#define TESTS_VM_COMPILE_H

#include <stdio.h>
#include "../../slc/slc.h"
#include "../../vm/vm.h"

static VmShader *compile_vm(const char *name, const char *src, int opt)
{
    Slc c;
    slc_init(&c);
    c.opt_level = opt;
    c.diag.out = tmpfile();
    int count = 0;
    SloShader **sh = slc_compile_source(&c, name, src, &count);
    if (c.diag.out)
        fclose(c.diag.out);
    slc_free(&c);
    if (!sh || count != 1) {
        printf("  %s: compile failed\n", name);
        return NULL;
    }
    char err[256];
    VmShader *s = vm_shader_from_slo(sh[0], err, sizeof err);
    sl_free(sh);
    if (!s)
        printf("  %s\n", err);
    return s;
}

#endif
