/* test_rib_requests.c: the RIB requests beyond the first reader: block
 * structure (SolidBegin, MotionBegin, ObjectBegin/ObjectInstance,
 * ReadArchive), the camera and imaging options (FrameAspectRatio,
 * CropWindow, Exposure, Quantize, PixelFilter names and widths), Skew and
 * Perspective, Matte, GeneralPolygon, value checks with file:line, and the
 * cap on warnings. */
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include "check.h"
#include "rib_env.h"
#include "../../render/hider.h"

static int count(const Env *e, const char *needle)
{
    int n = 0;
    for (const char *p = e->diag; p && (p = strstr(p, needle)); p++)
        n++;
    return n;
}

static void xf(const Prim *p, float x, float y, float z, float out[3])
{
    float in[3] = {x, y, z};
    mat4_point(&p->obj_to_camera, in, out);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* ---- blocks ------------------------------------------------------------- */

TEST(solid_blocks_render_their_primitives)
{
    Env e;
    env_parse(&e, "WorldBegin\nSolidBegin \"union\"\nSolidBegin \"primitive\"\n"
                  "Sphere 1 -1 1 360\nSolidEnd\nSolidBegin \"primitive\"\nTranslate 1 0 0\n"
                  "Sphere 1 -1 1 360\nSolidEnd\nSolidEnd\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 2);
    CHECK(has(&e, "t.rib:2: warning: solid modelling is not supported"));
    CHECK(!has(&e, "unknown request"));
    env_free(&e);
    env_parse(&e, "WorldBegin\nSolidBegin \"xor\"\nSolidEnd\nWorldEnd\n");
    CHECK(has(&e, "t.rib:2: error: unknown solid operation 'xor'"));
    CHECK(has(&e, "t.rib:3: error: 'SolidEnd' without a matching 'SolidBegin'"));
    env_free(&e);
    env_parse(&e, "WorldBegin\nSolidBegin \"primitive\"\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:4: warning: 'SolidBegin' at line 2 is not closed before 'WorldEnd'"));
    CHECK(e.prims_at_end == 1);
    env_free(&e);
}

TEST(motion_blocks_use_the_first_time)
{
    Env e;
    env_parse(&e, "WorldBegin\nMotionBegin [0 1]\nTranslate 1 0 0\nTranslate 5 0 0\nMotionEnd\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1 && !has(&e, "warning"));
    if (e.s.prims.len == 1)
        CHECK_NEAR(e.s.prims.data[0].obj_to_camera.m[3][0], 1, 0);
    env_free(&e);
    /* geometry in motion: one primitive, the first */
    env_parse(&e, "WorldBegin\nMotionBegin [0 0.5 1]\nSphere 1 -1 1 360\nSphere 2 -2 2 360\n"
                  "Sphere 3 -3 3 360\nMotionEnd\nWorldEnd\n");
    CHECK(e.prims_at_end == 1);
    if (e.s.prims.len == 1)
        CHECK_NEAR(e.s.prims.data[0].u.sphere.radius, 1, 0);
    env_free(&e);
    env_parse(&e, "WorldBegin\nMotionBegin [0 1]\nTranslate 1 0 0\nMotionEnd\n"
                  "MotionBegin [0 1]\nMotionBegin [0 1]\nMotionEnd\nMotionEnd\n"
                  "MotionBegin 0 1\nWorldEnd\n");
    CHECK(has(&e, "t.rib:4: warning: the 'MotionBegin' at line 2 has 2 times but 1 request"));
    CHECK(has(&e, "t.rib:6: error: 'MotionBegin' inside the 'MotionBegin' at line 5"));
    CHECK(has(&e, "t.rib:8: error: 'MotionEnd' without a matching 'MotionBegin'"));
    CHECK(has(&e, "t.rib:9: error: 'MotionBegin' expects an array"));
    env_free(&e);
    /* an unclosed block ends at the next block request, with an error */
    env_parse(&e, "WorldBegin\nMotionBegin [0 1]\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:4: error: 'MotionBegin' at line 2 is not closed before 'WorldEnd'"));
    CHECK(e.worlds == 1 && e.prims_at_end == 1);
    env_free(&e);
}

TEST(objects_are_instanced_with_the_current_state)
{
    Env e;
    env_parse(&e, "WorldBegin\nObjectBegin \"box\"\nTranslate 0 2 0\nSphere 1 -1 1 360\n"
                  "ObjectEnd\nObjectBegin 3\nSphere 0.5 -0.5 0.5 360\nObjectEnd\n"
                  "AttributeBegin\nColor 1 0 0\nTranslate 10 0 0\nObjectInstance \"box\"\n"
                  "AttributeEnd\nColor 0 1 0\nObjectInstance 3\nObjectInstance \"box\"\n"
                  "Sphere 2 -2 2 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 4);
    if (e.s.prims.len == 4) {
        const Prim *p = e.s.prims.data;
        float c[3];
        xf(&p[0], 0, 0, 0, c);
        CHECK_NEAR(c[0], 10, 0);
        CHECK_NEAR(c[1], 2, 0);
        CHECK_NEAR(p[0].attr->color[1], 0, 0);
        CHECK_NEAR(p[1].u.sphere.radius, 0.5, 0);
        CHECK_NEAR(p[1].attr->color[1], 1, 0);
        xf(&p[2], 0, 0, 0, c);
        CHECK_NEAR(c[0], 0, 0);
        CHECK_NEAR(c[1], 2, 0);
        /* the object's Translate stays inside it */
        xf(&p[3], 0, 0, 0, c);
        CHECK_NEAR(c[1], 0, 0);
        CHECK(p[0].attr->source_line == 4);
    } else {
        CHECK(0);
    }
    env_free(&e);
    env_parse(&e, "WorldBegin\nObjectInstance 9\nObjectEnd\nObjectBegin 1\nFormat 10 10 1\n"
                  "Polygon \"P\" [0 0 0 1 0 0]\nObjectEnd\nObjectInstance 1\nWorldEnd\n");
    CHECK(has(&e, "t.rib:2: error: 'ObjectInstance': no object has the handle '9'"));
    CHECK(has(&e, "t.rib:3: error: 'ObjectEnd' without a matching 'ObjectBegin'"));
    CHECK(has(&e, "t.rib:5: error: 'Format' inside the 'ObjectBegin' at line 4"));
    /* an error in an object's request names its line at every instance */
    CHECK(has(&e, "t.rib:6: error: 'Polygon' needs at least 3 points"));
    env_free(&e);
    /* an object that instances its own handle is stopped */
    env_parse(&e, "WorldBegin\nObjectBegin 1\nSphere 1 -1 1 360\nObjectEnd\n"
                  "ObjectBegin 1\nObjectInstance 1\nObjectEnd\nObjectInstance 1\nWorldEnd\n");
    CHECK(has(&e, "nested more than 100 deep"));
    env_free(&e);
    /* an instance in a motion block is one request: all of it, or none */
    env_parse(&e, "WorldBegin\nObjectBegin 1\nSphere 1 -1 1 360\nSphere 2 -2 2 360\nObjectEnd\n"
                  "MotionBegin [0 1]\nObjectInstance 1\nObjectInstance 1\nMotionEnd\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 2 && !has(&e, "warning"));
    env_free(&e);
    env_parse(&e, "WorldBegin\nObjectBegin 1\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:4: error: 'ObjectBegin' at line 2 is not closed before 'WorldEnd'"));
    CHECK(e.worlds == 1 && e.prims_at_end == 0);
    env_free(&e);
}

TEST(read_archive)
{
    char dir[] = "/tmp/test_ribreq_XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char top[300], sub[300], bad[300], self[300];
    snprintf(top, sizeof top, "%s/top.rib", dir);
    snprintf(sub, sizeof sub, "%s/part.rib", dir);
    snprintf(bad, sizeof bad, "%s/bad.rib", dir);
    snprintf(self, sizeof self, "%s/self.rib", dir);
    write_file(sub, "Color 1 0 0\nSphere 1 -1 1 360\n");
    write_file(bad, "\n\nSphere 1 -1\n");
    write_file(self, "ReadArchive \"self.rib\"\n");
    /* relative names are found beside the including file */
    write_file(top, "WorldBegin\nReadArchive \"part.rib\"\nSphere 2 -2 2 360\n"
                    "ReadArchive \"bad.rib\"\nReadArchive \"nosuch.rib\"\nWorldEnd\n");
    Env e;
    env_parse_path(&e, top);
    CHECK(e.prims_at_end == 2);
    if (e.s.prims.len == 2)
        CHECK_NEAR(e.s.prims.data[1].attr->color[1], 0, 0);   /* inline: the attributes stay */
    char want[400];
    snprintf(want, sizeof want, "%s:3: error: 'Sphere' expects 4 numbers", bad);
    CHECK(has(&e, want));
    snprintf(want, sizeof want, "%s:5: error: 'ReadArchive': cannot read 'nosuch.rib'", top);
    CHECK(has(&e, want));
    env_free(&e);
    write_file(top, "ReadArchive \"self.rib\"\n");
    env_parse_path(&e, top);
    CHECK(has(&e, "'ReadArchive' of 'self.rib' nested more than 100 deep"));
    CHECK(count(&e, "error") == 1);
    env_free(&e);
    unlink(top), unlink(sub), unlink(bad), unlink(self);
    rmdir(dir);
}

/* ---- options ------------------------------------------------------------- */

TEST(imaging_options)
{
    Env e;
    env_parse(&e, "Format 64 48 1\nFrameAspectRatio 2\nCropWindow 0.25 0.75 0 0.5\n"
                  "Exposure 2 2.2\nQuantize \"rgba\" 4095 0 4095 0.5\nWorldBegin\nWorldEnd\n");
    const Options *o = &e.s.opt;
    CHECK_NEAR(o->exposure[0], 2, 0);
    CHECK_NEAR(o->exposure[1], 2.2, 1e-6);
    CHECK(o->have_quantize && o->quantize[0] == 4095);
    CHECK(o->have_screenwindow == 2);
    CHECK_NEAR(o->screenwindow[0], -2, 0);
    CHECK_NEAR(o->screenwindow[3], 1, 0);
    CHECK(has(&e, "t.rib:6: warning: 'FrameAspectRatio' 2 differs"));
    int rc[4];
    options_crop_rect(o, rc);
    CHECK(rc[0] == 16 && rc[2] == 47 && rc[1] == 0 && rc[3] == 23);
    env_free(&e);
    env_parse(&e, "Exposure 1 0\nQuantize \"rgb\" 255 0 255 0.5\nCropWindow 0.5 0.5 0 1\n"
                  "Quantize \"z\" 0 0 0 0\nFrameAspectRatio -1\n");
    CHECK(has(&e, "t.rib:1: error: 'Exposure' needs gain >= 0 and gamma > 0"));
    CHECK(has(&e, "t.rib:2: error: 'Quantize' type 'rgb'"));
    CHECK(has(&e, "t.rib:3: error: 'CropWindow' 0.5 0.5 0 1 is empty"));
    CHECK(has(&e, "t.rib:4: warning: 'Quantize' \"z\" is not supported"));
    CHECK(has(&e, "t.rib:5: error: 'FrameAspectRatio' -1 must be positive"));
    env_free(&e);
}

TEST(pixel_filters)
{
    static const struct { const char *name; FilterType f; } known[] = {
        {"sinc", FILTER_SINC}, {"mitchell", FILTER_MITCHELL},
        {"separable-catmull-rom", FILTER_SEPCATMULLROM},
        {"blackman-harris", FILTER_BLACKMANHARRIS}, {"disk", FILTER_DISK},
    };
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++) {
        char rib[128];
        snprintf(rib, sizeof rib, "PixelFilter \"%s\" 3 3\n", known[i].name);
        Env e;
        env_parse(&e, rib);
        CHECK(e.rc == 0 && e.s.opt.filter == known[i].f && !has(&e, "warning"));
        env_free(&e);
    }
    Env e;
    env_parse(&e, "PixelFilter \"bessel\" 3 3\nPixelFilter \"gaussian\" 100 100\n");
    CHECK(e.rc == 0 && e.s.opt.filter == FILTER_GAUSSIAN);
    CHECK(has(&e, "t.rib:1: warning: unknown pixel filter 'bessel' (using \"gaussian\")"));
    CHECK(has(&e, "t.rib:2: warning: 'PixelFilter' width 100 is clamped to 16"));
    CHECK_NEAR(e.s.opt.filter_width[0], 16, 0);
    env_free(&e);
    /* too narrow for the samples: widened at WorldBegin, warned at the filter */
    env_parse(&e, "PixelSamples 1 1\nPixelFilter \"box\" 0.5 0.5\nWorldBegin\nWorldEnd\n");
    CHECK(has(&e, "t.rib:2: warning: 'PixelFilter' x width 0.5 is narrower"));
    CHECK_NEAR(e.s.opt.filter_width[0], 1, 0);
    CHECK_NEAR(e.s.opt.filter_width[1], 1, 0);
    env_free(&e);
    env_parse(&e, "PixelSamples 4 3\nPixelFilter \"box\" 0.5 0.4\nWorldBegin\nWorldEnd\n");
    CHECK(!has(&e, "narrower"));
    env_free(&e);
    /* the weights: centred sinc 1, its first zero at 1 pixel; the cubics
     * vanish at their edge; blackman-harris and disk inside their support */
    CHECK_NEAR(filter_weight(FILTER_SINC, 4, 4, 0, 0), 1, 1e-6);
    CHECK_NEAR(filter_weight(FILTER_SINC, 4, 4, 1, 0), 0, 1e-6);
    CHECK(filter_weight(FILTER_SINC, 4, 4, 1.5f, 0) < 0);
    CHECK_NEAR(filter_weight(FILTER_MITCHELL, 4, 4, 0, 0), (8.0 / 9.0) * (8.0 / 9.0), 1e-6);
    CHECK_NEAR(filter_weight(FILTER_SEPCATMULLROM, 4, 4, 1, 0), 0, 1e-6);
    CHECK_NEAR(filter_weight(FILTER_BLACKMANHARRIS, 4, 4, 0, 0), 1, 1e-4);
    CHECK(filter_weight(FILTER_DISK, 2, 2, 0.75f, 0.75f) == 0 &&
          filter_weight(FILTER_DISK, 2, 2, 0.6f, 0) == 1);
}

/* ---- transforms ---------------------------------------------------------- */

TEST(skew_and_perspective)
{
    Env e;
    /* 45 degrees from y toward x: y shears onto x by its own length */
    env_parse(&e, "WorldBegin\nSkew 45 0 1 0 1 0 0\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 1);
    if (e.s.prims.len == 1) {
        float c[3];
        xf(&e.s.prims.data[0], 0, 2, 0, c);
        CHECK_NEAR(c[0], 2, 1e-5);
        CHECK_NEAR(c[1], 2, 1e-5);
        xf(&e.s.prims.data[0], 3, 0, 1, c);
        CHECK_NEAR(c[0], 3, 1e-5);
        CHECK_NEAR(c[2], 1, 1e-5);
    }
    env_free(&e);
    env_parse(&e, "Skew 90 0 1 0 1 0 0\nSkew 10 0 0 0 1 0 0\n");
    CHECK(has(&e, "t.rib:1: error: 'Skew' angle 90 must lie between"));
    CHECK(has(&e, "t.rib:2: error: 'Skew' about a zero axis"));
    env_free(&e);
    /* Perspective 90: x / z */
    env_parse(&e, "WorldBegin\nPerspective 90\nSphere 1 -1 1 360\nWorldEnd\nPerspective 0\n");
    if (e.s.prims.len == 1) {
        float c[3];
        xf(&e.s.prims.data[0], 2, 1, 4, c);
        CHECK_NEAR(c[0], 0.5, 1e-6);
        CHECK_NEAR(c[1], 0.25, 1e-6);
    } else {
        CHECK(0);
    }
    CHECK(has(&e, "t.rib:5: error: 'Perspective' fov 0 must lie in (0, 180)"));
    env_free(&e);
}

/* ---- attributes and geometry --------------------------------------------- */

TEST(matte_and_opacity)
{
    Env e;
    env_parse(&e, "WorldBegin\nMatte 1\nOpacity 1.5 -0.5 0.5\nSphere 1 -1 1 360\nMatte 2\n"
                  "WorldEnd\n");
    CHECK(e.s.prims.len == 1);
    if (e.s.prims.len == 1) {
        const Attributes *a = e.s.prims.data[0].attr;
        CHECK(a->matte == 1);
        CHECK(a->opacity[0] == 1 && a->opacity[1] == 0 && a->opacity[2] == 0.5f);
    }
    CHECK(has(&e, "t.rib:3: warning: 'Opacity' 1.5 -0.5 0.5 is outside [0, 1] (clamped)"));
    CHECK(has(&e, "t.rib:5: error: 'Matte' must be 0 or 1"));
    env_free(&e);
    /* the hider: a matte fragment hides what is behind, adds nothing */
    SlArena a = {0};
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 1, 1, 1, 1, 0.0f, 100.0f);
    float red[3] = {1, 0, 0}, one[3] = {1, 1, 1}, half[3] = {0.5f, 0.5f, 0.5f}, rgba[4];
    hider_add(&hb, 0, 10, red, one);
    hider_add_matte(&hb, 0, 5, half, half, 1);
    hider_resolve(&hb, 0, rgba);
    CHECK_NEAR(rgba[0], 0.5, 1e-6);     /* half the red shows through the matte */
    CHECK_NEAR(rgba[3], 0.5, 1e-6);
    hider_add_matte(&hb, 0, 2, red, one, 1);
    hider_resolve(&hb, 0, rgba);
    CHECK(rgba[0] == 0 && rgba[1] == 0 && rgba[3] == 0);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(general_polygon)
{
    Env e;
    /* an L of 6 vertices: 4 triangles; the fan from vertex 0 would make
     * one that covers the notch (centroid outside the L) */
    env_parse(&e, "WorldBegin\nGeneralPolygon [6] \"P\" [0 0 0  2 0 0  2 1 0  1 1 0  1 2 0  0 2 0]\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 4 && !has(&e, "warning"));
    for (int i = 0; i < e.s.prims.len; i++) {
        const Prim *p = &e.s.prims.data[i];
        float cx = 0, cy = 0;
        for (int k = 0; k < 3; k++)
            cx += p->u.patch.P[k][0] / 3, cy += p->u.patch.P[k][1] / 3;
        CHECK(!(cx > 1 && cy > 1));
    }
    env_free(&e);
    env_parse(&e, "WorldBegin\nGeneralPolygon [4 3] \"P\" [0 0 0 4 0 0 4 4 0 0 4 0 1 1 0 2 1 0 "
                  "1 2 0]\nGeneralPolygon [4 3] \"P\" [0 0 0]\nWorldEnd\n");
    /* the hole is cut: outline and hole joined by a bridge walked both
     * ways make a loop of 4 + 3 + 2 vertices, 7 triangles */
    CHECK(e.prims_at_end == 7);
    CHECK(!has(&e, "holes are not cut"));
    CHECK(has(&e, "t.rib:3: error: 'GeneralPolygon': the loops add up to 7 vertices"));
    env_free(&e);
}

TEST(value_checks)
{
    Env e;
    env_parse(&e, "Format 64.7 48.2 1\nFormat 64 48 1e7\nSides 1\n"
                  "WorldBegin\nAttribute \"displacementbound\" \"sphere\" [-1]\n"
                  "Polygon \"P\" [0 0 1e30  1 0 1e30  1 1 1e30]\n"
                  "PatchMesh \"bilinear\" 2 \"loop\" 2 \"nonperiodic\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"
                  "PatchMesh \"bicubic\" 5 \"periodic\" 4 \"nonperiodic\" \"P\" [0 0 0 1 0 0 2 0 0 "
                  "3 0 0 4 0 0 0 1 0 1 1 0 2 1 0 3 1 0 4 1 0 0 2 0 1 2 0 2 2 0 3 2 0 4 2 0 0 3 0 "
                  "1 3 0 2 3 0 3 3 0 4 3 0]\nSphere 1e30 -1e30 1e30 360\nWorldEnd\n");
    CHECK(has(&e, "t.rib:1: warning: 'Format' resolution 64.7 x 48.2 is not whole pixels"));
    CHECK(e.s.opt.xres == 65 && e.s.opt.yres == 48);
    CHECK(has(&e, "t.rib:2: error: 'Format' pixel aspect ratio 1e+07 is too large"));
    CHECK(has(&e, "t.rib:5: warning: 'displacementbound' 'sphere' -1 is negative"));
    CHECK(has(&e, "t.rib:6: warning: 'Polygon': point 0 lies at 1e+30 in camera space"));
    CHECK(has(&e, "t.rib:7: error: 'PatchMesh' u wrap 'loop' is neither"));
    CHECK(has(&e, "t.rib:8: error: 'PatchMesh': 5 points in a periodic u do not fit the basis step 3"));
    CHECK(has(&e, "t.rib:9: warning: 'Sphere': point 0 lies at"));
    env_free(&e);
}

TEST(display_modes)
{
    Env e;
    env_parse(&e, "Display \"a.exr\" \"openexr\" \"a\"\nDisplay \"+b.exr\" \"openexr\" \"az\"\n"
                  "Display \"+c.exr\" \"openexr\" \"rgbz\"\nDisplay \"+d.exr\" \"openexr\" \"rgbaz\"\n"
                  "Display \"+e.exr\" \"openexr\" \"nosuch\"\nDisplay \"+f.exr\" \"openexr\" \"t\"\n"
                  "Display \"+g.exr\" \"openexr\" \"N\"\nDisplay \"+h.exr\" \"openexr\" \"za\"\n"
                  "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.s.opt.displays.len == 8);
    CHECK(e.s.opt.aovs.len == 4);   /* nosuch, t, N, and "za" (not a standard mode) */
    CHECK(has(&e, "t.rib:5: warning: output variable 'nosuch' of 'Display' \"e.exr\""));
    CHECK(has(&e, "t.rib:8: warning: output variable 'za'"));
    CHECK(!has(&e, "variable 't'") && !has(&e, "variable 'N'"));
    if (e.s.opt.displays.len == 8) {
        CHECK(e.s.opt.displays.data[5].var_channels[0] == 1);
        CHECK(e.s.opt.displays.data[6].var_channels[0] == 3);
    }
    env_free(&e);
}

/* A frame's output variables are its own: FrameEnd gives back the ones
 * before it (and frees the frame's, which LeakSanitizer checks under make
 * asan), frame after frame. */
TEST(frames_keep_their_output_variables)
{
    Env e;
    env_parse(&e, "Display \"a.exr\" \"openexr\" \"N\"\n"
                  "FrameBegin 1\nDisplay \"+b.exr\" \"openexr\" \"t\"\nDisplay \"+c.exr\" \"openexr\" \"s\"\n"
                  "WorldBegin\nWorldEnd\nFrameEnd\n"
                  "FrameBegin 2\nDisplay \"+d.exr\" \"openexr\" \"Ng\"\nWorldBegin\nWorldEnd\nFrameEnd\n");
    CHECK(e.rc == 0 && e.worlds == 2);
    CHECK(e.s.opt.aovs.len == 1 && e.s.opt.displays.len == 1);
    if (e.s.opt.aovs.len == 1)
        CHECK(strcmp(e.s.opt.aovs.data[0], "N") == 0);
    env_free(&e);
}

TEST(warnings_are_capped)
{
    size_t n = 5000 * 16 + 64;
    char *rib = malloc(n), *p = rib;
    p += sprintf(p, "WorldBegin\n");
    for (int i = 0; i < 5000; i++)
        p += sprintf(p, "AttributeBegin\n");
    sprintf(p, "WorldEnd\n");
    Env e;
    env_parse(&e, rib);
    CHECK(e.s.nwarnings == 5000);
    CHECK(count(&e, "\n") == 101);
    CHECK(has(&e, "warning: more than 100 warnings: further warnings not shown"));
    env_free(&e);
    free(rib);
}

int main(void)
{
    RUN(solid_blocks_render_their_primitives);
    RUN(motion_blocks_use_the_first_time);
    RUN(objects_are_instanced_with_the_current_state);
    RUN(read_archive);
    RUN(imaging_options);
    RUN(pixel_filters);
    RUN(skew_and_perspective);
    RUN(matte_and_opacity);
    RUN(general_polygon);
    RUN(value_checks);
    RUN(display_modes);
    RUN(frames_keep_their_output_variables);
    RUN(warnings_are_capped);
    CHECK_EXIT();
}
