/* test_trace.c: the ray services of trace.h on small scenes built by hand.
 *
 * Matrices are written out as numbers here (row vectors, p' = p * M) so the
 * expected hit points do not depend on the matrix helpers under test. Each
 * test traces a batch through trace_closest exactly as the VM's rayhittest
 * would, in camera space. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "../../base/base.h"
#include "../../render/scene.h"
#include "../../render/tess.h"
#include "../../render/trace.h"
#include "../../render/tribvh.h"
#include "check.h"

enum { MAXN = 64 };

typedef struct {
    unsigned char mask[MAXN];
    float org[3][MAXN], dir[3][MAXN];
    float dist[MAXN], ph[3][MAXN], nh[3][MAXN];
    int n;
} Batch;

static Mat4 identity(void)
{
    Mat4 m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 4; i++)
        m.m[i][i] = 1;
    return m;
}

static Mat4 translation(float x, float y, float z)
{
    Mat4 m = identity();
    m.m[3][0] = x;
    m.m[3][1] = y;
    m.m[3][2] = z;
    return m;
}

static Attributes visible = { .visible_trace = 1, .visible_camera = 1, .trace_bias = -1 };
static Attributes hidden = { .visible_trace = 0, .visible_camera = 1, .trace_bias = -1,
                              .transmission = TRANSMIT_TRANSPARENT };

static void add_sphere(Scene *s, const Attributes *attr, Mat4 obj_to_camera, float r,
                       float zmin, float zmax, float thetamax)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_SPHERE;
    p.id = (uint32_t)s->prims.len;
    p.attr = attr;
    p.obj_to_camera = obj_to_camera;
    p.u.sphere.radius = r;
    p.u.sphere.zmin = zmin;
    p.u.sphere.zmax = zmax;
    p.u.sphere.thetamax = thetamax;
    SL_PUSH(s->prims, p);
}

static void add_patch(Scene *s, const Attributes *attr, Mat4 obj_to_camera, const float P[4][3])
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    p.id = (uint32_t)s->prims.len;
    p.attr = attr;
    p.obj_to_camera = obj_to_camera;
    memcpy(p.u.patch.P, P, sizeof p.u.patch.P);
    SL_PUSH(s->prims, p);
}

/* A y = 0 ground square of half-size 10, in camera space. */
static void add_ground(Scene *s, const Attributes *attr)
{
    const float P[4][3] = { { -10, 0, -10 }, { 10, 0, -10 }, { -10, 0, 10 }, { 10, 0, 10 } };
    add_patch(s, attr, identity(), P);
}

static void batch_init(Batch *b)
{
    memset(b, 0, sizeof *b);
    for (int i = 0; i < MAXN; i++)
        b->dist[i] = -7;
}

static int batch_add(Batch *b, float ox, float oy, float oz, float dx, float dy, float dz)
{
    int i = b->n++;
    b->mask[i] = 1;
    b->org[0][i] = ox;
    b->org[1][i] = oy;
    b->org[2][i] = oz;
    b->dir[0][i] = dx;
    b->dir[1][i] = dy;
    b->dir[2][i] = dz;
    return i;
}

static uint64_t batch_trace(const TraceScene *ts, Batch *b, float bias)
{
    VmRayBatch rays = { .n = b->n, .mask = b->mask, .org = { b->org[0], b->org[1], b->org[2] },
                        .dir = { b->dir[0], b->dir[1], b->dir[2] } };
    VmRayHits hits = { b->dist, { b->ph[0], b->ph[1], b->ph[2] }, { b->nh[0], b->nh[1], b->nh[2] }, { 0 } };
    uint64_t n = 0;
    trace_closest(ts, &rays, bias, &hits, &n);
    return n;
}

static TraceScene *build(const Scene *s)
{
    char err[256] = "";
    TraceScene *ts = trace_build(s, err, sizeof err);
    if (!ts)
        printf("  trace_build: %s\n", err);
    return ts;
}

/* A unit sphere at distance D: rays aimed at its centre from several
 * places hit at D - 1 (the tessellation lies at most 1e-3 inside), with the
 * normal facing back along the ray and the hit point on the ray. */
TEST(sphere_hit_at_distance)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, translation(0, 0, 5), 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    CHECK(ts != NULL);
    CHECK(trace_triangle_count(ts) > 5000 && trace_triangle_count(ts) < 20000);
    Batch b;
    batch_init(&b);
    float from[][3] = { { 0, 0, 0 }, { 0, 0, 10 }, { 3, 0, 5 }, { 0, -4, 5 }, { 2, 1, 1 }, { -1, 3, 8 } };
    int nf = (int)(sizeof from / sizeof from[0]);
    for (int i = 0; i < nf; i++)
        batch_add(&b, from[i][0], from[i][1], from[i][2], 0 - from[i][0], 0 - from[i][1],
                  5 - from[i][2]);
    batch_trace(ts, &b, 0);
    for (int i = 0; i < nf; i++) {
        float d[3] = { 0 - from[i][0], 0 - from[i][1], 5 - from[i][2] };
        float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        CHECK(b.dist[i] >= len - 1 - 1e-5f && b.dist[i] <= len - 1 + 1.1e-3f);
        float dot = 0, nlen = 0;
        for (int k = 0; k < 3; k++) {
            CHECK_NEAR(b.ph[k][i], from[i][k] + b.dist[i] * d[k] / len, 1e-4);
            dot += b.nh[k][i] * d[k] / len;
            nlen += b.nh[k][i] * b.nh[k][i];
        }
        CHECK_NEAR(nlen, 1, 1e-5);
        CHECK(dot < -0.99f);
    }
    trace_free(ts);
    scene_free(&s);
}

/* A miss reports VM_RAY_MISS with Ph = org and Nh = 0; masked-off lanes
 * are not written; *nrays grows by the rays traced. */
TEST(miss_and_mask)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, translation(0, 0, 5), 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, 0, 0, 0, 0, -1);
    batch_add(&b, 0, 0, 0, 0, 0, 1);
    b.mask[1] = 0;
    batch_add(&b, 1, 2, 3, 0, 1, 0);
    uint64_t n = batch_trace(ts, &b, 0);
    CHECK(n == 2);
    CHECK(b.dist[0] == VM_RAY_MISS && b.dist[2] == VM_RAY_MISS);
    CHECK(b.dist[1] == -7);
    CHECK(b.ph[0][2] == 1 && b.ph[1][2] == 2 && b.ph[2][2] == 3);
    CHECK(b.nh[0][2] == 0 && b.nh[1][2] == 0 && b.nh[2][2] == 0);
    trace_free(ts);
    scene_free(&s);
}

/* Zero-length, NaN and infinite inputs are misses, not crashes. */
TEST(bad_rays_miss)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, translation(0, 0, 5), 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, 0, 0, 0, 0, 0);
    batch_add(&b, NAN, 0, 0, 0, 0, 1);
    batch_add(&b, 0, 0, 0, NAN, 0, 1);
    batch_add(&b, 0, 0, 0, 0, INFINITY, 1);
    batch_add(&b, 0, 0, -INFINITY, 0, 0, 1);
    batch_add(&b, 0, 0, 0, 0, NAN, 1);
    batch_add(&b, 0, 0, 0, 0, 0, 1e-30f);
    batch_add(&b, 0, 0, 0, 0, 0, 3e38f);
    batch_add(&b, 0, 0, -3e38f, 0, 0, 3e38f);
    batch_trace(ts, &b, NAN);
    for (int i = 0; i < 6; i++)
        CHECK(b.dist[i] == VM_RAY_MISS);
    CHECK_NEAR(b.dist[6], 4, 1.1e-3);
    CHECK_NEAR(b.dist[7], 4, 1.1e-3);
    CHECK(b.dist[8] == VM_RAY_MISS || isfinite(b.dist[8]));
    trace_free(ts);
    scene_free(&s);
}

/* On a flat ground patch: rays leaving the surface upward (from above it,
 * or from a point on it with a bias) miss, and so does one leaving a point
 * on it downward; a ray from above going down hits at its height. */
TEST(ground_patch_no_self_hit)
{
    Scene s;
    scene_init(&s);
    add_ground(&s, &visible);
    TraceScene *ts = build(&s);
    CHECK(trace_triangle_count(ts) == 2);
    float bias = trace_default_bias(ts);
    CHECK_NEAR(bias, 1e-4 * sqrt(800.0), 1e-7);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0.3f, 1, 0.2f, 0, 1, 0);
    batch_add(&b, 0.3f, 0, 0.2f, 0, 1, 0);
    batch_add(&b, 0.3f, 0, 0.2f, 0.5f, 1, -0.3f);
    batch_add(&b, 0.3f, 0, 0.2f, 0, -1, 0);
    batch_add(&b, 0, 0, 0, 0, 1, 0);
    int down = batch_add(&b, 0.3f, 2, 0.2f, 0, -1, 0);
    batch_trace(ts, &b, bias);
    for (int i = 0; i < down; i++)
        CHECK(b.dist[i] == VM_RAY_MISS);
    CHECK_NEAR(b.dist[down], 2, 1e-5);
    CHECK_NEAR(b.ph[1][down], 0, 1e-5);
    CHECK_NEAR(fabs(b.nh[1][down]), 1, 1e-6);
    trace_free(ts);
    scene_free(&s);
}

/* From points on a sphere's true surface, rays over the outward hemisphere
 * with the default bias never hit the sphere itself: the tessellation lies
 * inside it. */
TEST(sphere_surface_no_self_hit)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, translation(0, 0, 5), 1, -1, 1, 360);
    add_ground(&s, &hidden);
    TraceScene *ts = build(&s);
    float bias = trace_default_bias(ts);
    uint64_t seed = 7;
    int hits = 0;
    for (int rep = 0; rep < 20; rep++) {
        Batch b;
        batch_init(&b);
        for (int i = 0; i < MAXN; i++) {
            float p[3], d[3];
            for (int k = 0; k < 3; k++) {
                seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                p[k] = (float)((seed >> 40) & 0xffff) / 32768.0f - 1;
                seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                d[k] = (float)((seed >> 40) & 0xffff) / 32768.0f - 1;
            }
            float len = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            for (int k = 0; k < 3; k++)
                p[k] /= len;
            float dn = d[0] * p[0] + d[1] * p[1] + d[2] * p[2];
            if (dn < 0)
                for (int k = 0; k < 3; k++)
                    d[k] -= 2 * dn * p[k];
            batch_add(&b, p[0], p[1], p[2] + 5, d[0], d[1], d[2]);
        }
        batch_trace(ts, &b, bias);
        for (int i = 0; i < MAXN; i++)
            hits += b.dist[i] != VM_RAY_MISS;
    }
    CHECK(hits == 0);
    trace_free(ts);
    scene_free(&s);
}

/* world_to_camera rotates (world x -> camera -z, z -> x) and translates by
 * (1, 2, 3): a unit sphere at world (5, 0, 0) is at camera (1, 2, -2). A ray
 * from the world origin along world +x hits world (4, 0, 0) = camera
 * (1, 2, -1), normal world -x = camera +z. */
TEST(camera_world_round_trip)
{
    Scene s;
    scene_init(&s);
    Mat4 w2c = { { { 0, 0, -1, 0 }, { 0, 1, 0, 0 }, { 1, 0, 0, 0 }, { 1, 2, 3, 1 } } };
    Mat4 o2c = w2c;
    o2c.m[3][0] = 1;
    o2c.m[3][1] = 2;
    o2c.m[3][2] = -2;
    s.opt.world_to_camera = w2c;
    add_sphere(&s, &visible, o2c, 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    Batch b;
    batch_init(&b);
    batch_add(&b, 1, 2, 3, 0, 0, -2);
    batch_trace(ts, &b, 0);
    CHECK(b.dist[0] >= 4 - 1e-5f && b.dist[0] <= 4 + 1.1e-3f);
    CHECK_NEAR(b.ph[0][0], 1, 1e-4);
    CHECK_NEAR(b.ph[1][0], 2, 1e-4);
    CHECK_NEAR(b.ph[2][0], -1, 1.1e-3);
    CHECK_NEAR(b.nh[0][0], 0, 0.05);
    CHECK_NEAR(b.nh[1][0], 0, 0.05);
    CHECK_NEAR(b.nh[2][0], 1, 1e-3);
    /* The bias moves the origin along the camera-space direction, and the
     * distance is still measured from the un-offset origin. */
    batch_trace(ts, &b, 0.5f);
    CHECK(b.dist[0] >= 4 - 1e-5f && b.dist[0] <= 4 + 1.1e-3f);
    trace_free(ts);
    scene_free(&s);
}

/* A non-uniform world_to_camera (camera x = 2 world x) makes the world's
 * unit sphere at z = 5 an ellipsoid in camera space. Distances are camera
 * distances, and the normal transforms by the inverse transpose: where the
 * world normal is (-1, 0, -1) / sqrt 2 the camera one is (-1, 0, -2) / sqrt 5. */
TEST(non_uniform_world_to_camera)
{
    Scene s;
    scene_init(&s);
    Mat4 w2c = identity();
    w2c.m[0][0] = 2;
    Mat4 o2c = w2c;
    o2c.m[3][2] = 5;
    s.opt.world_to_camera = w2c;
    add_sphere(&s, &visible, o2c, 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    Batch b;
    batch_init(&b);
    batch_add(&b, -10, 0, 5, 1, 0, 0);
    float x = -sqrtf(2.0f);
    batch_add(&b, x, 0, 0, 0, 0, 1);
    batch_trace(ts, &b, 0);
    CHECK(b.dist[0] >= 8 - 1e-5f && b.dist[0] <= 8 + 2.1e-3f);
    float z = 5 - sqrtf(0.5f);
    CHECK(b.dist[1] >= z - 1e-5f && b.dist[1] <= z + 2.1e-3f);
    CHECK_NEAR(b.nh[0][1], -1 / sqrt(5.0), 0.05);
    CHECK_NEAR(b.nh[1][1], 0, 0.05);
    CHECK_NEAR(b.nh[2][1], -2 / sqrt(5.0), 0.05);
    trace_free(ts);
    scene_free(&s);
}

/* Invisible-to-trace primitives (and one with no attributes) are left out:
 * a ray passes through a hidden sphere to the visible one behind it. */
TEST(invisible_prims_skipped)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &hidden, translation(0, 0, 3), 1, -1, 1, 360);
    add_sphere(&s, &visible, translation(0, 0, 8), 1, -1, 1, 360);
    add_sphere(&s, NULL, translation(0, 0, 5), 1, -1, 1, 360);
    TraceScene *ts = build(&s);
    TessTriBuf one = { 0 };
    Mat4 id = identity();
    TessView view;
    tess_view(&s.opt, &view);
    int per_sphere = tess_prim(&s.prims.data[1], &id, 1, tess_tolerance(&s.prims.data[1], &view), &one);
    CHECK(per_sphere > 0 && trace_triangle_count(ts) == (size_t)per_sphere);
    SL_BUF_FREE(one);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, 0, 0, 0, 0, 1);
    batch_trace(ts, &b, 0);
    CHECK(b.dist[0] >= 7 - 1e-5f && b.dist[0] <= 7 + 1.1e-3f);
    trace_free(ts);
    scene_free(&s);
}

/* RiSphere with thetamax 180: theta sweeps [0, pi] around z, so every point
 * has y = r cos(phi) sin(theta) >= 0, and z stays within [zmin, zmax]. A
 * ray up the y axis from below passes the missing half and hits the far
 * shell from inside. */
TEST(partial_sphere)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, identity(), 2, -1, 1.5f, 180);
    TessTriBuf tb = { 0 };
    Mat4 id = identity();
    int n = tess_prim(&s.prims.data[0], &id, 0, 2 * TESS_REL_MIN, &tb);
    CHECK(n > 100);
    float ymin = 1, zlo = 9, zhi = -9, rerr = 0;
    for (int i = 0; i < tb.len; i++)
        for (int k = 0; k < 3; k++) {
            const float *p = tb.data[i].p[k];
            ymin = p[1] < ymin ? p[1] : ymin;
            zlo = p[2] < zlo ? p[2] : zlo;
            zhi = p[2] > zhi ? p[2] : zhi;
            float r = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            rerr = fabsf(r - 2) > rerr ? fabsf(r - 2) : rerr;
        }
    CHECK(ymin >= -1e-6f);
    CHECK_NEAR(zlo, -1, 1e-5);
    CHECK_NEAR(zhi, 1.5, 1e-5);
    CHECK(rerr < 1e-5f);
    SL_BUF_FREE(tb);
    TraceScene *ts = build(&s);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, -5, 0, 0, 1, 0);
    batch_add(&b, 0, 0, 5, 0, 0, -1);
    batch_trace(ts, &b, 0);
    CHECK(b.dist[0] >= 7 - 2.1e-3f && b.dist[0] <= 7 + 1e-5f);
    CHECK(b.dist[1] == VM_RAY_MISS);
    trace_free(ts);
    scene_free(&s);
}

/* Every triangle of a full sphere lies within the tolerance inside the
 * surface: its centroid is no nearer the centre than r - tol, at the finest
 * and the coarsest tolerance of tess.h; the coarsest is a few hundred
 * triangles, the finest the 9,800 a sphere filling the view gets. */
TEST(sphere_tessellation_error)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_SPHERE;
    p.u.sphere.radius = 3;
    p.u.sphere.zmin = -3;
    p.u.sphere.zmax = 3;
    p.u.sphere.thetamax = 360;
    Mat4 id = identity();
    const double rel[2] = { TESS_REL_MIN, TESS_REL_MAX };
    int count[2];
    for (int q = 0; q < 2; q++) {
        TessTriBuf tb = { 0 };
        count[q] = tess_prim(&p, &id, 0, 3 * rel[q], &tb);
        CHECK(count[q] == tb.len);
        float worst = 3;
        for (int i = 0; i < tb.len; i++) {
            float c[3];
            for (int k = 0; k < 3; k++)
                c[k] = (tb.data[i].p[0][k] + tb.data[i].p[1][k] + tb.data[i].p[2][k]) / 3;
            float r = sqrtf(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            worst = r < worst ? r : worst;
        }
        CHECK(worst >= 3 * (1 - rel[q]) - 1e-5);
        CHECK(worst <= 3 * (1 - rel[q] / 4));
        SL_BUF_FREE(tb);
    }
    CHECK(count[0] == 9800);
    CHECK(count[1] == 506);
}

/* A planar patch is two triangles, a patch that is a triangle (two equal
 * corners) one, a point none; a twisted patch a fine grid whose corners
 * lie on the bilinear surface and whose triangles stay near it. */
TEST(patch_tessellation)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    Mat4 id = identity();
    const float flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
    const float tri[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 } };
    const float point[4][3] = { { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } };
    const float twisted[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 1 } };
    TessTriBuf tb = { 0 };
    const double tol = 1e-4;
    memcpy(p.u.patch.P, flat, sizeof flat);
    CHECK(tess_prim(&p, &id, 0, tol, &tb) == 2);
    memcpy(p.u.patch.P, tri, sizeof tri);
    CHECK(tess_prim(&p, &id, 0, tol, &tb) == 1);
    memcpy(p.u.patch.P, point, sizeof point);
    CHECK(tess_prim(&p, &id, 0, tol, &tb) == 0);
    tb.len = 0;
    memcpy(p.u.patch.P, twisted, sizeof twisted);
    CHECK(tess_prim(&p, &id, 0, 0.1, &tb) == 2 * 2 * 2);
    tb.len = 0;
    int n = tess_prim(&p, &id, 0, tol, &tb);
    CHECK(n >= 128);
    /* the surface is z = x y; corners on it, centroids near it */
    float worst = 0, worst_mid = 0;
    for (int i = 0; i < tb.len; i++) {
        float c[3] = { 0, 0, 0 };
        for (int k = 0; k < 3; k++) {
            const float *q = tb.data[i].p[k];
            worst = fabsf(q[2] - q[0] * q[1]) > worst ? fabsf(q[2] - q[0] * q[1]) : worst;
            for (int a = 0; a < 3; a++)
                c[a] += q[a] / 3;
        }
        float dev = fabsf(c[2] - c[0] * c[1]);
        worst_mid = dev > worst_mid ? dev : worst_mid;
    }
    CHECK(worst < 1e-6f);
    CHECK(worst_mid <= tol);
    SL_BUF_FREE(tb);
}

/* Planar patches are two triangles however their corners are placed: a
 * square whose corners go round in order (a flat bow tie, its diagonals
 * parallel) turned in several ways (1,058, 188 and 98 triangles for three
 * of them while planarity was judged by the diagonals alone), and a small
 * tilted rectangle far from the origin, turned 64 ways. */
TEST(planar_patches_are_not_cut)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    Mat4 id = identity();
    TessTriBuf tb = { 0 };
    const float bowtie[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
    for (int r = 0; r < 4; r++) {
        Mat4 rot = mat4_rotate(10.0f + 23.0f * (float)r, 1, 2, 3);
        for (int c = 0; c < 4; c++)
            mat4_point(&rot, bowtie[c], p.u.patch.P[c]);
        tb.len = 0;
        CHECK(tess_prim(&p, &id, 0, 1e-3, &tb) == 2);
    }
    Mat4 tilt = mat4_mul(mat4_rotate(37, 1, 0.3f, 0.2f), mat4_translate(2000.3f, -1500.7f, 900.1f));
    const float rect[4][3] = { { 0, 0, 0 }, { 0.1f, 0, 0 }, { 0, 0.07f, 0 }, { 0.1f, 0.07f, 0 } };
    int most = 0;
    for (int r = 0; r < 64; r++) {
        Mat4 m = mat4_mul(mat4_rotate(5.0f * (float)r, 0, 0, 1), tilt);
        for (int c = 0; c < 4; c++)
            mat4_point(&m, rect[c], p.u.patch.P[c]);
        tb.len = 0;
        int n = tess_prim(&p, &id, 0, 1e-4, &tb);
        most = n > most ? n : most;
    }
    CHECK(most == 2);
    SL_BUF_FREE(tb);
}

/* An empty scene traces to misses with no bias; a singular world_to_camera
 * is an error with a message (which the caller prefixes with its own
 * location). */
TEST(empty_and_singular)
{
    Scene s;
    scene_init(&s);
    TraceScene *ts = build(&s);
    CHECK(ts != NULL && trace_triangle_count(ts) == 0 && trace_default_bias(ts) == 0);
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, 0, 0, 0, 0, 1);
    batch_trace(ts, &b, 0.1f);
    CHECK(b.dist[0] == VM_RAY_MISS);
    trace_free(ts);
    /* the triangles are in camera space: the world's transform, even a
     * singular one, does not enter */
    memset(&s.opt.world_to_camera, 0, sizeof s.opt.world_to_camera);
    char err[128] = "";
    ts = trace_build(&s, err, sizeof err);
    CHECK(ts != NULL && err[0] == 0);
    trace_free(ts);
    scene_free(&s);
}

/* The ground, and a wall standing on it along x = 0 (z from -1 to 1). */
static TraceScene *build_floor_wall(Scene *s)
{
    scene_init(s);
    add_ground(s, &visible);
    const float wall[4][3] = { { 0, 0, -1 }, { 0, 2, -1 }, { 0, 0, 1 }, { 0, 2, 1 } };
    add_patch(s, &visible, identity(), wall);
    return build(s);
}

/* A ray from the edge where a floor meets a wall, cast from the floor into
 * the wall: traced with the floor as its start (trace_closest_from) it
 * leaves from just above the floor and just beside the wall, and hits the
 * wall; moved along its direction by the bias instead (trace_closest) it
 * starts behind the wall and escapes. A ray away from the wall misses
 * either way, and a lane whose origin is not its start point is traced as
 * trace_closest traces it. */
TEST(start_on_shared_edge)
{
    Scene s;
    TraceScene *ts = build_floor_wall(&s);
    const float h = 0.70710678f;
    Batch b;
    batch_init(&b);
    batch_add(&b, 0, 0, 0, -h, h, 0);
    batch_add(&b, 0, 0, 0, h, h, 0);
    batch_add(&b, 0, 0, 0.5f, -h, h, 0);
    float P[3][MAXN] = { { 0 } }, N[3][MAXN] = { { 0 } }, in[3][MAXN] = { { 0 } };
    for (int i = 0; i < 3; i++) {
        P[2][i] = i == 2 ? 0.25f : b.org[2][i];
        N[1][i] = 1;
        in[0][i] = 0.01f;
    }
    TraceStart st = { 3, { P[0], P[1], P[2] }, { N[0], N[1], N[2] }, { in[0], in[1], in[2] },
                      { NULL, NULL, NULL }, NULL, 0 };
    VmRayBatch rays = { .n = b.n, .mask = b.mask, .org = { b.org[0], b.org[1], b.org[2] },
                        .dir = { b.dir[0], b.dir[1], b.dir[2] } };
    VmRayHits hits = { b.dist, { b.ph[0], b.ph[1], b.ph[2] }, { b.nh[0], b.nh[1], b.nh[2] }, { 0 } };
    trace_closest_from(ts, &rays, 1e-3f, &st, &hits, NULL, NULL);
    CHECK(b.dist[0] < 0.05f);
    CHECK(fabsf(b.ph[0][0]) < 1e-6f && b.ph[1][0] > 0 && b.ph[1][0] < 0.05f);
    CHECK(b.dist[1] == VM_RAY_MISS);
    CHECK(b.dist[2] == VM_RAY_MISS);
    batch_trace(ts, &b, 1e-3f);
    CHECK(b.dist[0] == VM_RAY_MISS);
    CHECK(b.dist[1] == VM_RAY_MISS);
    trace_free(ts);
    scene_free(&s);
}

/* The rays of several samples in one batch, each lane naming the grid
 * point it leaves (VmRayBatch.point): a lane past the start's points
 * starts on the surface at its named point, as the lane of that point
 * does, in an any-hit batch (traced point by point) and a closest-hit one
 * alike; a lane naming no point is traced as trace_closest traces it. */
TEST(start_by_point)
{
    Scene s;
    TraceScene *ts = build_floor_wall(&s);
    const float h = 0.70710678f;
    Batch b;
    batch_init(&b);
    /* point 0: on the shared edge, into the wall; point 1: the same
     * place, away from it; then both again in the other order, and the
     * first ray naming no point */
    batch_add(&b, 0, 0, 0, -h, h, 0);
    batch_add(&b, 0, 0, 0.5f, h, h, 0);
    batch_add(&b, 0, 0, 0.5f, h, h, 0);
    batch_add(&b, 0, 0, 0, -h, h, 0);
    batch_add(&b, 0, 0, 0, -h, h, 0);
    const int point[5] = { 0, 1, 1, 0, -1 };
    float P[3][MAXN] = { { 0 } }, N[3][MAXN] = { { 0 } }, in[3][MAXN] = { { 0 } };
    P[2][1] = 0.5f;
    for (int i = 0; i < 2; i++) {
        N[1][i] = 1;
        in[0][i] = 0.01f;
    }
    TraceStart st = { 2, { P[0], P[1], P[2] }, { N[0], N[1], N[2] }, { in[0], in[1], in[2] },
                      { NULL, NULL, NULL }, NULL, 0 };
    for (int any = 0; any < 2; any++) {
        VmRayBatch rays = { .n = b.n, .mask = b.mask, .org = { b.org[0], b.org[1], b.org[2] },
                            .dir = { b.dir[0], b.dir[1], b.dir[2] }, .any_hit = any, .point = point };
        VmRayHits hits = { b.dist, { b.ph[0], b.ph[1], b.ph[2] }, { b.nh[0], b.nh[1], b.nh[2] }, { 0 } };
        trace_closest_from(ts, &rays, 1e-3f, &st, &hits, NULL, NULL);
        CHECK(b.dist[0] < 0.05f);
        CHECK(b.dist[3] == b.dist[0]);
        CHECK(b.dist[1] == VM_RAY_MISS && b.dist[2] == VM_RAY_MISS);
        CHECK(b.dist[4] == VM_RAY_MISS);
    }
    trace_free(ts);
    scene_free(&s);
}

/* The any-hit path works out a start point's numbers once for its run of
 * rays: a batch of several samples of each of several points on a sphere
 * over a ground (the sphere's own chords passed, rays leaving by the side
 * of N, a step into the face), with a lane away from its point's P, one
 * naming no point, one naming a point past the surface's and one masked
 * off, gives every lane the distance to the bit that it gets traced
 * alone, and hits where the closest-hit path hits; that path, which
 * takes the lanes point by point as well, gives each lane the distance,
 * Ph, Nh, primitive and (u, v) it gives the lane alone. The scene is built
 * for the portable traversal, which traces an any-hit batch ray by ray:
 * a ray crossing two surfaces then finds the same one first in the batch
 * as alone (the vector traversals may find either). */
TEST(start_points_batched)
{
    Scene s;
    scene_init(&s);
    add_sphere(&s, &visible, translation(0, 0, 5), 1, -1, 1, 360);
    add_sphere(&s, &visible, translation(1.6f, -0.4f, 5), 0.6f, -0.6f, 0.6f, 360);
    const float G[4][3] = { { -10, -1, -10 }, { 10, -1, -10 }, { -10, -1, 20 }, { 10, -1, 20 } };
    add_patch(&s, &visible, identity(), G);
    tribvh_set_isa(TRIBVH_GENERIC);
    TraceScene *ts = build(&s);
    tribvh_set_isa(TRIBVH_AVX512);      /* the cap lifted: the best path again */
    enum { PTS = 8, SMP = 6 };
    float P[3][MAXN] = { { 0 } }, N[3][MAXN] = { { 0 } }, Ns[3][MAXN] = { { 0 } }, in[3][MAXN] = { { 0 } };
    int prim[MAXN];
    for (int i = 0; i < PTS; i++) {
        float th = 0.5f + 0.35f * (float)i, ph = 0.9f * (float)i;
        float n[3] = { sinf(th) * cosf(ph), sinf(th) * sinf(ph), cosf(th) };
        for (int k = 0; k < 3; k++) {
            P[k][i] = n[k];
            N[k][i] = 2 * n[k];
            Ns[k][i] = n[k] + 0.01f * (float)(k - 1);
        }
        P[2][i] += 5;
        in[0][i] = i % 2 ? 1e-3f : 0;
        prim[i] = 0;
    }
    Batch b;
    batch_init(&b);
    int point[MAXN];
    uint64_t seed = 11;
    for (int smp = 0; smp < SMP; smp++)
        for (int i = 0; i < PTS; i++) {
            float d[3];
            for (int k = 0; k < 3; k++) {
                seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                d[k] = (float)((seed >> 40) & 0xffff) / 32768.0f - 1;
            }
            float dn = d[0] * N[0][i] + d[1] * N[1][i] + d[2] * N[2][i];
            if (dn < 0)
                for (int k = 0; k < 3; k++)
                    d[k] -= dn * N[k][i];
            point[batch_add(&b, P[0][i], P[1][i], P[2][i], d[0], d[1], d[2])] = i;
        }
    int off_p = batch_add(&b, P[0][3] + 0.01f, P[1][3], P[2][3], N[0][3], N[1][3], N[2][3]);
    point[off_p] = 3;
    point[batch_add(&b, P[0][2], P[1][2], P[2][2], -N[0][2], -N[1][2], -N[2][2])] = -1;
    point[batch_add(&b, P[0][5], P[1][5], P[2][5], 1, 0, 0)] = PTS + 3;
    int masked = batch_add(&b, P[0][1], P[1][1], P[2][1], 0, 1, 0);
    point[masked] = 1;
    b.mask[masked] = 0;
    TraceStart st = { PTS, { P[0], P[1], P[2] }, { N[0], N[1], N[2] }, { in[0], in[1], in[2] },
                      { Ns[0], Ns[1], Ns[2] }, prim, 1e-4f };
    VmRayBatch rays = { .n = b.n, .mask = b.mask, .org = { b.org[0], b.org[1], b.org[2] },
                        .dir = { b.dir[0], b.dir[1], b.dir[2] }, .any_hit = 1, .point = point };
    VmRayHits hits = { b.dist, { b.ph[0], b.ph[1], b.ph[2] }, { b.nh[0], b.nh[1], b.nh[2] }, { 0 } };
    uint64_t traced = 0;
    trace_closest_from(ts, &rays, 1e-3f, &st, &hits, NULL, &traced);
    CHECK(traced == (uint64_t)b.n - 1);
    CHECK(b.dist[masked] == -7);
    /* the closest-hit path takes the lanes point by point too */
    float cd[MAXN], cph[3][MAXN], cnh[3][MAXN], cu[MAXN], cv[MAXN];
    int32_t cp[MAXN];
    VmRayBatch crays = rays;
    crays.any_hit = 0;
    VmRayHits chits = { cd, { cph[0], cph[1], cph[2] }, { cnh[0], cnh[1], cnh[2] }, { 0 } };
    TraceHitInfo cinfo = { cp, cu, cv };
    trace_closest_from(ts, &crays, 1e-3f, &st, &chits, &cinfo, NULL);
    int csame = 1;
    int same = 1, agree = 1, nhit = 0;
    for (int i = 0; i < b.n; i++) {
        if (!b.mask[i])
            continue;
        float dist = -7, ph[3], nh[3];
        VmRayBatch one = { .n = 1, .mask = &b.mask[i], .org = { &b.org[0][i], &b.org[1][i], &b.org[2][i] },
                           .dir = { &b.dir[0][i], &b.dir[1][i], &b.dir[2][i] }, .any_hit = 1,
                           .point = &point[i] };
        VmRayHits oh = { &dist, { &ph[0], &ph[1], &ph[2] }, { &nh[0], &nh[1], &nh[2] }, { 0 } };
        trace_closest_from(ts, &one, 1e-3f, &st, &oh, NULL, NULL);
        same &= memcmp(&dist, &b.dist[i], sizeof dist) == 0;
        int32_t hp;
        float hu, hv;
        TraceHitInfo info = { &hp, &hu, &hv };
        one.any_hit = 0;
        trace_closest_from(ts, &one, 1e-3f, &st, &oh, &info, NULL);
        agree &= (dist != VM_RAY_MISS) == (b.dist[i] != VM_RAY_MISS);
        csame &= memcmp(&dist, &cd[i], sizeof dist) == 0 && hp == cp[i] &&
                 memcmp(&hu, &cu[i], sizeof hu) == 0 && memcmp(&hv, &cv[i], sizeof hv) == 0;
        for (int k = 0; k < 3; k++)
            csame &= memcmp(&ph[k], &cph[k][i], sizeof(float)) == 0 &&
                     memcmp(&nh[k], &cnh[k][i], sizeof(float)) == 0;
        nhit += b.dist[i] != VM_RAY_MISS;
    }
    CHECK(same);
    CHECK(csame);
    CHECK(agree);
    CHECK(nhit > 4 && nhit < b.n - 8);
    trace_free(ts);
    scene_free(&s);
}

/* The any-hit set-up of lanes in order, point by point (sixteen lanes at a
 * time where the BVH's traversal is AVX-512): rays from points of a sphere
 * out to a sphere about it, each meeting one surface, so that a lane's
 * distance follows from its traced ray alone, give every lane the
 * distance to the bit, and the count traced, that the scene built for the
 * portable traversal (set up lane by lane) gives. With a lane away from
 * its point's P, a direction too long for unit_dir's common case, one of
 * zero length, a non-finite origin, a lane masked off, points past the
 * start's, and more lanes than the service's window; again with no start,
 * the lanes naming no point; and with each lane its own start point (as
 * rayhittest hands them over), among them a normal unit_dir rescales, a
 * normal of zero length, no own primitive, a step into the face that is
 * not finite and one made longer; and with half the rays going into the
 * inner sphere alone, through its own chords. */
TEST(start_points_in_order_as_lane_by_lane)
{
    /* the spheres, and the inner one alone for rays half of which go
     * into it (past its own chords, to its far side) */
    Scene s[2];
    TraceScene *ts[2], *ref[2];
    TriBvhIsa best = tribvh_set_isa(TRIBVH_AVX512);
    for (int k = 0; k < 2; k++) {
        scene_init(&s[k]);
        add_sphere(&s[k], &visible, translation(0, 0, 5), 1, -1, 1, 360);
        if (!k)
            add_sphere(&s[k], &visible, translation(0, 0, 5), 10, -10, 10, 360);
        tribvh_set_isa(TRIBVH_AVX512);
        ts[k] = build(&s[k]);
        tribvh_set_isa(TRIBVH_GENERIC);
        ref[k] = build(&s[k]);
    }
    tribvh_set_isa(TRIBVH_AVX512);
    printf("  set-up paths: %s against generic\n", tribvh_isa_name(best));
    enum { PTS = 48, SMP = 24, N = PTS * SMP + 16 };
    static float P[3][PTS], Nn[3][PTS], Ns[3][PTS], in[3][PTS];
    static int prim[PTS];
    for (int i = 0; i < PTS; i++) {
        float th = 0.3f + 0.05f * (float)i, ph = 0.9f * (float)i;
        float n[3] = { sinf(th) * cosf(ph), sinf(th) * sinf(ph), cosf(th) };
        for (int k = 0; k < 3; k++) {
            P[k][i] = n[k];
            Nn[k][i] = 2 * n[k];
            Ns[k][i] = n[k] + 0.01f * (float)(k - 1);
        }
        P[2][i] += 5;
        in[0][i] = i % 2 ? 1e-3f : 0;
        prim[i] = 0;
    }
    static float org[3][N], dir[3][N], dirin[3][N], da[N], db[N];
    static unsigned char mask[N];
    static int point[N];
    int n = 0;
    uint64_t seed = 5;
    for (int p = 0; p < PTS + 2; p++)
        for (int smp = 0; smp < (p < PTS ? SMP : 4); smp++) {
            int q = p < PTS ? p : p - PTS;
            float d[3];
            for (int k = 0; k < 3; k++) {
                seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                d[k] = (float)((seed >> 40) & 0xffff) / 32768.0f - 1;
            }
            float dn = d[0] * Nn[0][q] + d[1] * Nn[1][q] + d[2] * Nn[2][q];
            for (int k = 0; k < 3; k++) {
                if (dn < 0)
                    d[k] -= dn * Nn[k][q];
                org[k][n] = P[k][q];
                dir[k][n] = d[k];
            }
            mask[n] = 1;
            point[n++] = p;
        }
    org[0][2 * SMP + 3] += 0.01f;                   /* away from its point */
    for (int k = 0; k < 3; k++) {
        dir[k][2 * SMP + 5] *= 1e20f;               /* unit_dir rescales it */
        dir[k][2 * SMP + 7] = 0;                    /* no direction */
    }
    org[1][3 * SMP + 1] = NAN;
    mask[3 * SMP + 4] = 0;
    TraceStart st = { PTS, { P[0], P[1], P[2] }, { Nn[0], Nn[1], Nn[2] }, { in[0], in[1], in[2] },
                      { Ns[0], Ns[1], Ns[2] }, prim, 1e-4f };
    /* each lane its own start: its point's, up to the points past st's */
    static float Pl[3][N], Nl[3][N], Nsl[3][N], inl[3][N];
    static int priml[N];
    int nl = 0;
    for (int i = 0; i < n; i++) {
        int q = point[i] < PTS ? point[i] : 0;
        nl += point[i] < PTS;
        for (int k = 0; k < 3; k++) {
            Pl[k][i] = P[k][q];
            Nl[k][i] = Nn[k][q];
            Nsl[k][i] = Ns[k][q];
            inl[k][i] = in[k][q];
        }
        priml[i] = prim[q];
    }
    for (int k = 0; k < 3; k++) {
        Nl[k][4 * SMP + 2] *= 1e20f;                /* unit_dir rescales it */
        Nl[k][4 * SMP + 6] = 0;                     /* no normal: no start */
    }
    priml[5 * SMP + 2] = -1;                       /* an even lane: never turned inward */
    inl[1][6 * SMP + 3] = NAN;
    inl[0][7 * SMP + 2] = 1e-9f;                    /* a step into the face made longer */
    inl[1][7 * SMP + 2] = inl[2][7 * SMP + 2] = 0;
    /* no offset of its own: the coordinates' rounding sets it */
    TraceStart stl = { nl, { Pl[0], Pl[1], Pl[2] }, { Nl[0], Nl[1], Nl[2] }, { inl[0], inl[1], inl[2] },
                       { Nsl[0], Nsl[1], Nsl[2] }, priml, 0 };
    /* every other ray turned round, where it leaves steeply (a ray into
     * the sphere at a grazing angle meets chords past its own distance,
     * and the far side too) */
    for (int i = 0; i < n; i++) {
        int q = point[i] < PTS ? point[i] : point[i] - PTS;
        float dl = sqrtf(dir[0][i] * dir[0][i] + dir[1][i] * dir[1][i] + dir[2][i] * dir[2][i]);
        float c = (dir[0][i] * P[0][q] + dir[1][i] * P[1][q] + dir[2][i] * (P[2][q] - 5)) / dl;
        for (int k = 0; k < 3; k++)
            dirin[k][i] = i % 2 && c > 0.3f ? -dir[k][i] : dir[k][i];
    }
    /* into the inner sphere with no step into the face: a ray then passes
     * its own chords and meets the far side alone (a step sideways, or no
     * start, leaves it a near chord to meet as well, and any hit may be
     * either) */
    TraceStart st_in = st, stl_in = stl;
    st_in.in[0] = st_in.in[1] = st_in.in[2] = NULL;
    stl_in.in[0] = stl_in.in[1] = stl_in.in[2] = NULL;
    for (int way = 0; way < 6; way++) {
        int pass = way % 3, inner = way / 3;
        if (inner && pass == 1)
            continue;
        float *const *dv = inner ? (float *const[3]){ dirin[0], dirin[1], dirin[2] }
                                 : (float *const[3]){ dir[0], dir[1], dir[2] };
        VmRayBatch rays = { .n = n, .mask = mask, .org = { org[0], org[1], org[2] },
                            .dir = { dv[0], dv[1], dv[2] }, .any_hit = 1, .point = pass ? NULL : point };
        const TraceStart *sp = pass == 0 ? (inner ? &st_in : &st) : pass == 2 ? (inner ? &stl_in : &stl) : NULL;
        uint64_t ta = 0, tb = 0;
        for (int i = 0; i < n; i++)
            da[i] = db[i] = -7;
        VmRayHits ha = { da, { 0 }, { 0 }, { 0 } }, hb = { db, { 0 }, { 0 }, { 0 } };
        trace_closest_from(ts[inner], &rays, 1e-3f, sp, &ha, NULL, &ta);
        trace_closest_from(ref[inner], &rays, 1e-3f, sp, &hb, NULL, &tb);
        CHECK(memcmp(da, db, (size_t)n * sizeof *da) == 0);
        CHECK(ta == tb && ta == (uint64_t)n - 3);
        CHECK(da[2 * SMP + 7] == VM_RAY_MISS && da[3 * SMP + 1] == VM_RAY_MISS && da[3 * SMP + 4] == -7);
        int nhit = 0;
        for (int i = 0; i < n; i++)
            nhit += da[i] != VM_RAY_MISS && da[i] != -7;
        CHECK(inner ? nhit > n / 3 : nhit > n - 12);
    }
    for (int k = 0; k < 2; k++) {
        trace_free(ts[k]);
        trace_free(ref[k]);
        scene_free(&s[k]);
    }
}

int main(void)
{
    RUN(sphere_hit_at_distance);
    RUN(miss_and_mask);
    RUN(bad_rays_miss);
    RUN(ground_patch_no_self_hit);
    RUN(sphere_surface_no_self_hit);
    RUN(camera_world_round_trip);
    RUN(non_uniform_world_to_camera);
    RUN(invisible_prims_skipped);
    RUN(partial_sphere);
    RUN(sphere_tessellation_error);
    RUN(patch_tessellation);
    RUN(planar_patches_are_not_cut);
    RUN(empty_and_singular);
    RUN(start_on_shared_edge);
    RUN(start_by_point);
    RUN(start_points_batched);
    RUN(start_points_in_order_as_lane_by_lane);
    CHECK_EXIT();
}
