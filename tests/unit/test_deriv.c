/* test_deriv.c: derivatives on grids (vm/kernels_deriv.c): centred inside,
 * one-sided at the edges and next to masked-off neighbours, zero without
 * topology; Deriv, area and calculatenormal. Shaders are compiled in
 * process and run on hand-made grids. */
#include <stdlib.h>
#include "check.h"
#include "vm_compile.h"

#define NU 5
#define NV 3

typedef struct {
    VmGrid g;
    float *slab[GL_COUNT];
} Grid;

/* P = (u^2, 2v, 0) over an NU x NV grid with du = dv = 1 (topo) or no topology. */
static void grid_make(Grid *gr, int topo)
{
    memset(gr, 0, sizeof *gr);
    VmGrid *g = &gr->g;
    g->n = NU * NV;
    g->stride = vm_pad(g->n);
    g->nu = topo ? NU : 0;
    g->nv = topo ? NV : 0;
    for (int k = 0; k < GL_COUNT; k++) {
        int comps = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)k)));
        gr->slab[k] = vm_alloc_floats((size_t)comps * (size_t)g->stride);
        g->g[k] = gr->slab[k];
    }
    int s = g->stride;
    for (int j = 0; j < NV; j++)
        for (int i = 0; i < NU; i++) {
            int k = j * NU + i;
            g->g[GL_u][k] = (float)i;
            g->g[GL_v][k] = (float)j;
            g->g[GL_du][k] = g->g[GL_dv][k] = 1.0f;
            g->g[GL_P][k] = (float)(i * i);
            g->g[GL_P][s + k] = 2.0f * (float)j;
            g->g[GL_P][2 * s + k] = 0.0f;
        }
}

static void grid_free(Grid *gr)
{
    for (int k = 0; k < GL_COUNT; k++)
        vm_free(gr->slab[k]);
}

static int shade(const char *src, Grid *gr)
{
    /* (slc warns about Du under varying control flow; the warning is not the test) */
    VmShader *s = compile_vm("deriv.sl", src, 0);
    if (!s)
        return -1;
    VmInstance *inst = vm_instance_new(s);
    VmServices svc = {0};
    VmExec *e = vm_exec_new(&svc, NULL);
    int rc = vm_run(e, inst, &gr->g);
    vm_exec_free(e);
    vm_instance_free(inst);
    vm_shader_free(s);
    return rc;
}

static float ci(const Grid *gr, int i, int j, int k) { return gr->g.g[GL_Ci][k * gr->g.stride + j * NU + i]; }

TEST(du_centred_inside_one_sided_at_edges)
{
    Grid g;
    grid_make(&g, 1);
    CHECK(shade("surface d() { Ci = color(Du(xcomp(P)), Dv(ycomp(P)), Du(ycomp(P))); }", &g) == 0);
    for (int j = 0; j < NV; j++) {
        CHECK_NEAR(ci(&g, 0, j, 0), 1, 1e-6);            /* (1 - 0) / 1 */
        for (int i = 1; i < NU - 1; i++)
            CHECK_NEAR(ci(&g, i, j, 0), 2 * i, 1e-6);    /* centred: exact for u^2 */
        CHECK_NEAR(ci(&g, NU - 1, j, 0), 2 * NU - 3, 1e-6);
        for (int i = 0; i < NU; i++) {
            CHECK_NEAR(ci(&g, i, j, 1), 2, 1e-6);
            CHECK_NEAR(ci(&g, i, j, 2), 0, 0);
        }
    }
    grid_free(&g);
}

TEST(masked_neighbours_are_not_read)
{
    Grid g;
    grid_make(&g, 1);
    /* x is garbage (1000) on the lanes that are off when Du runs */
    CHECK(shade("surface d() { float x = 1000; Ci = 0;"
                " if (u != 2) { x = u * 3; Ci = color(Du(x), 0, 0); } }", &g) == 0);
    for (int j = 0; j < NV; j++) {
        CHECK_NEAR(ci(&g, 1, j, 0), 3, 1e-6);   /* neighbour at u = 2 is off: one-sided left */
        CHECK_NEAR(ci(&g, 3, j, 0), 3, 1e-6);   /* one-sided right */
        CHECK_NEAR(ci(&g, 2, j, 0), 0, 0);      /* inactive: not written */
    }
    grid_free(&g);
}

TEST(no_topology_gives_zero)
{
    Grid g;
    grid_make(&g, 0);
    CHECK(shade("surface d() { Ci = color(Du(xcomp(P)), area(P), length(calculatenormal(P))); }", &g) == 0);
    for (int k = 0; k < NU * NV; k++)
        for (int c = 0; c < 3; c++)
            CHECK(g.g.g[GL_Ci][c * g.g.stride + k] == 0.0f);
    grid_free(&g);
}

/* Without neighbours calculatenormal falls back to the geometric normal. */
TEST(no_topology_calculatenormal_is_Ng)
{
    Grid g;
    grid_make(&g, 0);
    int s = g.g.stride;
    for (int k = 0; k < NU * NV; k++)
        g.g.g[GL_Ng][k] = 0.6f, g.g.g[GL_Ng][s + k] = 0.0f, g.g.g[GL_Ng][2 * s + k] = -0.8f;
    CHECK(shade("surface d() { Ci = color(calculatenormal(P)); }", &g) == 0);
    for (int k = 0; k < NU * NV; k++) {
        CHECK_NEAR(g.g.g[GL_Ci][k], 0.6, 1e-7);
        CHECK_NEAR(g.g.g[GL_Ci][s + k], 0.0, 1e-7);
        CHECK_NEAR(g.g.g[GL_Ci][2 * s + k], -0.8, 1e-7);
    }
    grid_free(&g);
}

TEST(deriv_area_calculatenormal)
{
    Grid g;
    grid_make(&g, 1);
    /* Deriv(x, u) = Du(x)/Du(u) = Du(x); area of dPdu x dPdv with
     * dP/du = (2u, 0, 0), dP/dv = (0, 2, 0) at interior points: 4u */
    CHECK(shade("surface d() { normal n = calculatenormal(P);"
                " Ci = color(Deriv(xcomp(P), u), area(P), zcomp(n)); }", &g) == 0);
    for (int i = 1; i < NU - 1; i++) {
        CHECK_NEAR(ci(&g, i, 1, 0), 2 * i, 1e-5);
        CHECK_NEAR(ci(&g, i, 1, 1), 4 * i, 1e-5);
        CHECK_NEAR(ci(&g, i, 1, 2), 4 * i, 1e-5);  /* (2u,0,0) ^ (0,2,0) = (0,0,4u) */
    }
    grid_free(&g);
}

TEST(uniform_argument_has_zero_derivative)
{
    Grid g;
    grid_make(&g, 1);
    CHECK(shade("surface d(float k = 3;) { Ci = color(Du(k), Dv(k * 2), 1); }", &g) == 0);
    CHECK(ci(&g, 2, 1, 0) == 0.0f && ci(&g, 2, 1, 1) == 0.0f && ci(&g, 2, 1, 2) == 1.0f);
    grid_free(&g);
}

/* A grid of blocks (VmGrid.blocks): each block's derivatives, texture
 * footprints' neighbours, normals and random() are what the block gives
 * shaded alone as a grid of its own with the block's seed, bit for bit. */
typedef struct {
    int nu, nv;
    uint32_t seed;
} BlockShape;

static void fill_block(VmGrid *g, int off, int nu, int nv, int b)
{
    int s = g->stride;
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int k = off + j * nu + i;
            float x = (float)i + 0.5f * (float)b, y = (float)j * (1.0f + (float)b);
            g->g[GL_u][k] = x;
            g->g[GL_v][k] = y;
            g->g[GL_s][k] = 0.1f * x;
            g->g[GL_t][k] = 0.2f * y;
            g->g[GL_du][k] = 0.5f + 0.25f * (float)b;
            g->g[GL_dv][k] = 1.0f;
            g->g[GL_P][k] = x * x;
            g->g[GL_P][s + k] = y * (2.0f + (float)b) + x;
            g->g[GL_P][2 * s + k] = x * y;
            g->g[GL_Ng][2 * s + k] = b ? 1.0f : -1.0f;
            g->g[GL_dPdu][k] = 1.0f;
            g->g[GL_dPdv][s + k] = 1.0f;
        }
}

static void grid_alloc(Grid *gr, int n)
{
    memset(gr, 0, sizeof *gr);
    gr->g.n = n;
    gr->g.stride = vm_pad(n);
    for (int k = 0; k < GL_COUNT; k++) {
        int comps = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)k)));
        gr->slab[k] = vm_alloc_floats((size_t)comps * (size_t)gr->g.stride);
        gr->g.g[k] = gr->slab[k];
    }
}

TEST(blocks_shade_as_separate_grids)
{
    static const BlockShape shape[3] = {{3, 2, 11u}, {2, 2, 0x9e37u}, {4, 3, 7u}};
    static const char *src =
        "surface d() { normal n = calculatenormal(P);"
        " Ci = color(Du(xcomp(P)) + Dv(ycomp(P)) * 10, area(P) + zcomp(n) * 100,"
        " random() + Deriv(zcomp(P), u)); Oi = color(random(), xcomp(n), Dv(zcomp(P))); }";
    VmBlock blocks[3] = {{0}};
    int n = 0;
    for (int b = 0; b < 3; b++) {
        blocks[b].off = n, blocks[b].nu = shape[b].nu, blocks[b].nv = shape[b].nv;
        blocks[b].seed = shape[b].seed;
        n += shape[b].nu * shape[b].nv;
    }
    Grid all;
    grid_alloc(&all, n);
    all.g.blocks = blocks;
    all.g.nblocks = 3;
    all.g.seed = 0x5a5a5a5au;
    for (int b = 0; b < 3; b++)
        fill_block(&all.g, blocks[b].off, shape[b].nu, shape[b].nv, b);
    CHECK(shade(src, &all) == 0);
    for (int b = 0; b < 3; b++) {
        Grid one;
        grid_alloc(&one, shape[b].nu * shape[b].nv);
        one.g.nu = shape[b].nu, one.g.nv = shape[b].nv;
        one.g.seed = all.g.seed ^ shape[b].seed;
        fill_block(&one.g, 0, shape[b].nu, shape[b].nv, b);
        CHECK(shade(src, &one) == 0);
        int same = 1;
        for (int k = 0; k < one.g.n; k++)
            for (int c = 0; c < 3; c++) {
                int o = blocks[b].off + k;
                same &= one.g.g[GL_Ci][c * one.g.stride + k] == all.g.g[GL_Ci][c * all.g.stride + o];
                same &= one.g.g[GL_Oi][c * one.g.stride + k] == all.g.g[GL_Oi][c * all.g.stride + o];
            }
        CHECK(same);
        grid_free(&one);
    }
    /* and the blocks differ from one another where their data differ */
    CHECK(all.g.g[GL_Ci][0] != all.g.g[GL_Ci][blocks[1].off]);
    grid_free(&all);
}

int main(void)
{
    RUN(blocks_shade_as_separate_grids);
    RUN(du_centred_inside_one_sided_at_edges);
    RUN(masked_neighbours_are_not_read);
    RUN(no_topology_gives_zero);
    RUN(deriv_area_calculatenormal);
    RUN(no_topology_calculatenormal_is_Ng);
    RUN(uniform_argument_has_zero_derivative);
    CHECK_EXIT();
}
