/* tribvh_avx512.c: the traversal of tribvh_body.h with AVX-512 (F and VL)
 * on 256-bit vectors: compares write mask registers directly and the
 * children a ray enters are packed to the front by compresses; any-hit
 * batches go as packets of sixteen rays in 512-bit vectors. Compiled for
 * AVX-512 whatever the build's flags; tribvh.c calls it only on a
 * processor that has it. Empty elsewhere than x86-64. */
#include <string.h>
#include "tribvh_impl.h"

#if defined(__x86_64__)
#pragma GCC target("avx2,avx512f,avx512vl")
#include <immintrin.h>

typedef __m256 V;

static inline V v_load(const float *p) { return _mm256_load_ps(p); }
static inline void v_store(float *p, V v) { _mm256_storeu_ps(p, v); }
static inline V v_set1(float x) { return _mm256_set1_ps(x); }
static inline V v_add(V a, V b) { return _mm256_add_ps(a, b); }
static inline V v_sub(V a, V b) { return _mm256_sub_ps(a, b); }
static inline V v_mul(V a, V b) { return _mm256_mul_ps(a, b); }
static inline V v_div(V a, V b) { return _mm256_div_ps(a, b); }
static inline V v_min(V a, V b) { return _mm256_min_ps(a, b); }
static inline V v_max(V a, V b) { return _mm256_max_ps(a, b); }
static inline unsigned m_le(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_LE_OQ); }
static inline unsigned m_lt(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_LT_OQ); }
static inline unsigned m_gt(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_GT_OQ); }
static inline unsigned m_eq(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_EQ_OQ); }

static inline int pack_hits(unsigned m, V tn, const uint32_t *child, float *tt, uint32_t *cc)
{
    _mm256_storeu_ps(tt, _mm256_maskz_compress_ps((__mmask8)m, tn));
    _mm256_storeu_si256((__m256i *)cc, _mm256_maskz_compress_epi32(
                            (__mmask8)m, _mm256_load_si256((const __m256i *)child)));
    return __builtin_popcount(m);
}

#define TRIBVH_FN(name) tribvh_##name##_avx512
#include "tribvh_body.h"

enum { PACKET = 16, PACKET_STACK = 1024, PACKET_ALONE = 2 };

/* Any hit for up to sixteen rays as one packet: each node's children are
 * tested one by one against all the rays still looking (512-bit lanes, the
 * near and far planes those of the packet's direction octant: the
 * single-ray test's numbers), a child pushed with the rays that enter it;
 * a leaf, or a node that at most PACKET_ALONE rays enter, is left to each
 * of those rays alone (traverse_from, the single-ray traversal), as is a
 * ray that does not move along some axis. */
static void any_packet(const TriBvh *tb, TriRay *all, const int *idx, int m, uint32_t *all_hit,
                       unsigned char *all_out)
{
    TriRay *rays[PACKET];
    uint32_t *hit[PACKET];
    unsigned char *out[PACKET];
    for (int l = 0; l < m; l++) {
        rays[l] = &all[idx[l]];
        hit[l] = &all_hit[idx[l]];
        out[l] = &all_out[idx[l]];
    }
    TriRayPre pre[PACKET];
    float ox[PACKET], oy[PACKET], oz[PACKET], ix[PACKET], iy[PACKET], iz[PACKET];
    float tn[PACKET], tx[PACKET];
    unsigned active = 0;
    for (int l = 0; l < PACKET; l++) {
        ox[l] = oy[l] = oz[l] = ix[l] = iy[l] = iz[l] = tn[l] = tx[l] = 0;
        if (l >= m)
            continue;
        *out[l] = 0;
        if (!tribvh_setup(rays[l], &pre[l]))
            continue;
        if (pre[l].flat) {      /* not moving along an axis: alone (node_hits_flat) */
            *out[l] = (unsigned char)traverse_from(tb, &pre[l], rays[l], hit[l], 1, tb->root);
            continue;
        }
        ox[l] = pre[l].org[0];
        oy[l] = pre[l].org[1];
        oz[l] = pre[l].org[2];
        ix[l] = pre[l].inv[0];
        iy[l] = pre[l].inv[1];
        iz[l] = pre[l].inv[2];
        tn[l] = pre[l].tmin;
        tx[l] = rays[l]->tmax;
        active |= 1u << l;
    }
    if (!active)
        return;
    /* one octant (as the batch makes them): each axis's near plane is the
     * same for every ray; rays of several octants go alone */
    int near[3] = { -1, -1, -1 }, mixed = 0;
    for (unsigned a = active; a; a &= a - 1) {
        int l = __builtin_ctz(a);
        for (int k = 0; k < 3; k++) {
            if (near[k] < 0)
                near[k] = pre[l].near[k];
            mixed |= near[k] != pre[l].near[k];
        }
    }
    if (mixed) {
        for (unsigned a = active; a; a &= a - 1) {
            int l = __builtin_ctz(a);
            *out[l] = (unsigned char)traverse_from(tb, &pre[l], rays[l], hit[l], 1, tb->root);
        }
        return;
    }
    const __m512 Ox = _mm512_loadu_ps(ox), Oy = _mm512_loadu_ps(oy), Oz = _mm512_loadu_ps(oz);
    const __m512 Ix = _mm512_loadu_ps(ix), Iy = _mm512_loadu_ps(iy), Iz = _mm512_loadu_ps(iz);
    const __m512 Tn = _mm512_loadu_ps(tn), Tx = _mm512_loadu_ps(tx);
    const __m512 shrink = _mm512_set1_ps(TRIBVH_ENTRY_SHRINK), grow = _mm512_set1_ps(TRIBVH_SLAB_GROW);
    uint32_t st_ref[PACKET_STACK];
    uint16_t st_mask[PACKET_STACK];
    int sp = 0;
    st_ref[sp] = tb->root;
    st_mask[sp++] = (uint16_t)active;
    while (sp > 0 && active) {
        sp--;
        uint32_t ref = st_ref[sp];
        unsigned msk = st_mask[sp] & active;
        if (!msk)
            continue;
        if (ref & TRIBVH_LEAF) {
            while (msk) {
                int l = __builtin_ctz(msk);
                msk &= msk - 1;
                if (leaf_any(tb, ref, &pre[l], rays[l], rays[l]->tmin, rays[l]->tmax, hit[l])) {
                    *out[l] = 1;
                    active &= ~(1u << l);
                }
            }
            continue;
        }
        if (__builtin_popcount(msk) <= PACKET_ALONE) {
            while (msk) {
                int l = __builtin_ctz(msk);
                msk &= msk - 1;
                if (traverse_from(tb, &pre[l], rays[l], hit[l], 1, ref)) {
                    *out[l] = 1;
                    active &= ~(1u << l);
                }
            }
            continue;
        }
        const TriBvhNode *nd = &tb->nodes[ref];
        for (int c = 0; c < TRIBVH_WIDTH; c++) {
            if (nd->b[0][0][c] == INFINITY && nd->b[1][0][c] == -INFINITY)
                break;          /* an empty slot: the ones after it are too */
            __m512 nx = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[near[0]][0][c]), Ox), Ix);
            __m512 fx = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[1 - near[0]][0][c]), Ox), Ix);
            __m512 ny = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[near[1]][1][c]), Oy), Iy);
            __m512 fy = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[1 - near[1]][1][c]), Oy), Iy);
            __m512 nz = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[near[2]][2][c]), Oz), Iz);
            __m512 fz = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(nd->b[1 - near[2]][2][c]), Oz), Iz);
            __m512 e0 = _mm512_max_ps(_mm512_max_ps(_mm512_max_ps(nx, ny), nz), Tn);
            __m512 e1 = _mm512_min_ps(_mm512_mul_ps(_mm512_min_ps(_mm512_min_ps(fx, fy), fz), grow), Tx);
            unsigned em = _mm512_mask_cmp_ps_mask((__mmask16)msk, _mm512_mul_ps(e0, shrink), e1,
                                                  _CMP_LE_OQ);
            if (!em)
                continue;
            uint32_t ch = nd->child[c];
            if (!(ch & TRIBVH_LEAF)) {
                st_ref[sp] = ch;
                st_mask[sp++] = (uint16_t)em;
                continue;
            }
            while (em) {        /* leaves at once: a hit ends a ray */
                int l = __builtin_ctz(em);
                em &= em - 1;
                if (leaf_any(tb, ch, &pre[l], rays[l], rays[l]->tmin, rays[l]->tmax, hit[l])) {
                    *out[l] = 1;
                    active &= ~(1u << l);
                    msk &= ~(1u << l);
                }
            }
            if (!msk)
                break;
        }
    }
}

/* The rays in packets of one direction octant each, so that a packet's
 * rays cross the boxes the same way round. */
void tribvh_any_batch_avx512(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    if (tb->ntris == 0) {
        for (int i = 0; i < n; i++)
            out[i] = 0;
        return;
    }
    enum { CHUNK = 256 };
    int idx[CHUNK];
    for (int first = 0; first < n; first += CHUNK) {
        int m = n - first < CHUNK ? n - first : CHUNK;
        int count[9] = { 0 };
        unsigned char oct[CHUNK];
        for (int i = 0; i < m; i++) {
            const float *d = rays[first + i].dir;
            oct[i] = (unsigned char)((d[0] < 0) | (d[1] < 0) << 1 | (d[2] < 0) << 2);
            count[oct[i] + 1]++;
        }
        for (int o = 0; o < 8; o++)
            count[o + 1] += count[o];
        int start[8];
        memcpy(start, count, sizeof start);
        for (int i = 0; i < m; i++)
            idx[count[oct[i]]++] = first + i;
        for (int o = 0; o < 8; o++)
            for (int p = start[o]; p < count[o]; p += PACKET)
                any_packet(tb, rays, idx + p, count[o] - p < PACKET ? count[o] - p : PACKET, hit, out);
    }
}
#endif
