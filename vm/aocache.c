/* aocache.c: the interpolating cache of occlusion() and indirectdiffuse()
 * with "maxerror" > 0: the frame's records, then the diced grid being
 * shaded.
 *
 * The frame's records (occlusion of a camera grid, where the host offers a
 * store: VmServices.aostore). Records stand on square lattices of raster
 * space, the coarsest of spacing "maxpixeldist" (20 unless given) times
 * maxerror / 0.4 pixels (as far as Pixie carries a value), each next one
 * half as fine, down to AOC_MIN_SPACING pixels (none when the coarsest is
 * finer: a grid's own points then cost less). The record of a lattice
 * point is the surface the eye's ray through it meets first (among what
 * the camera sees), its normal turned to the eye, and that point's
 * occlusion under the call's parameters, its rays along the
 * low-discrepancy sequence (vm/sampling.h) seeded by the record's key
 * (the parameters, the lattice and the point), from the hit moved off its
 * surface: a function of the key alone, so which thread makes it first,
 * and in what order the buckets come, changes no bit of it. A grid's
 * point looks up the 4 x 4 records around its lattice cell, coarsest
 * lattice first, makes those missing (one batch of rays for all of a
 * grid's missing records) and takes their bicubic (Catmull-Rom) blend at
 * its raster position at the first lattice where it lies within Ward's
 * bound of all sixteen, each record's radius the harmonic mean of its
 * rays' hit distances (Ward's own), and the records' estimate of the
 * blend's error is below AOC_VALUE_TOL maxerror (0.006 at 0.6): the
 * largest cubic term a cell can hold, from the third differences of the
 * records' rows and columns, or a quarter of the step from the bilinear
 * blend of the four corners, whichever is larger. Where the records' own
 * noise (half the difference of the means of the first and last half of
 * their rays, RMS over the sixteen) is larger, half of it is the bound
 * instead, since finer lattices would not lower it, and where the step
 * from the bilinear blend is within that noise the bilinear blend is
 * taken (it carries less of the records' noise). Where one of the sixteen
 * is missing or outside the bound, the four corners serve bilinearly
 * within the tighter bound below (the radius half the nearest hit). A
 * point outside by a factor f skips to the lattice about f times finer
 * (the error taken to shrink with the distance; as its square for the
 * records' estimate). Records are kept for the frame, so the next grid
 * finds them made. Where the box about a cell's points and the spread of
 * their normals put every one of them within Ward's bound of all sixteen
 * records (the points' own test on the box's farthest coordinates, and a
 * lower bound of their normals' dot products), the cell's points skip the
 * test one by one: the same answers, once a cell instead of once a point.
 *
 * The grid (the points no record serves, and every point where there are
 * no records). Each diced block of the grid (vm.h) is cut into cells of
 * at most AOC_CELL x AOC_CELL micropolygons (a grid of the default 256 is
 * one cell). The corners of every cell are traced (vm_hemi_trace, one
 * batch of rays for all the cells of a level). A cell
 * whose every active point lies within the error bound of the corners it
 * would be interpolated from takes the bilinear blend of their values;
 * any other cell is cut in four, whose new corners are traced at the next
 * level, down to cells of single micropolygons, whose points are all
 * traced. Traced points keep their own value.
 *
 * The bound is Ward's, weighed as Tabellion and Lamorlette do (and Pixie,
 * whose "maxerror" means the same): a point P with unit normal N may be
 * interpolated from a traced point Pk, Nk of validity radius Rk (half the
 * distance from Pk to the nearest surface its rays meet; infinite when
 * they all miss) when
 *     (0.4 / maxerror) max(|P - Pk| / Rk, sqrt((1 - N.Nk) / (1 - cos 10deg))) < 1
 * and, for the grid's cells, P is within sqrt(2) "maxpixeldist" raster
 * pixels of Pk (not checked where the host knows no raster space).
 * "maxerror" 0 (the default) leaves the cache out: every point is traced.
 *
 * A traced point of the grid casts its rays along the low-discrepancy
 * sequence too, seeded by the point as every sample is, whatever sampler
 * the grid has (a few strongly stratified estimates are what an
 * interpolation wants). Which of the grid's points are traced depends only
 * on the grid's own points and the records, so the result is the same
 * bits on any number of threads. A grid without topology (ray hits) is
 * traced point by point where no record serves, as it is with
 * "maxerror" 0. The records are not used by indirectdiffuse() (the hits'
 * shading is batched with whatever the batch holds), by a call whose
 * lanes ask for different parameters, or off the camera's grids. */
#include <math.h>
#include <pthread.h>
#include <string.h>
#include "aocache.h"
#include "cone.h"
#include "kernels_lanes.h"

#define AOC_CELL 32             /* largest cell side, in micropolygons */
#define AOC_PIXELDIST 20.0f     /* "maxpixeldist" when not given */
#define AOC_PIXELDIST_MAX 4096.0f
#define AOC_MIN_SPACING 2.0f    /* the finest lattice of records, in pixels */
#define AOC_KEYW 9              /* words of a record's key */
#define AOC_VALUE_TOL 0.01f     /* the records' estimated error allowed, per maxerror */
#define AOC_CUBIC_TERM 0.01604f /* max over [0, 1] of |t (t - 1) (2t - 1)| / 6 */
#define AOC_STEP_SHARE 0.25f    /* of the step from the bilinear blend, in the estimate */
#define AOC_NOISE_SHARE 0.5f    /* of the records' noise: the error refining cannot lower */
#define AOC_RAY_BATCH 4096      /* rays a batch of the records' samples holds at most (but one
                                   sample of every record) */

/* 1 / (1 - cos 10 degrees): the normal's share of the bound */
static const float aoc_normal_scale = 65.79f;

typedef struct {
    int off, nu;                /* the block: first lane, points per row */
    int u0, v0, u1, v1;         /* the closed rectangle of points */
} AocCell;

typedef struct {
    VmCall *c;
    const VmSlab *maxerror, *pixeldist;
    const float *P, *nrm, *ras; /* ras: raster x, y (two slabs) or NULL */
    const float *rinv;
    const unsigned char *state; /* 1: traced */
    int st;
} AocCtx;

static float lane_value(const VmSlab *s, int i) { return s->p[s->varying ? i : 0]; }

/* Whether point i may take the value of traced point k. */
static int aoc_valid(const AocCtx *x, int i, int k)
{
    int st = x->st;
    float me = lane_value(x->maxerror, i);
    if (!(me > 0.0f) || !isfinite(me))
        return 0;
    float scale = 0.4f / me;
    float d2 = 0.0f, dot = 0.0f;
    for (int q = 0; q < 3; q++) {
        float d = x->P[q * st + i] - x->P[q * st + k];
        d2 += d * d;
        dot += x->nrm[q * st + i] * x->nrm[q * st + k];
    }
    if (!(dot > 0.0f))
        return 0;
    float e1 = sqrtf(d2) * x->rinv[k];
    float e2 = sqrtf(fmax_(0.0f, 1.0f - dot) * aoc_normal_scale);
    if (!(scale * fmax_(e1, e2) < 1.0f))
        return 0;
    if (x->ras) {
        float lim = x->pixeldist ? lane_value(x->pixeldist, i) : AOC_PIXELDIST;
        lim = lim > 0.0f ? lim : AOC_PIXELDIST;
        float dx = x->ras[i] - x->ras[k], dy = x->ras[st + i] - x->ras[st + k];
        if (!(dx * dx + dy * dy <= 2.0f * lim * lim))
            return 0;
    }
    return 1;
}

static int aoc_lane(const AocCell *e, int u, int v) { return e->off + v * e->nu + u; }

/* The bilinear weights of (u, v) in the cell over its corners
 * (u0,v0) (u1,v0) (u0,v1) (u1,v1). */
static void aoc_weights(const AocCell *e, int u, int v, float w[4])
{
    float fu = e->u1 > e->u0 ? (float)(u - e->u0) / (float)(e->u1 - e->u0) : 0.0f;
    float fv = e->v1 > e->v0 ? (float)(v - e->v0) / (float)(e->v1 - e->v0) : 0.0f;
    w[0] = (1.0f - fu) * (1.0f - fv);
    w[1] = fu * (1.0f - fv);
    w[2] = (1.0f - fu) * fv;
    w[3] = fu * fv;
}

static void aoc_corners(const AocCell *e, int k[4])
{
    k[0] = aoc_lane(e, e->u0, e->v0);
    k[1] = aoc_lane(e, e->u1, e->v0);
    k[2] = aoc_lane(e, e->u0, e->v1);
    k[3] = aoc_lane(e, e->u1, e->v1);
}

/* Whether every active point of the cell that is not traced lies within
 * the bound of each corner it would be blended from. */
static int aoc_cell_ok(const AocCtx *x, const AocCell *e)
{
    int k[4];
    aoc_corners(e, k);
    for (int j = 0; j < 4; j++)
        if (!x->c->mask[k[j]] || x->state[k[j]] != 1)
            return 0;
    for (int v = e->v0; v <= e->v1; v++)
        for (int u = e->u0; u <= e->u1; u++) {
            int i = aoc_lane(e, u, v);
            if (!x->c->mask[i] || x->state[i] == 1)
                continue;
            float w[4];
            aoc_weights(e, u, v, w);
            for (int j = 0; j < 4; j++)
                if (w[j] > 0.0f && !aoc_valid(x, i, k[j]))
                    return 0;
        }
    return 1;
}

static void aoc_blend(const AocCtx *x, const AocCell *e, int nc, float *const out[3],
                      unsigned char *state)
{
    int k[4];
    aoc_corners(e, k);
    for (int v = e->v0; v <= e->v1; v++)
        for (int u = e->u0; u <= e->u1; u++) {
            int i = aoc_lane(e, u, v);
            if (!x->c->mask[i] || state[i] == 1)
                continue;
            float w[4];
            aoc_weights(e, u, v, w);
            for (int q = 0; q < nc; q++)
                out[q][i] = w[0] * out[q][k[0]] + w[1] * out[q][k[1]] + w[2] * out[q][k[2]] +
                            w[3] * out[q][k[3]];
            state[i] = 2;
        }
}

/* Cut e in up to four at its midpoints into cells[*m...]. */
static void aoc_split(const AocCell *e, AocCell *cells, int *m)
{
    int um = (e->u0 + e->u1) / 2, vm = (e->v0 + e->v1) / 2;
    int us[3] = {e->u0, um, e->u1}, vs[3] = {e->v0, vm, e->v1};
    int nu = e->u1 - e->u0 > 1 ? 2 : 1, nv = e->v1 - e->v0 > 1 ? 2 : 1;
    for (int b = 0; b < nv; b++)
        for (int a = 0; a < nu; a++) {
            AocCell d = *e;
            d.u0 = nu == 2 ? us[a] : e->u0, d.u1 = nu == 2 ? us[a + 1] : e->u1;
            d.v0 = nv == 2 ? vs[b] : e->v0, d.v1 = nv == 2 ? vs[b + 1] : e->v1;
            cells[(*m)++] = d;
        }
}

/* The unit vectors of lanes 0..n of a0, a1, a2 into o0, o1, o2 (0 where
 * a lane has no direction, and in the lanes off the mask). */
static void aoc_unit_lanes(const float *restrict a0, const float *restrict a1,
                           const float *restrict a2, const int32_t *restrict mask, int n,
                           float *restrict o0, float *restrict o1, float *restrict o2)
{
    VM_FOR(i, n, {
        float x = a0[i], y = a1[i], z = a2[i];
        float l = sqrtf(x * x + y * y + z * z);
        int32_t ok = vm_lane((l > 0.0f) & (l <= FLT_MAX)) & mask[i];
        float r = vm_blend(1.0f, l, ok);
        o0[i] = vm_blend(0.0f, x / r, ok);
        o1[i] = vm_blend(0.0f, y / r, ok);
        o2[i] = vm_blend(0.0f, z / r, ok);
    });
}

/* The unit vector of the triple slab A into the three slabs of out,
 * stride st, in each active lane of n. */
static void aoc_unit(const VmSlab *A, const int32_t *mask, int n, float *out, int st)
{
    const float *a0 = A->p, *a1 = A->p + A->cs, *a2 = A->p + 2 * (size_t)A->cs;
    if (A->varying) {
        aoc_unit_lanes(a0, a1, a2, mask, n, out, out + st, out + 2 * (size_t)st);
        return;
    }
    float l = sqrtf(a0[0] * a0[0] + a1[0] * a1[0] + a2[0] * a2[0]);
    int ok = l > 0.0f && l <= FLT_MAX;
    float u0 = ok ? a0[0] / l : 0.0f, u1 = ok ? a1[0] / l : 0.0f, u2 = ok ? a2[0] / l : 0.0f;
    for (int i = 0; i < n; i++)
        out[i] = u0, out[st + i] = u1, out[2 * st + i] = u2;
}

/* Raster x, y of lanes 0..n of p0, p1, p2 into rx, ry by matrix m. */
static void aoc_raster_lanes(const float *restrict p0, const float *restrict p1,
                             const float *restrict p2, const float m[4][4], int n,
                             float *restrict rx, float *restrict ry)
{
    float m00 = m[0][0], m10 = m[1][0], m20 = m[2][0], m30 = m[3][0];
    float m01 = m[0][1], m11 = m[1][1], m21 = m[2][1], m31 = m[3][1];
    float m03 = m[0][3], m13 = m[1][3], m23 = m[2][3], m33 = m[3][3];
    VM_FOR(i, n, {
        float x = p0[i], y = p1[i], z = p2[i];
        float r0 = x * m00 + y * m10 + z * m20 + m30;
        float r1 = x * m01 + y * m11 + z * m21 + m31;
        float r3 = x * m03 + y * m13 + z * m23 + m33;
        float w = vm_blend(1.0f, r3, vm_lane(r3 != 0.0f));
        rx[i] = r0 / w;
        ry[i] = r1 / w;
    });
}

/* Raster x, y of every active lane's P into ras (two slabs), and the
 * current-to-raster matrix into m; 0 when the host knows no raster space. */
static int aoc_raster(VmCall *c, const float *P, float *ras, float m[4][4])
{
    if (!c->svc->space || c->svc->space(c->host, "current", "raster", m) != 0)
        return 0;
    int st = c->stride;
    aoc_raster_lanes(P, P + st, P + 2 * (size_t)st, (const float(*)[4])m, c->n, ras, ras + st);
    return 1;
}

/* ---- the frame's records ---- */

typedef struct {
    uint32_t key[AOC_KEYW];     /* the parameters (AocParams.w), the lattice
                                   level and the point's ix, iy */
    float P[3], N[3];           /* the surface the eye sees there, N to the eye */
    float v, rinv;              /* its occlusion and inverse validity radius */
    float rinvh;                /* the mean over its rays of 1 / hit distance (0 for a
                                   miss): the inverse of Ward's harmonic-mean radius */
    float dev;                  /* half the difference of the means of the first and
                                   the last half of its rays: the scale of its noise */
    int ok;                     /* the eye's ray met a surface */
    int used;                   /* a slot of the store's table */
    uint32_t lx, ly;            /* a call's own: the point on the lattice it looks at */
} AocRec;

struct VmAoStore {
    pthread_mutex_t lock;
    AocRec *tab;                /* open addressing, cap a power of two */
    size_t cap, len;
};

VmAoStore *vm_aostore_new(void)
{
    VmAoStore *s = sl_calloc(1, sizeof *s);
    pthread_mutex_init(&s->lock, NULL);
    return s;
}

void vm_aostore_free(VmAoStore *s)
{
    if (!s)
        return;
    pthread_mutex_destroy(&s->lock);
    sl_free(s->tab);
    sl_free(s);
}

static uint32_t aoc_hash(const uint32_t *k)
{
    uint32_t h = 0x9747b28cu;
    for (int q = 0; q < AOC_KEYW; q++)
        h = vm_mix32(h ^ (k[q] + 0x9e3779b9u * (uint32_t)(q + 1)));
    return h;
}

/* The slot of key k in the table: its record, or the free slot it goes in. */
static AocRec *aoc_slot(AocRec *tab, size_t cap, const uint32_t *k)
{
    size_t i = aoc_hash(k) & (cap - 1);
    while (tab[i].used && memcmp(tab[i].key, k, sizeof tab[i].key))
        i = (i + 1) & (cap - 1);
    return &tab[i];
}

/* Copy out the records of recs[0..m) that the store holds (found[j] = 1),
 * under its lock. */
static void aoc_store_get(VmAoStore *s, AocRec *recs, unsigned char *found, int m)
{
    pthread_mutex_lock(&s->lock);
    for (int j = 0; j < m; j++) {
        found[j] = 0;
        if (!s->cap)
            continue;
        const AocRec *r = aoc_slot(s->tab, s->cap, recs[j].key);
        if (r->used) {
            uint32_t lx = recs[j].lx, ly = recs[j].ly;
            recs[j] = *r;
            recs[j].lx = lx, recs[j].ly = ly;
            found[j] = 1;
        }
    }
    pthread_mutex_unlock(&s->lock);
}

/* Keep the records of recs[0..m) not found; one another thread made
 * meanwhile is the same bits. */
static void aoc_store_put(VmAoStore *s, const AocRec *recs, const unsigned char *found, int m)
{
    pthread_mutex_lock(&s->lock);
    for (int j = 0; j < m; j++) {
        if (found[j])
            continue;
        if (2 * (s->len + 1) > s->cap) {
            size_t cap = s->cap ? 2 * s->cap : 1024;
            AocRec *tab = sl_calloc(cap, sizeof *tab);
            for (size_t i = 0; i < s->cap; i++)
                if (s->tab[i].used)
                    *aoc_slot(tab, cap, s->tab[i].key) = s->tab[i];
            sl_free(s->tab);
            s->tab = tab;
            s->cap = cap;
        }
        AocRec *r = aoc_slot(s->tab, s->cap, recs[j].key);
        if (!r->used) {
            *r = recs[j];
            r->used = 1;
            s->len++;
        }
    }
    pthread_mutex_unlock(&s->lock);
}

/* What a lane asks of the records: the first six words of their keys and
 * the values they stand for. */
typedef struct {
    uint32_t w[6];              /* rays, maxdist, cone, bias, distribution, spacing */
    int ns, uniform, has_maxdist;
    float maxdist, ang, bias, spacing;
} AocParams;

static uint32_t float_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static void aoc_params(const VmCall *c, const VmHemi *h, const VmSlab *maxerror,
                       const VmSlab *maxpixeldist, int i, AocParams *a)
{
    memset(a, 0, sizeof *a);
    a->ns = vm_hemi_samples(c, h, i);
    a->has_maxdist = h->maxdist != NULL;
    a->maxdist = h->maxdist ? lane_value(h->maxdist, i) : 1e20f;
    float ang = h->cone ? lane_value(h->cone, i) : VM_PI_F / 2;
    a->ang = ang > 0.0f ? (ang < VM_PI_F / 2 ? ang : VM_PI_F / 2) : 0.0f;
    a->bias = h->bias ? fmax_(lane_value(h->bias, i), 0.0f) : 0.0f;
    a->uniform = h->uniform_dist;
    float pd = maxpixeldist ? lane_value(maxpixeldist, i) : AOC_PIXELDIST;
    pd = pd > 0.0f ? pd : AOC_PIXELDIST;
    pd = pd < AOC_PIXELDIST_MAX ? pd : AOC_PIXELDIST_MAX;
    a->spacing = pd * lane_value(maxerror, i) / 0.4f;
    a->w[0] = (uint32_t)a->ns;
    a->w[1] = a->has_maxdist ? float_bits(a->maxdist) : 0xffffffffu;
    a->w[2] = float_bits(a->ang);
    a->w[3] = float_bits(a->bias);
    a->w[4] = (uint32_t)a->uniform;
    a->w[5] = float_bits(a->spacing);
}

/* Whether every lane of p[0..n) on the mask holds the bits of v. */
static int aoc_lanes_hold(const float *restrict p, const int32_t *restrict mask, int n, float v)
{
    uint32_t ref = float_bits(v), d = 0;
    VM_FOR(i, n, { d |= (float_bits(p[i]) ^ ref) & (uint32_t)mask[i]; });
    return d == 0;
}

/* The camera-space point at depth z (camera z) of the eye's ray through
 * raster (x, y), from the current-to-raster matrix m (row vectors). */
static int aoc_unproject(const float m[4][4], double x, double y, double z, double q[3])
{
    double a11 = m[0][0] - x * m[0][3], a12 = m[1][0] - x * m[1][3];
    double a21 = m[0][1] - y * m[0][3], a22 = m[1][1] - y * m[1][3];
    double r1 = x * (m[2][3] * z + m[3][3]) - (m[2][0] * z + m[3][0]);
    double r2 = y * (m[2][3] * z + m[3][3]) - (m[2][1] * z + m[3][1]);
    double det = a11 * a22 - a12 * a21;
    if (!(fabs(det) > 1e-300) || !isfinite(det))
        return 0;
    q[0] = (r1 * a22 - r2 * a12) / det;
    q[1] = (a11 * r2 - a21 * r1) / det;
    q[2] = z;
    return isfinite(q[0]) && isfinite(q[1]);
}

/* Make the records recs[j] with found[j] == 0: the eye's rays through
 * their lattice points, then each hit's occlusion. */
static void aoc_make(VmCall *c, const AocParams *a, const float m[4][4], AocRec *recs,
                     const unsigned char *found, int nr)
{
    int k = 0;
    int *idx = sl_arena_alloc(c->arena, (size_t)nr * sizeof(int));
    for (int j = 0; j < nr; j++)
        if (!found[j])
            idx[k++] = j;
    if (!k)
        return;
    float *buf = sl_arena_alloc(c->arena, 14 * (size_t)k * sizeof(float));
    float *org[3], *dir[3], *ph[3], *nh[3], *dist = buf + 12 * (size_t)k;
    float *acc = buf + 13 * (size_t)k;
    for (int q = 0; q < 3; q++) {
        org[q] = buf + (size_t)q * k;
        dir[q] = buf + (size_t)(3 + q) * k;
        ph[q] = buf + (size_t)(6 + q) * k;
        nh[q] = buf + (size_t)(9 + q) * k;
    }
    unsigned char *on = sl_arena_alloc(c->arena, (size_t)k);
    uint32_t *site = sl_arena_alloc(c->arena, (size_t)k * sizeof(uint32_t));
    for (int j = 0; j < k; j++) {
        AocRec *r = &recs[idx[j]];
        r->ok = 0;
        r->v = r->rinv = r->rinvh = r->dev = 0.0f;
        float S = a->spacing / (float)(1u << r->key[6]);
        double x = (double)(int32_t)r->key[7] * S, y = (double)(int32_t)r->key[8] * S;
        double q0[3], q1[3];
        on[j] = 0;
        dist[j] = VM_RAY_MISS;
        if (!aoc_unproject(m, x, y, 0.0, q0) || !aoc_unproject(m, x, y, 1.0, q1))
            continue;
        for (int q = 0; q < 3; q++) {
            org[q][j] = (float)q0[q];
            dir[q][j] = (float)(q1[q] - q0[q]);
        }
        on[j] = 1;
    }
    VmRayBatch eye = {.n = k,
                      .mask = on,
                      .org = {org[0], org[1], org[2]},
                      .dir = {dir[0], dir[1], dir[2]},
                      .free_origin = 1,
                      .camera = 1};
    VmRayHits hits = {dist, {ph[0], ph[1], ph[2]}, {nh[0], nh[1], nh[2]}, {NULL, NULL, NULL}};
    c->svc->rayhittest(c->host, &eye, &hits);
    for (int j = 0; j < k; j++) {
        AocRec *r = &recs[idx[j]];
        float d = 0.0f, l = 0.0f, big = 0.0f;
        for (int q = 0; q < 3; q++) {
            d += nh[q][j] * dir[q][j];
            l += nh[q][j] * nh[q][j];
            big = fmax_(big, fabsf(ph[q][j]));
        }
        l = sqrtf(l);
        if (!on[j] || !(dist[j] < 1e20f) || !(l > 0.0f) || !isfinite(big)) {
            on[j] = 0;
            continue;
        }
        for (int q = 0; q < 3; q++) {
            r->N[q] = (d > 0.0f ? -nh[q][j] : nh[q][j]) / l;
            r->P[q] = ph[q][j];
        }
        r->ok = 1;
        site[j] = aoc_hash(r->key);
        acc[j] = 64.0f * FLT_EPSILON * big;      /* off the surface, past its rounding */
    }
    /* the records' rays, sample by sample, in batches of as many samples
     * as make about AOC_RAY_BATCH rays */
    float smax = sinf(a->ang), lim = a->has_maxdist ? a->maxdist : 1e20f;
    int g = AOC_RAY_BATCH / k > 1 ? AOC_RAY_BATCH / k : 1;
    g = g < a->ns ? g : a->ns;
    size_t nb = (size_t)g * (size_t)k;
    float *rb = sl_arena_alloc_raw(c->arena, 14 * nb * sizeof(float), 64);
    float *ro[3], *rd[3], *rp[3], *rn[3], *rdist = rb + 12 * nb, *rtmax = rb + 13 * nb;
    for (int q = 0; q < 3; q++) {
        ro[q] = rb + (size_t)q * nb;
        rd[q] = rb + (size_t)(3 + q) * nb;
        rp[q] = rb + (size_t)(6 + q) * nb;
        rn[q] = rb + (size_t)(9 + q) * nb;
    }
    unsigned char *ron = sl_arena_alloc_raw(c->arena, nb, 1);
    for (size_t t = 0; t < nb; t++)
        ron[t] = on[t % (size_t)k], rtmax[t] = a->maxdist;
    VmRayHits rhits = {rdist, {rp[0], rp[1], rp[2]}, {rn[0], rn[1], rn[2]}, {NULL, NULL, NULL}};
    for (int s0 = 0; s0 < a->ns; s0 += g) {
        int gs = a->ns - s0 < g ? a->ns - s0 : g;
        for (int s = s0; s < s0 + gs; s++)
            for (int j = 0; j < k; j++) {
                if (!on[j])
                    continue;
                const AocRec *r = &recs[idx[j]];
                size_t t = (size_t)(s - s0) * (size_t)k + (size_t)j;
                float u1, u2, ct, dv[3];
                vm_cone_uv_lds(site[j], 0, s, &u1, &u2);
                if (a->uniform)
                    ct = 1.0f - u1 * (1.0f - cosf(a->ang));
                else
                    ct = sqrtf(fmax_(0.0f, 1.0f - u1 * smax * smax));
                vm_cone_dir(r->N, ct, u2, dv);
                for (int q = 0; q < 3; q++) {
                    rd[q][t] = dv[q];
                    ro[q][t] = r->P[q] + acc[j] * r->N[q] + a->bias * dv[q];
                }
                rdist[t] = VM_RAY_MISS;
            }
        VmRayBatch rays = {.n = gs * k,
                           .mask = ron,
                           .org = {ro[0], ro[1], ro[2]},
                           .dir = {rd[0], rd[1], rd[2]},
                           .transmission = 1,
                           .tmax = a->has_maxdist ? rtmax : NULL,
                           .free_origin = 1};
        c->svc->rayhittest(c->host, &rays, &rhits);
        for (int s = s0; s < s0 + gs; s++)
            for (int j = 0; j < k; j++) {
                if (!on[j])
                    continue;
                AocRec *r = &recs[idx[j]];
                float dj = rdist[(size_t)(s - s0) * (size_t)k + (size_t)j];
                if (dj < lim) {
                    r->v += 1.0f;
                    r->dev += 2 * s < a->ns ? 1.0f : -1.0f;
                }
                if (dj < 1e20f) {
                    r->rinv = fmax_(r->rinv, 2.0f / fmax_(dj, 1e-6f));
                    r->rinvh += 1.0f / fmax_(dj, 1e-6f);
                }
            }
    }
    for (int j = 0; j < k; j++)
        if (recs[idx[j]].ok) {
            AocRec *r = &recs[idx[j]];
            float late = 0.5f * (r->v - r->dev), early = r->v - late;
            int ne = (a->ns + 1) / 2, nl = a->ns / 2;
            r->dev = nl > 0 ? 0.5f * fabsf(early / (float)ne - late / (float)nl) : 0.0f;
            r->v /= (float)a->ns;
            r->rinvh /= (float)a->ns;
        }
}

/* The error of point i (at P, unit normal nrm) taking the value of
 * record r, in units of the bound: below 1 it may; infinite where no
 * nearness of r would do (no record there, or a normal turned away). */
static float aoc_rec_error(const AocCtx *x, int i, const AocRec *r, float rinv)
{
    int st = x->st;
    float me = lane_value(x->maxerror, i);
    if (!r->ok || !(me > 0.0f) || !isfinite(me))
        return INFINITY;
    float d2 = 0.0f, dot = 0.0f;
    for (int q = 0; q < 3; q++) {
        float d = x->P[q * st + i] - r->P[q];
        d2 += d * d;
        dot += x->nrm[q * st + i] * r->N[q];
    }
    if (!(dot > 0.0f))
        return INFINITY;
    float e1 = sqrtf(d2) * rinv;
    float e2 = sqrtf(fmax_(0.0f, 1.0f - dot) * aoc_normal_scale);
    return (0.4f / me) * fmax_(e1, e2);
}

/* Catmull-Rom's weights of the four records of a row at t in [0, 1) of
 * the cell between the middle two. */
static inline __attribute__((always_inline)) void aoc_cr(float t, float w[4])
{
    float t2 = t * t, t3 = t2 * t;
    w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
    w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
    w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
    w[3] = 0.5f * (t3 - t2);
}

/* What the bicubic blend of a cell asks of its 4 x 4 records (row by
 * row), gathered once for all the cell's points. */
typedef struct {
    float P[3][16], N[3][16], rh[16], val[16];
    float noise;                /* the RMS of the records' dev */
    float cubic;                /* the largest cubic term the cell can hold */
    int ok;                     /* every record's eye ray met a surface */
    int all;                    /* every point of the cell is within Ward's bound of
                                   every record (aoc_span_within) */
} AocStencil;

/* The points of a cell at a level: the box about their P, the spread of
 * their normals about the first one's, and the least maxerror. Every
 * figure is finite: a point goes to the records only with a finite raster
 * position and a unit normal, and a call only with a finite maxerror. */
typedef struct {
    float lo[3], hi[3];
    float n0[3], e2;            /* the first point's normal, the largest |N - n0|^2 */
    float me;
    int n;                      /* points */
} AocSpan;

static void aoc_span_add(AocSpan *b, const AocCtx *x, int i)
{
    int st = x->st;
    float p0 = x->P[i], p1 = x->P[st + i], p2 = x->P[2 * st + i];
    float n0 = x->nrm[i], n1 = x->nrm[st + i], n2 = x->nrm[2 * st + i];
    float me = lane_value(x->maxerror, i);
    if (b->n++ == 0) {
        b->lo[0] = b->hi[0] = p0, b->lo[1] = b->hi[1] = p1, b->lo[2] = b->hi[2] = p2;
        b->n0[0] = n0, b->n0[1] = n1, b->n0[2] = n2;
        b->e2 = 0.0f, b->me = me;
        return;
    }
    b->lo[0] = fmin_(b->lo[0], p0), b->hi[0] = fmax_(b->hi[0], p0);
    b->lo[1] = fmin_(b->lo[1], p1), b->hi[1] = fmax_(b->hi[1], p1);
    b->lo[2] = fmin_(b->lo[2], p2), b->hi[2] = fmax_(b->hi[2], p2);
    float d0 = n0 - b->n0[0], d1 = n1 - b->n0[1], d2 = n2 - b->n0[2];
    b->e2 = fmax_(b->e2, d0 * d0 + d1 * d1 + d2 * d2);
    b->me = fmin_(b->me, me);
}

/* Whether every point of span b passes aoc_cubic's test against every
 * record of s, so that the test need not run point by point. The
 * distance part is the test's own arithmetic on the box's farthest
 * coordinates and the largest (0.4 / maxerror)^2, which rounding keeps at
 * least the point's; the normal part bounds N.Nk below by n0.Nk less
 * |N - n0| |Nk|, less a margin well past the rounding of either dot. */
static int aoc_span_within(const AocSpan *b, const AocStencil *s)
{
    if (!s->ok || b->n <= 0 || !(b->me > 0.0f))
        return 0;
    float s2 = (0.4f / b->me) * (0.4f / b->me), e = sqrtf(b->e2);
    for (int q = 0; q < 16; q++) {
        float d[3], dot = 0.0f, nl = 0.0f;
        for (int c = 0; c < 3; c++) {
            d[c] = fmax_(b->hi[c] - s->P[c][q], s->P[c][q] - b->lo[c]);
            dot += b->n0[c] * s->N[c][q];
            nl += s->N[c][q] * s->N[c][q];
        }
        float d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        dot -= e * sqrtf(nl) + 1e-5f;
        if (!(dot > 0.0f) || !(s2 * d2 * s->rh[q] * s->rh[q] < 1.0f) ||
            !(s2 * (1.0f - dot) * aoc_normal_scale < 1.0f))
            return 0;
    }
    return 1;
}

static void aoc_stencil(const AocRec *recs, const int *k, AocStencil *s)
{
    float dev2 = 0.0f, d3x = 0.0f, d3y = 0.0f;
    s->ok = 1;
    for (int q = 0; q < 16; q++) {
        const AocRec *r = &recs[k[q]];
        s->ok &= r->ok;
        for (int c = 0; c < 3; c++)
            s->P[c][q] = r->P[c], s->N[c][q] = r->N[c];
        s->rh[q] = r->rinvh;
        s->val[q] = r->v;
        dev2 += r->dev * r->dev;
    }
    s->noise = sqrtf(dev2 / 16.0f);
    const float *val = s->val;
    for (int r = 0; r < 4; r++) {
        const float *row = &val[4 * r];
        d3x = fmax_(d3x, fabsf(row[3] - 3.0f * row[2] + 3.0f * row[1] - row[0]));
        d3y = fmax_(d3y, fabsf(val[12 + r] - 3.0f * val[8 + r] + 3.0f * val[4 + r] - val[r]));
    }
    /* max |t (t - 1) (2t - 1)| / 6 times the third differences */
    s->cubic = AOC_CUBIC_TERM * (d3x + d3y);
}

/* The bicubic value at (fx, fy) of the cell of lane i from its stencil:
 * 1 with *v where the point is within Ward's bound of every record, its
 * radius the harmonic mean of its hits, and the records' estimate of the
 * interpolation's error is below AOC_VALUE_TOL maxerror. Otherwise 0 with
 * *skip the lattices to go finer (0: the bicubic does not apply, the
 * corners may serve bilinearly). */
static int aoc_cubic(const AocCtx *x, int i, const AocStencil *s, float fx, float fy, float *v,
                     uint32_t *skip)
{
    int st = x->st;
    float me = lane_value(x->maxerror, i);
    int bad = !s->ok;
    if (!s->all) {
        float s2 = (0.4f / me) * (0.4f / me);
        float P[3] = {x->P[i], x->P[st + i], x->P[2 * st + i]};
        float N[3] = {x->nrm[i], x->nrm[st + i], x->nrm[2 * st + i]};
        /* aoc_rec_error below 1, squared, for the sixteen at once (a loop
         * the vectoriser takes) */
        for (int q = 0; q < 16; q++) {
            float dx = P[0] - s->P[0][q], dy = P[1] - s->P[1][q], dz = P[2] - s->P[2][q];
            float d2 = dx * dx + dy * dy + dz * dz;
            float dot = N[0] * s->N[0][q] + N[1] * s->N[1][q] + N[2] * s->N[2][q];
            bad |= !(dot > 0.0f) | !(s2 * d2 * s->rh[q] * s->rh[q] < 1.0f) |
                   !(s2 * (1.0f - dot) * aoc_normal_scale < 1.0f);
        }
    }
    if (bad) {
        *skip = 0;
        return 0;
    }
    const float *val = s->val;
    float wx[4], wy[4], cub = 0.0f;
    aoc_cr(fx, wx);
    aoc_cr(fy, wy);
    for (int b = 0; b < 4; b++)
        for (int a = 0; a < 4; a++)
            cub += wx[a] * wy[b] * val[4 * b + a];
    float lin = (1.0f - fx) * (1.0f - fy) * val[5] + fx * (1.0f - fy) * val[6] +
                (1.0f - fx) * fy * val[9] + fx * fy * val[10];
    /* with a share of the step from the bilinear blend (what a quartic
     * term leaves where the cubic one vanishes) */
    float est = fmax_(s->cubic, AOC_STEP_SHARE * fabsf(cub - lin));
    float tol = fmax_(AOC_VALUE_TOL * me, AOC_NOISE_SHARE * s->noise);
    if (!(est < tol)) {
        *skip = est >= 16.0f * tol ? (uint32_t)floorf(0.5f * log2f(est / tol)) : 1;
        return 0;
    }
    *v = fabsf(cub - lin) < s->noise ? lin : clamp01(cub);
    return 1;
}

/* The frame's records for the active lanes of an occlusion call on a
 * camera grid: each lane they serve gets its value in out[0]; rest[i] is
 * -1 for every active lane they do not. Returns 0 (rest untouched) when
 * the records do not apply. */
static int aoc_frame(const AocCtx *x, const VmHemi *h, const VmSlab *maxpixeldist,
                     const float m[4][4], float *const out[3], int32_t *rest)
{
    VmCall *c = x->c;
    if (h->shade || c->grid->raylevel != 0 || !x->ras || !c->svc->aostore)
        return 0;
    int n = c->n, st = x->st, i0 = -1;
    const VmSlab *lanewise[6] = {h->samples ? h->samples : &c->args[2], h->maxdist, h->cone,
                                 h->bias, x->maxerror, maxpixeldist};
    const VmSlab *vary[6];
    int nvary = 0;
    for (int q = 0; q < 6; q++)
        if (lanewise[q] && lanewise[q]->varying)
            vary[nvary++] = lanewise[q];
    /* a lane whose varying arguments hold the bits of the last lane
     * checked asks what that one does; most calls' lanes all hold the
     * first active lane's */
    for (int i = 0; i < n && nvary > 0; i++)
        if (c->mask[i]) {
            int q = 0;
            while (q < nvary && aoc_lanes_hold(vary[q]->p, c->mask, n, vary[q]->p[i]))
                q++;
            if (q == nvary)
                nvary = 0;
            break;
        }
    AocParams a, b;
    for (int i = 0, last = -1; i < n; i++) {
        if (!c->mask[i])
            continue;
        if (i0 < 0) {
            aoc_params(c, h, x->maxerror, maxpixeldist, i, &a);
            i0 = last = i;
            if (!nvary)
                break;              /* every lane asks the same */
            continue;
        }
        int same = 1;
        for (int q = 0; q < nvary; q++)
            same &= float_bits(vary[q]->p[i]) == float_bits(vary[q]->p[last]);
        if (same)
            continue;
        aoc_params(c, h, x->maxerror, maxpixeldist, i, &b);
        if (memcmp(a.w, b.w, sizeof a.w))
            return 0;
        last = i;
    }
    if (i0 < 0 || a.ns < 1 || !(a.spacing >= AOC_MIN_SPACING))
        return 0;
    VmAoStore *store = c->svc->aostore(c->host);
    if (!store)
        return 0;
    int *pend = sl_arena_alloc_raw(c->arena, (size_t)n * sizeof(int), sizeof(int));
    uint32_t *plev = sl_arena_alloc_raw(c->arena, (size_t)n * sizeof(uint32_t), sizeof(uint32_t));
    int np = 0;
    for (int i = 0; i < n; i++) {
        if (!c->mask[i])
            continue;
        rest[i] = -1;
        float rx = x->ras[i], ry = x->ras[st + i];
        float l = x->nrm[i] * x->nrm[i] + x->nrm[st + i] * x->nrm[st + i] +
                  x->nrm[2 * st + i] * x->nrm[2 * st + i];
        if (fabsf(rx) < 1e7f && fabsf(ry) < 1e7f && l > 0.0f)
            plev[np] = 0, pend[np++] = i;
    }
    /* a pending point's cell at the level, and its place in the cell (its
     * raster position over the lattice's spacing, less the cell's corner) */
    int *pcell = sl_arena_alloc_raw(c->arena, (size_t)n * sizeof(int), sizeof(int));
    float *pfx = sl_arena_alloc_raw(c->arena, 2 * (size_t)n * sizeof(float), sizeof(float));
    float *pfy = pfx + n;
    AocSpan *span = sl_arena_alloc_raw(c->arena, (size_t)n * sizeof(AocSpan), sizeof(float));
    int32_t *cellx = sl_arena_alloc_raw(c->arena, 2 * (size_t)n * sizeof(int32_t), sizeof(int32_t));
    int32_t *celly = cellx + n;
    int ccap = 16;
    while (ccap < 2 * np)
        ccap *= 2;
    int *cslot = sl_arena_alloc(c->arena, (size_t)ccap * sizeof(int));
    uint32_t top = 0;
    while (top < 24 && a.spacing / (float)(2u << top) >= AOC_MIN_SPACING)
        top++;
    for (uint32_t lev = 0; np > 0 && lev <= top; lev++) {
        float S = a.spacing / (float)(1u << lev);
        for (int q = 0; q < ccap; q++)
            cslot[q] = -1;
        int ncell = 0, prev = -1;
        for (int p = 0; p < np; p++) {
            if (plev[p] != lev)
                continue;
            int i = pend[p];
            /* floor by truncation: |q| < 1e7 / AOC_MIN_SPACING, so every
             * integer on the way is exact in a float */
            float qx = x->ras[i] / S, qy = x->ras[st + i] / S;
            int32_t ix = (int32_t)qx, iy = (int32_t)qy;
            ix -= qx < (float)ix, iy -= qy < (float)iy;
            pfx[p] = qx - (float)ix, pfy[p] = qy - (float)iy;
            if (prev < 0 || cellx[prev] != ix || celly[prev] != iy) {
                /* not the last point's cell (neighbours mostly share one) */
                uint32_t hh = vm_mix32((uint32_t)ix * 0x9e3779b9u ^ vm_mix32((uint32_t)iy)) &
                              (uint32_t)(ccap - 1);
                while (cslot[hh] >= 0 && (cellx[cslot[hh]] != ix || celly[cslot[hh]] != iy))
                    hh = (hh + 1) & (uint32_t)(ccap - 1);
                if (cslot[hh] < 0) {
                    cellx[ncell] = ix, celly[ncell] = iy, span[ncell].n = 0;
                    cslot[hh] = ncell++;
                }
                prev = cslot[hh];
            }
            pcell[p] = prev;
            aoc_span_add(&span[prev], x, i);
        }
        if (!ncell)
            continue;
        /* each cell's 4 x 4 records, (ix - 1, iy - 1) to (ix + 2, iy + 2) */
        int rcap = 16;
        while (rcap < 32 * ncell)
            rcap *= 2;
        int *slot = sl_arena_alloc(c->arena, (size_t)rcap * sizeof(int));
        int *crec = sl_arena_alloc(c->arena, 16 * (size_t)ncell * sizeof(int));
        AocRec *recs = sl_arena_alloc(c->arena, 16 * (size_t)ncell * sizeof(AocRec));
        unsigned char *found = sl_arena_alloc(c->arena, 16 * (size_t)ncell);
        for (int q = 0; q < rcap; q++)
            slot[q] = -1;
        int nr = 0;
        for (int cc = 0; cc < ncell; cc++)
            for (int q = 0; q < 16; q++) {
                uint32_t kx = (uint32_t)(cellx[cc] + (q & 3) - 1);
                uint32_t ky = (uint32_t)(celly[cc] + (q >> 2) - 1);
                uint32_t hh = vm_mix32(kx * 0x9e3779b9u ^ vm_mix32(ky)) & (uint32_t)(rcap - 1);
                while (slot[hh] >= 0 && (recs[slot[hh]].lx != kx || recs[slot[hh]].ly != ky))
                    hh = (hh + 1) & (uint32_t)(rcap - 1);
                if (slot[hh] < 0) {
                    AocRec *r = &recs[nr];
                    memset(r, 0, sizeof *r);
                    memcpy(r->key, a.w, sizeof a.w);
                    uint32_t cl = lev, cx = kx, cy = ky;
                    while (cl > 0 && !(cx & 1) && !(cy & 1))    /* a coarser lattice's point */
                        cl--, cx = (uint32_t)((int32_t)cx / 2), cy = (uint32_t)((int32_t)cy / 2);
                    r->key[6] = cl, r->key[7] = cx, r->key[8] = cy;
                    r->lx = kx, r->ly = ky;
                    slot[hh] = nr++;
                }
                crec[16 * cc + q] = slot[hh];
            }
        aoc_store_get(store, recs, found, nr);
        aoc_make(c, &a, m, recs, found, nr);
        aoc_store_put(store, recs, found, nr);
        AocStencil *sten = sl_arena_alloc(c->arena, (size_t)ncell * sizeof(AocStencil));
        for (int cc = 0; cc < ncell; cc++) {
            aoc_stencil(recs, &crec[16 * cc], &sten[cc]);
            sten[cc].all = aoc_span_within(&span[cc], &sten[cc]);
        }
        int left = 0;
        for (int p = 0; p < np; p++) {
            int i = pend[p];
            if (plev[p] != lev) {
                pend[left] = i, plev[left++] = plev[p];
                continue;
            }
            const int *k = &crec[16 * pcell[p]];
            float fx = pfx[p], fy = pfy[p];
            float v;
            uint32_t skip = 1;
            if (aoc_cubic(x, i, &sten[pcell[p]], fx, fy, &v, &skip)) {
                out[0][i] = v;
                rest[i] = 0;
                continue;
            }
            if (skip == 0) {
                /* the four corners alone, bilinearly, within Ward's bound
                 * of each, the validity radius half the nearest hit */
                static const int inner[4] = {5, 6, 9, 10};
                float w[4] = {(1.0f - fx) * (1.0f - fy), fx * (1.0f - fy), (1.0f - fx) * fy,
                              fx * fy};
                float err = 0.0f;
                for (int q = 0; q < 4; q++)
                    if (w[q] > 0.0f) {
                        const AocRec *r = &recs[k[inner[q]]];
                        err = fmax_(err, aoc_rec_error(x, i, r, r->rinv));
                    }
                if (err < 1.0f) {
                    v = 0.0f;
                    for (int q = 0; q < 4; q++)
                        if (w[q] > 0.0f)
                            v += w[q] * recs[k[inner[q]]].v;
                    out[0][i] = v;
                    rest[i] = 0;
                    continue;
                }
                /* the lattice whose cells are small enough, the error
                 * taken to shrink with the distance */
                skip = isfinite(err) && err >= 4.0f ? (uint32_t)floorf(log2f(err)) : 1;
            }
            if (lev + skip <= top)
                pend[left] = i, plev[left++] = lev + skip;
        }
        np = left;
    }
    return 1;
}

/* ---- the grid's own points ---- */

/* The grid's cache over the active lanes of x->c (every lane of a block
 * then in its cells); 0, touching nothing, for a grid without topology. */
static int aoc_grid(const AocCtx *x0, const VmHemi *h, float *const out[3])
{
    VmCall *c = x0->c;
    const VmBlock *blocks;
    VmBlock one;
    int nb = vm_grid_blocks(c->grid, &blocks, &one), n = c->n, st = c->stride;
    int nc = h->shade ? 3 : 1, cells_max = 0;
    for (int b = 0; b < nb; b++) {
        if (blocks[b].nu < 2 || blocks[b].nv < 2 || blocks[b].off + blocks[b].nu * blocks[b].nv > n)
            return 0;
        cells_max += blocks[b].nu * blocks[b].nv;
    }
    float *rinv = sl_arena_alloc(c->arena, (size_t)st * sizeof(float));
    unsigned char *state = sl_arena_alloc(c->arena, (size_t)st);
    unsigned char *sel = sl_arena_alloc(c->arena, (size_t)st);
    AocCell *cur = sl_arena_alloc(c->arena, (size_t)cells_max * sizeof(AocCell));
    AocCell *next = sl_arena_alloc(c->arena, (size_t)cells_max * sizeof(AocCell));
    AocCtx x = *x0;
    x.rinv = rinv;
    x.state = state;
    int m = 0;
    for (int b = 0; b < nb; b++) {
        const VmBlock *k = &blocks[b];
        for (int v0 = 0; v0 < k->nv - 1; v0 += AOC_CELL)
            for (int u0 = 0; u0 < k->nu - 1; u0 += AOC_CELL) {
                AocCell e = {k->off, k->nu, u0, v0, u0 + AOC_CELL, v0 + AOC_CELL};
                e.u1 = e.u1 < k->nu - 1 ? e.u1 : k->nu - 1;
                e.v1 = e.v1 < k->nv - 1 ? e.v1 : k->nv - 1;
                cur[m++] = e;
            }
    }
    while (m > 0) {
        int any = 0;
        memset(sel, 0, (size_t)n);
        for (int j = 0; j < m; j++) {
            int k[4];
            aoc_corners(&cur[j], k);
            for (int q = 0; q < 4; q++)
                if (c->mask[k[q]] && state[k[q]] != 1)
                    sel[k[q]] = 1, state[k[q]] = 1, any = 1;
        }
        if (any)
            vm_hemi_trace(c, h, sel, out, rinv);
        int mn = 0;
        for (int j = 0; j < m; j++) {
            const AocCell *e = &cur[j];
            if (e->u1 - e->u0 <= 1 && e->v1 - e->v0 <= 1)
                continue;               /* every point a corner: traced */
            if (aoc_cell_ok(&x, e))
                aoc_blend(&x, e, nc, out, state);
            else
                aoc_split(e, next, &mn);
        }
        AocCell *t = cur;
        cur = next, next = t, m = mn;
    }
    return 1;
}

int vm_aocache(VmCall *c, const VmHemi *h, const VmSlab *maxerror, const VmSlab *maxpixeldist,
               float *const out[3])
{
    int n = c->n, st = c->stride;
    int on = 0, off = 0, badpd = 0;
    for (int i = 0; i < n; i++) {
        if (!c->mask[i])
            continue;
        float me = lane_value(maxerror, i);
        if (me > 0.0f && isfinite(me))
            on = 1;
        else
            off |= me == 0.0f ? 1 : 2;
        if (maxpixeldist) {
            float pd = lane_value(maxpixeldist, i);
            badpd |= !(pd > 0.0f);
        }
    }
    const char *what = h->shade ? "indirectdiffuse" : "occlusion";
    char msg[160];
    if (off & 2) {
        snprintf(msg, sizeof msg, "%s: \"maxerror\" must be a number >= 0; every point is traced",
                 what);
        vm_call_warn_once(c, msg);
    }
    if (!on || off)
        return 0;
    if (badpd) {
        snprintf(msg, sizeof msg, "%s: \"maxpixeldist\" must be a number > 0; %g is used", what,
                 (double)AOC_PIXELDIST);
        vm_call_warn_once(c, msg);
    }
    VmHemi hl = *h;
    hl.lds = 1;
    const float *P = c->grid->g[GL_P];
    float *nrm = sl_arena_alloc(c->arena, 3 * (size_t)st * sizeof(float));
    float *ras = sl_arena_alloc(c->arena, 2 * (size_t)st * sizeof(float));
    aoc_unit(&c->args[1], c->mask, n, nrm, st);
    float m[4][4];
    AocCtx x = {c, maxerror, maxpixeldist, P, nrm, aoc_raster(c, P, ras, m) ? ras : NULL,
                NULL, NULL, st};
    int32_t *rest = sl_arena_alloc(c->arena, (size_t)st * sizeof(int32_t));
    if (!aoc_frame(&x, &hl, maxpixeldist, m, out, rest))
        return aoc_grid(&x, &hl, out);
    int left = 0;
    for (int i = 0; i < n; i++)
        left |= rest[i] != 0;
    if (!left)
        return 1;
    VmCall sub = *c;
    sub.mask = rest;
    sub.all_on = 0;
    x.c = &sub;
    if (aoc_grid(&x, &hl, out))
        return 1;
    unsigned char *sel = sl_arena_alloc(c->arena, (size_t)st);
    for (int i = 0; i < n; i++)
        sel[i] = rest[i] != 0;
    vm_hemi_trace(c, h, sel, out, NULL);
    return 1;
}
