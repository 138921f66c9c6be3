/* hider.c: sampling micropolygons, compositing samples, filtering pixels.
 *
 * Rasterisation is by edge functions over the samples of the pixels under
 * a triangle's bound. Each edge function is evaluated with its endpoints in
 * a canonical (lexicographic) order and negated when they were swapped, so
 * the two triangles sharing an edge compute exactly opposite values there;
 * a sample lying exactly on the edge belongs to the triangle for which the
 * edge is a "top-left" one. A sample is therefore hit once by a watertight
 * mesh of micropolygons: no holes, no double blending of transparent
 * surfaces.
 *
 * Fragments: an opaque one (all opacity channels >= 1) replaces the
 * sample's nearest opaque depth and colour if nearer (or as near, from a
 * grid earlier in the scene's order, HiderBuf.order) and drops the
 * transparent fragments behind it; a transparent one in front of the opaque
 * depth goes into the sample's sorted list (a pool of HiderFrag linked by
 * index, reused across buckets; fragments dropped behind a new opaque one
 * or merged away go to a free list, so the pool holds at most the live
 * lists).
 *
 * Trim curves (a NURBS patch's, nurbs.h) act per sample: a micropolygon
 * whose (u, v) rectangle no trim loop crosses is kept or dropped whole,
 * and in one that a loop crosses each sample's (u, v), interpolated over
 * the triangle as depth is, decides, so a trimmed edge is as sharp as the
 * samples. */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "hider.h"
#include "nurbs.h"

#define OPAQUE_MIN 0.999999f

/* The hottest functions are compiled twice on x86-64, for the baseline and
 * for AVX2 (the same four-lane operations in three-operand form, fewer
 * register copies; no fused multiply-add, so the same bits), and the
 * loader picks one for the processor. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HIDER_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HIDER_CLONES
#endif

/* Several samples at a time: the tests that reject most candidates (a
 * triangle's edges on eight lanes, a filter's reach on four) are done on
 * vectors, and the lanes that pass go on one by one, in order, with the
 * values the lanes computed (a triangle's edge functions are its
 * barycentric weights). */
typedef float V4f __attribute__((vector_size(16)));
typedef int32_t V4i __attribute__((vector_size(16)));

static inline V4f load4(const float *p)
{
    V4f v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* Bit l set where lane l of m is set, for the lanes below `lanes`. */
static inline unsigned lane_bits(V4i m, int lanes)
{
#if defined(__SSE2__)
    unsigned b = (unsigned)_mm_movemask_ps((__m128)m);
#else
    unsigned b = (unsigned)((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
    return lanes >= 4 ? b : b & ((1u << lanes) - 1u);
}

/* v, which lies in [p, p + 1] and may have rounded onto either edge (far
 * from the origin a float's step exceeds the jitter's), moved inside the
 * open interval: the filter's reach is open at both ends, so a sample on a
 * pixel's edge belonged to no pixel, and a box 1 1 frame at one sample a
 * pixel had a hole there. */
static inline float inside_pixel(float v, int p)
{
    float lo = (float)p, hi = (float)p + 1.0f;
    if (v <= lo)
        return nextafterf(lo, hi);
    if (v >= hi)
        return nextafterf(hi, lo);
    return v;
}

/* 1 / n when n is a power of two, where t / n is t * (1 / n) (the same
 * correctly rounded quotient); 0 otherwise */
static float pow2_recip(int n)
{
    return n > 0 && (n & (n - 1)) == 0 ? 1.0f / (float)n : 0.0f;
}

/* hider_sample_pos with the pixel's part of the hash, grid_hash_ab(px, py),
 * and pow2_recip of xs and ys */
static inline void sample_pos(uint32_t ab, int px, int py, int k, int xs, int ys, float rxs,
                              float rys, float *x, float *y)
{
    int i = k % xs, j = k / xs;
    uint32_t h1 = grid_hash_c(ab, 2u * (uint32_t)k);
    uint32_t h2 = grid_hash_c(ab, 2u * (uint32_t)k + 1u);
    float r1 = ((float)(h1 >> 8) + 0.5f) * (1.0f / 16777216.0f);
    float r2 = ((float)(h2 >> 8) + 0.5f) * (1.0f / 16777216.0f);
    float fx = (float)i + r1, fy = (float)j + r2;
    *x = inside_pixel((float)px + (rxs > 0.0f ? fx * rxs : fx / (float)xs), px);
    *y = inside_pixel((float)py + (rys > 0.0f ? fy * rys : fy / (float)ys), py);
}

void hider_sample_pos(int px, int py, int k, int xs, int ys, float *x, float *y)
{
    sample_pos(grid_hash_ab((uint32_t)px, (uint32_t)py), px, py, k, xs, ys, pow2_recip(xs),
               pow2_recip(ys), x, y);
}

/* grid_hash_round on four lanes */
typedef uint32_t V4u __attribute__((vector_size(16)));

static inline V4u hash_round4(V4u h, V4u x)
{
    GRID_HASH_ROUND(h, x);
    return h;
}

/* inside_pixel on four lanes, given nextafterf(lo, hi) and nextafterf(hi, lo) */
static inline V4f inside_pixel4(V4f v, float lo, float hi, float lo_in, float hi_in)
{
    V4i below = v <= lo, above = v >= hi;
    V4i vi = (V4i)v, loi = (V4i)(V4f){ lo_in, lo_in, lo_in, lo_in };
    V4i hii = (V4i)(V4f){ hi_in, hi_in, hi_in, hi_in };
    return (V4f)((below & loi) | (~below & ((above & hii) | (~above & vi))));
}

/* Samples k .. k + 3 of pixel (px, py) (hash ab of the pixel, fi and fj
 * the strata of each k, in[0..3] inside_pixel's nextafterf of the pixel's
 * x edges and y edges), as sample_pos places them one at a time: the same
 * operations on each lane. */
__attribute__((always_inline)) static inline void
sample_pos4(uint32_t ab, int px, int py, int k, const float *fi, const float *fj, int xs, int ys,
            float rxs, float rys, const float in[4], V4f *x, V4f *y)
{
    V4u kk = { (uint32_t)k, (uint32_t)k + 1u, (uint32_t)k + 2u, (uint32_t)k + 3u };
    V4u abv = { ab, ab, ab, ab };
    V4u h1 = hash_round4(abv, 2u * kk), h2 = hash_round4(abv, 2u * kk + 1u);
    V4f r1 = (__builtin_convertvector((V4i)(h1 >> 8), V4f) + 0.5f) * (1.0f / 16777216.0f);
    V4f r2 = (__builtin_convertvector((V4i)(h2 >> 8), V4f) + 0.5f) * (1.0f / 16777216.0f);
    V4f fx = load4(fi + k) + r1, fy = load4(fj + k) + r2;
    float lx = (float)px, hx = (float)px + 1.0f, ly = (float)py, hy = (float)py + 1.0f;
    *x = inside_pixel4(lx + (rxs > 0.0f ? fx * rxs : fx / (float)xs), lx, hx, in[0], in[1]);
    *y = inside_pixel4(ly + (rys > 0.0f ? fy * rys : fy / (float)ys), ly, hy, in[2], in[3]);
}

HIDER_CLONES
void hider_begin(HiderBuf *hb, SlArena *a, int x0, int y0, int w, int h, int xs, int ys,
                 float near_clip, float far_clip)
{
    hb->x0 = x0, hb->y0 = y0, hb->w = w, hb->h = h;
    hb->xs = xs > 0 ? xs : 1;
    hb->ys = ys > 0 ? ys : 1;
    hb->spp = hb->xs * hb->ys;
    hb->near_clip = near_clip;
    hb->far_clip = far_clip;
    size_t n = (size_t)w * (size_t)h * (size_t)hb->spp;
    hb->samples = sl_arena_alloc_raw(a, n * sizeof *hb->samples, 16);
    hb->sx = sl_arena_alloc_raw(a, (2 * n + 2 * HIDER_PAD) * sizeof(float), 16);
    hb->sy = hb->sx + n + HIDER_PAD;
    for (int k = 0; k < HIDER_PAD; k++)
        hb->sx[n + k] = hb->sy[n + k] = 0.0f;
    float rxs = pow2_recip(hb->xs), rys = pow2_recip(hb->ys);
    /* each sample's stratum (i, j) as floats, for four lanes at a time
     * (three more past the last) */
    int spp = hb->spp;
    float *fi = sl_arena_alloc_raw(a, 2 * ((size_t)spp + 3) * sizeof(float), 16);
    float *fj = fi + spp + 3;
    for (int k = 0; k < spp + 3; k++) {
        fi[k] = (float)(k % hb->xs);
        fj[k] = (float)(k / hb->xs);
    }
    /* inside_pixel's nextafterf of each column's and each row's edges */
    float *xin = sl_arena_alloc_raw(a, 2 * ((size_t)w + (size_t)h) * sizeof(float), 16);
    float *yin = xin + 2 * w;
    for (int px = 0; px < w; px++) {
        float lo = (float)(x0 + px), hi = (float)(x0 + px) + 1.0f;
        xin[2 * px] = nextafterf(lo, hi), xin[2 * px + 1] = nextafterf(hi, lo);
    }
    for (int py = 0; py < h; py++) {
        float lo = (float)(y0 + py), hi = (float)(y0 + py) + 1.0f;
        yin[2 * py] = nextafterf(lo, hi), yin[2 * py + 1] = nextafterf(hi, lo);
    }
    for (int py = 0; py < h; py++)
        for (int px = 0; px < w; px++) {
            uint32_t ab = grid_hash_ab((uint32_t)(x0 + px), (uint32_t)(y0 + py));
            size_t i0 = ((size_t)py * w + px) * spp;
            float in[4] = { xin[2 * px], xin[2 * px + 1], yin[2 * py], yin[2 * py + 1] };
            for (int k = 0; k < spp; k += 4) {
                V4f x, y;
                sample_pos4(ab, x0 + px, y0 + py, k, fi, fj, hb->xs, hb->ys, rxs, rys, in, &x,
                            &y);
                for (int l = 0; l < 4 && k + l < spp; l++) {
                    size_t i = i0 + (size_t)(k + l);
                    HiderSample *s = &hb->samples[i];
                    s->x = hb->sx[i] = x[l];
                    s->y = hb->sy[i] = y[l];
                    s->z = INFINITY;
                    s->c[0] = s->c[1] = s->c[2] = 0.0f;
                    s->head = -1;
                    s->count = 0;
                    s->matte = 0;
                    s->order = 0;
                }
            }
        }
    hb->frags.len = 0;
    hb->free_frag = -1;
    hb->aov = NULL;
    if (hb->naov > 0) {
        size_t m = n * (size_t)hb->naov * 3;
        hb->aov = sl_arena_alloc_raw(a, m * sizeof *hb->aov, 16);
        memset(hb->aov, 0, m * sizeof *hb->aov);
    }
}

void hider_free(HiderBuf *hb)
{
    SL_BUF_FREE(hb->frags);
}

void hider_add(HiderBuf *hb, int si, float z, const float c[3], const float o[3])
{
    hider_add_matte(hb, si, z, c, o, 0);
}

void hider_add_matte(HiderBuf *hb, int si, float z, const float c[3], const float o[3], int matte)
{
    if (!(z >= hb->near_clip && z <= hb->far_clip))
        return;
    hb->samples_hit++;
    HiderSample *s = &hb->samples[si];
    int opaque = o[0] >= OPAQUE_MIN && o[1] >= OPAQUE_MIN && o[2] >= OPAQUE_MIN;
    if (!(z < s->z) && !(opaque && z == s->z && hb->order < s->order))
        return;
    if (opaque) {
        s->z = z;
        s->matte = matte;
        s->order = hb->order;
        memcpy(s->c, c, sizeof s->c);
        int *link = &s->head, kept = 0;
        while (*link >= 0 && hb->frags.data[*link].z < z) {
            link = &hb->frags.data[*link].next;
            kept++;
        }
        if (*link >= 0) {
            int tail = *link;
            while (hb->frags.data[tail].next >= 0)
                tail = hb->frags.data[tail].next;
            hb->frags.data[tail].next = hb->free_frag;
            hb->free_frag = *link;
        }
        *link = -1;
        s->count = kept;
        return;
    }
    if (c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f && o[0] == 0.0f && o[1] == 0.0f &&
        o[2] == 0.0f)
        return;
    HiderFrag f = { z, { c[0], c[1], c[2] }, { o[0], o[1], o[2] }, -1, matte };
    int fi = hb->free_frag;
    if (fi >= 0) {
        hb->free_frag = hb->frags.data[fi].next;
        hb->frags.data[fi] = f;
    } else {
        SL_PUSH(hb->frags, f);
        fi = hb->frags.len - 1;
    }
    HiderFrag *pool = hb->frags.data;
    int *link = &s->head;
    while (*link >= 0 && pool[*link].z <= z)
        link = &pool[*link].next;
    pool[fi].next = *link;
    *link = fi;
    if (++s->count <= HIDER_MAX_FRAGS)
        return;
    int a = s->head;
    while (pool[pool[a].next].next >= 0)
        a = pool[a].next;
    int b = pool[a].next;
    HiderFrag *na = &pool[a], *nb = &pool[b];
    for (int k = 0; k < 3; k++) {
        na->c[k] += (1.0f - na->o[k]) * (nb->matte ? 0.0f : nb->c[k]);
        na->o[k] += (1.0f - na->o[k]) * nb->o[k];
    }
    na->matte = na->matte && nb->matte;
    na->next = -1;
    nb->next = hb->free_frag;
    hb->free_frag = b;
    s->count--;
}

void hider_resolve(const HiderBuf *hb, int si, float rgba[4])
{
    const HiderSample *s = &hb->samples[si];
    if (s->head < 0 && s->z < INFINITY && !s->matte) {
        /* one opaque fragment: what the loops below make of it (0 + 1 c,
         * so a -0 channel is +0; alpha 1 - 0) */
        rgba[0] = 0.0f + s->c[0], rgba[1] = 0.0f + s->c[1], rgba[2] = 0.0f + s->c[2];
        rgba[3] = 1.0f;
        return;
    }
    /* A: the coverage of what is not matte (only summed when a matte
     * fragment is present; otherwise alpha is 1 - T as it always was) */
    float T[3] = { 1.0f, 1.0f, 1.0f }, C[3] = { 0.0f, 0.0f, 0.0f }, A[3] = { 0.0f, 0.0f, 0.0f };
    int matte = s->z < INFINITY && s->matte;
    for (int fi = s->head; fi >= 0; fi = hb->frags.data[fi].next) {
        const HiderFrag *f = &hb->frags.data[fi];
        matte |= f->matte;
        for (int k = 0; k < 3; k++) {
            if (!f->matte) {
                C[k] += T[k] * f->c[k];
                A[k] += T[k] * f->o[k];
            }
            T[k] *= 1.0f - f->o[k];
        }
    }
    if (s->z < INFINITY)
        for (int k = 0; k < 3; k++) {
            if (!s->matte) {
                C[k] += T[k] * s->c[k];
                A[k] += T[k];
            }
            T[k] = 0.0f;
        }
    rgba[0] = C[0], rgba[1] = C[1], rgba[2] = C[2];
    rgba[3] = matte ? (A[0] + A[1] + A[2]) * (1.0f / 3.0f)
                    : 1.0f - (T[0] + T[1] + T[2]) * (1.0f / 3.0f);
}

/* The edge function of p -> q, exactly antisymmetric in (p, q): set up once
 * a triangle with its endpoints in canonical order o, t, it is
 *   (t0 - o0) (sy - o1) - (t1 - o1) (sx - o0), negated when p, q were swapped;
 * a sample is inside the edge where it is positive, or zero and the
 * triangle owns the edge. */
typedef struct {
    float ox, oy, dx, dy;
    int neg;    /* the endpoints were swapped */
    int owns;   /* a sample exactly on the edge is this triangle's */
} Edge;

static inline Edge edge_setup(const float p[2], const float q[2])
{
    Edge e;
    e.neg = !(p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]));
    const float *o = e.neg ? q : p, *t = e.neg ? p : q;
    e.ox = o[0], e.oy = o[1];
    e.dx = t[0] - o[0], e.dy = t[1] - o[1];
    float dx = q[0] - p[0], dy = q[1] - p[1];
    e.owns = dy > 0.0f || (dy == 0.0f && dx < 0.0f);
    return e;
}

/* The edge function and the inside test on eight lanes (two pixels of
 * four samples; the baseline build does each as two halves of four, with
 * the same bits), without branches: the negation is a product by -1
 * (exact), ownership a lane mask. The constants are spread over the lanes
 * once a triangle. Eight-lane values go by pointer: passed by value they
 * would have another calling convention in each build. */
typedef float V8f __attribute__((vector_size(32)));
typedef int32_t V8i __attribute__((vector_size(32)));

typedef struct {
    V8f ox, oy, dx, dy, sign;
    V8i owns;
} Edge8;

static inline void edge8(const Edge *e, Edge8 *v)
{
    float sg = e->neg ? -1.0f : 1.0f;
    int32_t ow = e->owns ? -1 : 0;
    for (int l = 0; l < 8; l++) {
        v->ox[l] = e->ox, v->oy[l] = e->oy, v->dx[l] = e->dx, v->dy[l] = e->dy;
        v->sign[l] = sg, v->owns[l] = ow;
    }
}

/* The lanes inside the edge, and its values w there, and'ed into m. */
static inline void inside8(const Edge8 *e, const V8f *x, const V8f *y, V8f *w, V8i *m)
{
    *w = (e->dx * (*y - e->oy) - e->dy * (*x - e->ox)) * e->sign;
    *m &= (*w > 0.0f) | ((*w == 0.0f) & e->owns);
}

/* Bit l set where lane l of m is set, for the lanes below `lanes`. */
static inline unsigned lane_bits8(const V8i *m, int lanes)
{
    V4i lo, hi;
    memcpy(&lo, m, sizeof lo);
    memcpy(&hi, (const char *)m + sizeof lo, sizeof hi);
    unsigned b = lane_bits(lo, 4) | lane_bits(hi, 4) << 4;
    return lanes >= 8 ? b : b & ((1u << lanes) - 1u);
}

/* Plain comparisons: fminf/fmaxf are library calls here. */
static float min3(float a, float b, float c)
{
    float m = a < b ? a : b;
    return m < c ? m : c;
}

static float max3(float a, float b, float c)
{
    float m = a > b ? a : b;
    return m > c ? m : c;
}

/* One triangle, set up for its samples: its corners' indices in the grid
 * (in counter-clockwise order) and its raster bound. */
typedef struct {
    float xmin, xmax, ymin, ymax;
    int idx[3];
    int trim, matte;
} Tri;

/* The corner values v[idx[0..2]] interpolated at barycentric (l1, l2):
 * a + l1 (b - a) + l2 (c - a), exact where the corners agree. */
static inline float tri_lerp(const float *v, const int *idx, float l1, float l2)
{
    float a = v[idx[0]];
    return a + l1 * (v[idx[1]] - a) + l2 * (v[idx[2]] - a);
}

/* Sample `si`, inside the triangle's three edges by their values w0, w1,
 * w2 there, against the rest of the triangle: with trim set, it is kept
 * only where the grid's trim keeps its (u, v), interpolated as depth is.
 * Depth, colour and opacity come from the grid's corners at the hit. */
__attribute__((always_inline)) static inline void hide_sample(HiderBuf *hb, const Grid *g,
                                                              const Tri *t, int si, float w0,
                                                              float w1, float w2)
{
    int S = g->stride;
    float x = hb->sx[si], y = hb->sy[si];
    if (x < t->xmin || x > t->xmax || y < t->ymin || y > t->ymax)
        return;
    float sum = w0 + w1 + w2;
    if (!(sum > 0.0f))
        return;
    float l1 = w1 / sum, l2 = w2 / sum;
    const int *idx = t->idx;
    if (t->trim) {
        float u = tri_lerp(g->uv, idx, l1, l2), v = tri_lerp(g->uv + S, idx, l1, l2);
        if (!nurbs_trim_keep(g->trimmed, u, v))
            return;
    }
    float z = tri_lerp(g->raster + 2 * S, idx, l1, l2);
    if (!(z >= hb->near_clip && z <= hb->far_clip))
        return;
    if (z > hb->samples[si].z) {
        /* behind the nearest opaque fragment: counted as
         * hider_add_matte counts it, colour not needed (at an
         * equal depth the output variables below still follow) */
        hb->samples_hit++;
        return;
    }
    const float *Ci = g->slab[GL_Ci], *Oi = g->slab[GL_Oi];
    float col[3] = { tri_lerp(Ci, idx, l1, l2), tri_lerp(Ci + S, idx, l1, l2),
                     tri_lerp(Ci + 2 * S, idx, l1, l2) };
    float op[3] = { tri_lerp(Oi, idx, l1, l2), tri_lerp(Oi + S, idx, l1, l2),
                    tri_lerp(Oi + 2 * S, idx, l1, l2) };
    HiderSample *s = &hb->samples[si];
    if (op[0] >= OPAQUE_MIN && op[1] >= OPAQUE_MIN && op[2] >= OPAQUE_MIN && z < s->z &&
        s->head < 0) {
        /* what hider_add_matte does with an opaque fragment nearer than
         * the sample's and no transparent list to cut */
        hb->samples_hit++;
        s->z = z;
        s->matte = t->matte;
        s->order = hb->order;
        memcpy(s->c, col, sizeof s->c);
        s->count = 0;
    } else {
        hider_add_matte(hb, si, z, col, op, t->matte);
    }
    if (hb->aov && g->aov && hb->samples[si].z == z) {
        /* this fragment is now the sample's nearest opaque one */
        float *d = hb->aov + (size_t)si * (size_t)hb->naov * 3;
        for (int q = 0; q < 3 * hb->naov; q++)
            d[q] = tri_lerp(g->aov + (size_t)q * S, idx, l1, l2);
    }
}

/* floor(x) clamped to [lo, hi], for x not below lo - 1 and not above
 * hi + 1 in the caller's use (the bound already meets the buffer): exact,
 * without floorf. */
static inline int floor_clamp(float x, int lo, int hi)
{
    if (!(x >= (float)lo))
        return lo;
    if (x >= (float)hi + 1.0f)
        return hi;
    int t = (int)x;
    return (float)t > x ? t - 1 : t;
}

HIDER_CLONES
static void hide_triangle(HiderBuf *hb, const Grid *g, int ia, int ib, int ic, int sides,
                          int trim)
{
    Tri t;
    t.matte = (sides & HIDER_MATTE) != 0;
    t.trim = trim;
    sides &= ~HIDER_MATTE;
    int S = g->stride;
    const float *R = g->raster;
    float a[2] = { R[ia], R[S + ia] }, b[2] = { R[ib], R[S + ib] }, c[2] = { R[ic], R[S + ic] };
    float area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(area != 0.0f) || !isfinite(area))
        return;
    if (sides == 1 && !(g->facing * area > 0.0f))
        return;
    int *idx = t.idx;
    idx[0] = ia, idx[1] = ib, idx[2] = ic;
    if (area < 0.0f) {
        float tmp[2] = { b[0], b[1] };
        b[0] = c[0], b[1] = c[1];
        c[0] = tmp[0], c[1] = tmp[1];
        idx[1] = ic, idx[2] = ib;
    }
    float xmin = min3(a[0], b[0], c[0]), xmax = max3(a[0], b[0], c[0]);
    float ymin = min3(a[1], b[1], c[1]), ymax = max3(a[1], b[1], c[1]);
    /* the bound's pixels (a finite area has finite corners): none when
     * floor(xmax) < x0 or floor(xmin) >= x0 + w, that is, when xmax < x0
     * or xmin >= x0 + w */
    int X1 = hb->x0 + hb->w - 1, Y1 = hb->y0 + hb->h - 1;
    if (xmax < (float)hb->x0 || ymax < (float)hb->y0 || xmin >= (float)X1 + 1.0f ||
        ymin >= (float)Y1 + 1.0f)
        return;
    int px0 = floor_clamp(xmin, hb->x0, X1) - hb->x0, px1 = floor_clamp(xmax, hb->x0, X1) - hb->x0;
    int py0 = floor_clamp(ymin, hb->y0, Y1) - hb->y0, py1 = floor_clamp(ymax, hb->y0, Y1) - hb->y0;
    t.xmin = xmin, t.xmax = xmax, t.ymin = ymin, t.ymax = ymax;

    Edge ebc = edge_setup(b, c), eca = edge_setup(c, a), eab = edge_setup(a, b);
    Edge8 e0, e1, e2;
    edge8(&ebc, &e0), edge8(&eca, &e1), edge8(&eab, &e2);
    int cnt = (px1 - px0 + 1) * hb->spp;
    for (int py = py0; py <= py1; py++) {
        /* the row's samples under the bound lie in one run; the edges
         * alone pick the candidates (hide_sample tests the bound too) */
        int base = (py * hb->w + px0) * hb->spp;
        for (int i = 0; i < cnt; i += 8) {
            V8f x, y, w0, w1, w2;
            memcpy(&x, hb->sx + base + i, sizeof x);
            memcpy(&y, hb->sy + base + i, sizeof y);
            V8i m = { -1, -1, -1, -1, -1, -1, -1, -1 };
            inside8(&e0, &x, &y, &w0, &m);
            inside8(&e1, &x, &y, &w1, &m);
            inside8(&e2, &x, &y, &w2, &m);
            for (unsigned bits = lane_bits8(&m, cnt - i); bits; bits &= bits - 1) {
                int l = __builtin_ctz(bits);
                hide_sample(hb, g, &t, base + i + l, w0[l], w1[l], w2[l]);
            }
        }
    }
}

/* The micropolygons of one nu x nv lattice of points from index off. */
static void hide_lattice(HiderBuf *hb, const Grid *g, int off, int nu, int nv, int sides)
{
    int S = g->stride;
    const float *X = g->raster, *Y = g->raster + S, *Z = g->raster + 2 * S;
    float nearc = hb->near_clip, farc = hb->far_clip;
    /* hide_triangle's test of the bound against the buffer, on the
     * micropolygon's bound: a micropolygon outside it has both triangles
     * outside (most of a grid lies outside most buckets it touches) */
    float bx0 = (float)hb->x0, by0 = (float)hb->y0;
    float bx1 = (float)(hb->x0 + hb->w), by1 = (float)(hb->y0 + hb->h);
    for (int j = 0; j + 1 < nv; j++)
        for (int i = 0; i + 1 < nu; i++) {
            int k00 = off + j * nu + i, k10 = k00 + 1, k01 = k00 + nu, k11 = k01 + 1;
            float x00 = X[k00], x10 = X[k10], x01 = X[k01], x11 = X[k11];
            if ((x00 < bx0 && x10 < bx0 && x01 < bx0 && x11 < bx0) ||
                (x00 >= bx1 && x10 >= bx1 && x01 >= bx1 && x11 >= bx1))
                continue;
            float y00 = Y[k00], y10 = Y[k10], y01 = Y[k01], y11 = Y[k11];
            if ((y00 < by0 && y10 < by0 && y01 < by0 && y11 < by0) ||
                (y00 >= by1 && y10 >= by1 && y01 >= by1 && y11 >= by1))
                continue;
            float z00 = Z[k00], z10 = Z[k10], z01 = Z[k01], z11 = Z[k11];
            if (!(z00 >= nearc && z10 >= nearc && z01 >= nearc && z11 >= nearc))
                continue;
            if (z00 > farc && z10 > farc && z01 > farc && z11 > farc)
                continue;
            int trim = 0;
            if (g->trimmed) {
                const float *U = g->uv, *V = g->uv + S;
                float u0 = min3(U[k00], U[k10], U[k01]), u1 = max3(U[k00], U[k10], U[k01]);
                float v0 = min3(V[k00], V[k10], V[k01]), v1 = max3(V[k00], V[k10], V[k01]);
                trim = nurbs_trim_rect(g->trimmed, u0 < U[k11] ? u0 : U[k11],
                                       v0 < V[k11] ? v0 : V[k11], u1 > U[k11] ? u1 : U[k11],
                                       v1 > V[k11] ? v1 : V[k11]);
                if (trim == 0)
                    continue;
                trim = trim < 0;
            }
            hide_triangle(hb, g, k00, k10, k11, sides, trim);
            hide_triangle(hb, g, k00, k11, k01, sides, trim);
        }
}

void hider_grid(HiderBuf *hb, const Grid *g, int sides)
{
    if (!g->blocks) {
        hide_lattice(hb, g, 0, g->nu, g->nv, sides);
        return;
    }
    for (int b = 0; b < g->nblocks; b++)
        hide_lattice(hb, g, g->blocks[b].off, g->blocks[b].nu, g->blocks[b].nv, sides);
}

HIDER_CLONES
uint64_t hider_filter(const HiderBuf *hb, SlArena *a, FilterType f, const float width[2],
                      int px0, int py0, int px1, int py1, Film *film)
{
    size_t np = (size_t)hb->w * (size_t)hb->h, spp = (size_t)hb->spp;
    float *rgba = sl_arena_alloc_raw(a, np * spp * 4 * sizeof(float), 16);
    /* seen[p]: a sample of buffer pixel p holds a fragment (an empty one
     * resolves to 0 in every channel, and its AOVs are 0) */
    unsigned char *seen = sl_arena_alloc_raw(a, np, 16);
    for (size_t p = 0; p < np; p++) {
        int any = 0;
        for (size_t k = p * spp; k < (p + 1) * spp; k++) {
            const HiderSample *s = &hb->samples[k];
            if (s->z < INFINITY || s->head >= 0) {
                hider_resolve(hb, (int)k, rgba + 4 * k);
                any = 1;
            } else {
                memset(rgba + 4 * k, 0, 4 * sizeof(float));
            }
        }
        seen[p] = (unsigned char)any;
    }
    int m = filter_margin(width);
    int gauss = f == FILTER_GAUSSIAN, skip_empty = filter_nonneg(f);
    float hx = 0.5f * width[0], hy = 0.5f * width[1];
    /* filter_gaussian_in's dx / hx as dx * (1 / hx) when both half widths
     * are powers of two (the default 2 x 2 filter's are 1): the same
     * correctly rounded quotient, without the divisions */
    int ex, ey, gauss2 = gauss && hx > 0.0f && hy > 0.0f && frexpf(hx, &ex) == 0.5f &&
                         frexpf(hy, &ey) == 0.5f;
    float rhx = gauss2 ? 1.0f / hx : 0.0f, rhy = gauss2 ? 1.0f / hy : 0.0f;
    uint64_t bad = 0;
    for (int py = py0; py < py1; py++)
        for (int px = px0; px < px1; px++) {
            float cx = (float)px + 0.5f, cy = (float)py + 0.5f;
            float sum[4] = { 0, 0, 0, 0 }, wsum = 0.0f;
            float asum[3 * 16];
            int na = hb->aov && film->naov ? 3 * (hb->naov < 16 ? hb->naov : 16) : 0;
            for (int q = 0; q < na; q++)
                asum[q] = 0.0f;
            int rx0 = px - m - hb->x0, rx1 = px + m - hb->x0;
            rx0 = rx0 < 0 ? 0 : rx0;
            rx1 = rx1 >= hb->w ? hb->w - 1 : rx1;
            int ry0 = py - m - hb->y0, ry1 = py + m - hb->y0;
            ry0 = ry0 < 0 ? 0 : ry0;
            ry1 = ry1 >= hb->h ? hb->h - 1 : ry1;
            int empty = skip_empty;
            for (int ry = ry0; ry <= ry1 && empty; ry++)
                for (int rx = rx0; rx <= rx1; rx++)
                    if (seen[(size_t)ry * hb->w + rx]) {
                        empty = 0;
                        break;
                    }
            /* with no weight negative, a pixel that sees only empty
             * samples sums to 0 whatever its weights */
            for (int ry = ry0; ry <= ry1 && !empty; ry++) {
                /* the samples of the row's pixels in reach lie in one run */
                int base = (ry * hb->w + rx0) * hb->spp, cnt = (rx1 - rx0 + 1) * hb->spp;
                for (int i = 0; i < cnt; i += 4) {
                    V4f dx = load4(hb->sx + base + i) - cx, dy = load4(hb->sy + base + i) - cy;
                    /* filter_weight is 0 outside the half widths */
                    V4i in = (dx < hx) & (dx > -hx) & (dy < hy) & (dy > -hy);
                    for (unsigned bits = lane_bits(in, cnt - i); bits; bits &= bits - 1) {
                        int l = __builtin_ctz(bits), si = base + i + l;
                        float x = dx[l] * rhx, y = dy[l] * rhy;
                        float w = gauss2  ? expf(-2.0f * (x * x + y * y))
                                  : gauss ? filter_gaussian_in(dx[l], dy[l], hx, hy)
                                          : filter_weight(f, width[0], width[1], dx[l], dy[l]);
                        if (w == 0.0f)
                            continue;
                        const float *c = rgba + 4 * (size_t)si;
                        for (int q = 0; q < 4; q++)
                            sum[q] += w * c[q];
                        const float *av = na ? hb->aov + (size_t)si * (size_t)hb->naov * 3 : NULL;
                        for (int q = 0; q < na; q++)
                            asum[q] += w * av[q];
                        wsum += w;
                    }
                }
            }
            if (px < 0 || py < 0 || px >= film->width || py >= film->height)
                continue;
            {
                /* the depth is not filtered: the nearest of the pixel's own samples */
                int ry = py - hb->y0, rx = px - hb->x0;
                float zmin = 1e30f;
                if (ry >= 0 && ry < hb->h && rx >= 0 && rx < hb->w)
                    for (int k = 0; k < hb->spp; k++) {
                        float z = hb->samples[(ry * hb->w + rx) * hb->spp + k].z;
                        zmin = z < zmin ? z : zmin;
                    }
                *film_z(film, px, py) = zmin;
            }
            if (na) {
                float *ao = film_aov(film, px, py);
                for (int q = 0; q < na; q++) {
                    float v = wsum != 0.0f ? asum[q] / wsum : 0.0f;
                    ao[q] = isfinite(v) ? v : 0.0f;
                }
            }
            float *out = film_rgba(film, px, py);
            for (int q = 0; q < 4; q++) {
                float v = wsum != 0.0f ? sum[q] / wsum : 0.0f;
                if (!isfinite(v)) {
                    v = 0.0f;
                    bad++;
                }
                out[q] = v;
            }
        }
    return bad;
}
