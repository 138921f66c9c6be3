/* trace_bench.c: the ray service against Embree 3 on the same triangles and
 * the same rays, in one process, on one thread.
 *
 * Two scenes, built as primitives and tessellated by tess_scene exactly as
 * trace_build does it, so that Embree gets the very triangles the BVH holds:
 * spheres and boxes on a ground plane (about 100k triangles) and a displaced
 * terrain of triangle patches (about 1M). A raster of primary rays finds the
 * shading points. The points are grouped in 16 x 16 tiles of the raster, as
 * the renderer's grids are, and each tile casts its AO rays in the VM's
 * order (vm/kernels_gi.c): batches of as many samples as make at most
 * VM_RAY_BATCH_MAX rays, point by point of the tile and within a point
 * sample by sample (a cosine-distributed direction about the point's
 * normal, drawn sample by sample from a fixed seed), each ray naming its
 * point. The project traces
 * each batch through trace_closest_from as an any-hit batch, as
 * occlusion() does; Embree traces the same rays (the same unit
 * direction and biased origin to the bit) with rtcOccluded1 one by one and
 * with rtcOccluded1M per batch, on its default device and again on a
 * device asked for huge pages ("hugepages=1"; a line of its own, not part
 * of the ratio: the default device is what a user gets). The closest-hit primary rays go through
 * trace_closest_info tile by tile against rtcIntersect1 and rtcIntersect1M.
 *
 * Every ray's answer is compared: hit or miss for AO rays, and for primary
 * rays also the primitive hit and the distance. A disagreement counts as an
 * edge case when Embree's own answer changes for a ray turned by 1e-5
 * radians (the ray grazes an edge or a silhouette, where the two triangle
 * tests may round either way); any other disagreement is reported as
 * unexplained and the bench fails. Rates are the medians of RUNS passes,
 * contenders alternating within each pass, each timed by the CPU time of
 * the thread (both libraries trace on the calling thread), so that on a
 * shared machine the time spent waiting for a CPU is not counted; build
 * times are wall-clock. Last line:
 * `ours/embree ao-anyhit 1 thread: R`, R the smaller over the two scenes of
 * the project's AO rate over the better of Embree's two. `trace_bench N`
 * runs scene N (0 or 1) alone. */
#include <embree3/rtcore.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../base/base.h"
#include "../render/scene.h"
#include "../render/tess.h"
#include "../render/trace.h"
#include "bench_clock.h"

typedef struct RTCRay RTCRay;
typedef struct RTCRayHit RTCRayHit;
typedef struct RTCIntersectContext RTCIntersectContext;

enum { RES = 192, TILE = 16, AO_SAMPLES = 64, RUNS = 5, PRIMARY_REPS = 8, TERRAIN_N = 708 };

static uint64_t rng_state = 12345;

static float rnd(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (float)(rng_state >> 40) / 16777216.0f;
}

static Prim *new_prim(Scene *s, Attributes *attr, PrimType type, Mat4 m)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = type;
    p.attr = attr;
    p.obj_to_camera = m;
    p.id = (uint32_t)s->prims.len;
    SL_PUSH(s->prims, p);
    return &s->prims.data[s->prims.len - 1];
}

static void patch_corners(Prim *p, const float c[4][3])
{
    memcpy(p->u.patch.P, c, sizeof p->u.patch.P);
    static const float st[4][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 } };
    memcpy(p->u.patch.st, st, sizeof st);
}

/* The view of both scenes: camera at the origin looking down +z (camera
 * space is what the primitives are placed in), the world tilted under it. */
static Mat4 view(void)
{
    return mat4_mul(mat4_translate(0, -2.5f, 9), mat4_rotate(-22, 1, 0, 0));
}

static void spheres_and_boxes(Scene *s, Attributes *attr)
{
    Mat4 v = view();
    const float ground[4][3] = { { -30, 0, -30 }, { 30, 0, -30 }, { -30, 0, 30 }, { 30, 0, 30 } };
    patch_corners(new_prim(s, attr, PRIM_PATCH, v), ground);
    static const float face[6][4][3] = {
        { { -1, -1, -1 }, { -1, 1, -1 }, { 1, -1, -1 }, { 1, 1, -1 } },
        { { -1, -1, 1 }, { 1, -1, 1 }, { -1, 1, 1 }, { 1, 1, 1 } },
        { { -1, -1, -1 }, { 1, -1, -1 }, { -1, -1, 1 }, { 1, -1, 1 } },
        { { -1, 1, -1 }, { -1, 1, 1 }, { 1, 1, -1 }, { 1, 1, 1 } },
        { { -1, -1, -1 }, { -1, -1, 1 }, { -1, 1, -1 }, { -1, 1, 1 } },
        { { 1, -1, -1 }, { 1, 1, -1 }, { 1, -1, 1 }, { 1, 1, 1 } },
    };
    for (int z = 0; z < 4; z++)
        for (int x = 0; x < 7; x++) {
            float cx = -9 + 3 * (float)x, cz = -6 + 3 * (float)z;
            if ((x + z) % 3 == 0) {
                float h = 0.4f + 0.3f * (float)((x * 7 + z * 3) % 4);
                Mat4 m = mat4_mul(mat4_mul(mat4_scale(0.8f, h, 0.8f),
                                           mat4_rotate(17.0f * (float)(x + 2 * z), 0, 1, 0)),
                                  mat4_translate(cx, h, cz));
                m = mat4_mul(m, v);
                for (int f = 0; f < 6; f++)
                    patch_corners(new_prim(s, attr, PRIM_PATCH, m), face[f]);
            } else {
                float r = 0.5f + 0.15f * (float)((x * 5 + z) % 5);
                Prim *p = new_prim(s, attr, PRIM_SPHERE, mat4_mul(mat4_translate(cx, r, cz), v));
                p->u.sphere.radius = r;
                p->u.sphere.zmin = -r;
                p->u.sphere.zmax = r;
                p->u.sphere.thetamax = 360;
            }
        }
}

static float terrain_height(float x, float z)
{
    return 0.8f * sinf(0.31f * x) * cosf(0.23f * z) + 0.35f * sinf(1.7f * x + 0.4f * z) +
           0.12f * sinf(5.3f * z - 2.1f * x) + 0.04f * sinf(17.0f * x) * sinf(13.0f * z);
}

/* TERRAIN_N x TERRAIN_N cells, each cut into two triangle patches (a
 * polygon of three vertices is the patch v0 v1 v2 v2, as RIB gives it). */
static void terrain(Scene *s, Attributes *attr)
{
    Mat4 v = view();
    int n = TERRAIN_N;
    float size = 24, step = size / (float)n;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float p[4][3];
            for (int c = 0; c < 4; c++) {
                float x = -size / 2 + step * (float)(i + (c & 1));
                float z = -size / 2 + 4 + step * (float)(j + (c >> 1));
                p[c][0] = x;
                p[c][1] = terrain_height(x, z);
                p[c][2] = z;
            }
            const float t0[4][3] = { { p[0][0], p[0][1], p[0][2] }, { p[1][0], p[1][1], p[1][2] },
                                     { p[3][0], p[3][1], p[3][2] }, { p[3][0], p[3][1], p[3][2] } };
            const float t1[4][3] = { { p[0][0], p[0][1], p[0][2] }, { p[3][0], p[3][1], p[3][2] },
                                     { p[2][0], p[2][1], p[2][2] }, { p[2][0], p[2][1], p[2][2] } };
            patch_corners(new_prim(s, attr, PRIM_PATCH, v), t0);
            patch_corners(new_prim(s, attr, PRIM_PATCH, v), t1);
        }
}

/* trace.c's unit direction, the same operations in the same order, so the
 * rays Embree gets are the project's to the bit. */
static void unit(const float d[3], float out[3])
{
    float l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    float il = 1.0f / sqrtf(l2);
    for (int k = 0; k < 3; k++)
        out[k] = d[k] * il;
}

typedef struct {
    int n;                   /* rays */
    float *org[3], *dir[3];  /* as handed to the ray service */
    int *point;              /* per ray: its shading point in the tile; NULL: none */
    int nbatch;
    int *first;              /* batch b is rays first[b] .. first[b + 1] - 1 */
} Rays;

static void rays_alloc(Rays *r, int n, int nbatch)
{
    r->n = 0;
    for (int k = 0; k < 3; k++) {
        r->org[k] = sl_malloc((size_t)(n ? n : 1) * sizeof(float));
        r->dir[k] = sl_malloc((size_t)(n ? n : 1) * sizeof(float));
    }
    r->point = NULL;
    r->nbatch = 0;
    r->first = sl_malloc((size_t)(nbatch + 1) * sizeof(int));
    r->first[0] = 0;
}

static void rays_free(Rays *r)
{
    for (int k = 0; k < 3; k++) {
        sl_free(r->org[k]);
        sl_free(r->dir[k]);
    }
    sl_free(r->first);
    sl_free(r->point);
}

/* The raster's camera rays, tile by tile. */
static void primary_rays(Rays *r)
{
    rays_alloc(r, RES * RES, (RES / TILE) * (RES / TILE));
    for (int ty = 0; ty < RES; ty += TILE)
        for (int tx = 0; tx < RES; tx += TILE) {
            for (int y = ty; y < ty + TILE; y++)
                for (int x = tx; x < tx + TILE; x++) {
                    int i = r->n++;
                    r->org[0][i] = r->org[1][i] = r->org[2][i] = 0;
                    r->dir[0][i] = ((float)x + 0.5f) / RES - 0.5f;
                    r->dir[1][i] = 0.5f - ((float)y + 0.5f) / RES;
                    r->dir[2][i] = 1;
                }
            r->first[++r->nbatch] = r->n;
        }
}

typedef struct {
    float *dist, *ph[3], *nh[3];
    int32_t *prim;
    float *u, *v;
} Hits;

static void hits_alloc(Hits *h, int n)
{
    h->dist = sl_malloc((size_t)n * sizeof(float));
    for (int k = 0; k < 3; k++) {
        h->ph[k] = sl_malloc((size_t)n * sizeof(float));
        h->nh[k] = sl_malloc((size_t)n * sizeof(float));
    }
    h->prim = sl_malloc((size_t)n * sizeof(int32_t));
    h->u = sl_malloc((size_t)n * sizeof(float));
    h->v = sl_malloc((size_t)n * sizeof(float));
}

static void hits_free(Hits *h)
{
    sl_free(h->dist);
    for (int k = 0; k < 3; k++) {
        sl_free(h->ph[k]);
        sl_free(h->nh[k]);
    }
    sl_free(h->prim);
    sl_free(h->u);
    sl_free(h->v);
}

/* Batch b of r through the project's ray service into h (at the batch's
 * own offsets). */
static uint64_t ours_batch(const TraceScene *ts, const Rays *r, int b, float bias, int any,
                           const unsigned char *mask, Hits *h)
{
    int f = r->first[b], n = r->first[b + 1] - f;
    VmRayBatch rb = { .n = n, .mask = mask, .org = { r->org[0] + f, r->org[1] + f, r->org[2] + f },
                      .dir = { r->dir[0] + f, r->dir[1] + f, r->dir[2] + f }, .any_hit = any,
                      .point = r->point ? r->point + f : NULL };
    VmRayHits rh = { .dist = h->dist + f, .ph = { h->ph[0] + f, h->ph[1] + f, h->ph[2] + f },
                     .nh = { h->nh[0] + f, h->nh[1] + f, h->nh[2] + f } };
    uint64_t traced = 0;
    if (any) {
        trace_closest_from(ts, &rb, bias, NULL, &rh, NULL, &traced);
    } else {
        TraceHitInfo info = { h->prim + f, h->u + f, h->v + f };
        trace_closest_info(ts, &rb, bias, &rh, &info, &traced);
    }
    return traced;
}

/* Embree's ray for ray i of r: the unit direction and the origin moved by
 * bias along it, as trace_closest_from makes them. */
static void embree_ray(const Rays *r, int i, float bias, RTCRay *ray)
{
    float d[3], raw[3] = { r->dir[0][i], r->dir[1][i], r->dir[2][i] };
    unit(raw, d);
    ray->org_x = r->org[0][i] + bias * d[0];
    ray->org_y = r->org[1][i] + bias * d[1];
    ray->org_z = r->org[2][i] + bias * d[2];
    ray->dir_x = d[0];
    ray->dir_y = d[1];
    ray->dir_z = d[2];
    ray->tnear = 0;
    ray->tfar = INFINITY;
    ray->time = 0;
    ray->mask = UINT32_MAX;
    ray->id = 0;
    ray->flags = 0;
}

static void embree_rayhit(const Rays *r, int i, float bias, RTCRayHit *rh)
{
    embree_ray(r, i, bias, &rh->ray);
    rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

/* Embree's answer for ray: for an AO ray whether it is blocked, for a
 * primary ray the primitive it hits first (-1: none). */
static int embree_answer(RTCScene sc, const RTCRay *ray, const TessTri *tris, int closest)
{
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (!closest) {
        RTCRay q = *ray;
        rtcOccluded1(sc, &ctx, &q);
        return q.tfar < 0;
    }
    RTCRayHit rh;
    rh.ray = *ray;
    rh.hit.geomID = rh.hit.primID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(sc, &ctx, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : (int)tris[rh.hit.primID].prim;
}

/* Whether Embree's answer for ray changes when it is turned by about 1e-5
 * radians one way or another. */
static int embree_edge_case(RTCScene sc, const RTCRay *ray, const TessTri *tris, int closest)
{
    int base = embree_answer(sc, ray, tris, closest);
    static const float turn[4][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 1 } };
    for (int t = 0; t < 4; t++) {
        RTCRay q = *ray;
        q.dir_x += 1e-5f * turn[t][0];
        q.dir_y += 1e-5f * turn[t][1];
        q.dir_z += 1e-5f * turn[t][2];
        if (embree_answer(sc, &q, tris, closest) != base)
            return 1;
    }
    return 0;
}

typedef struct {
    const char *name;
    double ours_ao, e1_ao, em_ao, ours_prim, e1_prim, em_prim;
    double e1_ao_huge, em_ao_huge;         /* Embree's device with "hugepages=1" */
    double ours_aoc_point, ours_aoc_lane;  /* AO rays as closest-hit batches */
    double build_ours, build_embree;
    long ntris, nao, nprim, occluded;
    long ao_differ, ao_edge, prim_differ, prim_edge;
} Result;

static RTCScene embree_scene(RTCDevice dev, const TessTriBuf *tb)
{
    RTCScene sc = rtcNewScene(dev);
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), 3 * (size_t)tb->len);
    unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                           3 * sizeof(unsigned), (size_t)tb->len);
    for (int i = 0; i < tb->len; i++)
        for (int c = 0; c < 3; c++) {
            memcpy(vb + 9 * i + 3 * c, tb->data[i].p[c], 3 * sizeof(float));
            ib[3 * i + c] = (unsigned)(3 * i + c);
        }
    rtcCommitGeometry(g);
    rtcAttachGeometry(sc, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(sc);
    return sc;
}

static int run_scene(const char *name, Scene *s, RTCDevice dev, RTCDevice dev_huge, Result *res)
{
    memset(res, 0, sizeof *res);
    res->name = name;
    char err[256] = "";
    double t0 = now();
    TraceScene *ts = trace_build(s, err, sizeof err);
    res->build_ours = now() - t0;
    if (!ts) {
        fprintf(stderr, "trace_bench: %s: %s\n", name, err);
        return -1;
    }
    float bias = trace_default_bias(ts);

    Mat4 ident = mat4_identity();
    TessTriBuf tb = { 0 };
    tess_scene(s, &ident, &tb, NULL);
    res->ntris = tb.len;
    if ((size_t)tb.len != trace_triangle_count(ts)) {
        fprintf(stderr, "trace_bench: %s: %d triangles against trace_build's %zu\n", name, tb.len,
                trace_triangle_count(ts));
        return -1;
    }
    t0 = now();
    RTCScene sc = embree_scene(dev, &tb);
    res->build_embree = now() - t0;
    RTCScene sc_huge = embree_scene(dev_huge, &tb);

    /* primary rays: the shading points, and the closest-hit comparison */
    Rays pr;
    primary_rays(&pr);
    res->nprim = pr.n;
    Hits ph;
    hits_alloc(&ph, pr.n);
    unsigned char *mask = sl_malloc((size_t)pr.n);
    memset(mask, 1, (size_t)pr.n);
    RTCRayHit *erh = sl_malloc((size_t)pr.n * sizeof *erh);
    RTCRayHit *batch = sl_malloc((size_t)TILE * TILE * sizeof *batch);
    double r_ours[RUNS], r_e1[RUNS], r_em[RUNS], r_e1h[RUNS], r_emh[RUNS];
    for (int run = 0; run < RUNS; run++) {
        t0 = cpu_now();
        for (int rep = 0; rep < PRIMARY_REPS; rep++)
            for (int b = 0; b < pr.nbatch; b++)
                ours_batch(ts, &pr, b, 0, 0, mask, &ph);
        r_ours[run] = PRIMARY_REPS * pr.n / (cpu_now() - t0);
        t0 = cpu_now();
        for (int rep = 0; rep < PRIMARY_REPS; rep++)
            for (int i = 0; i < pr.n; i++) {
                RTCIntersectContext ctx;
                rtcInitIntersectContext(&ctx);
                embree_rayhit(&pr, i, 0, &erh[i]);
                rtcIntersect1(sc, &ctx, &erh[i]);
            }
        r_e1[run] = PRIMARY_REPS * pr.n / (cpu_now() - t0);
        t0 = cpu_now();
        for (int rep = 0; rep < PRIMARY_REPS; rep++)
            for (int b = 0; b < pr.nbatch; b++) {
                int f = pr.first[b], n = pr.first[b + 1] - f;
                for (int i = 0; i < n; i++)
                    embree_rayhit(&pr, f + i, 0, &batch[i]);
                RTCIntersectContext ctx;
                rtcInitIntersectContext(&ctx);
                ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                rtcIntersect1M(sc, &ctx, batch, (unsigned)n, sizeof *batch);
            }
        r_em[run] = PRIMARY_REPS * pr.n / (cpu_now() - t0);
    }
    res->ours_prim = median(r_ours, RUNS);
    res->e1_prim = median(r_e1, RUNS);
    res->em_prim = median(r_em, RUNS);
    for (int i = 0; i < pr.n; i++) {
        int eh = erh[i].hit.geomID != RTC_INVALID_GEOMETRY_ID;
        int oh = ph.dist[i] < 1e20f;
        int same = eh == oh;
        if (same && eh) {
            float te = erh[i].ray.tfar, to = ph.dist[i];
            same = (int32_t)tb.data[erh[i].hit.primID].prim == ph.prim[i] &&
                   fabsf(te - to) <= 1e-4f * te;
        }
        if (!same) {
            res->prim_differ++;
            if (getenv("TRACE_BENCH_VERBOSE"))
                printf("ray %d: ours %g prim %d, embree %g prim %d\n", i, (double)ph.dist[i], ph.prim[i],
                       (double)erh[i].ray.tfar, eh ? (int)tb.data[erh[i].hit.primID].prim : -1);
            RTCRay q;
            embree_ray(&pr, i, 0, &q);
            res->prim_edge += embree_edge_case(sc, &q, tb.data, 1);
        }
    }

    /* the shading points, tile by tile, and their AO rays sample by sample */
    int npts = 0;
    float (*pos)[3] = sl_malloc((size_t)pr.n * sizeof *pos), (*nrm)[3] = sl_malloc((size_t)pr.n * sizeof *nrm);
    int *tile_first = sl_malloc((size_t)(pr.nbatch + 1) * sizeof(int));
    for (int b = 0; b < pr.nbatch; b++) {
        tile_first[b] = npts;
        for (int i = pr.first[b]; i < pr.first[b + 1]; i++) {
            if (!(ph.dist[i] < 1e20f))
                continue;
            float d[3] = { pr.dir[0][i], pr.dir[1][i], pr.dir[2][i] };
            float dn = ph.nh[0][i] * d[0] + ph.nh[1][i] * d[1] + ph.nh[2][i] * d[2];
            for (int k = 0; k < 3; k++) {
                pos[npts][k] = ph.ph[k][i];
                nrm[npts][k] = dn > 0 ? -ph.nh[k][i] : ph.nh[k][i];
            }
            npts++;
        }
    }
    tile_first[pr.nbatch] = npts;
    Rays ao;
    rays_alloc(&ao, npts * AO_SAMPLES, pr.nbatch * AO_SAMPLES);
    ao.point = sl_malloc((size_t)npts * AO_SAMPLES * sizeof(int));
    for (int b = 0; b < pr.nbatch; b++) {
        int tp = tile_first[b + 1] - tile_first[b];
        if (tp == 0)
            continue;
        int spb = VM_RAY_BATCH_MAX / tp < AO_SAMPLES ? VM_RAY_BATCH_MAX / tp : AO_SAMPLES;
        for (int smp = 0; smp < AO_SAMPLES; smp++) {
            for (int p = tile_first[b]; p < tile_first[b + 1]; p++) {
                const float *n = nrm[p];
                float t[3] = { 0, -n[2], n[1] };
                if (fabsf(n[0]) > 0.9f) {
                    t[0] = -n[2];
                    t[1] = 0;
                    t[2] = n[0];
                }
                float tl = sqrtf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
                for (int k = 0; k < 3; k++)
                    t[k] /= tl;
                float bt[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                                n[0] * t[1] - n[1] * t[0] };
                float u1 = rnd(), u2 = rnd();
                float rr = sqrtf(u1), phi = 6.2831853f * u2;
                float a = rr * cosf(phi), c = rr * sinf(phi), z = sqrtf(1 - u1);
                int i = ao.n++;
                for (int k = 0; k < 3; k++) {
                    ao.org[k][i] = pos[p][k];
                    ao.dir[k][i] = a * t[k] + c * bt[k] + z * n[k];
                }
                ao.point[i] = p - tile_first[b];
            }
            if ((smp + 1) % spb == 0 || smp + 1 == AO_SAMPLES)
                ao.first[++ao.nbatch] = ao.n;
        }
    }
    /* drawn sample by sample; handed over, as vm/kernels_gi.c does, point
     * by point and within a point sample by sample: the same rays, ray i
     * of the first order ray perm[i] of the second */
    Rays by_sample = ao;
    rays_alloc(&ao, by_sample.n, by_sample.nbatch);
    ao.point = sl_malloc((size_t)(by_sample.n ? by_sample.n : 1) * sizeof(int));
    int *perm = sl_malloc((size_t)(by_sample.n ? by_sample.n : 1) * sizeof(int));
    int *at = sl_calloc((size_t)TILE * TILE + 1, sizeof(int));
    for (int b = 0; b < by_sample.nbatch; b++) {
        int f = by_sample.first[b], e = by_sample.first[b + 1];
        memset(at, 0, ((size_t)TILE * TILE + 1) * sizeof(int));
        for (int i = f; i < e; i++)
            at[by_sample.point[i] + 1]++;
        for (int p = 0; p < TILE * TILE; p++)
            at[p + 1] += at[p];
        for (int i = f; i < e; i++) {
            int j = f + at[by_sample.point[i]]++;
            perm[i] = j;
            for (int k = 0; k < 3; k++) {
                ao.org[k][j] = by_sample.org[k][i];
                ao.dir[k][j] = by_sample.dir[k][i];
            }
            ao.point[j] = by_sample.point[i];
        }
        ao.first[b + 1] = e;
    }
    ao.n = by_sample.n;
    ao.nbatch = by_sample.nbatch;
    sl_free(at);
    res->nao = ao.n;
    Hits ah;
    hits_alloc(&ah, ao.n);
    unsigned char *amask = sl_malloc((size_t)TILE * TILE * AO_SAMPLES);
    memset(amask, 1, (size_t)TILE * TILE * AO_SAMPLES);
    char *eocc = sl_malloc((size_t)ao.n), *eocc_m = sl_malloc((size_t)ao.n);
    char *eocc_h = sl_malloc((size_t)ao.n), *eocc_hm = sl_malloc((size_t)ao.n);
    RTCRay *rb = sl_malloc((size_t)TILE * TILE * AO_SAMPLES * sizeof *rb);
    for (int run = 0; run < RUNS; run++) {
        t0 = cpu_now();
        for (int b = 0; b < ao.nbatch; b++)
            ours_batch(ts, &ao, b, bias, 1, amask, &ah);
        r_ours[run] = ao.n / (cpu_now() - t0);
        for (int huge = 0; huge < 2; huge++) {
            RTCScene e = huge ? sc_huge : sc;
            char *one = huge ? eocc_h : eocc, *stream = huge ? eocc_hm : eocc_m;
            t0 = cpu_now();
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            for (int i = 0; i < ao.n; i++) {
                RTCRay ray;
                embree_ray(&ao, i, bias, &ray);
                rtcOccluded1(e, &ctx, &ray);
                one[i] = ray.tfar < 0;
            }
            (huge ? r_e1h : r_e1)[run] = ao.n / (cpu_now() - t0);
            t0 = cpu_now();
            for (int b = 0; b < ao.nbatch; b++) {
                int f = ao.first[b], n = ao.first[b + 1] - f;
                for (int i = 0; i < n; i++)
                    embree_ray(&ao, f + i, bias, &rb[i]);
                rtcOccluded1M(e, &ctx, rb, (unsigned)n, sizeof *rb);
                for (int i = 0; i < n; i++)
                    stream[f + i] = rb[i].tfar < 0;
            }
            (huge ? r_emh : r_em)[run] = ao.n / (cpu_now() - t0);
        }
    }
    res->ours_ao = median(r_ours, RUNS);
    res->e1_ao = median(r_e1, RUNS);
    res->em_ao = median(r_em, RUNS);
    res->e1_ao_huge = median(r_e1h, RUNS);
    res->em_ao_huge = median(r_emh, RUNS);
    /* the same rays as closest-hit batches, as occlusion() with "maxdist"
     * hands them over: point by point, naming their points, and for
     * comparison sample by sample, naming none (traced in that order) */
    Rays lane_order = by_sample;
    lane_order.point = NULL;
    Hits ch;
    hits_alloc(&ch, ao.n);
    for (int run = 0; run < RUNS; run++) {
        for (int by_point = 1; by_point >= 0; by_point--) {
            const Rays *r = by_point ? &ao : &lane_order;
            t0 = cpu_now();
            for (int b = 0; b < r->nbatch; b++) {
                int f = r->first[b], n = r->first[b + 1] - f;
                VmRayBatch rb2 = { .n = n, .mask = amask,
                                   .org = { r->org[0] + f, r->org[1] + f, r->org[2] + f },
                                   .dir = { r->dir[0] + f, r->dir[1] + f, r->dir[2] + f },
                                   .point = r->point ? r->point + f : NULL };
                VmRayHits rh = { .dist = ch.dist + f, .ph = { ch.ph[0] + f, ch.ph[1] + f, ch.ph[2] + f },
                                 .nh = { ch.nh[0] + f, ch.nh[1] + f, ch.nh[2] + f } };
                trace_closest_from(ts, &rb2, bias, NULL, &rh, NULL, NULL);
            }
            (by_point ? r_ours : r_e1)[run] = ao.n / (cpu_now() - t0);
            for (int i = 0; i < ao.n; i++)
                if ((ch.dist[i] < 1e20f) != eocc[by_point ? i : perm[i]]) {
                    res->ao_differ++;
                    RTCRay q;
                    embree_ray(r, i, bias, &q);
                    res->ao_edge += embree_edge_case(sc, &q, tb.data, 0);
                }
        }
    }
    res->ours_aoc_point = median(r_ours, RUNS);
    res->ours_aoc_lane = median(r_e1, RUNS);
    hits_free(&ch);
    for (int i = 0; i < ao.n; i++) {
        int oh = ah.dist[i] < 1e20f;
        res->occluded += oh;
        if (oh != eocc[i] || oh != eocc_m[i] || oh != eocc_h[i] || oh != eocc_hm[i]) {
            res->ao_differ++;
            RTCRay q;
            embree_ray(&ao, i, bias, &q);
            res->ao_edge += embree_edge_case(sc, &q, tb.data, 0);
        }
    }

    sl_free(rb);
    sl_free(eocc);
    sl_free(eocc_m);
    sl_free(eocc_h);
    sl_free(eocc_hm);
    sl_free(amask);
    hits_free(&ah);
    rays_free(&ao);
    rays_free(&by_sample);
    sl_free(perm);
    sl_free(tile_first);
    sl_free(pos);
    sl_free(nrm);
    sl_free(batch);
    sl_free(erh);
    sl_free(mask);
    hits_free(&ph);
    rays_free(&pr);
    rtcReleaseScene(sc);
    rtcReleaseScene(sc_huge);
    SL_BUF_FREE(tb);
    trace_free(ts);
    return 0;
}

static void report(const Result *r)
{
    printf("%s: %ld triangles; build: ours %.0f ms (trace_build, with tessellation), embree %.0f ms\n",
           r->name, r->ntris, 1e3 * r->build_ours, 1e3 * r->build_embree);
    printf("  ao any-hit (%ld rays, %.1f%% occluded): ours %.2f  rtcOccluded1 %.2f  "
           "rtcOccluded1M %.2f M rays/s\n", r->nao, 100.0 * (double)r->occluded / (double)r->nao,
           r->ours_ao / 1e6, r->e1_ao / 1e6, r->em_ao / 1e6);
    double best_huge = r->e1_ao_huge > r->em_ao_huge ? r->e1_ao_huge : r->em_ao_huge;
    printf("  ao any-hit, embree with hugepages=1: rtcOccluded1 %.2f  rtcOccluded1M %.2f M rays/s, "
           "ours/embree %.2f\n", r->e1_ao_huge / 1e6, r->em_ao_huge / 1e6, r->ours_ao / best_huge);
    printf("  ao as closest-hit (occlusion() with maxdist): ours %.2f by point, %.2f sample by sample "
           "M rays/s\n", r->ours_aoc_point / 1e6, r->ours_aoc_lane / 1e6);
    printf("  primary closest-hit (%ld rays): ours %.2f  rtcIntersect1 %.2f  rtcIntersect1M %.2f M rays/s\n",
           r->nprim, r->ours_prim / 1e6, r->e1_prim / 1e6, r->em_prim / 1e6);
    printf("  answers: ao %ld differ (%ld at edges), primary %ld differ (%ld at edges)\n",
           r->ao_differ, r->ao_edge, r->prim_differ, r->prim_edge);
    double best = r->e1_ao > r->em_ao ? r->e1_ao : r->em_ao;
    double bestp = r->e1_prim > r->em_prim ? r->e1_prim : r->em_prim;
    printf("  ours/embree: ao-anyhit %.2f, primary closest-hit %.2f\n", r->ours_ao / best,
           r->ours_prim / bestp);
}

int main(int argc, char **argv)
{
    int only = argc > 1 ? atoi(argv[1]) : -1;   /* 0 or 1: that scene alone */
    RTCDevice dev = rtcNewDevice("threads=1");
    RTCDevice dev_huge = rtcNewDevice("threads=1,hugepages=1");
    if (!dev || !dev_huge) {
        fprintf(stderr, "trace_bench: embree: no device\n");
        return 1;
    }
    Attributes attr;
    memset(&attr, 0, sizeof attr);
    attr.visible_trace = 1;
    attr.trace_bias = -1;
    Result res[2];
    static const char *names[2] = { "spheres and boxes", "terrain" };
    double worst = INFINITY;
    int unexplained = 0;
    for (int k = 0; k < 2; k++) {
        if (only >= 0 && k != only)
            continue;
        Scene s;
        scene_init(&s);
        if (k == 0)
            spheres_and_boxes(&s, &attr);
        else
            terrain(&s, &attr);
        int rc = run_scene(names[k], &s, dev, dev_huge, &res[k]);
        scene_free(&s);
        if (rc < 0)
            return 1;
        report(&res[k]);
        fflush(stdout);
        unexplained += (int)(res[k].ao_differ - res[k].ao_edge + res[k].prim_differ - res[k].prim_edge);
        double best = res[k].e1_ao > res[k].em_ao ? res[k].e1_ao : res[k].em_ao;
        double r = res[k].ours_ao / best;
        worst = r < worst ? r : worst;
    }
    rtcReleaseDevice(dev);
    rtcReleaseDevice(dev_huge);
    if (unexplained) {
        printf("%d answers differ away from any edge\n", unexplained);
        return 1;
    }
    printf("ours/embree ao-anyhit 1 thread: %.2f\n", worst);
    return 0;
}
