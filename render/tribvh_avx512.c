/* tribvh_avx512.c: the traversal of tribvh_body.h with AVX-512 (F and VL)
 * on 256-bit vectors: compares write mask registers directly and the
 * children a ray enters are packed to the front by compresses; batches go
 * as packets of sixteen rays in 512-bit vectors, boxes and triangles
 * alike, and any-hit batches also as streams of up to 64 rays that walk
 * the tree together (tribvh_any_rays_avx512 chooses). Compiled for
 * AVX-512 (and BMI2) whatever the build's flags; tribvh.c calls it only on
 * a processor that has them. Empty elsewhere than x86-64. */
#include <string.h>
#include "tribvh_impl.h"

#if defined(__x86_64__)
#pragma GCC target("avx2,bmi2,avx512f,avx512vl")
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

/* Rays of an any-hit batch (tribvh_any_rays) as traced, sorted by
 * octant: ray i is the batch's ray idx[i], whose answers go to t, hit and
 * out. */
typedef struct {
    const TriRays *r;
    const int *idx;
    float *t;
    uint32_t *hit;
    unsigned char *out;
} AnyRays;

/* Ray i hit triangle tri at distance t. */
static inline void any_found(const AnyRays *ab, int i, float t, uint32_t tri)
{
    int j = ab->idx[i];
    ab->t[j] = t;
    ab->hit[j] = tri;
    ab->out[j] = 1;
}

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
    /* closest hits: lane l's record and answer */
    TriRay *rays[PACKET];
    uint32_t *hit[PACKET];
    unsigned char *out[PACKET];
    /* any hits: the batch, lane l its ray ray[l], as a record in lr[l]
     * once a single-ray test has needed one (the lanes of have_ray) */
    const AnyRays *ab;
    int ray[PACKET];
    unsigned have_ray;
    TriRay lr[PACKET];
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

/* Lane l's ray as a record, for the single-ray tests. */
static TriRay *lane_ray(Packet *p, int l)
{
    if (!p->ab)
        return p->rays[l];
    if (!(p->have_ray >> l & 1)) {
        p->have_ray |= 1u << l;
        tribvh_rays_get(p->ab->r, p->ray[l], &p->lr[l]);
    }
    return &p->lr[l];
}

/* Whether lane l's ray sees primitive prim. */
static inline int lane_sees(const Packet *p, int l, uint32_t prim)
{
    const uint8_t *seen = p->ab ? p->ab->r->seen : p->rays[l]->seen;
    uint8_t want = p->ab ? p->ab->r->want : p->rays[l]->want;
    return !seen || (seen[prim] & want);
}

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
        tribvh_setup(lane_ray(p, l), r);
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
            const TriRay *ray = lane_ray(p, l);
            float ts = tribvh_lane_scalar(lf, j, lane_pre(p, l), ray->tmin, any ? ray->tmax : p->tx[l]);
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
            if (!lane_sees(p, l, prim)) {
                ok &= ~(1u << l);
                continue;
            }
            if (any)
                any_found(p->ab, p->ray[l], t[l], lf->idx[j]);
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

/* Sixteen rays as vectors, lane l ray idx[l] (lanes from m on repeat the
 * first): origin, direction and its magnitude, the segment, the own
 * primitive; ok the lanes below m with a finite origin and direction and
 * tmin <= tmax, flat those not moving along some axis. */
typedef struct {
    __m512 o[3], d[3], ad[3], tmin, tmax, own_tmin;
    __m512i own;
    __mmask16 ok, flat;
} PacketRays;

static inline void packet_rays_check(PacketRays *v, int m)
{
    const __mmask16 lanes = (__mmask16)((1u << m) - 1);
    const __m512 inf = _mm512_set1_ps(INFINITY);
    v->ok = _mm512_cmp_ps_mask(v->tmin, v->tmax, _CMP_LE_OQ) & lanes;
    v->flat = 0;
    for (int a = 0; a < 3; a++) {
        v->ad[a] = _mm512_abs_ps(v->d[a]);
        v->ok &= _mm512_cmp_ps_mask(_mm512_abs_ps(v->o[a]), inf, _CMP_LT_OQ) &
                 _mm512_cmp_ps_mask(v->ad[a], inf, _CMP_LT_OQ);
        v->flat |= _mm512_cmp_ps_mask(v->ad[a], _mm512_set1_ps(1e-30f), _CMP_LT_OQ);
    }
}

/* The same of rays first .. first + m of an any-hit batch. */
static inline void packet_rays_of(const TriRays *r, int first, int m, PacketRays *v)
{
    const __mmask16 lanes = (__mmask16)((1u << m) - 1);
#define PACKET_LOAD(q) _mm512_mask_loadu_ps(_mm512_set1_ps((q)[first]), lanes, (q) + first)
    for (int a = 0; a < 3; a++) {
        v->o[a] = PACKET_LOAD(r->org[a]);
        v->d[a] = PACKET_LOAD(r->dir[a]);
    }
    v->tmin = r->tmin ? PACKET_LOAD(r->tmin) : _mm512_setzero_ps();
    v->tmax = r->tmax ? PACKET_LOAD(r->tmax) : _mm512_set1_ps(INFINITY);
    v->own_tmin = r->own_tmin ? PACKET_LOAD(r->own_tmin) : _mm512_setzero_ps();
#undef PACKET_LOAD
    v->own = r->own ? _mm512_mask_loadu_epi32(_mm512_set1_epi32((int)r->own[first]), lanes, r->own + first)
                    : _mm512_set1_epi32(-1);
    packet_rays_check(v, m);
}

static inline void packet_rays(const TriRay *all, const int *idx, int m, PacketRays *v)
{
    float f[9][PACKET];
    uint32_t own[PACKET];
    for (int l = 0; l < PACKET; l++) {
        const TriRay *r = &all[idx[l < m ? l : 0]];
        for (int a = 0; a < 3; a++) {
            f[a][l] = r->org[a];
            f[3 + a][l] = r->dir[a];
        }
        f[6][l] = r->tmin;
        f[7][l] = r->tmax;
        f[8][l] = r->own_tmin;
        own[l] = r->own;
    }
    v->tmin = _mm512_loadu_ps(f[6]);
    v->tmax = _mm512_loadu_ps(f[7]);
    v->own_tmin = _mm512_loadu_ps(f[8]);
    v->own = _mm512_loadu_si512(own);
    for (int a = 0; a < 3; a++) {
        v->o[a] = _mm512_loadu_ps(f[a]);
        v->d[a] = _mm512_loadu_ps(f[3 + a]);
    }
    packet_rays_check(v, m);
}

/* The packet leaf test's numbers of rays v: tribvh_setup's axes (kz the
 * largest |d|, kx and ky round the axes from it) as masks and as 0, 1, 2,
 * the origin along them and the shear. */
typedef struct {
    __mmask16 kz0, kz1;
    __m512i kz;
    __m512 okx, oky, okz, sx, sy, sz;
} PacketAxes;

static inline void packet_axes(const PacketRays *v, PacketAxes *x)
{
    const __m512 *o = v->o, *d = v->d, *ad = v->ad;
    __mmask16 xy = _mm512_cmp_ps_mask(ad[0], ad[1], _CMP_GT_OQ);
    x->kz0 = xy & _mm512_cmp_ps_mask(ad[0], ad[2], _CMP_GT_OQ);
    x->kz1 = ~xy & _mm512_cmp_ps_mask(ad[1], ad[2], _CMP_GT_OQ);
    x->kz = _mm512_mask_mov_epi32(_mm512_mask_mov_epi32(_mm512_set1_epi32(2), x->kz0, _mm512_setzero_si512()),
                                  x->kz1, _mm512_set1_epi32(1));
    __m512 dkz = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[2], x->kz0, d[0]), x->kz1, d[1]);
    __m512 dkx = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[0], x->kz0, d[1]), x->kz1, d[2]);
    __m512 dky = _mm512_mask_mov_ps(_mm512_mask_mov_ps(d[1], x->kz0, d[2]), x->kz1, d[0]);
    x->okz = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[2], x->kz0, o[0]), x->kz1, o[1]);
    x->okx = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[0], x->kz0, o[1]), x->kz1, o[2]);
    x->oky = _mm512_mask_mov_ps(_mm512_mask_mov_ps(o[1], x->kz0, o[2]), x->kz1, o[0]);
    x->sz = _mm512_div_ps(_mm512_set1_ps(1.0f), dkz);
    x->sx = _mm512_mul_ps(dkx, x->sz);
    x->sy = _mm512_mul_ps(dky, x->sz);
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
/* Lane l of an any-hit packet through the subtree under ref alone;
 * whether it hit. */
static int lane_any(const TriBvh *tb, Packet *p, int l, uint32_t ref)
{
    TriRay *ray = lane_ray(p, l);
    uint32_t h;
    if (!traverse_from(tb, lane_pre(p, l), ray, &h, 1, ref, UINT32_MAX))
        return 0;
    any_found(p->ab, p->ray[l], ray->tmax, h);
    return 1;
}

/* Lane l of a packet from the root alone: closest hits to its record,
 * any hits to the batch's answers. */
static inline void lane_alone(const TriBvh *tb, Packet *p, int l, const int any)
{
    if (any)
        lane_any(tb, p, l, tb->root);
    else
        *p->out[l] = (unsigned char)traverse_from(tb, lane_pre(p, l), p->rays[l], p->hit[l], 0, tb->root,
                                                  UINT32_MAX);
}

/* The packet of rays first .. first + m of any-hit batch ab (any), or of
 * records idx[0 .. m) of all with their answers in all_hit and all_out
 * (closest). */
__attribute__((always_inline))
static inline void trace_packet(const TriBvh *tb, const AnyRays *ab, int first, TriRay *all, const int *idx,
                                int m, uint32_t *all_hit, unsigned char *all_out, const int any)
{
    Packet p;
    p.have_pre = 0;
    p.vec = 0;
    p.found = 0;
    p.ab = NULL;
    PacketRays v;
    if (any) {
        p.ab = ab;
        p.have_ray = 0;
        for (int l = 0; l < PACKET; l++)
            p.ray[l] = first + (l < m ? l : 0);
        packet_rays_of(ab->r, first, m, &v);
    } else {
        for (int l = 0; l < PACKET; l++) {
            p.rays[l] = &all[idx[l < m ? l : 0]];
            p.hit[l] = &all_hit[idx[l < m ? l : 0]];
            p.out[l] = &all_out[idx[l < m ? l : 0]];
        }
        for (int l = 0; l < m; l++)
            *p.out[l] = 0;
        packet_rays(all, idx, m, &v);
    }
    const __m512 *o = v.o, *d = v.d;
    const __mmask16 ok = v.ok, flat = v.flat;
    /* not moving along an axis: alone (node_hits_flat) */
    for (unsigned a = ok & flat; a; a &= a - 1)
        lane_alone(tb, &p, __builtin_ctz(a), any);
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
        for (unsigned a = active; a; a &= a - 1)
            lane_alone(tb, &p, __builtin_ctz(a), any);
        return;
    }
    __m512 inv[3];
    for (int a = 0; a < 3; a++)
        inv[a] = _mm512_div_ps(_mm512_set1_ps(1.0f), d[a]);
    PacketAxes ax;
    packet_axes(&v, &ax);
    p.kz0 = ax.kz0;
    p.kz1 = ax.kz1;
    p.okx = ax.okx;
    p.oky = ax.oky;
    p.okz = ax.okz;
    p.sx = ax.sx;
    p.sy = ax.sy;
    p.sz = ax.sz;
    p.tmin = v.tmin;
    p.tmax = v.tmax;
    _mm512_storeu_ps(p.tx, p.tmax);
    _mm512_storeu_si512(p.best, _mm512_set1_epi32(-1));
    p.own_tmin = v.own_tmin;
    p.own = v.own;
    for (int a = 0; a < 3; a++) {
        p.near[a] = near[a];
        _mm512_storeu_ps(p.org[a], o[a]);
        _mm512_storeu_ps(p.inv[a], inv[a]);
    }
    _mm512_storeu_ps(p.lsx, p.sx);
    _mm512_storeu_ps(p.lsy, p.sy);
    _mm512_storeu_ps(p.lsz, p.sz);
    _mm512_storeu_ps(p.ltmin, _mm512_max_ps(p.tmin, _mm512_setzero_ps()));
    _mm512_storeu_si512(p.kz, ax.kz);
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
                if (!any)
                    lane_closest(tb, &p, l, ref);
                else if (lane_any(tb, &p, l, ref))
                    active &= ~(1u << l);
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
                    TriRay *ray = lane_ray(&p, l);
                    uint32_t h;
                    if (leaf_any(tb, ch, lane_pre(&p, l), ray, ray->tmin, ray->tmax, &h)) {
                        any_found(p.ab, p.ray[l], ray->tmax, h);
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

static void any_packet(const TriBvh *tb, const AnyRays *ab, int first, int m)
{
    trace_packet(tb, ab, first, NULL, NULL, m, NULL, NULL, 1);
}

static void closest_packet(const TriBvh *tb, TriRay *all, const int *idx, int m, uint32_t *all_hit,
                           unsigned char *all_out)
{
    trace_packet(tb, NULL, 0, all, idx, m, all_hit, all_out, 0);
}

/* Any hit for up to STREAM rays of one octant as one stream: each stack
 * entry a node and the rays (a bit each) that enter it. At a node each of
 * those rays tests the eight boxes in one operation, in node_hits'
 * arithmetic, and the rays entering each child gather into that child's
 * mask; the walk goes on into the child its rays enter nearest on
 * average, the others pushed. A leaf that at least STREAM_LEAF rays enter is tested as packets
 * of up to sixteen of them (a triangle against sixteen rays an
 * operation), one that fewer enter ray by ray (leaf_any). Unlike a
 * packet's, the rays stay together to the end, never walking alone: a
 * node is fetched once for all the rays that reach it, and their tests
 * of it are independent of one another. A ray that hits leaves the
 * stream. */
enum { STREAM = 64, STREAM_LEAF = 6 };
typedef uint64_t SMask;

/* A stream's rays lane by lane (quantities of STREAM floats, read as four
 * vectors of sixteen or one lane at a time). */
typedef struct {
    float ox[STREAM], oy[STREAM], oz[STREAM], ix[STREAM], iy[STREAM], iz[STREAM];
    float btmin[STREAM];     /* max(tmin, 0), for boxes */
    float tmin[STREAM], tmax[STREAM], own_tmin[STREAM];
    float okx[STREAM], oky[STREAM], okz[STREAM], sx[STREAM], sy[STREAM], sz[STREAM];
    uint32_t own[STREAM], kz[STREAM];
    int near[3];
    SMask have_pre, have_ray;
    TriRayPre pre[STREAM];
    const AnyRays *ab;       /* the batch: lane l its ray first + l */
    int first;
    TriRay lr[STREAM];       /* lane l's ray as a record (have_ray) */
} Stream;

/* Lanes id of the stream's quantity q (hi: the lanes of id at 32 or
 * above). */
static inline __m512 stream_pick(const float *q, __m512i id, __mmask16 hi)
{
    __m512 lo = _mm512_permutex2var_ps(_mm512_load_ps(q), id, _mm512_load_ps(q + 16));
    __m512 up = _mm512_permutex2var_ps(_mm512_load_ps(q + 32), id, _mm512_load_ps(q + 48));
    return _mm512_mask_blend_ps(hi, lo, up);
}

static inline __m512i stream_pick_i(const uint32_t *q, __m512i id, __mmask16 hi)
{
    __m512i lo = _mm512_permutex2var_epi32(_mm512_load_si512(q), id, _mm512_load_si512(q + 16));
    __m512i up = _mm512_permutex2var_epi32(_mm512_load_si512(q + 32), id, _mm512_load_si512(q + 48));
    return _mm512_mask_blend_epi32(hi, lo, up);
}

/* Lane l's single-ray set-up from the stream's numbers (as lane_pre makes
 * it from a packet's). */
static const TriRayPre *stream_pre(Stream *st, int l)
{
    TriRayPre *r = &st->pre[l];
    if (st->have_pre >> l & 1)
        return r;
    st->have_pre |= (SMask)1 << l;
    r->org[0] = st->ox[l], r->org[1] = st->oy[l], r->org[2] = st->oz[l];
    r->inv[0] = st->ix[l], r->inv[1] = st->iy[l], r->inv[2] = st->iz[l];
    for (int a = 0; a < 3; a++) {
        r->near[a] = st->near[a];
        r->near_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * st->near[a] + a));
        r->far_off[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * (1 - st->near[a]) + a));
    }
    r->flat = 0;
    r->kz = (int)st->kz[l];
    r->kx = r->kz == 2 ? 0 : r->kz + 1;
    r->ky = r->kx == 2 ? 0 : r->kx + 1;
    r->sx = st->sx[l];
    r->sy = st->sy[l];
    r->sz = st->sz[l];
    r->tmin = st->btmin[l];
    return r;
}

/* Lane l's ray as a record, for the single-ray leaf test. */
static TriRay *stream_ray(Stream *st, int l)
{
    TriRay *r = &st->lr[l];
    if (st->have_ray >> l & 1)
        return r;
    st->have_ray |= (SMask)1 << l;
    tribvh_rays_get(st->ab->r, st->first + l, r);
    return r;
}

/* Up to sixteen of the rays of msk, from the lowest: their lanes in id
 * (the rest repeat the first), the rays taken as a mask; returns how many. */
static inline int stream_group(SMask msk, int lane[PACKET], SMask *taken)
{
    int k = 0;
    SMask t = 0;
    for (; msk && k < PACKET; msk &= msk - 1) {
        int l = __builtin_ctzll(msk);
        lane[k++] = l;
        t |= (SMask)1 << l;
    }
    for (int j = k; j < PACKET; j++)
        lane[j] = lane[0];
    *taken = t;
    return k;
}

/* Leaf ref against the rays msk as packets of up to sixteen; returns the
 * rays that hit. */
static SMask stream_leaf_packets(const TriBvh *tb, uint32_t ref, const Stream *st, SMask msk)
{
    SMask done = 0;
    while (msk) {
        int lane[PACKET];
        SMask taken;
        int k = stream_group(msk, lane, &taken);
        msk &= ~taken;
        Packet p;
        p.have_pre = 0;
        p.vec = 0;
        p.ab = st->ab;
        p.have_ray = 0;
        for (int j = 0; j < PACKET; j++)
            p.ray[j] = st->first + lane[j];
        __m512i id = _mm512_loadu_si512(lane);
        __mmask16 hi = _mm512_cmp_epi32_mask(id, _mm512_set1_epi32(32), _MM_CMPINT_NLT);
        __m512i kz = stream_pick_i(st->kz, id, hi);
        p.kz0 = _mm512_cmp_epi32_mask(kz, _mm512_setzero_si512(), _MM_CMPINT_EQ);
        p.kz1 = _mm512_cmp_epi32_mask(kz, _mm512_set1_epi32(1), _MM_CMPINT_EQ);
        p.okx = stream_pick(st->okx, id, hi);
        p.oky = stream_pick(st->oky, id, hi);
        p.okz = stream_pick(st->okz, id, hi);
        p.sx = stream_pick(st->sx, id, hi);
        p.sy = stream_pick(st->sy, id, hi);
        p.sz = stream_pick(st->sz, id, hi);
        p.tmin = stream_pick(st->tmin, id, hi);
        p.tmax = stream_pick(st->tmax, id, hi);
        p.own_tmin = stream_pick(st->own_tmin, id, hi);
        p.own = stream_pick_i(st->own, id, hi);
        unsigned hit = leaf_packet(tb, ref, &p, (1u << k) - 1);
        done |= _pdep_u64(hit, taken);
    }
    return done;
}

/* Sets up lanes [16 g, 16 g + m) of the stream from its rays; returns
 * the lanes ready (as a mask of the sixteen); a lane whose ray does not
 * move along some axis is traced alone, one of another octant than
 * near[] too (near[] taken from the first ready lane of the stream when
 * *have_near is 0). */
static unsigned stream_load(Stream *st, int g, const TriBvh *tb, int m, int *have_near)
{
    const int b = 16 * g, first = st->first + b;
    const TriRays *rays = st->ab->r;
    PacketRays v;
    packet_rays_of(rays, first, m, &v);
    const __m512 *o = v.o, *d = v.d;
    const __mmask16 ok = v.ok, flat = v.flat;
    unsigned ready = ok & ~flat;
    if (ready && !*have_near) {
        int l = __builtin_ctz(ready);
        for (int a = 0; a < 3; a++)
            st->near[a] = rays->dir[a][first + l] < 0;
        *have_near = 1;
    }
    /* another octant, or no motion along an axis: alone */
    unsigned other = 0;
    for (int a = 0; a < 3; a++) {
        unsigned negm = _mm512_cmp_ps_mask(d[a], _mm512_setzero_ps(), _CMP_LT_OQ);
        other |= (st->near[a] ? ~negm : negm) & ready;
    }
    for (unsigned alone = (ok & flat) | other; alone; alone &= alone - 1) {
        int l = __builtin_ctz(alone);
        TriRay ray;
        TriRayPre r;
        uint32_t h;
        tribvh_rays_get(rays, first + l, &ray);
        if (tribvh_setup(&ray, &r) && traverse_from(tb, &r, &ray, &h, 1, tb->root, UINT32_MAX))
            any_found(st->ab, first + l, ray.tmax, h);
    }
    ready &= ~other;
    __m512 inv[3];
    for (int a = 0; a < 3; a++)
        inv[a] = _mm512_div_ps(_mm512_set1_ps(1.0f), d[a]);
    _mm512_store_ps(st->ox + b, o[0]);
    _mm512_store_ps(st->oy + b, o[1]);
    _mm512_store_ps(st->oz + b, o[2]);
    _mm512_store_ps(st->ix + b, inv[0]);
    _mm512_store_ps(st->iy + b, inv[1]);
    _mm512_store_ps(st->iz + b, inv[2]);
    _mm512_store_ps(st->tmin + b, v.tmin);
    _mm512_store_ps(st->btmin + b, _mm512_max_ps(v.tmin, _mm512_setzero_ps()));
    _mm512_store_ps(st->tmax + b, v.tmax);
    _mm512_store_ps(st->own_tmin + b, v.own_tmin);
    _mm512_store_si512(st->own + b, v.own);
    PacketAxes ax;
    packet_axes(&v, &ax);
    _mm512_store_ps(st->okx + b, ax.okx);
    _mm512_store_ps(st->oky + b, ax.oky);
    _mm512_store_ps(st->okz + b, ax.okz);
    _mm512_store_ps(st->sx + b, ax.sx);
    _mm512_store_ps(st->sy + b, ax.sy);
    _mm512_store_ps(st->sz + b, ax.sz);
    _mm512_store_si512(st->kz + b, ax.kz);
    return ready;
}

static void any_stream(const TriBvh *tb, const AnyRays *ab, int first, int m, unsigned *node_tests)
{
    _Alignas(64) Stream st;
    st.have_pre = 0;
    st.have_ray = 0;
    st.ab = ab;
    st.first = first;
    SMask active = 0;
    int have_near = 0;
    for (int g = 0; 16 * g < m; g++)
        active |= (SMask)stream_load(&st, g, tb, m - 16 * g < 16 ? m - 16 * g : 16, &have_near) << (16 * g);
    if (!active)
        return;
    int no[3], fo[3];
    for (int a = 0; a < 3; a++) {
        no[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * st.near[a] + a));
        fo[a] = (int)(sizeof(float) * TRIBVH_WIDTH * (size_t)(3 * (1 - st.near[a]) + a));
    }
    uint32_t st_ref[PACKET_STACK];
    SMask st_mask[PACKET_STACK];
    int sp = 0;
    uint32_t cur = tb->root;
    SMask msk = active;
    const __m256 shrink = _mm256_set1_ps(TRIBVH_ENTRY_SHRINK), grow = _mm256_set1_ps(TRIBVH_SLAB_GROW);
    for (;;) {
        if (cur & TRIBVH_LEAF) {
            SMask done;
            if (__builtin_popcountll(msk) >= STREAM_LEAF) {
                done = stream_leaf_packets(tb, cur, &st, msk);
            } else {
                done = 0;
                for (SMask b = msk; b; b &= b - 1) {
                    int l = __builtin_ctzll(b);
                    TriRay *ray = stream_ray(&st, l);
                    uint32_t h;
                    if (leaf_any(tb, cur, stream_pre(&st, l), ray, ray->tmin, ray->tmax, &h)) {
                        any_found(ab, first + l, ray->tmax, h);
                        done |= (SMask)1 << l;
                    }
                }
            }
            active &= ~done;
            goto pop;
        }
        {
            /* the node's boxes against each of its rays, eight boxes an
             * operation (node_hits' arithmetic); cm gathers, child by
             * child, the rays that enter it, tsum the sum of their entry
             * distances */
            const TriBvhNode *nd = &tb->nodes[cur];
            *node_tests += (unsigned)__builtin_popcountll(msk);
            const char *base = (const char *)nd;
            const __m256 bnx = _mm256_load_ps((const float *)(base + no[0]));
            const __m256 bny = _mm256_load_ps((const float *)(base + no[1]));
            const __m256 bnz = _mm256_load_ps((const float *)(base + no[2]));
            const __m256 bfx = _mm256_load_ps((const float *)(base + fo[0]));
            const __m256 bfy = _mm256_load_ps((const float *)(base + fo[1]));
            const __m256 bfz = _mm256_load_ps((const float *)(base + fo[2]));
            __m512i cm = _mm512_setzero_si512();
            __m256 tsum = _mm256_setzero_ps();
            unsigned hit_any = 0;
            for (SMask b = msk; b; b &= b - 1) {
                int l = __builtin_ctzll(b);
                __m256 ox = _mm256_set1_ps(st.ox[l]), oy = _mm256_set1_ps(st.oy[l]), oz = _mm256_set1_ps(st.oz[l]);
                __m256 ix = _mm256_set1_ps(st.ix[l]), iy = _mm256_set1_ps(st.iy[l]), iz = _mm256_set1_ps(st.iz[l]);
                __m256 nx = _mm256_mul_ps(_mm256_sub_ps(bnx, ox), ix);
                __m256 ny = _mm256_mul_ps(_mm256_sub_ps(bny, oy), iy);
                __m256 nz = _mm256_mul_ps(_mm256_sub_ps(bnz, oz), iz);
                __m256 fx = _mm256_mul_ps(_mm256_sub_ps(bfx, ox), ix);
                __m256 fy = _mm256_mul_ps(_mm256_sub_ps(bfy, oy), iy);
                __m256 fz = _mm256_mul_ps(_mm256_sub_ps(bfz, oz), iz);
                __m256 t0 = _mm256_mul_ps(_mm256_max_ps(_mm256_max_ps(_mm256_max_ps(nx, ny), nz),
                                                        _mm256_set1_ps(st.btmin[l])), shrink);
                __m256 t1 = _mm256_min_ps(_mm256_mul_ps(_mm256_min_ps(_mm256_min_ps(fx, fy), fz), grow),
                                          _mm256_set1_ps(st.tmax[l]));
                __mmask8 hm = _mm256_cmp_ps_mask(t0, t1, _CMP_LE_OQ);
                hit_any |= hm;
                tsum = _mm256_add_ps(tsum, _mm256_maskz_mov_ps(hm, t0));
                cm = _mm512_mask_or_epi64(cm, hm, cm, _mm512_set1_epi64((long long)((SMask)1 << l)));
            }
            SMask cms[TRIBVH_WIDTH];
            _mm512_storeu_si512(cms, cm);
            if (!hit_any)
                goto pop;
            /* on into the child its rays enter nearest on average (where
             * an occluder is likeliest), the others pushed */
            const uint32_t *child = nd->child;
            int near_child = __builtin_ctz(hit_any);
            if (hit_any & (hit_any - 1)) {
                float ts[TRIBVH_WIDTH], best = INFINITY;
                _mm256_storeu_ps(ts, tsum);
                for (unsigned c = hit_any; c; c &= c - 1) {
                    int k = __builtin_ctz(c);
                    float mean = ts[k] / (float)__builtin_popcountll(cms[k]);
                    if (mean < best) {
                        best = mean;
                        near_child = k;
                    }
                }
            }
            for (unsigned c = hit_any & ~(1u << near_child); c; c &= c - 1) {
                int k = __builtin_ctz(c);
                st_ref[sp] = child[k];
                st_mask[sp++] = cms[k];
            }
            cur = child[near_child];
            msk = cms[near_child];
            continue;
        }
    pop:
        for (;;) {
            if (sp == 0 || !active)
                return;
            sp--;
            msk = st_mask[sp] & active;
            if (msk)
                break;
        }
        cur = st_ref[sp];
    }
}

/* A chunk's rays sorted by direction octant: idx[start[o] .. end[o]) are
 * those of octant o. */
enum { CHUNK = 1024 };

static void octant_sort(const TriRay *rays, int first, int m, int *idx, int start[8], int end[8])
{
    int count[9] = { 0 };
    unsigned char oct[CHUNK];
    for (int i = 0; i < m; i++) {
        const float *d = rays[first + i].dir;
        oct[i] = (unsigned char)((d[0] < 0) | (d[1] < 0) << 1 | (d[2] < 0) << 2);
        count[oct[i] + 1]++;
    }
    for (int o = 0; o < 8; o++)
        count[o + 1] += count[o];
    memcpy(start, count, 8 * sizeof(int));
    for (int i = 0; i < m; i++)
        idx[count[oct[i]]++] = first + i;
    memcpy(end, count, 8 * sizeof(int));
}

/* Closest hits CHUNK rays at a time, in packets of one direction octant
 * each, so that a packet's rays cross the boxes the same way round. */
void tribvh_closest_batch_avx512(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    if (tb->ntris == 0) {
        for (int i = 0; i < n; i++)
            out[i] = 0;
        return;
    }
    int idx[CHUNK], start[8], end[8];
    for (int first = 0; first < n; first += CHUNK) {
        int m = n - first < CHUNK ? n - first : CHUNK;
        octant_sort(rays, first, m, idx, start, end);
        for (int o = 0; o < 8; o++)
            for (int p = start[o]; p < end[o]; p += PACKET)
                closest_packet(tb, rays, idx + p, end[o] - p < PACKET ? end[o] - p : PACKET, hit, out);
    }
}

/* Rays first .. first + m of an any-hit batch (m at most CHUNK) sorted
 * by direction octant, in their order within one: as arrays (with room
 * for a vector's store past the end), rays start[o] .. start[o + 1] of
 * octant o. */
typedef struct {
    float org[3][CHUNK + PACKET], dir[3][CHUNK + PACKET];
    float tmin[CHUNK + PACKET], tmax[CHUNK + PACKET], own_tmin[CHUNK + PACKET];
    uint32_t own[CHUNK + PACKET];
    int idx[CHUNK + PACKET];
    int start[9];
    TriRays r;
} AnySorted;

static void any_sort(const TriRays *in, int first, int m, AnySorted *so)
{
    uint16_t om[CHUNK / PACKET][8];
    const int nb = (m + PACKET - 1) / PACKET;
    int count[8] = { 0 };
    for (int b = 0; b < nb; b++) {
        const int i = first + PACKET * b;
        __mmask16 lanes = m - PACKET * b >= PACKET ? 0xffff : (__mmask16)((1u << (m - PACKET * b)) - 1);
        unsigned neg[3];
        for (int a = 0; a < 3; a++)
            neg[a] = _mm512_mask_cmp_ps_mask(lanes, _mm512_maskz_loadu_ps(lanes, in->dir[a] + i),
                                             _mm512_setzero_ps(), _CMP_LT_OQ);
        for (int o = 0; o < 8; o++) {
            unsigned k = lanes;
            for (int a = 0; a < 3; a++)
                k &= o >> a & 1 ? neg[a] : ~neg[a];
            om[b][o] = (uint16_t)k;
            count[o] += __builtin_popcount(k);
        }
    }
    so->start[0] = 0;
    for (int o = 0; o < 8; o++)
        so->start[o + 1] = so->start[o] + count[o];
    const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (int o = 0; o < 8; o++) {
        int pos = so->start[o];
        for (int b = 0; b < nb; b++) {
            __mmask16 k = om[b][o];
            if (!k)
                continue;
            const int i = first + PACKET * b;
#define SORT_PUT(dst, src) _mm512_storeu_ps((dst) + pos, _mm512_maskz_compress_ps(k, _mm512_maskz_loadu_ps(k, (src) + i)))
            for (int a = 0; a < 3; a++) {
                SORT_PUT(so->org[a], in->org[a]);
                SORT_PUT(so->dir[a], in->dir[a]);
            }
            if (in->tmin)
                SORT_PUT(so->tmin, in->tmin);
            if (in->tmax)
                SORT_PUT(so->tmax, in->tmax);
            if (in->own_tmin)
                SORT_PUT(so->own_tmin, in->own_tmin);
#undef SORT_PUT
            if (in->own)
                _mm512_storeu_si512(so->own + pos,
                                    _mm512_maskz_compress_epi32(k, _mm512_maskz_loadu_epi32(k, in->own + i)));
            _mm512_storeu_si512(so->idx + pos,
                                _mm512_maskz_compress_epi32(k, _mm512_add_epi32(iota, _mm512_set1_epi32(i))));
            pos += __builtin_popcount(k);
        }
    }
    so->r = (TriRays){ .org = { so->org[0], so->org[1], so->org[2] },
                       .dir = { so->dir[0], so->dir[1], so->dir[2] },
                       .tmin = in->tmin ? so->tmin : NULL,
                       .tmax = in->tmax ? so->tmax : NULL,
                       .own = in->own ? so->own : NULL,
                       .own_tmin = in->own_tmin ? so->own_tmin : NULL,
                       .seen = in->seen,
                       .want = in->want };
}

/* Any hits CHUNK rays at a time, sorted by direction octant, as streams
 * or as packets, as *plan says. A batch's first STREAM rays go as a stream
 * and choose for the rest: where their rays test fewer than STREAM_DEEP
 * (7.5) nodes each on average, the tree about them is shallow for these rays
 * (a few large triangles, as a floor under a tile, that most rays leave
 * at once), and packets, whose tests take sixteen rays an operation from
 * the root on, do better; where they test more (fine geometry about the
 * rays' starts, in which a packet's rays soon part and walk alone),
 * streams, which keep the rays together to the end, do. Either way each
 * ray's answer is one of its hits. */
#define STREAM_DEEP 7.5f

void tribvh_any_rays_avx512(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                            unsigned char *out, TriBvhPlan *plan)
{
    tribvh_rays_clear(r, n, t, hit, out);
    if (tb->ntris == 0)
        return;
    _Alignas(64) AnySorted so;
    const AnyRays ab = { &so.r, so.idx, t, hit, out };
    for (int first = 0; first < n; first += CHUNK) {
        any_sort(r, first, n - first < CHUNK ? n - first : CHUNK, &so);
        for (int o = 0; o < 8; o++)
            for (int p = so.start[o]; p < so.start[o + 1];) {
                int left = so.start[o + 1] - p;
                if (*plan == TRIBVH_PLAN_PACKETS) {
                    int k = left < PACKET ? left : PACKET;
                    any_packet(tb, &ab, p, k);
                    p += k;
                    continue;
                }
                int k = left < STREAM ? left : STREAM;
                unsigned tests = 0;
                any_stream(tb, &ab, p, k, &tests);
                if (*plan == TRIBVH_PLAN_PROBE)
                    *plan = (float)tests < STREAM_DEEP * (float)k ? TRIBVH_PLAN_PACKETS : TRIBVH_PLAN_STREAMS;
                p += k;
            }
    }
}
#endif
