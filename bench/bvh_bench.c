/* bvh_bench.c: BVH traversal against brute force on an ambient-occlusion
 * workload, in one process.
 *
 * The scene is ten finely tessellated spheres resting on a ground patch
 * (about 100k triangles). A pinhole grid of primary rays finds the shading
 * points, in raster order as a bucket would shade them; each point then
 * casts 16 cosine-distributed rays over its hemisphere, traced point by
 * point. Reported: the build time, trace_closest's closest-hit rate (the
 * path the renderer uses), an any-hit (occlusion) rate through bvh_any, and
 * a brute-force closest-hit rate over the rays of points spread evenly over
 * the workload, with the ratio of the BVH's rate on those same rays to brute
 * force's, both with the same triangle test.
 * Rates are medians of several runs. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../base/base.h"
#include "../render/bvh.h"
#include "../render/scene.h"
#include "../render/tess.h"
#include "../render/trace.h"
#include "bench_clock.h"

enum { RES = 96, AO_RAYS = 16, BATCH_POINTS = 16, RUNS = 5, BRUTE_RAYS = 384 };

typedef struct {
    int n;
    float *org[3], *dir[3];
} Rays;

static void rays_alloc(Rays *r, int n)
{
    r->n = n;
    for (int k = 0; k < 3; k++) {
        r->org[k] = sl_malloc((size_t)n * sizeof(float));
        r->dir[k] = sl_malloc((size_t)n * sizeof(float));
    }
}

static void rays_free(Rays *r)
{
    for (int k = 0; k < 3; k++) {
        sl_free(r->org[k]);
        sl_free(r->dir[k]);
    }
}

static Mat4 translation(float x, float y, float z)
{
    Mat4 m = mat4_identity();
    m.m[3][0] = x;
    m.m[3][1] = y;
    m.m[3][2] = z;
    return m;
}

static void build_scene(Scene *s, Attributes *attr)
{
    scene_init(s);
    memset(attr, 0, sizeof *attr);
    attr->visible_trace = 1;
    attr->trace_bias = -1;
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    p.attr = attr;
    p.obj_to_camera = mat4_identity();
    const float ground[4][3] = { { -12, 0, -12 }, { 12, 0, -12 }, { -12, 0, 12 }, { 12, 0, 12 } };
    memcpy(p.u.patch.P, ground, sizeof ground);
    SL_PUSH(s->prims, p);
    for (int i = 0; i < 10; i++) {
        float r = 0.8f + 0.25f * (float)(i % 4);
        memset(&p, 0, sizeof p);
        p.type = PRIM_SPHERE;
        p.id = (uint32_t)i + 1;
        p.attr = attr;
        p.obj_to_camera = translation(-8 + 4.0f * (float)(i % 5), r, -2 + 5.0f * (float)(i / 5));
        p.u.sphere.radius = r;
        p.u.sphere.zmin = -r;
        p.u.sphere.zmax = r;
        p.u.sphere.thetamax = 360;
        SL_PUSH(s->prims, p);
    }
}

/* Primary rays over a RES x RES raster, hit points and normals out. */
static int shading_points(const TraceScene *ts, float (*pos)[3], float (*nrm)[3])
{
    int n = RES * RES, count = 0;
    Rays r;
    rays_alloc(&r, n);
    unsigned char *mask = sl_malloc((size_t)n);
    memset(mask, 1, (size_t)n);
    for (int y = 0; y < RES; y++)
        for (int x = 0; x < RES; x++) {
            int i = y * RES + x;
            r.org[0][i] = 0;
            r.org[1][i] = 7;
            r.org[2][i] = -16;
            r.dir[0][i] = ((float)x + 0.5f) / RES - 0.5f;
            r.dir[1][i] = -0.2f - 0.6f * ((float)y + 0.5f) / RES;
            r.dir[2][i] = 1;
        }
    float *dist = sl_malloc((size_t)n * sizeof(float)), *ph[3], *nh[3];
    for (int k = 0; k < 3; k++) {
        ph[k] = sl_malloc((size_t)n * sizeof(float));
        nh[k] = sl_malloc((size_t)n * sizeof(float));
    }
    VmRayBatch b = { .n = n, .mask = mask, .org = { r.org[0], r.org[1], r.org[2] }, .dir = { r.dir[0], r.dir[1], r.dir[2] } };
    VmRayHits h = { .dist = dist, .ph = { ph[0], ph[1], ph[2] }, .nh = { nh[0], nh[1], nh[2] } };
    uint64_t nr = 0;
    trace_closest(ts, &b, 0, &h, &nr);
    for (int i = 0; i < n; i++) {
        if (dist[i] == VM_RAY_MISS)
            continue;
        float d[3] = { r.dir[0][i], r.dir[1][i], r.dir[2][i] };
        float flip = nh[0][i] * d[0] + nh[1][i] * d[1] + nh[2][i] * d[2] > 0 ? -1.0f : 1.0f;
        for (int k = 0; k < 3; k++) {
            pos[count][k] = ph[k][i];
            nrm[count][k] = flip * nh[k][i];
        }
        count++;
    }
    for (int k = 0; k < 3; k++) {
        sl_free(ph[k]);
        sl_free(nh[k]);
    }
    sl_free(dist);
    sl_free(mask);
    rays_free(&r);
    return count;
}

/* AO_RAYS cosine-distributed directions per point, point by point. */
static void ao_rays(Rays *r, const float (*pos)[3], const float (*nrm)[3], int npts)
{
    uint64_t seed = 12345;
    for (int p = 0; p < npts; p++) {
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
        float bt[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0] };
        for (int j = 0; j < AO_RAYS; j++) {
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            float u1 = (float)(seed >> 40) / 16777216.0f;
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            float u2 = (float)(seed >> 40) / 16777216.0f;
            float rr = sqrtf(u1), phi = 6.2831853f * u2;
            float a = rr * cosf(phi), b = rr * sinf(phi), c = sqrtf(1 - u1);
            int i = p * AO_RAYS + j;
            for (int k = 0; k < 3; k++) {
                r->org[k][i] = pos[p][k];
                r->dir[k][i] = a * t[k] + b * bt[k] + c * n[k];
            }
        }
    }
}

/* The bench's own triangle test (Moller-Trumbore, float), shared by the
 * BVH leaf and brute force so their ratio compares traversal alone. */
typedef struct {
    const TessTri *tris;
    uint32_t hit;
} Ctx;

static float tri_t(const TessTri *tri, const BvhRay *ray)
{
    float e1[3], e2[3], s[3], p[3], q[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = tri->p[1][k] - tri->p[0][k];
        e2[k] = tri->p[2][k] - tri->p[0][k];
        s[k] = ray->org[k] - tri->p[0][k];
    }
    const float *d = ray->dir;
    p[0] = d[1] * e2[2] - d[2] * e2[1];
    p[1] = d[2] * e2[0] - d[0] * e2[2];
    p[2] = d[0] * e2[1] - d[1] * e2[0];
    float det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (det == 0)
        return -1;
    float inv = 1 / det;
    float u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) * inv;
    if (u < 0 || u > 1)
        return -1;
    q[0] = s[1] * e1[2] - s[2] * e1[1];
    q[1] = s[2] * e1[0] - s[0] * e1[2];
    q[2] = s[0] * e1[1] - s[1] * e1[0];
    float v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) * inv;
    if (v < 0 || u + v > 1)
        return -1;
    float t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) * inv;
    return t > ray->tmin && t <= ray->tmax ? t : -1;
}

static int leaf_closest(void *vctx, BvhRay *ray, uint32_t first, uint32_t count)
{
    Ctx *c = vctx;
    int hit = 0;
    for (uint32_t i = first; i < first + count; i++) {
        float t = tri_t(&c->tris[i], ray);
        if (t >= 0) {
            ray->tmax = t;
            c->hit = i;
            hit = 1;
        }
    }
    return hit;
}

static int leaf_any(void *vctx, BvhRay *ray, uint32_t first, uint32_t count)
{
    Ctx *c = vctx;
    for (uint32_t i = first; i < first + count; i++)
        if (tri_t(&c->tris[i], ray) >= 0)
            return 1;
    return 0;
}

static void make_ray(const Rays *r, int i, float bias, BvhRay *ray)
{
    float d[3] = { r->dir[0][i], r->dir[1][i], r->dir[2][i] };
    float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++) {
        ray->dir[k] = d[k] / len;
        ray->org[k] = r->org[k][i] + bias * ray->dir[k];
    }
    ray->tmin = 0;
    ray->tmax = INFINITY;
}

int main(void)
{
    Scene s;
    Attributes attr;
    build_scene(&s, &attr);
    char err[256] = "";
    double t0 = now();
    TraceScene *ts = trace_build(&s, err, sizeof err);
    double build_ms = 1e3 * (now() - t0);
    if (!ts) {
        fprintf(stderr, "bvh_bench: %s\n", err);
        return 1;
    }
    float bias = trace_default_bias(ts);
    printf("scene: %zu triangles, trace_build %.1f ms, bias %g\n", trace_triangle_count(ts),
           build_ms, (double)bias);

    float (*pos)[3] = sl_malloc(RES * RES * sizeof *pos), (*nrm)[3] = sl_malloc(RES * RES * sizeof *nrm);
    int npts = shading_points(ts, pos, nrm);
    int nrays = npts * AO_RAYS;
    Rays r;
    rays_alloc(&r, nrays);
    ao_rays(&r, (const float (*)[3])pos, (const float (*)[3])nrm, npts);
    printf("workload: %d points x %d AO rays = %d rays\n", npts, AO_RAYS, nrays);

    /* trace_closest, batches of BATCH_POINTS points as a grid issues them */
    int lanes = BATCH_POINTS * AO_RAYS;
    unsigned char mask[BATCH_POINTS * AO_RAYS];
    memset(mask, 1, sizeof mask);
    float *dist = sl_malloc((size_t)lanes * sizeof(float)), *ph[3], *nh[3];
    for (int k = 0; k < 3; k++) {
        ph[k] = sl_malloc((size_t)lanes * sizeof(float));
        nh[k] = sl_malloc((size_t)lanes * sizeof(float));
    }
    double rate_closest[RUNS], rate_any[RUNS];
    long occluded = 0;
    for (int run = 0; run < RUNS; run++) {
        uint64_t traced = 0;
        t0 = now();
        for (int first = 0; first < nrays; first += lanes) {
            int n = nrays - first < lanes ? nrays - first : lanes;
            VmRayBatch b = { .n = n, .mask = mask, .org = { r.org[0] + first, r.org[1] + first, r.org[2] + first },
                             .dir = { r.dir[0] + first, r.dir[1] + first, r.dir[2] + first } };
            VmRayHits h = { .dist = dist, .ph = { ph[0], ph[1], ph[2] }, .nh = { nh[0], nh[1], nh[2] } };
            trace_closest(ts, &b, bias, &h, &traced);
        }
        rate_closest[run] = (double)traced / (now() - t0);
    }

    /* any hit through the BVH directly, with the bench's triangle test */
    TessTriBuf tb = { 0 };
    Mat4 c2w;
    mat4_invert(s.opt.world_to_camera, &c2w);
    tess_scene(&s, &c2w, &tb, NULL);
    int ntri = tb.len;
    BvhBox *box = sl_malloc((size_t)ntri * sizeof *box);
    float (*centre)[3] = sl_malloc((size_t)ntri * sizeof *centre);
    for (int i = 0; i < ntri; i++)
        for (int a = 0; a < 3; a++) {
            const float (*p)[3] = tb.data[i].p;
            float lo = p[0][a] < p[1][a] ? p[0][a] : p[1][a], hi = p[0][a] > p[1][a] ? p[0][a] : p[1][a];
            lo = p[2][a] < lo ? p[2][a] : lo;
            hi = p[2][a] > hi ? p[2][a] : hi;
            box[i].lo[a] = lo;
            box[i].hi[a] = hi;
            centre[i][a] = 0.5f * (lo + hi);
        }
    Bvh bvh;
    bvh_build(&bvh, box, (const float (*)[3])centre, ntri, NULL);
    TessTri *ordered = sl_malloc((size_t)ntri * sizeof *ordered);
    for (int i = 0; i < ntri; i++)
        ordered[i] = tb.data[bvh.prims[i]];
    printf("bvh: %d nodes, depth %d\n", bvh.nnodes, bvh.depth);
    for (int run = 0; run < RUNS; run++) {
        occluded = 0;
        t0 = now();
        for (int i = 0; i < nrays; i++) {
            BvhRay ray;
            make_ray(&r, i, bias, &ray);
            Ctx c = { ordered, 0 };
            occluded += bvh_any(&bvh, &ray, leaf_any, &c);
        }
        rate_any[run] = (double)nrays / (now() - t0);
    }

    /* brute force against the BVH on the rays of points spread evenly over
     * the workload */
    int nb_pts = BRUTE_RAYS / AO_RAYS < npts ? BRUTE_RAYS / AO_RAYS : npts;
    int nb = nb_pts * AO_RAYS;
    Rays sub;
    rays_alloc(&sub, nb);
    for (int p = 0; p < nb_pts; p++)
        for (int j = 0; j < AO_RAYS; j++)
            for (int k = 0; k < 3; k++) {
                int from = (int)((long)p * npts / nb_pts) * AO_RAYS + j;
                sub.org[k][p * AO_RAYS + j] = r.org[k][from];
                sub.dir[k][p * AO_RAYS + j] = r.dir[k][from];
            }
    int mismatches = 0;
    double tb0 = now();
    float *brute_t = sl_malloc((size_t)nb * sizeof(float));
    for (int i = 0; i < nb; i++) {
        BvhRay ray;
        make_ray(&sub, i, bias, &ray);
        for (int j = 0; j < ntri; j++) {
            float t = tri_t(&ordered[j], &ray);
            if (t >= 0)
                ray.tmax = t;
        }
        brute_t[i] = ray.tmax;
    }
    double brute_rate = nb / (now() - tb0);
    double bvh_rates[RUNS];
    for (int run = 0; run < RUNS; run++) {
        t0 = now();
        for (int rep = 0; rep < 20; rep++)
            for (int i = 0; i < nb; i++) {
                BvhRay ray;
                make_ray(&sub, i, bias, &ray);
                Ctx c = { ordered, 0 };
                bvh_closest(&bvh, &ray, leaf_closest, &c);
                if (rep == 0 && run == 0 && ray.tmax != brute_t[i])
                    mismatches++;
            }
        bvh_rates[run] = 20.0 * nb / (now() - t0);
    }
    double bvh_rate = median(bvh_rates, RUNS);

    printf("trace_closest (closest hit, %d AO rays per point): %.2f M rays/s\n", AO_RAYS,
           median(rate_closest, RUNS) / 1e6);
    printf("bvh_any (occlusion, %.1f%% occluded): %.2f M rays/s\n",
           100.0 * (double)occluded / nrays, median(rate_any, RUNS) / 1e6);
    printf("brute force closest hit: %.0f rays/s over %d rays of %d points (%d differ from the bvh)\n",
           brute_rate, nb, nb_pts, mismatches);
    printf("bvh closest hit, same rays: %.2f M rays/s\n", bvh_rate / 1e6);
    printf("bvh/brute ratio: %.0f\n", bvh_rate / brute_rate);

    sl_free(brute_t);
    rays_free(&sub);
    sl_free(ordered);
    bvh_free(&bvh);
    sl_free(box);
    sl_free(centre);
    SL_BUF_FREE(tb);
    for (int k = 0; k < 3; k++) {
        sl_free(ph[k]);
        sl_free(nh[k]);
    }
    sl_free(dist);
    rays_free(&r);
    sl_free(pos);
    sl_free(nrm);
    trace_free(ts);
    scene_free(&s);
    return 0;
}
