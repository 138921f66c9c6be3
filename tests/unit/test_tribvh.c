/* test_tribvh.c: the eight-wide SIMD BVH against brute force, on every
 * traversal path this processor runs (portable C always, AVX2 and AVX-512
 * where present, each forced in turn with tribvh_set_isa).
 *
 * Seeded soups of random triangles, a regular mesh whose shared edges and
 * vertices rays aim at (the watertight test's exact-zero cases), duplicated
 * triangles (exact ties in distance) and binary BVHs with leaves larger than
 * eight are traced by closest and any hit. Brute force tests every triangle
 * with tribvh_tri_hit, the scalar reference, and keeps the least
 * (distance, index): the BVH must give exactly that distance and triangle,
 * and an any-hit answer, one ray at a time or the rays traced as a batch
 * (packets on the AVX-512 path), must be a real hit of the triangle it
 * names. Rays
 * that start on a primitive of their own skip its triangles nearer than
 * own_tmin on both sides. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../render/tribvh.h"
#include "../../base/base.h"
#include "check.h"

typedef struct {
    uint64_t s;
} Rng;

static uint32_t rng_u32(Rng *r)
{
    r->s ^= r->s << 13;
    r->s ^= r->s >> 7;
    r->s ^= r->s << 17;
    return (uint32_t)(r->s >> 32);
}

static float rng_f(Rng *r, float lo, float hi)
{
    return lo + (hi - lo) * (float)(rng_u32(r) >> 8) * (1.0f / 16777216.0f);
}

typedef struct {
    int n;
    float (*tri)[3][3];      /* leaf order */
    uint32_t *prim;
    Bvh bvh;
    TriBvh wide;
} Soup;

/* Builds the binary and the wide BVH over tri (input order), keeping the
 * triangles in leaf order. */
static int soup_build(Soup *s, const float (*tri)[3][3], const uint32_t *prim, int n, int max_leaf)
{
    memset(s, 0, sizeof *s);
    BvhBox *box = sl_malloc((size_t)(n ? n : 1) * sizeof *box);
    float (*centre)[3] = sl_malloc((size_t)(n ? n : 1) * sizeof *centre);
    for (int i = 0; i < n; i++)
        for (int a = 0; a < 3; a++) {
            float lo = tri[i][0][a], hi = lo;
            for (int k = 1; k < 3; k++) {
                lo = tri[i][k][a] < lo ? tri[i][k][a] : lo;
                hi = tri[i][k][a] > hi ? tri[i][k][a] : hi;
            }
            box[i].lo[a] = lo;
            box[i].hi[a] = hi;
            centre[i][a] = 0.5f * (lo + hi);
        }
    BvhOptions opt = { 0, max_leaf };
    int rc = bvh_build(&s->bvh, box, (const float (*)[3])centre, n, &opt);
    sl_free(box);
    sl_free(centre);
    if (rc)
        return rc;
    s->n = n;
    s->tri = sl_malloc((size_t)(n ? n : 1) * sizeof *s->tri);
    s->prim = sl_malloc((size_t)(n ? n : 1) * sizeof *s->prim);
    for (int i = 0; i < n; i++) {
        memcpy(s->tri[i], tri[s->bvh.prims[i]], sizeof s->tri[i]);
        s->prim[i] = prim[s->bvh.prims[i]];
    }
    return tribvh_build(&s->wide, &s->bvh, (const float (*)[3][3])s->tri, s->prim);
}

static void soup_free(Soup *s)
{
    tribvh_free(&s->wide);
    bvh_free(&s->bvh);
    sl_free(s->tri);
    sl_free(s->prim);
}

static float brute(const Soup *s, const TriRay *ray, uint32_t *hit)
{
    float best = -1;
    for (int i = 0; i < s->n; i++) {
        float t = tribvh_tri_hit((const float (*)[3])s->tri[i], ray);
        if (t < 0 || (t < ray->own_tmin && s->prim[i] == ray->own))
            continue;
        if (ray->seen && !(ray->seen[s->prim[i]] & ray->want))
            continue;
        if (best < 0 || t < best) {
            best = t;
            *hit = (uint32_t)i;
        }
    }
    return best;
}

/* Per primitive (0 .. 15), the kinds of ray (bits 1 and 2) that see it. */
static const uint8_t seen_kinds[16] = { 3, 1, 2, 3, 0, 1, 3, 2, 2, 3, 1, 0, 3, 2, 1, 3 };

/* The direction octant of a ray. */
static int ray_octant(const TriRay *r)
{
    return (r->dir[0] < 0) | (r->dir[1] < 0) << 1 | (r->dir[2] < 0) << 2;
}

/* The rays as tribvh_any_rays batches, one per (seen, want) they have, in
 * the order given or sorted by octant (by_octant): each ray's answer into
 * out, t and hit at its own index (every ray's seen is seen_kinds or
 * NULL). A batch whose rays all have (0, inf)
 * and no own primitive gives the BVH no tmin, tmax, own or own_tmin. */
static void any_rays_all(const Soup *s, const TriRay *rays, int nrays, int by_octant, TriBvhPlan *plan,
                         unsigned char *out, float *t, uint32_t *hit)
{
    int *take = sl_malloc((size_t)nrays * sizeof *take);
    float *f = sl_malloc((size_t)nrays * 12 * sizeof *f);
    uint32_t *own = sl_malloc((size_t)nrays * sizeof *own), *bh = sl_malloc((size_t)nrays * sizeof *bh);
    unsigned char *bo = sl_malloc((size_t)nrays);
    float *bt = f + 11 * (size_t)nrays;
    for (int kind = 0; kind < 3; kind++) {
        int m = 0, plain = 1;
        for (int o = 0; o < (by_octant ? 8 : 1); o++)
            for (int i = 0; i < nrays; i++) {
                int k = !rays[i].seen ? 0 : rays[i].want == 1 ? 1 : 2;
                if (k != kind || (by_octant && ray_octant(&rays[i]) != o))
                    continue;
                take[m++] = i;
                plain &= rays[i].tmin == 0 && rays[i].tmax == INFINITY && rays[i].own == UINT32_MAX;
            }
        if (!m)
            continue;
        TriRays tr = { .seen = kind ? seen_kinds : NULL, .want = (uint8_t)kind };
        for (int a = 0; a < 3; a++) {
            tr.org[a] = f + (size_t)a * nrays;
            tr.dir[a] = f + (size_t)(3 + a) * nrays;
        }
        float *q = f;
        for (int j = 0; j < m; j++) {
            const TriRay *r = &rays[take[j]];
            for (int a = 0; a < 3; a++) {
                q[(size_t)a * nrays + j] = r->org[a];
                q[(size_t)(3 + a) * nrays + j] = r->dir[a];
            }
            q[6 * (size_t)nrays + j] = r->tmin;
            q[7 * (size_t)nrays + j] = r->tmax;
            q[8 * (size_t)nrays + j] = r->own_tmin;
            own[j] = r->own;
        }
        if (!plain) {
            tr.tmin = f + 6 * (size_t)nrays;
            tr.tmax = f + 7 * (size_t)nrays;
            tr.own_tmin = f + 8 * (size_t)nrays;
            tr.own = own;
        }
        tribvh_any_rays(&s->wide, &tr, m, bt, bh, bo, plan);
        for (int j = 0; j < m; j++) {
            out[take[j]] = bo[j];
            t[take[j]] = bt[j];
            hit[take[j]] = bh[j];
        }
    }
    sl_free(take);
    sl_free(f);
    sl_free(own);
    sl_free(bh);
    sl_free(bo);
}

/* Traces every ray both ways against brute force; the number of rays that
 * differ. */
static int trace_all(const Soup *s, const TriRay *rays, int nrays, int *nhits)
{
    int bad = 0;
    float *anyt = sl_malloc((size_t)nrays * sizeof *anyt);
    uint32_t *bhit = sl_malloc((size_t)nrays * sizeof *bhit);
    unsigned char *bout = sl_malloc((size_t)nrays);
    TriRay *cbatch = sl_malloc((size_t)nrays * sizeof *cbatch);
    uint32_t *cbhit = sl_malloc((size_t)nrays * sizeof *cbhit);
    unsigned char *cbout = sl_malloc((size_t)nrays);
    memcpy(cbatch, rays, (size_t)nrays * sizeof *cbatch);
    tribvh_closest_batch(&s->wide, cbatch, nrays, cbhit, cbout);
    /* the any-hit batch each way the AVX-512 path can take it: as its
     * first rays choose, as streams, as packets; in the rays' order and
     * sorted by octant */
    for (int way = 0; way < 8; way++) {
        int plan = way / 2 - 1, by_octant = way % 2;
        TriBvhPlan pl = plan < 0 ? TRIBVH_PLAN_PROBE : (TriBvhPlan)plan;
        any_rays_all(s, rays, nrays, by_octant, plan < 0 ? NULL : &pl, bout, anyt, bhit);
        for (int i = 0; i < nrays; i++) {
            uint32_t bh = UINT32_MAX, ch = UINT32_MAX, ah = UINT32_MAX;
            float bt = brute(s, &rays[i], &bh);
            TriRay c = rays[i], a = rays[i];
            int chit = tribvh_closest(&s->wide, &c, &ch);
            int ahit = tribvh_any(&s->wide, &a, &ah);
            int ok = chit == (bt >= 0) && ahit == chit;
            if (ok && chit) {
                ok = c.tmax == bt && ch == bh && ah < (uint32_t)s->n &&
                     tribvh_tri_hit((const float (*)[3])s->tri[ah], &rays[i]) == a.tmax &&
                     !(a.tmax < rays[i].own_tmin && s->prim[ah] == rays[i].own) &&
                     (!rays[i].seen || (rays[i].seen[s->prim[ah]] & rays[i].want));
                ++*nhits;
            }
            if (ok)         /* the batch: the same answer, a real hit; a miss
                             * its tmax and no triangle */
                ok = (bout[i] != 0) == chit &&
                     (chit ? bhit[i] < (uint32_t)s->n &&
                                 tribvh_tri_hit((const float (*)[3])s->tri[bhit[i]], &rays[i]) == anyt[i] &&
                                 !(anyt[i] < rays[i].own_tmin && s->prim[bhit[i]] == rays[i].own) &&
                                 (!rays[i].seen || (rays[i].seen[s->prim[bhit[i]]] & rays[i].want))
                           : anyt[i] == rays[i].tmax && bhit[i] == UINT32_MAX);
            if (ok)         /* the closest batch: the very same hit */
                ok = (cbout[i] != 0) == chit && (!chit || (cbatch[i].tmax == bt && cbhit[i] == bh));
            if (!ok && !bad++)
                printf("  ray %d (%s, plan %d, by octant %d): brute %d %.9g tri %u, closest %d %.9g tri %u, any %d %.9g tri %u\n",
                       i, tribvh_isa_name(tribvh_isa()), plan, by_octant, bt >= 0, (double)bt, bh, chit,
                       (double)c.tmax, ch, ahit, (double)a.tmax, ah);
        }
    }
    sl_free(anyt);
    sl_free(bhit);
    sl_free(bout);
    sl_free(cbatch);
    sl_free(cbhit);
    sl_free(cbout);
    return bad;
}

static void random_ray(Rng *r, TriRay *ray, float extent)
{
    for (int a = 0; a < 3; a++) {
        ray->org[a] = rng_f(r, -extent, extent);
        ray->dir[a] = rng_f(r, -1, 1);
    }
    if (rng_u32(r) % 8 == 0) {          /* axis-parallel */
        int k = (int)(rng_u32(r) % 3);
        for (int a = 0; a < 3; a++)
            ray->dir[a] = a == k ? (rng_u32(r) & 1 ? 1.0f : -1.0f) : 0.0f;
    }
    ray->tmin = 0;
    ray->tmax = rng_u32(r) % 4 == 0 ? rng_f(r, 0.1f, 2 * extent) : INFINITY;
    ray->own = UINT32_MAX;
    ray->own_tmin = 0;
    ray->seen = NULL;
    ray->want = 0;
    if (rng_u32(r) % 3 == 0) {
        ray->seen = seen_kinds;
        ray->want = (uint8_t)(1 + rng_u32(r) % 2);
    }
    if (rng_u32(r) % 4 == 0) {
        ray->own = rng_u32(r) % 16;
        ray->own_tmin = rng_f(r, 0, extent);
    }
}

/* The number of paths tested, each building and tracing `make` soups. */
static int each_isa(int (*run)(void))
{
    TriBvhIsa best = tribvh_set_isa(TRIBVH_AVX512);
    int paths = 0;
    for (int isa = TRIBVH_GENERIC; isa <= (int)best; isa++) {
        CHECK(tribvh_set_isa((TriBvhIsa)isa) == (TriBvhIsa)isa);
        CHECK(run() == 0);
        paths++;
    }
    tribvh_set_isa(TRIBVH_AVX512);
    return paths;
}

static int soups(void)
{
    Rng r = { 0x9e3779b97f4a7c15ull };
    static const int sizes[] = { 1, 2, 7, 8, 9, 64, 333, 3000 };
    int bad = 0, hits = 0;
    for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
        int n = sizes[k];
        float (*tri)[3][3] = sl_malloc((size_t)n * sizeof *tri);
        uint32_t *prim = sl_malloc((size_t)n * sizeof *prim);
        for (int i = 0; i < n; i++) {
            float c[3], size = rng_f(&r, 0.05f, 1.5f);
            for (int a = 0; a < 3; a++)
                c[a] = rng_f(&r, -5, 5);
            for (int v = 0; v < 3; v++)
                for (int a = 0; a < 3; a++)
                    tri[i][v][a] = c[a] + rng_f(&r, -size, size);
            prim[i] = (uint32_t)i % 16;
        }
        for (int i = 3; i < n; i += 17)  /* exact duplicates: ties */
            memcpy(tri[i], tri[i - 3], sizeof tri[i]);
        int leaf = k % 3 == 0 ? 0 : k % 3 == 1 ? 16 : 40;
        Soup s;
        CHECK(soup_build(&s, (const float (*)[3][3])tri, prim, n, leaf) == 0);
        TriRay rays[1500];
        for (int i = 0; i < 1500; i++) {
            random_ray(&r, &rays[i], 6);
            if (i % 2) {                /* at a point of some triangle */
                const float (*t)[3] = tri[rng_u32(&r) % (uint32_t)n];
                float b1 = rng_f(&r, 0, 1), b2 = rng_f(&r, 0, 1 - b1);
                for (int a = 0; a < 3; a++)
                    rays[i].dir[a] = t[0][a] + b1 * (t[1][a] - t[0][a]) + b2 * (t[2][a] - t[0][a]) -
                                     rays[i].org[a];
            }
        }
        bad += trace_all(&s, rays, 1500, &hits);
        soup_free(&s);
        sl_free(tri);
        sl_free(prim);
    }
    CHECK(hits > 5000);
    return bad;
}

TEST(soups_match_brute_force_on_every_path)
{
    CHECK(each_isa(soups) >= 1);
}

/* A 24 x 24 mesh of unit cells cut in two, tilted, and rays aimed at its
 * vertices and edge midpoints from random places. */
static int mesh(void)
{
    enum { M = 24 };
    int n = 2 * M * M;
    float (*tri)[3][3] = sl_malloc((size_t)n * sizeof *tri);
    uint32_t *prim = sl_malloc((size_t)n * sizeof *prim);
    float p[M + 1][M + 1][3];
    for (int j = 0; j <= M; j++)
        for (int i = 0; i <= M; i++) {
            p[j][i][0] = (float)i;
            p[j][i][1] = 0.25f * (float)i + 0.5f * (float)j;
            p[j][i][2] = (float)j;
        }
    for (int j = 0, t = 0; j < M; j++)
        for (int i = 0; i < M; i++) {
            memcpy(tri[t][0], p[j][i], sizeof p[j][i]);
            memcpy(tri[t][1], p[j][i + 1], sizeof p[j][i]);
            memcpy(tri[t][2], p[j + 1][i + 1], sizeof p[j][i]);
            prim[t++] = (uint32_t)(j % 16);
            memcpy(tri[t][0], p[j][i], sizeof p[j][i]);
            memcpy(tri[t][1], p[j + 1][i + 1], sizeof p[j][i]);
            memcpy(tri[t][2], p[j + 1][i], sizeof p[j][i]);
            prim[t++] = (uint32_t)(j % 16);
        }
    Soup s;
    CHECK(soup_build(&s, (const float (*)[3][3])tri, prim, n, 0) == 0);
    Rng r = { 12345 };
    enum { NR = 4000 };
    TriRay *rays = sl_malloc(NR * sizeof *rays);
    for (int k = 0; k < NR; k++) {
        int i = (int)(rng_u32(&r) % M), j = (int)(rng_u32(&r) % M);
        float target[3];
        for (int a = 0; a < 3; a++)
            target[a] = k % 3 == 0 ? p[j][i][a] : 0.5f * (p[j][i][a] + p[j + (k % 3 == 1)][i + 1][a]);
        float o[3] = { rng_f(&r, -5, 30), rng_f(&r, 10, 30), rng_f(&r, -5, 30) };
        if (k % 2)
            o[1] = -o[1];
        if (k % 4 == 3) {               /* from one point: packets stay full */
            o[0] = 10;
            o[1] = 20;
            o[2] = 10;
        }
        for (int a = 0; a < 3; a++) {
            rays[k].org[a] = o[a];
            rays[k].dir[a] = target[a] - o[a];
        }
        rays[k].tmin = 0;
        rays[k].tmax = INFINITY;
        rays[k].own = UINT32_MAX;
        rays[k].own_tmin = 0;
        rays[k].seen = k % 8 == 7 ? seen_kinds : NULL;   /* some of a full packet */
        rays[k].want = k % 8 == 7 ? 2 : 0;
    }
    int hits = 0, bad = trace_all(&s, rays, NR, &hits);
    CHECK(hits > NR * 9 / 10);
    sl_free(rays);
    soup_free(&s);
    sl_free(tri);
    sl_free(prim);
    return bad;
}

TEST(mesh_edges_and_vertices_on_every_path)
{
    CHECK(each_isa(mesh) >= 1);
}

/* The collapse's surface area heuristic on a regular mesh, where binary
 * subtrees of sixteen triangles split into two leaves of eight: opening
 * the largest child while a node has room leaves most wide nodes with two
 * children (2.75 a node on average here), the heuristic fills them (7.96).
 * Children per node counts every leaf and node but the root once. */
TEST(collapse_fills_wide_nodes)
{
    enum { M = 64 };
    int n = 2 * M * M;
    float (*tri)[3][3] = sl_malloc((size_t)n * sizeof *tri);
    uint32_t *prim = sl_calloc((size_t)n, sizeof *prim);
    for (int j = 0, t = 0; j < M; j++)
        for (int i = 0; i < M; i++)
            for (int h = 0; h < 2; h++, t++) {
                static const int c[2][3][2] = { { { 0, 0 }, { 1, 0 }, { 1, 1 } },
                                                { { 0, 0 }, { 1, 1 }, { 0, 1 } } };
                for (int k = 0; k < 3; k++) {
                    float x = (float)(i + c[h][k][0]), z = (float)(j + c[h][k][1]);
                    tri[t][k][0] = x;
                    tri[t][k][1] = 0.3f * sinf(0.4f * x) * cosf(0.3f * z);
                    tri[t][k][2] = z;
                }
            }
    Soup s;
    CHECK(soup_build(&s, (const float (*)[3][3])tri, prim, n, 0) == 0);
    double per_node = (double)(s.wide.nnodes - 1 + s.wide.nleaves) / s.wide.nnodes;
    printf("  %d nodes, %d leaves: %.2f children a node\n", s.wide.nnodes, s.wide.nleaves, per_node);
    CHECK(per_node > 6.0);
    soup_free(&s);
    sl_free(tri);
    sl_free(prim);
}

static int degenerate(void)
{
    int bad = 0;
    Soup s;
    CHECK(soup_build(&s, NULL, NULL, 0, 0) == 0);
    TriRay ray = { { 0, 0, 0 }, { 0, 0, 1 }, 0, INFINITY, UINT32_MAX, 0, NULL, 0 };
    uint32_t h;
    bad += tribvh_closest(&s.wide, &ray, &h) != 0 || tribvh_any(&s.wide, &ray, &h) != 0;
    soup_free(&s);
    const float one[1][3][3] = { { { -1, -1, 2 }, { 1, -1, 2 }, { 0, 1, 2 } } };
    const uint32_t p0[1] = { 0 };
    CHECK(soup_build(&s, one, p0, 1, 0) == 0);
    TriRay r = ray;
    bad += !tribvh_closest(&s.wide, &r, &h) || r.tmax != 2.0f || h != 0;
    TriRay nan_o = ray, inf_d = ray, nan_t = ray, back = ray;
    nan_o.org[0] = NAN;
    inf_d.dir[2] = INFINITY;
    nan_t.tmax = NAN;
    back.dir[2] = -1;
    bad += tribvh_closest(&s.wide, &nan_o, &h) + tribvh_any(&s.wide, &inf_d, &h) +
           tribvh_closest(&s.wide, &nan_t, &h) + tribvh_any(&s.wide, &back, &h);
    TriRay own = ray;
    own.own = 0;
    own.own_tmin = 2.5f;
    bad += tribvh_closest(&s.wide, &own, &h);
    own.own_tmin = 1.5f;
    bad += !tribvh_any(&s.wide, &own, &h);
    soup_free(&s);
    return bad;
}

TEST(empty_single_and_bad_rays_on_every_path)
{
    CHECK(each_isa(degenerate) >= 1);
}

int main(void)
{
    RUN(soups_match_brute_force_on_every_path);
    RUN(mesh_edges_and_vertices_on_every_path);
    RUN(collapse_fills_wide_nodes);
    RUN(empty_single_and_bad_rays_on_every_path);
    CHECK_EXIT();
}
