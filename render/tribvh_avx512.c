/* tribvh_avx512.c: the traversal of tribvh_body.h with AVX-512 (F and VL)
 * on 256-bit vectors: compares write mask registers directly and the
 * children a ray enters are packed to the front by compresses; any-hit
 * batches go as packets of sixteen rays in 512-bit vectors, boxes and
 * triangles alike. Compiled for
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

enum { PACKET = 16, PACKET_STACK = 1024, PACKET_ALONE = 2, PACKET_LEAF = 4 };

/* A packet's rays as the packet leaf test reads them, lane by lane: the
 * watertight test's axes as masks (kz is 0, 1 or 2; kx and ky follow it
 * round the axes, a choice that changes only the signs of the edge
 * functions, never a hit or its distance), the origin and the shear along
 * those axes, and the single-ray set-up of the lanes that have needed it;
 * for closest hits each lane's nearest hit so far (tx, best: distance and
 * triangle index, the lanes of found). */
typedef struct {
    __mmask16 kz0, kz1;
    __m512 okx, oky, okz, sx, sy, sz, tmin, tmax, own_tmin;
    __m512i own;
    TriRay *rays[PACKET];
    uint32_t *hit[PACKET];
    unsigned char *out[PACKET];
    TriRayPre pre[PACKET];
    unsigned have_pre;
    int vec;                 /* the lanes below are set */
    int near[3];
    float org[3][PACKET], inv[3][PACKET], lsx[PACKET], lsy[PACKET], lsz[PACKET], ltmin[PACKET];
    int kz[PACKET];
    float tx[PACKET];
    uint32_t best[PACKET];
    unsigned found;
} Packet;

/* Lane l's single-ray set-up: tribvh_setup's numbers, taken from the
 * packet's vectors once they are made (with kx and ky round the axes from
 * kz, as the packet leaf test takes them). */
static const TriRayPre *lane_pre(Packet *p, int l)
{
    TriRayPre *r = &p->pre[l];
    if (p->have_pre >> l & 1)
        return r;
    p->have_pre |= 1u << l;
    if (!p->vec) {
        tribvh_setup(p->rays[l], r);
        return r;
    }
    for (int a = 0; a < 3; a++) {
        r->org[a] = p->org[a][l];
        r->inv[a] = p->inv[a][l];
        r->near[a] = p->near[a];
        r->near_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * p->near[a] + a));
        r->far_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * (1 - p->near[a]) + a));
    }
    r->flat = 0;
    r->kz = p->kz[l];
    r->kx = r->kz == 2 ? 0 : r->kz + 1;
    r->ky = r->kx == 2 ? 0 : r->kx + 1;
    r->sx = p->lsx[l];
    r->sy = p->lsy[l];
    r->sz = p->lsz[l];
    r->tmin = p->ltmin[l];
    return r;
}

/* Coordinate kz (and kx, ky) of a point, lane by lane. */
static inline __m512 lane_axis(__mmask16 kz0, __mmask16 kz1, float c0, float c1, float c2)
{
    __m512 v = _mm512_set1_ps(c2);
    v = _mm512_mask_mov_ps(v, kz0, _mm512_set1_ps(c0));
    return _mm512_mask_mov_ps(v, kz1, _mm512_set1_ps(c1));
}

/* Leaf ref against the lanes of msk, triangle by triangle in the leaf's
 * order, each in tribvh_tri_scalar's operations on sixteen rays (a lane
 * with an edge function exactly zero redone by it). Any hit: a lane's
 * first triangle hit is the one leaf_any reports; returns the lanes that
 * hit. Closest hit: a lane keeps the least (distance, index) of its hits
 * and what it had (tx, best), as the single-ray traversal does. */
__attribute__((always_inline))
static inline unsigned leaf_packet_k(const TriBvh *tb, uint32_t ref, Packet *p, unsigned msk, const int any)
{
    const TriBvhLeaf *lf = &tb->leaves[(ref & ~TRIBVH_LEAF) >> 3];
    int count = (int)(ref & 7) + 1;
    const __mmask16 k0 = p->kz0, k1 = p->kz1;
    const __m512 zero = _mm512_setzero_ps();
    unsigned done = 0;
    for (int j = 0; j < count && msk; j++) {
        uint32_t prim = lf->prim[j];
        const float *a = &lf->v[0][0][j], *b = &lf->v[1][0][j], *c = &lf->v[2][0][j];
        enum { X = 0, Y = TRIBVH_WIDTH, Z = 2 * TRIBVH_WIDTH };
        __m512 az = _mm512_sub_ps(lane_axis(k0, k1, a[X], a[Y], a[Z]), p->okz);
        __m512 bz = _mm512_sub_ps(lane_axis(k0, k1, b[X], b[Y], b[Z]), p->okz);
        __m512 cz = _mm512_sub_ps(lane_axis(k0, k1, c[X], c[Y], c[Z]), p->okz);
        __m512 ax = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, a[Y], a[Z], a[X]), p->okx),
                                  _mm512_mul_ps(p->sx, az));
        __m512 ay = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, a[Z], a[X], a[Y]), p->oky),
                                  _mm512_mul_ps(p->sy, az));
        __m512 bx = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, b[Y], b[Z], b[X]), p->okx),
                                  _mm512_mul_ps(p->sx, bz));
        __m512 by = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, b[Z], b[X], b[Y]), p->oky),
                                  _mm512_mul_ps(p->sy, bz));
        __m512 cx = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, c[Y], c[Z], c[X]), p->okx),
                                  _mm512_mul_ps(p->sx, cz));
        __m512 cy = _mm512_sub_ps(_mm512_sub_ps(lane_axis(k0, k1, c[Z], c[X], c[Y]), p->oky),
                                  _mm512_mul_ps(p->sy, cz));
        __m512 u = _mm512_sub_ps(_mm512_mul_ps(cx, by), _mm512_mul_ps(cy, bx));
        __m512 v = _mm512_sub_ps(_mm512_mul_ps(ax, cy), _mm512_mul_ps(ay, cx));
        __m512 w = _mm512_sub_ps(_mm512_mul_ps(bx, ay), _mm512_mul_ps(by, ax));
        unsigned edge = (unsigned)(_mm512_cmp_ps_mask(u, zero, _CMP_EQ_OQ) |
                                   _mm512_cmp_ps_mask(v, zero, _CMP_EQ_OQ) |
                                   _mm512_cmp_ps_mask(w, zero, _CMP_EQ_OQ)) & msk;
        unsigned neg = _mm512_cmp_ps_mask(u, zero, _CMP_LT_OQ) | _mm512_cmp_ps_mask(v, zero, _CMP_LT_OQ) |
                       _mm512_cmp_ps_mask(w, zero, _CMP_LT_OQ);
        unsigned pos = _mm512_cmp_ps_mask(u, zero, _CMP_GT_OQ) | _mm512_cmp_ps_mask(v, zero, _CMP_GT_OQ) |
                       _mm512_cmp_ps_mask(w, zero, _CMP_GT_OQ);
        unsigned in = msk & ~edge & ~(neg & pos);
        if (!(in | edge))
            continue;
        __m512 det = _mm512_add_ps(_mm512_add_ps(u, v), w);
        __m512 num = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(u, az), _mm512_mul_ps(v, bz)),
                                   _mm512_mul_ps(w, cz));
        __m512 tv = _mm512_div_ps(_mm512_mul_ps(num, p->sz), det);
        const __m512 range = any ? p->tmax : _mm512_loadu_ps(p->tx);
        unsigned ok = in & ~(unsigned)_mm512_cmp_ps_mask(det, zero, _CMP_EQ_OQ) &
                      _mm512_cmp_ps_mask(tv, p->tmin, _CMP_GT_OQ) &
                      _mm512_cmp_ps_mask(tv, range, _CMP_LE_OQ);
        float t[PACKET];
        _mm512_storeu_ps(t, tv);
        while (edge) {
            int l = __builtin_ctz(edge);
            edge &= edge - 1;
            float ts = tribvh_lane_scalar(lf, j, lane_pre(p, l), p->rays[l]->tmin,
                                          any ? p->rays[l]->tmax : p->tx[l]);
            if (ts >= 0) {
                t[l] = ts;
                ok |= 1u << l;
            }
        }
        if (!ok)
            continue;
        /* the ray's own primitive within own_tmin is passed */
        ok &= ~(unsigned)(_mm512_cmp_epi32_mask(p->own, _mm512_set1_epi32((int)prim), _MM_CMPINT_EQ) &
                          _mm512_cmp_ps_mask(_mm512_loadu_ps(t), p->own_tmin, _CMP_LT_OQ));
        for (unsigned h = ok; h; h &= h - 1) {
            int l = __builtin_ctz(h);
            if (p->rays[l]->seen && !(p->rays[l]->seen[prim] & p->rays[l]->want)) {
                ok &= ~(1u << l);
                continue;
            }
            if (any) {
                p->rays[l]->tmax = t[l];
                *p->hit[l] = lf->idx[j];
                *p->out[l] = 1;
            }
        }
        if (!any) {
            __m512 tt = _mm512_loadu_ps(t);
            __m512i bi = _mm512_loadu_si512(p->best), ji = _mm512_set1_epi32((int)lf->idx[j]);
            __mmask16 better = (__mmask16)ok & (_mm512_cmp_ps_mask(tt, range, _CMP_LT_OQ) |
                                                (_mm512_cmp_ps_mask(tt, range, _CMP_EQ_OQ) &
                                                 _mm512_cmp_epu32_mask(ji, bi, _MM_CMPINT_LT)));
            _mm512_mask_storeu_ps(p->tx, better, tt);
            _mm512_mask_storeu_epi32(p->best, better, ji);
            p->found |= better;
            continue;
        }
        msk &= ~ok;
        done |= ok;
    }
    return done;
}

static unsigned leaf_packet(const TriBvh *tb, uint32_t ref, Packet *p, unsigned msk)
{
    return leaf_packet_k(tb, ref, p, msk, 1);
}

static void leaf_packet_closest(const TriBvh *tb, uint32_t ref, Packet *p, unsigned msk)
{
    leaf_packet_k(tb, ref, p, msk, 0);
}

/* Lane l's closest hit through the subtree under ref alone, against its
 * nearest hit so far. */
static void lane_closest(const TriBvh *tb, Packet *p, int l, uint32_t ref)
{
    TriRay *ray = p->rays[l];
    ray->tmax = p->tx[l];
    uint32_t h;
    if (traverse_from(tb, lane_pre(p, l), ray, &h, 0, ref, p->best[l])) {
        p->tx[l] = ray->tmax;
        p->best[l] = h;
        p->found |= 1u << l;
    }
}

/* Any hit for up to sixteen rays of one direction octant as one packet:
 * each node's children are tested one by one against all the rays still
 * looking (512-bit lanes, the near and far planes those of the octant: the
 * single-ray test's numbers), an inner child pushed with the rays that
 * enter it, a leaf child tested at once (by the packet leaf test when at
 * least PACKET_LEAF rays enter it, else by each ray alone); a node that at
 * most PACKET_ALONE rays enter is left to each of those rays alone
 * (traverse_from, the single-ray traversal), as is a ray that does not
 * move along some axis. Closest hits the same way, except that every child
 * entered is pushed (leaves too), nearest on top by the least entry
 * distance of its rays, a popped entry's rays that have found a hit nearer
 * than it dropped, and each ray keeps its nearest hit until the end. */
__attribute__((always_inline))
static inline void trace_packet(const TriBvh *tb, TriRay *all, const int *idx, int m, uint32_t *all_hit,
                                unsigned char *all_out, const int any)
{
    Packet p;
    p.have_pre = 0;
    p.vec = 0;
    p.found = 0;
    float f[11][PACKET];
    uint32_t own[PACKET];
    for (int l = 0; l < PACKET; l++) {
        const TriRay *r = &all[idx[l < m ? l : 0]];
        p.rays[l] = &all[idx[l < m ? l : 0]];
        p.hit[l] = &all_hit[idx[l < m ? l : 0]];
        p.out[l] = &all_out[idx[l < m ? l : 0]];
        for (int a = 0; a < 3; a++) {
            f[a][l] = r->org[a];
            f[3 + a][l] = r->dir[a];
        }
        f[6][l] = r->tmin;
        f[7][l] = r->tmax;
        f[8][l] = r->own_tmin;
        own[l] = r->own;
    }
    for (int l = 0; l < m; l++)
        *p.out[l] = 0;
    const __mmask16 lanes = (__mmask16)((1u << m) - 1);
    const __m512 inf = _mm512_set1_ps(INFINITY);
    __m512 o[3], d[3], ad[3];
    __mmask16 ok = _mm512_cmp_ps_mask(_mm512_loadu_ps(f[6]), _mm512_loadu_ps(f[7]), _CMP_LE_OQ) & lanes;
    __mmask16 flat = 0;
    for (int a = 0; a < 3; a++) {
        o[a] = _mm512_loadu_ps(f[a]);
        d[a] = _mm512_loadu_ps(f[3 + a]);
        ad[a] = _mm512_abs_ps(d[a]);
        ok &= _mm512_cmp_ps_mask(_mm512_abs_ps(o[a]), inf, _CMP_LT_OQ) &
              _mm512_cmp_ps_mask(ad[a], inf, _CMP_LT_OQ);
        flat |= _mm512_cmp_ps_mask(ad[a], _mm512_set1_ps(1e-30f), _CMP_LT_OQ);
    }
    /* not moving along an axis: alone (node_hits_flat) */
    for (unsigned a = ok & flat; a; a &= a - 1) {
        int l = __builtin_ctz(a);
        *p.out[l] = (unsigned char)traverse_from(tb, lane_pre(&p, l), p.rays[l], p.hit[l], any, tb->root,
                                                 UINT32_MAX);
    }
    unsigned active = ok & ~flat;
    if (!active)
        return;
    /* one octant (as the batch makes them): each axis's near plane is the
     * same for every ray; rays of several octants go alone */
    int near[3];
    int mixed = 0;
    for (int a = 0; a < 3; a++) {
        unsigned negm = _mm512_cmp_ps_mask(d[a], _mm512_setzero_ps(), _CMP_LT_OQ) & active;
        near[a] = negm != 0;
        mixed |= negm != 0 && negm != active;
    }
    if (mixed) {
        for (unsigned a = active; a; a &= a - 1) {
            int l = __builtin_ctz(a);
            *p.out[l] = (unsigned char)traverse_from(tb, lane_pre(&p, l), p.rays[l], p.hit[l], any, tb->root,
                                                 UINT32_MAX);
        }
        return;
    }
    __m512 inv[3];
    for (int a = 0; a < 3; a++)
        inv[a] = _mm512_div_ps(_mm512_set1_ps(1.0f), d[a]);
    /* tribvh_setup's axes: kz the largest |d| */
    __mmask16 xy = _mm512_cmp_ps_mask(ad[0], ad[1], _CMP_GT_OQ);
    p.kz0 = xy & _mm512_cmp_ps_mask(ad[0], ad[2], _CMP_GT_OQ);
    p.kz1 = ~xy & _mm512_cmp_ps_mask(ad[1], ad[2], _CMP_GT_OQ);
    __m512 dkz = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[2], p.kz0, d[0]), p.kz1, d[1]);
    __m512 dkx = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[0], p.kz0, d[1]), p.kz1, d[2]);
    __m512 dky = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[1], p.kz0, d[2]), p.kz1, d[0]);
    p.okz = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[2], p.kz0, o[0]), p.kz1, o[1]);
    p.okx = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[0], p.kz0, o[1]), p.kz1, o[2]);
    p.oky = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[1], p.kz0, o[2]), p.kz1, o[0]);
    p.sz = _mm512_div_ps(_mm512_set1_ps(1.0f), dkz);
    p.sx = _mm512_mul_ps(dkx, p.sz);
    p.sy = _mm512_mul_ps(dky, p.sz);
    p.tmin = _mm512_loadu_ps(f[6]);
    p.tmax = _mm512_loadu_ps(f[7]);
    _mm512_storeu_ps(p.tx, p.tmax);
    _mm512_storeu_si512(p.best, _mm512_set1_epi32(-1));
    p.own_tmin = _mm512_loadu_ps(f[8]);
    p.own = _mm512_loadu_si512(own);
    for (int a = 0; a < 3; a++) {
        p.near[a] = near[a];
        _mm512_storeu_ps(p.org[a], o[a]);
        _mm512_storeu_ps(p.inv[a], inv[a]);
    }
    _mm512_storeu_ps(p.lsx, p.sx);
    _mm512_storeu_ps(p.lsy, p.sy);
    _mm512_storeu_ps(p.lsz, p.sz);
    _mm512_storeu_ps(p.ltmin, _mm512_max_ps(p.tmin, _mm512_setzero_ps()));
    _mm512_storeu_si512(p.kz, _mm512_mask_mov_epi32(_mm512_mask_mov_epi32(_mm512_set1_epi32(2), p.kz0,
                                                                          _mm512_setzero_si512()),
                                                    p.kz1, _mm512_set1_epi32(1)));
    p.vec = 1;
    const __m512 Ox = o[0], Oy = o[1], Oz = o[2];
    const __m512 Ix = inv[0], Iy = inv[1], Iz = inv[2];
    const __m512 Tn = _mm512_loadu_ps(p.ltmin);
    const __m512 shrink = _mm512_set1_ps(TRIBVH_ENTRY_SHRINK), grow = _mm512_set1_ps(TRIBVH_SLAB_GROW);
    uint32_t st_ref[PACKET_STACK];
    uint16_t st_mask[PACKET_STACK];
    float st_t[PACKET_STACK];
    int sp = 0;
    st_ref[sp] = tb->root;
    st_t[sp] = 0;
    st_mask[sp++] = (uint16_t)active;
    while (sp > 0 && active) {
        sp--;
        uint32_t ref = st_ref[sp];
        unsigned msk = st_mask[sp] & active;
        if (!any)
            msk &= _mm512_cmp_ps_mask(_mm512_set1_ps(st_t[sp]), _mm512_loadu_ps(p.tx), _CMP_LE_OQ);
        if (!msk)
            continue;
        if (!any && (ref & TRIBVH_LEAF) && __builtin_popcount(msk) >= PACKET_LEAF) {
            leaf_packet_closest(tb, ref, &p, msk);
            continue;
        }
        if (any && (ref & TRIBVH_LEAF)) {
            active &= ~leaf_packet(tb, ref, &p, msk);
            continue;
        }
        if (__builtin_popcount(msk) <= PACKET_ALONE || (ref & TRIBVH_LEAF)) {
            while (msk) {
                int l = __builtin_ctz(msk);
                msk &= msk - 1;
                if (!any) {
                    lane_closest(tb, &p, l, ref);
                } else if (traverse_from(tb, lane_pre(&p, l), p.rays[l], p.hit[l], 1, ref, UINT32_MAX)) {
                    *p.out[l] = 1;
                    active &= ~(1u << l);
                }
            }
            continue;
        }
        const __m512 Tx = any ? p.tmax : _mm512_loadu_ps(p.tx);
        float ck[TRIBVH_WIDTH];
        uint32_t cr[TRIBVH_WIDTH];
        unsigned cm[TRIBVH_WIDTH];
        int nc = 0;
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
            __m512 e0s = _mm512_mul_ps(e0, shrink);
            unsigned em = _mm512_mask_cmp_ps_mask((__mmask16)msk, e0s, e1, _CMP_LE_OQ);
            if (!em)
                continue;
            uint32_t ch = nd->child[c];
            if (!any) {
                /* far to near, the nearest pushed last */
                float key = _mm512_mask_reduce_min_ps((__mmask16)em, e0s);
                int j = nc++;
                while (j > 0 && ck[j - 1] < key) {
                    ck[j] = ck[j - 1];
                    cr[j] = cr[j - 1];
                    cm[j] = cm[j - 1];
                    j--;
                }
                ck[j] = key;
                cr[j] = ch;
                cm[j] = em;
                continue;
            }
            if (!(ch & TRIBVH_LEAF)) {
                st_ref[sp] = ch;
                st_mask[sp++] = (uint16_t)em;
                continue;
            }
            unsigned hit;
            if (__builtin_popcount(em) >= PACKET_LEAF) {
                hit = leaf_packet(tb, ch, &p, em);
            } else {
                hit = 0;
                for (unsigned e = em; e; e &= e - 1) {
                    int l = __builtin_ctz(e);
                    if (leaf_any(tb, ch, lane_pre(&p, l), p.rays[l], p.rays[l]->tmin,
                                 p.rays[l]->tmax, p.hit[l])) {
                        *p.out[l] = 1;
                        hit |= 1u << l;
                    }
                }
            }
            active &= ~hit;
            msk &= ~hit;
            if (!msk)
                break;
        }
        for (int j = 0; j < nc; j++) {
            st_ref[sp] = cr[j];
            st_t[sp] = ck[j];
            st_mask[sp++] = (uint16_t)cm[j];
        }
    }
    if (!any)
        for (unsigned fd = p.found; fd; fd &= fd - 1) {
            int l = __builtin_ctz(fd);
            p.rays[l]->tmax = p.tx[l];
            *p.hit[l] = p.best[l];
            *p.out[l] = 1;
        }
}

static void any_packet(const TriBvh *tb, TriRay *all, const int *idx, int m, uint32_t *all_hit,
                       unsigned char *all_out)
{
    trace_packet(tb, all, idx, m, all_hit, all_out, 1);
}

static void closest_packet(const TriBvh *tb, TriRay *all, const int *idx, int m, uint32_t *all_hit,
                           unsigned char *all_out)
{
    trace_packet(tb, all, idx, m, all_hit, all_out, 0);
}

/* The rays in packets of one direction octant each, so that a packet's
 * rays cross the boxes the same way round. */
static void trace_batch(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out,
                        void (*packet)(const TriBvh *, TriRay *, const int *, int, uint32_t *,
                                       unsigned char *))
{
    if (tb->ntris == 0) {
        for (int i = 0; i < n; i++)
            out[i] = 0;
        return;
    }
    enum { CHUNK = 1024 };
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
                packet(tb, rays, idx + p, count[o] - p < PACKET ? count[o] - p : PACKET, hit, out);
    }
}

void tribvh_any_batch_avx512(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    trace_batch(tb, rays, n, hit, out, any_packet);
}

void tribvh_closest_batch_avx512(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    trace_batch(tb, rays, n, hit, out, closest_packet);
}
#endif
