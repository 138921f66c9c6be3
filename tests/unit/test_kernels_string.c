/* test_kernels_string.c: format, concat and match called directly (their
 * results are uniform strings in the call's arena), and through the VM:
 * a string result reaches the register it names and lives until the next
 * grid. */
#include "check.h"
#include "kcall.h"
#include "vm_asm.h"

TEST(format_like_printf)
{
    char out[256];
    KArg a[5] = {KS("x=%g d=%d %s c=%c %%"), KF(1.5f), KF(-3.7f), KS("w"), KT(1, 2, 3)};
    CHECK(kc_run_s("format s(s*)", a, 5, NULL, out, sizeof out) == 0);
    CHECK_STR(out, "x=1.5 d=-3 w c=1 2 3 %");
    KArg b[1] = {KS("")};
    kc_run_s("format s(s*)", b, 1, NULL, out, sizeof out);
    CHECK_STR(out, "");
    KArg c[2] = {KS("%f %f"), KF(1)};                   /* unmatched spec prints as is */
    kc_run_s("format s(s*)", c, 2, NULL, out, sizeof out);
    CHECK_STR(out, "1.000000 %f");
}

TEST(concat_strings)
{
    char out[256];
    KArg a[4] = {KS("a"), KS(""), KS("bc"), KS("d")};
    CHECK(kc_run_s("concat s(ss*)", a, 4, NULL, out, sizeof out) == 0);
    CHECK_STR(out, "abcd");
    KArg b[3] = {KS("a"), KF(2), KS("b")};
    CHECK(kc_run_s("concat s(ss*)", b, 3, NULL, out, sizeof out) == 1);
    CHECK_STR(out, "ab");
}

TEST(match_regex)
{
    static const struct {
        const char *pat, *sub;
        float want;
    } cases[] = {
        {"abc", "xxabcxx", 1}, {"^abc", "xxabc", 0}, {"a|b", "b", 1}, {"[[:digit:]]+$", "ab12", 1},
        {"(ab)+c", "ababc", 1}, {"x{3}", "xx", 0}, {"", "anything", 1}, {".", "", 0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        float r = -1;
        KArg a[2] = {KS(cases[k].pat), KS(cases[k].sub)};
        CHECK(kc_run("match f(ss)", a, 2, &r) == 0);
        CHECK(r == cases[k].want);
    }
    float r = -1;
    KArg bad[2] = {KS("a(b"), KS("ab")};
    CHECK(kc_run("match f(ss)", bad, 2, &r) == 1 && r == 0.0f);
}

static void diag_count(void *host, VmDiagLevel l, const char *f, int line, const char *m)
{
    (*(int *)host)++;
}

/* s = concat("a", "b"); u = match("^ab$", s) on a varying grid */
TEST(string_result_through_vm)
{
    Asm a;
    asm_init(&a, "str");
    uint32_t U = asm_global(&a, GL_u);
    uint32_t s = asm_reg(&a, SLT_STRING, SLS_UNIFORM, "s"), f = ASM_UF(&a, "f");
    uint32_t cat = asm_import(&a, "concat s(ss*)"), mt = asm_import(&a, "match f(ss)");
    uint32_t sa = asm_consts(&a, "a"), sb = asm_consts(&a, "b"), pat = asm_consts(&a, "^ab$");
    asm_op(&a, OP_CALL, 4, cat, s, sa, sb);
    asm_op(&a, OP_CALL, 4, mt, f, pat, s);
    asm_op(&a, OP_MOV_F, 2, U, f);
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *sh = asm_load(&a, err, sizeof err);
    CHECK(sh != NULL);
    if (!sh) {
        printf("  %s\n", err);
        return;
    }
    int ndiag = 0;
    VmServices svc = {0};
    svc.diag = diag_count;
    VmExec *e = vm_exec_new(&svc, &ndiag);
    VmGrid g = {0};
    g.n = 5;
    g.stride = vm_pad(5);
    g.g[GL_u] = vm_alloc_floats((size_t)g.stride);
    VmInstance *inst = vm_instance_new(sh);
    for (int rep = 0; rep < 3; rep++) {
        CHECK(vm_run(e, inst, &g) == 0);
        for (int i = 0; i < 5; i++)
            CHECK(g.g[GL_u][i] == 1.0f);
    }
    CHECK(ndiag == 0);
    vm_instance_free(inst);
    vm_free(g.g[GL_u]);
    vm_exec_free(e);
    vm_shader_free(sh);
}

int main(void)
{
    RUN(format_like_printf);
    RUN(concat_strings);
    RUN(match_regex);
    RUN(string_result_through_vm);
    CHECK_EXIT();
}
