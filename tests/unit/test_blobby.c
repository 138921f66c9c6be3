/* test_blobby.c: RiBlobby's field against its closed form (the leaf kernel
 * (1 - r^2)^3 and the operators), the program's errors, and the mesh of an
 * isolated blob against the sphere it must be: radius 1/2, watertight,
 * volume 4/3 pi r^3, normals outward; the field by bins against the field
 * by every item, and the bins of a large blob holding only nearby leaves. */
#include <stdlib.h>
#include "check.h"
#include "../../render/blobby.h"

static const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

static int compile(Blobby *b, int nleaf, const int *code, int ncode, const float *f, int nf,
                   char *err)
{
    return blobby_compile(b, nleaf, code, ncode, f, nf, 0, err, 256);
}

TEST(leaf_fields_follow_the_kernel)
{
    Blobby b;
    char err[256];
    int code[] = {1001, 0};
    CHECK(compile(&b, 1, code, 2, identity, 16, err) == 0);
    float o[3] = {0, 0, 0}, half[3] = {0.5f, 0, 0}, far[3] = {0, 1.0f, 0}, mid[3] = {0, 0, 0.3f};
    CHECK_NEAR(blobby_field(&b, o, NULL), 1, 1e-6);
    CHECK_NEAR(blobby_field(&b, half, NULL), BLOBBY_THRESHOLD, 1e-6);
    CHECK_NEAR(blobby_field(&b, far, NULL), 0, 0);
    CHECK_NEAR(blobby_field(&b, mid, NULL), pow(1 - 0.09, 3), 1e-6);
    blobby_free(&b);
    /* a segment from (0,0,0) to (2,0,0) of radius 0.5: the kernel of the
     * distance to the axis over the radius */
    float seg[23] = {0, 0, 0, 2, 0, 0, 0.5f};
    memcpy(seg + 7, identity, sizeof identity);
    int scode[] = {1002, 0};
    CHECK(compile(&b, 1, scode, 2, seg, 23, err) == 0);
    float side[3] = {1.3f, 0.25f, 0}, end[3] = {2.25f, 0, 0}, beyond[3] = {1, 0.5f, 0};
    CHECK_NEAR(blobby_field(&b, side, NULL), BLOBBY_THRESHOLD, 1e-6);
    CHECK_NEAR(blobby_field(&b, end, NULL), BLOBBY_THRESHOLD, 1e-6);
    CHECK_NEAR(blobby_field(&b, beyond, NULL), 0, 0);
    blobby_free(&b);
}

/* Two unit blobs one apart, combined by each operator: the value at a
 * point where the first reads a and the second c. */
TEST(operators_combine_earlier_items)
{
    float f[33];
    memcpy(f, identity, sizeof identity);
    memcpy(f + 16, identity, sizeof identity);
    f[16 + 12] = 1.0f;           /* the second blob at x = 1 */
    f[32] = 0.25f;
    float p[3] = {0.3f, 0, 0};
    double a = pow(1 - 0.09, 3), c = pow(1 - 0.49, 3);
    struct { int code[8]; int n; int nleaf; double want; } cases[] = {
        {{1001, 0, 1001, 16, 0, 2, 0, 1}, 8, 2, a + c},
        {{1001, 0, 1001, 16, 1, 2, 0, 1}, 8, 2, a * c},
        {{1001, 0, 1001, 16, 2, 2, 0, 1}, 8, 2, a > c ? a : c},
        {{1001, 0, 1001, 16, 3, 2, 0, 1}, 8, 2, a < c ? a : c},
        {{1001, 0, 1001, 16, 4, 0, 1}, 7, 2, a - c},
        {{1001, 0, 1001, 16, 5, 0, 1}, 7, 2, a / c},
        {{1001, 0, 6, 0}, 4, 1, -a},
        {{1001, 0, 7, 0}, 4, 1, a},
        {{1000, 32, 1001, 0, 0, 2, 0, 1}, 8, 2, 0.25 + a},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        Blobby b;
        char err[256];
        CHECK(compile(&b, cases[i].nleaf, cases[i].code, cases[i].n, f, 33, err) == 0);
        if (b.items)
            CHECK_NEAR(blobby_field(&b, p, NULL), cases[i].want, 1e-5);
        blobby_free(&b);
    }
    /* an operator of an operator: (a + c) - a */
    int nested[] = {1001, 0, 1001, 16, 0, 2, 0, 1, 4, 2, 0};
    Blobby b;
    char err[256];
    CHECK(compile(&b, 2, nested, 11, f, 33, err) == 0);
    float leaves[2];
    CHECK_NEAR(blobby_field(&b, p, leaves), c, 1e-5);
    CHECK_NEAR(leaves[0], a, 1e-6);
    CHECK_NEAR(leaves[1], c, 1e-6);
    blobby_free(&b);
}

/* Fields the renderer cannot evaluate (a repelling plane's depth map, a
 * plugin field, AIR's dynamic blob op 9000 with its counted values) are
 * leaves that read 0, flagged for a warning; the rest of the program stands. */
TEST(unsupported_leaves_read_zero)
{
    Blobby b;
    char err[256];
    int code[] = {1001, 0, 9000, 3, 7, 8, 9, 0, 2, 0, 1};
    CHECK(compile(&b, 2, code, 11, identity, 16, err) == 0);
    CHECK(b.unsupported == 2 && b.nleaf == 2);
    float o[3] = {0, 0, 0};
    if (b.items)
        CHECK_NEAR(blobby_field(&b, o, NULL), 1, 1e-6);
    blobby_free(&b);
}

TEST(bad_programs_are_refused_with_the_reason)
{
    float sing[16] = {0};
    struct { int code[6]; int n; int nleaf; const float *f; int nf; const char *why; } cases[] = {
        {{1001, 0}, 2, 2, identity, 16, "nleaf is 2 but the code has 1 leaf"},
        {{1001, 4}, 2, 1, identity, 16, "float index 4 needs 16 floats"},
        {{42}, 1, 0, identity, 16, "unknown opcode 42"},
        {{1001, 0, 0, 2, 0, 3}, 6, 1, identity, 16, "operand 3 is not an earlier item"},
        {{1001, 0, 0, 5, 0}, 5, 1, identity, 16, "opcode 0 needs 6 more values"},
        {{1001}, 1, 1, identity, 16, "opcode 1001 needs 1 more value"},
        {{1001, 0}, 2, 1, sing, 16, "singular"},
        {{0}, 0, 0, identity, 16, "the code has no item"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        Blobby b;
        char err[256] = "";
        int rc = compile(&b, cases[i].nleaf, cases[i].code, cases[i].n, cases[i].f, cases[i].nf, err);
        if (rc != -1 || !strstr(err, cases[i].why)) {
            if (!check_failed_++)
                printf("  case %zu: rc %d, '%s', expected '%s'\n", i, rc, err, cases[i].why);
        }
    }
}

/* The mesh of one unit blob: every vertex at radius 1/2 within the
 * linear-interpolation error of a cell of side 2/res (well under 1% of the
 * radius at res 64), watertight (each edge in exactly two triangles), its
 * volume 4/3 pi (1/2)^3 within 1%, normals unit and outward. */
typedef struct { float a[3], b[3]; int n; } Edge;

static int same(const float *a, const float *b)
{
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

static int before(const float *a, const float *b)
{
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k];
    return 0;
}

static int edge_cmp(const void *x, const void *y)
{
    const Edge *e = x, *f = y;
    if (!same(e->a, f->a))
        return before(e->a, f->a) ? -1 : 1;
    if (!same(e->b, f->b))
        return before(e->b, f->b) ? -1 : 1;
    return 0;
}

TEST(an_isolated_blob_is_a_watertight_sphere_of_radius_half)
{
    Blobby b;
    char err[256];
    int code[] = {1001, 0};
    CHECK(compile(&b, 1, code, 2, identity, 16, err) == 0);
    BlobbyMesh m;
    blobby_polygonize(&b, 64, 1, &m);
    CHECK(m.ntris > 1000);
    double vol = 0, worst = 0;
    int inward = 0, unit = 1, weights = 1;
    Edge *edges = malloc(sizeof *edges * (size_t)m.ntris * 3);
    for (int t = 0; t < m.ntris; t++) {
        const float *P = m.P + 9 * t;
        for (int v = 0; v < 3; v++) {
            const float *p = P + 3 * v, *n = m.N + 9 * t + 3 * v;
            double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
            worst = fmax(worst, fabs(r - 0.5));
            inward += n[0] * p[0] + n[1] * p[1] + n[2] * p[2] <= 0;
            unit &= fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1) < 1e-4;
            weights &= fabs(m.w[3 * t + v] - 1) < 1e-6;
            const float *q = P + 3 * ((v + 1) % 3);
            Edge *e = &edges[3 * t + v];
            memcpy(e->a, before(p, q) ? p : q, sizeof e->a);
            memcpy(e->b, before(p, q) ? q : p, sizeof e->b);
        }
        /* the signed volume of the tetrahedron (origin, a, b, c) */
        const float *a = P, *c1 = P + 3, *c2 = P + 6;
        vol += (a[0] * (c1[1] * c2[2] - c1[2] * c2[1]) - a[1] * (c1[0] * c2[2] - c1[2] * c2[0]) +
                a[2] * (c1[0] * c2[1] - c1[1] * c2[0])) / 6.0;
    }
    CHECK(worst < 0.005);
    CHECK(inward == 0);
    CHECK(unit && weights);
    CHECK_NEAR(vol, 4.0 / 3.0 * M_PI * 0.125, 0.01 * 4.0 / 3.0 * M_PI * 0.125);
    qsort(edges, (size_t)m.ntris * 3, sizeof *edges, edge_cmp);
    int open = 0;
    for (int i = 0; i < m.ntris * 3;) {
        int j = i;
        while (j < m.ntris * 3 && edge_cmp(&edges[i], &edges[j]) == 0)
            j++;
        open += j - i != 2;
        i = j;
    }
    CHECK(open == 0);
    free(edges);
    blobby_mesh_free(&m);
    blobby_free(&b);
}

static unsigned rng_state = 12345u;

static float rnd(float lo, float hi)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (float)(rng_state >> 8) / 16777216.0f;
}

/* Leaves spread at random, sheared, under every operator and a constant:
 * the field of a point's bin is the field of every item, at random points
 * and on the corners of every leaf's box (the bins' edges). */
TEST(the_field_by_bins_is_the_field_of_every_item)
{
    enum { NL = 300 };
    static float f[NL * 16 + 1];
    static int code[2 * NL + 2 + 2 + 151 + 2 + 151 + 40];
    int n = 0;
    for (int i = 0; i < NL; i++) {
        float *m = f + 16 * i;
        memset(m, 0, sizeof(float) * 16);
        m[0] = rnd(0.3f, 1.5f);
        m[5] = rnd(0.3f, 1.5f);
        m[10] = rnd(0.3f, 1.5f);
        m[1] = rnd(-0.3f, 0.3f);
        m[12] = rnd(0, 10);
        m[13] = rnd(0, 10);
        m[14] = rnd(0, 10);
        m[15] = 1;
        code[n++] = 1001;
        code[n++] = 16 * i;
    }
    f[16 * NL] = -0.1f;
    code[n++] = 1000;            /* item 300 */
    code[n++] = 16 * NL;
    code[n++] = 0;               /* 301: leaves 0..149 and the constant */
    code[n++] = 151;
    for (int i = 0; i < 150; i++)
        code[n++] = i;
    code[n++] = 300;
    code[n++] = 0;               /* 302: leaves 150..299 */
    code[n++] = 150;
    for (int i = 150; i < 300; i++)
        code[n++] = i;
    int tail[] = {1, 2, 301, 302,           /* 303 */
                  2, 3, 301, 302, 303,      /* 304 */
                  6, 304,                   /* 305 */
                  4, 301, 305,              /* 306 */
                  5, 306, 301,              /* 307 */
                  3, 2, 307, 306,           /* 308 */
                  0, 3, 308, 303, 300};     /* 309 */
    memcpy(code + n, tail, sizeof tail);
    n += (int)(sizeof tail / sizeof tail[0]);
    Blobby b;
    char err[256];
    CHECK(compile(&b, NL + 1, code, n, f, NL * 16 + 1, err) == 0);
    if (!b.items)
        return;
    CHECK(b.bin_n[0] * b.bin_n[1] * b.bin_n[2] > 1);
    static float la[NL + 1], lb[NL + 1];
    int differ = 0, inside = 0;
    for (int t = 0; t < 20000 + 2 * NL; t++) {
        float p[3];
        for (int k = 0; k < 3; k++)
            p[k] = t < 20000 ? rnd(-1, 11)
                   : t % 2 ? b.items[(t - 20000) / 2].bmax[k] : b.items[(t - 20000) / 2].bmin[k];
        float x = blobby_field(&b, p, la), y = blobby_field_every(&b, p, lb);
        differ += x != y || memcmp(la, lb, sizeof la) != 0;
        inside += x != blobby_field_every(&b, (float[3]){-50, -50, -50}, NULL);
    }
    CHECK(differ == 0);
    CHECK(inside > 1000);
    blobby_free(&b);
}

/* 4000 blobs of radius 1/2 a unit apart under one sum: the bin of each
 * centre holds its few neighbours and the sum, not the 4001 items (bins
 * about as wide as a leaf's box, 2, meet the boxes of at most 4 centres
 * along each axis: 64 leaves and the sum). */
TEST(a_bin_holds_only_nearby_leaves)
{
    enum { NX = 20, NY = 20, NZ = 10, NL = NX * NY * NZ };
    float *f = malloc(sizeof *f * 16 * NL);
    int *code = malloc(sizeof *code * (2 * NL + 2 + NL));
    int n = 0;
    for (int i = 0; i < NL; i++) {
        memcpy(f + 16 * i, identity, sizeof identity);
        f[16 * i + 12] = (float)(i % NX);
        f[16 * i + 13] = (float)(i / NX % NY);
        f[16 * i + 14] = (float)(i / (NX * NY));
        code[n++] = 1001;
        code[n++] = 16 * i;
    }
    code[n++] = 0;
    code[n++] = NL;
    for (int i = 0; i < NL; i++)
        code[n++] = i;
    Blobby b;
    char err[256];
    CHECK(compile(&b, NL, code, n, f, 16 * NL, err) == 0);
    int most = 0, differ = 0;
    for (int i = 0; b.items && i < NL; i++) {
        float p[3] = {f[16 * i + 12] + 0.3f, f[16 * i + 13], f[16 * i + 14] - 0.2f};
        int s = blobby_bin_steps(&b, p);
        most = s > most ? s : most;
        differ += blobby_field(&b, p, NULL) != blobby_field_every(&b, p, NULL);
    }
    CHECK(most >= 2 && most <= 65);
    CHECK(differ == 0);
    blobby_free(&b);
    free(f);
    free(code);
}

int main(void)
{
    RUN(leaf_fields_follow_the_kernel);
    RUN(operators_combine_earlier_items);
    RUN(unsupported_leaves_read_zero);
    RUN(bad_programs_are_refused_with_the_reason);
    RUN(an_isolated_blob_is_a_watertight_sphere_of_radius_half);
    RUN(the_field_by_bins_is_the_field_of_every_item);
    RUN(a_bin_holds_only_nearby_leaves);
    CHECK_EXIT();
}
