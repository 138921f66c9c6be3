/* test_kernels_matrix.c: the matrix builtins (slc has no matrix type yet,
 * so they are called directly and from hand-assembled code): the order
 * translate/rotate/scale compose in, rotate's sense agreeing with
 * rotate(Q, angle, P0, P1), transform's divide by w, ntransform keeping
 * normals perpendicular, the defined results for singular matrices and
 * out-of-range indices, and a varying call through the VM under a mask. */
#include "check.h"
#include "kcall.h"
#include "vm_asm.h"

#define IDENT {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}

static KArg KM(const float *m)
{
    KArg a = {NULL, {0}, 16};
    memcpy(a.v, m, sizeof a.v);
    return a;
}

static void xform(const char *key, const float *m, float x, float y, float z, float *r)
{
    KArg a[2] = {KM(m), KT(x, y, z)};
    kc_run(key, a, 2, r);
}

TEST(compose_and_transform)
{
    float id[16] = IDENT, t[16], ts[16], r[3];
    KArg a[2] = {KM(id), KT(1, 2, 3)};
    kc_run("translate m(mv)", a, 2, t);
    xform("transform p(mp)", t, 1, 1, 1, r);
    CHECK(r[0] == 2.0f && r[1] == 3.0f && r[2] == 4.0f);
    xform("vtransform v(mv)", t, 1, 1, 1, r);            /* vectors ignore translation */
    CHECK(r[0] == 1.0f && r[1] == 1.0f && r[2] == 1.0f);
    /* scale(translate(I, t), s): points are scaled first, then translated */
    KArg b[2] = {KM(t), KT(2, 2, 2)};
    kc_run("scale m(mp)", b, 2, ts);
    xform("transform p(mp)", ts, 1, 1, 1, r);
    CHECK(r[0] == 3.0f && r[1] == 4.0f && r[2] == 5.0f);
    /* rotate about z by a quarter turn: x goes to y, as rotate(Q, a, P0, P1) */
    float rz[16];
    KArg c[3] = {KM(id), KF((float)(M_PI / 2)), KT(0, 0, 1)};
    kc_run("rotate m(mfv)", c, 3, rz);
    xform("transform p(mp)", rz, 1, 0, 0, r);
    float q[3];
    KArg d[4] = {KT(1, 0, 0), KF((float)(M_PI / 2)), KT(0, 0, 0), KT(0, 0, 1)};
    kc_run("rotate p(pfpp)", d, 4, q);
    CHECK_NEAR(r[0], 0, 1e-6);
    CHECK_NEAR(r[1], 1, 1e-6);
    CHECK_NEAR(r[0], q[0], 1e-6);
    CHECK_NEAR(r[1], q[1], 1e-6);
    KArg e[3] = {KM(id), KF(1.0f), KT(0, 0, 0)};           /* zero axis: unchanged */
    float same[16];
    kc_run("rotate m(mfv)", e, 3, same);
    CHECK(memcmp(same, id, sizeof id) == 0);
}

TEST(projective_and_singular)
{
    float persp[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0}, r[3];
    xform("transform p(mp)", persp, 2, 4, 2, r);            /* w = z */
    CHECK(r[0] == 1.0f && r[1] == 2.0f && r[2] == 1.0f);
    xform("transform p(mp)", persp, 2, 4, 0, r);            /* w = 0: no divide */
    CHECK(r[0] == 2.0f && r[1] == 4.0f && r[2] == 0.0f);
    float flat[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    xform("ntransform n(mn)", flat, 0, 0, 1, r);
    CHECK(r[0] == 0.0f && r[1] == 0.0f && r[2] == 0.0f);
    float d;
    KArg a[1] = {KM(flat)};
    kc_run("determinant f(m)", a, 1, &d);
    CHECK(d == 0.0f);
    float sc[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
    a[0] = KM(sc);
    kc_run("determinant f(m)", a, 1, &d);
    CHECK(d == 24.0f);
}

TEST(normals_stay_perpendicular)
{
    float m[16] = {2, 1, 0, 0, 0, 3, 1, 0, 1, 0, 1, 0, 4, 5, 6, 1};
    float t[3] = {1, -2, 0.5f}, n[3] = {2, 1, 0};         /* n . t = 0 */
    float t2[3], n2[3];
    xform("vtransform v(mv)", m, t[0], t[1], t[2], t2);
    xform("ntransform n(mn)", m, n[0], n[1], n[2], n2);
    CHECK_NEAR(t2[0] * n2[0] + t2[1] * n2[1] + t2[2] * n2[2], 0.0, 1e-5);
}

TEST(comp_setcomp_indices)
{
    float m[16];
    for (int k = 0; k < 16; k++)
        m[k] = (float)k;
    static const float idx[] = {-1.0f, 0.0f, 1.5f, 2.0f, 3.0f, 7.0f, NAN};
    static const int want[] = {0, 0, 1, 2, 3, 3, 0};
    for (int r = 0; r < 7; r++)
        for (int c = 0; c < 7; c++) {
            float v;
            KArg a[3] = {KM(m), KF(idx[r]), KF(idx[c])};
            kc_run("comp f(mff)", a, 3, &v);
            CHECK(v == (float)(want[r] * 4 + want[c]));
            KArg b[4] = {KM(m), KF(idx[r]), KF(idx[c]), KF(-9)};
            kc_run("setcomp x(omfff)", b, 4, NULL);
            for (int k = 0; k < 16; k++)
                CHECK(b[0].v[k] == (k == want[r] * 4 + want[c] ? -9.0f : (float)k));
        }
}

static void diag_count(void *host, VmDiagLevel l, const char *f, int line, const char *msg)
{
    (*(int *)host)++;
}

/* Ci = transform(translate(m, N), P) under the mask (u > 0), a varying
 * matrix built from a uniform one */
TEST(matrix_calls_through_vm)
{
    Asm a;
    asm_init(&a, "mat");
    uint32_t P = asm_global(&a, GL_P), N = asm_global(&a, GL_N), U = asm_global(&a, GL_u);
    uint32_t Ci = asm_global(&a, GL_Ci), zero = asm_constf(&a, 0), c = ASM_VF(&a, "c");
    uint32_t m0 = asm_reg(&a, SLT_MATRIX, SLS_UNIFORM, NULL), m1 = asm_reg(&a, SLT_MATRIX, SLS_VARYING, "m1");
    a.regs.data[m0].has_const = 1;
    for (int i = 0; i < 16; i++)
        a.regs.data[m0].cval[i] = i % 5 == 0 ? 1.0f : 0.0f;
    uint32_t tr = asm_import(&a, "translate m(mv)"), xf = asm_import(&a, "transform p(mp)");
    asm_op(&a, OP_GT_F, 3, c, U, zero);
    asm_op(&a, OP_MASK_SET, 1, c);
    asm_op(&a, OP_CALL, 4, tr, m1, m0, N);
    asm_op(&a, OP_CALL, 4, xf, Ci, m1, P);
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
    g.n = 21;
    g.stride = vm_pad(21);
    int gl[4] = {GL_P, GL_N, GL_u, GL_Ci};
    for (int k = 0; k < 4; k++)
        g.g[gl[k]] = vm_alloc_floats((size_t)(k == 2 ? 1 : 3) * g.stride);
    for (int i = 0; i < 21; i++) {
        g.g[GL_u][i] = i % 3 ? 1.0f : -1.0f;
        for (int k = 0; k < 3; k++) {
            g.g[GL_P][k * g.stride + i] = (float)(i + k);
            g.g[GL_N][k * g.stride + i] = (float)(10 * k);
            g.g[GL_Ci][k * g.stride + i] = -5.0f;
        }
    }
    VmInstance *inst = vm_instance_new(sh);
    CHECK(vm_run(e, inst, &g) == 0);
    for (int i = 0; i < 21; i++)
        for (int k = 0; k < 3; k++)
            CHECK(g.g[GL_Ci][k * g.stride + i] == (i % 3 ? (float)(i + k + 10 * k) : -5.0f));
    CHECK(ndiag == 0);
    vm_instance_free(inst);
    for (int k = 0; k < 4; k++)
        vm_free(g.g[gl[k]]);
    vm_exec_free(e);
    vm_shader_free(sh);
}

int main(void)
{
    RUN(compose_and_transform);
    RUN(projective_and_singular);
    RUN(normals_stay_perpendicular);
    RUN(comp_setcomp_indices);
    RUN(matrix_calls_through_vm);
    CHECK_EXIT();
}
