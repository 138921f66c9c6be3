/* reyes.c: buckets, threads and the split/dice loop (render/reyes.h).
 *
 * The primitives are first cut into groups of consecutive ones that shade
 * alike (a mesh's faces, meshgrid.h; most groups are one primitive). A
 * first pass on the calling thread bounds every camera-visible group,
 * culls those outside the screen window (plus the filter's reach) or the
 * clipping range, and files each survivor under every bucket its raster
 * bound touches (a group crossing the near plane goes under every
 * bucket). Worker threads then take buckets from an atomic counter. For a
 * bucket, each group follows its plan (made once, by the first thread to
 * reach it): its ranges of small faces dice, shade and sample as one
 * grid each, and every other primitive is split depth-first: a piece is culled
 * when its bound misses the bucket's sample rectangle, split when it
 * crosses the near plane or would dice into more than GRID_MAX_MICROPOLYS
 * micropolygons at the shading rate, and diced, shaded and sampled
 * otherwise; then the bucket's pixels are filtered into the film. A
 * bucket of opaque groups takes them nearest first, and pieces and grids
 * hidden behind what it has drawn are culled before they are shaded (see
 * "hidden surfaces" below; the image is the same bits).
 *
 * A grid that overlaps several buckets is shaded once: the first bucket to
 * reach it dices and shades it and, when other buckets' regions overlap its
 * raster bound, keeps what the hider needs (raster positions, Ci, Oi) in a
 * shared cache with a count of those buckets; each samples it in turn (a
 * thread that arrives while it is being shaded waits) and the last frees
 * it, so the cache holds only grids whose buckets are not done. Every
 * bucket meets its grids in the same order however the threads run,
 * splitting and plans depend only on the piece or group and the camera,
 * the VM seeds random() from the grid's (in a packed grid, each face's)
 * prim id and (u,v) range, sample positions
 * depend only on the pixel, and every float sum runs in a fixed order: 1
 * or N threads give the same bits.
 *
 * Memory per thread: an arena reset after every grid, an arena reset per
 * bucket (its samples), two for the faces of a packed grid, the fragment
 * pool and the split stack; per render, the groups' plans (a few numbers
 * per face) and, when the film streams to a sink (rendrib's displays), the
 * bands of the buckets in flight: each bucket row is a band, a bucket
 * waits to start while its band is threads + 2 bands past the oldest
 * unsent one, and a band goes to the sink (through the imager) when its
 * last bucket lands (film.h). */
#include <stdatomic.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "reyes.h"
#include "shade.h"
#include "hider.h"
#include "meshgrid.h"
#include "texture.h"
#include "nurbs.h"

#define MAX_THREADS 64

/* A shaded grid kept for the other buckets it overlaps: what the hider
 * needs (raster positions, Ci, Oi), shared read-only once ready. */
typedef struct CachedGrid {
    int prim, nfaces;        /* its first prim, and how many faces it packs */
    float u0, u1, v0, v1;
    int ready;               /* 0 while its first bucket shades it */
    int culled;              /* made by a bucket that found it hidden: not shaded,
                                no owner yet; the next bucket that sees it shades it */
    int refs;                /* buckets that will still sample it */
    Grid g;                  /* nu, nv, n, stride, facing, rmin, rmax, raster, Ci, Oi */
    float *data;
    size_t bytes;            /* of data */
    struct CachedGrid *next;
} CachedGrid;

/* A piece a bucket found hidden before dicing while other buckets' regions
 * reach it too: the grids those buckets cache from it do not wait for this
 * one (see cache_cull_piece). */
typedef struct CulledPiece {
    int prim, bucket;
    float u0, u1, v0, v1;
    struct CulledPiece *next;
} CulledPiece;

#define CACHE_SLOTS 4096
#define CULLED_SLOTS 1024

typedef struct {
    pthread_mutex_t lock;
    pthread_cond_t ready;
    CachedGrid *slot[CACHE_SLOTS];
    CulledPiece *culled[CULLED_SLOTS];   /* by prim */
    size_t bytes, peak_bytes;            /* shaded grids' data held, now and at most */
    int grids, peak_grids;
} GridCache;

typedef struct {
    const Scene *scene;
    Film *film;
    Camera cam;
    int bs, nbx, nby, nbuckets, margin;
    int xs, ys;
    float fw[2];
    int crop[4];             /* CropWindow pixels, inclusive */
    PrimGroup *groups;       /* the prims in groups that may share grids (meshgrid.h) */
    int ngroups;
    _Atomic(MeshPlan *) *plans; /* per group, made by the first bucket that needs it */
    int *bstart, *bitems;     /* bucket b's groups: bitems[bstart[b] .. bstart[b+1]);
                                 -1 - i for pieces.data[i] */
    SL_BUF(PrimPiece) pieces; /* primitives crossing the eye plane, split once (bin_prims) */
    SL_BUF(uint64_t) piece_order; /* beside pieces: each one's HiderBuf.order (its group,
                                     then its key, push_split) */
    atomic_int next;
    atomic_int done;          /* buckets finished, for the film's watcher */
    int nshown;               /* buckets inside the crop window */
    ShadeShared shared;
    const TraceScene *trace;
    GridCache cache;
    int cull;                /* cull hidden pieces and grids (Option "render" "occlusioncull") */
    unsigned char *opaque;   /* per group: its fragments are all opaque (see draw_order) */
    float *gz;               /* per group: the near depth of its camera bound */
    int streamed;             /* the film streams to its sink band by band */
    ShadeHost imager_host;    /* runs the imager on each band (one at a time) */
    int imager_failed;
    double t_imager;
} Reyes;

typedef struct {
    Reyes *R;
    ShadeHost host;
    HiderBuf hb;
    SlArena grid_arena, bucket_arena, face_arena[2];
    SL_BUF(PrimPiece) stack;
    SL_BUF(uint32_t) keys;   /* beside stack: each piece's key (push_split) */
    int bucket;              /* the bucket being rendered */
    int front_to_back;       /* the bucket draws its groups nearest first */
    int nearer_first;        /* render_piece splits the nearer half first (a
                                primitive that is its group alone, in such a bucket) */
    uint64_t group_order;    /* the group being drawn, as HiderBuf.order's high word */
    RenderStats st;
    pthread_t tid;
} Worker;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint32_t float_bits_of(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static int visible_to_camera(const Prim *p)
{
    return !p->attr || p->attr->visible_camera;
}

/* Raster bound of a camera-space box in front of the eye plane; the whole
 * image (plus margin) when the box crosses it. */
/* Grow a camera-space bound of the primitive's by its displacement bound
 * (an object-space distance, scaled by the largest stretch of its
 * object-to-camera transform). */
static void grow_displaced(const Prim *p, float bmin[3], float bmax[3])
{
    const Attributes *at = p->attr;
    if (!at || !at->displacement || !(at->displacement_bound > 0))
        return;
    float s = 0;
    for (int r = 0; r < 3; r++) {
        const float *m = p->obj_to_camera.m[r];
        float l = sqrtf(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        s = l > s ? l : s;
    }
    float d = at->displacement_bound * s;
    for (int k = 0; k < 3; k++)
        bmin[k] -= d, bmax[k] += d;
}

/* The camera-space bound of a piece, displacement included. */
static void piece_bound(const PrimPiece *pc, float bmin[3], float bmax[3])
{
    prim_bound(pc, bmin, bmax);
    grow_displaced(pc->prim, bmin, bmax);
}

static void raster_bound(const Camera *c, const float bmin[3], const float bmax[3], int margin,
                         float r0[2], float r1[2])
{
    if (c->proj == PROJ_PERSPECTIVE && !(bmin[2] >= c->near_clip && bmin[2] > 0.0f)) {
        r0[0] = r0[1] = (float)-margin;
        r1[0] = (float)(c->xres + margin);
        r1[1] = (float)(c->yres + margin);
        return;
    }
    r0[0] = r0[1] = INFINITY;
    r1[0] = r1[1] = -INFINITY;
    for (int i = 0; i < 8; i++) {
        float q[3] = { (i & 1) ? bmax[0] : bmin[0], (i & 2) ? bmax[1] : bmin[1],
                       (i & 4) ? bmax[2] : bmin[2] }, r[3];
        cam_raster(c, q, r);
        for (int k = 0; k < 2; k++) {
            if (r[k] < r0[k]) r0[k] = r[k];
            if (r[k] > r1[k]) r1[k] = r[k];
        }
    }
}

static int bucket_of(float x, int bs, int n)
{
    float b = floorf(x / (float)bs);
    if (!(b >= 0.0f))
        return 0;
    if (b >= (float)n)
        return n - 1;
    return (int)b;
}

/* The camera-space bound of faces[0 .. count) whole. */
static void group_bound(const Prim *faces, int count, float bmin[3], float bmax[3])
{
    for (int k = 0; k < 3; k++)
        bmin[k] = INFINITY, bmax[k] = -INFINITY;
    for (int f = 0; f < count; f++) {
        PrimPiece whole = prim_piece_whole(&faces[f]);
        float lo[3], hi[3];
        piece_bound(&whole, lo, hi);
        for (int k = 0; k < 3; k++) {
            bmin[k] = lo[k] < bmin[k] ? lo[k] : bmin[k];
            bmax[k] = hi[k] > bmax[k] ? hi[k] : bmax[k];
        }
    }
}

/* One item of a bucket's list and the buckets [b0, b1] x [b2, b3] it goes to. */
typedef struct {
    int item, b[4];
} BinEntry;

static int presplit_prim(Reyes *R, int gi, const Prim *p, RenderStats *st);

/* The entry for an item whose camera-space bound is bmin, bmax. */
static BinEntry bin_entry(const Reyes *R, int item, const float bmin[3], const float bmax[3])
{
    float r0[2], r1[2];
    int m = R->margin;
    raster_bound(&R->cam, bmin, bmax, m, r0, r1);
    BinEntry e = {item, {bucket_of(r0[0] - (float)m - 2.0f, R->bs, R->nbx),
                         bucket_of(r1[0] + (float)m + 2.0f, R->bs, R->nbx),
                         bucket_of(r0[1] - (float)m - 2.0f, R->bs, R->nby),
                         bucket_of(r1[1] + (float)m + 2.0f, R->bs, R->nby)}};
    return e;
}

/* File every visible group of primitives under the buckets its bound may
 * touch; a primitive that crosses the eye plane is split across it once
 * (presplit_prim) and its pieces filed instead. */
static void bin_prims(Reyes *R, RenderStats *st)
{
    const Scene *sc = R->scene;
    const Camera *c = &R->cam;
    int ng = R->ngroups, m = R->margin;
    SL_BUF(BinEntry) ents = {0};
    R->gz = sl_calloc((size_t)ng + 1, sizeof *R->gz);
    R->bstart = sl_calloc((size_t)R->nbuckets + 1, sizeof(int));
    for (int i = 0; i < ng; i++) {
        const Prim *p = &sc->prims.data[R->groups[i].first];
        if (!visible_to_camera(p))
            continue;
        float bmin[3], bmax[3];
        group_bound(p, R->groups[i].count, bmin, bmax);
        R->gz[i] = bmin[2];
        if (!cam_box_visible(c, bmin, bmax, (float)-m - 1.0f, (float)-m - 1.0f,
                                     (float)(c->xres + m) + 1.0f, (float)(c->yres + m) + 1.0f)) {
            st->prims_culled += (uint64_t)R->groups[i].count;
            continue;
        }
        int first = R->pieces.len;
        if (R->groups[i].count == 1 && presplit_prim(R, i, p, st) == 0) {
            for (int j = first; j < R->pieces.len; j++) {
                piece_bound(&R->pieces.data[j], bmin, bmax);
                SL_PUSH(ents, bin_entry(R, -1 - j, bmin, bmax));
            }
            continue;
        }
        SL_PUSH(ents, bin_entry(R, i, bmin, bmax));
    }
    for (int e = 0; e < ents.len; e++) {
        const int *b = ents.data[e].b;
        for (int by = b[2]; by <= b[3]; by++)
            for (int bx = b[0]; bx <= b[1]; bx++)
                R->bstart[by * R->nbx + bx + 1]++;
    }
    for (int k = 0; k < R->nbuckets; k++)
        R->bstart[k + 1] += R->bstart[k];
    R->bitems = sl_calloc((size_t)R->bstart[R->nbuckets] + 1, sizeof(int));
    int *fill = sl_calloc((size_t)R->nbuckets + 1, sizeof(int));
    for (int e = 0; e < ents.len; e++) {
        const int *b = ents.data[e].b;
        for (int by = b[2]; by <= b[3]; by++)
            for (int bx = b[0]; bx <= b[1]; bx++) {
                int k = by * R->nbx + bx;
                R->bitems[R->bstart[k] + fill[k]++] = ents.data[e].item;
            }
    }
    sl_free(fill);
    SL_BUF_FREE(ents);
}

static void clamp_rate(int *nu, int *nv)
{
    while ((int64_t)*nu * *nv > GRID_MAX_MICROPOLYS) {
        if (*nu >= *nv)
            *nu = GRID_MAX_MICROPOLYS / *nv > 0 ? GRID_MAX_MICROPOLYS / *nv : 1;
        else
            *nv = GRID_MAX_MICROPOLYS / *nu > 0 ? GRID_MAX_MICROPOLYS / *nu : 1;
        if ((int64_t)*nu * *nv > GRID_MAX_MICROPOLYS) {
            if (*nu > 1) *nu = *nu / 2;
            if (*nv > 1) *nv = *nv / 2;
        }
    }
}

/* A piece's key: its place in the first-half-first order of the splits
 * of its primitive (its path of halves from the whole, one bit a level
 * from bit 31 down), kept beside it for the hider's ties. */
static uint32_t second_half_key(const PrimPiece *pc, uint32_t key)
{
    return key | (1u << (31 - pc->depth));
}

/* Split a piece onto the stack: its first half on top, or in a bucket
 * drawn front to back (w->nearer_first) the nearer half. */
static void push_split(Worker *w, const PrimPiece *pc, uint32_t key, int dir)
{
    PrimPiece kids[2];
    prim_split(pc, dir, kids);
    uint32_t kkey[2] = { key, second_half_key(pc, key) };
    int first = 0;
    if (w->nearer_first) {
        float lo0[3], hi0[3], lo1[3], hi1[3];
        piece_bound(&kids[0], lo0, hi0);
        piece_bound(&kids[1], lo1, hi1);
        first = lo1[2] < lo0[2];
    }
    SL_PUSH(w->stack, kids[!first]);
    SL_PUSH(w->keys, kkey[!first]);
    SL_PUSH(w->stack, kids[first]);
    SL_PUSH(w->keys, kkey[first]);
    w->st.prims_split++;
}

/* The parametric direction along which a piece that crosses the eye plane
 * changes depth most (summed over a 5 x 5 lattice: a ring of a closed
 * quadric has the same depth at u = 0 and 0.5 whenever the view is
 * symmetric about its axis, so three samples a side can read no change
 * along the ring). Splitting across it separates what lies in front of the
 * camera from what lies behind in a few steps, each leaving one piece still
 * crossing: an "infinite" ground plane under the camera needs about
 * log2(its size / the view's near reach). Where the depth barely changes
 * either way, or the piece has been halved many times already, the
 * directions alternate with the depth of the split, so both shrink and a
 * ring around the camera (a backdrop sphere's) falls apart into pieces the
 * view's frustum culls. */
#define PRIM_MAX_PIECES 20000   /* per primitive per bucket; a normal one needs tens */
#define DEPTH_LATTICE 5

static int depth_split_dir(const PrimPiece *pc)
{
    enum { L = DEPTH_LATTICE };
    float z[L][L];
    for (int j = 0; j < L; j++)
        for (int i = 0; i < L; i++) {
            float Po[3], c[3];
            prim_eval_P(pc->prim, pc->u0 + (float)i / (L - 1) * (pc->u1 - pc->u0),
                        pc->v0 + (float)j / (L - 1) * (pc->v1 - pc->v0), Po);
            mat4_point(&pc->prim->obj_to_camera, Po, c);
            z[j][i] = c[2];
        }
    float du = 0.0f, dv = 0.0f;
    for (int a = 0; a < L; a++)
        for (int b = 0; b + 1 < L; b++) {
            du += fabsf(z[a][b + 1] - z[a][b]);
            dv += fabsf(z[b + 1][a] - z[b][a]);
        }
    int alternate = pc->depth & 1;
    if (pc->depth >= 16 || !(du + dv > 0.0f))
        return alternate;
    return du >= dv ? 0 : 1;
}

/* The rectangle of raster positions whose micropolygons bucket b samples:
 * its pixels, the filter's reach and one pixel of slack. */
static void bucket_region(const Reyes *R, int b, float reg[4], int pix[4])
{
    int bx = b % R->nbx, by = b / R->nbx, m = R->margin;
    int px0 = bx * R->bs, py0 = by * R->bs;
    int px1 = px0 + R->bs < R->cam.xres ? px0 + R->bs : R->cam.xres;
    int py1 = py0 + R->bs < R->cam.yres ? py0 + R->bs : R->cam.yres;
    reg[0] = (float)(px0 - m) - 1.0f;
    reg[1] = (float)(py0 - m) - 1.0f;
    reg[2] = (float)(px1 + m) + 1.0f;
    reg[3] = (float)(py1 + m) + 1.0f;
    if (pix) {
        pix[0] = px0, pix[1] = py0, pix[2] = px1, pix[3] = py1;
    }
}

static int overlaps(const float rmin[2], const float rmax[2], const float reg[4])
{
    return rmin[0] <= rmax[0] && rmin[1] <= rmax[1] && !(rmax[0] < reg[0]) &&
           !(rmin[0] > reg[2]) && !(rmax[1] < reg[1]) && !(rmin[1] > reg[3]);
}

/* Whether a bucket's pixels pix[4] meet the crop window. */
static int bucket_shown(const Reyes *R, const int pix[4])
{
    return !(pix[2] <= R->crop[0] || pix[0] > R->crop[2] || pix[3] <= R->crop[1] ||
             pix[1] > R->crop[3]);
}

/* Whether bucket b will sample a grid of this raster bound: b is one of
 * bucket_refs's buckets for it. A bucket outside the crop window samples
 * nothing (render_bucket returns at once), so it holds no claim. */
static int bucket_counted(const Reyes *R, int b, const float rmin[2], const float rmax[2])
{
    float reg[4];
    int pix[4];
    bucket_region(R, b, reg, pix);
    return bucket_shown(R, pix) && overlaps(rmin, rmax, reg);
}

/* Buckets in the crop window whose regions the grid's raster bound
 * overlaps: exactly those whose split loops will reach it and sample it. */
static int bucket_refs(const Reyes *R, const Grid *g)
{
    int m = R->margin, n = 0;
    int bx0 = bucket_of(g->rmin[0] - (float)m - 2.0f, R->bs, R->nbx);
    int bx1 = bucket_of(g->rmax[0] + (float)m + 2.0f, R->bs, R->nbx);
    int by0 = bucket_of(g->rmin[1] - (float)m - 2.0f, R->bs, R->nby);
    int by1 = bucket_of(g->rmax[1] + (float)m + 2.0f, R->bs, R->nby);
    for (int by = by0; by <= by1; by++)
        for (int bx = bx0; bx <= bx1; bx++)
            n += bucket_counted(R, by * R->nbx + bx, g->rmin, g->rmax);
    return n;
}

/* ---- hidden surfaces ----------------------------------------------------
 *
 * A piece or grid is culled before shading when everything it could draw in
 * the bucket lies behind what the bucket has drawn: over every sample of
 * the bucket's buffer under its raster bound the nearest opaque depth is in
 * front of its nearest point. The hider keeps a fragment only when it is
 * nearer than that depth, and depth there only ever decreases, so such a
 * grid would leave every sample as it is: the image is the same bits with
 * culling on or off. Bounds: each micropolygon of a diced grid, on its
 * own raster rectangle and the least depth of its corners (lattice_hidden);
 * a piece's conservative camera bound, one pixel wider. Other buckets whose
 * regions reach a piece culled so may still dice it and cache its grids,
 * counting this bucket among those that will sample them: the bucket's
 * claim on those grids is given up when it culls the piece
 * (cache_cull_piece).
 * The depth interpolated over a micropolygon can round below its corners'
 * by a few units in the last place, hence the margin. Only primitives
 * without displacement (their bound holds) whose shaders write nothing
 * (printf, bake) are culled. */

#define HIDDEN_MARGIN 1e-5f

static int shader_writes(const VmInstance *inst)
{
    return inst && (vm_shader_slo(vm_instance_shader(inst))->needs_services & SL_NEED_PRINT);
}

static int cullable(const Reyes *R, const Prim *p)
{
    const Attributes *at = p->attr;
    return R->cull && (!at || (!at->displacement && !shader_writes(at->surface) &&
                               !shader_writes(at->atmosphere)));
}

/* Whether every buffer sample inside the raster rectangle [x0,x1] x [y0,y1]
 * already holds an opaque depth at or in front of zmin (less the margin):
 * the hider writes no sample outside a micropolygon's rectangle. */
static int hidden_behind(const HiderBuf *hb, float x0, float y0, float x1, float y1, float zmin)
{
    float zcut = zmin - HIDDEN_MARGIN * fabsf(zmin);
    if (!(zmin > 0.0f) || !(x0 <= x1) || !(y0 <= y1) || !isfinite(zcut))
        return 0;
    float fx0 = floorf(x0) - (float)hb->x0, fx1 = floorf(x1) - (float)hb->x0;
    float fy0 = floorf(y0) - (float)hb->y0, fy1 = floorf(y1) - (float)hb->y0;
    if (fx1 < 0.0f || fy1 < 0.0f || fx0 >= (float)hb->w || fy0 >= (float)hb->h)
        return 1;            /* nothing it draws lands in this buffer */
    int px0 = fx0 < 0.0f ? 0 : (int)fx0, py0 = fy0 < 0.0f ? 0 : (int)fy0;
    int px1 = fx1 >= (float)hb->w ? hb->w - 1 : (int)fx1;
    int py1 = fy1 >= (float)hb->h ? hb->h - 1 : (int)fy1;
    for (int py = py0; py <= py1; py++) {
        const HiderSample *s = hb->samples + ((size_t)py * hb->w + px0) * hb->spp;
        for (int k = 0, n = (px1 - px0 + 1) * hb->spp; k < n; k++)
            if (!(s[k].z <= zcut) && !(s[k].x < x0 || s[k].x > x1 || s[k].y < y0 || s[k].y > y1))
                return 0;
    }
    return 1;
}

/* The least and greatest of v at the corners k[0..3], or 0 when one is
 * not finite. */
static int quad_range(const float *v, const int k[4], float *lo, float *hi)
{
    *lo = INFINITY, *hi = -INFINITY;
    for (int c = 0; c < 4; c++) {
        float x = v[k[c]];
        if (!isfinite(x))
            return 0;
        *lo = x < *lo ? x : *lo;
        *hi = x > *hi ? x : *hi;
    }
    return 1;
}

/* Whether every micropolygon of one nu x nv lattice of points from index
 * off (as hider_grid walks them) is hidden on its own rectangle and least
 * depth. The hider draws none that has a corner behind the near plane or
 * all behind the far one; one with a corner off the raster's range is
 * taken as seen. */
static int lattice_hidden(const HiderBuf *hb, const Grid *g, int off, int nu, int nv)
{
    int S = g->stride;
    const float *X = g->raster, *Y = g->raster + S, *Z = g->raster + 2 * S;
    for (int j = 0; j + 1 < nv; j++)
        for (int i = 0; i + 1 < nu; i++) {
            int k[4] = { off + j * nu + i, off + j * nu + i + 1, off + (j + 1) * nu + i,
                         off + (j + 1) * nu + i + 1 };
            float z0, z1, x0, x1, y0, y1;
            if (!(Z[k[0]] >= hb->near_clip && Z[k[1]] >= hb->near_clip &&
                  Z[k[2]] >= hb->near_clip && Z[k[3]] >= hb->near_clip))
                continue;
            if (!quad_range(Z, k, &z0, &z1) || !quad_range(X, k, &x0, &x1) ||
                !quad_range(Y, k, &y0, &y1))
                return 0;
            if (z0 > hb->far_clip)
                continue;
            if (!hidden_behind(hb, x0, y0, x1, y1, z0))
                return 0;
        }
    return 1;
}

static int grid_hidden(const HiderBuf *hb, const Grid *g)
{
    if (!g->blocks)
        return lattice_hidden(hb, g, 0, g->nu, g->nv);
    for (int b = 0; b < g->nblocks; b++)
        if (!lattice_hidden(hb, g, g->blocks[b].off, g->blocks[b].nu, g->blocks[b].nv))
            return 0;
    return 1;
}

/* Whether a piece (camera bound bmin, bmax) is hidden in bucket b: 0 if
 * not, 1 if only bucket b's region reaches it, 2 if other buckets' regions
 * reach it too (they may dice it and cache its grids for b). */
static int piece_hidden(const Reyes *R, const HiderBuf *hb, int b, const float bmin[3],
                        const float bmax[3])
{
    const Camera *c = &R->cam;
    if (!(bmin[2] >= c->near_clip && bmin[2] > 0.0f))
        return 0;
    float r0[2], r1[2];
    raster_bound(c, bmin, bmax, R->margin, r0, r1);
    r0[0] -= 1.0f, r0[1] -= 1.0f, r1[0] += 1.0f, r1[1] += 1.0f;
    int m = R->margin;
    int bx0 = bucket_of(r0[0] - (float)m - 2.0f, R->bs, R->nbx);
    int bx1 = bucket_of(r1[0] + (float)m + 2.0f, R->bs, R->nbx);
    int by0 = bucket_of(r0[1] - (float)m - 2.0f, R->bs, R->nby);
    int by1 = bucket_of(r1[1] + (float)m + 2.0f, R->bs, R->nby);
    int shared = 0;
    for (int by = by0; by <= by1 && !shared; by++)
        for (int bx = bx0; bx <= bx1 && !shared; bx++) {
            float reg[4];
            int k = by * R->nbx + bx;
            bucket_region(R, k, reg, NULL);
            shared = k != b && overlaps(r0, r1, reg);
        }
    if (!hidden_behind(hb, r0[0], r0[1], r1[0], r1[1], bmin[2]))
        return 0;
    return shared ? 2 : 1;
}

/* ---- front to back -----------------------------------------------------
 *
 * A bucket draws its items (groups, and pieces of primitives split once
 * for the whole image) nearest first, so that what stands in front is in
 * the z-buffer before what it hides is diced and shaded. Only a bucket
 * whose every item is opaque is reordered: its samples keep one opaque
 * fragment each, the nearest, and of two at one depth the hider keeps the
 * one earlier in the scene's order (HiderBuf.order: the group, then the
 * piece's key), so the order of the items changes no sample. Within a
 * group of several primitives the pieces keep their order. A group is
 * opaque when its opacity attribute is 1 and Oi can only be that or
 * another opaque constant: no vertex Os, no atmosphere, a surface shader
 * that sets Oi to Os or to 1 or leaves it (vm_shader_keeps_opacity), or
 * the default surface. */

static int group_opaque(const Scene *sc, const PrimGroup *gr)
{
    for (int f = 0; f < gr->count; f++) {
        const Prim *p = &sc->prims.data[gr->first + f];
        const Attributes *at = p->attr;
        float c[3], o[3];
        if (prim_vertex_color(p, 0.0f, 0.0f, c, o) & 2)
            return 0;
        if (!at)
            continue;
        if (!(at->opacity[0] >= 1.0f && at->opacity[1] >= 1.0f && at->opacity[2] >= 1.0f) ||
            at->atmosphere || (at->surface && !vm_shader_keeps_opacity(vm_instance_shader(at->surface))))
            return 0;
    }
    return 1;
}

#define DEPTH_PIECES 64      /* pieces one group's depth in a bucket may look at */

/* The nearest depth of a group inside a bucket's region: the least near
 * depth of its pieces there, split until each covers about a bucket (at
 * most DEPTH_PIECES bounds); a mesh's whole bound. */
static float bucket_depth(Reyes *R, Worker *w, int gi, const float reg[4])
{
    const PrimGroup *gr = &R->groups[gi];
    const Prim *p = &R->scene->prims.data[gr->first];
    float bmin[3], bmax[3];
    if (gr->count > 1)
        return R->gz[gi];
    float z = INFINITY;
    w->stack.len = 0;
    SL_PUSH(w->stack, prim_piece_whole(p));
    for (int looked = 0; w->stack.len; looked++) {
        PrimPiece pc = w->stack.data[--w->stack.len];
        piece_bound(&pc, bmin, bmax);
        if (!cam_box_visible(&R->cam, bmin, bmax, reg[0], reg[1], reg[2], reg[3]))
            continue;
        float r0[2], r1[2];
        raster_bound(&R->cam, bmin, bmax, R->margin, r0, r1);
        int small = r1[0] - r0[0] <= 2.0f * (float)R->bs && r1[1] - r0[1] <= 2.0f * (float)R->bs;
        if (small || pc.depth >= PRIM_MAX_SPLIT_DEPTH || looked + (int)w->stack.len + 2 > DEPTH_PIECES) {
            z = bmin[2] < z ? bmin[2] : z;
            continue;
        }
        PrimPiece kids[2];
        prim_split(&pc, r1[0] - r0[0] >= r1[1] - r0[1] ? 0 : 1, kids);
        SL_PUSH(w->stack, kids[1]);
        SL_PUSH(w->stack, kids[0]);
    }
    return z == z ? z : INFINITY;
}

typedef struct {
    float z;
    uint64_t order;          /* the scene's order: ties keep it */
    int item;
} DepthItem;

static int depth_cmp(const void *a, const void *b)
{
    const DepthItem *x = a, *y = b;
    if (x->z != y->z)
        return x->z < y->z ? -1 : 1;
    return (x->order > y->order) - (x->order < y->order);
}

/* An item's HiderBuf.order: its group's in the high word, and a piece's
 * key in the low one. */
static uint64_t item_order(const Reyes *R, int item)
{
    return item >= 0 ? (uint64_t)item << 32 : R->piece_order.data[-1 - item];
}

/* Bucket b's items in the order to draw them: nearest first when all are
 * opaque (and no AOV is kept: of two fragments at one depth an AOV is the
 * later one's), else as the scene lists them. */
static const int *draw_order(Reyes *R, Worker *w, int b, const float reg[4], int *n)
{
    const int *items = R->bitems + R->bstart[b];
    *n = R->bstart[b + 1] - R->bstart[b];
    if (!R->cull || *n < 2 || R->scene->opt.aovs.len)
        return items;
    for (int k = 0; k < *n; k++)
        if (!R->opaque[item_order(R, items[k]) >> 32])
            return items;
    DepthItem *d = sl_arena_alloc(&w->bucket_arena, (size_t)*n * sizeof *d);
    for (int k = 0; k < *n; k++) {
        int it = items[k];
        d[k].item = it;
        d[k].order = item_order(R, it);
        if (it >= 0) {
            d[k].z = bucket_depth(R, w, it, reg);
        } else {
            float bmin[3], bmax[3];
            piece_bound(&R->pieces.data[-1 - it], bmin, bmax);
            d[k].z = bmin[2];
        }
    }
    qsort(d, (size_t)*n, sizeof *d, depth_cmp);
    int *order = sl_arena_alloc(&w->bucket_arena, (size_t)*n * sizeof *order);
    for (int k = 0; k < *n; k++)
        order[k] = d[k].item;
    return order;
}

static unsigned cache_slot(int prim, int nfaces, const PrimPiece *pc)
{
    uint32_t a = float_bits_of(pc->u0) * 31u ^ float_bits_of(pc->u1);
    uint32_t b = float_bits_of(pc->v0) * 31u ^ float_bits_of(pc->v1) ^ (uint32_t)nfaces * 0x9e3779b9u;
    return grid_hash((uint32_t)prim, a, b) % CACHE_SLOTS;
}

/* Under the lock. */
static CachedGrid *cache_find(GridCache *c, int prim, int nfaces, const PrimPiece *pc)
{
    for (CachedGrid *e = c->slot[cache_slot(prim, nfaces, pc)]; e; e = e->next)
        if (e->prim == prim && e->nfaces == nfaces && e->u0 == pc->u0 && e->u1 == pc->u1 &&
            e->v0 == pc->v0 && e->v1 == pc->v1)
            return e;
    return NULL;
}

static void cache_unlink_free(GridCache *c, CachedGrid *e)
{
    CachedGrid **link =
        &c->slot[cache_slot(e->prim, e->nfaces, &(PrimPiece){ NULL, e->u0, e->u1, e->v0, e->v1, 0 })];
    while (*link != e)
        link = &(*link)->next;
    *link = e->next;
    c->bytes -= e->bytes;
    c->grids--;
    sl_free(e->data);
    sl_free(e);
}

static int range_within(const CulledPiece *r, float u0, float u1, float v0, float v1)
{
    return u0 >= r->u0 && u1 <= r->u1 && v0 >= r->v0 && v1 <= r->v1;
}

/* Bucket b found piece pc of prim pi hidden and will not dice it, while
 * other buckets' regions reach it too. The grids cut from it that counted b
 * among the buckets that will sample them (bucket_refs) no longer wait for
 * b: those cached already give up b's claim now, and those cached later
 * leave b out (cache_refs). Under the lock. */
static void cache_cull_piece(const Reyes *R, GridCache *c, int pi, const PrimPiece *pc, int b)
{
    CulledPiece *r = sl_malloc(sizeof *r);
    *r = (CulledPiece){ .prim = pi, .bucket = b, .u0 = pc->u0, .u1 = pc->u1, .v0 = pc->v0,
                        .v1 = pc->v1 };
    r->next = c->culled[(unsigned)pi % CULLED_SLOTS];
    c->culled[(unsigned)pi % CULLED_SLOTS] = r;
    for (int i = 0; i < CACHE_SLOTS; i++)
        for (CachedGrid *e = c->slot[i], *next; e; e = next) {
            next = e->next;
            if (e->prim != pi || e->nfaces != 1 || !range_within(r, e->u0, e->u1, e->v0, e->v1) ||
                !bucket_counted(R, b, e->g.rmin, e->g.rmax))
                continue;
            if (--e->refs <= 0 && (e->ready || e->culled))
                cache_unlink_free(c, e);
        }
}

/* bucket_refs less the buckets that culled a piece the grid of prim pi
 * (one face) was cut from. Under the lock. */
static int cache_refs(const Reyes *R, const GridCache *c, int pi, int nfaces, const Grid *g)
{
    int n = bucket_refs(R, g);
    if (nfaces != 1)
        return n;
    for (const CulledPiece *r = c->culled[(unsigned)pi % CULLED_SLOTS]; r; r = r->next)
        if (r->prim == pi && range_within(r, g->u0, g->u1, g->v0, g->v1) &&
            bucket_counted(R, r->bucket, g->rmin, g->rmax))
            n--;
    return n;
}

static void cache_release(GridCache *c, CachedGrid *e)
{
    pthread_mutex_lock(&c->lock);
    if (--e->refs <= 0)
        cache_unlink_free(c, e);
    pthread_mutex_unlock(&c->lock);
}

/* Sample a cached grid if it covers the bucket (waiting while another
 * thread shades it). Under the lock on entry; unlocked on return. */
static void use_cached(Worker *w, CachedGrid *e, const float reg[4], int sides)
{
    GridCache *c = &w->R->cache;
    if (!overlaps(e->g.rmin, e->g.rmax, reg)) {
        pthread_mutex_unlock(&c->lock);
        return;
    }
    while (!e->ready)
        pthread_cond_wait(&c->ready, &c->lock);
    pthread_mutex_unlock(&c->lock);
    double t0 = now();
    hider_grid(&w->hb, &e->g, sides);
    w->st.t_hide += now() - t0;
    cache_release(c, e);
}

/* Give up this bucket's claim on a cached grid it found hidden, once the
 * grid is ready (its owner may still be writing it). Under the lock on
 * entry; unlocked on return. */
static void drop_cached(GridCache *c, CachedGrid *e)
{
    while (!e->ready && !e->culled)
        pthread_cond_wait(&c->ready, &c->lock);
    if (--e->refs <= 0)
        cache_unlink_free(c, e);
    pthread_mutex_unlock(&c->lock);
}

/* Count n grids under the set of globals they were diced with, the sets
 * kept in increasing order of their masks (so the totals do not depend on
 * which thread met a set first). */
static void count_diced(RenderStats *st, uint32_t globals, uint64_t n)
{
    int i = 0;
    while (i < st->ndiced && st->diced[i].globals < globals)
        i++;
    if (i < st->ndiced && st->diced[i].globals == globals) {
        st->diced[i].grids += n;
        return;
    }
    if (st->ndiced == STATS_DICED_SETS) {
        st->diced_other += n;
        return;
    }
    memmove(&st->diced[i + 1], &st->diced[i], (size_t)(st->ndiced - i) * sizeof st->diced[0]);
    st->diced[i].globals = globals;
    st->diced[i].grids = n;
    st->ndiced++;
}

/* Displace, shade and sample a diced grid: prims [pi, pi + nfaces) (one
 * piece pc of prim pi, or nfaces whole faces packed), or sample the grid
 * another bucket shaded for it meanwhile. */
static void finish_grid(Worker *w, Grid *g, int pi, int nfaces, const PrimPiece *pc, uint32_t need,
                        const float reg[4], int sides, double t0)
{
    Reyes *R = w->R;
    GridCache *cache = &R->cache;
    const Prim *p = &R->scene->prims.data[pi];
    shade_displace(&w->host, g, p, &w->grid_arena);
    grid_project(g, &w->grid_arena, &R->cam);
    w->st.diced_points += (uint64_t)g->n;
    double t1 = now();
    w->st.t_dice += t1 - t0;
    if (!overlaps(g->rmin, g->rmax, reg)) {
        sl_arena_reset(&w->grid_arena);
        return;
    }
    int hidden = cullable(R, p) && grid_hidden(&w->hb, g);
    pthread_mutex_lock(&cache->lock);
    CachedGrid *e = cache_find(cache, pi, nfaces, pc);
    int refs = 0;
    if (e && e->culled && !hidden) {
        e->culled = 0;       /* found hidden by its first bucket: this one shades it */
        if (--e->refs <= 0) {
            cache_unlink_free(cache, e);
            e = NULL;
        }
    } else if (e) {
        sl_arena_reset(&w->grid_arena);
        if (hidden) {
            w->st.hidden_pieces++;
            drop_cached(cache, e);
        } else {
            use_cached(w, e, reg, sides);
        }
        return;
    } else {
        refs = cache_refs(R, cache, pi, nfaces, g);
    }
    if (refs > 1) {
        e = sl_calloc(1, sizeof *e);
        e->culled = hidden;
        e->prim = pi;
        e->nfaces = nfaces;
        e->u0 = pc->u0, e->u1 = pc->u1, e->v0 = pc->v0, e->v1 = pc->v1;
        e->refs = refs - 1;
        e->g.nu = g->nu, e->g.nv = g->nv, e->g.n = g->n, e->g.stride = g->stride;
        e->g.nblocks = g->nblocks;
        e->g.facing = g->facing;
        memcpy(e->g.rmin, g->rmin, sizeof g->rmin);
        memcpy(e->g.rmax, g->rmax, sizeof g->rmax);
        unsigned slot = cache_slot(pi, nfaces, pc);
        e->next = cache->slot[slot];
        cache->slot[slot] = e;
        if (++cache->grids > cache->peak_grids)
            cache->peak_grids = cache->grids;
    }
    pthread_mutex_unlock(&cache->lock);
    if (hidden) {
        w->st.hidden_pieces++;
        sl_arena_reset(&w->grid_arena);
        return;
    }

    shade_grid(&w->host, g, p, &w->grid_arena);
    double t2 = now();
    w->st.t_shade += t2 - t1;
    w->st.grids++;
    count_diced(&w->st, (need & GRID_DICED) | GRID_ALWAYS, 1);
    w->st.micropolygons += grid_micropolys(g);
    w->st.shaded_points += (uint64_t)g->n;
    if (e) {
        size_t slab = (size_t)g->stride * 3, naov = g->aov ? (size_t)R->scene->opt.aovs.len : 0;
        size_t nb = g->blocks ? (size_t)g->nblocks : 0;
        size_t nbf = (nb * sizeof(VmBlock) + sizeof(float) - 1) / sizeof(float);
        size_t nuv = g->trimmed ? (size_t)g->stride * 2 : 0;
        float *d = sl_malloc((slab * (3 + naov) + nbf + nuv) * sizeof(float));
        memcpy(d, g->raster, slab * sizeof(float));
        memcpy(d + slab, g->slab[GL_Ci], slab * sizeof(float));
        memcpy(d + 2 * slab, g->slab[GL_Oi], slab * sizeof(float));
        if (naov)
            memcpy(d + 3 * slab, g->aov, slab * naov * sizeof(float));
        if (nb)
            memcpy(d + slab * (3 + naov), g->blocks, nb * sizeof(VmBlock));
        if (nuv)
            memcpy(d + slab * (3 + naov) + nbf, g->uv, nuv * sizeof(float));
        pthread_mutex_lock(&cache->lock);
        e->data = d;
        e->bytes = (slab * (3 + naov) + nbf + nuv) * sizeof(float);
        cache->bytes += e->bytes;
        if (cache->bytes > cache->peak_bytes)
            cache->peak_bytes = cache->bytes;
        e->g.raster = d;
        e->g.slab[GL_Ci] = d + slab;
        e->g.slab[GL_Oi] = d + 2 * slab;
        e->g.aov = naov ? d + 3 * slab : NULL;
        e->g.blocks = nb ? (const VmBlock *)(void *)(d + slab * (3 + naov)) : NULL;
        e->g.uv = nuv ? d + slab * (3 + naov) + nbf : NULL;
        e->g.trimmed = g->trimmed;
        e->ready = 1;
        if (e->refs <= 0)
            cache_unlink_free(cache, e);   /* the buckets it waited for culled its piece */
        else
            pthread_cond_broadcast(&cache->ready);
        pthread_mutex_unlock(&cache->lock);
    }
    double t3 = now();
    hider_grid(&w->hb, g, sides);
    w->st.t_hide += now() - t3;
    sl_arena_reset(&w->grid_arena);
}

static int prim_sides(const Prim *p)
{
    return p->attr ? p->attr->sides | (p->attr->matte ? HIDER_MATTE : 0) : 2;
}

/* Dice, shade and sample one piece, or sample the grid another bucket
 * already shaded for it. */
static void dice_piece(Worker *w, const PrimPiece *pc, int nu, int nv, int front,
                       const float reg[4], double t0)
{
    Reyes *R = w->R;
    GridCache *cache = &R->cache;
    const Prim *p = pc->prim;
    int pi = (int)(p - R->scene->prims.data);
    int sides = prim_sides(p);
    pthread_mutex_lock(&cache->lock);
    CachedGrid *e = cache_find(cache, pi, 1, pc);
    if (e && !e->culled) {
        w->st.t_dice += now() - t0;
        use_cached(w, e, reg, sides);
        return;
    }
    pthread_mutex_unlock(&cache->lock);

    uint32_t need = shade_globals(&w->host, p);
    Grid g;
    meshgrid_dice_piece(&g, &w->grid_arena, &w->grid_arena, pc, nu, nv, front, &R->cam, need);
    finish_grid(w, &g, pi, 1, pc, need, reg, sides, t0);
}

/* Buckets a primitive is filed under (bin_entry) beyond which it is split
 * before filing. */
#define PRESPLIT_BUCKETS 4

/* Whether the piece splits (render_piece's rule), and in which direction. */
static int split_wanted(const Camera *cam, const PrimPiece *pc, float rate, int *dir)
{
    int nu, nv;
    float lu, lv;
    int front = grid_dice_rate(pc, cam, rate, &nu, &nv, &lu, &lv);
    if (pc->depth >= PRIM_MAX_SPLIT_DEPTH || (front && (int64_t)nu * nv <= GRID_MAX_MICROPOLYS))
        return 0;
    *dir = front ? (lu >= lv ? 0 : 1) : depth_split_dir(pc);
    return 1;
}

/* A primitive splits the same way in every bucket (splits depend only on
 * the piece and the camera), and one that crosses the eye plane or covers
 * many buckets would be split again in each: it is split once, here,
 * against the whole image (plus the filter's reach), into the pieces that
 * dice, each added to R->pieces for bin_prims to file under the buckets
 * it touches. A bucket then dices the grids it would have met splitting
 * the whole, in the same order, and perhaps a few whose bound reaches it
 * though an ancestor's did not (they cover none of its samples). The
 * pieces are at most PRIM_MAX_PIECES plus 16 times what grids of
 * GRID_MAX_MICROPOLYS micropolygons need to cover the image; past that
 * (geometry beyond float range) the rest is dropped with a warning.
 * 0, or -1 when the primitive needs no such split (it is filed whole). */
static int presplit_prim(Reyes *R, int gi, const Prim *p, RenderStats *st)
{
    const Camera *cam = &R->cam;
    float rate = p->attr ? p->attr->shading_rate : 1.0f, m = (float)R->margin;
    const float reg[4] = {-m - 1.0f, -m - 1.0f, (float)cam->xres + m + 1.0f,
                          (float)cam->yres + m + 1.0f};
    int nu, nv, dir;
    float lu, lv, bmin[3], bmax[3];
    PrimPiece whole = prim_piece_whole(p);
    int front = grid_dice_rate(&whole, cam, rate, &nu, &nv, &lu, &lv);
    if (front) {
        piece_bound(&whole, bmin, bmax);
        BinEntry e = bin_entry(R, 0, bmin, bmax);
        if ((int64_t)nu * nv <= GRID_MAX_MICROPOLYS ||
            (int64_t)(e.b[1] - e.b[0] + 1) * (e.b[3] - e.b[2] + 1) <= PRESPLIT_BUCKETS)
            return -1;
    }
    float r = rate > SHADING_RATE_MIN ? rate : SHADING_RATE_MIN;
    double max = PRIM_MAX_PIECES + 16.0 * (double)cam->xres * (double)cam->yres / r /
                                   GRID_MAX_MICROPOLYS;
    SL_BUF(PrimPiece) stack = {0};
    SL_BUF(uint32_t) keys = {0};
    SL_PUSH(stack, whole);
    SL_PUSH(keys, 0u);
    double pieces = 0;
    while (stack.len) {
        PrimPiece pc = stack.data[--stack.len];
        uint32_t key = keys.data[--keys.len];
        if (++pieces > max) {
            char msg[160];
            snprintf(msg, sizeof msg, "a primitive needs more than %.0f pieces to dice (extreme "
                     "size or view); the rest is dropped", max);
            warn_once(&R->shared.warn, VM_DIAG_WARNING, p->attr ? p->attr->source_file : NULL,
                      p->attr ? p->attr->source_line : 0, msg);
            break;
        }
        piece_bound(&pc, bmin, bmax);
        if (!cam_box_visible(cam, bmin, bmax, reg[0], reg[1], reg[2], reg[3]) ||
            nurbs_trim_rect(p, pc.u0, pc.v0, pc.u1, pc.v1) == 0) {
            st->prims_culled++;
            continue;
        }
        if (split_wanted(cam, &pc, rate, &dir)) {
            PrimPiece kids[2];
            prim_split(&pc, dir, kids);
            SL_PUSH(stack, kids[1]);
            SL_PUSH(keys, second_half_key(&pc, key));
            SL_PUSH(stack, kids[0]);
            SL_PUSH(keys, key);
            st->prims_split++;
            continue;
        }
        SL_PUSH(R->pieces, pc);
        SL_PUSH(R->piece_order, (uint64_t)gi << 32 | key);
    }
    SL_BUF_FREE(stack);
    SL_BUF_FREE(keys);
    return 0;
}

/* Split, dice, shade and sample a piece of a primitive (the whole, or one
 * of presplit_prim's) into the bucket. alone: the primitive is its group
 * alone, and start's key is key (its grids' ties with others of the
 * primitive go by their keys; the grids of a group of several keep their
 * order and tie by it). */
static void render_piece(Worker *w, const PrimPiece *start, uint32_t key0, int alone,
                         const float reg[4])
{
    const Camera *cam = &w->R->cam;
    const Prim *p = start->prim;
    float rate = p->attr ? p->attr->shading_rate : 1.0f;
    int cull = cullable(w->R, p);
    w->nearer_first = w->front_to_back && alone;
    w->stack.len = 0;
    w->keys.len = 0;
    SL_PUSH(w->stack, *start);
    SL_PUSH(w->keys, key0);
    long pieces = 0;
    while (w->stack.len) {
        PrimPiece pc = w->stack.data[--w->stack.len];
        uint32_t key = w->keys.data[--w->keys.len];
        double t0 = now();
        if (++pieces > PRIM_MAX_PIECES) {
            /* geometry beyond float range or a degenerate view: give up on
             * this primitive in this bucket rather than hang */
            char msg[160];
            snprintf(msg, sizeof msg, "a primitive needs more than %d pieces to dice in one "
                     "bucket (extreme size or view); the rest is dropped", PRIM_MAX_PIECES);
            warn_once(&w->R->shared.warn, VM_DIAG_WARNING, p->attr ? p->attr->source_file : NULL,
                           p->attr ? p->attr->source_line : 0, msg);
            w->stack.len = 0;
            w->keys.len = 0;
            break;
        }
        float bmin[3], bmax[3];
        piece_bound(&pc, bmin, bmax);
        if (!cam_box_visible(cam, bmin, bmax, reg[0], reg[1], reg[2], reg[3]) ||
            nurbs_trim_rect(p, pc.u0, pc.v0, pc.u1, pc.v1) == 0) {
            w->st.prims_culled++;
            w->st.t_dice += now() - t0;
            continue;
        }
        int hidden = cull ? piece_hidden(w->R, &w->hb, w->bucket, bmin, bmax) : 0;
        if (hidden == 2) {
            GridCache *c = &w->R->cache;
            pthread_mutex_lock(&c->lock);
            cache_cull_piece(w->R, c, (int)(p - w->R->scene->prims.data), &pc, w->bucket);
            pthread_mutex_unlock(&c->lock);
        }
        if (hidden) {
            w->st.hidden_pieces++;
            w->st.t_dice += now() - t0;
            continue;
        }
        int nu, nv;
        float lu, lv;
        int front = grid_dice_rate(&pc, cam, rate, &nu, &nv, &lu, &lv);
        if (pc.depth < PRIM_MAX_SPLIT_DEPTH && (!front || (int64_t)nu * nv > GRID_MAX_MICROPOLYS)) {
            push_split(w, &pc, key, front ? (lu >= lv ? 0 : 1) : depth_split_dir(&pc));
            w->st.t_dice += now() - t0;
            continue;
        }
        clamp_rate(&nu, &nv);
        w->hb.order = w->group_order | (alone ? key : 0u);
        dice_piece(w, &pc, nu, nv, front, reg, t0);
    }
}

/* Dice, shade and sample faces [first, first + count) packed into one
 * grid at their rates. */
static void dice_faces(Worker *w, int first, int count, const int *rate, const float reg[4],
                       double t0)
{
    const Prim *p = &w->R->scene->prims.data[first];
    PrimPiece whole = prim_piece_whole(p);
    uint32_t need = shade_globals(&w->host, p);
    Grid g;
    meshgrid_dice(&g, &w->grid_arena, w->face_arena, p, count, rate, &w->R->cam, need);
    finish_grid(w, &g, first, count, &whole, need, reg, prim_sides(p), t0);
}

/* The group's plan: made by the first thread to need it (a second that
 * made one meanwhile drops its own, which is the same). */
static const MeshPlan *group_plan(Reyes *R, int gi)
{
    MeshPlan *m = atomic_load(&R->plans[gi]);
    if (m)
        return m;
    MeshPlan *mine = meshgrid_plan(R->scene->prims.data, &R->groups[gi], &R->cam);
    if (atomic_compare_exchange_strong(&R->plans[gi], &m, mine))
        return mine;
    meshgrid_plan_free(mine);
    return m;
}

/* Render a group of primitives into the bucket by its plan: each range
 * of faces packed into one grid, each single face split and diced on its
 * own, in the order of the faces. */
static void render_group(Worker *w, int gi, const float reg[4])
{
    Reyes *R = w->R;
    const PrimGroup *gr = &R->groups[gi];
    const Prim *prims = R->scene->prims.data;
    if (gr->count == 1) {
        PrimPiece whole = prim_piece_whole(&prims[gr->first]);
        render_piece(w, &whole, 0u, 1, reg);
        return;
    }
    double t0 = now();
    const MeshPlan *m = group_plan(R, gi);
    w->st.t_dice += now() - t0;
    GridCache *cache = &R->cache;
    for (int k = 0; k < m->nranges; k++) {
        PrimGroup r = m->range[k];
        if (r.count == 1) {
            PrimPiece whole = prim_piece_whole(&prims[r.first]);
            render_piece(w, &whole, 0u, 0, reg);
            continue;
        }
        t0 = now();
        float bmin[3], bmax[3];
        memcpy(bmin, m->bound[k][0], sizeof bmin);
        memcpy(bmax, m->bound[k][1], sizeof bmax);
        grow_displaced(&prims[r.first], bmin, bmax);
        if (!cam_box_visible(&R->cam, bmin, bmax, reg[0], reg[1], reg[2], reg[3])) {
            w->st.prims_culled += (uint64_t)r.count;
            w->st.t_dice += now() - t0;
            continue;
        }
        PrimPiece whole = prim_piece_whole(&prims[r.first]);
        pthread_mutex_lock(&cache->lock);
        CachedGrid *e = cache_find(cache, r.first, r.count, &whole);
        if (e && !e->culled) {
            w->st.t_dice += now() - t0;
            use_cached(w, e, reg, prim_sides(&prims[r.first]));
            continue;
        }
        pthread_mutex_unlock(&cache->lock);
        dice_faces(w, r.first, r.count, m->rate + 2 * (r.first - gr->first), reg, t0);
    }
}

static void render_bucket(Worker *w, int b)
{
    Reyes *R = w->R;
    const Scene *sc = R->scene;
    int m = R->margin, pix[4];
    float reg[4];
    bucket_region(R, b, reg, pix);
    w->bucket = b;
    if (!bucket_shown(R, pix))
        return;              /* outside the CropWindow: never written */
    if (R->streamed) {
        int rc = film_band_take(R->film, pix[1] / R->bs);
        if (rc < 0) {
            if (rc == -2) {
                char msg[160];
                snprintf(msg, sizeof msg, "out of memory for rows %d to %d of the film (%zu "
                         "bytes): the frame stops", pix[1], pix[3] - 1,
                         (size_t)R->film->width * (size_t)(pix[3] - pix[1]) *
                             (size_t)(5 + 3 * R->film->naov) * sizeof(float));
                warn_once(&R->shared.warn, VM_DIAG_ERROR, NULL, 0, msg);
            }
            atomic_store(&R->shared.failed, 1);
            film_stream_stop(R->film);
            return;
        }
    }
    double tb = now();
    sl_arena_reset(&w->bucket_arena);
    w->hb.naov = w->R->scene->opt.aovs.len;
    hider_begin(&w->hb, &w->bucket_arena, pix[0] - m, pix[1] - m, pix[2] - pix[0] + 2 * m,
                pix[3] - pix[1] + 2 * m, R->xs, R->ys, R->cam.near_clip, R->cam.far_clip);
    int n;
    const int *order = draw_order(R, w, b, reg, &n);
    w->front_to_back = order != R->bitems + R->bstart[b];
    for (int k = 0; k < n; k++) {
        int it = order[k];
        uint64_t o = item_order(R, it);
        w->group_order = o & ~(uint64_t)UINT32_MAX;
        w->hb.order = w->group_order;
        if (it >= 0)
            render_group(w, it, reg);
        else
            render_piece(w, &R->pieces.data[-1 - it], (uint32_t)o, 1, reg);
    }
    double t0 = now();
    w->st.nonfinite_pixels += hider_filter(&w->hb, &w->bucket_arena, sc->opt.filter, R->fw,
                                           pix[0], pix[1], pix[2], pix[3], R->film);
    double t1 = now();
    w->st.t_filter += t1 - t0;
    const FilmWatch *fw = &R->film->watch;
    if (fw->bucket)
        fw->bucket(fw->user, R->film, pix[0], pix[1], pix[2], pix[3],
                   atomic_fetch_add(&R->done, 1) + 1, R->nshown, t1 - tb);
    if (R->streamed)
        film_band_done(R->film, pix[1] / R->bs);
}

static void *worker_main(void *arg)
{
    Worker *w = arg;
    for (;;) {
        int b = atomic_fetch_add(&w->R->next, 1);
        if (b >= w->R->nbuckets)
            break;
        if (atomic_load(&w->R->shared.failed)) {
            if (w->R->streamed)
                film_stream_stop(w->R->film);   /* wakes the buckets waiting on this one */
            break;
        }
        render_bucket(w, b);
    }
    return NULL;
}

static int thread_count(const Options *o, int nbuckets)
{
    long n = o->threads;
    if (n <= 0)
        n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    if (n > MAX_THREADS)
        n = MAX_THREADS;
    if (n > nbuckets)
        n = nbuckets;
    return (int)n;
}

static void add_stats(RenderStats *to, const Worker *w)
{
    const RenderStats *s = &w->st;
    to->grids += s->grids;
    to->micropolygons += s->micropolygons;
    to->shaded_points += s->shaded_points;
    to->diced_points += s->diced_points;
    to->samples_hit += w->hb.samples_hit;
    to->rays += w->host.rays;
    to->prims_split += s->prims_split;
    to->prims_culled += s->prims_culled;
    to->hidden_pieces += s->hidden_pieces;
    to->nonfinite_shaded += w->host.nonfinite;
    to->shader_errors += w->host.shader_errors;
    to->nonfinite_pixels += s->nonfinite_pixels;
    to->t_dice += s->t_dice;
    to->t_shade += s->t_shade;
    to->t_trace += w->host.t_trace;
    to->t_texture += w->host.t_texture;
    to->t_hide += s->t_hide;
    to->t_filter += s->t_filter;
    for (int i = 0; i < s->ndiced; i++)
        count_diced(to, s->diced[i].globals, s->diced[i].grids);
    to->diced_other += s->diced_other;
}

/* The imager on a band's rows before they are sent (FilmPrepareFn); after a
 * shader error the rows go as they are, as a whole film's would. */
static void imager_rows(void *user, Film *f, int y0, int y1)
{
    Reyes *R = user;
    if (R->imager_failed || atomic_load(&R->shared.failed))
        return;
    double t0 = now();
    if (shade_imager(&R->imager_host, R->scene->opt.imager, film_rgba(f, 0, y0), f->width,
                     f->height, y0, y1) < 0) {
        R->imager_failed = 1;
        atomic_store(&R->shared.failed, 1);
    }
    R->t_imager += now() - t0;
}

int reyes_render(const Scene *scene, const TraceScene *trace, Film *film, RenderStats *stats)
{
    const Options *o = &scene->opt;
    Reyes R;
    memset(&R, 0, sizeof R);
    R.scene = scene;
    R.trace = trace;
    R.film = film;
    cam_init(&R.cam, o);
    R.streamed = film->sink.rows != NULL;
    R.bs = o->bucket_size > 0 ? o->bucket_size : 32;
    R.nbx = (R.cam.xres + R.bs - 1) / R.bs;
    R.nby = (R.cam.yres + R.bs - 1) / R.bs;
    R.nbuckets = R.nbx * R.nby;
    options_crop_rect(o, R.crop);
    R.xs = o->xsamples > 0 ? o->xsamples : 1;
    R.ys = o->ysamples > 0 ? o->ysamples : 1;
    for (int k = 0; k < 2; k++)
        R.fw[k] = o->filter_width[k] > 0.0f ? o->filter_width[k] : 1.0f;
    R.margin = filter_margin(R.fw);
    R.cull = !o->keep_hidden;
    int nt = thread_count(o, R.nbuckets);
    if (R.streamed) {
        /* every bucket row is a band; a bucket starts at most nt + 1 bands
         * past the oldest unsent one, so nt + 2 bands are held at most */
        int *expect = sl_calloc((size_t)R.nby, sizeof *expect);
        for (int b = 0; b < R.nbuckets; b++) {
            int pix[4];
            float reg[4];
            bucket_region(&R, b, reg, pix);
            expect[b / R.nbx] += bucket_shown(&R, pix);
        }
        int rc = film_stream_begin(film, R.cam.xres, R.cam.yres, R.bs, o->aovs.len,
                                   o->aovs.data, expect, nt + 2, o->imager ? imager_rows : NULL,
                                   &R);
        sl_free(expect);
        if (rc < 0)
            return -1;
    } else if (!(film->rgba && film->width == R.cam.xres && film->height == R.cam.yres)) {
        FilmWatch watch = film->watch;
        if (film_init(film, R.cam.xres, R.cam.yres) != 0)
            return -1;
        film->watch = watch;
    } else {
        memset(film->rgba, 0, (size_t)film->width * (size_t)film->height * 4 * sizeof(float));
        for (size_t i = 0; film->z && i < (size_t)film->width * (size_t)film->height; i++)
            film->z[i] = 1e30f;
    }
    /* the view a depth pass records, for shadow maps: world to camera, and
     * world to the screen window mapped onto [-1,1]^2 */
    {
        const Camera *c = &R.cam;
        Mat4 norm = mat4_identity();
        norm.m[0][0] = 2.0f / (c->r - c->l);
        norm.m[1][1] = 2.0f / (c->t - c->b);
        norm.m[3][0] = -(c->r + c->l) / (c->r - c->l);
        norm.m[3][1] = -(c->t + c->b) / (c->t - c->b);
        Mat4 w2s = mat4_mul(mat4_mul(o->world_to_camera, cam_to_screen(c)), norm);
        memcpy(film->world_to_camera, o->world_to_camera.m, sizeof film->world_to_camera);
        memcpy(film->world_to_screen, w2s.m, sizeof film->world_to_screen);
        film->have_view = 1;
    }
    film->aov_names = o->aovs.data;
    atomic_init(&R.next, 0);
    atomic_init(&R.done, 0);
    for (int b = 0; b < R.nbuckets; b++) {
        int pix[4];
        float reg[4];
        bucket_region(&R, b, reg, pix);
        R.nshown += bucket_shown(&R, pix);
    }
    shade_shared_init(&R.shared);
    if (!R.streamed && film_alloc_aov(film, o->aovs.len) < 0) {
        char msg[160];
        snprintf(msg, sizeof msg, "out of memory for the images of %d output variable%s "
                 "(%zu bytes): they are not rendered", o->aovs.len, o->aovs.len == 1 ? "" : "s",
                 (size_t)film->width * (size_t)film->height * (size_t)o->aovs.len * 3 *
                     sizeof(float));
        warn_once(&R.shared.warn, VM_DIAG_ERROR, NULL, 0, msg);
    }
    if (!trace && (scene->needs_light_services & SL_NEED_TRACE))
        R.shared.lazy_scene = scene;   /* only lights may trace: build at their first ray */
    pthread_mutex_init(&R.cache.lock, NULL);
    pthread_cond_init(&R.cache.ready, NULL);

    RenderStats st;
    memset(&st, 0, sizeof st);
    R.ngroups = meshgrid_groups(scene, !o->face_grids, &R.groups);
    R.plans = sl_calloc((size_t)R.ngroups + 1, sizeof *R.plans);
    bin_prims(&R, &st);
    R.opaque = sl_calloc((size_t)R.ngroups + 1, 1);
    for (int i = 0; R.cull && i < R.ngroups; i++)
        R.opaque[i] = (unsigned char)group_opaque(scene, &R.groups[i]);

    R.imager_host.shared = &R.shared;
    R.imager_host.trace = trace;
    R.imager_host.scene = scene;
    R.imager_host.cam = &R.cam;
    Worker *ws = sl_calloc((size_t)nt, sizeof *ws);
    for (int i = 0; i < nt; i++) {
        ws[i].R = &R;
        ws[i].host.shared = &R.shared;
        ws[i].host.trace = trace;
        ws[i].host.scene = scene;
        ws[i].host.cam = &R.cam;
    }
    int started = 1;
    for (int i = 1; i < nt; i++) {
        if (pthread_create(&ws[i].tid, NULL, worker_main, &ws[i]) != 0)
            break;
        started++;
    }
    worker_main(&ws[0]);
    for (int i = 1; i < started; i++)
        pthread_join(ws[i].tid, NULL);

    int sent = 0;
    if (R.streamed) {
        if ((sent = film_stream_end(film)) < 0 && !atomic_load(&R.shared.failed))
            warn_once(&R.shared.warn, VM_DIAG_ERROR, NULL, 0,
                      "out of memory for a band of the film: the frame stops");
    } else if (o->imager) {
        imager_rows(&R, film, 0, film->height);
    }
    ws[0].st.t_filter += R.t_imager;
    ws[0].host.shader_errors += R.imager_host.shader_errors;
    ws[0].host.nonfinite += R.imager_host.nonfinite;
    shade_host_free(&R.imager_host);
    for (int i = 0; i < nt; i++) {
        add_stats(&st, &ws[i]);
        shade_host_free(&ws[i].host);
        hider_free(&ws[i].hb);
        sl_arena_free(&ws[i].grid_arena);
        sl_arena_free(&ws[i].bucket_arena);
        sl_arena_free(&ws[i].face_arena[0]);
        sl_arena_free(&ws[i].face_arena[1]);
        SL_BUF_FREE(ws[i].stack);
        SL_BUF_FREE(ws[i].keys);
    }
    if (st.nonfinite_pixels) {
        char msg[128];
        snprintf(msg, sizeof msg, "%llu non-finite pixel values written as 0",
                 (unsigned long long)st.nonfinite_pixels);
        warn_once(&R.shared.warn, VM_DIAG_WARNING, NULL, 0, msg);
    }
    st.cache_peak_bytes = R.cache.peak_bytes;
    st.cache_peak_grids = R.cache.peak_grids;
    st.cache_left = R.cache.grids;
    for (int i = 0; i < CACHE_SLOTS; i++)
        while (R.cache.slot[i])
            cache_unlink_free(&R.cache, R.cache.slot[i]);
    for (int i = 0; i < CULLED_SLOTS; i++)
        while (R.cache.culled[i]) {
            CulledPiece *r = R.cache.culled[i];
            R.cache.culled[i] = r->next;
            sl_free(r);
        }
    pthread_mutex_destroy(&R.cache.lock);
    pthread_cond_destroy(&R.cache.ready);
    sl_free(ws);
    sl_free(R.bstart);
    sl_free(R.bitems);
    SL_BUF_FREE(R.pieces);
    SL_BUF_FREE(R.piece_order);
    sl_free(R.opaque);
    sl_free(R.gz);
    for (int i = 0; i < R.ngroups; i++)
        meshgrid_plan_free(atomic_load(&R.plans[i]));
    sl_free(R.plans);
    sl_free(R.groups);
    int lazy = R.shared.lazy_trace != NULL;
    size_t lazy_tris = trace_triangle_count(R.shared.lazy_trace);
    double t_lazy = R.shared.t_lazy_bvh;
    int baked = o->sandbox ? 0 : shade_shared_write_bakes(&R.shared);
    int env_convolved, env_stored;
    tex_system_env_counts(R.shared.tex, &env_convolved, &env_stored);
    shade_shared_free(&R.shared);
    if (baked < 0 || sent < 0)
        return -1;

    if (!stats)
        return 0;
    stats->lazy_bvh = lazy;
    stats->env_convolved = env_convolved;
    stats->env_stored = env_stored;
    stats->lazy_triangles = lazy_tris;
    stats->t_bvh += t_lazy;
    stats->grids = st.grids;
    stats->micropolygons = st.micropolygons;
    stats->shaded_points = st.shaded_points;
    stats->diced_points = st.diced_points;
    stats->samples_hit = st.samples_hit;
    stats->rays = st.rays;
    stats->prims_split = st.prims_split;
    stats->prims_culled = st.prims_culled;
    stats->hidden_pieces = st.hidden_pieces;
    stats->pixel_samples = (uint64_t)R.cam.xres * (uint64_t)R.cam.yres * (uint64_t)(R.xs * R.ys);
    stats->nonfinite_shaded = st.nonfinite_shaded;
    stats->shader_errors = st.shader_errors;
    stats->nonfinite_pixels = st.nonfinite_pixels;
    stats->t_dice = st.t_dice;
    stats->t_shade = st.t_shade;
    stats->t_trace = st.t_trace;
    stats->t_texture = st.t_texture;
    stats->t_hide = st.t_hide;
    stats->t_filter = st.t_filter;
    memcpy(stats->diced, st.diced, sizeof st.diced);
    stats->ndiced = st.ndiced;
    stats->diced_other = st.diced_other;
    stats->threads = started;
    stats->cache_peak_bytes = st.cache_peak_bytes;
    stats->cache_peak_grids = st.cache_peak_grids;
    stats->cache_left = st.cache_left;
    return 0;
}
