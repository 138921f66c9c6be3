/* tribvh.c: building the eight-wide BVH of tribvh.h from a binary one, and
 * choosing the traversal build the processor runs.
 *
 * Every binary subtree of at most eight triangles becomes one leaf (its
 * triangles are one contiguous run of the leaf order). Above the leaves
 * the collapse chooses which binary nodes become wide nodes by the
 * surface area heuristic: for each binary node and each number of slots
 * (1 to 8) a wide node above it may give its subtree, the least summed
 * area of the wide nodes the subtree then makes, found bottom up over
 * every way of sharing the slots between its two children; a node keeps
 * the cut that its eight slots make cheapest. So a node takes grandchildren
 * and deeper descendants where that saves a visit, whatever their level,
 * and its slots are seldom left empty.
 * A binary leaf of more than eight (only with BvhOptions.max_leaf above 8)
 * becomes a node of leaves that share its box. */
#include "tribvh.h"
#include "tribvh_impl.h"

#include <stdlib.h>
#include <string.h>
#include "../base/base.h"

/* Per binary node of more than eight triangles: f[k] the least summed
 * area of the wide nodes its subtree makes given k + 1 slots of the wide
 * node above it (the subtree's own node among them when k is 0), and
 * split[k] how many of those slots the left child takes when it opens
 * (0: it stays one slot, a wide node of its own). */
typedef struct {
    float f[TRIBVH_WIDTH];
    uint8_t split[TRIBVH_WIDTH];
} Plan;

typedef struct {
    const Bvh *bvh;
    const float (*tri)[3][3];
    const uint32_t *prim;
    uint32_t *count, *first;    /* per binary node: triangles under it, the first of them */
    Plan *plan;
    SL_BUF(TriBvhNode) nodes;
    SL_BUF(TriBvhLeaf) leaves;
    int bad;
} Collapse;

static float half_area(const BvhNode *n)
{
    float dx = n->b[1][0] - n->b[0][0], dy = n->b[1][1] - n->b[0][1], dz = n->b[1][2] - n->b[0][2];
    float a = dx * dy + dy * dz + dz * dx;
    return a > 0 && isfinite(a) ? a : 0;
}

/* Binary node ni becomes a leaf: at most eight triangles, or a binary
 * leaf (wide_leaf's node of leaves when it holds more). */
static int is_leaf(const Collapse *c, uint32_t ni)
{
    return c->count[ni] <= TRIBVH_WIDTH || c->bvh->nodes[ni].count;
}

/* The least cost of ni's subtree in k slots (k >= 1): a leaf costs
 * nothing here, whatever the slots. */
static float cost_in(const Collapse *c, uint32_t ni, int k)
{
    return is_leaf(c, ni) ? 0.0f : c->plan[ni].f[k - 1];
}

/* The least cost of the children of interior node ni in k slots (k >= 2),
 * and the left child's share. */
static float share(const Collapse *c, uint32_t ni, int k, int *left)
{
    uint32_t l = c->bvh->nodes[ni].index;
    float best = INFINITY;
    *left = 1;
    for (int j = 1; j < k; j++) {
        float v = cost_in(c, l, j) + cost_in(c, l + 1, k - j);
        if (v < best) {
            best = v;
            *left = j;
        }
    }
    return best;
}

static void subtree_counts(Collapse *c, uint32_t ni)
{
    const BvhNode *n = &c->bvh->nodes[ni];
    if (n->count) {
        c->count[ni] = n->count;
        c->first[ni] = n->index;
        return;
    }
    subtree_counts(c, n->index);
    subtree_counts(c, n->index + 1);
    c->count[ni] = c->count[n->index] + c->count[n->index + 1];
    c->first[ni] = c->first[n->index];
}

/* The plan of ni's subtree, children first: the surface area heuristic
 * over every way of cutting the binary tree above the leaves into wide
 * nodes (a node's cost its area: the chance a ray visits it), which leaves
 * the fewest, largest boxes to visit. */
static void plan_node(Collapse *c, uint32_t ni)
{
    if (is_leaf(c, ni))
        return;
    uint32_t l = c->bvh->nodes[ni].index;
    plan_node(c, l);
    plan_node(c, l + 1);
    Plan *p = &c->plan[ni];
    int j;
    float one = half_area(&c->bvh->nodes[ni]) + share(c, ni, TRIBVH_WIDTH, &j);
    p->f[0] = one;
    p->split[0] = 0;
    for (int k = 1; k < TRIBVH_WIDTH; k++) {
        float open = share(c, ni, k + 1, &j);
        p->f[k] = open < one ? open : one;
        p->split[k] = open < one ? (uint8_t)j : 0;
    }
}

static uint32_t make_leaf(Collapse *c, uint32_t first, uint32_t count)
{
    TriBvhLeaf lf;
    memset(&lf, 0, sizeof lf);
    for (uint32_t l = 0; l < count; l++) {
        for (int k = 0; k < 3; k++)
            for (int a = 0; a < 3; a++)
                lf.v[k][a][l] = c->tri[first + l][k][a];
        lf.idx[l] = first + l;
        lf.prim[l] = c->prim[first + l];
    }
    SL_PUSH(c->leaves, lf);
    return TRIBVH_LEAF | (uint32_t)(c->leaves.len - 1) << 3 | (count - 1);
}

static void empty_slots(TriBvhNode *n, int from)
{
    for (int l = from; l < TRIBVH_WIDTH; l++) {
        for (int a = 0; a < 3; a++) {
            n->b[0][a][l] = INFINITY;
            n->b[1][a][l] = -INFINITY;
        }
        n->child[l] = TRIBVH_LEAF;
    }
}

static uint32_t collapse(Collapse *c, uint32_t ni);

/* A run of more than eight triangles under one box: leaves of eight. */
static uint32_t wide_leaf(Collapse *c, const BvhNode *box, uint32_t first, uint32_t count)
{
    if (count <= TRIBVH_WIDTH)
        return make_leaf(c, first, count);
    if (count > TRIBVH_WIDTH * TRIBVH_WIDTH) {
        c->bad = 1;
        count = TRIBVH_WIDTH * TRIBVH_WIDTH;
    }
    TriBvhNode n;
    int k = 0;
    for (uint32_t f = first; f < first + count; f += TRIBVH_WIDTH, k++) {
        for (int a = 0; a < 3; a++) {
            n.b[0][a][k] = box->b[0][a];
            n.b[1][a][k] = box->b[1][a];
        }
        uint32_t m = first + count - f < TRIBVH_WIDTH ? first + count - f : TRIBVH_WIDTH;
        n.child[k] = make_leaf(c, f, m);
    }
    empty_slots(&n, k);
    SL_PUSH(c->nodes, n);
    return (uint32_t)(c->nodes.len - 1);
}

/* The binary nodes that fill the k slots given to ni, as its plan cuts
 * them, in the binary tree's left-to-right order. */
static int slots(const Collapse *c, uint32_t ni, int k, uint32_t *out)
{
    int j = is_leaf(c, ni) ? 0 : c->plan[ni].split[k - 1];
    if (!j) {
        out[0] = ni;
        return 1;
    }
    uint32_t l = c->bvh->nodes[ni].index;
    int m = slots(c, l, j, out);
    return m + slots(c, l + 1, k - j, out + m);
}

/* The child reference for binary node ni. */
static uint32_t collapse(Collapse *c, uint32_t ni)
{
    const BvhNode *bn = &c->bvh->nodes[ni];
    if (c->count[ni] <= TRIBVH_WIDTH)
        return make_leaf(c, c->first[ni], c->count[ni]);
    if (bn->count)
        return wide_leaf(c, bn, bn->index, bn->count);
    uint32_t kids[TRIBVH_WIDTH];
    int j;
    share(c, ni, TRIBVH_WIDTH, &j);
    int nk = slots(c, bn->index, j, kids);
    nk += slots(c, bn->index + 1, TRIBVH_WIDTH - j, kids + nk);
    /* the node's slot first, its children after: refer to it by index,
     * since the array moves as it grows */
    TriBvhNode blank;
    memset(&blank, 0, sizeof blank);
    SL_PUSH(c->nodes, blank);
    uint32_t self = (uint32_t)(c->nodes.len - 1);
    uint32_t refs[TRIBVH_WIDTH];
    for (int i = 0; i < nk; i++)
        refs[i] = collapse(c, kids[i]);
    TriBvhNode *n = &c->nodes.data[self];
    for (int i = 0; i < nk; i++) {
        const BvhNode *k = &c->bvh->nodes[kids[i]];
        for (int a = 0; a < 3; a++) {
            n->b[0][a][i] = k->b[0][a];
            n->b[1][a][i] = k->b[1][a];
        }
        n->child[i] = refs[i];
    }
    empty_slots(n, nk);
    return self;
}

/* The arrays a traversal walks at random, tens of megabytes for a million
 * triangles: in huge pages, so a node visit seldom misses the TLB too. */
static void *walked_copy(const void *src, size_t bytes)
{
    void *p = sl_malloc_huge(bytes);
    if (bytes)
        memcpy(p, src, bytes);
    return p;
}

static const TriBvhFns fns_generic = { tribvh_closest_generic, tribvh_any_generic,
                                       tribvh_any_rays_generic, tribvh_closest_batch_generic };
#if defined(__x86_64__)
static const TriBvhFns fns_avx2 = { tribvh_closest_avx2, tribvh_any_avx2,
                                       tribvh_any_rays_avx2, tribvh_closest_batch_avx2 };
static const TriBvhFns fns_avx512 = { tribvh_closest_avx512, tribvh_any_avx512,
                                       tribvh_any_rays_avx512, tribvh_closest_batch_avx512 };
#endif

static int isa_cap = -1;    /* tribvh_set_isa's cap; -1: none */

static TriBvhIsa isa_machine(void)
{
    static int known = -1;      /* threads may race here: they store the same value */
    int k = __atomic_load_n(&known, __ATOMIC_RELAXED);
    if (k >= 0)
        return (TriBvhIsa)k;
    int best = TRIBVH_GENERIC;
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2"))
        best = TRIBVH_AVX2;
    if (best == TRIBVH_AVX2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("bmi2"))
        best = TRIBVH_AVX512;
#endif
    const char *env = getenv("SL_BVH_ISA");
    if (env) {
        int cap = !strcmp(env, "generic") ? TRIBVH_GENERIC : !strcmp(env, "avx2") ? TRIBVH_AVX2 : best;
        best = cap < best ? cap : best;
    }
    __atomic_store_n(&known, best, __ATOMIC_RELAXED);
    return (TriBvhIsa)best;
}

TriBvhIsa tribvh_isa(void)
{
    TriBvhIsa m = isa_machine();
    return isa_cap >= 0 && (TriBvhIsa)isa_cap < m ? (TriBvhIsa)isa_cap : m;
}

TriBvhIsa tribvh_set_isa(TriBvhIsa cap)
{
    isa_cap = (int)cap;
    return tribvh_isa();
}

const char *tribvh_isa_name(TriBvhIsa isa)
{
    return isa == TRIBVH_AVX512 ? "avx512" : isa == TRIBVH_AVX2 ? "avx2" : "generic";
}

static const TriBvhFns *isa_fns(TriBvhIsa isa)
{
#if defined(__x86_64__)
    if (isa == TRIBVH_AVX512)
        return &fns_avx512;
    if (isa == TRIBVH_AVX2)
        return &fns_avx2;
#endif
    (void)isa;
    return &fns_generic;
}

int tribvh_build(TriBvh *tb, const Bvh *bvh, const float (*tri)[3][3], const uint32_t *prim)
{
    memset(tb, 0, sizeof *tb);
    tb->isa = tribvh_isa();
    tb->fns = isa_fns(tb->isa);
    if (bvh->nnodes == 0 || bvh->nprims == 0)
        return 0;
    Collapse c;
    memset(&c, 0, sizeof c);
    c.bvh = bvh;
    c.tri = tri;
    c.prim = prim;
    c.count = sl_malloc((size_t)bvh->nnodes * sizeof *c.count);
    c.first = sl_malloc((size_t)bvh->nnodes * sizeof *c.first);
    c.plan = sl_malloc((size_t)bvh->nnodes * sizeof *c.plan);
    subtree_counts(&c, 0);
    plan_node(&c, 0);
    tb->root = collapse(&c, 0);
    sl_free(c.count);
    sl_free(c.first);
    sl_free(c.plan);
    tb->nodes = walked_copy(c.nodes.data, (size_t)c.nodes.len * sizeof *c.nodes.data);
    tb->leaves = walked_copy(c.leaves.data, (size_t)c.leaves.len * sizeof *c.leaves.data);
    tb->nnodes = c.nodes.len;
    tb->nleaves = c.leaves.len;
    tb->ntris = bvh->nprims;
    SL_BUF_FREE(c.nodes);
    SL_BUF_FREE(c.leaves);
    if (c.bad) {
        tribvh_free(tb);
        return -1;
    }
    return 0;
}

void tribvh_free(TriBvh *tb)
{
    sl_free(tb->nodes);
    sl_free(tb->leaves);
    memset(tb, 0, sizeof *tb);
}

int tribvh_closest(const TriBvh *tb, TriRay *ray, uint32_t *hit)
{
    return tb->fns ? tb->fns->closest(tb, ray, hit) : 0;
}

int tribvh_any(const TriBvh *tb, TriRay *ray, uint32_t *hit)
{
    return tb->fns ? tb->fns->any(tb, ray, hit) : 0;
}

void tribvh_closest_batch(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    if (tb->fns) {
        tb->fns->closest_batch(tb, rays, n, hit, out);
        return;
    }
    for (int i = 0; i < n; i++)
        out[i] = 0;
}

void tribvh_any_rays(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit, unsigned char *out,
                     TriBvhPlan *plan)
{
    if (tb->fns) {
        TriBvhPlan own = TRIBVH_PLAN_PROBE;
        tb->fns->any_rays(tb, r, n, t, hit, out, plan ? plan : &own);
        return;
    }
    tribvh_rays_clear(r, n, t, hit, out);
}

float tribvh_tri_hit(const float v[3][3], const TriRay *ray)
{
    TriRayPre r;
    if (!tribvh_setup(ray, &r))
        return -1.0f;
    return tribvh_tri_scalar(v[0], v[1], v[2], &r, ray->tmin, ray->tmax);
}
