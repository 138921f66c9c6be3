/* aocache.c: the interpolating cache of occlusion() and indirectdiffuse()
 * with "maxerror" > 0, over the diced grid being shaded.
 *
 * Each diced block of the grid (vm.h) is cut into cells of at most
 * AOC_CELL x AOC_CELL micropolygons (a grid of the default 256 is one
 * cell). The corners of every cell are traced (vm_hemi_trace, one batch
 * of rays for all the cells of a level). A cell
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
 * and P is within sqrt(2) "maxpixeldist" raster pixels of Pk (20 unless
 * given: the traced points of a cell are at most that many pixels apart;
 * not checked where the host knows no raster space). "maxerror" 0 (the
 * default) leaves the cache out: every point is traced.
 *
 * A traced point casts its rays along the low-discrepancy sequence of
 * vm/sampling.h, seeded by the point as every sample is, whatever sampler
 * the grid has (a few strongly stratified estimates are what an
 * interpolation wants). Which points are traced depends only on the
 * grid's own points, so the result is the same bits on any number of
 * threads. The cache does not reach across grids: every grid traces its
 * own corners. A grid without topology (ray hits) is traced point by
 * point, as it is with "maxerror" 0. */
#include <math.h>
#include <string.h>
#include "aocache.h"
#include "kernels_lanes.h"

#define AOC_CELL 32             /* largest cell side, in micropolygons */
#define AOC_PIXELDIST 20.0f     /* "maxpixeldist" when not given */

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

/* Raster x, y of every active lane's P into ras (two slabs); 0 when the
 * host knows no raster space. */
static int aoc_raster(VmCall *c, const float *P, float *ras)
{
    float m[4][4];
    if (!c->svc->space || c->svc->space(c->host, "current", "raster", m) != 0)
        return 0;
    int st = c->stride;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        float p[3] = {P[i], P[st + i], P[2 * st + i]}, r[4];
        for (int q = 0; q < 4; q++)
            r[q] = p[0] * m[0][q] + p[1] * m[1][q] + p[2] * m[2][q] + m[3][q];
        float w = r[3] != 0.0f ? r[3] : 1.0f;
        ras[i] = r[0] / w;
        ras[st + i] = r[1] / w;
    }
    return 1;
}

int vm_aocache(VmCall *c, const VmHemi *h, const VmSlab *maxerror, const VmSlab *maxpixeldist,
               float *const out[3])
{
    const VmBlock *blocks;
    VmBlock one;
    int nb = vm_grid_blocks(c->grid, &blocks, &one), n = c->n, st = c->stride;
    int nc = h->shade ? 3 : 1, cells_max = 0;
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
    for (int b = 0; b < nb; b++) {
        if (blocks[b].nu < 2 || blocks[b].nv < 2 || blocks[b].off + blocks[b].nu * blocks[b].nv > n)
            return 0;
        cells_max += blocks[b].nu * blocks[b].nv;
    }
    VmHemi hl = *h;
    hl.lds = 1;
    h = &hl;
    const float *P = c->grid->g[GL_P];
    float *nrm = sl_arena_alloc(c->arena, 3 * (size_t)st * sizeof(float));
    float *rinv = sl_arena_alloc(c->arena, (size_t)st * sizeof(float));
    float *ras = sl_arena_alloc(c->arena, 2 * (size_t)st * sizeof(float));
    unsigned char *state = sl_arena_alloc(c->arena, (size_t)st);
    unsigned char *sel = sl_arena_alloc(c->arena, (size_t)st);
    AocCell *cur = sl_arena_alloc(c->arena, (size_t)cells_max * sizeof(AocCell));
    AocCell *next = sl_arena_alloc(c->arena, (size_t)cells_max * sizeof(AocCell));
    for (int i = 0; i < n; i++) {
        if (!c->mask[i])
            continue;
        float a[3] = {lane_value(&c->args[1], i), 0, 0};
        for (int q = 1; q < 3; q++)
            a[q] = c->args[1].p[q * c->args[1].cs + (c->args[1].varying ? i : 0)];
        float l = sqrtf(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        for (int q = 0; q < 3; q++)
            nrm[q * st + i] = l > 0.0f && isfinite(l) ? a[q] / l : 0.0f;
    }
    AocCtx x = {c, maxerror, maxpixeldist, P, nrm, aoc_raster(c, P, ras) ? ras : NULL,
                rinv, state, st};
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
