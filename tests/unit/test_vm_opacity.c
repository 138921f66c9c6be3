/* test_vm_opacity.c: vm_shader_keeps_opacity, which lets the renderer draw
 * a bucket of opaque primitives front to back: 1 only for shaders whose Oi
 * is the host's (Os), Os itself or an opaque constant, with Os unwritten. */
#include <stdlib.h>
#include "check.h"
#include "../../slc/ast.h"
#include "../../vm/vm.h"

static int keeps(const char *body)
{
    char src[512];
    snprintf(src, sizeof src, "surface t() { %s }", body);
    Slc c;
    slc_init(&c);
    c.opt_level = 2;   /* as slc compiles by default: Oi = 1 is one move */
    int n = 0;
    SloShader **v = slc_compile_source(&c, "t.sl", src, &n);
    slc_free(&c);
    if (!v || n != 1) {
        printf("  cannot compile: %s\n", src);
        return -1;
    }
    char err[256];
    VmShader *s = vm_shader_from_slo(v[0], err, sizeof err);
    sl_free(v);
    if (!s)
        return -1;
    int k = vm_shader_keeps_opacity(s);
    vm_shader_free(s);
    return k;
}

TEST(opaque_forms)
{
    CHECK(keeps("Ci = Cs;") == 1);
    CHECK(keeps("Oi = Os; Ci = Cs * Oi;") == 1);
    CHECK(keeps("Oi = 1; Ci = Cs;") == 1);
    CHECK(keeps("Oi = color(1, 2, 1); Ci = Cs;") == 1);
    CHECK(keeps("if (s > 0.5) Oi = Os; Ci = Oi;") == 1);
}

TEST(other_forms)
{
    CHECK(keeps("Oi = 0.5; Ci = Cs;") == 0);
    CHECK(keeps("Oi = color(1, 0.9, 1);") == 0);
    CHECK(keeps("Oi = Os * s;") == 0);
    CHECK(keeps("Os = 0.5; Oi = Os;") == 0);
    CHECK(keeps("Oi = Os; if (s > 0.5) Oi = color(0.2);") == 0);
    CHECK(keeps("Oi = mix(Os, color(0), s);") == 0);
}

int main(void)
{
    RUN(opaque_forms);
    RUN(other_forms);
    CHECK_EXIT();
}
