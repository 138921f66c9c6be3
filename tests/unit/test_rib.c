/* test_rib.c: the RIB reader (every supported request and the Scene it
 * builds, the lexer's comments, strings and arrays, the diagnostics with
 * file:line, a fuzz run over random bytes) and the Mat4 helpers. */
#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "check.h"
#include "rib_env.h"
#include "../../slc/slc.h"

static void xf_point(const Prim *p, float x, float y, float z, float out[3])
{
    float in[3] = {x, y, z};
    mat4_point(&p->obj_to_camera, in, out);
}

/* ---- matrices --------------------------------------------------------- */

TEST(mat4_rotate_z_90)
{
    Mat4 r = mat4_rotate(90, 0, 0, 1);
    float p[3] = {1, 0, 0}, o[3];
    mat4_point(&r, p, o);
    CHECK_NEAR(o[0], 0, 1e-6);
    CHECK_NEAR(o[1], 1, 1e-6);
    CHECK_NEAR(o[2], 0, 1e-6);
    Mat4 rx = mat4_rotate(90, 1, 0, 0);
    float y[3] = {0, 1, 0};
    mat4_point(&rx, y, o);
    CHECK_NEAR(o[1], 0, 1e-6);
    CHECK_NEAR(o[2], 1, 1e-6);
}

TEST(mat4_mul_order)
{
    /* a then b: translate, then scale, applied to the origin. */
    Mat4 m = mat4_mul(mat4_translate(1, 2, 3), mat4_scale(2, 2, 2));
    float p[3] = {0, 0, 0}, o[3];
    mat4_point(&m, p, o);
    CHECK_NEAR(o[0], 2, 1e-6);
    CHECK_NEAR(o[1], 4, 1e-6);
    CHECK_NEAR(o[2], 6, 1e-6);
}

TEST(mat4_invert_random_product)
{
    uint32_t seed = 12345;
    for (int trial = 0; trial < 50; trial++) {
        Mat4 m = mat4_identity();
        for (int k = 0; k < 4; k++) {
            float v[4];
            for (int i = 0; i < 4; i++) {
                seed = seed * 1664525u + 1013904223u;
                v[i] = (float)(seed >> 8) / (float)(1u << 24) * 4.0f - 2.0f;
            }
            m = mat4_mul(m, mat4_rotate(v[0] * 90, v[1], v[2], v[3] + 0.1f));
            m = mat4_mul(m, mat4_translate(v[1], v[2], v[3]));
            m = mat4_mul(m, mat4_scale(1.5f + v[0] * 0.5f, 1.2f, 0.7f));
        }
        Mat4 inv;
        CHECK(mat4_invert(m, &inv) == 0);
        Mat4 id = mat4_mul(m, inv);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                CHECK_NEAR(id.m[i][j], i == j ? 1.0 : 0.0, 1e-4);
    }
    Mat4 sing = mat4_scale(1, 0, 1), out;
    CHECK(mat4_invert(sing, &out) == -1);
}

/* Far from the origin and at any scale: a matrix is singular by its shape,
 * never by its size. Each inverse times its matrix is the identity, within
 * float rounding relative to the entries. */
TEST(mat4_invert_is_scale_invariant)
{
    const float scales[] = {1e-12f, 1e-6f, 1e6f, 1e12f};
    for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
        float s = scales[i];
        Mat4 m = mat4_mul(mat4_rotate(30, 1, 2, 3), mat4_scale(s, 2 * s, 0.5f * s)), inv;
        CHECK(mat4_invert(m, &inv) == 0);
        CHECK_NEAR(inv.m[0][0] * m.m[0][0] + inv.m[0][1] * m.m[1][0] + inv.m[0][2] * m.m[2][0], 1, 1e-5);
        Mat4 id = mat4_mul(m, inv);
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                CHECK_NEAR(id.m[r][c], r == c ? 1.0 : 0.0, 1e-5);
    }
    const float far[] = {1e6f, 1e9f, 1e15f};
    for (size_t i = 0; i < sizeof far / sizeof far[0]; i++) {
        Mat4 m = mat4_mul(mat4_rotate(40, 0, 1, 0), mat4_translate(far[i], -far[i], 3)), inv;
        CHECK(mat4_invert(m, &inv) == 0);
        float p[3] = {1, 2, 3}, q[3], back[3];
        mat4_point(&m, p, q);
        mat4_point(&inv, q, back);
        /* the round trip loses what float keeps of far[i]: its ulp */
        for (int k = 0; k < 3; k++)
            CHECK_NEAR(back[k], p[k], 4 * far[i] * 6e-8 + 1e-5);
    }
    /* a projection (not affine) scaled by 1e8 is still regular */
    Mat4 proj = mat4_identity(), inv;
    proj.m[2][3] = 1.0f;
    proj.m[3][3] = 0.0f;
    proj.m[3][2] = -1e8f;
    CHECK(mat4_invert(proj, &inv) == 0);
    Mat4 id = mat4_mul(proj, inv);
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            CHECK_NEAR(id.m[r][c], r == c ? 1.0 : 0.0, 1e-6);
    /* very different scales along the axes are still regular; rows that
     * are (nearly) dependent are singular, however far the translation */
    Mat4 thin = mat4_scale(1e6f, 1e6f, 1e-4f), out;
    CHECK(mat4_invert(thin, &out) == 0);
    CHECK_NEAR(out.m[2][2], 1e4, 1);
    Mat4 rank2 = mat4_identity();
    rank2.m[2][0] = 1, rank2.m[2][1] = 1, rank2.m[2][2] = 0;
    rank2.m[0][0] = 1, rank2.m[0][1] = 0;
    rank2.m[1][0] = 0, rank2.m[1][1] = 1;
    CHECK(mat4_invert(mat4_mul(rank2, mat4_translate(1e9f, 0, 0)), &out) == -1);
    Mat4 nan = mat4_identity();
    nan.m[1][1] = NAN;
    CHECK(mat4_invert(nan, &out) == -1);
}

TEST(mat4_normal_inverse_transpose)
{
    Mat4 m = mat4_scale(2, 1, 1), inv;
    CHECK(mat4_invert(m, &inv) == 0);
    /* The normal of the plane x + y = 0 stays perpendicular after scaling. */
    float n[3] = {1, 1, 0}, nn[3], t[3] = {1, -1, 0}, tt[3];
    mat4_normal(&inv, n, nn);
    mat4_vector(&m, t, tt);
    CHECK_NEAR(nn[0] * tt[0] + nn[1] * tt[1] + nn[2] * tt[2], 0, 1e-6);
    CHECK_NEAR(nn[0], 0.5, 1e-6);
}

/* ---- options ------------------------------------------------------------ */

TEST(rib_options)
{
    Env e;
    env_parse(&e, "##RenderMan RIB\nversion 3.04\n"
                  "Format 320 240 1\n"
                  "Projection \"perspective\" \"fov\" [45]\n"
                  "ScreenWindow -1.333 1.333 -1 1\n"
                  "Clipping 0.1 100\n"
                  "PixelSamples 4 3\n"
                  "PixelFilter \"catmull-rom\" 3 2\n"
                  "ShadingRate 0.5\n"
                  "Option \"limits\" \"bucketsize\" [16 16]\n"
                  "Option \"render\" \"threads\" [1]\n"
                  "WorldBegin\nWorldEnd\n");
    CHECK(e.rc == 0);
    CHECK(e.s.nerrors == 0 && e.s.nwarnings == 0);
    const Options *o = &e.s.opt;
    CHECK(o->xres == 320 && o->yres == 240);
    CHECK_NEAR(o->pixel_aspect, 1, 0);
    CHECK(o->projection == PROJ_PERSPECTIVE);
    CHECK_NEAR(o->fov, 45, 0);
    CHECK(o->have_screenwindow);
    CHECK_NEAR(o->screenwindow[0], -1.333, 1e-6);
    CHECK_NEAR(o->screenwindow[3], 1, 0);
    CHECK_NEAR(o->near_clip, 0.1, 1e-7);
    CHECK_NEAR(o->far_clip, 100, 0);
    CHECK(o->xsamples == 4 && o->ysamples == 3);
    CHECK(o->filter == FILTER_CATMULLROM);
    CHECK_NEAR(o->filter_width[0], 3, 0);
    CHECK_NEAR(o->filter_width[1], 2, 0);
    CHECK(o->bucket_size == 16);
    CHECK(o->threads == 1);
    CHECK(e.worlds == 1);
    env_free(&e);

    env_parse(&e, "Projection \"orthographic\"\nPixelFilter \"box\" 1 1\n");
    CHECK(e.s.opt.projection == PROJ_ORTHOGRAPHIC);
    CHECK(e.s.opt.filter == FILTER_BOX);
    CHECK(e.worlds == 0);
    env_free(&e);
    env_parse(&e, "PixelFilter \"gaussian\" 2 2 PixelFilter \"triangle\" 2 2\n");
    CHECK(e.s.opt.filter == FILTER_TRIANGLE);
    env_free(&e);
}

TEST(rib_threads_override)
{
    Env e;
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.threads = 3;
    env_parse_cfg(&e, "Option \"render\" \"threads\" [1]\n", &cfg);
    CHECK(e.s.opt.threads == 3);
    env_free(&e);
}

TEST(rib_display)
{
    Env e;
    env_parse(&e, "Display \"ao.exr\" \"openexr\" \"rgba\"\n"
                  "Display \"+ao.png\" \"png\" \"rgb\"\n"
                  "Display \"+f.exr\" \"file\" \"rgb\" \"string exrpixeltype\" \"float\"\n"
                  "    \"compression\" \"none\"\n"
                  "Display \"+g.tif\" \"tiff\" \"rgb\" \"int bits\" [8]\n");
    CHECK(e.rc == 0);
    CHECK(e.s.opt.displays.len == 4);
    if (e.s.opt.displays.len == 4) {
        const DisplaySpec *d = e.s.opt.displays.data;
        CHECK_STR(d[0].name, "ao.exr");
        CHECK_STR(d[0].type, "openexr");
        CHECK_STR(d[0].mode, "rgba");
        CHECK(d[0].exr_half == 1);
        CHECK_STR(d[1].name, "ao.png");
        CHECK_STR(d[1].mode, "rgb");
        CHECK_STR(d[2].name, "f.exr");
        CHECK(d[2].exr_half == 0);
        CHECK(d[0].exr_uncompressed == 0 && d[2].exr_uncompressed == 1);
        CHECK(d[0].bits == 0 && d[3].bits == 8);
    }
    env_free(&e);
    /* A display without '+' replaces the list. */
    env_parse(&e, "Display \"a.exr\" \"file\" \"rgb\"\nDisplay \"b.exr\" \"file\" \"rgb\" "
                  "\"exrpixeltype\" [\"half\"]\n");
    CHECK(e.s.opt.displays.len == 1);
    CHECK_STR(e.s.opt.displays.data[0].name, "b.exr");
    env_free(&e);
    env_parse(&e, "Display \"a.exr\" \"file\" \"rgb\" \"string exrpixeltype\" \"double\"\n");
    CHECK(e.rc == -1);
    CHECK(has(&e, "t.rib:1: error: unknown exrpixeltype 'double'"));
    env_free(&e);
    env_parse(&e, "Display \"a.exr\" \"file\" \"9lives\"\n");
    CHECK(e.rc == -1 && has(&e, "unsupported display mode '9lives'"));
    env_free(&e);
    env_parse(&e, "Display \"a.exr\" \"file\" \"z\"\n");     /* a depth pass */
    CHECK(e.rc == 0);
    env_free(&e);
}

TEST(rib_searchpath)
{
    Env e;
    env_parse(&e, "Option \"searchpath\" \"shader\" [\"/a:/b\"]\n"
                  "Option \"searchpath\" \"shader\" [\"/c:&\"]\n");
    CHECK_STR(e.s.opt.shader_path, "/c:/a:/b");
    env_free(&e);
    /* '&' joined to text (BMRT's ".:../&"), empty folders dropped */
    env_parse(&e, "Option \"searchpath\" \"shader\" [\"a:/b\"]\n"
                  "Option \"searchpath\" \"shader\" [\".:../&::x&y\"]\n");
    CHECK_STR(e.s.opt.shader_path, ".:../:a:/b:x:a:/b:y");
    env_free(&e);
    env_parse(&e, "Option \"searchpath\" \"shader\" \"/x:@\"\n");
    CHECK(e.s.opt.shader_path && strncmp(e.s.opt.shader_path, "/x:.:", 5) == 0);
    CHECK(e.s.opt.shader_path && strstr(e.s.opt.shader_path, SL_SHADER_DIR) != NULL);
    env_free(&e);
    /* '&' doubling stays bounded */
    char rib[64 * 40 + 1] = "";
    for (int i = 0; i < 40; i++)
        strcat(rib, "Option \"searchpath\" \"shader\" \"&:&\"\n");
    env_parse(&e, rib);
    CHECK(e.s.opt.shader_path && strlen(e.s.opt.shader_path) < 20000);
    CHECK(has(&e, "search path longer than"));
    env_free(&e);
}

/* ---- transforms ----------------------------------------------------------- */

TEST(rib_transforms)
{
    Env e;
    env_parse(&e, "Translate 0 0 5\nWorldBegin\n"
                  "Translate 1 0 0\nRotate 90 0 0 1\nScale 2 2 2\nSphere 1 -1 1 360\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 1);
    if (e.s.prims.len == 1) {
        float o[3];
        /* (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (1,2,0) -> camera (1,2,5) */
        xf_point(&e.s.prims.data[0], 1, 0, 0, o);
        CHECK_NEAR(o[0], 1, 1e-5);
        CHECK_NEAR(o[1], 2, 1e-5);
        CHECK_NEAR(o[2], 5, 1e-5);
        float w[3] = {0, 0, 0}, c[3];
        mat4_point(&e.s.opt.world_to_camera, w, c);
        CHECK_NEAR(c[2], 5, 1e-6);
        Mat4 id = mat4_mul(e.s.prims.data[0].obj_to_camera, e.s.prims.data[0].camera_to_obj);
        CHECK_NEAR(id.m[0][0], 1, 1e-5);
        CHECK_NEAR(id.m[3][2], 0, 1e-5);
    }
    env_free(&e);

    env_parse(&e, "WorldBegin\nConcatTransform [1 0 0 0 0 1 0 0 0 0 1 0 3 4 5 1]\n"
                  "ConcatTransform [2 0 0 0  0 2 0 0  0 0 2 0  0 0 0 1]\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
    if (e.s.prims.len == 1) {
        float o[3];
        xf_point(&e.s.prims.data[0], 1, 1, 1, o);
        CHECK_NEAR(o[0], 5, 1e-5);
        CHECK_NEAR(o[1], 6, 1e-5);
        CHECK_NEAR(o[2], 7, 1e-5);
    } else {
        CHECK(0);
    }
    env_free(&e);
}

TEST(rib_transform_identity_stack)
{
    Env e;
    env_parse(&e, "Transform [1 0 0 0 0 1 0 0 0 0 1 0 0 0 10 1]\nWorldBegin\n"
                  "TransformBegin\nTranslate 1 0 0\nSphere 1 -1 1 360\nTransformEnd\n"
                  "Sphere 1 -1 1 360\n"
                  "Translate 5 5 5\nIdentity\nSphere 1 -1 1 360\n"
                  "Transform [2 0 0 0 0 2 0 0 0 0 2 0 0 1 0 1]\nSphere 1 -1 1 360\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 4);
    if (e.s.prims.len == 4) {
        float o[3];
        xf_point(&e.s.prims.data[0], 0, 0, 0, o);
        CHECK_NEAR(o[0], 1, 1e-6);
        CHECK_NEAR(o[2], 10, 1e-6);
        xf_point(&e.s.prims.data[1], 0, 0, 0, o);
        CHECK_NEAR(o[0], 0, 1e-6);
        CHECK_NEAR(o[2], 10, 1e-6);
        xf_point(&e.s.prims.data[2], 0, 0, 0, o);  /* Identity in the world: world space */
        CHECK_NEAR(o[0], 0, 1e-6);
        CHECK_NEAR(o[2], 10, 1e-6);
        xf_point(&e.s.prims.data[3], 1, 0, 0, o);  /* Transform: given, then world->camera */
        CHECK_NEAR(o[0], 2, 1e-6);
        CHECK_NEAR(o[1], 1, 1e-6);
        CHECK_NEAR(o[2], 10, 1e-6);
    }
    env_free(&e);
}

/* ---- attributes ----------------------------------------------------------- */

TEST(rib_attributes)
{
    Env e;
    env_parse(&e, "WorldBegin\n"
                  "Color [1 0 0]\nOpacity 0.5 0.5 0.5\nShadingRate 4\n"
                  "Attribute \"trace\" \"bias\" [0.01]\n"
                  "Attribute \"visibility\" \"camera\" [0] \"transmission\" [0]\n"
                  "Sides 1\nReverseOrientation\n"
                  "Sphere 1 -1 1 360\n"
                  "AttributeBegin\nColor 0 1 0\nOrientation \"outside\"\n"
                  "Attribute \"visibility\" \"int trace\" [1] \"camera\" 1\nSphere 1 -1 1 360\n"
                  "AttributeEnd\n"
                  "Sphere 1 -1 1 360\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.nwarnings == 0);
    CHECK(e.s.prims.len == 3);
    if (e.s.prims.len == 3) {
        const Attributes *a = e.s.prims.data[0].attr, *b = e.s.prims.data[1].attr;
        CHECK_NEAR(a->color[0], 1, 0);
        CHECK_NEAR(a->color[1], 0, 0);
        CHECK_NEAR(a->opacity[2], 0.5, 0);
        CHECK_NEAR(a->shading_rate, 4, 0);
        CHECK_NEAR(a->trace_bias, 0.01, 1e-7);
        CHECK(a->visible_camera == 0 && a->visible_trace == 1 && a->transmission == TRANSMIT_TRANSPARENT);
        CHECK(a->sides == 1 && a->orientation_inside == 1);
        CHECK_NEAR(b->color[1], 1, 0);
        CHECK(b->visible_camera == 1 && b->visible_trace == 1 && b->orientation_inside == 0);
        CHECK(b->sides == 1);
        /* AttributeEnd restores; the third sphere shares the first's attributes. */
        CHECK(e.s.prims.data[2].attr == a);
        CHECK_STR(a->source_file, "t.rib");
        CHECK(a->source_line == 9);
    }
    env_free(&e);
}

/* Orientation "lh"/"rh" name a handedness, compared with the current
 * coordinate system's: the camera's is left-handed, a mirroring transform
 * makes it right-handed, so "rh" there is "outside" (BMRT's Cornell box
 * lights its room from a ceiling patch so). */
TEST(rib_orientation_handedness)
{
    Env e;
    env_parse(&e, "Scale -1 1 1\nOrientation \"rh\"\nWorldBegin\n"
                  "Sphere 1 -1 1 360\n"
                  "AttributeBegin\nOrientation \"lh\"\nSphere 1 -1 1 360\nAttributeEnd\n"
                  "AttributeBegin\nScale -1 1 1\nOrientation \"rh\"\nSphere 1 -1 1 360\n"
                  "Orientation \"lh\"\nSphere 1 -1 1 360\nAttributeEnd\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.nwarnings == 0);
    CHECK(e.s.prims.len == 4);
    if (e.s.prims.len == 4) {
        CHECK(e.s.prims.data[0].attr->orientation_inside == 0);
        CHECK(e.s.prims.data[1].attr->orientation_inside == 1);
        CHECK(e.s.prims.data[2].attr->orientation_inside == 1);
        CHECK(e.s.prims.data[3].attr->orientation_inside == 0);
    }
    env_free(&e);
}

TEST(rib_attribute_defaults_and_sharing)
{
    Env e;
    env_parse(&e, "WorldBegin\nSphere 1 -1 1 360\nSphere 2 -2 2 360\nColor 0 0 1\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.s.prims.len == 3);
    if (e.s.prims.len == 3) {
        const Attributes *a = e.s.prims.data[0].attr;
        CHECK(a == e.s.prims.data[1].attr);
        CHECK(a != e.s.prims.data[2].attr);
        CHECK_NEAR(a->color[2], 1, 0);
        CHECK_NEAR(a->color[0], 1, 0);            /* unchanged by the later Color */
        CHECK_NEAR(e.s.prims.data[2].attr->color[0], 0, 0);
        CHECK_NEAR(a->opacity[0], 1, 0);
        CHECK_NEAR(a->shading_rate, 1, 0);
        CHECK(a->surface == NULL);
        CHECK(a->trace_bias < 0);
        CHECK(a->visible_camera && a->visible_trace && a->sides == 2);
        for (int i = 0; i < 3; i++)
            CHECK(e.s.prims.data[i].id == (uint32_t)i);
    }
    env_free(&e);
}

/* ---- geometry ------------------------------------------------------------- */

TEST(rib_sphere)
{
    Env e;
    env_parse(&e, "WorldBegin\nSphere 2 -1 0.5 180\nSphere [1 -1 1 360]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 2);
    if (e.s.prims.len == 2) {
        const Prim *p = &e.s.prims.data[0];
        CHECK(p->type == PRIM_SPHERE);
        CHECK_NEAR(p->u.sphere.radius, 2, 0);
        CHECK_NEAR(p->u.sphere.zmin, -1, 0);
        CHECK_NEAR(p->u.sphere.zmax, 0.5, 0);
        CHECK_NEAR(p->u.sphere.thetamax, 180, 0);
        CHECK_NEAR(e.s.prims.data[1].u.sphere.thetamax, 360, 0);
    }
    env_free(&e);
    /* z range clamped to the radius */
    env_parse(&e, "WorldBegin\nSphere 1 -5 5 360\nWorldEnd\n");
    if (e.s.prims.len == 1) {
        CHECK_NEAR(e.s.prims.data[0].u.sphere.zmin, -1, 0);
        CHECK_NEAR(e.s.prims.data[0].u.sphere.zmax, 1, 0);
    } else {
        CHECK(0);
    }
    env_free(&e);
}

static int corner_is(const Prim *p, int k, float x, float y, float z)
{
    return p->u.patch.P[k][0] == x && p->u.patch.P[k][1] == y && p->u.patch.P[k][2] == z;
}

TEST(rib_polygon_quad)
{
    Env e;
    env_parse(&e, "WorldBegin\nPolygon \"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\n"
                  "\"N\" [0 0 -1 0 0 -1 0 0 -1 0 0 -1] \"st\" [0 0 1 0 1 1 0 1]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 1);
    if (e.s.prims.len == 1) {
        const Prim *p = &e.s.prims.data[0];
        CHECK(p->type == PRIM_PATCH);
        /* v0 v1 v3 v2 */
        CHECK(corner_is(p, 0, 0, 0, 0));
        CHECK(corner_is(p, 1, 1, 0, 0));
        CHECK(corner_is(p, 2, 0, 1, 0));
        CHECK(corner_is(p, 3, 1, 1, 0));
        CHECK(p->u.patch.has_N);
        CHECK_NEAR(p->u.patch.N[3][2], -1, 0);
        CHECK_NEAR(p->u.patch.st[2][0], 0, 0);
        CHECK_NEAR(p->u.patch.st[2][1], 1, 0);
        CHECK_NEAR(p->u.patch.st[3][0], 1, 0);
        CHECK_NEAR(p->u.patch.st[3][1], 1, 0);
    }
    env_free(&e);
}

TEST(rib_polygon_triangle_and_ngon)
{
    Env e;
    env_parse(&e, "WorldBegin\nPolygon \"P\" [0 0 0  1 0 0  0 1 0]\n"
                  "Polygon \"P\" [0 0 0 1 0 0 2 1 0 1 2 0 0 1 0]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 3);
    if (e.s.prims.len == 3) {
        const Prim *t = &e.s.prims.data[0];
        CHECK(!t->u.patch.has_N);
        CHECK(corner_is(t, 0, 0, 0, 0));
        CHECK(corner_is(t, 1, 1, 0, 0));
        CHECK(corner_is(t, 2, 0, 1, 0));
        CHECK(corner_is(t, 3, 0, 1, 0));
        /* default st follows the patch's u, v */
        CHECK_NEAR(t->u.patch.st[1][0], 1, 0);
        CHECK_NEAR(t->u.patch.st[1][1], 0, 0);
        CHECK_NEAR(t->u.patch.st[3][0], 1, 0);
        CHECK_NEAR(t->u.patch.st[3][1], 1, 0);
        /* pentagon: quad v0 v1 v3 v2, then triangle v0 v3 v4 v4 */
        const Prim *q = &e.s.prims.data[1], *r = &e.s.prims.data[2];
        CHECK(corner_is(q, 0, 0, 0, 0));
        CHECK(corner_is(q, 1, 1, 0, 0));
        CHECK(corner_is(q, 2, 1, 2, 0));
        CHECK(corner_is(q, 3, 2, 1, 0));
        CHECK(corner_is(r, 0, 0, 0, 0));
        CHECK(corner_is(r, 1, 1, 2, 0));
        CHECK(corner_is(r, 2, 0, 1, 0));
        CHECK(corner_is(r, 3, 0, 1, 0));
    }
    env_free(&e);
}

TEST(rib_pointspolygons)
{
    Env e;
    env_parse(&e, "WorldBegin\nPointsPolygons [4 3] [0 1 2 3  1 4 2]\n"
                  "\"P\" [0 0 0  1 0 0  1 1 0  0 1 0  2 0 0]\n"
                  "\"N\" [0 0 1 0 0 1 0 0 1 0 0 1 0 0 2]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 2);
    if (e.s.prims.len == 2) {
        const Prim *q = &e.s.prims.data[0], *t = &e.s.prims.data[1];
        CHECK(corner_is(q, 0, 0, 0, 0));
        CHECK(corner_is(q, 1, 1, 0, 0));
        CHECK(corner_is(q, 2, 0, 1, 0));
        CHECK(corner_is(q, 3, 1, 1, 0));
        CHECK(corner_is(t, 0, 1, 0, 0));
        CHECK(corner_is(t, 1, 2, 0, 0));
        CHECK(corner_is(t, 2, 1, 1, 0));
        CHECK(corner_is(t, 3, 1, 1, 0));
        CHECK(t->u.patch.has_N);
        CHECK_NEAR(t->u.patch.N[1][2], 2, 0);
        CHECK(q->id == 0 && t->id == 1);
    }
    env_free(&e);
    env_parse(&e, "WorldBegin\nPointsPolygons [3] [0 1 5] \"P\" [0 0 0 1 0 0 1 1 0]\nWorldEnd\n");
    CHECK(e.rc == -1 && has(&e, "t.rib:2: error: 'PointsPolygons': vertex 5 out of range"));
    env_free(&e);
    env_parse(&e, "WorldBegin\nPointsPolygons [3 3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\nWorldEnd\n");
    CHECK(e.rc == -1 && has(&e, "nverts adds up to 6 but verts has 3"));
    env_free(&e);
}

TEST(rib_declare)
{
    Env e;
    env_parse(&e, "Declare \"myP\" \"vertex point\"\nDeclare \"scale\" \"uniform float\"\n"
                  "Declare \"pair\" \"float[2]\"\n"
                  "Option \"limits\" \"bucketsize\" [8 8]\n"
                  "Option \"limits\" \"float[2] bucketsize\" [24 24]\n");
    CHECK(e.rc == 0);
    CHECK(e.s.opt.bucket_size == 24);
    env_free(&e);
    env_parse(&e, "Declare \"x\" \"flot\"\n");
    CHECK(e.rc == -1 && has(&e, "t.rib:1: error: unknown parameter type 'flot'"));
    env_free(&e);
    /* A declared string-typed name then given a number is an error. */
    env_parse(&e, "Declare \"bucketsize\" \"string\"\nOption \"limits\" \"bucketsize\" [8 8]\n");
    CHECK(e.rc == -1 && has(&e, "t.rib:2: error: 'Option': parameter 'bucketsize' is a string"));
    env_free(&e);
}

/* ---- lexer ------------------------------------------------------------ */

TEST(rib_lexer)
{
    Env e;
    env_parse(&e, "# a comment\nDisplay \"a\\\"b\\\\c\\n\\101.exr\" # trailing\n"
                  "   \"file\" \"rgb\"\nFormat 1.5e2 +2e1 .5\n"
                  "Color[1 0.5 -0.25]WorldBegin Sphere 1-1 1 360 WorldEnd");
    CHECK(e.rc == 0 && e.s.nwarnings == 0);
    CHECK(e.s.opt.displays.len == 1);
    if (e.s.opt.displays.len == 1)
        CHECK_STR(e.s.opt.displays.data[0].name, "a\"b\\c\nA.exr");
    CHECK(e.s.opt.xres == 150 && e.s.opt.yres == 20);
    CHECK_NEAR(e.s.opt.pixel_aspect, 0.5, 0);
    CHECK(e.s.prims.len == 1);
    if (e.s.prims.len == 1) {
        CHECK_NEAR(e.s.prims.data[0].attr->color[2], -0.25, 0);
        CHECK_NEAR(e.s.prims.data[0].u.sphere.zmin, -1, 0);
    }
    env_free(&e);
}

/* NaN where an exporter's arithmetic failed reads as 0 with a warning; a
 * name that only starts like it is still a name. */
TEST(rib_lexer_nan)
{
    Env e;
    env_parse(&e, "WorldBegin\nRotate NaN 0 1 0\nTranslate -nan 2 nan\nSphere 1 -1 1 360\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.nwarnings == 3);
    CHECK(has(&e, "t.rib:2: warning: number 'NaN' read as 0"));
    CHECK(has(&e, "t.rib:3: warning: number '-nan' read as 0"));
    CHECK(e.s.prims.len == 1);
    env_free(&e);
    env_parse(&e, "Nanite 1\n");
    CHECK(has(&e, "unknown request 'Nanite' (skipped)"));
    env_free(&e);
}

/* Level of detail: of an object's three representations, the one whose
 * range holds the raster area of its Detail bound is drawn (a 2-unit cube
 * 10 units away under a 90-degree camera of 100 pixels covers about 123
 * pixels), the others are left out; bad ranges are refused. */
TEST(rib_detail_range)
{
    static const struct { float z; float green; } cases[] = {{100, 0}, {10, 1}, {2, 0}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char rib[1024];
        snprintf(rib, sizeof rib,
                 "Format 100 100 1\nProjection \"perspective\" \"fov\" 90\nWorldBegin\n"
                 "Translate 0 0 %g\nAttributeBegin\nDetail [-1 1 -1 1 -1 1]\n"
                 "DetailRange [0 0 50 60]\nColor 1 0 0\nSphere 1 -1 1 360\n"
                 "DetailRange [50 60 500 600]\nColor 0 1 0\nSphere 1 -1 1 360\n"
                 "DetailRange [500 600 1e38 1e38]\nColor 0 0 1\nSphere 1 -1 1 360\n"
                 "AttributeEnd\nSphere 1 -1 1 360\nWorldEnd\n", cases[i].z);
        Env e;
        env_parse(&e, rib);
        CHECK(e.rc == 0 && e.s.prims.len == 2);
        if (e.s.prims.len == 2) {
            const float *c = e.s.prims.data[0].attr->color;
            CHECK(c[1] == cases[i].green && c[0] == (cases[i].z == 100) && c[2] == (cases[i].z == 2));
            CHECK(e.s.prims.data[1].attr->color[0] == 1 && e.s.prims.data[1].attr->color[1] == 1);
        }
        CHECK(has(&e, "t.rib:7: warning: 'DetailRange' transitions are not blended"));
        env_free(&e);
    }
    Env e;
    env_parse(&e, "WorldBegin\nDetailRange [0 10 5 20]\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:2: error: 'DetailRange' 0 10 5 20: the four values must not decrease"));
    env_free(&e);
}

/* An empty primitive (Houdini writes Points "P" [] for a frame without
 * sparks) is skipped with a warning, as nothing to draw. */
TEST(rib_empty_points)
{
    Env e;
    env_parse(&e, "WorldBegin\nPoints \"P\" [] \"constantwidth\" [0.1]\nPoints \"P\" [0 0 1]\n"
                  "Curves \"linear\" [2] \"nonperiodic\" \"P\" []\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.nwarnings == 2 && e.s.prims.len == 1);
    CHECK(has(&e, "t.rib:2: warning: 'Points' with no points in \"P\" (skipped)"));
    CHECK(has(&e, "t.rib:4: warning: 'Curves' with no points in \"P\" (skipped)"));
    env_free(&e);
}

/* ---- diagnostics --------------------------------------------------------- */

TEST(rib_unknown_request)
{
    Env e;
    env_parse(&e, "Format 10 10 1\nFooBar 1 2 [3 4] \"x\"\nMakeBrickMap [\"a\"] \"b\"\n"
                  "PixelSamples 3 3\n");
    CHECK(e.rc == 0);
    CHECK(has(&e, "t.rib:2: warning: unknown request 'FooBar' (skipped)\n"));
    CHECK(has(&e, "t.rib:3: warning: unknown request 'MakeBrickMap' (skipped)\n"));
    CHECK(e.s.nwarnings == 2 && e.s.nerrors == 0);
    CHECK(e.s.opt.xsamples == 3);
    env_free(&e);
    env_parse(&e, "Option \"limits\" \"foo\" [1]\nAttribute \"trace\" \"maxdepth\" [2]\n");
    CHECK(e.rc == 0 && e.s.nwarnings == 2);
    CHECK(has(&e, "t.rib:1: warning: unknown option 'limits' 'foo' (ignored)"));
    CHECK(has(&e, "t.rib:2: warning: unknown attribute 'trace' 'maxdepth' (ignored)"));
    env_free(&e);
}

TEST(rib_malformed)
{
    static const struct { const char *rib; const char *msg; } cases[] = {
        {"Format 10 10\n", "t.rib:1: error: 'Format' expects 3 numbers"},
        {"\n\nTranslate 1 2 \"x\"\n", "t.rib:3: error: 'Translate' expects 3 numbers"},
        {"Translate 1 2 3 4\n", "t.rib:1: error: too many arguments to 'Translate'"},
        {"Color [1 0]\n", "t.rib:1: error: 'Color' expects 3 numbers"},
        {"ConcatTransform [1 0 0 0]\n", "'ConcatTransform' expects 16 numbers"},
        {"Option \"limits\" \"uniform flot bucketsize\" [8 8]\n",
         "t.rib:1: error: unknown parameter type 'flot'"},
        {"Option \"limits\" \"bogus int bucketsize\" [8 8]\n", "unknown storage class 'bogus'"},
        {"Display \"a.exr\n", "t.rib:1: error: unterminated string"},
        {"Format [1 2 3\nSides 1\n", "t.rib:1: error: unterminated array"},
        {"Format [1 \"a\"] 1\n", "array mixes numbers and strings"},
        {"WorldEnd\n", "t.rib:1: error: 'WorldEnd' without a matching 'WorldBegin'"},
        {"Display \"nul\\000disp.exr\" \"file\" \"rgb\"\n",
         "t.rib:1: error: a string holds a NUL byte, which would cut it short"},
        {"ShadingRate 0\n", "t.rib:1: error: 'ShadingRate' must be a positive number"},
        {"WorldBegin\nPolygon \"P\" [0 0 0 1 0 0 1 1]\n", "t.rib:2: error: 'Polygon': \"P\" must be points"},
        {"WorldBegin\nPolygon \"P\" [0 0 0 1 0 0 1 1 0] \"N\" [0 0 1]\n", "\"N\" has 3 values for 3 points"},
        {"WorldBegin\nPolygon \"P\" [0 0 0 1 0 0]\n", "'Polygon' needs at least 3 points"},
        {"Sphere 1 -1 1 360\n", "t.rib:1: error: 'Sphere' outside 'WorldBegin'/'WorldEnd'"},
        {"Sides 3\n", "'Sides' must be 1 or 2"},
        {"Projection \"fisheye\"\n", "unknown projection 'fisheye'"},
        {"PixelFilter \"box\" 0 2\n", "'PixelFilter' width 0 2 must be positive"},
        {"Option \"limits\" \"bucketsize\"\n", "parameter 'bucketsize' has no value"},
        {"Option \"limits\" 3 [8 8]\n", "expected a parameter name, found a number"},
        {"Format 1e999 10 1\n", "number '1e999' out of range"},
        {"Format 10 10 1 @\n", "t.rib:1: error: unexpected character '@'"},
        {"ScreenWindow 1 -1 -1 1\n", "'ScreenWindow' is empty"},
        {"PixelSamples 0 1\n", "'PixelSamples' 0 1 out of range"},
        {"Rotate 30 0 0 0\n", "'Rotate' about a zero axis"},
        {"10 20 WorldBegin\n", "t.rib:1: error: expected a request name, found a number"},
        {"FrameEnd\n", "'FrameEnd' without a matching 'FrameBegin'"},
        {"Projection \"perspective\" \"fov\" [1 2]\n", "parameter 'fov' expects 1 number"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        Env e;
        env_parse(&e, cases[i].rib);
        if (!has(&e, cases[i].msg) || e.rc != -1 || e.s.nerrors < 1) {
            if (!check_failed_++)
                printf("  case %zu: %s\n  expected '%s'\n  got: %s\n", i, cases[i].rib,
                       cases[i].msg, e.diag ? e.diag : "(nothing)");
        }
        env_free(&e);
    }
}

TEST(rib_keeps_going_after_errors)
{
    Env e;
    env_parse(&e, "Format 10 10\nPixelSamples 3 3\nWorldBegin\nTranslate 1\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == -1 && e.s.nerrors == 2);
    CHECK(has(&e, "t.rib:1: error:"));
    CHECK(has(&e, "t.rib:4: error:"));
    CHECK(e.s.opt.xsamples == 3);
    CHECK(e.prims_at_end == 1 && e.worlds == 1);
    env_free(&e);
}

TEST(rib_bad_arguments_skip_request)
{
    Env e;
    env_parse(&e, "WorldBegin\nPolygon \"P\" [0 0 0 1 0 0 \"x\"] \"N\" [0 0 1]\n"
                  "Sphere 1 -1 1 360 @\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == -1 && e.s.nerrors == 2);   /* one message each, no follow-on errors */
    CHECK(has(&e, "t.rib:2: error: array mixes numbers and strings"));
    CHECK(has(&e, "t.rib:3: error: unexpected character '@'"));
    CHECK(e.prims_at_end == 1);
    env_free(&e);
}

TEST(rib_unclosed_blocks)
{
    Env e;
    env_parse(&e, "WorldBegin\nAttributeBegin\nSphere 1 -1 1 360\n");
    CHECK(e.rc == 0);
    CHECK(has(&e, "'WorldBegin' at line 1 has no 'WorldEnd'"));
    CHECK(e.worlds == 1 && e.prims_at_end == 1);
    env_free(&e);
    env_parse(&e, "WorldBegin\nAttributeBegin\nColor 1 0 0\nWorldEnd\n");
    CHECK(has(&e, "t.rib:4: warning: 'AttributeBegin' at line 2 is not closed before 'WorldEnd'"));
    env_free(&e);
    /* TransformEnd closing an open AttributeBegin restores its attributes. */
    env_parse(&e, "WorldBegin\nTransformBegin\nAttributeBegin\nColor 1 0 0\nTranslate 1 0 0\n"
                  "TransformEnd\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:6: warning: 'AttributeBegin' at line 3 is not closed before 'TransformEnd'"));
    if (e.s.prims.len == 1) {
        CHECK_NEAR(e.s.prims.data[0].attr->color[1], 1, 0);
        CHECK_NEAR(e.s.prims.data[0].obj_to_camera.m[3][0], 0, 0);
    } else {
        CHECK(0);
    }
    env_free(&e);
}

TEST(rib_frames)
{
    Env e;
    env_parse(&e, "Format 100 100 1\n"
                  "FrameBegin 1\nFormat 50 50 1\nDisplay \"one.exr\" \"file\" \"rgb\"\n"
                  "WorldBegin\nSphere 1 -1 1 360\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n"
                  "FrameBegin 2\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n");
    CHECK(e.rc == 0);
    CHECK(e.worlds == 2);
    CHECK(e.prims_at_end == 1);          /* each world starts a fresh primitive list */
    CHECK(e.s.opt.xres == 100);          /* FrameEnd restores the options */
    CHECK(e.s.opt.displays.len == 0);
    env_free(&e);
}

TEST(rib_missing_file)
{
    Scene s;
    scene_init(&s);
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.diag = out;
    int rc = rib_parse_file(&s, "no/such/file.rib", &cfg);
    fclose(out);
    CHECK(rc == -1 && s.nerrors == 1);
    CHECK(buf && strstr(buf, "no/such/file.rib: error: cannot read RIB file") != NULL);
    free(buf);
    scene_free(&s);
}

TEST(rib_file_and_missing_shader)
{
    char dir[] = "/tmp/test_rib_XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char path[256];
    snprintf(path, sizeof path, "%s/scene.rib", dir);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("WorldBegin\n\nSurface \"nosuchshader\" \"float Kd\" [1]\nSphere 1 -1 1 360\nWorldEnd\n", f);
    fclose(f);
    Scene s;
    scene_init(&s);
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.diag = out;
    int rc = rib_parse_file(&s, path, &cfg);
    fclose(out);
    CHECK(rc == 0 && s.nwarnings == 1);
    char want[300];
    snprintf(want, sizeof want, "%s:3: warning: shader 'nosuchshader' not found", path);
    CHECK(buf && strstr(buf, want) != NULL);
    CHECK(s.prims.len == 1 && s.prims.data[0].attr->surface == NULL);
    free(buf);
    scene_free(&s);
    unlink(path);
    rmdir(dir);
}

/* Compile a shader with slc into dir/name.slo; 0 on success. */
static int compile_to(const char *dir, const char *name, const char *src)
{
    Slc c;
    slc_init(&c);
    FILE *quiet = fopen("/dev/null", "w");
    c.diag.out = quiet;
    int count = 0;
    SloShader **sh = slc_compile_source(&c, name, src, &count);
    int rc = -1;
    if (sh && count == 1) {
        char path[512], err[256];
        snprintf(path, sizeof path, "%s/%s.slo", dir, name);
        rc = slo_write(sh[0], path, err, sizeof err);
    }
    for (int i = 0; sh && i < count; i++)
        slo_free(sh[i]);
    sl_free(sh);
    slc_free(&c);
    fclose(quiet);
    return rc;
}

TEST(rib_surface_shaders)
{
    char dir[] = "/tmp/test_rib_sl_XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    if (compile_to(dir, "tint", "surface tint(float Kd = 0.5; color tint = 1; string label = \"\")\n"
                               "{ Ci = Cs * Kd * tint; Oi = Os; }\n") < 0 ||
        compile_to(dir, "ao", "surface ao(float samples = 16)\n"
                             "{ point Ph; normal Nh;\n"
                             "  Ci = rayhittest(P, vector N, Ph, Nh) * samples; Oi = 1; }\n") < 0) {
        CHECK(!"slc compiles the test shaders");
        return;
    }
    char rib[1024];
    snprintf(rib, sizeof rib,
             "Option \"searchpath\" \"shader\" [\"%s:&\"]\nWorldBegin\n"
             "Surface \"tint\" \"Kd\" [0.25] \"color tint\" [1 0 0] \"label\" \"x\"\n"
             "Sphere 1 -1 1 360\n"
             "Surface \"tint\" \"nope\" 1\n"
             "Sphere 1 -1 1 360\nWorldEnd\n", dir);
    Env e;
    env_parse(&e, rib);
    CHECK(e.rc == 0);
    CHECK(has(&e, "t.rib:5: warning: shader 'tint' has no parameter 'nope'"));
    CHECK(e.s.shaders.len == 1);     /* loaded once */
    CHECK(e.s.instances.len == 2);   /* one instance per Surface */
    CHECK(e.s.prims.len == 2);
    if (e.s.prims.len == 2) {
        CHECK(e.s.prims.data[0].attr->surface != NULL);
        CHECK(e.s.prims.data[0].attr->surface != e.s.prims.data[1].attr->surface);
    }
    CHECK(!(e.s.needs_services & SL_NEED_TRACE));
    env_free(&e);

    /* a name that differs in case from the file's, as scenes written on
     * file systems that ignore case have it */
    snprintf(rib, sizeof rib,
             "Option \"searchpath\" \"shader\" [\"%s\"]\nWorldBegin\n"
             "Surface \"TinT\" \"Kd\" [0.25]\nSphere 1 -1 1 360\nWorldEnd\n", dir);
    env_parse(&e, rib);
    CHECK(e.rc == 0 && e.s.nwarnings == 1 && e.s.shaders.len == 1);
    CHECK(has(&e, "t.rib:3: warning: shader 'TinT' is '") &&
          has(&e, "/tint.slo', whose name differs in case (read as on a file system that ignores "
                  "case)"));
    env_free(&e);

    snprintf(rib, sizeof rib,
             "Option \"searchpath\" \"shader\" [\"%s\"]\nWorldBegin\n"
             "Surface \"ao\" \"samples\" 4\nSphere 1 -1 1 360\nWorldEnd\n", dir);
    env_parse(&e, rib);
    CHECK(e.rc == 0 && e.s.nwarnings == 0);
    CHECK(e.s.needs_services & SL_NEED_TRACE);
    env_free(&e);

    /* The RIB file's own directory is on the default path; cfg.searchpath
     * (--searchpath) is searched too. */
    char ribpath[512];
    snprintf(ribpath, sizeof ribpath, "%s/s.rib", dir);
    FILE *f = fopen(ribpath, "w");
    if (f) {
        fputs("WorldBegin\nSurface \"tint\"\nSphere 1 -1 1 360\nWorldEnd\n", f);
        fclose(f);
    }
    Scene sc;
    scene_init(&sc);
    FILE *devnull = fopen("/dev/null", "w");
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.diag = devnull;
    CHECK(rib_parse_file(&sc, ribpath, &cfg) == 0 && sc.nwarnings == 0);
    CHECK(sc.prims.len == 1 && sc.prims.data[0].attr->surface != NULL);
    scene_free(&sc);
    cfg.searchpath = dir;
    memset(&e, 0, sizeof e);
    env_parse_cfg(&e, "WorldBegin\nSurface \"ao\"\nSphere 1 -1 1 360\nWorldEnd\n", &cfg);
    CHECK(e.rc == 0 && e.s.nwarnings == 0 && (e.s.needs_services & SL_NEED_TRACE));
    env_free(&e);
    fclose(devnull);
    unlink(ribpath);

    char p[512];
    snprintf(p, sizeof p, "%s/tint.slo", dir);
    unlink(p);
    snprintf(p, sizeof p, "%s/ao.slo", dir);
    unlink(p);
    rmdir(dir);
}

/* Random bytes and mutated valid RIB must never crash or hang. */
TEST(rib_fuzz)
{
    static const char *pieces[] = {
        "WorldBegin ", "WorldEnd ", "AttributeBegin ", "AttributeEnd ", "Sphere 1 -1 1 360 ",
        "Polygon \"P\" [0 0 0 1 0 0 1 1 0] ", "[", "]", "\"", "\"P\" ", "1 ", "-2.5e3 ",
        "PointsPolygons [3] [0 1 2] ", "Translate 1 2 3 ", "Display \"+x.exr\" \"file\" \"rgb\" ",
        "Declare \"q\" \"float\" ", "\"q\" [1] ", "# c\n", "\n", "\\", "TransformEnd ",
        "FrameBegin 1 ", "FrameEnd ", "Surface \"zz\" ", "Option \"searchpath\" \"shader\" \"&:@\" ",
    };
    uint32_t seed = 20251212;
    clock_t start = clock();
    char buf[512];
    for (int iter = 0; iter < 3000; iter++) {
        size_t n = 0;
        int mode = iter % 2;
        while (n < sizeof buf - 64) {
            seed = seed * 1103515245u + 12345u;
            uint32_t r = seed >> 8;
            if (mode == 0) {
                buf[n++] = (char)(r & 0xff);
            } else {
                const char *p = pieces[r % (sizeof pieces / sizeof pieces[0])];
                size_t pl = strlen(p);
                memcpy(buf + n, p, pl);
                n += pl;
            }
            if ((r >> 12) % 97 == 0)
                break;
        }
        Scene s;
        scene_init(&s);
        FILE *devnull = fopen("/dev/null", "w");
        RibConfig cfg;
        memset(&cfg, 0, sizeof cfg);
        cfg.diag = devnull;
        rib_parse_mem(&s, buf, n, "fuzz.rib", &cfg);
        fclose(devnull);
        scene_free(&s);
    }
    CHECK((double)(clock() - start) / CLOCKS_PER_SEC < 5.0);
}

/* RibConfig.report takes the messages instead of the diagnostic stream:
 * where each one is and its text alone, and the scene still counts it. */
static char report_log[512];
static void report_collect(void *user, const char *file, int line, int is_error,
                           const char *message)
{
    size_t n = strlen(report_log);
    snprintf(report_log + n, sizeof report_log - n, "%s|%d|%s|%s\n", file, line,
             is_error ? "error" : "warning", message);
}

TEST(rib_report_hook)
{
    const char *text = "WorldBegin\nSphere 1\nFoo 2\nWorldEnd\n";
    Scene s;
    scene_init(&s);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.report = report_collect;
    report_log[0] = 0;
    CHECK(rib_parse_mem(&s, text, strlen(text), "hook.rib", &cfg) == -1);
    CHECK_STR(report_log, "hook.rib|2|error|'Sphere' expects 4 numbers\n"
                          "hook.rib|3|warning|unknown request 'Foo' (skipped)\n");
    CHECK(s.nerrors == 1 && s.nwarnings == 1);
    scene_free(&s);
}

int main(void)
{
    RUN(mat4_rotate_z_90);
    RUN(mat4_mul_order);
    RUN(mat4_invert_random_product);
    RUN(mat4_invert_is_scale_invariant);
    RUN(mat4_normal_inverse_transpose);
    RUN(rib_options);
    RUN(rib_threads_override);
    RUN(rib_display);
    RUN(rib_searchpath);
    RUN(rib_transforms);
    RUN(rib_transform_identity_stack);
    RUN(rib_attributes);
    RUN(rib_orientation_handedness);
    RUN(rib_attribute_defaults_and_sharing);
    RUN(rib_sphere);
    RUN(rib_polygon_quad);
    RUN(rib_polygon_triangle_and_ngon);
    RUN(rib_pointspolygons);
    RUN(rib_declare);
    RUN(rib_lexer);
    RUN(rib_lexer_nan);
    RUN(rib_empty_points);
    RUN(rib_detail_range);
    RUN(rib_unknown_request);
    RUN(rib_malformed);
    RUN(rib_keeps_going_after_errors);
    RUN(rib_bad_arguments_skip_request);
    RUN(rib_unclosed_blocks);
    RUN(rib_frames);
    RUN(rib_missing_file);
    RUN(rib_file_and_missing_shader);
    RUN(rib_surface_shaders);
    RUN(rib_fuzz);
    RUN(rib_report_hook);
    CHECK_EXIT();
}
