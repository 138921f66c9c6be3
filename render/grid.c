/* grid.c: the dicing-rate estimate and dicing.
 *
 * The dicing rate comes from a 5 x 5 lattice of surface points of
 * the piece: the longest raster polyline along u and along v, divided by the
 * micropolygon side sqrt(ShadingRate). Dicing evaluates the primitive at
 * every grid point, takes the results to camera space (points and
 * derivatives by the object-to-camera matrix, normals by its inverse
 * transpose) and lays them out as the VM's slabs.
 *
 * Grid points are placed at u = u0 (1 - i/nu) + u1 (i/nu), exactly u0 and
 * u1 at the ends. Neighbouring grids diced at different rates would still
 * leave T-junction cracks between their boundary rows (a sliver where the
 * coarser row's chords cut inside the finer row's points); with GridEdges
 * (grid.h) both rows lie on the line's one canonical polyline instead: its
 * vertices are evaluated exactly and shared bit for bit, and the other
 * boundary points are put on its chords. Only where the hider puts the
 * boundary points moves (Grid.Phide): P, the normals and the parameters
 * stay the surface's, so a point on a chord, which lies inside a convex
 * surface by the chord's sag, neither shades nor casts rays from there
 * (its rays would hit the surface it sits under). */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "grid.h"
#include "nurbs.h"
#include "primvar.h"

#define LATTICE 5
#define GRID_EDGE_MAX_LEAVES 256
#define GRID_EDGE_MAX_LEVEL 30

static float lerp_exact(float a, float b, int i, int n)
{
    float f = (float)i / (float)n;
    return a * (1.0f - f) + b * f;
}

int grid_piece_extent(const PrimPiece *pc, const Camera *cam, float *lu, float *lv)
{
    float pos[LATTICE][LATTICE][3], ras[LATTICE][LATTICE][2];
    int front = 1;
    for (int j = 0; j < LATTICE; j++) {
        float v = lerp_exact(pc->v0, pc->v1, j, LATTICE - 1);
        for (int i = 0; i < LATTICE; i++) {
            float u = lerp_exact(pc->u0, pc->u1, i, LATTICE - 1);
            float Po[3];
            prim_eval_P(pc->prim, u, v, Po);
            mat4_point(&pc->prim->obj_to_camera, Po, pos[j][i]);
            float r[3];
            cam_raster(cam, pos[j][i], r);
            if (!(pos[j][i][2] >= cam->near_clip) || !(pos[j][i][2] > 0.0f) ||
                !isfinite(r[0]) || !isfinite(r[1]))
                front = 0;
            ras[j][i][0] = r[0];
            ras[j][i][1] = r[1];
        }
    }
    float mu = 0.0f, mv = 0.0f;
    for (int j = 0; j < LATTICE; j++) {
        float su = 0.0f, sv = 0.0f;
        for (int i = 0; i + 1 < LATTICE; i++) {
            float d[3], e[3];
            int dims = front ? 2 : 3;
            for (int k = 0; k < dims; k++) {
                d[k] = front ? ras[j][i + 1][k] - ras[j][i][k] : pos[j][i + 1][k] - pos[j][i][k];
                e[k] = front ? ras[i + 1][j][k] - ras[i][j][k] : pos[i + 1][j][k] - pos[i][j][k];
            }
            if (!front) {
                su += sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                sv += sqrtf(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            } else {
                su += sqrtf(d[0] * d[0] + d[1] * d[1]);
                sv += sqrtf(e[0] * e[0] + e[1] * e[1]);
            }
        }
        if (su > mu) mu = su;
        if (sv > mv) mv = sv;
    }
    *lu = mu;
    *lv = mv;
    return front;
}

static int rate_count(float len, float side)
{
    float n = ceilf(len / side - 1e-3f);
    if (!(n >= 1.0f))
        return 1;
    return n > 65536.0f ? 65536 : (int)n;
}

int grid_dice_rate(const PrimPiece *pc, const Camera *cam, float shading_rate,
                   int *nu, int *nv, float *lu, float *lv)
{
    int front = grid_piece_extent(pc, cam, lu, lv);
    float rate = shading_rate > SHADING_RATE_MIN ? shading_rate : SHADING_RATE_MIN;
    float side = sqrtf(rate);
    *nu = rate_count(*lu, side);
    *nv = rate_count(*lv, side);
    /* a curved primitive keeps a few micropolygons across its parameter
     * range however coarse the rate, so it stays a closed, roughly round
     * shape (one micropolygon of a whole sphere is a bow tie) */
    int mu = (int)ceilf((float)prim_min_cells(pc->prim, 0) * (pc->u1 - pc->u0));
    int mv = (int)ceilf((float)prim_min_cells(pc->prim, 1) * (pc->v1 - pc->v0));
    *nu = *nu > mu ? *nu : mu;
    *nv = *nv > mv ? *nv : mv;
    return front;
}

void grid_alloc_globals(Grid *g, SlArena *a, uint32_t mask)
{
    for (int q = 0; q < GL_COUNT; q++)
        if (mask & GL_BIT(q))
            g->slab[q] = grid_slab(a, g->stride, sl_kind_floats(sl_type_kind(sl_global_type(q))));
}

float *grid_slab(SlArena *a, int stride, int k)
{
    return sl_arena_alloc_aligned(a, (size_t)stride * (size_t)k * sizeof(float), VM_ALIGN);
}

float *grid_slab_filled(SlArena *a, int stride, int n, int k)
{
    float *s = sl_arena_alloc_raw(a, (size_t)stride * (size_t)k * sizeof(float), VM_ALIGN);
    for (int r = 0; r < k; r++)
        memset(s + (size_t)r * stride + n, 0, (size_t)(stride - n) * sizeof(float));
    return s;
}

static float det3(const Mat4 *m)
{
    const float (*a)[4] = m->m;
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

static void unit_or(float n[3], const float fallback[3])
{
    float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0.0f && isfinite(l)) {
        n[0] /= l, n[1] /= l, n[2] /= l;
    } else {
        n[0] = fallback[0], n[1] = fallback[1], n[2] = fallback[2];
    }
}

typedef float V4f __attribute__((vector_size(16)));
typedef int32_t V4i __attribute__((vector_size(16)));

/* Points [0, n) of a triple slab taken to r_j = x a[j][0] + y a[j][1] +
 * z a[j][2] (mat4_vector's and mat4_normal's sums, in their order), four
 * points at a time. */
static void slab_linear(float *s, int S, int n, const float a[3][3])
{
    int k = 0;
    for (; k + 4 <= n; k += 4) {
        V4f x, y, z, r[3];
        memcpy(&x, s + k, sizeof x);
        memcpy(&y, s + S + k, sizeof y);
        memcpy(&z, s + 2 * S + k, sizeof z);
        for (int j = 0; j < 3; j++)
            r[j] = x * a[j][0] + y * a[j][1] + z * a[j][2];
        for (int j = 0; j < 3; j++)
            memcpy(s + j * S + k, &r[j], sizeof r[j]);
    }
    for (; k < n; k++) {
        float x = s[k], y = s[S + k], z = s[2 * S + k];
        for (int j = 0; j < 3; j++)
            s[j * S + k] = x * a[j][0] + y * a[j][1] + z * a[j][2];
    }
}

/* unit_or(n, (0, 0, -1)) times flip on points [0, n) of a triple slab,
 * four at a time: the same float operations lane by lane (a square root
 * and a division are correctly rounded whether on one lane or four). */
static void unit_normals(float *s, int S, int n, float flip)
{
    int k = 0;
#if defined(__SSE2__)
    const V4f zero = { 0, 0, 0, 0 }, inf = { INFINITY, INFINITY, INFINITY, INFINITY };
    const V4f fz = { -1.0f, -1.0f, -1.0f, -1.0f };
    for (; k + 4 <= n; k += 4) {
        V4f x, y, z;
        memcpy(&x, s + k, sizeof x);
        memcpy(&y, s + S + k, sizeof y);
        memcpy(&z, s + 2 * S + k, sizeof z);
        V4f l = (V4f)_mm_sqrt_ps((__m128)(x * x + y * y + z * z));
        V4i ok = (l > zero) & (l < inf);
        x = (V4f)(((V4i)(x / l) & ok) | ((V4i)zero & ~ok)) * flip;
        y = (V4f)(((V4i)(y / l) & ok) | ((V4i)zero & ~ok)) * flip;
        z = (V4f)(((V4i)(z / l) & ok) | ((V4i)fz & ~ok)) * flip;
        memcpy(s + k, &x, sizeof x);
        memcpy(s + S + k, &y, sizeof y);
        memcpy(s + 2 * S + k, &z, sizeof z);
    }
#endif
    static const float zdir[3] = { 0.0f, 0.0f, -1.0f };
    for (; k < n; k++) {
        float v[3] = { s[k], s[S + k], s[2 * S + k] };
        unit_or(v, zdir);
        for (int c = 0; c < 3; c++)
            s[c * S + k] = v[c] * flip;
    }
}

uint32_t grid_hash(uint32_t a, uint32_t b, uint32_t c) { return grid_hash_c(grid_hash_ab(a, b), c); }

static uint32_t float_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

/* Line `dir` of a piece: dir 0 runs along u at v = c, dir 1 along v at u = c. */
typedef struct {
    float l, r;              /* parameter interval along the line */
    float Pl[3], Pr[3];      /* camera-space points at its ends */
} EdgeLeaf;

typedef struct {
    int dir;
    float c, a, b;           /* the line, and the piece's range along it */
    int n;                   /* leaves overlapping (a, b), in order */
    EdgeLeaf leaf[GRID_EDGE_MAX_LEAVES];
} EdgeLine;

struct GridEdges {
    EdgeLine line[4];        /* rows v = v0, v = v1; columns u = u0, u = u1 */
};

typedef struct {
    const Prim *p;
    const Camera *cam;
    float thresh;
    EdgeLine *e;
} EdgeWalk;

static void line_point(const EdgeWalk *w, float x, float P[3], float R[3])
{
    float Po[3];
    const EdgeLine *e = w->e;
    prim_eval_P(w->p, e->dir == 0 ? x : e->c, e->dir == 0 ? e->c : x, Po);
    mat4_point(&w->p->obj_to_camera, Po, P);
    cam_raster(w->cam, P, R);
}

static int in_front(const Camera *cam, const float P[3], const float R[3])
{
    return P[2] >= cam->near_clip && P[2] > 0.0f && isfinite(R[0]) && isfinite(R[1]);
}

static float dist2d(const float a[3], const float b[3])
{
    float dx = a[0] - b[0], dy = a[1] - b[1];
    return sqrtf(dx * dx + dy * dy);
}

/* Descend the dyadic subdivision of the line into the intervals that
 * overlap the piece's range; a node is a leaf when its raster length
 * (through its midpoint) is short enough. */
static void edge_walk(EdgeWalk *w, float l, float r, const float Pl[3], const float Rl[3],
                      const float Pr[3], const float Rr[3], int level)
{
    EdgeLine *e = w->e;
    if (!(r > e->a && l < e->b))
        return;
    if (e->n >= GRID_EDGE_MAX_LEAVES) {
        /* full (extreme geometry): the last leaf absorbs the rest of the line */
        EdgeLeaf *f = &e->leaf[e->n - 1];
        f->r = r;
        memcpy(f->Pr, Pr, sizeof f->Pr);
        return;
    }
    float m = 0.5f * (l + r), Pm[3], Rm[3];
    line_point(w, m, Pm, Rm);
    /* a curved primitive's line is cut at least as finely as its grids are
     * (prim_min_cells, grid_dice_rate), so a coarse rate keeps its
     * boundaries round */
    int fine = (r - l) * (float)prim_min_cells(w->p, e->dir) <= 1.0f;
    int leaf = level >= GRID_EDGE_MAX_LEVEL || e->n >= GRID_EDGE_MAX_LEAVES - 1 ||
               (fine && in_front(w->cam, Pl, Rl) && in_front(w->cam, Pm, Rm) &&
                in_front(w->cam, Pr, Rr) && dist2d(Rl, Rm) + dist2d(Rm, Rr) <= w->thresh);
    if (leaf) {
        EdgeLeaf *f = &e->leaf[e->n++];
        f->l = l, f->r = r;
        memcpy(f->Pl, Pl, sizeof f->Pl);
        memcpy(f->Pr, Pr, sizeof f->Pr);
        return;
    }
    edge_walk(w, l, m, Pl, Rl, Pm, Rm, level + 1);
    edge_walk(w, m, r, Pm, Rm, Pr, Rr, level + 1);
}

GridEdges *grid_edges(SlArena *a, const PrimPiece *pc, const Camera *cam, float shading_rate,
                      int *nu, int *nv)
{
    /* a line's leaves are read only below its count n */
    GridEdges *ge = sl_arena_alloc_raw(a, sizeof *ge, 16);
    float rate = shading_rate > SHADING_RATE_MIN ? shading_rate : SHADING_RATE_MIN;
    float lines[4][4] = { { 0, pc->v0, pc->u0, pc->u1 }, { 0, pc->v1, pc->u0, pc->u1 },
                          { 1, pc->u0, pc->v0, pc->v1 }, { 1, pc->u1, pc->v0, pc->v1 } };
    for (int k = 0; k < 4; k++) {
        EdgeLine *e = &ge->line[k];
        e->dir = (int)lines[k][0];
        e->c = lines[k][1], e->a = lines[k][2], e->b = lines[k][3];
        e->n = 0;
        if (prim_free_edge(pc->prim, e->dir, e->c))
            continue;
        EdgeWalk w = { pc->prim, cam, 2.0f * sqrtf(rate), e };
        float P0[3], R0[3], P1[3], R1[3];
        line_point(&w, 0.0f, P0, R0);
        line_point(&w, 1.0f, P1, R1);
        edge_walk(&w, 0.0f, 1.0f, P0, R0, P1, R1, 0);
        int *count = e->dir == 0 ? nu : nv;
        if (*count < e->n)
            *count = e->n;
    }
    return ge;
}

/* Parameters and positions of the n + 1 points of one boundary row: the
 * polyline's vertices take the nearest free indices, the points between
 * two of them are spread evenly in parameter and put on the chord. */
static void edge_place(const EdgeLine *e, int n, float *t, float (*P)[3])
{
    int m = e->n - 1;        /* vertices strictly inside (a, b) */
    int prev = 0;
    int anchor_i[GRID_EDGE_MAX_LEAVES + 1];
    float anchor_t[GRID_EDGE_MAX_LEAVES + 1];
    int na = 0;
    anchor_i[na] = 0, anchor_t[na++] = e->a;
    for (int k = 0; k < m; k++) {
        float w = e->leaf[k].r;
        int idx = (int)lrintf((w - e->a) / (e->b - e->a) * (float)n);
        if (idx < prev + 1)
            idx = prev + 1;
        if (idx > n - (m - k))
            idx = n - (m - k);
        anchor_i[na] = idx, anchor_t[na++] = w;
        prev = idx;
    }
    anchor_i[na] = n, anchor_t[na++] = e->b;
    for (int s = 0; s + 1 < na; s++) {
        int i0 = anchor_i[s], i1 = anchor_i[s + 1];
        for (int i = i0; i <= i1; i++)
            t[i] = lerp_exact(anchor_t[s], anchor_t[s + 1], i - i0, i1 - i0 > 0 ? i1 - i0 : 1);
    }
    int f = 0;
    for (int i = 0; i <= n; i++) {
        while (f + 1 < e->n && t[i] > e->leaf[f].r)
            f++;
        const EdgeLeaf *lf = &e->leaf[f];
        if (t[i] == lf->r) {
            memcpy(P[i], lf->Pr, sizeof P[i]);
        } else if (t[i] == lf->l) {
            memcpy(P[i], lf->Pl, sizeof P[i]);
        } else {
            float x = (t[i] - lf->l) / (lf->r - lf->l);
            for (int c = 0; c < 3; c++)
                P[i][c] = lf->Pl[c] + x * (lf->Pr[c] - lf->Pl[c]);
        }
    }
}

void grid_dice(Grid *g, SlArena *a, const PrimPiece *pc, int nu, int nv, const Camera *cam,
               const GridEdges *edges, uint32_t need)
{
    const Prim *p = pc->prim;
    memset(g, 0, sizeof *g);
    g->nu = nu + 1;
    g->nv = nv + 1;
    g->n = g->nu * g->nv;
    g->stride = vm_pad(g->n);
    g->u0 = pc->u0, g->u1 = pc->u1, g->v0 = pc->v0, g->v1 = pc->v1;
    g->seed = grid_hash(p->id, grid_hash(float_bits(pc->u0), float_bits(pc->u1), 0x75u),
                        grid_hash(float_bits(pc->v0), float_bits(pc->v1), 0x76u));
    int S = g->stride;
    /* every point of every global below is written */
    uint32_t mask = (need & GRID_DICED) | GRID_ALWAYS;
    for (int q = 0; q < GL_COUNT; q++)
        if (mask & GL_BIT(q))
            g->slab[q] = grid_slab_filled(a, S, g->n,
                                          sl_kind_floats(sl_type_kind(sl_global_type(q))));
    float *gP = g->slab[GL_P], *gN = g->slab[GL_N], *gNg = g->slab[GL_Ng], *gI = g->slab[GL_I];
    float *gE = g->slab[GL_E], *gPu = g->slab[GL_dPdu], *gPv = g->slab[GL_dPdv];
    float *gu = g->slab[GL_u], *gv = g->slab[GL_v], *gs = g->slab[GL_s], *gt = g->slab[GL_t];
    float *gdu = g->slab[GL_du], *gdv = g->slab[GL_dv];

    /* Parameters of every point, and the boundary points' fixed positions. */
    float *pu = grid_slab_filled(a, S, g->n, 2), *pv = pu + S;
    float *fixed = grid_slab_filled(a, S, g->n, 3);   /* read only where has_fixed */
    g->uv = pu;
    g->trimmed = nurbs_trimmed(p) ? p : NULL;
    unsigned char *has_fixed = sl_arena_alloc(a, (size_t)g->n);
    for (int j = 0; j < g->nv; j++)
        for (int i = 0; i < g->nu; i++) {
            pu[j * g->nu + i] = lerp_exact(pc->u0, pc->u1, i, nu);
            pv[j * g->nu + i] = lerp_exact(pc->v0, pc->v1, j, nv);
        }
    if (edges) {
        int nmax = (nu > nv ? nu : nv) + 1;
        float *t = sl_arena_alloc(a, (size_t)nmax * sizeof *t);
        float (*P)[3] = sl_arena_alloc(a, (size_t)nmax * sizeof *P);
        for (int k = 3; k >= 0; k--) {      /* rows last: they own the corners */
            const EdgeLine *e = &edges->line[k];
            int n = e->dir == 0 ? nu : nv;
            if (e->n < 1 || e->n > n)
                continue;
            edge_place(e, n, t, P);
            for (int q = 0; q <= n; q++) {
                int idx = e->dir == 0 ? (k == 0 ? 0 : nv) * g->nu + q
                                      : q * g->nu + (k == 2 ? 0 : nu);
                if (e->dir == 0)
                    pu[idx] = t[q];
                else
                    pv[idx] = t[q];
                for (int c = 0; c < 3; c++)
                    fixed[c * S + idx] = P[q][c];
                has_fixed[idx] = 1;
            }
        }
    }

    float flip = p->attr && p->attr->orientation_inside ? -1.0f : 1.0f;
    /* a mirrored screen window reverses every raster winding */
    float mirror = (cam->r - cam->l) * (cam->t - cam->b) < 0.0f ? -1.0f : 1.0f;
    g->facing = (det3(&p->obj_to_camera) < 0.0f ? -1.0f : 1.0f) * flip * mirror;
    int user_N = p->type == PRIM_PATCH && p->u.patch.has_N;
    float vc[3], vo[3];
    g->own_color = prim_vertex_color(p, 0.0f, 0.0f, vc, vo);
    if (g->own_color & 1)
        g->slab[GL_Cs] = grid_slab(a, S, 3);
    if (g->own_color & 2)
        g->slab[GL_Os] = grid_slab(a, S, 3);
    int persp = cam->proj == PROJ_PERSPECTIVE;
    float du = (pc->u1 - pc->u0) / (float)nu, dv = (pc->v1 - pc->v0) / (float)nv;
    static const float zdir[3] = { 0.0f, 0.0f, -1.0f };
    /* without the prim's own normals, N is Ng: made unit after the loop,
     * a slab at a time */
    int defer_unit = !user_N && (gNg || gN);
    float *gNd = gNg ? gNg : gN;
    for (int k = 0; k < g->n; k++) {
        float u = pu[k], v = pv[k];
        PrimPoint pt;
        prim_eval(p, u, v, &pt);
        float P[3], Ng[3], N[3];
        mat4_point(&p->obj_to_camera, pt.P, P);
        if (edges) {
            if (!g->Phide)
                g->Phide = grid_slab(a, S, 3);
            for (int c = 0; c < 3; c++)
                g->Phide[c * S + k] = has_fixed[k] ? fixed[c * S + k] : P[c];
        }
        for (int c = 0; c < 3; c++)
            gP[c * S + k] = P[c];
        for (int c = 0; gPu && c < 3; c++)
            gPu[c * S + k] = pt.dPdu[c];
        for (int c = 0; gPv && c < 3; c++)
            gPv[c * S + k] = pt.dPdv[c];
        if (defer_unit) {
            for (int c = 0; c < 3; c++)
                gNd[c * S + k] = pt.Ng[c];
        } else if (gNg || gN) {
            mat4_normal(&p->camera_to_obj, pt.Ng, Ng);
            unit_or(Ng, zdir);
            for (int c = 0; c < 3; c++)
                Ng[c] *= flip;
            if (user_N) {
                mat4_normal(&p->camera_to_obj, pt.N, N);
                unit_or(N, Ng);
            } else {
                memcpy(N, Ng, sizeof N);
            }
            for (int c = 0; gNg && c < 3; c++)
                gNg[c * S + k] = Ng[c];
            for (int c = 0; gN && c < 3; c++)
                gN[c * S + k] = N[c];
        }
        gI[0 * S + k] = persp ? P[0] : 0.0f;
        gI[1 * S + k] = persp ? P[1] : 0.0f;
        gI[2 * S + k] = P[2];
        gE[0 * S + k] = persp ? 0.0f : P[0];
        gE[1 * S + k] = persp ? 0.0f : P[1];
        gE[2 * S + k] = 0.0f;
        if (g->own_color) {
            prim_vertex_color(p, u, v, vc, vo);
            for (int c = 0; c < 3; c++) {
                if (g->own_color & 1)
                    g->slab[GL_Cs][c * S + k] = vc[c];
                if (g->own_color & 2)
                    g->slab[GL_Os][c * S + k] = vo[c];
            }
        }
        if (gu)
            gu[k] = u;
        if (gv)
            gv[k] = v;
        if (gs)
            gs[k] = pt.s;
        if (gt)
            gt[k] = pt.t;
        if (gdu)
            gdu[k] = du;
        if (gdv)
            gdv[k] = dv;
    }
    /* the derivatives and the normal were left in object space */
    float vec[3][3], nrm[3][3];
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) {
            vec[j][i] = p->obj_to_camera.m[i][j];
            nrm[j][i] = p->camera_to_obj.m[j][i];
        }
    if (gPu)
        slab_linear(gPu, S, g->n, vec);
    if (gPv)
        slab_linear(gPv, S, g->n, vec);
    if (defer_unit) {
        slab_linear(gNd, S, g->n, nrm);
        unit_normals(gNd, S, g->n, flip);
        for (int c = 0; gNg && gN && c < 3; c++)
            memcpy(gN + c * S, gNg + c * S, (size_t)g->n * sizeof *gN);
    }
    primvar_grid(g, a, p, pu, pv, NULL);
}

void grid_project(Grid *g, SlArena *a, const Camera *cam)
{
    int S = g->stride;
    g->raster = grid_slab_filled(a, S, g->n, 3);
    g->rmin[0] = g->rmin[1] = INFINITY;
    g->rmax[0] = g->rmax[1] = -INFINITY;
    g->all_front = 1;
    const float *hp = g->Phide ? g->Phide : g->slab[GL_P];
    for (int k = 0; k < g->n; k++) {
        float P[3] = { hp[k], hp[S + k], hp[2 * S + k] }, r[3];
        cam_raster(cam, P, r);
        g->raster[k] = r[0];
        g->raster[S + k] = r[1];
        g->raster[2 * S + k] = r[2];
        if (!(P[2] >= cam->near_clip) || !isfinite(r[0]) || !isfinite(r[1])) {
            g->all_front = 0;
            continue;
        }
        for (int c = 0; c < 2; c++) {
            if (r[c] < g->rmin[c]) g->rmin[c] = r[c];
            if (r[c] > g->rmax[c]) g->rmax[c] = r[c];
        }
    }
}
