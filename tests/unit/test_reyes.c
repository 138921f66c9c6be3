/* test_reyes.c: whole renders of tiny hand-built scenes with the default
 * surface: thread-count independence, projection, clipping, statistics. */
#include <stdlib.h>
#include "check.h"
#include "../../render/reyes.h"
#include "../../render/warn.h"
#include "../../slc/slc.h"

static Attributes attrs;

static void scene_setup(Scene *s, int xres, int yres)
{
    scene_init(s);
    s->opt.xres = xres;
    s->opt.yres = yres;
    s->opt.projection = PROJ_PERSPECTIVE;
    s->opt.fov = 90.0f;
    s->opt.xsamples = s->opt.ysamples = 2;
    memset(&attrs, 0, sizeof attrs);
    attrs.color[0] = attrs.color[1] = attrs.color[2] = 1.0f;
    attrs.opacity[0] = attrs.opacity[1] = attrs.opacity[2] = 1.0f;
    attrs.shading_rate = 1.0f;
    attrs.visible_camera = 1;
    attrs.sides = 2;
    attrs.trace_bias = -1.0f;
}

static void add_sphere(Scene *s, float r, float x, float y, float z)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_SPHERE;
    p.id = (uint32_t)s->prims.len + 1;
    p.attr = &attrs;
    p.u.sphere.radius = r;
    p.u.sphere.zmin = -r;
    p.u.sphere.zmax = r;
    p.u.sphere.thetamax = 360.0f;
    p.obj_to_camera = mat4_translate(x, y, z);
    mat4_invert(p.obj_to_camera, &p.camera_to_obj);
    SL_PUSH(s->prims, p);
}

static int all_finite(const Film *f)
{
    for (size_t i = 0; i < (size_t)f->width * f->height * 4; i++)
        if (!isfinite(f->rgba[i]))
            return 0;
    return 1;
}

static const float *pix(const Film *f, int x, int y)
{
    return f->rgba + ((size_t)y * f->width + x) * 4;
}

TEST(threads_give_identical_films)
{
    Scene s;
    scene_setup(&s, 32, 24);
    add_sphere(&s, 2.0f, 0.0f, 0.0f, 5.0f);
    s.opt.bucket_size = 8;   /* grids straddle buckets */
    Film f1 = { 0 }, f2 = { 0 };
    RenderStats st1, st2;
    memset(&st1, 0, sizeof st1);
    memset(&st2, 0, sizeof st2);
    s.opt.threads = 1;
    CHECK(reyes_render(&s, NULL, &f1, &st1) == 0);
    s.opt.threads = 2;
    CHECK(reyes_render(&s, NULL, &f2, &st2) == 0);
    CHECK(f1.width == 32 && f1.height == 24 && f2.width == 32);
    CHECK(memcmp(f1.rgba, f2.rgba, sizeof(float) * 32 * 24 * 4) == 0);
    CHECK(st1.threads == 1 && st2.threads == 2);
    CHECK(st1.grids == st2.grids && st1.shaded_points == st2.shaded_points);
    CHECK(st1.samples_hit == st2.samples_hit && st1.samples_hit > 0);
    CHECK(st1.grids > 0 && st1.micropolygons > 0 && st1.shaded_points > st1.micropolygons);
    CHECK(all_finite(&f1) && st1.nonfinite_pixels == 0 && st1.nonfinite_shaded == 0);
    film_free(&f1);
    film_free(&f2);
    scene_free(&s);
}

/* A streamed film's rows, copied into a whole image as they arrive. */
typedef struct {
    float *rgba, *z;
    int next_row, in_order;
} Copy;

static int copy_rows(void *user, const Film *f, int y0, int y1)
{
    Copy *c = user;
    c->in_order &= y0 == c->next_row;
    c->next_row = y1;
    for (int y = y0; y < y1; y++) {
        memcpy(c->rgba + (size_t)y * f->width * 4, film_rgba(f, 0, y), sizeof(float) * f->width * 4);
        memcpy(c->z + (size_t)y * f->width, film_z(f, 0, y), sizeof(float) * f->width);
    }
    return 0;
}

TEST(streamed_film_is_the_whole_film)
{
    /* rows streamed band by band on 2 threads (buckets landing out of
     * order, grids straddling bands) are the whole film's, to the bit */
    Scene s;
    scene_setup(&s, 40, 30);
    add_sphere(&s, 2.0f, 0.5f, 0.0f, 5.0f);
    add_sphere(&s, 1.0f, -1.5f, 1.0f, 4.0f);
    s.opt.bucket_size = 8;
    s.opt.threads = 2;
    Film whole = { 0 }, streamed = { 0 };
    CHECK(reyes_render(&s, NULL, &whole, NULL) == 0);
    Copy c = { sl_calloc(40 * 30 * 4, sizeof(float)), sl_calloc(40 * 30, sizeof(float)), 0, 1 };
    streamed.sink.rows = copy_rows;
    streamed.sink.user = &c;
    CHECK(reyes_render(&s, NULL, &streamed, NULL) == 0);
    CHECK(c.in_order && c.next_row == 30);
    CHECK(memcmp(c.rgba, whole.rgba, sizeof(float) * 40 * 30 * 4) == 0);
    CHECK(memcmp(c.z, whole.z, sizeof(float) * 40 * 30) == 0);
    CHECK(streamed.rgba == NULL && streamed.band_rows == 8);
    /* at most 2 + 2 bands of 40 x 8 pixels (4 floats and a depth) were held */
    CHECK(streamed.peak_bytes > 0 && streamed.peak_bytes <= 4 * 40 * 8 * 5 * sizeof(float));
    sl_free(c.rgba);
    sl_free(c.z);
    film_free(&whole);
    film_free(&streamed);
    scene_free(&s);
}

TEST(grids_shaded_once_whatever_the_buckets)
{
    /* a grid overlapping several buckets is shaded once and sampled by
     * each: the counts and the image do not depend on the bucket size */
    Scene s;
    scene_setup(&s, 32, 24);
    add_sphere(&s, 2.0f, -0.5f, 0.3f, 5.0f);
    add_sphere(&s, 1.0f, 1.5f, -0.5f, 4.0f);
    int sizes[3] = { 64, 7, 4 };
    Film f[3] = { { 0 }, { 0 }, { 0 } };
    RenderStats st[3];
    for (int i = 0; i < 3; i++) {
        memset(&st[i], 0, sizeof st[i]);
        s.opt.bucket_size = sizes[i];
        s.opt.threads = 2;
        CHECK(reyes_render(&s, NULL, &f[i], &st[i]) == 0);
    }
    for (int i = 1; i < 3; i++) {
        CHECK(st[i].grids == st[0].grids);
        CHECK(st[i].shaded_points == st[0].shaded_points);
        CHECK(memcmp(f[i].rgba, f[0].rgba, sizeof(float) * 32 * 24 * 4) == 0);
    }
    for (int i = 0; i < 3; i++)
        film_free(&f[i]);
    scene_free(&s);
}

/* Compile one surface shader in memory; NULL on failure. */
static VmShader *shader_from(const char *src)
{
    Slc c;
    slc_init(&c);
    int n = 0;
    SloShader **v = slc_compile_source(&c, "t.sl", src, &n);
    SloShader *slo = v && n > 0 ? v[0] : NULL;
    for (int i = 1; i < n; i++)
        slo_free(v[i]);
    sl_free(v);
    slc_free(&c);
    if (!slo)
        return NULL;
    char err[256];
    VmShader *sh = vm_shader_from_slo(slo, err, sizeof err);
    if (!sh)
        printf("  %s\n", err);
    return sh;
}

TEST(shader_random_is_seeded_by_grid)
{
    /* random() differs point to point but not with threads or buckets */
    VmShader *sh = shader_from("surface noisy() { Ci = color(random(), random(), random()); }\n");
    CHECK(sh != NULL);
    if (!sh)
        return;
    VmInstance *inst = vm_instance_new(sh);
    Scene s;
    scene_setup(&s, 32, 24);
    add_sphere(&s, 2.0f, 0.0f, 0.0f, 5.0f);
    attrs.surface = inst;
    Film f[3] = { { 0 }, { 0 }, { 0 } };
    int threads[3] = { 1, 2, 2 }, sizes[3] = { 32, 8, 5 };
    for (int i = 0; i < 3; i++) {
        RenderStats st;
        memset(&st, 0, sizeof st);
        s.opt.threads = threads[i];
        s.opt.bucket_size = sizes[i];
        CHECK(reyes_render(&s, NULL, &f[i], &st) == 0);
        CHECK(st.nonfinite_shaded == 0);
    }
    CHECK(memcmp(f[0].rgba, f[1].rgba, sizeof(float) * 32 * 24 * 4) == 0);
    CHECK(memcmp(f[0].rgba, f[2].rgba, sizeof(float) * 32 * 24 * 4) == 0);
    CHECK(pix(&f[0], 16, 12)[0] != pix(&f[0], 17, 12)[0]);
    CHECK(pix(&f[0], 16, 12)[0] != pix(&f[0], 16, 12)[1]);
    for (int i = 0; i < 3; i++)
        film_free(&f[i]);
    scene_free(&s);
    vm_instance_free(inst);
    vm_shader_free(sh);
}

TEST(nonfinite_shader_output_is_replaced)
{
    /* overflows to +inf in the red channel of every point */
    VmShader *sh = shader_from("surface bad() { Ci = color(1e30 * 1e30 * (u + 1), 1, 1); }\n");
    CHECK(sh != NULL);
    if (!sh)
        return;
    VmInstance *inst = vm_instance_new(sh);
    Scene s;
    scene_setup(&s, 16, 12);
    add_sphere(&s, 2.0f, 0.0f, 0.0f, 5.0f);
    attrs.surface = inst;
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(all_finite(&f));
    CHECK(st.nonfinite_pixels == 0);
    CHECK(st.nonfinite_shaded == st.shaded_points && st.shaded_points > 0);
    CHECK(pix(&f, 8, 6)[0] == 0.0f && pix(&f, 8, 6)[1] > 0.9f && pix(&f, 8, 6)[3] == 1.0f);
    film_free(&f);
    scene_free(&s);
    vm_instance_free(inst);
    vm_shader_free(sh);
}

TEST(silhouette_where_projection_predicts)
{
    /* fov 90 on 32x24: screen window [-4/3, 4/3] x [-1, 1], 12 pixels per
     * screen unit. A sphere of radius 2 at distance 5 subtends
     * tan(asin(0.4)) = 0.436 screen units: a disc of radius 5.24 pixels
     * about raster (16, 12). */
    Scene s;
    scene_setup(&s, 32, 24);
    add_sphere(&s, 2.0f, 0.0f, 0.0f, 5.0f);
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(pix(&f, 15, 11)[3] == 1.0f && pix(&f, 16, 12)[3] == 1.0f);
    CHECK(pix(&f, 19, 12)[3] == 1.0f && pix(&f, 12, 12)[3] == 1.0f);
    CHECK(pix(&f, 16, 8)[3] == 1.0f && pix(&f, 16, 15)[3] == 1.0f);
    CHECK(pix(&f, 23, 12)[3] == 0.0f && pix(&f, 8, 12)[3] == 0.0f);
    CHECK(pix(&f, 16, 4)[3] == 0.0f && pix(&f, 16, 19)[3] == 0.0f);
    CHECK(pix(&f, 21, 12)[3] > 0.0f && pix(&f, 21, 12)[3] < 1.0f);
    CHECK(pix(&f, 0, 0)[3] == 0.0f && pix(&f, 31, 0)[3] == 0.0f);
    CHECK(pix(&f, 0, 23)[3] == 0.0f && pix(&f, 31, 23)[3] == 0.0f);
    /* default surface: facing the eye at the centre, darker at the rim */
    CHECK(pix(&f, 16, 12)[0] > 0.9f && pix(&f, 16, 12)[0] <= 1.0f);
    CHECK(pix(&f, 19, 12)[0] < pix(&f, 16, 12)[0]);
    CHECK(all_finite(&f));
    /* an off-centre sphere moves its disc: x = 2.5 at z = 5 is 0.5 screen
     * units right, 6 pixels */
    s.prims.len = 0;
    add_sphere(&s, 1.0f, 2.5f, 0.0f, 5.0f);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(pix(&f, 22, 12)[3] == 1.0f && pix(&f, 16, 12)[3] == 0.0f);
    film_free(&f);
    scene_free(&s);
}

TEST(camera_inside_sphere)
{
    /* the eye inside a sphere: pieces crossing the eye plane are split and
     * culled; the inside covers the whole frame (Sides 2) */
    Scene s;
    scene_setup(&s, 16, 12);
    add_sphere(&s, 3.0f, 0.0f, 0.0f, 0.0f);
    s.opt.threads = 1;
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(all_finite(&f));
    int full = 1;
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++)
            if (pix(&f, x, y)[3] != 1.0f) {
                if (full)
                    printf("  pixel %d %d alpha %g\n", x, y, pix(&f, x, y)[3]);
                full = 0;
            }
    CHECK(full);
    CHECK(st.prims_split > 0 && st.prims_culled > 0);
    film_free(&f);
    scene_free(&s);
}

TEST(sides_one_keeps_front_faces)
{
    /* the half of a sphere nearer the eye faces it; the far half, seen
     * from inside, does not: Sides 1 keeps only the first, also through a
     * mirrored screen window */
    for (int mirrored = 0; mirrored < 2; mirrored++)
        for (int half = 0; half < 2; half++) {
            Scene s;
            scene_setup(&s, 16, 12);
            attrs.sides = 1;
            if (mirrored) {
                s.opt.have_screenwindow = 1;
                float sw[4] = { 4.0f / 3.0f, -4.0f / 3.0f, -1.0f, 1.0f };
                memcpy(s.opt.screenwindow, sw, sizeof sw);
            }
            add_sphere(&s, 2.0f, 0.0f, 0.0f, 5.0f);
            s.prims.data[0].u.sphere.zmin = half ? 0.0f : -2.0f;
            s.prims.data[0].u.sphere.zmax = half ? 2.0f : 0.0f;
            Film f = { 0 };
            RenderStats st;
            memset(&st, 0, sizeof st);
            CHECK(reyes_render(&s, NULL, &f, &st) == 0);
            CHECK(pix(&f, 8, 6)[3] == (half ? 0.0f : 1.0f));
            film_free(&f);
            scene_free(&s);
        }
}

static void add_ground(Scene *s, float size, float height)
{
    /* y = -height in camera space, corners clockwise seen from above */
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    p.id = (uint32_t)s->prims.len + 1;
    p.attr = &attrs;
    float P[4][3] = { { -size, -height, -size }, { -size, -height, size },
                      { size, -height, -size }, { size, -height, size } };
    memcpy(p.u.patch.P, P, sizeof P);
    p.obj_to_camera = p.camera_to_obj = mat4_identity();
    SL_PUSH(s->prims, p);
}

TEST(ground_plane_to_the_horizon)
{
    /* a plane 1 below the eye reaching 1000 away in every direction,
     * behind the eye too: the lower half of the frame is covered with no
     * hole, the upper half empty; and a plane through the eye is seen
     * edge-on (nothing), without endless splitting */
    Scene s;
    scene_setup(&s, 48, 36);
    add_ground(&s, 1000.0f, 1.0f);
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    int holes = 0, above = 0;
    for (int y = 0; y < 36; y++)
        for (int x = 0; x < 48; x++) {
            if (y >= 19 && pix(&f, x, y)[3] != 1.0f)
                holes++;
            if (y <= 16 && pix(&f, x, y)[3] != 0.0f)
                above++;
        }
    CHECK(holes == 0 && above == 0);
    CHECK(all_finite(&f));
    CHECK(st.grids < 2000);
    s.prims.len = 0;
    add_ground(&s, 1000.0f, 0.0f);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(st.samples_hit == 0 && st.prims_split < 20000);
    film_free(&f);
    scene_free(&s);
}

TEST(culled_and_clipped)
{
    Scene s;
    scene_setup(&s, 16, 12);
    add_sphere(&s, 1.0f, 0.0f, 0.0f, -5.0f);    /* behind the eye */
    add_sphere(&s, 1.0f, 40.0f, 0.0f, 5.0f);    /* off screen */
    add_sphere(&s, 1.0f, 0.0f, 0.0f, 50.0f);    /* beyond far */
    add_sphere(&s, INFINITY, 0.0f, 0.0f, 5.0f); /* broken */
    add_sphere(&s, NAN, 0.0f, 0.0f, 5.0f);
    s.opt.far_clip = 20.0f;
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(st.grids == 0 && st.prims_culled == 5);
    float sum = 0;
    for (int i = 0; i < 16 * 12 * 4; i++)
        sum += fabsf(f.rgba[i]);
    CHECK(sum == 0.0f);
    film_free(&f);
    scene_free(&s);
}

TEST(orthographic_and_transparency)
{
    /* orthographic: a sphere of radius 0.5 spans 0.5 screen units = 6 px;
     * a half-transparent one in front of it darkens the overlap */
    Scene s;
    scene_setup(&s, 32, 24);
    s.opt.projection = PROJ_ORTHOGRAPHIC;
    add_sphere(&s, 0.5f, 0.0f, 0.0f, 5.0f);
    Film f = { 0 };
    RenderStats st;
    memset(&st, 0, sizeof st);
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    CHECK(pix(&f, 16, 12)[3] == 1.0f && pix(&f, 19, 12)[3] == 1.0f);
    CHECK(pix(&f, 23, 12)[3] == 0.0f);
    /* defaultsurface gives 0.2 + 0.8 cos^2 of the view angle: the pixel's
     * gaussian (width 2) reaches 2.12 px = 0.177 units from the sphere's
     * centre line, where cos^2 >= 1 - (0.177 / 0.5)^2 = 0.875, so 0.9..1 */
    CHECK(pix(&f, 16, 12)[0] >= 0.9f && pix(&f, 16, 12)[0] <= 1.0f);
    float opaque = pix(&f, 16, 12)[0];
    static Attributes glass;
    glass = attrs;
    glass.opacity[0] = glass.opacity[1] = glass.opacity[2] = 0.5f;
    glass.color[1] = glass.color[2] = 0.0f;
    glass.sides = 1;                       /* its front surface only */
    add_sphere(&s, 0.5f, 0.0f, 0.0f, 3.0f);
    s.prims.data[1].attr = &glass;
    CHECK(reyes_render(&s, NULL, &f, &st) == 0);
    const float *p = pix(&f, 16, 12);
    CHECK_NEAR(p[0], 0.5 * opaque + 0.5 * opaque, 0.03);
    CHECK_NEAR(p[1], 0.5 * opaque, 0.03);
    CHECK_NEAR(p[3], 1.0, 1e-6);
    film_free(&f);
    scene_free(&s);
}

TEST(warnings_printed_once)
{
    WarnSet w;
    warn_init(&w);
    FILE *tmp = tmpfile();
    CHECK(tmp != NULL);
    if (!tmp)
        return;
    w.err = tmp;
    warn_once(&w, VM_DIAG_WARNING, "a.sl", 3, "division by zero");
    warn_once(&w, VM_DIAG_WARNING, "a.sl", 3, "division by zero");
    warn_once(&w, VM_DIAG_WARNING, "a.sl", 4, "division by zero");
    warn_once(&w, VM_DIAG_WARNING, NULL, 0, "shader 'x' produced non-finite Ci or Oi");
    rewind(tmp);
    char buf[512];
    size_t n = fread(buf, 1, sizeof buf - 1, tmp);
    buf[n] = 0;
    CHECK_STR(buf, "a.sl:3: warning: division by zero\n"
                   "a.sl:4: warning: division by zero\n"
                   "rendrib: warning: shader 'x' produced non-finite Ci or Oi\n");
    CHECK(w.nwarnings == 3);
    fclose(tmp);
    warn_free(&w);
}

int main(void)
{
    RUN(threads_give_identical_films);
    RUN(streamed_film_is_the_whole_film);
    RUN(grids_shaded_once_whatever_the_buckets);
    RUN(shader_random_is_seeded_by_grid);
    RUN(nonfinite_shader_output_is_replaced);
    RUN(silhouette_where_projection_predicts);
    RUN(camera_inside_sphere);
    RUN(sides_one_keeps_front_faces);
    RUN(ground_plane_to_the_horizon);
    RUN(culled_and_clipped);
    RUN(orthographic_and_transparency);
    RUN(warnings_printed_once);
    CHECK_EXIT();
}
