/* test_occlusion_batch.c: occlusion() hands its hit tests to the ray
 * service as batches of many samples of every point (VmRayBatch.point
 * naming each ray's point), no batch over VM_RAY_BATCH_MAX rays, and each
 * point's result is the mean of the answers to exactly its own rays.
 *
 * A fake service answers each ray by the sign of its direction's y
 * (blocked when it points down), checks that a ray starts at the P of the
 * point it names, and tallies rays and blocked rays per point. */
#include <math.h>
#include <stdlib.h>
#include "check.h"
#include "../../slc/slc.h"
#include "../../vm/vm.h"

enum { N = 37, SAMPLES = 1024 };

typedef struct {
    const VmGrid *g;
    int calls, max_n, no_point, bad_origin;
    int rays[N], blocked[N];
} Tally;

static void tally_hits(void *host, const VmRayBatch *rays, VmRayHits *out)
{
    Tally *t = host;
    t->calls++;
    t->max_n = rays->n > t->max_n ? rays->n : t->max_n;
    for (int i = 0; i < rays->n; i++) {
        if (!rays->mask[i])
            continue;
        int p = rays->point ? rays->point[i] : i;
        if (!rays->point)
            t->no_point++;
        if (p < 0 || p >= N) {
            t->bad_origin++;
            out->dist[i] = VM_RAY_MISS;
            continue;
        }
        for (int k = 0; k < 3; k++)
            if (rays->org[k][i] != t->g->g[GL_P][k * t->g->stride + p])
                t->bad_origin++;
        int down = rays->dir[1][i] < 0;
        t->rays[p]++;
        t->blocked[p] += down;
        out->dist[i] = down ? 1.0f : VM_RAY_MISS;
        for (int k = 0; k < 3; k++)
            out->ph[k][i] = out->nh[k][i] = 0.0f;
    }
}

static void diag_count(void *host, VmDiagLevel l, const char *f, int line, const char *m)
{
    printf("  diag: %s\n", m);
    check_failed_++;
}

TEST(samples_of_every_point_in_few_batches)
{
    Slc c;
    slc_init(&c);
    int n = 0;
    SloShader **v = slc_compile_source(&c, "t.sl",
                                       "surface t(float ns = 1024) { Ci = occlusion(P, N, ns); }\n", &n);
    CHECK(v && n == 1);
    if (!v || n != 1)
        return;
    char err[256];
    VmShader *sh = vm_shader_from_slo(v[0], err, sizeof err);
    CHECK(sh != NULL);
    sl_free(v);
    slc_free(&c);
    if (!sh)
        return;
    VmGrid g;
    memset(&g, 0, sizeof g);
    g.n = N;
    g.stride = vm_pad(N);
    g.seed = 3;
    for (int k = 0; k < GL_COUNT; k++) {
        int nf = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)k)));
        g.g[k] = vm_alloc_floats((size_t)nf * g.stride);
    }
    for (int i = 0; i < N; i++) {
        float a = 0.3f * (float)i;
        g.g[GL_P][i] = (float)i;
        g.g[GL_P][g.stride + i] = 0.5f * (float)(i % 5);
        g.g[GL_P][2 * g.stride + i] = 2.0f;
        g.g[GL_N][i] = sinf(a);             /* normals turning about z: */
        g.g[GL_N][g.stride + i] = cosf(a);  /* more of each point's rays */
        g.g[GL_N][2 * g.stride + i] = 0.0f; /* point down as a grows */
    }
    Tally t = { .g = &g };
    VmServices svc = { 0 };
    svc.diag = diag_count;
    svc.rayhittest = tally_hits;
    VmExec *e = vm_exec_new(&svc, &t);
    VmInstance *inst = vm_instance_new(sh);
    CHECK(vm_run(e, inst, &g) == 0);
    int per = VM_RAY_BATCH_MAX / N;
    CHECK(t.calls == (SAMPLES + per - 1) / per);
    CHECK(t.max_n <= VM_RAY_BATCH_MAX && t.max_n == per * N);
    CHECK(t.no_point == 0 && t.bad_origin == 0);
    int some = 0, all = 0;
    for (int i = 0; i < N; i++) {
        CHECK(t.rays[i] == SAMPLES);
        CHECK(g.g[GL_Ci][i] == (float)t.blocked[i] / SAMPLES);
        some += t.blocked[i] > 0;
        all += t.blocked[i] == SAMPLES;
    }
    CHECK(some > N / 2 && all < N);
    vm_instance_free(inst);
    vm_exec_free(e);
    vm_shader_free(sh);
    for (int k = 0; k < GL_COUNT; k++)
        vm_free(g.g[k]);
}

int main(void)
{
    RUN(samples_of_every_point_in_few_batches);
    CHECK_EXIT();
}
