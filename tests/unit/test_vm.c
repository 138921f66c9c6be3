/* test_vm.c: the interpreter on hand-assembled shaders: every opcode over
 * every uniform/varying operand combination, with all lanes on and under a
 * partial mask (inactive lanes must keep their values), the compiler's
 * if/else, loop (break, continue) and return mask patterns over mixed
 * masks, parameter defaults and overrides, global binding, the runaway
 * loop error and the statistics. Grids have 37 points so every loop runs
 * its vector part and its tail. */
#include <stdlib.h>
#include "check.h"
#include "vm_asm.h"
#include "../../vm/kernels.h"

#define N 37
#define SENTINEL 777.0f

typedef struct {
    VmServices svc;
    VmExec *e;
    VmGrid g;
    int ndiag;
    VmDiagLevel level;
    char diag[256];
    char file[64];
    int line;
} Env;

static void env_diag(void *host, VmDiagLevel level, const char *file, int line, const char *msg)
{
    Env *v = host;
    v->ndiag++;
    v->level = level;
    snprintf(v->diag, sizeof v->diag, "%s", msg);
    snprintf(v->file, sizeof v->file, "%s", file ? file : "");
    v->line = line;
}

static uint32_t rng(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}
static float frand(uint32_t *s, float lo, float hi)
{
    return lo + (hi - lo) * (float)(rng(s) >> 8) / 16777216.0f;
}

/* Globals: s, t random in [-2, 2] with some zeros and equal pairs; v a 0/1
 * mask pattern; P, N random triples; u, Ci, Oi prefilled with SENTINEL,
 * their padding too. */
static void env_open(Env *v)
{
    memset(v, 0, sizeof *v);
    v->svc.diag = env_diag;
    v->e = vm_exec_new(&v->svc, v);
    v->g.n = N;
    v->g.stride = vm_pad(N);
    v->g.seed = 99;
    uint32_t seed = 7;
    int st = v->g.stride;
    for (int g = 0; g < GL_COUNT; g++) {
        int nf = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)g)));
        v->g.g[g] = vm_alloc_floats((size_t)nf * st);
        for (int i = 0; i < nf * st; i++)
            v->g.g[g][i] = frand(&seed, -2, 2);
    }
    for (int i = 0; i < N; i++) {
        if (i % 7 == 3)
            v->g.g[GL_t][i] = 0.0f;
        if (i % 5 == 1)
            v->g.g[GL_t][i] = v->g.g[GL_s][i];
        if (i % 6 == 2)
            for (int k = 0; k < 3; k++)
                v->g.g[GL_N][k * st + i] = v->g.g[GL_P][k * st + i];
        v->g.g[GL_v][i] = (float)((i * 7 + 3) % 3 == 0);
    }
    int outs[] = {GL_u, GL_Ci, GL_Oi};
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < 3 * st && (i < st || outs[o] != GL_u); i++)
            v->g.g[outs[o]][i] = SENTINEL;
}

static void env_close(Env *v)
{
    for (int g = 0; g < GL_COUNT; g++)
        vm_free(v->g.g[g]);
    vm_exec_free(v->e);
}

static float *G(Env *v, SlGlobal g, int k) { return v->g.g[g] + (size_t)k * v->g.stride; }

/* Loads, instantiates and runs; -2 when the shader did not load. */
static int run(Env *v, Asm *a)
{
    char err[256];
    VmShader *s = asm_load(a, err, sizeof err);
    if (!s) {
        printf("  load failed: %s\n", err);
        return -2;
    }
    VmInstance *inst = vm_instance_new(s);
    int rc = vm_run(v->e, inst, &v->g);
    vm_instance_free(inst);
    vm_shader_free(s);
    return rc;
}

static int lane_on(const Env *v, int masked, int i) { return !masked || v->g.g[GL_v][i] != 0.0f; }

/* ---- float ops ------------------------------------------------------- */

typedef float (*Ref2)(float, float);
static float r_add(float x, float y) { return x + y; }
static float r_sub(float x, float y) { return x - y; }
static float r_mul(float x, float y) { return x * y; }
static float r_div(float x, float y) { return y == 0.0f ? 0.0f : x / y; }
static float r_lt(float x, float y) { return x < y; }
static float r_le(float x, float y) { return x <= y; }
static float r_gt(float x, float y) { return x > y; }
static float r_ge(float x, float y) { return x >= y; }
static float r_eq(float x, float y) { return x == y; }
static float r_ne(float x, float y) { return x != y; }
static float r_and(float x, float y) { return x != 0 && y != 0; }
static float r_or(float x, float y) { return x != 0 || y != 0; }

/* combo: 0 vv, 1 vu, 2 uv, 3 uu into varying, 4 uu into uniform */
static void check_binary(VmOpcode op, Ref2 ref)
{
    const float ub = 1.5f, uc = 0.0f;
    for (int combo = 0; combo < 5; combo++)
        for (int masked = 0; masked < 2; masked++) {
            Env v;
            env_open(&v);
            Asm a;
            asm_init(&a, "bin");
            uint32_t S = asm_global(&a, GL_s), T = asm_global(&a, GL_t), U = asm_global(&a, GL_u);
            uint32_t M = asm_global(&a, GL_v), B = asm_constf(&a, ub), C = asm_constf(&a, uc);
            uint32_t D = ASM_UF(&a, "d");
            if (masked)
                asm_op(&a, OP_MASK_SET, 1, M);
            uint32_t b = combo == 0 || combo == 1 ? S : B;
            uint32_t c = combo == 0 || combo == 2 ? T : C;
            if (combo == 4) {
                asm_op(&a, op, 3, D, b, c);
                asm_op(&a, OP_MOV_F, 2, U, D);
            } else {
                asm_op(&a, op, 3, U, b, c);
            }
            asm_op(&a, OP_END, 0);
            float sv[N], tv[N];
            memcpy(sv, G(&v, GL_s, 0), sizeof sv);
            memcpy(tv, G(&v, GL_t, 0), sizeof tv);
            CHECK(run(&v, &a) == 0);
            for (int i = 0; i < N; i++) {
                float x = b == S ? sv[i] : ub, y = c == T ? tv[i] : uc;
                float want = lane_on(&v, masked, i) ? ref(x, y) : SENTINEL;
                if (G(&v, GL_u, 0)[i] != want && !check_failed_++)
                    printf("  %s combo %d masked %d lane %d: %g, expected %g\n",
                           vm_opcode_name(op), combo, masked, i, G(&v, GL_u, 0)[i], want);
            }
            env_close(&v);
        }
}

TEST(float_binary_ops)
{
    check_binary(OP_ADD_F, r_add);
    check_binary(OP_SUB_F, r_sub);
    check_binary(OP_MUL_F, r_mul);
    check_binary(OP_DIV_F, r_div);
    check_binary(OP_LT_F, r_lt);
    check_binary(OP_LE_F, r_le);
    check_binary(OP_GT_F, r_gt);
    check_binary(OP_GE_F, r_ge);
    check_binary(OP_EQ_F, r_eq);
    check_binary(OP_NE_F, r_ne);
    check_binary(OP_AND, r_and);
    check_binary(OP_OR, r_or);
}

/* Unary ops and moves: combo 0 v->v, 1 u->v, 2 u->u. */
static void check_unary(VmOpcode op, float (*ref)(float))
{
    for (int combo = 0; combo < 3; combo++)
        for (int masked = 0; masked < 2; masked++) {
            Env v;
            env_open(&v);
            Asm a;
            asm_init(&a, "un");
            uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u), M = asm_global(&a, GL_v);
            uint32_t B = asm_constf(&a, -0.0f), D = ASM_UF(&a, "d");
            if (masked)
                asm_op(&a, OP_MASK_SET, 1, M);
            if (combo == 2) {
                asm_op(&a, op, 2, D, B);
                asm_op(&a, OP_MOV_F, 2, U, D);
            } else {
                asm_op(&a, op, 2, U, combo == 0 ? S : B);
            }
            asm_op(&a, OP_END, 0);
            float sv[N];
            memcpy(sv, G(&v, GL_s, 0), sizeof sv);
            CHECK(run(&v, &a) == 0);
            for (int i = 0; i < N; i++) {
                float want = lane_on(&v, masked, i) ? ref(combo == 0 ? sv[i] : -0.0f) : SENTINEL;
                if (memcmp(&G(&v, GL_u, 0)[i], &want, 4) != 0 && !check_failed_++)
                    printf("  %s combo %d masked %d lane %d: %g, expected %g\n",
                           vm_opcode_name(op), combo, masked, i, G(&v, GL_u, 0)[i], want);
            }
            env_close(&v);
        }
}

static float r_neg(float x) { return -x; }
static float r_not(float x) { return x == 0.0f; }
static float r_id(float x) { return x; }

TEST(float_unary_ops_and_mov)
{
    check_unary(OP_NEG_F, r_neg);
    check_unary(OP_NOT, r_not);
    check_unary(OP_MOV_F, r_id);
}

/* ---- triple ops ------------------------------------------------------ */

typedef void (*RefT)(const float *b, const float *c, float *out);
static void t_add(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = b[k] + c[k]; }
static void t_sub(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = b[k] - c[k]; }
static void t_mul(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = b[k] * c[k]; }
static void t_div(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = r_div(b[k], c[k]); }
static void t_mul_f(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = b[k] * c[0]; }
static void t_div_f(const float *b, const float *c, float *o) { for (int k = 0; k < 3; k++) o[k] = r_div(b[k], c[0]); }
static void t_cross(const float *b, const float *c, float *o)
{
    o[0] = b[1] * c[2] - b[2] * c[1];
    o[1] = b[2] * c[0] - b[0] * c[2];
    o[2] = b[0] * c[1] - b[1] * c[0];
}
static void t_dot(const float *b, const float *c, float *o) { o[0] = b[0] * c[0] + b[1] * c[1] + b[2] * c[2]; }
static void t_eq(const float *b, const float *c, float *o) { o[0] = b[0] == c[0] && b[1] == c[1] && b[2] == c[2]; }
static void t_ne(const float *b, const float *c, float *o) { o[0] = !(b[0] == c[0] && b[1] == c[1] && b[2] == c[2]); }

/* Result kind: 3 (into Ci) or 1 (into u); second source: a triple (P/N)
 * or a float (t). combo as in check_binary. */
static void check_triple(VmOpcode op, RefT ref, int rcomps, int c_float)
{
    const float ub[3] = {0.5f, -1.0f, 2.0f}, uc[3] = {0.0f, 2.0f, -3.0f};
    for (int combo = 0; combo < 5; combo++)
        for (int masked = 0; masked < 2; masked++) {
            Env v;
            env_open(&v);
            Asm a;
            asm_init(&a, "tri");
            uint32_t P = asm_global(&a, GL_P), Nn = asm_global(&a, GL_N), T = asm_global(&a, GL_t);
            uint32_t out = rcomps == 3 ? asm_global(&a, GL_Ci) : asm_global(&a, GL_u);
            uint32_t M = asm_global(&a, GL_v);
            uint32_t B = asm_constt(&a, ub[0], ub[1], ub[2]);
            uint32_t C = c_float ? asm_constf(&a, uc[0]) : asm_constt(&a, uc[0], uc[1], uc[2]);
            uint32_t D = rcomps == 3 ? ASM_UT(&a, "d") : ASM_UF(&a, "d");
            if (masked)
                asm_op(&a, OP_MASK_SET, 1, M);
            int bv = combo == 0 || combo == 1, cv = combo == 0 || combo == 2;
            uint32_t b = bv ? P : B, c = cv ? (c_float ? T : Nn) : C;
            if (combo == 4) {
                asm_op(&a, op, 3, D, b, c);
                asm_op(&a, rcomps == 3 ? OP_MOV_T : OP_MOV_F, 2, out, D);
            } else {
                asm_op(&a, op, 3, out, b, c);
            }
            asm_op(&a, OP_END, 0);
            int st = v.g.stride;
            float *pv = sl_malloc(sizeof(float) * 3 * st), *nv = sl_malloc(sizeof(float) * 3 * st);
            float tv[N];
            memcpy(pv, G(&v, GL_P, 0), sizeof(float) * 3 * st);
            memcpy(nv, G(&v, GL_N, 0), sizeof(float) * 3 * st);
            memcpy(tv, G(&v, GL_t, 0), sizeof tv);
            CHECK(run(&v, &a) == 0);
            for (int i = 0; i < N; i++) {
                float bb[3], cc[3], want[3];
                for (int k = 0; k < 3; k++) {
                    bb[k] = bv ? pv[k * st + i] : ub[k];
                    cc[k] = cv ? (c_float ? tv[i] : nv[k * st + i]) : uc[k];
                }
                ref(bb, cc, want);
                for (int k = 0; k < rcomps; k++) {
                    float got = v.g.g[rcomps == 3 ? GL_Ci : GL_u][k * st + i];
                    float w = lane_on(&v, masked, i) ? want[k] : SENTINEL;
                    if (got != w && !check_failed_++)
                        printf("  %s combo %d masked %d lane %d comp %d: %g, expected %g\n",
                               vm_opcode_name(op), combo, masked, i, k, got, w);
                }
            }
            sl_free(pv);
            sl_free(nv);
            env_close(&v);
        }
}

TEST(triple_ops)
{
    check_triple(OP_ADD_T, t_add, 3, 0);
    check_triple(OP_SUB_T, t_sub, 3, 0);
    check_triple(OP_MUL_T, t_mul, 3, 0);
    check_triple(OP_DIV_T, t_div, 3, 0);
    check_triple(OP_MUL_TF, t_mul_f, 3, 1);
    check_triple(OP_DIV_TF, t_div_f, 3, 1);
    check_triple(OP_CROSS, t_cross, 3, 0);
    check_triple(OP_DOT, t_dot, 1, 0);
    check_triple(OP_EQ_T, t_eq, 1, 0);
    check_triple(OP_NE_T, t_ne, 1, 0);
}

/* neg.t: varying, uniform into varying, uniform into uniform; masked */
TEST(neg_triple)
{
    for (int masked = 0; masked < 2; masked++) {
        Env v;
        env_open(&v);
        Asm a;
        asm_init(&a, "negt");
        uint32_t P = asm_global(&a, GL_P), Ci = asm_global(&a, GL_Ci), Oi = asm_global(&a, GL_Oi);
        uint32_t Nn = asm_global(&a, GL_N), M = asm_global(&a, GL_v);
        uint32_t k = asm_constt(&a, 1, -2, 3), ut = ASM_UT(&a, "ut");
        if (masked)
            asm_op(&a, OP_MASK_SET, 1, M);
        asm_op(&a, OP_NEG_T, 2, Ci, P);
        asm_op(&a, OP_NEG_T, 2, Oi, k);
        asm_op(&a, OP_NEG_T, 2, ut, k);
        asm_op(&a, OP_MOV_T, 2, Nn, ut);
        asm_op(&a, OP_END, 0);
        float pv[3][N], nv[3][N];
        for (int c = 0; c < 3; c++) {
            memcpy(pv[c], G(&v, GL_P, c), sizeof pv[c]);
            memcpy(nv[c], G(&v, GL_N, c), sizeof nv[c]);
        }
        CHECK(run(&v, &a) == 0);
        const float kk[3] = {1, -2, 3};
        for (int i = 0; i < N; i++)
            for (int c = 0; c < 3; c++) {
                int on = lane_on(&v, masked, i);
                CHECK(G(&v, GL_Ci, c)[i] == (on ? -pv[c][i] : SENTINEL));
                CHECK(G(&v, GL_Oi, c)[i] == (on ? -kk[c] : SENTINEL));
                CHECK(G(&v, GL_N, c)[i] == (on ? -kk[c] : nv[c][i]));
            }
        env_close(&v);
    }
}

/* A destination that is also a source (a = a ^ b) reads before writing. */
TEST(in_place_cross_and_add)
{
    Env v;
    env_open(&v);
    int st = v.g.stride;
    Asm a;
    asm_init(&a, "inplace");
    uint32_t P = asm_global(&a, GL_P), Nn = asm_global(&a, GL_N);
    asm_op(&a, OP_CROSS, 3, P, P, Nn);
    asm_op(&a, OP_ADD_T, 3, Nn, Nn, Nn);
    asm_op(&a, OP_END, 0);
    float *pv = sl_malloc(sizeof(float) * 3 * st), *nv = sl_malloc(sizeof(float) * 3 * st);
    memcpy(pv, G(&v, GL_P, 0), sizeof(float) * 3 * st);
    memcpy(nv, G(&v, GL_N, 0), sizeof(float) * 3 * st);
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++) {
        float b[3] = {pv[i], pv[st + i], pv[2 * st + i]}, c[3] = {nv[i], nv[st + i], nv[2 * st + i]}, w[3];
        t_cross(b, c, w);
        for (int k = 0; k < 3; k++) {
            CHECK(G(&v, GL_P, k)[i] == w[k]);
            CHECK(G(&v, GL_N, k)[i] == c[k] + c[k]);
        }
    }
    sl_free(pv);
    sl_free(nv);
    env_close(&v);
}

TEST(component_ops)
{
    for (int masked = 0; masked < 2; masked++) {
        Env v;
        env_open(&v);
        int st = v.g.stride;
        Asm a;
        asm_init(&a, "comp");
        uint32_t P = asm_global(&a, GL_P), S = asm_global(&a, GL_s), T = asm_global(&a, GL_t);
        uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci), Oi = asm_global(&a, GL_Oi);
        uint32_t Nn = asm_global(&a, GL_N), M = asm_global(&a, GL_v);
        uint32_t k5 = asm_constf(&a, 5.0f), ut = ASM_UT(&a, "ut"), uf = ASM_UF(&a, "uf");
        if (masked)
            asm_op(&a, OP_MASK_SET, 1, M);
        asm_op(&a, OP_TRIPLE, 4, Ci, S, k5, T);   /* Ci = (s, 5, t) */
        asm_op(&a, OP_PROMOTE, 2, Oi, S);         /* Oi = (s, s, s) */
        asm_op(&a, OP_COMP, 3, U, P, 2);          /* u = P.z */
        asm_op(&a, OP_SETCOMP, 3, Nn, 1, k5);     /* N.y = 5 */
        asm_op(&a, OP_TRIPLE, 4, ut, k5, k5, k5); /* uniform triple */
        asm_op(&a, OP_SETCOMP, 3, ut, 0, k5);
        asm_op(&a, OP_COMP, 3, uf, ut, 1);
        asm_op(&a, OP_SETCOMP, 3, Nn, 2, uf);     /* N.z = 5 (uniform into varying) */
        asm_op(&a, OP_END, 0);
        float sv[N], tv[N], pz[N], nx[N];
        memcpy(sv, G(&v, GL_s, 0), sizeof sv);
        memcpy(tv, G(&v, GL_t, 0), sizeof tv);
        memcpy(pz, G(&v, GL_P, 2), sizeof pz);
        memcpy(nx, G(&v, GL_N, 0), sizeof nx);
        float ny[N], nz[N];
        memcpy(ny, G(&v, GL_N, 1), sizeof ny);
        memcpy(nz, G(&v, GL_N, 2), sizeof nz);
        CHECK(run(&v, &a) == 0);
        for (int i = 0; i < N; i++) {
            int on = lane_on(&v, masked, i);
            CHECK(G(&v, GL_Ci, 0)[i] == (on ? sv[i] : SENTINEL));
            CHECK(G(&v, GL_Ci, 1)[i] == (on ? 5.0f : SENTINEL));
            CHECK(G(&v, GL_Ci, 2)[i] == (on ? tv[i] : SENTINEL));
            for (int k = 0; k < 3; k++)
                CHECK(G(&v, GL_Oi, k)[i] == (on ? sv[i] : SENTINEL));
            CHECK(G(&v, GL_u, 0)[i] == (on ? pz[i] : SENTINEL));
            CHECK(G(&v, GL_N, 0)[i] == nx[i]);
            CHECK(G(&v, GL_N, 1)[i] == (on ? 5.0f : ny[i]));
            CHECK(G(&v, GL_N, 2)[i] == (on ? 5.0f : nz[i]));
        }
        (void)st;
        env_close(&v);
    }
}

TEST(string_and_matrix_moves)
{
    Asm a;
    asm_init(&a, "strs");
    uint32_t t1 = ASM_VT(&a, "t1"), m1 = asm_reg(&a, SLT_MATRIX, SLS_VARYING, "m1");
    asm_op(&a, OP_MOV_T, 2, t1, m1);
    asm_op(&a, OP_END, 0);
    char err[256];
    CHECK(asm_load(&a, err, sizeof err) == NULL);
    CHECK_STR(err, "strs.slo: code word 0: register r1 is matrix, 'mov.t' expects triple");

    Env v;
    env_open(&v);
    asm_init(&a, "strs");
    uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci);
    uint32_t x = asm_consts(&a, "world"), y = asm_consts(&a, "camera");
    uint32_t s1 = asm_reg(&a, SLT_STRING, SLS_UNIFORM, "s1");
    uint32_t e1 = ASM_UF(&a, "e1"), e2 = ASM_VF(&a, "e2"), e3 = ASM_VF(&a, "e3");
    uint32_t m0 = asm_reg(&a, SLT_MATRIX, SLS_UNIFORM, NULL);
    a.regs.data[m0].has_const = 1;
    for (int k = 0; k < 16; k++)
        a.regs.data[m0].cval[k] = (float)k;
    m1 = asm_reg(&a, SLT_MATRIX, SLS_VARYING, "m1");
    uint32_t m2 = asm_reg(&a, SLT_MATRIX, SLS_VARYING, "m2");
    asm_op(&a, OP_MOV_S, 2, s1, x);
    asm_op(&a, OP_EQ_S, 3, e1, s1, x);        /* 1 */
    asm_op(&a, OP_NE_S, 3, e2, s1, y);        /* 1, broadcast */
    asm_op(&a, OP_ADD_F, 3, U, e1, e2);       /* u = 2 */
    asm_op(&a, OP_MOV_M, 2, m1, m0);          /* broadcast */
    asm_op(&a, OP_MOV_M, 2, m2, m1);
    asm_op(&a, OP_EQ_S, 3, e2, s1, y);        /* 0 */
    asm_op(&a, OP_NE_S, 3, e3, x, x);         /* 0 */
    asm_op(&a, OP_TRIPLE, 4, Ci, e2, e3, e1); /* (0, 0, 1) */
    asm_op(&a, OP_END, 0);
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++) {
        CHECK(G(&v, GL_u, 0)[i] == 2.0f);
        CHECK(G(&v, GL_Ci, 0)[i] == 0.0f && G(&v, GL_Ci, 1)[i] == 0.0f && G(&v, GL_Ci, 2)[i] == 1.0f);
    }
    env_close(&v);
}

/* ---- control flow ---------------------------------------------------- */

TEST(uniform_jumps)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "ujmp");
    uint32_t U = asm_global(&a, GL_u), one = asm_constf(&a, 1), zero = asm_constf(&a, 0);
    uint32_t two = asm_constf(&a, 2), i = ASM_UF(&a, "i"), c = ASM_UF(&a, "c"), lim = asm_constf(&a, 10);
    asm_op(&a, OP_MOV_F, 2, i, zero);
    uint32_t head = asm_pc(&a);
    asm_op(&a, OP_LT_F, 3, c, i, lim);
    uint32_t jx = asm_op(&a, OP_JMP_IFNOT, 2, c, 0);
    asm_op(&a, OP_ADD_F, 3, i, i, one);
    asm_op(&a, OP_JMP, 1, head);
    asm_patch(&a, jx, 1, asm_pc(&a));
    uint32_t jy = asm_op(&a, OP_JMP_IF, 2, one, 0);
    asm_op(&a, OP_MOV_F, 2, i, two);           /* skipped */
    asm_patch(&a, jy, 1, asm_pc(&a));
    asm_op(&a, OP_MOV_F, 2, U, i);
    asm_op(&a, OP_NOP, 0);
    asm_op(&a, OP_END, 0);
    CHECK(run(&v, &a) == 0);
    for (int k = 0; k < N; k++)
        CHECK(G(&v, GL_u, 0)[k] == 10.0f);
    VmStats st = vm_exec_stats(v.e);
    CHECK(st.grids == 1 && st.points == N);
    /* 1 + 10 * 4 + 2 (last test) + jmp.if + mov + nop + end */
    CHECK(st.insns == 1 + 10 * 4 + 2 + 1 + 1 + 1 + 1);
    env_close(&v);
}

/* if (s > 0.5) u = 1; else u = 2;  as slc emits it over a mixed mask,
 * itself nested under a partial mask (v). */
TEST(if_else_mask_pattern)
{
    for (int masked = 0; masked < 2; masked++) {
        Env v;
        env_open(&v);
        Asm a;
        asm_init(&a, "ifelse");
        uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u), M = asm_global(&a, GL_v);
        uint32_t half = asm_constf(&a, 0.5f), one = asm_constf(&a, 1), two = asm_constf(&a, 2);
        uint32_t saved = ASM_VF(&a, "saved"), c = ASM_VF(&a, "c");
        if (masked)
            asm_op(&a, OP_MASK_SET, 1, M);
        asm_op(&a, OP_MASK_GET, 1, saved);
        asm_op(&a, OP_GT_F, 3, c, S, half);
        asm_op(&a, OP_MASK_AND, 1, c);
        uint32_t j1 = asm_op(&a, OP_JMP_NONE, 1, 0);
        asm_op(&a, OP_MOV_F, 2, U, one);
        asm_patch(&a, j1, 0, asm_pc(&a));
        asm_op(&a, OP_MASK_SET, 1, saved);
        asm_op(&a, OP_MASK_ANDNOT, 1, c);
        uint32_t j2 = asm_op(&a, OP_JMP_NONE, 1, 0);
        asm_op(&a, OP_MOV_F, 2, U, two);
        asm_patch(&a, j2, 0, asm_pc(&a));
        asm_op(&a, OP_MASK_SET, 1, saved);
        asm_op(&a, OP_END, 0);
        float sv[N];
        memcpy(sv, G(&v, GL_s, 0), sizeof sv);
        CHECK(run(&v, &a) == 0);
        for (int i = 0; i < N; i++) {
            float want = !lane_on(&v, masked, i) ? SENTINEL : sv[i] > 0.5f ? 1.0f : 2.0f;
            CHECK(G(&v, GL_u, 0)[i] == want);
        }
        env_close(&v);
    }
}

/* sum = 0; for (i = 0; i < 8; i += 1) { if (i == 3) continue;
 *     if (i > lim) break; sum += i; }   lim = floor(3 * (s + 2)) per point */
TEST(loop_break_continue_pattern)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "loop");
    uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u);
    uint32_t zero = asm_constf(&a, 0), one = asm_constf(&a, 1), two = asm_constf(&a, 2);
    uint32_t three = asm_constf(&a, 3), eight = asm_constf(&a, 8);
    uint32_t i = ASM_VF(&a, "i"), sum = ASM_VF(&a, "sum"), lim = ASM_VF(&a, "lim");
    uint32_t c = ASM_VF(&a, "c"), saved = ASM_VF(&a, "saved"), brk = ASM_VF(&a, "brk");
    uint32_t iter = ASM_VF(&a, "iter"), tmp = ASM_VF(&a, "tmp");
    /* lim = 3 * (s + 2), compared as is (no floor needed for the test) */
    asm_op(&a, OP_ADD_F, 3, lim, S, two);
    asm_op(&a, OP_MUL_F, 3, lim, lim, three);
    asm_op(&a, OP_MOV_F, 2, i, zero);
    asm_op(&a, OP_MOV_F, 2, sum, zero);
    asm_op(&a, OP_MASK_GET, 1, saved);
    asm_op(&a, OP_MASK_ZERO, 1, brk);
    uint32_t head = asm_pc(&a);
    asm_op(&a, OP_LT_F, 3, c, i, eight);
    asm_op(&a, OP_MASK_AND, 1, c);
    uint32_t jdone = asm_op(&a, OP_JMP_NONE, 1, 0);
    asm_op(&a, OP_MASK_GET, 1, iter);
    /* continue when i == 3 */
    asm_op(&a, OP_EQ_F, 3, c, i, three);
    asm_op(&a, OP_MASK_ANDNOT, 1, c);
    /* break when i > lim */
    asm_op(&a, OP_GT_F, 3, c, i, lim);
    asm_op(&a, OP_MASK_GET, 1, tmp);
    asm_op(&a, OP_MASK_AND, 1, c);
    asm_op(&a, OP_MASK_ADDTO, 1, brk);
    asm_op(&a, OP_MASK_SET, 1, tmp);
    asm_op(&a, OP_MASK_ANDNOT, 1, c);
    asm_op(&a, OP_ADD_F, 3, sum, sum, i);
    /* next iteration: the lanes of this one minus those that broke */
    asm_op(&a, OP_MASK_SETANDNOT, 2, iter, brk);
    asm_op(&a, OP_ADD_F, 3, i, i, one);
    asm_op(&a, OP_JMP, 1, head);
    asm_patch(&a, jdone, 0, asm_pc(&a));
    asm_op(&a, OP_MASK_SET, 1, saved);
    asm_op(&a, OP_MOV_F, 2, U, sum);
    asm_op(&a, OP_END, 0);
    float sv[N];
    memcpy(sv, G(&v, GL_s, 0), sizeof sv);
    CHECK(run(&v, &a) == 0);
    int mixed = 0;
    for (int p = 0; p < N; p++) {
        float l = (sv[p] + 2.0f) * 3.0f, s = 0;
        for (float k = 0; k < 8; k += 1) {
            if (k == 3)
                continue;
            if (k > l)
                break;
            s += k;
        }
        mixed += s != 25.0f;
        CHECK(G(&v, GL_u, 0)[p] == s);
    }
    CHECK(mixed > 3 && mixed < N - 3);
    env_close(&v);
}

/* if (s > 0) { u = 1; return; } u = 2;  with the return mask kept in ret */
TEST(return_mask_pattern)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "ret");
    uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u);
    uint32_t zero = asm_constf(&a, 0), one = asm_constf(&a, 1), two = asm_constf(&a, 2);
    uint32_t c = ASM_VF(&a, "c"), saved = ASM_VF(&a, "saved"), ret = ASM_VF(&a, "ret");
    asm_op(&a, OP_MASK_ZERO, 1, ret);
    asm_op(&a, OP_MASK_GET, 1, saved);
    asm_op(&a, OP_GT_F, 3, c, S, zero);
    asm_op(&a, OP_MASK_AND, 1, c);
    asm_op(&a, OP_MOV_F, 2, U, one);
    asm_op(&a, OP_MASK_ADDTO, 1, ret);
    asm_op(&a, OP_MASK_CLEAR, 0);
    asm_op(&a, OP_MASK_SETANDNOT, 2, saved, ret);
    uint32_t j = asm_op(&a, OP_JMP_NONE, 1, 0);
    asm_op(&a, OP_MOV_F, 2, U, two);
    asm_patch(&a, j, 0, asm_pc(&a));
    asm_op(&a, OP_END, 0);
    float sv[N];
    memcpy(sv, G(&v, GL_s, 0), sizeof sv);
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++)
        CHECK(G(&v, GL_u, 0)[i] == (sv[i] > 0 ? 1.0f : 2.0f));
    env_close(&v);
}

/* Each mask op exactly as opcodes.h says, including mask.or and jmp.none
 * looking only at the n points (the host slab's padding holds 1s). */
TEST(mask_ops_exact)
{
    Env v;
    env_open(&v);
    int st = v.g.stride;
    for (int i = 0; i < st; i++) {
        G(&v, GL_s, 0)[i] = i < N ? (float)(i % 2) : 1.0f;   /* 0 1 0 1 ... */
        G(&v, GL_t, 0)[i] = i < N ? (float)(i % 3 == 0) : 1.0f;
        G(&v, GL_du, 0)[i] = i < N ? 0.0f : 1.0f;
    }
    Asm a;
    asm_init(&a, "masks");
    uint32_t S = asm_global(&a, GL_s), T = asm_global(&a, GL_t), Z = asm_global(&a, GL_du);
    uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci);
    uint32_t one = asm_constf(&a, 1), two = asm_constf(&a, 2), m = ASM_VF(&a, "m");
    uint32_t r = ASM_VF(&a, "r");
    asm_op(&a, OP_MASK_CLEAR, 0);
    asm_op(&a, OP_MASK_OR, 1, Z);              /* zero lanes: still none */
    uint32_t j = asm_op(&a, OP_JMP_NONE, 1, 0);
    asm_op(&a, OP_MOV_F, 2, U, two);           /* must be skipped */
    asm_patch(&a, j, 0, asm_pc(&a));
    asm_op(&a, OP_MASK_OR, 1, S);              /* exec = s */
    asm_op(&a, OP_MASK_OR, 1, T);              /* exec = s | t */
    asm_op(&a, OP_MASK_GET, 1, m);
    asm_op(&a, OP_MASK_SET, 1, T);
    asm_op(&a, OP_MASK_ANDNOT, 1, S);          /* t & !s */
    asm_op(&a, OP_MASK_ZERO, 1, r);
    asm_op(&a, OP_MASK_ADDTO, 1, r);           /* r = t & !s */
    asm_op(&a, OP_MASK_SETANDNOT, 2, m, r);    /* (s|t) & !(t&!s) = s */
    asm_op(&a, OP_MASK_AND, 1, T);             /* s & t */
    asm_op(&a, OP_MOV_F, 2, U, one);
    asm_op(&a, OP_MASK_SET, 1, m);
    asm_op(&a, OP_MASK_ADDTO, 1, r);           /* r |= s|t  -> s|t */
    asm_op(&a, OP_TRIPLE, 4, Ci, m, r, r);
    asm_op(&a, OP_END, 0);
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++) {
        int s = i % 2, t = i % 3 == 0;
        CHECK(G(&v, GL_u, 0)[i] == ((s && t) ? 1.0f : SENTINEL));
        CHECK(G(&v, GL_Ci, 0)[i] == ((s || t) ? 1.0f : SENTINEL));
        CHECK(G(&v, GL_Ci, 1)[i] == ((s || t) ? 1.0f : SENTINEL));
    }
    for (int i = N; i < st; i++)
        CHECK(G(&v, GL_Ci, 0)[i] == SENTINEL && G(&v, GL_u, 0)[i] != 2.0f);
    env_close(&v);
}

/* ---- parameters, globals --------------------------------------------- */

static VmShader *param_shader(void)
{
    Asm a;
    asm_init(&a, "params");
    uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci), S = asm_global(&a, GL_s);
    uint32_t kd = ASM_UF(&a, "Kd"), col = asm_reg(&a, SLT_COLOR, SLS_UNIFORM, "col");
    uint32_t vf = ASM_VF(&a, "vf"), name = asm_reg(&a, SLT_STRING, SLS_UNIFORM, "name");
    uint32_t half = asm_constf(&a, 0.5f), world = asm_consts(&a, "world"), eq = ASM_UF(&a, "eq");
    asm_line(&a, "params.sl", 1);
    asm_op(&a, OP_MOV_F, 2, kd, half);
    asm_param(&a, "Kd", kd, 0, asm_pc(&a));
    uint32_t b = asm_pc(&a);
    asm_op(&a, OP_PROMOTE, 2, col, kd);      /* default uses the earlier parameter */
    asm_param(&a, "col", col, b, asm_pc(&a));
    b = asm_pc(&a);
    asm_op(&a, OP_MOV_F, 2, vf, S);
    asm_param(&a, "vf", vf, b, asm_pc(&a));
    b = asm_pc(&a);
    asm_op(&a, OP_MOV_S, 2, name, world);
    asm_param(&a, "name", name, b, asm_pc(&a));
    a.body_pc = asm_pc(&a);
    asm_line(&a, "params.sl", 5);
    asm_op(&a, OP_EQ_S, 3, eq, name, world);
    asm_op(&a, OP_ADD_F, 3, U, vf, eq);
    asm_op(&a, OP_MUL_TF, 3, Ci, col, kd);
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *s = asm_load(&a, err, sizeof err);
    if (!s)
        printf("  %s\n", err);
    return s;
}

TEST(parameter_defaults)
{
    Env v;
    env_open(&v);
    VmShader *s = param_shader();
    VmInstance *inst = vm_instance_new(s);
    CHECK(vm_instance_shader(inst) == s);
    float sv[N];
    memcpy(sv, G(&v, GL_s, 0), sizeof sv);
    CHECK(vm_run(v.e, inst, &v.g) == 0);
    for (int i = 0; i < N; i++) {
        CHECK(G(&v, GL_u, 0)[i] == sv[i] + 1.0f);
        for (int k = 0; k < 3; k++)
            CHECK(G(&v, GL_Ci, k)[i] == 0.25f);
    }
    vm_instance_free(inst);
    vm_shader_free(s);
    env_close(&v);
}

TEST(parameter_overrides)
{
    Env v;
    env_open(&v);
    VmShader *s = param_shader();
    VmInstance *inst = vm_instance_new(s);
    char err[256];
    float kd = 2.0f, col[3] = {1, 2, 3}, vf = 10.0f;
    CHECK(vm_instance_set(inst, "Kd", SLT_FLOAT, &kd, 1, NULL, err, sizeof err) == 0);
    CHECK(vm_instance_set(inst, "col", SLT_COLOR, col, 3, NULL, err, sizeof err) == 0);
    CHECK(vm_instance_set(inst, "vf", SLT_FLOAT, &vf, 1, NULL, err, sizeof err) == 0);
    CHECK(vm_instance_set(inst, "name", SLT_STRING, NULL, 0, "camera", err, sizeof err) == 0);
    CHECK(vm_run(v.e, inst, &v.g) == 0);
    for (int i = 0; i < N; i++) {
        CHECK(G(&v, GL_u, 0)[i] == 10.0f);
        for (int k = 0; k < 3; k++)
            CHECK(G(&v, GL_Ci, k)[i] == col[k] * 2.0f);
    }
    /* float -> triple promotion */
    float g = 4.0f;
    CHECK(vm_instance_set(inst, "col", SLT_FLOAT, &g, 1, NULL, err, sizeof err) == 0);
    CHECK(vm_run(v.e, inst, &v.g) == 0);
    for (int k = 0; k < 3; k++)
        CHECK(G(&v, GL_Ci, k)[N - 1] == 8.0f);
    CHECK(vm_instance_set(inst, "nope", SLT_FLOAT, &g, 1, NULL, err, sizeof err) == -1);
    CHECK_STR(err, "shader 'params' has no parameter 'nope'");
    CHECK(vm_instance_set(inst, "Kd", SLT_COLOR, col, 3, NULL, err, sizeof err) == -1);
    CHECK_STR(err, "parameter 'Kd' is float, value is color");
    CHECK(vm_instance_set(inst, "name", SLT_FLOAT, &g, 1, NULL, err, sizeof err) == -1);
    CHECK(vm_instance_set(inst, "col", SLT_COLOR, col, 2, NULL, err, sizeof err) == -1);
    CHECK_STR(err, "parameter 'col' needs 3 values, got 2");
    vm_instance_free(inst);
    vm_shader_free(s);
    env_close(&v);
}

/* NULL globals read as zero; a uniform register bound to a global reads the
 * first point; host slabs are never written past n. */
TEST(globals_binding)
{
    Env v;
    env_open(&v);
    int st = v.g.stride;
    vm_free(v.g.g[GL_t]);
    v.g.g[GL_t] = NULL;
    Asm a;
    asm_init(&a, "glob");
    uint32_t T = asm_global(&a, GL_t), U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci);
    uint32_t S1 = asm_reg(&a, SLT_FLOAT, SLS_UNIFORM, NULL);
    a.regs.data[S1].global = GL_s;
    uint32_t one = asm_constf(&a, 1);
    asm_op(&a, OP_ADD_F, 3, U, T, one);
    asm_op(&a, OP_PROMOTE, 2, Ci, S1);
    asm_op(&a, OP_END, 0);
    float s0 = G(&v, GL_s, 0)[0];
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++) {
        CHECK(G(&v, GL_u, 0)[i] == 1.0f);
        CHECK(G(&v, GL_Ci, 2)[i] == s0);
    }
    for (int i = N; i < st; i++)
        for (int k = 0; k < 3; k++)
            CHECK(G(&v, GL_Ci, k)[i] == SENTINEL && G(&v, GL_u, 0)[i] == SENTINEL);
    (void)Ci;
    env_close(&v);
}

/* ---- errors, stats ------------------------------------------------------ */

TEST(runaway_loop)
{
    Env v;
    env_open(&v);
    vm_exec_set_insn_limit(v.e, 1000);
    Asm a;
    asm_init(&a, "spin");
    uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci), two = asm_constf(&a, 2);
    uint32_t one = asm_constf(&a, 1);
    asm_op(&a, OP_MOV_F, 2, U, one);
    asm_op(&a, OP_PROMOTE, 2, Ci, one);
    asm_line(&a, "spin.sl", 7);
    uint32_t head = asm_pc(&a);
    asm_op(&a, OP_MUL_F, 3, U, U, two);       /* overflows to inf */
    asm_op(&a, OP_MUL_T, 3, Ci, Ci, Ci);
    asm_op(&a, OP_JMP, 1, head);
    asm_op(&a, OP_END, 0);
    CHECK(run(&v, &a) == -1);
    CHECK(v.ndiag == 1 && v.level == VM_DIAG_ERROR);
    /* each instruction costs 1 + active/16 of the budget */
    uint64_t per = 1u + (unsigned)N / 16u, expect = (1000 + per - 1) / per;
    char want[128];
    snprintf(want, sizeof want, "runaway loop: stopped after %llu instructions on a grid of %d points "
             "(limit 1000)", (unsigned long long)expect, N);
    CHECK_STR(v.diag, want);
    CHECK_STR(v.file, "spin.sl");
    CHECK(v.line == 7);
    for (int i = 0; i < N; i++) {
        CHECK(isfinite(G(&v, GL_u, 0)[i]));
        CHECK(isfinite(G(&v, GL_Ci, 0)[i]));
    }
    VmStats s = vm_exec_stats(v.e);
    CHECK(s.insns == expect);
    env_close(&v);
}

/* The default limit stops `while (1) {}` (a jump to itself, uniform: each
 * dispatch costs 1) within a second. */
TEST(runaway_default_limit)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "spin");
    asm_line(&a, "spin.sl", 3);
    asm_op(&a, OP_JMP, 1, 0u);
    asm_op(&a, OP_END, 0);
    /* the error names the limit and, when the host says, how to raise it */
    vm_exec_set_limit_hint(v.e, "--more N");
    CHECK(run(&v, &a) == -1);
    CHECK(strncmp(v.diag, "runaway loop: stopped after ", 28) == 0);
    CHECK(strstr(v.diag, " points (limit 200000000; raise it with --more N)") != NULL);
    CHECK(v.line == 3);
    vm_exec_set_insn_limit(v.e, 0);
    env_close(&v);
}

TEST(stats_and_empty_grid)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "tiny");
    asm_op(&a, OP_NOP, 0);
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *s = asm_load(&a, err, sizeof err);
    VmInstance *inst = vm_instance_new(s);
    CHECK(vm_run(v.e, inst, &v.g) == 0);
    CHECK(vm_run(v.e, inst, &v.g) == 0);
    VmGrid empty = v.g;
    empty.n = 0;
    CHECK(vm_run(v.e, inst, &empty) == 0);
    VmStats st = vm_exec_stats(v.e);
    CHECK(st.grids == 3 && st.points == 2 * N && st.insns == 4);
    CHECK(vm_shader_slo(s)->ncode == 2);
    vm_instance_free(inst);
    vm_shader_free(s);
    env_close(&v);
}

TEST(bad_grids)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "g");
    uint32_t U = asm_global(&a, GL_u), one = asm_constf(&a, 1);
    asm_op(&a, OP_MOV_F, 2, U, one);
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *s = asm_load(&a, err, sizeof err);
    VmInstance *inst = vm_instance_new(s);
    float *u = v.g.g[GL_u];
    v.g.g[GL_u] = u + 1;
    CHECK(vm_run(v.e, inst, &v.g) == -1);
    CHECK_STR(v.diag, "grid slab of global 'u' is not 64-byte aligned");
    v.g.g[GL_u] = u;
    v.g.stride = 20;
    CHECK(vm_run(v.e, inst, &v.g) == -1);
    CHECK(v.ndiag == 2 && u[0] == SENTINEL);
    vm_instance_free(inst);
    vm_shader_free(s);
    env_close(&v);
}

static void quiet_print(void *host, const char *text) {}

/* One instruction of opcode op into w, its operands drawn from pool (a
 * K operand 0 to 2); a call calls import rng % nimports (keys[] in import
 * order) with its signature's arguments, a variadic one with up to two
 * more, a void one with no result. Returns its length in words. */
static int random_insn(uint32_t *w, VmOpcode op, const char *const *keys, uint32_t nimports,
                       const uint32_t *pool, int np, uint32_t *seed)
{
    int len = 0;
    if (op == OP_CALL) {
        uint32_t imp = rng(seed) % nimports;
        SlSignature sig;
        sl_builtin_signature(sl_builtin_find_key(keys[imp]), &sig);
        uint32_t nargs = (uint32_t)sig.nargs + (sig.variadic ? rng(seed) % 3 : 0);
        w[len++] = VM_INSN(op, 2 + nargs);
        w[len++] = imp;
        w[len++] = sig.ret == SLT_VOID ? VM_NO_REG : pool[rng(seed) % np];
        for (uint32_t q = 0; q < nargs; q++)
            w[len++] = pool[rng(seed) % np];
        return len;
    }
    const char *fmt = vm_opcode_format(op);
    w[len++] = VM_INSN(op, strlen(fmt));
    for (const char *f = fmt; *f; f++)
        w[len++] = *f == 'R' ? pool[rng(seed) % np] : *f == 'K' ? rng(seed) % 3 : 0u;
    return len;
}

/* Does the one instruction w[0..len) pass the loader with a's tables? */
static int insn_valid(const Asm *a, const uint32_t *w, int len)
{
    uint32_t code[64];
    memcpy(code, w, sizeof(uint32_t) * (size_t)len);
    const char *fmt = vm_opcode_format((VmOpcode)VM_INSN_OP(w[0]));
    for (int q = 0; fmt[q] && fmt[q] != '*'; q++)
        if (fmt[q] == 'L')
            code[1 + q] = 0;
    code[len] = VM_INSN(OP_END, 0);
    SloShader s;
    memset(&s, 0, sizeof s);
    s.name = a->name;
    s.nstrings = (uint32_t)a->strings.len;
    s.strings = a->strings.data;
    s.nregs = (uint32_t)a->regs.len;
    s.regs = a->regs.data;
    s.nimports = (uint32_t)a->imports.len;
    s.imports = a->imports.data;
    s.ncode = (uint32_t)len + 1;
    s.code = code;
    unsigned char *buf;
    size_t n;
    slo_write_mem(&s, &buf, &n);
    char err[256];
    SloShader *r = slo_read_mem(buf, n, "t.slo", err, sizeof err);
    sl_free(buf);
    slo_free(r);
    return r != NULL;
}

/* Random programs over a pool of registers of every kind and storage, each
 * instruction drawn until the loader accepts it, with random jumps: they
 * must run without a crash (under ASan in `make asan`), stop within the
 * instruction limit, and leave the host's padding alone. */
/* A grid without padding lanes (n == stride) runs an op on whole varying
 * triples with every lane on as one pass over the three slabs: the same
 * values as the op component by component, on every lane. */
TEST(whole_triple_passes)
{
    static const struct { VmOpcode op; RefT ref; int c_float; } ops[] = {
        {OP_ADD_T, t_add, 0}, {OP_SUB_T, t_sub, 0}, {OP_MUL_T, t_mul, 0},
        {OP_DIV_T, t_div, 0}, {OP_MUL_TF, t_mul_f, 1}, {OP_DIV_TF, t_div_f, 1},
    };
    for (size_t k = 0; k < sizeof ops / sizeof *ops; k++)
        for (int masked = 0; masked < 2; masked++) {
            Env v;
            env_open(&v);
            v.g.n = v.g.stride = 32;
            int st = 32;
            Asm a;
            asm_init(&a, "whole");
            uint32_t P = asm_global(&a, GL_P), Nn = asm_global(&a, GL_N);
            uint32_t Ci = asm_global(&a, GL_Ci), Oi = asm_global(&a, GL_Oi);
            uint32_t M = asm_global(&a, GL_v), K = asm_constf(&a, -1.5f);
            if (masked)
                asm_op(&a, OP_MASK_SET, 1, M);
            asm_op(&a, ops[k].op, 3, Ci, P, ops[k].c_float ? K : Nn);
            asm_op(&a, k % 2 ? OP_NEG_T : OP_MOV_T, 2, Oi, P);
            asm_op(&a, OP_END, 0);
            float *pv = sl_malloc(sizeof(float) * 3 * st), *nv = sl_malloc(sizeof(float) * 3 * st);
            memcpy(pv, G(&v, GL_P, 0), sizeof(float) * 3 * st);
            memcpy(nv, G(&v, GL_N, 0), sizeof(float) * 3 * st);
            CHECK(run(&v, &a) == 0);
            for (int i = 0; i < st; i++) {
                float bb[3], cc[3], want[3];
                for (int c = 0; c < 3; c++) {
                    bb[c] = pv[c * st + i];
                    cc[c] = ops[k].c_float ? -1.5f : nv[c * st + i];
                }
                ops[k].ref(bb, cc, want);
                int on = !masked || v.g.g[GL_v][i] != 0.0f;
                for (int c = 0; c < 3; c++) {
                    float got = G(&v, GL_Ci, c)[i], w = on ? want[c] : SENTINEL;
                    float go = G(&v, GL_Oi, c)[i], wo = on ? (k % 2 ? -bb[c] : bb[c]) : SENTINEL;
                    if ((got != w || go != wo) && !check_failed_++)
                        printf("  %s masked %d lane %d comp %d: %g %g, expected %g %g\n",
                               vm_opcode_name(ops[k].op), masked, i, c, got, go, w, wo);
                }
            }
            sl_free(pv);
            sl_free(nv);
            env_close(&v);
        }
}

/* An exec keeps its register block from run to run, and a varying register
 * a run never assigns at a lane still reads 0 there, whatever the run
 * before left in the same storage. */
TEST(block_reuse_reads_zero)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "first");
    uint32_t P = asm_global(&a, GL_P), Ci = asm_global(&a, GL_Ci), D = ASM_VT(&a, "d");
    uint32_t E = ASM_VT(&a, "e");   /* a larger block than the second run's */
    asm_op(&a, OP_MOV_T, 2, D, P);
    asm_op(&a, OP_MOV_T, 2, E, P);
    asm_op(&a, OP_ADD_T, 3, Ci, D, E);
    asm_op(&a, OP_END, 0);
    CHECK(run(&v, &a) == 0);
    Asm b;
    asm_init(&b, "second");
    uint32_t Nn = asm_global(&b, GL_N), Ci2 = asm_global(&b, GL_Ci), M = asm_global(&b, GL_v);
    uint32_t D2 = ASM_VT(&b, "d"), all = ASM_VF(&b, "all");
    asm_op(&b, OP_MASK_GET, 1, all);
    asm_op(&b, OP_MASK_SET, 1, M);
    asm_op(&b, OP_MOV_T, 2, D2, Nn);
    asm_op(&b, OP_MASK_SET, 1, all);
    asm_op(&b, OP_MOV_T, 2, Ci2, D2);
    asm_op(&b, OP_END, 0);
    CHECK(run(&v, &b) == 0);
    for (int i = 0; i < N; i++)
        for (int c = 0; c < 3; c++) {
            float want = v.g.g[GL_v][i] != 0.0f ? G(&v, GL_N, c)[i] : 0.0f;
            if (G(&v, GL_Ci, c)[i] != want && !check_failed_++)
                printf("  lane %d comp %d: %g, expected %g\n", i, c, G(&v, GL_Ci, c)[i], want);
        }
    env_close(&v);
}

/* A run keeps the register table the last run on its exec built when it
 * runs the same shader at the same stride: two shaders in turn on one
 * exec, one of them again on a grid of another stride, and a shader loaded
 * after another was freed (it may get the freed one's address), each
 * computes what it should. */
static VmShader *kept_shader(int which)
{
    Asm a;
    asm_init(&a, which ? "second" : "first");
    uint32_t P = asm_global(&a, GL_P), Nn = asm_global(&a, GL_N), Ci = asm_global(&a, GL_Ci);
    uint32_t X = which ? ASM_VT(&a, "x") : 0;   /* the registers below lie elsewhere */
    uint32_t K = asm_constf(&a, -1.5f), U = ASM_UT(&a, "u");
    uint32_t D = ASM_VT(&a, "d"), E = ASM_VT(&a, "e");
    if (which) {
        asm_op(&a, OP_MOV_T, 2, X, P);
        asm_op(&a, OP_MOV_T, 2, E, Nn);
        asm_op(&a, OP_MOV_T, 2, D, P);
        asm_op(&a, OP_SUB_T, 3, Ci, E, D);
    } else {
        asm_op(&a, OP_PROMOTE, 2, U, K);
        asm_op(&a, OP_MUL_T, 3, D, P, U);
        asm_op(&a, OP_ADD_T, 3, Ci, D, Nn);
    }
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *s = asm_load(&a, err, sizeof err);
    if (!s)
        printf("  load failed: %s\n", err);
    return s;
}

static void check_kept(Env *v, VmShader *s, int which)
{
    VmInstance *inst = vm_instance_new(s);
    CHECK(vm_run(v->e, inst, &v->g) == 0);
    vm_instance_free(inst);
    for (int i = 0; i < v->g.n; i++)
        for (int c = 0; c < 3; c++) {
            float p = G(v, GL_P, c)[i], nn = G(v, GL_N, c)[i];
            float want = which ? nn - p : p * -1.5f + nn;
            if (G(v, GL_Ci, c)[i] != want && !check_failed_++)
                printf("  shader %d stride %d lane %d comp %d: %g, expected %g\n", which,
                       v->g.stride, i, c, G(v, GL_Ci, c)[i], want);
        }
}

TEST(register_table_kept_per_shader)
{
    Env v;
    env_open(&v);
    VmShader *first = kept_shader(0), *second = kept_shader(1);
    CHECK(first && second);
    if (first && second) {
        check_kept(&v, first, 0);
        check_kept(&v, second, 1);
        check_kept(&v, first, 0);
        v.g.n = v.g.stride = 16;
        check_kept(&v, first, 0);
        v.g.n = N;
        v.g.stride = vm_pad(N);
        check_kept(&v, first, 0);
        vm_shader_free(first);
        first = NULL;
        VmShader *again = kept_shader(1);
        CHECK(again != NULL);
        if (again)
            check_kept(&v, again, 1);
        vm_shader_free(again);
    }
    vm_shader_free(first);
    vm_shader_free(second);
    env_close(&v);
}

/* A call with a plan passes the slot table its exec keeps from run to
 * run; the slots of the host's slabs are set again every run. The same
 * shader on one exec over grids whose P, N and s lie elsewhere each run
 * (and then at another stride) mixes each grid's own. */
static void check_mixed(Env *v, VmShader *s)
{
    VmInstance *inst = vm_instance_new(s);
    CHECK(vm_run(v->e, inst, &v->g) == 0);
    vm_instance_free(inst);
    for (int i = 0; i < v->g.n; i++)
        for (int c = 0; c < 3; c++) {
            float p = G(v, GL_P, c)[i], nn = G(v, GL_N, c)[i], t = G(v, GL_s, 0)[i];
            float want = (p * (1.0f - t) + nn * t) + p;
            if (G(v, GL_Ci, c)[i] != want && !check_failed_++)
                printf("  stride %d lane %d comp %d: %g, expected %g\n", v->g.stride, i, c,
                       G(v, GL_Ci, c)[i], want);
        }
}

TEST(plan_tables_follow_the_grid)
{
    Asm a;
    asm_init(&a, "planned");
    uint32_t P = asm_global(&a, GL_P), Nn = asm_global(&a, GL_N), S = asm_global(&a, GL_s);
    uint32_t Ci = asm_global(&a, GL_Ci), D = ASM_VT(&a, "d");
    asm_import(&a, "mix c(ccf)");
    asm_op(&a, OP_CALL, 5, 0, D, P, Nn, S);
    asm_op(&a, OP_ADD_T, 3, Ci, D, P);
    asm_op(&a, OP_END, 0);
    char err[256];
    VmShader *sh = asm_load(&a, err, sizeof err);
    CHECK(sh != NULL);
    if (!sh)
        return;
    Env v;
    env_open(&v);
    check_mixed(&v, sh);
    uint32_t seed = 3;
    for (int round = 0; round < 3; round++) {
        if (round == 2)
            v.g.n = v.g.stride = 16;   /* another stride: the tables are made anew */
        SlGlobal moved[] = {GL_P, GL_N, GL_s};
        for (int k = 0; k < 3; k++) {
            int nf = moved[k] == GL_s ? 1 : 3;
            float *p = vm_alloc_floats((size_t)nf * vm_pad(N));
            for (int i = 0; i < nf * vm_pad(N); i++)
                p[i] = frand(&seed, -2, 2);
            vm_free(v.g.g[moved[k]]);
            v.g.g[moved[k]] = p;
        }
        check_mixed(&v, sh);
    }
    vm_shader_free(sh);
    env_close(&v);
}

/* Mask ops right before the end, which set only the exec mask or copy it
 * into a temporary, are skipped (nobody sees them after the run): one
 * instruction fewer runs and the result is the same; a mask.get into a
 * global before the end still runs. */
TEST(dead_mask_tail_skipped)
{
    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "tail");
    uint32_t P = asm_global(&a, GL_P), Ci = asm_global(&a, GL_Ci), M = asm_global(&a, GL_v);
    uint32_t T = ASM_VF(&a, "t");
    asm_op(&a, OP_MASK_GET, 1, T);
    asm_op(&a, OP_MASK_SET, 1, M);
    asm_op(&a, OP_MOV_T, 2, Ci, P);
    asm_op(&a, OP_MASK_SET, 1, T);
    asm_op(&a, OP_MASK_OR, 1, M);
    asm_op(&a, OP_END, 0);
    uint64_t before = vm_exec_stats(v.e).insns;
    CHECK(run(&v, &a) == 0);
    CHECK(vm_exec_stats(v.e).insns - before == 5);
    for (int i = 0; i < N; i++)
        for (int c = 0; c < 3; c++) {
            float want = v.g.g[GL_v][i] != 0.0f ? G(&v, GL_P, c)[i] : SENTINEL;
            if (G(&v, GL_Ci, c)[i] != want && !check_failed_++)
                printf("  lane %d comp %d: %g, expected %g\n", i, c, G(&v, GL_Ci, c)[i], want);
        }
    Asm b;
    asm_init(&b, "kept");
    uint32_t U = asm_global(&b, GL_u), M2 = asm_global(&b, GL_v);
    asm_op(&b, OP_MASK_SET, 1, M2);
    asm_op(&b, OP_MASK_GET, 1, U);
    asm_op(&b, OP_END, 0);
    before = vm_exec_stats(v.e).insns;
    CHECK(run(&v, &b) == 0);
    CHECK(vm_exec_stats(v.e).insns - before == 3);
    for (int i = 0; i < N; i++)
        if (G(&v, GL_u, 0)[i] != (v.g.g[GL_v][i] != 0.0f ? 1.0f : 0.0f) && !check_failed_++)
            printf("  u at lane %d: %g\n", i, G(&v, GL_u, 0)[i]);
    env_close(&v);
}

/* The mask sequences of a varying if that the loader fuses into one
 * instruction (slc/emit.c's forms, under the mask v): the then and else
 * arms, the close without an else, a jump that lands inside a sequence
 * (its second instruction runs as written), and a runaway stop that falls
 * on the second or third instruction of one (counted as if unfused). */
TEST(fused_mask_sequences)
{
    for (int form = 0; form < 2; form++) {
        Env v;
        env_open(&v);
        Asm a;
        asm_init(&a, "fused");
        uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u), M = asm_global(&a, GL_v);
        uint32_t Ci = asm_global(&a, GL_Ci);
        uint32_t half = asm_constf(&a, 0.5f), one = asm_constf(&a, 1), two = asm_constf(&a, 2);
        uint32_t three = asm_constf(&a, 3);
        uint32_t saved = ASM_VF(&a, "saved"), t = ASM_VF(&a, "t"), c = ASM_VF(&a, "c");
        asm_op(&a, OP_MASK_SET, 1, M);
        asm_op(&a, OP_GT_F, 3, c, S, half);
        asm_op(&a, OP_MASK_GET, 1, saved);
        asm_op(&a, OP_MASK_AND, 1, c);
        uint32_t j1 = asm_op(&a, OP_JMP_NONE, 1, 0);
        asm_op(&a, OP_MOV_F, 2, U, one);
        asm_patch(&a, j1, 0, asm_pc(&a));
        asm_op(&a, OP_MASK_GET, 1, t);
        asm_op(&a, OP_MASK_SETANDNOT, 2, saved, c);
        if (form == 0) {
            uint32_t j2 = asm_op(&a, OP_JMP_NONE, 1, 0);
            asm_op(&a, OP_MOV_F, 2, U, two);
            asm_patch(&a, j2, 0, asm_pc(&a));
        }
        asm_op(&a, OP_MASK_OR, 1, t);
        asm_op(&a, OP_PROMOTE, 2, Ci, three);
        asm_op(&a, OP_END, 0);
        float sv[N];
        memcpy(sv, G(&v, GL_s, 0), sizeof sv);
        uint64_t before = vm_exec_stats(v.e).insns;
        CHECK(run(&v, &a) == 0);
        int on = 0, hi = 0;
        for (int i = 0; i < N; i++) {
            on += lane_on(&v, 1, i);
            hi += lane_on(&v, 1, i) && sv[i] > 0.5f;
        }
        CHECK(on > hi && hi > 0);   /* both arms run */
        CHECK(vm_exec_stats(v.e).insns - before == (form == 0 ? 13u : 11u));
        for (int i = 0; i < N; i++) {
            float want = !lane_on(&v, 1, i) ? SENTINEL : sv[i] > 0.5f ? 1.0f : form == 0 ? 2.0f : SENTINEL;
            CHECK(G(&v, GL_u, 0)[i] == want);
            CHECK(G(&v, GL_Ci, 1)[i] == (lane_on(&v, 1, i) ? 3.0f : SENTINEL));
        }
        env_close(&v);
    }

    Env v;
    env_open(&v);
    Asm a;
    asm_init(&a, "into");
    uint32_t S = asm_global(&a, GL_s), U = asm_global(&a, GL_u), T = asm_global(&a, GL_t);
    uint32_t half = asm_constf(&a, 0.5f), one = asm_constf(&a, 1);
    uint32_t saved = ASM_VF(&a, "saved"), c = ASM_VF(&a, "c");
    asm_op(&a, OP_GT_F, 3, c, S, half);
    asm_op(&a, OP_MASK_GET, 1, saved);
    uint32_t j = asm_op(&a, OP_JMP, 1, 0);
    asm_op(&a, OP_MASK_GET, 1, T);
    asm_patch(&a, j, 0, asm_pc(&a));
    asm_op(&a, OP_MASK_AND, 1, c);
    uint32_t j1 = asm_op(&a, OP_JMP_NONE, 1, 0);
    asm_op(&a, OP_MOV_F, 2, U, one);
    asm_patch(&a, j1, 0, asm_pc(&a));
    asm_op(&a, OP_MASK_SET, 1, saved);
    asm_op(&a, OP_END, 0);
    float sv[N], tv[N];
    memcpy(sv, G(&v, GL_s, 0), sizeof sv);
    memcpy(tv, G(&v, GL_t, 0), sizeof tv);
    CHECK(run(&v, &a) == 0);
    for (int i = 0; i < N; i++) {
        CHECK(G(&v, GL_t, 0)[i] == tv[i]);   /* the jump passed over the mask.get */
        CHECK(G(&v, GL_u, 0)[i] == (sv[i] > 0.5f ? 1.0f : SENTINEL));
    }
    env_close(&v);

    /* every lane stays on, so each instruction costs 1 + N/16 of the budget
     * and the stop comes after ceil(limit / cost) instructions */
    uint64_t per = 1u + (unsigned)N / 16u;
    for (uint64_t limit = 1; limit <= 8 * per; limit++) {
        env_open(&v);
        vm_exec_set_insn_limit(v.e, limit);
        asm_init(&a, "spin");
        uint32_t Sg = asm_global(&a, GL_s), low = asm_constf(&a, -100);
        uint32_t sv2 = ASM_VF(&a, "saved"), c2 = ASM_VF(&a, "c");
        uint32_t head = asm_pc(&a);
        asm_op(&a, OP_GT_F, 3, c2, Sg, low);
        asm_op(&a, OP_MASK_GET, 1, sv2);
        asm_op(&a, OP_MASK_AND, 1, c2);
        asm_op(&a, OP_JMP_NONE, 1, head);
        asm_op(&a, OP_MASK_SET, 1, sv2);
        asm_op(&a, OP_JMP, 1, head);
        asm_op(&a, OP_END, 0);
        CHECK(run(&v, &a) == -1);
        CHECK(vm_exec_stats(v.e).insns == (limit + per - 1) / per);
        env_close(&v);
    }
}

TEST(random_programs)
{
    Env v;
    env_open(&v);
    vm_exec_free(v.e);
    v.svc.print = quiet_print;
    v.e = vm_exec_new(&v.svc, &v);
    vm_exec_set_insn_limit(v.e, 400);
    int st = v.g.stride;
    uint32_t seed = 4242;
    int ran = 0, runaway = 0;
    static const char *keys[] = {"sqrt f(f)", "normalize v(v)", "rotate p(pfpp)", "random f()",
                                 "rayhittest f(pvopon)", "printf x(s*)", "mix c(ccf)"};
    for (int prog = 0; prog < 150; prog++) {
        Asm a;
        asm_init(&a, "rnd");
        uint32_t pool[24];
        int np = 0;
        pool[np++] = asm_global(&a, GL_P);
        pool[np++] = asm_global(&a, GL_s);
        pool[np++] = asm_global(&a, GL_u);
        pool[np++] = asm_global(&a, GL_Ci);
        pool[np++] = asm_constf(&a, 0.5f);
        pool[np++] = asm_constt(&a, 1, 2, 3);
        pool[np++] = asm_consts(&a, "%f %c\n");
        for (int k = 0; k < 4; k++) {
            pool[np++] = ASM_VF(&a, NULL);
            pool[np++] = ASM_UF(&a, NULL);
            pool[np++] = ASM_VT(&a, NULL);
            pool[np++] = ASM_UT(&a, NULL);
        }
        pool[np++] = asm_reg(&a, SLT_STRING, SLS_UNIFORM, NULL);
        for (int k = 0; k < 7; k++)
            asm_import(&a, keys[k]);
        uint32_t starts[40];
        int ninsn = 4 + (int)(rng(&seed) % 30);
        for (int k = 0; k < ninsn; k++) {
            uint32_t w[16];
            int len;
            do {
                VmOpcode op = (VmOpcode)(rng(&seed) % (OP_COUNT - 1));
                len = random_insn(w, op, keys, 7, pool, np, &seed);
            } while (!insn_valid(&a, w, len));
            starts[k] = asm_pc(&a);
            for (int q = 0; q < len; q++)
                SL_PUSH(a.code, w[q]);
        }
        starts[ninsn] = asm_pc(&a);
        asm_op(&a, OP_END, 0);
        for (int k = 0; k < ninsn; k++) {
            uint32_t pc = starts[k];
            const char *fmt = vm_opcode_format((VmOpcode)VM_INSN_OP(a.code.data[pc]));
            for (int q = 0; fmt[q] && fmt[q] != '*'; q++)
                if (fmt[q] == 'L')
                    a.code.data[pc + 1 + q] = starts[rng(&seed) % (uint32_t)(ninsn + 1)];
        }
        char err[256];
        VmShader *sh = asm_load(&a, err, sizeof err);
        CHECK(sh != NULL);
        if (!sh) {
            printf("  %s\n", err);
            continue;
        }
        VmInstance *inst = vm_instance_new(sh);
        int rc = vm_run(v.e, inst, &v.g);
        ran += rc == 0;
        runaway += rc == -1;
        vm_instance_free(inst);
        vm_shader_free(sh);
        for (int i = N; i < st; i++)
            CHECK(G(&v, GL_u, 0)[i] == SENTINEL && G(&v, GL_Ci, 2)[i] == SENTINEL);
    }
    CHECK(ran > 30 && runaway > 10);
    env_close(&v);
}

/* ---- component views --------------------------------------------------- */

/* Loads program a twice, with component views (the default) and with
 * SL_VM_VIEWS=0, runs each once over a fresh grid, and compares every
 * global slab bit for bit; insns gets the two runs' instruction counts.
 * 1 when both loaded and agree. */
static int views_agree(Asm *a, uint64_t insns[2], int *rcs)
{
    SloShader *slo = asm_finish(a);
    unsigned char *buf;
    size_t len;
    slo_write_mem(slo, &buf, &len);
    slo_free(slo);
    float *out[2] = {NULL, NULL};
    size_t total = 0;
    int ok = 1;
    for (int pass = 0; pass < 2; pass++) {
        if (pass)
            setenv("SL_VM_VIEWS", "0", 1);
        char err[256];
        SloShader *r = slo_read_mem(buf, len, "views.slo", err, sizeof err);
        VmShader *sh = r ? vm_shader_from_slo(r, err, sizeof err) : NULL;
        unsetenv("SL_VM_VIEWS");
        if (!sh) {
            printf("  load failed: %s\n", err);
            ok = 0;
            break;
        }
        Env v;
        env_open(&v);
        vm_exec_free(v.e);
        v.svc.print = quiet_print;
        v.e = vm_exec_new(&v.svc, &v);
        vm_exec_set_insn_limit(v.e, 20000);
        VmInstance *inst = vm_instance_new(sh);
        rcs[pass] = vm_run(v.e, inst, &v.g);
        insns[pass] = vm_exec_stats(v.e).insns;
        int st = v.g.stride;
        total = 0;
        for (int g = 0; g < GL_COUNT; g++)
            total += (size_t)sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)g))) * st;
        out[pass] = sl_malloc(total * sizeof(float));
        size_t at = 0;
        for (int g = 0; g < GL_COUNT; g++) {
            size_t nf = (size_t)sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)g))) * st;
            memcpy(out[pass] + at, v.g.g[g], nf * sizeof(float));
            at += nf;
        }
        vm_instance_free(inst);
        vm_shader_free(sh);
        env_close(&v);
    }
    /* a runaway stop falls where the budget runs out, which a comp stepped
     * over no longer spends: such runs are not compared */
    if (ok && rcs[0] != -1 && rcs[1] != -1)
        ok = rcs[0] == rcs[1] && memcmp(out[0], out[1], total * sizeof(float)) == 0;
    sl_free(out[0]);
    sl_free(out[1]);
    sl_free(buf);
    return ok;
}

/* Luminance into u from three comps of P, each read once by a mul (views),
 * then u += N.x through a comp whose source is written before its reader
 * (a copy); u = 0.3 P.x + 0.59 P.y + 0.11 P.z + N.x, N.x = 0.3. */
static void luminance_program(Asm *a, const char *name)
{
    asm_init(a, name);
    uint32_t P = asm_global(a, GL_P), U = asm_global(a, GL_u), Nn = asm_global(a, GL_N);
    uint32_t T = ASM_VF(a, NULL), A = ASM_VF(a, NULL), B = ASM_VF(a, NULL);
    uint32_t k3 = asm_constf(a, 0.3f), k5 = asm_constf(a, 0.59f), k1 = asm_constf(a, 0.11f);
    asm_op(a, OP_MOV_F, 2, B, k1);   /* (a run that starts at a comp copies it) */
    asm_op(a, OP_COMP, 3, T, P, 0);
    asm_op(a, OP_MUL_F, 3, A, k3, T);
    asm_op(a, OP_COMP, 3, T, P, 1);
    asm_op(a, OP_MUL_F, 3, B, k5, T);
    asm_op(a, OP_ADD_F, 3, A, A, B);
    asm_op(a, OP_COMP, 3, T, P, 2);
    asm_op(a, OP_MUL_F, 3, T, k1, T);
    asm_op(a, OP_ADD_F, 3, U, A, T);
    asm_op(a, OP_COMP, 3, B, Nn, 0);
    asm_op(a, OP_SETCOMP, 3, Nn, 0, k3);
    asm_op(a, OP_ADD_F, 3, U, U, B);
    asm_op(a, OP_MOV_F, 2, B, k5);
    asm_op(a, OP_END, 0);
}

/* A comp whose value dies in its straight run is read in place (fewer
 * instructions, the same bits); one whose source is written before its
 * reader, or whose reader is a call, still copies; and random programs
 * dense in comps, mask changes, jumps and calls give every global the same
 * bits with views and without. */
TEST(component_views)
{
    uint64_t insns[2];
    int rcs[2];
    /* luminance: three comps of a colour, each read once by a mul */
    Asm a;
    luminance_program(&a, "lum");
    CHECK(views_agree(&a, insns, rcs) && rcs[0] == 0);
    CHECK(insns[0] + 3 == insns[1]);   /* the three comps of the luminance, not the fourth */
    {
        Env v;
        env_open(&v);
        int st = v.g.stride;
        float want[N];
        for (int i = 0; i < N; i++) {
            const float *p = v.g.g[GL_P];
            float l = 0.3f * p[i] + 0.59f * p[st + i];
            want[i] = l + 0.11f * p[2 * st + i] + v.g.g[GL_N][i];
        }
        luminance_program(&a, "lum2");
        CHECK(run(&v, &a) == 0);
        int bad = 0;
        for (int i = 0; i < N; i++)
            bad += G(&v, GL_u, 0)[i] != want[i] || G(&v, GL_N, 0)[i] != 0.3f;
        CHECK(bad == 0);
        env_close(&v);
    }
    /* a call that reads T as its last argument keeps the copy */
    asm_init(&a, "callarg");
    uint32_t P = asm_global(&a, GL_P), U = asm_global(&a, GL_u);
    uint32_t Ci = asm_global(&a, GL_Ci), Cs = asm_global(&a, GL_Cs);
    uint32_t T = ASM_VF(&a, NULL);
    uint32_t k3 = asm_constf(&a, 0.3f);
    asm_import(&a, "mix c(ccf)");
    asm_op(&a, OP_MOV_F, 2, U, k3);
    asm_op(&a, OP_COMP, 3, T, P, 1);
    asm_op(&a, OP_CALL, 5, 0, Ci, Cs, P, T);
    asm_op(&a, OP_MUL_F, 3, U, T, T);
    asm_op(&a, OP_MOV_F, 2, T, k3);
    asm_op(&a, OP_END, 0);
    CHECK(views_agree(&a, insns, rcs) && rcs[0] == 0 && insns[0] == insns[1]);
    /* a comp where a parameter's code ends, and a jump lands too: the
     * parameter's run stops there and the body runs once */
    {
        asm_init(&a, "stop");
        P = asm_global(&a, GL_P), U = asm_global(&a, GL_u);
        T = ASM_VF(&a, NULL);
        uint32_t pr = ASM_UF(&a, "p");
        k3 = asm_constf(&a, 0.3f);
        asm_op(&a, OP_MOV_F, 2, pr, k3);
        asm_op(&a, OP_ADD_F, 3, pr, pr, k3);   /* two instructions: not folded */
        uint32_t body = asm_pc(&a);
        asm_param(&a, "p", pr, 0, body);
        a.body_pc = body;
        asm_op(&a, OP_COMP, 3, T, P, 0);
        asm_op(&a, OP_ADD_F, 3, U, U, T);
        asm_op(&a, OP_MOV_F, 2, T, k3);
        asm_op(&a, OP_JMP_NONE, 1, body);
        asm_op(&a, OP_END, 0);
        Env v;
        env_open(&v);
        float want[N];
        for (int i = 0; i < N; i++)
            want[i] = SENTINEL + G(&v, GL_P, 0)[i];
        CHECK(run(&v, &a) == 0);
        int wrong = 0;
        for (int i = 0; i < N; i++)
            wrong += G(&v, GL_u, 0)[i] != want[i];
        CHECK(wrong == 0);
        env_close(&v);
    }
    /* random programs */
    static const VmOpcode ops[] = {OP_COMP, OP_COMP, OP_COMP, OP_COMP, OP_ADD_F, OP_MUL_F,
                                   OP_SUB_F, OP_MOV_F, OP_MOV_T, OP_SETCOMP, OP_ADD_T, OP_MUL_TF,
                                   OP_DOT, OP_NEG_F, OP_MASK_GET, OP_MASK_SET, OP_MASK_AND,
                                   OP_MASK_ADDTO, OP_JMP, OP_JMP_NONE, OP_JMP_IF, OP_CALL};
    static const char *keys[] = {"sqrt f(f)", "mix c(ccf)", "normalize v(v)"};
    uint32_t seed = 977;
    int elided = 0, bad = 0, compared = 0;
    for (int prog = 0; prog < 300; prog++) {
        asm_init(&a, "views");
        uint32_t pool[20];
        int np = 0;
        pool[np++] = asm_global(&a, GL_P);
        pool[np++] = asm_global(&a, GL_N);
        pool[np++] = asm_global(&a, GL_s);
        pool[np++] = asm_global(&a, GL_u);
        pool[np++] = asm_global(&a, GL_Ci);
        pool[np++] = asm_global(&a, GL_v);
        pool[np++] = asm_constf(&a, 0.5f);
        for (int k = 0; k < 3; k++) {
            pool[np++] = ASM_VF(&a, NULL);
            pool[np++] = ASM_VT(&a, NULL);
        }
        pool[np++] = ASM_UF(&a, NULL);
        for (int k = 0; k < 3; k++)
            asm_import(&a, keys[k]);
        uint32_t starts[48];
        int ninsn = 6 + (int)(rng(&seed) % 30);
        for (int k = 0; k < ninsn; k++) {
            uint32_t w[16];
            int len;
            do {
                VmOpcode op = ops[rng(&seed) % (sizeof ops / sizeof *ops)];
                len = random_insn(w, op, keys, 3, pool, np, &seed);
            } while (!insn_valid(&a, w, len));
            starts[k] = asm_pc(&a);
            for (int q = 0; q < len; q++)
                SL_PUSH(a.code, w[q]);
            /* most comps into a local float get readers, perhaps a write of
             * their source between them, then a write of the local */
            uint32_t t = w[1], x = w[2];
            int local_t = t == pool[7] || t == pool[9] || t == pool[11];
            if (VM_INSN_OP(w[0]) == OP_COMP && local_t && k + 4 < ninsn) {
                uint32_t d = pool[7 + 2 * (rng(&seed) % 3)], e = pool[3];
                starts[++k] = asm_pc(&a);
                asm_op(&a, OP_ADD_F, 3, d == t ? e : d, t, pool[rng(&seed) % 2 ? 6 : 2]);
                starts[++k] = asm_pc(&a);
                uint32_t pick = rng(&seed) % 4;
                if (pick == 0)
                    asm_op(&a, OP_SETCOMP, 3, x, rng(&seed) % 3, pool[6]);
                else if (pick == 1)   /* a call that reads T (its last argument) */
                    asm_op(&a, OP_CALL, 5, 1, pool[8 + 2 * (rng(&seed) % 3)], pool[8], pool[10], t);
                else
                    asm_op(&a, OP_NEG_F, 2, e, pool[2]);
                starts[++k] = asm_pc(&a);
                asm_op(&a, OP_MUL_F, 3, e, t, t);
                starts[++k] = asm_pc(&a);
                asm_op(&a, OP_MOV_F, 2, t, pool[rng(&seed) % 2 ? 6 : 2]);
            }
        }
        starts[ninsn] = asm_pc(&a);
        for (int q = 7; q <= 11; q += 2)   /* the locals reach the globals */
            asm_op(&a, OP_ADD_F, 3, pool[3], pool[3], pool[q]);
        asm_op(&a, OP_ADD_T, 3, pool[4], pool[8], pool[10]);
        asm_op(&a, OP_ADD_T, 3, pool[4], pool[4], pool[12]);
        asm_op(&a, OP_END, 0);
        for (int k = 0; k < ninsn; k++) {
            uint32_t pc = starts[k];
            const char *fmt = vm_opcode_format((VmOpcode)VM_INSN_OP(a.code.data[pc]));
            for (int q = 0; fmt[q] && fmt[q] != '*'; q++)
                if (fmt[q] == 'L')   /* forward: every program ends */
                    a.code.data[pc + 1 + q] = starts[k + 1 + (int)(rng(&seed) % (uint32_t)(ninsn - k))];
        }
        if (!views_agree(&a, insns, rcs)) {
            if (bad++ < 3)
                printf("  program %d: the runs with and without views differ\n", prog);
            continue;
        }
        elided += insns[0] < insns[1] && rcs[0] == 0;
        compared += rcs[0] == 0 && rcs[1] == 0;
    }
    CHECK(bad == 0);
    CHECK(compared == 300);
    CHECK(elided > 30);   /* the views were taken, in many programs */
}

TEST(load_errors)
{
    char err[256];
    CHECK(vm_shader_load("/nonexistent/x.slo", err, sizeof err) == NULL);
    CHECK(strstr(err, "x.slo: cannot open") != NULL);
    Asm a;
    asm_init(&a, "bad");
    asm_op(&a, OP_JMP, 1, 999u);
    asm_op(&a, OP_END, 0);
    CHECK(asm_load(&a, err, sizeof err) == NULL);
    CHECK_STR(err, "bad.slo: code word 0: jump target 999 out of range");
}

/* random() seeds from its call's ordinal among the random calls, not from
 * its code address: code added before it (as another compiler version or
 * optimisation level would) leaves the values alone, so golden images stay
 * put. A second random call gets other values. */
TEST(random_seed_survives_code_layout)
{
    float first[N], second[N];
    for (int variant = 0; variant < 2; variant++) {
        Env v;
        env_open(&v);
        Asm a;
        asm_init(&a, "seed");
        uint32_t U = asm_global(&a, GL_u), Ci = asm_global(&a, GL_Ci);
        uint32_t rnd = asm_import(&a, "random f()"), nz = asm_import(&a, "sqrt f(f)");
        uint32_t x = ASM_VF(&a, "x"), two = asm_constf(&a, 2);
        if (variant == 1) {
            asm_op(&a, OP_NOP, 0);
            asm_op(&a, OP_CALL, 3, nz, x, two);     /* a pure call before it */
        }
        asm_op(&a, OP_CALL, 2, rnd, U);
        asm_op(&a, OP_CALL, 2, rnd, x);
        asm_op(&a, OP_PROMOTE, 2, Ci, x);
        asm_op(&a, OP_END, 0);
        CHECK(run(&v, &a) == 0);
        for (int i = 0; i < N; i++) {
            float u = G(&v, GL_u, 0)[i];
            if (variant == 0)
                first[i] = u, second[i] = G(&v, GL_Ci, 0)[i];
            else
                CHECK(u == first[i] && G(&v, GL_Ci, 0)[i] == second[i]);
            CHECK(first[i] != second[i]);
        }
        env_close(&v);
    }
}

/* ---- lane plans -------------------------------------------------------- */

/* A call of a kernel of one lane body goes to its lane function from the
 * site's plan made at load: every such row, with varying arguments, a
 * uniform first argument (broadcast) and only uniform ones (a call of one
 * lane), all lanes on and under a mask, leaves in its result and output
 * arguments the bits its kernel leaves when called with a VmCall over the
 * same slabs. */
static void plan_case(int row, const SlSignature *sig, int form, int masked, int *covered)
{
    static const SlGlobal fin[] = {GL_s, GL_t, GL_du}, tin[] = {GL_P, GL_N, GL_I};
    static const SlGlobal fout[] = {GL_u, GL_dv}, tout[] = {GL_Ci, GL_Oi};
    int nf_in = 0, nt_in = 0, nf_out = 0, nt_out = 0;
    SlGlobal gl[17];          /* operand 0 the result, 1 + i argument i */
    int isout[17] = {1}, nf[17];
    int nops = 1 + sig->nargs;
    for (int k = 0; k < nops; k++) {
        SlType t = k == 0 ? sig->ret : sig->args[k - 1];
        nf[k] = t == SLT_VOID ? 0 : sl_kind_floats(sl_type_kind(t));
        if (k > 0)
            isout[k] = sig->is_output[k - 1];
        if ((nf[k] != 1 && nf[k] != 3 && !(k == 0 && nf[k] == 0)) ||
            (nf[k] == 1 && (isout[k] ? nf_out == 2 : nf_in == 3)) ||
            (nf[k] == 3 && (isout[k] ? nt_out == 2 : nt_in == 3)))
            return;
        if (nf[k])
            gl[k] = nf[k] == 1 ? (isout[k] ? fout[nf_out++] : fin[nf_in++])
                               : (isout[k] ? tout[nt_out++] : tin[nt_in++]);
    }
    if (form == 2 && (nf_out + nt_out > (nf[0] != 0) || nf[0] == 0 ||
                      !(sl_builtins[row].flags & BF_PURE)))
        return;
    Env v;
    env_open(&v);
    int st = v.g.stride;
    Asm a;
    asm_init(&a, "plan");
    char key[64];
    sl_builtin_key(row, key, sizeof key);
    uint32_t imp = asm_import(&a, key), ops[17];
    const float uf = 0.7f, ut[3] = {0.3f, -0.5f, 0.8f};
    int first_in = 0;
    for (int k = 1; k < nops && !first_in; k++)
        if (!isout[k])
            first_in = k;
    for (int k = 0; k < nops; k++) {
        int uni = !isout[k] && (form == 2 || (form == 1 && k == first_in));
        if (k == 0 && form == 2)
            ops[k] = nf[0] == 1 ? ASM_UF(&a, "r") : ASM_UT(&a, "r");
        else if (k == 0 && nf[0] == 0)
            ops[k] = VM_NO_REG;
        else if (uni)
            ops[k] = nf[k] == 1 ? asm_constf(&a, uf) : asm_constt(&a, ut[0], ut[1], ut[2]);
        else
            ops[k] = asm_global(&a, gl[k]);
    }
    if (masked)
        asm_op(&a, OP_MASK_SET, 1, asm_global(&a, GL_v));
    uint32_t pc = asm_pc(&a);
    SL_PUSH(a.code, VM_INSN(OP_CALL, 1 + nops));
    SL_PUSH(a.code, imp);
    for (int k = 0; k < nops; k++)
        SL_PUSH(a.code, ops[k]);
    (void)pc;
    if (form == 2)
        asm_op(&a, nf[0] == 1 ? OP_MOV_F : OP_MOV_T, 2, asm_global(&a, gl[0]), ops[0]);
    asm_op(&a, OP_END, 0);
    /* the reference: the kernel through a VmCall over copies of the slabs */
    float *copy[17], *one[17];
    VmSlab slabs[16], res;
    for (int k = 0; k < nops; k++) {
        copy[k] = one[k] = NULL;
        if (!nf[k])
            continue;
        copy[k] = vm_alloc_floats((size_t)nf[k] * st);
        int uni = !isout[k] && (form == 2 || (form == 1 && k == first_in));
        for (int c = 0; c < nf[k]; c++)
            for (int i = 0; i < st; i++)
                copy[k][c * st + i] = uni ? (nf[k] == 1 ? uf : ut[c]) : G(&v, gl[k], c)[i];
        one[k] = vm_alloc_floats(16);
        for (int c = 0; c < nf[k]; c++)
            one[k][c] = uni ? (nf[k] == 1 ? uf : ut[c]) : 0.0f;
        VmSlab sl = {form == 2 ? one[k] : copy[k], form == 2 ? 1 : st, form != 2, nf[k], NULL};
        if (k == 0)
            res = sl;
        else
            slabs[k - 1] = sl;
    }
    if (!nf[0])
        res = (VmSlab){NULL, 0, 0, 0, NULL};
    int32_t *mask = (int32_t *)vm_alloc_floats((size_t)st);
    for (int i = 0; i < st; i++)
        mask[i] = i < N && lane_on(&v, masked, i) ? -1 : 0;
    static const int32_t on1 = -1;
    float *scratch = vm_alloc_floats((size_t)VM_KERNEL_SCRATCH * st);
    int warned = 0;
    VmCall c = {.n = form == 2 ? 1 : N, .stride = form == 2 ? 1 : st,
                .mask = form == 2 ? &on1 : mask, .all_on = form == 2 || !masked, .res = res,
                .args = slabs, .nargs = sig->nargs, .row = row, .warned = &warned, .grid = &v.g,
                .svc = &v.svc, .host = &v, .scratch = scratch};
    vm_kernels[row](&c);
    CHECK(run(&v, &a) == 0);
    for (int k = 0; k < nops; k++) {
        if (!nf[k] || !isout[k])
            continue;
        for (int cc = 0; cc < nf[k]; cc++)
            for (int i = 0; i < N; i++) {
                float want = form == 2 ? (lane_on(&v, masked, i) ? one[k][cc] : copy[k][cc * st + i])
                                       : copy[k][cc * st + i];
                float got = G(&v, gl[k], cc)[i];
                if (memcmp(&want, &got, sizeof got) != 0 && !check_failed_++)
                    printf("  %s form %d masked %d operand %d comp %d lane %d: %g, expected %g\n",
                           key, form, masked, k, cc, i, got, want);
            }
    }
    ++*covered;
    for (int k = 0; k < nops; k++) {
        vm_free(copy[k]);
        vm_free(one[k]);
    }
    vm_free(mask);
    vm_free(scratch);
    env_close(&v);
}

TEST(lane_plans)
{
    int covered = 0, rows = 0;
    for (int row = 0; row < vm_kernel_count; row++) {
        SlSignature sig;
        if (!vm_kernel_lanes[row] || sl_builtin_signature(row, &sig) != 0 || sig.variadic)
            continue;
        rows++;
        for (int form = 0; form < 3; form++)
            for (int masked = 0; masked < 2; masked++)
                plan_case(row, &sig, form, masked, &covered);
    }
    CHECK(rows >= 60);
    CHECK(covered >= 4 * rows);
    CHECK(!vm_kernel_lanes[sl_builtin_find_key("diffuse c(n)")]);
}

int main(void)
{
    long before = sl_alloc_count();
    RUN(float_binary_ops);
    RUN(float_unary_ops_and_mov);
    RUN(triple_ops);
    RUN(neg_triple);
    RUN(in_place_cross_and_add);
    RUN(component_ops);
    RUN(string_and_matrix_moves);
    RUN(uniform_jumps);
    RUN(if_else_mask_pattern);
    RUN(loop_break_continue_pattern);
    RUN(return_mask_pattern);
    RUN(mask_ops_exact);
    RUN(parameter_defaults);
    RUN(parameter_overrides);
    RUN(globals_binding);
    RUN(runaway_loop);
    RUN(runaway_default_limit);
    RUN(stats_and_empty_grid);
    RUN(bad_grids);
    RUN(whole_triple_passes);
    RUN(block_reuse_reads_zero);
    RUN(register_table_kept_per_shader);
    RUN(plan_tables_follow_the_grid);
    RUN(dead_mask_tail_skipped);
    RUN(fused_mask_sequences);
    RUN(random_programs);
    RUN(random_seed_survives_code_layout);
    RUN(load_errors);
    RUN(lane_plans);
    RUN(component_views);
    if (sl_alloc_count() != before) {
        printf("FAIL no_leaks (%ld allocations left)\n", sl_alloc_count() - before);
        return 1;
    }
    CHECK_EXIT();
}
