/* test_rib_compat.c: RIB as PRMan and BMRT scenes write it: Format's
 * device defaults, trace depth clamped, the requests read for their
 * checks (Hider, Shutter, DepthOfField, ShadingInterpolation) and
 * CoordSysTransform, PRMan's and BMRT's visibility and shadow attributes;
 * each value rendrib cannot honour is a located warning saying what it
 * does instead; unmatched block ends, old spellings, the standard names'
 * classes, height fields, inline archives and quality hints. */
#include <stdlib.h>
#include "check.h"
#include "rib_env.h"
#include "../../render/primvar.h"

TEST(format_device_defaults)
{
    Env e;
    env_parse(&e, "Format 320 200 -1\n");
    CHECK(e.rc == 0 && e.s.opt.xres == 320 && e.s.opt.yres == 200);
    CHECK_NEAR(e.s.opt.pixel_aspect, 1, 0);
    CHECK(!has(&e, "warning") && !has(&e, "error"));
    env_free(&e);
    env_parse(&e, "Format 100 100 2\nFormat -1 0 0\n");
    CHECK(e.rc == 0 && e.s.opt.xres == 640 && e.s.opt.yres == 480);
    CHECK_NEAR(e.s.opt.pixel_aspect, 1, 0);
    env_free(&e);
}

TEST(trace_maxdepth_clamped)
{
    Env e;
    env_parse(&e, "Option \"trace\" \"maxdepth\" [20]\n");
    CHECK(e.rc == 0 && e.s.opt.trace_maxdepth == SHADE_DEPTH_LIMIT);
    CHECK(has(&e, "t.rib:1: warning: 'trace' 'maxdepth' 20 is outside 0..8 (clamped to 8)"));
    env_free(&e);
    env_parse(&e, "Option \"trace\" \"maxdepth\" [-3]\n");
    CHECK(e.rc == 0 && e.s.opt.trace_maxdepth == 0 && has(&e, "(clamped to 0)"));
    env_free(&e);
    env_parse(&e, "Option \"trace\" \"maxdepth\" [6]\n");
    CHECK(e.rc == 0 && e.s.opt.trace_maxdepth == 6 && !has(&e, "warning"));
    env_free(&e);
}

TEST(hider_parameters)
{
    Env e;
    env_parse(&e, "Hider \"hidden\" \"jitter\" [1] \"depthfilter\" \"min\"\n"
                  "Hider \"hidden\" \"int jitter\" [0]\nHider \"hidden\" \"depthfilter\" \"midpoint\"\n"
                  "Hider \"raytrace\"\nHider \"hidden\" \"wobble\" [1]\n");
    CHECK(e.rc == 0 && !has(&e, "t.rib:1:"));
    CHECK(has(&e, "t.rib:2: warning: 'Hider' \"jitter\" 0: samples stay jittered"));
    CHECK(has(&e, "t.rib:3: warning: 'Hider' \"depthfilter\" \"midpoint\" is not supported"));
    CHECK(has(&e, "t.rib:4: warning: 'Hider' \"raytrace\" is not supported (using \"hidden\")"));
    CHECK(has(&e, "t.rib:5: warning: unknown 'Hider' parameter 'wobble'"));
    CHECK(!has(&e, "unknown request"));
    env_free(&e);
}

TEST(shutter_and_depth_of_field)
{
    Env e;
    env_parse(&e, "Shutter 0 1\nDepthOfField\nDepthOfField 2.8 0.05 3\nDepthOfField 4 0.05 3\n"
                  "Shutter 1 0\nDepthOfField 0 1 1\nShutter 0\n");
    CHECK(e.rc == -1 && !has(&e, "t.rib:1:") && !has(&e, "t.rib:2:"));
    CHECK(has(&e, "t.rib:3: warning: depth of field is not rendered"));
    CHECK(!has(&e, "t.rib:4:"));
    CHECK(has(&e, "t.rib:5: warning: 'Shutter' closes at 0 before it opens at 1"));
    CHECK(has(&e, "t.rib:6: error: 'DepthOfField' 0 1 1: fstop"));
    CHECK(has(&e, "t.rib:7: error: 'Shutter' expects 2 numbers"));
    env_free(&e);
}

TEST(shading_interpolation)
{
    Env e;
    env_parse(&e, "ShadingInterpolation \"smooth\"\nShadingInterpolation \"constant\"\n"
                  "ShadingInterpolation \"constant\"\nShadingInterpolation \"wavy\"\n");
    CHECK(e.rc == 0 && !has(&e, "t.rib:1:") && !has(&e, "t.rib:3:"));
    CHECK(has(&e, "t.rib:2: warning: 'ShadingInterpolation' \"constant\" is not supported"));
    CHECK(has(&e, "t.rib:4: warning: unknown 'ShadingInterpolation' 'wavy' (using \"smooth\")"));
    env_free(&e);
}

TEST(coordsys_transform)
{
    Env e;
    env_parse(&e, "Translate 0 0 5\nWorldBegin\nAttributeBegin\nTranslate 1 2 3\n"
                  "CoordinateSystem \"here\"\nAttributeEnd\nAttributeBegin\nScale 9 9 9\n"
                  "CoordSysTransform \"here\"\nSphere 1 -1 1 360\nAttributeEnd\n"
                  "CoordSysTransform \"nowhere\"\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1);
    CHECK_NEAR(e.last_xform.m[3][0], 1, 1e-6);
    CHECK_NEAR(e.last_xform.m[3][1], 2, 1e-6);
    CHECK_NEAR(e.last_xform.m[3][2], 8, 1e-6);
    CHECK_NEAR(e.last_xform.m[0][0], 1, 1e-6);
    CHECK(has(&e, "t.rib:12: warning: 'CoordSysTransform': no coordinate system 'nowhere'"));
    env_free(&e);
    env_parse(&e, "Translate 0 0 5\nWorldBegin\nTranslate 4 0 0\nCoordSysTransform \"world\"\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1);
    CHECK_NEAR(e.last_xform.m[3][0], 0, 1e-6);
    CHECK_NEAR(e.last_xform.m[3][2], 5, 1e-6);
    env_free(&e);
}

/* The attributes of the scene's last primitive after `attrs`. */
static const Attributes *attrs_after(Env *e, const char *attrs)
{
    char rib[512];
    snprintf(rib, sizeof rib, "WorldBegin\n%s\nSphere 1 -1 1 360\nWorldEnd\n", attrs);
    env_parse(e, rib);
    return e->s.prims.len ? e->s.prims.data[e->s.prims.len - 1].attr : NULL;
}

TEST(visibility_as_prman_and_bmrt_write_it)
{
    Env e;
    const Attributes *at = attrs_after(&e, "Attribute \"visibility\" \"string transmission\" [\"opaque\"]");
    CHECK(e.rc == 0 && at && at->visible_trace == 1 && at->visible_camera == 1 &&
          at->transmission == TRANSMIT_OPAQUE && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"visibility\" \"string transmission\" \"transparent\"");
    CHECK(e.rc == 0 && at && at->visible_trace == 1 && at->transmission == TRANSMIT_TRANSPARENT &&
          !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"visibility\" \"transmission\" [\"Os\"]");
    CHECK(e.rc == 0 && at && at->transmission == TRANSMIT_OS && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"visibility\" \"transmission\" [\"shader\"]");
    CHECK(e.rc == 0 && at && at->transmission == TRANSMIT_SHADER && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"visibility\" \"transmission\" [0]");
    CHECK(e.rc == 0 && at && at->visible_trace == 1 && at->transmission == TRANSMIT_TRANSPARENT);
    env_free(&e);
    at = attrs_after(&e, "Attribute \"visibility\" \"trace\" [0]");
    CHECK(e.rc == 0 && at && at->visible_trace == 0 && at->transmission == TRANSMIT_OS);
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"casts_shadows\" [\"opaque\"]");
    CHECK(e.rc == 0 && at && at->transmission == TRANSMIT_OPAQUE && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"casts_shadows\" [\"shade\"]");
    CHECK(e.rc == 0 && at && at->transmission == TRANSMIT_SHADER && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"string casts_shadows\" [\"sometimes\"]");
    CHECK(e.rc == 0 && at && at->transmission == TRANSMIT_OPAQUE);
    CHECK(has(&e, "t.rib:2: warning: unknown 'render' 'casts_shadows' value 'sometimes' (taken as \"opaque\")"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"integer visibility\" [1]");
    CHECK(e.rc == 0 && at && at->visible_camera == 1 && at->visible_trace == 0 &&
          at->transmission == TRANSMIT_TRANSPARENT && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"visibility\" [6]");
    CHECK(e.rc == 0 && at && at->visible_camera == 0 && at->visible_trace == 1 &&
          at->transmission == TRANSMIT_OS && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"render\" \"visibility\" [5]");
    CHECK(e.rc == 0 && at && at->visible_camera == 1 && at->visible_trace == 0 &&
          at->transmission == TRANSMIT_OS && !has(&e, "warning"));
    env_free(&e);
    at = attrs_after(&e, "Attribute \"light\" \"shadows\" [\"on\"]");
    CHECK(e.rc == 0 && at && at->light_shadows == 1);
    env_free(&e);
    at = attrs_after(&e, "Attribute \"light\" \"shadows\" [\"maybe\"]");
    CHECK(e.rc == 0 && at && at->light_shadows == 0 && has(&e, "'light' 'shadows' 'maybe' is neither"));
    env_free(&e);
}

/* An unmatched TransformEnd or AttributeEnd undoes nothing: a warning, and
 * the rest of the scene is read. */
TEST(unmatched_ends_are_skipped)
{
    Env e;
    env_parse(&e, "WorldBegin\nTransformEnd\nAttributeEnd\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1);
    CHECK(has(&e, "t.rib:2: warning: 'TransformEnd' without a matching 'TransformBegin' (ignored)"));
    CHECK(has(&e, "t.rib:3: warning: 'AttributeEnd' without a matching 'AttributeBegin' (ignored)"));
    env_free(&e);
}

/* Old spellings and values PRMan took: "nowrap"/"wrap", Quantize of an
 * output variable, an unknown string parameter of a shader. */
TEST(old_spellings_warn_and_render)
{
    Env e;
    env_parse(&e, "WorldBegin\nPatchMesh \"bilinear\" 2 \"nowrap\" 3 \"nonperiodic\" \"P\" "
                  "[0 0 0 1 0 0 0 1 0 1 1 0 0 2 0 1 2 0]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 2);
    CHECK(has(&e, "t.rib:2: warning: 'PatchMesh' u wrap 'nowrap' taken as \"nonperiodic\""));
    env_free(&e);
    env_parse(&e, "Quantize \"Cs\" 255 0 255 0\n");
    CHECK(e.rc == 0 && has(&e, "'Quantize' of the output variable 'Cs' is not supported"));
    env_free(&e);
    env_parse(&e, "WorldBegin\nLightSource \"pointlight\" 1 \"string nosuch\" [\"s.map\"]\n"
                  "WorldEnd\n");
    CHECK(e.rc == 0 && e.s.nerrors == 0);
    CHECK(has(&e, "t.rib:2: warning: shader 'pointlight': shader 'pointlight' has no parameter "
                  "'nosuch' (ignored)"));
    env_free(&e);
}

/* The standard names carry RISpec's class: "Cs" on a sphere is varying
 * (one colour per corner), not uniform. */
TEST(standard_names_have_their_class)
{
    Env e;
    env_parse(&e, "WorldBegin\nSphere 1 -1 1 360 \"Cs\" [1 0 0 0 0 1 1 0 0 0 1 0]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1);
    if (e.s.prims.len == 1) {
        const Prim *p = &e.s.prims.data[0];
        CHECK(p->npv == 1);
        if (p->npv == 1)
            CHECK(strcmp(p->pv[0].name, "Cs") == 0 && p->pv[0].nvals == 4 && p->pv[0].nf == 3);
    }
    env_free(&e);
    env_parse(&e, "WorldBegin\nSphere 1 -1 1 360 \"Cs\" [1 0 0]\nWorldEnd\n");
    CHECK(e.rc == -1 && has(&e, "varying primitive variable 'Cs' needs 4 values, found 1"));
    env_free(&e);
}

/* "Pz" (a height field): the points spread evenly over x, y in [0,1]. */
TEST(patch_heights)
{
    Env e;
    env_parse(&e, "WorldBegin\nPatch \"bilinear\" \"Pz\" [0 1 2 3]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 1 && !has(&e, "warning"));
    if (e.s.prims.len == 1) {
        const float (*P)[3] = e.s.prims.data[0].u.patch.P;
        CHECK_NEAR(P[0][0], 0, 0); CHECK_NEAR(P[0][1], 0, 0); CHECK_NEAR(P[0][2], 0, 0);
        CHECK_NEAR(P[1][0], 1, 0); CHECK_NEAR(P[1][1], 0, 0); CHECK_NEAR(P[1][2], 1, 0);
        CHECK_NEAR(P[2][0], 0, 0); CHECK_NEAR(P[2][1], 1, 0); CHECK_NEAR(P[2][2], 2, 0);
        CHECK_NEAR(P[3][0], 1, 0); CHECK_NEAR(P[3][1], 1, 0); CHECK_NEAR(P[3][2], 3, 0);
    }
    env_free(&e);
    env_parse(&e, "WorldBegin\nPatchMesh \"bilinear\" 3 \"nonperiodic\" 2 \"nonperiodic\" "
                  "\"Pz\" [0 0 0 1 1 1]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 2);
    if (e.s.prims.len == 2)
        CHECK_NEAR(e.s.prims.data[1].u.patch.P[3][0], 1, 0);
    env_free(&e);
    env_parse(&e, "WorldBegin\nPatch \"bilinear\" \"Pz\" [0 1 2]\nWorldEnd\n");
    CHECK(e.rc == -1 && has(&e, "t.rib:2: error: 'Patch': \"Pz\" needs 4 heights, found 3"));
    env_free(&e);
}

/* ArchiveBegin/ArchiveEnd record requests (options too); ReadArchive of
 * the name plays them in place, each time. */
TEST(inline_archives)
{
    Env e;
    env_parse(&e, "ArchiveBegin \"opts\"\nFormat 20 10 1\nArchiveEnd\n"
                  "ArchiveBegin \"Wave\"\nColor 1 0 0\nSphere 1 -1 1 360\nArchiveEnd\n"
                  "ReadArchive \"opts\"\nWorldBegin\nReadArchive \"Wave\"\nTranslate 0 0 1\n"
                  "ReadArchive \"Wave\"\nWorldEnd\n");
    CHECK(e.rc == 0 && e.prims_at_end == 2 && e.s.opt.xres == 20 && e.s.opt.yres == 10);
    if (e.s.prims.len == 2)
        CHECK_NEAR(e.s.prims.data[1].attr->color[1], 0, 0);
    CHECK(!has(&e, "warning"));
    env_free(&e);
    env_parse(&e, "ArchiveEnd\n");
    CHECK(e.rc == -1 && has(&e, "t.rib:1: error: 'ArchiveEnd' without a matching 'ArchiveBegin'"));
    env_free(&e);
    env_parse(&e, "ArchiveBegin \"a\"\nFormat 20 10 1\n");
    CHECK(has(&e, "warning: 'ArchiveBegin' at line 1 has no 'ArchiveEnd'"));
    CHECK(e.s.opt.xres != 20);
    env_free(&e);
}

/* PRMan's "mpoint" (a point with its own frame, Blobby's Pref) is a known
 * type: a primitive variable of it is ignored with a warning, not an error. */
TEST(mpoint_is_a_known_type)
{
    Env e;
    env_parse(&e, "WorldBegin\nSphere 1 -1 1 360 \"vertex mpoint Pref\" [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 "
                  "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1  1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1  "
                  "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 1);
    CHECK(has(&e, "t.rib:2: warning: 'Sphere' parameter 'Pref': mpoint primitive variables are not "
                  "supported (ignored)"));
    env_free(&e);
}

/* A shading rate finer than the dicer's finest is clamped, with a warning. */
TEST(shading_rate_floor)
{
    Env e;
    env_parse(&e, "WorldBegin\nShadingRate 1e-12\nSphere 1 -1 1 360\nWorldEnd\n");
    CHECK(e.rc == 0 && e.s.prims.len == 1);
    CHECK(has(&e, "t.rib:2: warning: 'ShadingRate' 1e-12 is finer than the finest rate diced, 0.01 "
                  "(clamped)"));
    if (e.s.prims.len == 1)
        CHECK_NEAR(e.s.prims.data[0].attr->shading_rate, SHADING_RATE_MIN, 0);
    env_free(&e);
}

/* Quality hints: accepted, with a warning where nothing honours them. */
TEST(quality_hints)
{
    Env e;
    env_parse(&e, "GeometricApproximation \"flatness\" 0.5\nWorldBegin\n"
                  "GeometricRepresentation \"primitive\"\nWorldEnd\n");
    CHECK(e.rc == 0 && !has(&e, "warning"));
    env_free(&e);
    env_parse(&e, "PixelVariance 0.01\nWorldBegin\nGeometricRepresentation \"lines\"\n"
                  "GeometricApproximation \"tesselation\" 1\nWorldEnd\n");
    CHECK(e.rc == 0);
    CHECK(has(&e, "t.rib:1: warning: 'PixelVariance' is not supported"));
    CHECK(has(&e, "t.rib:3: warning: 'GeometricRepresentation' \"lines\" is not supported"));
    CHECK(has(&e, "t.rib:4: warning: 'GeometricApproximation' \"tesselation\" is not supported"));
    env_free(&e);
    env_parse(&e, "PixelVariance -1\n");
    CHECK(e.rc == -1 && has(&e, "'PixelVariance' -1 must not be negative"));
    env_free(&e);
}

int main(void)
{
    RUN(format_device_defaults);
    RUN(trace_maxdepth_clamped);
    RUN(hider_parameters);
    RUN(shutter_and_depth_of_field);
    RUN(shading_interpolation);
    RUN(coordsys_transform);
    RUN(visibility_as_prman_and_bmrt_write_it);
    RUN(unmatched_ends_are_skipped);
    RUN(old_spellings_warn_and_render);
    RUN(standard_names_have_their_class);
    RUN(patch_heights);
    RUN(inline_archives);
    RUN(quality_hints);
    RUN(shading_rate_floor);
    RUN(mpoint_is_a_known_type);
    CHECK_EXIT();
}
