/* tribvh.c: building the eight-wide BVH of tribvh.h from a binary one, and
 * choosing the traversal build the processor runs.
 *
 * The collapse starts from a binary node's two children and, while there
 * are fewer than eight, opens the child of largest surface area that is
 * still an interior node of more than eight triangles, putting its two
 * children in its place (the surface area heuristic's rule for which boxes
 * are worth a test). A child of at most eight triangles becomes one leaf:
 * the binary subtree's triangles are one contiguous run of the leaf order.
 * A binary leaf of more than eight (only with BvhOptions.max_leaf above 8)
 * becomes a node of leaves that share its box. */
#include "tribvh.h"
#include "tribvh_impl.h"

#include <stdlib.h>
#include <string.h>
#include "../base/base.h"

typedef struct {
    const Bvh *bvh;
    const float (*tri)[3][3];
    const uint32_t *prim;
    uint32_t *count, *first;    /* per binary node: triangles under it, the first of them */
    SL_BUF(TriBvhNode) nodes;
    SL_BUF(TriBvhLeaf) leaves;
    int bad;
} Collapse;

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

static float half_area(const BvhNode *n)
{
    float dx = n->b[1][0] - n->b[0][0], dy = n->b[1][1] - n->b[0][1], dz = n->b[1][2] - n->b[0][2];
    return dx * dy + dy * dz + dz * dx;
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

/* The child reference for binary node ni. */
static uint32_t collapse(Collapse *c, uint32_t ni)
{
    const BvhNode *bn = &c->bvh->nodes[ni];
    if (c->count[ni] <= TRIBVH_WIDTH)
        return make_leaf(c, c->first[ni], c->count[ni]);
    if (bn->count)
        return wide_leaf(c, bn, bn->index, bn->count);
    uint32_t kids[TRIBVH_WIDTH] = { bn->index, bn->index + 1 };
    int nk = 2;
    while (nk < TRIBVH_WIDTH) {
        int open = -1;
        float best = -1;
        for (int i = 0; i < nk; i++) {
            const BvhNode *k = &c->bvh->nodes[kids[i]];
            if (k->count || c->count[kids[i]] <= TRIBVH_WIDTH)
                continue;
            float a = half_area(k);
            if (!(a <= best)) {
                best = a;
                open = i;
            }
        }
        if (open < 0)
            break;
        uint32_t o = kids[open];
        kids[open] = c->bvh->nodes[o].index;
        kids[nk++] = c->bvh->nodes[o].index + 1;
    }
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

static void *aligned_copy(const void *src, size_t bytes, void **mem)
{
    *mem = sl_malloc(bytes + 64);
    void *p = (void *)(((uintptr_t)*mem + 63) & ~(uintptr_t)63);
    if (bytes)
        memcpy(p, src, bytes);
    return p;
}

static const TriBvhFns fns_generic = { tribvh_closest_generic, tribvh_any_generic,
                                       tribvh_any_batch_generic, tribvh_closest_batch_generic };
#if defined(__x86_64__)
static const TriBvhFns fns_avx2 = { tribvh_closest_avx2, tribvh_any_avx2,
                                       tribvh_any_batch_avx2, tribvh_closest_batch_avx2 };
static const TriBvhFns fns_avx512 = { tribvh_closest_avx512, tribvh_any_avx512,
                                       tribvh_any_batch_avx512, tribvh_closest_batch_avx512 };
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
    if (best == TRIBVH_AVX2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl"))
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
    tb->fns = isa_fns(tribvh_isa());
    if (bvh->nnodes == 0 || bvh->nprims == 0)
        return 0;
    Collapse c;
    memset(&c, 0, sizeof c);
    c.bvh = bvh;
    c.tri = tri;
    c.prim = prim;
    c.count = sl_malloc((size_t)bvh->nnodes * sizeof *c.count);
    c.first = sl_malloc((size_t)bvh->nnodes * sizeof *c.first);
    subtree_counts(&c, 0);
    tb->root = collapse(&c, 0);
    sl_free(c.count);
    sl_free(c.first);
    tb->nodes = aligned_copy(c.nodes.data, (size_t)c.nodes.len * sizeof *c.nodes.data, &tb->node_mem);
    tb->leaves = aligned_copy(c.leaves.data, (size_t)c.leaves.len * sizeof *c.leaves.data,
                              &tb->leaf_mem);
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
    sl_free(tb->node_mem);
    sl_free(tb->leaf_mem);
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

void tribvh_any_batch(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    if (tb->fns) {
        tb->fns->any_batch(tb, rays, n, hit, out);
        return;
    }
    for (int i = 0; i < n; i++)
        out[i] = 0;
}

float tribvh_tri_hit(const float v[3][3], const TriRay *ray)
{
    TriRayPre r;
    if (!tribvh_setup(ray, &r))
        return -1.0f;
    return tribvh_tri_scalar(v[0], v[1], v[2], &r, ray->tmin, ray->tmax);
}
