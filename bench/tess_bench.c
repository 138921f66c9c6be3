/* tess_bench.c: the BVH's triangles and build time for 200 spheres, with
 * every sphere cut at the finest tolerance (the tessellation before ray
 * geometry was sized to need: 1/1000 of the radius, 9,800 triangles a
 * sphere) and at the tolerance tess_tolerance gives each for the camera
 * (render/tess.h), in one process.
 *
 * The scene: a 640x480 perspective view (fov 40) of 20 x 10 spheres of
 * radius 0.4 on a 1-unit lattice, rows from 4 to 40 units in front of the
 * eye, 2 units below it. Each side is timed as trace_build works:
 * tessellation, then the triangles' boxes and centres and bvh_build; the
 * figure is the best of RUNS runs. The adaptive side also reports the
 * whole trace_build (which measures each primitive's chord error as well)
 * and how far its triangles stray from the spheres, against each sphere's
 * tolerance. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "../base/base.h"
#include "../render/bvh.h"
#include "../render/scene.h"
#include "../render/tess.h"
#include "../render/trace.h"
#include "bench_clock.h"

enum { NX = 20, NZ = 10, RUNS = 3 };
#define RADIUS 0.4f

static void build_scene(Scene *s, Attributes *attr)
{
    scene_init(s);
    s->opt.projection = PROJ_PERSPECTIVE;
    s->opt.fov = 40;
    memset(attr, 0, sizeof *attr);
    attr->visible_trace = attr->visible_camera = 1;
    attr->trace_bias = -1;
    for (int k = 0; k < NZ; k++)
        for (int i = 0; i < NX; i++) {
            Prim p;
            memset(&p, 0, sizeof p);
            p.type = PRIM_SPHERE;
            p.id = (uint32_t)s->prims.len;
            p.attr = attr;
            float z = 4.0f + 36.0f * (float)k / (NZ - 1);
            p.obj_to_camera = mat4_translate(-9.5f + (float)i, -2.0f, z);
            mat4_invert(p.obj_to_camera, &p.camera_to_obj);
            p.u.sphere.radius = RADIUS;
            p.u.sphere.zmin = -RADIUS;
            p.u.sphere.zmax = RADIUS;
            p.u.sphere.thetamax = 360;
            SL_PUSH(s->prims, p);
        }
}

/* Boxes, centres and the BVH of the triangles, as trace_build makes them. */
static void build_bvh(const TessTriBuf *tb, Bvh *bvh)
{
    int n = tb->len;
    BvhBox *box = sl_malloc((size_t)(n ? n : 1) * sizeof *box);
    float (*centre)[3] = sl_malloc((size_t)(n ? n : 1) * sizeof *centre);
    for (int i = 0; i < n; i++)
        for (int a = 0; a < 3; a++) {
            const float (*p)[3] = tb->data[i].p;
            float lo = fminf(fminf(p[0][a], p[1][a]), p[2][a]);
            float hi = fmaxf(fmaxf(p[0][a], p[1][a]), p[2][a]);
            box[i].lo[a] = lo;
            box[i].hi[a] = hi;
            centre[i][a] = 0.5f * (lo + hi);
        }
    bvh_build(bvh, box, (const float (*)[3])centre, n, NULL);
    sl_free(box);
    sl_free(centre);
}

typedef struct {
    int tris, nodes;
    double t_tess, t_bvh;
} Side;

static void run_side(const Scene *s, int adaptive, Side *out)
{
    Mat4 c2w;
    mat4_invert(s->opt.world_to_camera, &c2w);
    out->t_tess = out->t_bvh = 1e30;
    for (int run = 0; run < RUNS; run++) {
        TessTriBuf tb = { 0 };
        double t0 = now();
        if (adaptive) {
            tess_scene(s, &c2w, &tb, NULL);
        } else {
            for (int i = 0; i < s->prims.len; i++) {
                const Prim *p = &s->prims.data[i];
                Mat4 m = mat4_mul(p->obj_to_camera, c2w);
                tess_prim(p, &m, (uint32_t)i, TESS_REL_MIN * p->u.sphere.radius, &tb);
            }
        }
        double t1 = now();
        Bvh bvh;
        build_bvh(&tb, &bvh);
        double t2 = now();
        out->t_tess = t1 - t0 < out->t_tess ? t1 - t0 : out->t_tess;
        out->t_bvh = t2 - t1 < out->t_bvh ? t2 - t1 : out->t_bvh;
        out->tris = tb.len;
        out->nodes = bvh.nnodes;
        bvh_free(&bvh);
        SL_BUF_FREE(tb);
    }
}

int main(void)
{
    Scene s;
    Attributes attr;
    build_scene(&s, &attr);
    Side fine, sized;
    run_side(&s, 0, &fine);
    run_side(&s, 1, &sized);
    double t_build = 1e30;
    size_t ntri = 0;
    for (int run = 0; run < RUNS; run++) {
        char err[128];
        double t0 = now();
        TraceScene *ts = trace_build(&s, err, sizeof err);
        double t = now() - t0;
        t_build = t < t_build ? t : t_build;
        ntri = trace_triangle_count(ts);
        trace_free(ts);
    }
    /* how far the sized triangles' corners and centroids lie from the
     * spheres, against each sphere's tolerance */
    TessView view;
    tess_view(&s.opt, &view);
    double worst = 0, tmin = 1e30, tmax = 0;
    for (int i = 0; i < s.prims.len; i++) {
        const Prim *p = &s.prims.data[i];
        double tol = tess_tolerance(p, &view);
        tmin = tol < tmin ? tol : tmin;
        tmax = tol > tmax ? tol : tmax;
        TessTriBuf tb = { 0 };
        Mat4 id = mat4_identity();
        tess_prim(p, &id, (uint32_t)i, tol, &tb);
        for (int t = 0; t < tb.len; t++) {
            float c[3];
            for (int k = 0; k < 3; k++)
                c[k] = (tb.data[t].p[0][k] + tb.data[t].p[1][k] + tb.data[t].p[2][k]) / 3;
            double e = RADIUS - sqrt((double)c[0] * c[0] + (double)c[1] * c[1] + (double)c[2] * c[2]);
            worst = e / tol > worst ? e / tol : worst;
        }
        SL_BUF_FREE(tb);
    }
    printf("scene: %d spheres of radius %.1f, %dx%d, fov %.0f; best of %d runs\n", s.prims.len,
           RADIUS, s.opt.xres, s.opt.yres, s.opt.fov, RUNS);
    printf("finest (1/1000 of the radius): %9d triangles, tessellate %.3f s, BVH build %.3f s, "
           "%d nodes\n", fine.tris, fine.t_tess, fine.t_bvh, fine.nodes);
    printf("sized to need:                 %9d triangles, tessellate %.3f s, BVH build %.3f s, "
           "%d nodes\n", sized.tris, sized.t_tess, sized.t_bvh, sized.nodes);
    printf("trace_build (sized, with the chord errors): %zu triangles, %.3f s\n", ntri, t_build);
    printf("tolerance %.2e .. %.2e (%.4f .. %.4f of the radius); worst centroid error %.2f of "
           "the tolerance\n", tmin, tmax, tmin / RADIUS, tmax / RADIUS, worst);
    printf("triangles finest/sized: %.1f, tessellate + build finest/sized: %.1f\n",
           (double)fine.tris / sized.tris, (fine.t_tess + fine.t_bvh) / (sized.t_tess + sized.t_bvh));
    scene_free(&s);
    return 0;
}
