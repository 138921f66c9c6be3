/* rib.c: the ASCII RIB reader's request side: graphics state, the
 * option, camera, display, structure, transform and attribute requests,
 * the table that dispatches every request, and the driver. The input side
 * (diagnostics, lexer, a request's arguments, typed parameter lists) is
 * rib_args.c; the other requests are rib_shade.c (shaders, lights,
 * textures), rib_geom.c (primitives) and rib_blocks.c (solids, motion,
 * objects, archives); the state they all share is rib_private.h.
 *
 * Arrangement, in reading order:
 *   state      the attribute/transform stack; attributes are copy-on-write
 *              (primitives share one Attributes until something changes)
 *   requests   one handler per request, dispatched by name from one table;
 *              requests that share a handler get the table's variant
 *   driver     reads request after request, skipping unknown ones with a
 *              warning, until the end of the file */
#include <errno.h>
#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include "rib.h"

#ifndef SL_SHADER_DIR
#define SL_SHADER_DIR "shaders"
#endif

#include "rib_private.h"
#include "display.h"
#include "oiio_bridge.h"

/* ---- graphics state -------------------------------------------------- */

Attributes *rib_attr_mut(Rib *r)
{
    if (r->attr_shared) {
        Attributes *a = sl_arena_alloc(&r->scene->arena, sizeof *a);
        *a = *r->attr;
        a->source_file = NULL;
        a->source_line = 0;
        SL_PUSH(r->scene->attrs, a);
        r->attr = a;
        r->attr_shared = 0;
    }
    return r->attr;
}

void rib_push(Rib *r, LevelKind kind)
{
    RibLevel lv = {kind, r->req_line, r->xform, r->xformd, r->attr};
    SL_PUSH(r->stack, lv);
    r->attr_shared = 1;
}

static const char *rib_level_name(LevelKind k)
{
    switch (k) {
    case LV_ATTRIBUTE: return "AttributeBegin";
    case LV_TRANSFORM: return "TransformBegin";
    case LV_WORLD: return "WorldBegin";
    case LV_FRAME: return "FrameBegin";
    case LV_SOLID: return "SolidBegin";
    case LV_OBJECT: return "ObjectInstance";
    }
    return "?";
}

/* Levels an end request never reaches past: a world, a frame, and an
 * object's replay (an AttributeEnd inside an object closes its own). */
static int rib_level_is_boundary(LevelKind k)
{
    return k == LV_WORLD || k == LV_FRAME || k == LV_OBJECT;
}

/* Pop one level of the given kind. Levels of other kinds that are still open
 * above it are closed with a warning first. Returns -1 (after an error)
 * when no such level is open. */
int rib_pop(Rib *r, LevelKind kind)
{
    int i = r->stack.len - 1;
    while (i >= 0 && r->stack.data[i].kind != kind && !rib_level_is_boundary(r->stack.data[i].kind))
        i--;
    if (i < 0 || r->stack.data[i].kind != kind) {
        /* an unmatched TransformEnd or AttributeEnd undoes nothing: the
         * scene is still whole (exporters write them), so it is skipped */
        if (kind == LV_TRANSFORM || kind == LV_ATTRIBUTE)
            rib_warning(r, r->req_line, "'%s' without a matching '%s' (ignored)", r->req_name,
                        rib_level_name(kind));
        else
            rib_error(r, r->req_line, "'%s' without a matching '%s'", r->req_name,
                      kind == LV_OBJECT ? "ObjectBegin" : rib_level_name(kind));
        return -1;
    }
    /* Implicitly closed blocks restore what they saved too (the outermost
     * of them last, so its state wins). */
    Attributes *attr = NULL;
    const RibLevel *xf = NULL;
    for (int j = r->stack.len - 1; j > i; j--) {
        const RibLevel *in = &r->stack.data[j];
        rib_warning(r, r->req_line, "'%s' at line %d is not closed before '%s'",
                    rib_level_name(in->kind), in->line, r->req_name);
        if (in->kind == LV_ATTRIBUTE)
            attr = in->attr;
        if (in->kind == LV_ATTRIBUTE || in->kind == LV_TRANSFORM)
            xf = in;
    }
    RibLevel lv = r->stack.data[i];
    if (kind != LV_SOLID) {
        xf = &lv;
        if (kind != LV_TRANSFORM)
            attr = lv.attr;
    }
    if (xf)
        r->xform = xf->xform, r->xformd = xf->xformd;
    r->stack.len = i;
    if (attr) {
        r->attr = attr;
        r->attr_shared = 1;
    }
    return 0;
}

static RibMat ribmat_of(const Mat4 *m)
{
    RibMat d;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            d.m[i][j] = m->m[i][j];
    return d;
}

static RibMat ribmat_identity(void)
{
    Mat4 id = mat4_identity();
    return ribmat_of(&id);
}

/* The current transform becomes d (and its float copy). */
static void rib_set_xform(Rib *r, RibMat d)
{
    r->xformd = d;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r->xform.m[i][j] = (float)d.m[i][j];
}

/* a then b (p * a * b), in double */
static RibMat ribmat_mul(const RibMat *a, const RibMat *b)
{
    RibMat c;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = 0;
            for (int k = 0; k < 4; k++)
                v += a->m[i][k] * b->m[k][j];
            c.m[i][j] = v;
        }
    return c;
}

static void rib_concat(Rib *r, Mat4 m)
{
    RibMat d = ribmat_of(&m);
    rib_set_xform(r, ribmat_mul(&d, &r->xformd));
}

const char *rib_scene_str(Rib *r, const char *s)
{
    return sl_arena_strdup(&r->scene->arena, s, strlen(s));
}

int rib_need_world(Rib *r)
{
    if (!r->in_world) {
        rib_error(r, r->req_line, "'%s' outside 'WorldBegin'/'WorldEnd'", r->req_name);
        return -1;
    }
    return 0;
}

/* A new primitive under the current attributes and transform; NULL when the
 * transform is singular (a warning: the primitive is dropped) or DetailRange
 * leaves it out at the current detail. */
Prim *rib_new_prim(Rib *r, PrimType type)
{
    if (r->attr->detail_hidden)
        return NULL;
    Mat4 inv;
    if (mat4_invert(r->xform, &inv) < 0) {
        rib_warning(r, r->req_line, "'%s' under a singular transform (skipped)", r->req_name);
        return NULL;
    }
    Scene *s = r->scene;
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = type;
    p.id = (uint32_t)s->prims.len;
    if (!r->attr->source_file) {
        r->attr->source_file = r->file;
        r->attr->source_line = r->req_line;
    }
    p.attr = r->attr;
    r->attr_shared = 1;
    p.obj_to_camera = r->xform;
    p.camera_to_obj = inv;
    if (r->attr->area_light >= 0)
        SL_PUSH(s->lights.data[r->attr->area_light].area_prims, (int)p.id);
    if (r->attr->surface)
        s->needs_services |= vm_shader_slo(vm_instance_shader(r->attr->surface))->needs_services;
    SL_PUSH(s->prims, p);
    return &s->prims.data[s->prims.len - 1];
}

/* ---- requests: options ----------------------------------------------- */

/* Format xres yres pixelaspect: a value <= 0 is the device's own (RISpec;
 * a file's: 640 x 480, square pixels) */
static void req_format(Rib *r, const RibArgs *a, int variant)
{
    static const float device[3] = {640, 480, 1};
    float v[3];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 3) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    for (int k = 0; k < 3; k++)
        if (v[k] <= 0)
            v[k] = device[k];
    if (!(v[0] >= 1 && v[0] <= 65536 && v[1] >= 1 && v[1] <= 65536)) {
        rib_error(r, r->req_line, "'Format' resolution %gx%g out of range", v[0], v[1]);
        return;
    }
    /* the film holds 4 floats a pixel: keep it to 4 GiB */
    if ((double)lroundf(v[0]) * (double)lroundf(v[1]) > (double)(1 << 28)) {
        rib_error(r, r->req_line, "'Format' %gx%g has more than %d pixels", v[0], v[1], 1 << 28);
        return;
    }
    if (!(v[2] > 0) || !(v[2] < 1e6f)) {
        rib_error(r, r->req_line, "'Format' pixel aspect ratio %g is too large", v[2]);
        return;
    }
    if (v[0] != floorf(v[0]) || v[1] != floorf(v[1]))
        rib_warning(r, r->req_line, "'Format' resolution %g x %g is not whole pixels (rounded to "
                    "%ld x %ld)", v[0], v[1], lroundf(v[0]), lroundf(v[1]));
    r->scene->opt.xres = (int)lroundf(v[0]);
    r->scene->opt.yres = (int)lroundf(v[1]);
    r->scene->opt.pixel_aspect = v[2];
}

/* FrameAspectRatio ratio: the default screen window's shape (RISpec) */
static void req_frameaspectratio(Rib *r, const RibArgs *a, int variant)
{
    float v;
    int pos = 0;
    if (rib_take_nums(r, a, &pos, &v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v > 1e-6f && v < 1e6f)) {
        rib_error(r, r->req_line, "'FrameAspectRatio' %g must be positive", v);
        return;
    }
    r->scene->opt.frame_aspect = v;
}

/* CropWindow xmin xmax ymin ymax: fractions of the image; only those
 * pixels are rendered and written */
static void req_cropwindow(Rib *r, const RibArgs *a, int variant)
{
    float v[4];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 4) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    for (int k = 0; k < 4; k++)
        if (!(v[k] >= 0 && v[k] <= 1)) {
            rib_warning(r, r->req_line, "'CropWindow' value %g is outside [0, 1] (clamped)", v[k]);
            v[k] = v[k] > 1 ? 1 : v[k] >= 0 ? v[k] : 0;
        }
    if (!(v[0] < v[1] && v[2] < v[3])) {
        rib_error(r, r->req_line, "'CropWindow' %g %g %g %g is empty", v[0], v[1], v[2], v[3]);
        return;
    }
    memcpy(r->scene->opt.crop, v, sizeof v);
}

/* Exposure gain gamma: colour = (colour * gain)^(1/gamma) before output */
static void req_exposure(Rib *r, const RibArgs *a, int variant)
{
    float v[2];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 2) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] >= 0 && v[0] < 1e30f) || !(v[1] > 1e-6f && v[1] < 1e6f)) {
        rib_error(r, r->req_line, "'Exposure' needs gain >= 0 and gamma > 0, found %g %g", v[0],
                  v[1]);
        return;
    }
    memcpy(r->scene->opt.exposure, v, sizeof v);
}

/* RISpec's modes: "rgb", "a" and "z", concatenated in that order. */
static int rib_standard_mode(const char *m)
{
    int rgb, a, z;
    return *m && display_mode_parts(m, &rgb, &a, &z);
}

/* Quantize "rgba"|"z" one min max ditheramplitude */
static void req_quantize(Rib *r, const RibArgs *a, int variant)
{
    float v[4];
    int pos = 0;
    const char *type = rib_take_str(r, a, &pos, "the quantizer type");
    if (!type || rib_take_nums(r, a, &pos, v, 4) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (strcmp(type, "z") == 0) {
        rib_warning(r, r->req_line, "'Quantize' \"z\" is not supported: depth is written as "
                    "floats (ignored)");
        return;
    }
    if (strcmp(type, "rgba") != 0 && rib_standard_mode(type)) {
        rib_error(r, r->req_line, "'Quantize' type '%s' is neither \"rgba\" nor \"z\"", type);
        return;
    }
    if (strcmp(type, "rgba") != 0) {
        /* PRMan quantizes each output variable by its name */
        rib_warning(r, r->req_line, "'Quantize' of the output variable '%s' is not supported: "
                    "it is written as floats (ignored)", type);
        return;
    }
    if (!(v[0] >= 0) || v[0] > 65535 || !(v[1] <= v[2]) || !(v[3] >= 0)) {
        rib_error(r, r->req_line, "'Quantize' needs 0 <= one <= 65535, min <= max and "
                  "ditheramplitude >= 0, found %g %g %g %g", v[0], v[1], v[2], v[3]);
        return;
    }
    if (v[1] < 0 || v[2] > 65535)
        rib_warning(r, r->req_line, "'Quantize' range %g..%g is clamped to the file's 0..65535",
                    v[1], v[2]);
    r->scene->opt.have_quantize = 1;
    memcpy(r->scene->opt.quantize, v, sizeof v);
}

/* Projection "perspective"|"orthographic" ["fov" f]; resets the current transform */
static void req_projection(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the projection type");
    if (!name)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0)
        goto done;
    Options *o = &r->scene->opt;
    if (strcmp(name, "perspective") == 0) {
        o->projection = PROJ_PERSPECTIVE;
        for (int i = 0; i < ps.len; i++) {
            float fov;
            if (strcmp(ps.data[i].name, "fov") == 0) {
                if (rib_param_floats(r, &ps.data[i], &fov, 1) == 0) {
                    if (fov > 0 && fov < 180)
                        o->fov = fov;
                    else
                        rib_error(r, ps.data[i].line, "'Projection' fov %g out of range", fov);
                }
            } else {
                rib_warning(r, ps.data[i].line, "unknown 'Projection' parameter '%s' (ignored)",
                            ps.data[i].name);
            }
        }
    } else if (strcmp(name, "orthographic") == 0) {
        o->projection = PROJ_ORTHOGRAPHIC;
    } else {
        rib_error(r, r->req_line, "unknown projection '%s'", name);
    }
    rib_set_xform(r, ribmat_identity());
done:
    SL_BUF_FREE(ps);
}

/* ScreenWindow left right bottom top */
static void req_screenwindow(Rib *r, const RibArgs *a, int variant)
{
    float v[4];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 4) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] < v[1] && v[2] < v[3])) {
        rib_error(r, r->req_line, "'ScreenWindow' is empty");
        return;
    }
    /* float raster maths needs the window to be resolvable */
    if (!(v[1] - v[0] >= 1e-6f && v[3] - v[2] >= 1e-6f) || !(v[1] - v[0] <= 1e15f) ||
        !(v[3] - v[2] <= 1e15f)) {
        rib_error(r, r->req_line, "'ScreenWindow' %g %g %g %g is too small or too large", v[0],
                  v[1], v[2], v[3]);
        return;
    }
    Options *o = &r->scene->opt;
    o->have_screenwindow = 1;
    memcpy(o->screenwindow, v, sizeof v);
}

/* Clipping near far */
static void req_clipping(Rib *r, const RibArgs *a, int variant)
{
    float v[2];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 2) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] > 0 && v[1] > v[0])) {
        rib_error(r, r->req_line, "'Clipping' needs 0 < near < far");
        return;
    }
    r->scene->opt.near_clip = v[0];
    r->scene->opt.far_clip = v[1];
}

/* PixelSamples xsamples ysamples */
static void req_pixelsamples(Rib *r, const RibArgs *a, int variant)
{
    float v[2];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 2) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] >= 1 && v[0] <= 64 && v[1] >= 1 && v[1] <= 64)) {
        rib_error(r, r->req_line, "'PixelSamples' %g %g out of range (1 to 64)", v[0], v[1]);
        return;
    }
    r->scene->opt.xsamples = (int)lroundf(v[0]);
    r->scene->opt.ysamples = (int)lroundf(v[1]);
}

/* PixelFilter name xwidth ywidth: a name of filter.h's list; other names
 * fall back to gaussian with a warning. */
static void req_pixelfilter(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    float w[2];
    const char *name = rib_take_str(r, a, &pos, "the filter name");
    if (!name || rib_take_nums(r, a, &pos, w, 2) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(w[0] > 0 && w[1] > 0)) {
        rib_error(r, r->req_line, "'PixelFilter' width %g %g must be positive", w[0], w[1]);
        return;
    }
    for (int k = 0; k < 2; k++)
        if (w[k] > FILTER_MAX_WIDTH) {
            rib_warning(r, r->req_line, "'PixelFilter' width %g is clamped to %g pixels", w[k],
                        (double)FILTER_MAX_WIDTH);
            w[k] = FILTER_MAX_WIDTH;
        }
    int f = filter_lookup(name);
    if (f < 0) {
        f = FILTER_GAUSSIAN;
        rib_warning(r, r->req_line, "unknown pixel filter '%s' (using \"%s\")", name,
                    filter_name(FILTER_GAUSSIAN));
    }
    r->scene->opt.filter = (FilterType)f;
    r->scene->opt.filter_width[0] = w[0];
    r->scene->opt.filter_width[1] = w[1];
    r->filter_line = r->req_line;
}

/* A filter narrower than the sample spacing misses some pixels' samples
 * (jittered in xs x ys strata, the nearest to a pixel's centre lies within
 * 1/(2 xs) of it when xs is odd, 1/xs when even): widen it to reach one. */
static void rib_check_filter(Rib *r)
{
    Options *o = &r->scene->opt;
    int ns[2] = {o->xsamples > 0 ? o->xsamples : 1, o->ysamples > 0 ? o->ysamples : 1};
    for (int k = 0; k < 2; k++) {
        float need = (ns[k] % 2 ? 1.0f : 2.0f) / (float)ns[k] * filter_reach(o->filter);
        if (o->filter_width[k] < need) {
            rib_warning(r, r->filter_line ? r->filter_line : r->req_line,
                        "'PixelFilter' %s width %g is narrower than the samples' spacing "
                        "(%d per pixel): widened to %g so every pixel sees a sample",
                        k ? "y" : "x", o->filter_width[k], ns[k], need);
            o->filter_width[k] = need;
        }
    }
}

/* The variable an AOV display mode names ("N", "color bent", "varying
 * float occ"): its last word, an identifier; NULL when it is not one. */
static const char *rib_aov_name(const char *mode)
{
    const char *last = strrchr(mode, ' ');
    const char *n = last ? last + 1 : mode;
    if (!(n[0] == '_' || (n[0] >= 'a' && n[0] <= 'z') || (n[0] >= 'A' && n[0] <= 'Z')))
        return NULL;
    for (const char *c = n; *c; c++)
        if (!(*c == '_' || (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
              (*c >= '0' && *c <= '9')))
            return NULL;
    return n;
}

/* The output variables of a display mode that is not a standard one:
 * "[varying] [type] name", or a comma list of them written side by side
 * in one image ("float occl,color bent"); each joins the scene's list. */
static int rib_display_vars(Rib *r, const char *mode, DisplaySpec *d)
{
    const char *p = mode;
    for (;;) {
        const char *end = strchr(p, ',');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        while (n && p[0] == ' ')
            p++, n--;
        while (n && p[n - 1] == ' ')
            n--;
        char *piece = sl_arena_strdup(&r->scene->arena, p, n);
        const char *var = rib_aov_name(piece);
        if (!var) {
            rib_error(r, r->req_line, "unsupported display mode '%s' (use \"rgb\", \"rgba\", "
                      "\"a\", \"z\", \"az\", \"rgbz\", \"rgbaz\", the name of a global or of "
                      "a surface shader's parameter, or a comma list of such names)", mode);
            return -1;
        }
        if (d->nvars == DISPLAY_MAX_VARS) {
            rib_error(r, r->req_line, "a 'Display' writes at most %d output variables",
                      DISPLAY_MAX_VARS);
            return -1;
        }
        /* a type word before the name says how many channels */
        int ch = 0;
        if (strstr(piece, "float ") == piece || strstr(piece, " float "))
            ch = 1;
        else if (var != piece)
            ch = 3;
        var = rib_scene_str(r, var);
        int known = 0;
        for (int i = 0; i < r->scene->opt.aovs.len; i++)
            known |= !strcmp(r->scene->opt.aovs.data[i], var);
        if (!known && r->scene->opt.aovs.len == 16) {
            rib_error(r, r->req_line, "at most 16 output variables can be displayed");
            return -1;
        }
        if (!known)
            SL_PUSH(r->scene->opt.aovs, var);
        d->vars[d->nvars] = var;
        d->var_channels[d->nvars++] = ch;
        if (!end)
            return 0;
        p = end + 1;
    }
}

/* Display "[+]name" "type" mode ["exrpixeltype" "half"|"float"]
 *         ["compression" "zip"|"none"] ["bits" 8|16]; "+" adds a display */
static void req_display(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the image name");
    const char *type = name ? rib_take_str(r, a, &pos, "the display type") : NULL;
    const char *mode = type ? rib_take_str(r, a, &pos, "the display mode") : NULL;
    if (!mode)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0)
        goto done;
    DisplaySpec d;
    memset(&d, 0, sizeof d);
    d.exr_half = 1;
    for (int i = 0; i < ps.len; i++) {
        const RibParam *p = &ps.data[i];
        if (strcmp(p->name, "exrpixeltype") == 0) {
            const char *v = rib_param_str(r, p);
            if (!v)
                goto done;
            if (strcmp(v, "half") == 0) {
                d.exr_half = 1;
            } else if (strcmp(v, "float") == 0) {
                d.exr_half = 0;
            } else {
                rib_error(r, p->line, "unknown exrpixeltype '%s' (use \"half\" or \"float\")", v);
                goto done;
            }
        } else if (strcmp(p->name, "compression") == 0) {
            static const char *const known[] = {"none", "zip", "deflate", "lzw", "packbits"};
            const char *v = rib_param_str(r, p);
            if (!v)
                goto done;
            size_t k = 0;
            while (k < 5 && strcmp(v, known[k]) != 0)
                k++;
            if (k == 5) {
                rib_warning(r, p->line, "unknown compression '%s' (the format's default is used; "
                            "known: none, zip, deflate, lzw, packbits)", v);
            } else {
                d.exr_uncompressed = k == 0;
                d.compression = known[k];
            }
        } else if (strcmp(p->name, "bits") == 0) {
            float b;
            if (rib_param_floats(r, p, &b, 1) < 0)
                goto done;
            if (b != 8 && b != 16) {
                rib_error(r, p->line, "'Display' bits must be 8 or 16");
                goto done;
            }
            d.bits = (int)b;
        } else {
            rib_warning(r, p->line, "unknown 'Display' parameter '%s' (ignored)", p->name);
        }
    }
    /* PRMan's depth files: a "zfile" or "shadow" display writes the depth
     * (as a float TIFF, whatever the name) for MakeShadow or shadow() */
    if (display_driver(type) == DRIVER_DEPTH) {
        d.depth_file = 1;
        if (strcmp(mode, "z") != 0)
            rib_warning(r, r->req_line, "a '%s' display writes depth: mode '%s' is taken as "
                        "\"z\"", type, mode);
        mode = "z";
    }
    if (!rib_standard_mode(mode) && rib_display_vars(r, mode, &d) < 0)
        goto done;
    int add = name[0] == '+';
    if (add)
        name++;
    if (!name[0]) {
        rib_error(r, r->req_line, "'Display' has an empty image name");
        goto done;
    }
    d.name = (char *)rib_scene_str(r, name);
    d.type = (char *)rib_scene_str(r, type);
    d.mode = (char *)rib_scene_str(r, d.nvars == 1 ? d.vars[0] : mode);
    d.src_file = r->file;
    d.src_line = r->req_line;
    if (!add)
        r->scene->opt.displays.len = 0;
    SL_PUSH(r->scene->opt.displays, d);
done:
    SL_BUF_FREE(ps);
}

/* Expand '&' (the previous value) and '@' (the default) in a ':' list,
 * wherever they stand: text joined to one is a folder of its own (BMRT's
 * ".:../&" is ".", "../", then the previous folders, as its text read when
 * the previous value began with "."), empty folders dropped, the result
 * kept bounded ('&' twice in a row doubles it). */
#define RIB_MAX_PATH 16384

static char *rib_expand_path(Rib *r, const char *spec, const char *prev)
{
    SL_BUF(char) out = {0};
    int cut = 0;
    for (const char *p = spec; *p && !cut; p++) {
        const char *piece = p;
        size_t pn = 1;
        if (*p == '&' || *p == '@') {
            piece = *p == '&' ? (prev ? prev : "") : r->default_path;
            pn = strlen(piece);
            if (out.len && out.data[out.len - 1] != ':')
                SL_PUSH(out, ':');
        } else if (p > spec && (p[-1] == '&' || p[-1] == '@') && *p != ':' && out.len &&
                   out.data[out.len - 1] != ':') {
            SL_PUSH(out, ':');
        }
        for (size_t i = 0; i < pn && !cut; i++) {
            if (piece[i] == ':' && (!out.len || out.data[out.len - 1] == ':'))
                continue;
            if (out.len + 1 >= RIB_MAX_PATH) {
                rib_warning(r, r->req_line, "search path longer than %d bytes (truncated)",
                            RIB_MAX_PATH);
                cut = 1;
                break;
            }
            SL_PUSH(out, piece[i]);
        }
    }
    while (cut && out.len && out.data[out.len - 1] != ':')
        out.len--;
    while (out.len && out.data[out.len - 1] == ':')
        out.len--;
    char *s = sl_arena_strdup(&r->scene->arena, out.len ? out.data : "", (size_t)out.len);
    SL_BUF_FREE(out);
    return s;
}

/* Option "searchpath" "shader" s | "limits" "bucketsize" [w h] | "limits" "runaway" [n] |
 *        "limits" "inputsize" [bytes] |
 *        "render" "threads" n | "render" "facegrids" 0|1 | "render" "occlusioncull" 0|1 |
 *        "render" "sampler" "independent"|"lowdiscrepancy" | "trace" "maxdepth" n |
 *        "statistics" "progress" 0|1 | "framebuffer" "port" n | "framebuffer" "wait" s |
 *        "shading" "specularmodel" "renderers"|"rispec" */
static void req_option(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *group = rib_take_str(r, a, &pos, "the option name");
    if (!group)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0)
        goto done;
    Options *o = &r->scene->opt;
    for (int i = 0; i < ps.len; i++) {
        const RibParam *p = &ps.data[i];
        float v[2];
        if (strcmp(group, "searchpath") == 0 && strcmp(p->name, "shader") == 0) {
            const char *s = rib_param_str(r, p);
            if (s)
                o->shader_path = rib_expand_path(r, s, o->shader_path ? o->shader_path
                                                                       : r->default_path);
        } else if (strcmp(group, "limits") == 0 && strcmp(p->name, "bucketsize") == 0) {
            if (rib_param_floats(r, p, v, 2) == 0) {
                if (v[0] >= 1 && v[0] <= 1024 && v[1] >= 1 && v[1] <= 1024)
                    o->bucket_size = (int)lroundf(v[0] > v[1] ? v[0] : v[1]);
                else
                    rib_error(r, p->line, "bucketsize %g %g out of range", v[0], v[1]);
            }
        } else if (strcmp(group, "limits") == 0 && strcmp(p->name, "runaway") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (v[0] >= 1 && v[0] <= 1e15f)
                    o->runaway = (uint64_t)llroundf(v[0]);
                else
                    rib_error(r, p->line, "runaway limit %g out of range 1..1e15", v[0]);
            }
        } else if (strcmp(group, "limits") == 0 &&
                   (strcmp(p->name, "inputsize") == 0 || strcmp(p->name, "tokensize") == 0 ||
                    strcmp(p->name, "requestsize") == 0)) {
            uint64_t *to = p->name[0] == 'i' ? &o->max_input
                         : p->name[0] == 't' ? &o->max_token : &o->max_request;
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (v[0] >= 1 && v[0] <= 1e15f)
                    *to = (uint64_t)llroundf(v[0]);
                else
                    rib_error(r, p->line, "%s %g out of range 1..1e15", p->name, v[0]);
            }
        } else if (strcmp(group, "statistics") == 0 && strcmp(p->name, "progress") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0)
                o->progress = v[0] != 0;
        } else if (strcmp(group, "framebuffer") == 0 &&
                   (strcmp(p->name, "port") == 0 || strcmp(p->name, "wait") == 0)) {
            int port = p->name[0] == 'p';
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (port && v[0] >= 0 && v[0] <= 65535 && v[0] == floorf(v[0]))
                    o->fb_port = (int)v[0];
                else if (!port && v[0] >= 0 && v[0] <= 3600)
                    o->fb_wait = v[0];
                else
                    rib_error(r, p->line, "framebuffer %s %g out of range %s", p->name, v[0],
                              port ? "0..65535" : "0..3600 seconds");
            }
        } else if (strcmp(group, "trace") == 0 && strcmp(p->name, "maxdepth") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0) {
                float d = v[0] > SHADE_DEPTH_LIMIT ? SHADE_DEPTH_LIMIT : v[0] >= 0 ? v[0] : 0;
                if (d != v[0])
                    rib_warning(r, p->line, "'trace' 'maxdepth' %g is outside 0..%d (clamped to "
                                "%g)", v[0], SHADE_DEPTH_LIMIT, d);
                o->trace_maxdepth = (int)lroundf(d);
            }
        } else if (strcmp(group, "shading") == 0 && strcmp(p->name, "specularmodel") == 0) {
            const char *s = rib_param_str(r, p);
            if (s && strcmp(s, "rispec") == 0)
                o->specular_rispec = 1;
            else if (s && strcmp(s, "renderers") == 0)
                o->specular_rispec = 0;
            else if (s)
                rib_warning(r, p->line, "shading specularmodel '%s' is neither 'renderers' nor 'rispec' "
                            "(kept '%s')", s, o->specular_rispec ? "rispec" : "renderers");
        } else if (strcmp(group, "render") == 0 && strcmp(p->name, "facegrids") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (v[0] == 0 || v[0] == 1)
                    o->face_grids = (int)v[0];
                else
                    rib_error(r, p->line, "facegrids %g is neither 0 nor 1", v[0]);
            }
        } else if (strcmp(group, "render") == 0 && strcmp(p->name, "sampler") == 0) {
            const char *s = rib_param_str(r, p);
            if (s && strcmp(s, "lowdiscrepancy") == 0)
                o->sampling = VM_SAMPLING_LDS;
            else if (s && strcmp(s, "independent") == 0)
                o->sampling = VM_SAMPLING_INDEPENDENT;
            else if (s)
                rib_warning(r, p->line, "render sampler '%s' is neither 'independent' nor "
                            "'lowdiscrepancy' (kept '%s')", s,
                            o->sampling == VM_SAMPLING_LDS ? "lowdiscrepancy" : "independent");
        } else if (strcmp(group, "render") == 0 && strcmp(p->name, "occlusioncull") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (v[0] == 0 || v[0] == 1)
                    o->keep_hidden = v[0] == 0;
                else
                    rib_error(r, p->line, "occlusioncull %g is neither 0 nor 1", v[0]);
            }
        } else if (strcmp(group, "render") == 0 && strcmp(p->name, "threads") == 0) {
            if (rib_param_floats(r, p, v, 1) == 0) {
                if (v[0] >= 0 && v[0] <= 1024) {
                    if (r->threads_override <= 0)
                        o->threads = (int)lroundf(v[0]);
                } else {
                    rib_error(r, p->line, "threads %g out of range", v[0]);
                }
            }
        } else {
            rib_warning(r, p->line, "unknown option '%s' '%s' (ignored)", group, p->name);
        }
    }
done:
    SL_BUF_FREE(ps);
}

/* Hider "hidden" ["jitter" [0|1]] ["depthfilter" "min"|...]: rendrib's
 * one hider is RISpec's hidden one with jittered samples, keeping the
 * nearest opaque depth; other hiders and values are taken as those with a
 * warning. */
static void req_hider(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *type = rib_take_str(r, a, &pos, "the hider type");
    if (!type)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) < 0)
        goto done;
    if (strcmp(type, "hidden") != 0 && strcmp(type, "stochastic") != 0) {
        rib_warning(r, r->req_line, "'Hider' \"%s\" is not supported (using \"hidden\")", type);
        goto done;
    }
    for (int i = 0; i < ps.len; i++) {
        const RibParam *p = &ps.data[i];
        if (strcmp(p->name, "jitter") == 0) {
            float v;
            if (rib_param_floats(r, p, &v, 1) == 0 && v == 0)
                rib_warning(r, p->line, "'Hider' \"jitter\" 0: samples stay jittered");
        } else if (strcmp(p->name, "depthfilter") == 0) {
            const char *f = rib_param_str(r, p);
            if (f && strcmp(f, "min") != 0)
                rib_warning(r, p->line, "'Hider' \"depthfilter\" \"%s\" is not supported (the "
                            "nearest depth, \"min\", is written)", f);
        } else {
            rib_warning(r, p->line, "unknown 'Hider' parameter '%s' (ignored)", p->name);
        }
    }
done:
    SL_BUF_FREE(ps);
}

/* Shutter open close: read and checked; without motion blur it changes
 * nothing. */
static void req_shutter(Rib *r, const RibArgs *a, int variant)
{
    float v[2];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 2) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[1] >= v[0]))
        rib_warning(r, r->req_line, "'Shutter' closes at %g before it opens at %g", v[1], v[0]);
}

/* GeometricApproximation type value: a quality hint. "flatness" and
 * "motionfactor" are accepted (the shading rate sets the dicing, which
 * keeps grids flatter than any flatness a scene asks); other types warn. */
static void req_geometricapproximation(Rib *r, const RibArgs *a, int variant)
{
    float v[1];
    int pos = 0;
    const char *type = rib_take_str(r, a, &pos, "the approximation type");
    if (!type || rib_take_nums(r, a, &pos, v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] >= 0))
        rib_error(r, r->req_line, "'GeometricApproximation' \"%s\" %g must not be negative",
                  type, v[0]);
    else if (strcmp(type, "flatness") != 0 && strcmp(type, "motionfactor") != 0)
        rib_warning(r, r->req_line, "'GeometricApproximation' \"%s\" is not supported (ignored)",
                    type);
}

/* GeometricRepresentation type (PRMan): "primitive" is what is rendered;
 * the others (points, lines, ...) are rendered as surfaces, with a warning. */
static void req_geometricrepresentation(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *type = rib_take_str(r, a, &pos, "the representation");
    if (!type || rib_no_more(r, a, pos) < 0)
        return;
    if (strcmp(type, "primitive") != 0 && strcmp(type, "smooth") != 0)
        rib_warning(r, r->req_line, "'GeometricRepresentation' \"%s\" is not supported (rendered "
                    "as the surface itself)", type);
}

/* PixelVariance v: the error adaptive sampling would aim for; sampling is
 * fixed (PixelSamples), so the value is checked and then said to be unused. */
static void req_pixelvariance(Rib *r, const RibArgs *a, int variant)
{
    float v[1];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] >= 0))
        rib_error(r, r->req_line, "'PixelVariance' %g must not be negative", v[0]);
    else
        rib_warning(r, r->req_line, "'PixelVariance' is not supported: PixelSamples sets the "
                    "sampling (ignored)");
}

/* DepthOfField fstop focallength focaldistance, or none (a pinhole):
 * read and checked; the camera stays a pinhole, with a warning once. */
static void req_depthoffield(Rib *r, const RibArgs *a, int variant)
{
    float v[3];
    int pos = 0;
    if (a->len == 0)
        return;
    if (rib_take_nums(r, a, &pos, v, 3) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v[0] > 0) || !(v[1] > 0) || !(v[2] > 0)) {
        rib_error(r, r->req_line, "'DepthOfField' %g %g %g: fstop, focal length and focal "
                  "distance must be positive", v[0], v[1], v[2]);
        return;
    }
    if (isfinite(v[0]) && v[0] < 1e30f && !r->dof_warned) {
        rib_warning(r, r->req_line, "depth of field is not rendered: 'DepthOfField' leaves a "
                    "pinhole camera (everything in focus)");
        r->dof_warned = 1;
    }
}

/* Declare "name" "[class] type[[n]]" */
static void req_declare(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the name");
    const char *decl = name ? rib_take_str(r, a, &pos, "the declaration") : NULL;
    if (!decl || rib_no_more(r, a, pos) < 0)
        return;
    RibDecl d;
    const char *unused;
    if (rib_parse_decl(r, r->req_line, decl, &d.t, &unused, 0) < 0)
        return;
    if (d.t.type == RT_UNKNOWN) {
        rib_error(r, r->req_line, "'Declare' of '%s' names no type", name);
        return;
    }
    d.name = rib_scene_str(r, name);
    SL_PUSH(r->decls, d);
}

/* ---- requests: structure --------------------------------------------- */

/* FrameBegin [n]: saves the options, attributes and transform */
static void req_framebegin(Rib *r, const RibArgs *a, int variant)
{
    float n;
    int pos = 0;
    if (a->len && rib_take_nums(r, a, &pos, &n, 1) < 0)
        return;
    if (rib_no_more(r, a, pos) < 0)
        return;
    if (a->len && !(fabsf(n) <= 1e9f)) {
        rib_error(r, r->req_line, "'FrameBegin' number %g is out of range", n);
        return;
    }
    if (r->in_frame || r->in_world) {
        rib_error(r, r->req_line, "'FrameBegin' inside a %s", r->in_world ? "world" : "frame");
        return;
    }
    r->in_frame = 1;
    r->last_frame = a->len ? (int)n : r->last_frame + 1;
    r->frame_opt = r->scene->opt;
    r->frame_opt.displays.data = NULL;
    r->frame_opt.displays.len = r->frame_opt.displays.cap = 0;
    for (int i = 0; i < r->scene->opt.displays.len; i++)
        SL_PUSH(r->frame_opt.displays, r->scene->opt.displays.data[i]);
    /* the output variables too: a frame's Display may add to them */
    r->frame_opt.aovs.data = NULL;
    r->frame_opt.aovs.len = r->frame_opt.aovs.cap = 0;
    for (int i = 0; i < r->scene->opt.aovs.len; i++)
        SL_PUSH(r->frame_opt.aovs, r->scene->opt.aovs.data[i]);
    r->scene->opt.have_frame = 1;
    r->scene->opt.frame = r->last_frame;
    rib_push(r, LV_FRAME);
}

/* The floats of a variable an output display names: a global's, else a
 * parameter's of some surface shader in the scene; 0 when none has it. */
static int rib_aov_floats(const Scene *s, const char *name)
{
    SlGlobal gl = sl_global_lookup(name);
    if (gl != GL_COUNT)
        return sl_kind_floats(sl_type_kind(sl_global_type(gl)));
    const VmInstance *last = NULL;
    for (int i = 0; i < s->prims.len; i++) {
        const VmInstance *in = s->prims.data[i].attr ? s->prims.data[i].attr->surface : NULL;
        if (!in || in == last)
            continue;
        last = in;
        const SloShader *slo = vm_shader_slo(vm_instance_shader(in));
        for (uint32_t k = 0; k < slo->nparams; k++) {
            const SloParam *p = &slo->params[k];
            if (p->name < slo->nstrings && strcmp(slo->strings[p->name], name) == 0)
                return p->type == SLT_FLOAT ? 1 : p->type == SLT_STRING ? -1 : 3;
        }
    }
    return 0;
}

/* Every output display's variable exists somewhere in the scene (else a
 * warning at its Display), a float one is written as one channel, and a
 * display's channels fit one image. */
static void rib_check_aovs(Rib *r)
{
    Options *o = &r->scene->opt;
    for (int i = 0; i < o->displays.len; i++) {
        DisplaySpec *d = &o->displays.data[i];
        const char *file = r->file;
        r->file = d->src_file ? d->src_file : file;
        int total = 0;
        for (int k = 0; k < d->nvars; k++) {
            int n = rib_aov_floats(r->scene, d->vars[k]);
            if (n <= 0 || n == 16)
                rib_warning(r, d->src_line, "output variable '%s' of 'Display' \"%s\" is neither "
                            "a standard mode, a global nor a float or triple parameter of a "
                            "surface shader in the scene (written as 0)", d->vars[k], d->name);
            if (!d->var_channels[k])
                d->var_channels[k] = n == 1 ? 1 : 3;
            total += d->var_channels[k];
        }
        if (total > DISPLAY_MAX_CHANNELS)
            rib_error(r, d->src_line, "'Display' \"%s\" has %d channels (at most %d in one "
                      "image)", d->name, total, DISPLAY_MAX_CHANNELS);
        r->file = file;
    }
}

static void rib_end_world(Rib *r)
{
    r->in_world = 0;
    rib_check_aovs(r);
    for (int i = 0; i < r->scene->lights.len; i++)
        if (r->scene->lights.data[i].area && r->scene->lights.data[i].area_prims.len == 0)
            rib_warning(r, r->req_line, "area light '%s' has no geometry in its attribute "
                        "block: it casts no light", r->scene->lights.data[i].handle);
    scene_sample_area_lights(r->scene);
    if (r->world_end)
        r->world_end(r->scene, r->user);
}

/* FrameEnd */
static void req_frameend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (!r->in_frame) {
        rib_error(r, r->req_line, "'FrameEnd' without a matching 'FrameBegin'");
        return;
    }
    if (r->in_world) {
        rib_warning(r, r->req_line, "'WorldBegin' is not closed before 'FrameEnd'");
        rib_pop(r, LV_WORLD);
        rib_end_world(r);
    }
    rib_pop(r, LV_FRAME);
    SL_BUF_FREE(r->scene->opt.displays);
    SL_BUF_FREE(r->scene->opt.aovs);
    r->scene->opt = r->frame_opt;
    memset(&r->frame_opt, 0, sizeof r->frame_opt);
    r->in_frame = 0;
}

/* WorldBegin: the current transform becomes world-to-camera */
static void req_worldbegin(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (r->in_world) {
        rib_error(r, r->req_line, "'WorldBegin' inside a world");
        return;
    }
    Scene *s = r->scene;
    rib_check_filter(r);
    Options *o = &s->opt;
    if (o->frame_aspect > 0 && o->have_screenwindow != 1) {
        /* RISpec's default screen window for the frame aspect ratio */
        float fa = o->frame_aspect, img = (float)o->xres * o->pixel_aspect / (float)o->yres;
        float w[4] = {-fa, fa, -1, 1}, t[4] = {-1, 1, -1 / fa, 1 / fa};
        memcpy(o->screenwindow, fa >= 1 ? w : t, sizeof w);
        o->have_screenwindow = 2;
        if (fabsf(fa - img) > 1e-3f * img)
            rib_warning(r, r->req_line, "'FrameAspectRatio' %g differs from the image's %g "
                        "('Format' %d x %d, pixel aspect %g): the picture is stretched to fill it",
                        fa, img, o->xres, o->yres, o->pixel_aspect);
    }
    s->opt.world_to_camera = r->xform;
    r->world_to_camera = r->xformd;
    s->prims.len = 0;
    s->needs_services = 0;
    rib_push(r, LV_WORLD);
    r->in_world = 1;
}

/* WorldEnd: the scene is complete */
static void req_worldend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (!r->in_world) {
        rib_error(r, r->req_line, "'WorldEnd' without a matching 'WorldBegin'");
        return;
    }
    rib_pop(r, LV_WORLD);
    rib_end_world(r);
}

/* AttributeBegin */
static void req_attributebegin(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_push(r, LV_ATTRIBUTE);
}

/* AttributeEnd */
static void req_attributeend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_pop(r, LV_ATTRIBUTE);
}

/* TransformBegin: saves the transform only */
static void req_transformbegin(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_push(r, LV_TRANSFORM);
}

/* TransformEnd */
static void req_transformend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_pop(r, LV_TRANSFORM);
}

/* version n (accepted and ignored) */
static void req_version(Rib *r, const RibArgs *a, int variant) {}

/* ---- requests: transforms -------------------------------------------- */

/* Identity: object = camera before WorldBegin, object = world inside it */
static void req_identity(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_set_xform(r, r->in_world ? r->world_to_camera : ribmat_identity());
}

/* Translate dx dy dz */
static void req_translate(Rib *r, const RibArgs *a, int variant)
{
    float v[3];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 3) == 0 && rib_no_more(r, a, pos) == 0)
        rib_concat(r, mat4_translate(v[0], v[1], v[2]));
}

/* Scale sx sy sz */
static void req_scale(Rib *r, const RibArgs *a, int variant)
{
    float v[3];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 3) == 0 && rib_no_more(r, a, pos) == 0)
        rib_concat(r, mat4_scale(v[0], v[1], v[2]));
}

/* Rotate degrees ax ay az */
static void req_rotate(Rib *r, const RibArgs *a, int variant)
{
    float v[4];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 4) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (v[1] == 0 && v[2] == 0 && v[3] == 0) {
        rib_error(r, r->req_line, "'Rotate' about a zero axis");
        return;
    }
    rib_concat(r, mat4_rotate(v[0], v[1], v[2], v[3]));
}

/* Skew angle dx1 dy1 dz1 dx2 dy2 dz2: shears along the second axis so that
 * the first turns by `angle` degrees toward it (RISpec's RiSkew): p' = p +
 * k (p . e1) e2, e2 the unit second axis, e1 the unit part of the first
 * perpendicular to it, k = cot(a - angle) - cot(a), a the angle between
 * the axes. */
static void req_skew(Rib *r, const RibArgs *a, int variant)
{
    float v[7];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 7) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    double d1[3] = {v[1], v[2], v[3]}, d2[3] = {v[4], v[5], v[6]};
    double l2 = sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]);
    double l1 = sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
    if (!(l1 > 0) || !(l2 > 0)) {
        rib_error(r, r->req_line, "'Skew' about a zero axis");
        return;
    }
    double e2[3], b = 0, e1[3], an = 0;
    for (int k = 0; k < 3; k++)
        e2[k] = d2[k] / l2, b += d1[k] / l1 * e2[k];
    for (int k = 0; k < 3; k++)
        e1[k] = d1[k] / l1 - b * e2[k], an += e1[k] * e1[k];
    an = sqrt(an);
    double between = atan2(an, b), ang = v[0] * (M_PI / 180.0);
    if (!(an > 1e-9) || !(ang < between) || !(ang > between - M_PI)) {
        rib_error(r, r->req_line, "'Skew' angle %g must lie between %g and %g degrees (the axes are "
                  "%g degrees apart)", v[0], between * 180 / M_PI - 180, between * 180 / M_PI,
                  between * 180 / M_PI);
        return;
    }
    double k = 1 / tan(between - ang) - b / an;
    Mat4 m = mat4_identity();
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m.m[i][j] += (float)(k * e1[i] / an * e2[j]);
    rib_concat(r, m);
}

/* Perspective fov: a perspective projection of the current space onto the
 * plane z = 1 (the matrix PRMan uses; points behind the eye divide badly) */
static void req_perspective(Rib *r, const RibArgs *a, int variant)
{
    float fov;
    int pos = 0;
    if (rib_take_nums(r, a, &pos, &fov, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(fov > 0 && fov < 180)) {
        rib_error(r, r->req_line, "'Perspective' fov %g must lie in (0, 180)", fov);
        return;
    }
    float t = tanf(fov * (float)(M_PI / 360.0));
    Mat4 m = mat4_identity();
    m.m[2][2] = t, m.m[2][3] = t;
    m.m[3][2] = -t, m.m[3][3] = 0;
    rib_concat(r, m);
}

static int rib_take_matrix(Rib *r, const RibArgs *a, Mat4 *m)
{
    float v[16];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 16) < 0 || rib_no_more(r, a, pos) < 0)
        return -1;
    memcpy(m->m, v, sizeof v);
    return 0;
}

/* CoordSysTransform "name": the current transform becomes the one a
 * CoordinateSystem request named (the latest of that name), or "world"'s,
 * "camera"'s or "object"'s (unchanged) */
static void req_coordsystransform(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the coordinate system name");
    if (!name || rib_no_more(r, a, pos) < 0)
        return;
    const Scene *s = r->scene;
    for (int i = s->spaces.len - 1; i >= 0; i--)
        if (strcmp(s->spaces.data[i].name, name) == 0) {
            rib_set_xform(r, ribmat_of(&s->spaces.data[i].to_camera));
            return;
        }
    if (strcmp(name, "world") == 0)
        rib_set_xform(r, r->in_world ? r->world_to_camera : ribmat_identity());
    else if (strcmp(name, "camera") == 0)
        rib_set_xform(r, ribmat_identity());
    else if (strcmp(name, "object") != 0)
        rib_warning(r, r->req_line, "'CoordSysTransform': no coordinate system '%s' (the "
                    "transform is unchanged)", name);
}

/* ConcatTransform [16 numbers]: current = m * current */
static void req_concattransform(Rib *r, const RibArgs *a, int variant)
{
    Mat4 m;
    if (rib_take_matrix(r, a, &m) == 0)
        rib_concat(r, m);
}

/* Transform [16 numbers]: replaces the object-to-world (or, before
 *         WorldBegin, the camera) transform */
static void req_transform(Rib *r, const RibArgs *a, int variant)
{
    Mat4 m;
    if (rib_take_matrix(r, a, &m) == 0) {
        RibMat d = ribmat_of(&m);
        rib_set_xform(r, r->in_world ? ribmat_mul(&d, &r->world_to_camera) : d);
    }
}

/* ---- requests: attributes -------------------------------------------- */

/* Color r g b and Opacity r g b */
static void req_color(Rib *r, const RibArgs *a, int variant)
{
    int opacity = variant == RIB_OPACITY;
    float v[3];
    int pos = 0;
    if (rib_take_nums(r, a, &pos, v, 3) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (opacity && !(v[0] >= 0 && v[0] <= 1 && v[1] >= 0 && v[1] <= 1 && v[2] >= 0 && v[2] <= 1)) {
        rib_warning(r, r->req_line, "'Opacity' %g %g %g is outside [0, 1] (clamped)", v[0], v[1],
                    v[2]);
        for (int k = 0; k < 3; k++)
            v[k] = v[k] > 1 ? 1 : v[k] >= 0 ? v[k] : 0;
    }
    memcpy(opacity ? rib_attr_mut(r)->opacity : rib_attr_mut(r)->color, v, sizeof v);
}

/* Matte 0|1: matte objects hide what lies behind them but leave 0 colour
 * and 0 alpha in the image */
static void req_matte(Rib *r, const RibArgs *a, int variant)
{
    float v;
    int pos = 0;
    if (rib_take_nums(r, a, &pos, &v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (v != 0 && v != 1) {
        rib_error(r, r->req_line, "'Matte' must be 0 or 1");
        return;
    }
    rib_attr_mut(r)->matte = v != 0;
}


/* ShadingRate area */
static void req_shadingrate(Rib *r, const RibArgs *a, int variant)
{
    float v;
    int pos = 0;
    if (rib_take_nums(r, a, &pos, &v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (!(v > 0) || !isfinite(v)) {
        rib_error(r, r->req_line, "'ShadingRate' must be a positive number");
        return;
    }
    if (v < SHADING_RATE_MIN) {
        rib_warning(r, r->req_line, "'ShadingRate' %g is finer than the finest rate diced, %g "
                    "(clamped)", v, (double)SHADING_RATE_MIN);
        v = SHADING_RATE_MIN;
    }
    rib_attr_mut(r)->shading_rate = v;
}

/* ShadingInterpolation "smooth"|"constant": rendrib interpolates colours
 * across micropolygons ("smooth"); "constant" is taken as it, warned once. */
static void req_shadinginterpolation(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *s = rib_take_str(r, a, &pos, "the interpolation");
    if (!s || rib_no_more(r, a, pos) < 0 || strcmp(s, "smooth") == 0)
        return;
    if (strcmp(s, "constant") != 0)
        rib_warning(r, r->req_line, "unknown 'ShadingInterpolation' '%s' (using \"smooth\")", s);
    else if (!r->interp_warned++)
        rib_warning(r, r->req_line, "'ShadingInterpolation' \"constant\" is not supported: "
                    "colours are interpolated (\"smooth\")");
}

/* Sides 1|2 */
static void req_sides(Rib *r, const RibArgs *a, int variant)
{
    float v;
    int pos = 0;
    if (rib_take_nums(r, a, &pos, &v, 1) < 0 || rib_no_more(r, a, pos) < 0)
        return;
    if (v != 1 && v != 2) {
        rib_error(r, r->req_line, "'Sides' must be 1 or 2");
        return;
    }
    rib_attr_mut(r)->sides = (int)v;
}

/* ReverseOrientation */
static void req_reverseorientation(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    Attributes *at = rib_attr_mut(r);
    at->orientation_inside = !at->orientation_inside;
}

/* Orientation "outside"|"inside"|"lh"|"rh": "outside" (the default) keeps
 * the natural normals, "inside" reverses them. "lh" and "rh" name a
 * handedness, which RISpec compares with that of the current coordinate
 * system (the camera's left-handed one, mirrored by a current transform of
 * negative determinant): the same is "outside", the other "inside". So
 * "rh" after a camera transform that mirrors (Scale -1 1 1, the usual way
 * to a right-handed world) is "outside", as PRMan and BMRT render it. */
static void req_orientation(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *s = rib_take_str(r, a, &pos, "the orientation");
    if (!s || rib_no_more(r, a, pos) < 0)
        return;
    const double (*m)[4] = r->xformd.m;
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    int right = det < 0;
    if (strcmp(s, "outside") == 0)
        rib_attr_mut(r)->orientation_inside = 0;
    else if (strcmp(s, "inside") == 0)
        rib_attr_mut(r)->orientation_inside = 1;
    else if (strcmp(s, "lh") == 0)
        rib_attr_mut(r)->orientation_inside = right;
    else if (strcmp(s, "rh") == 0)
        rib_attr_mut(r)->orientation_inside = !right;
    else
        rib_error(r, r->req_line, "unknown orientation '%s'", s);
}

/* BMRT's Attribute "render" "visibility" bits: 1 camera, 2 reflection
 * (trace) rays, 4 shadow (transmission) rays. */
static void rib_render_visibility(Rib *r, int bits)
{
    Attributes *at = rib_attr_mut(r);
    at->visible_camera = (bits & 1) != 0;
    at->visible_trace = (bits & 2) != 0;
    if (!(bits & 4))
        at->transmission = TRANSMIT_TRANSPARENT;
    else if (at->transmission == TRANSMIT_TRANSPARENT)
        at->transmission = TRANSMIT_OS;
}

/* String-valued attributes PRMan 11-12 and BMRT write: "visibility"
 * "transmission" "opaque"|"transparent"|"Os"|"shader" and BMRT's "render"
 * "casts_shadows" "opaque"|"none"|"Os"|"shade" set how transmission rays
 * see the primitives; "light" "shadows" "on"|"off". Returns 0 for another
 * name (the caller goes on). */
static int rib_attribute_str(Rib *r, const char *group, const RibParam *p)
{
    int transmission = strcmp(group, "visibility") == 0 && strcmp(p->name, "transmission") == 0;
    int casts = strcmp(group, "render") == 0 && strcmp(p->name, "casts_shadows") == 0;
    int shadows = strcmp(group, "light") == 0 && strcmp(p->name, "shadows") == 0;
    if (!transmission && !casts && !shadows)
        return 0;
    const char *v = rib_param_str(r, p);
    if (!v)
        return 1;
    if (shadows) {
        if (strcmp(v, "on") != 0 && strcmp(v, "off") != 0)
            rib_warning(r, p->line, "'light' 'shadows' '%s' is neither \"on\" nor \"off\" "
                        "(ignored)", v);
        else
            rib_attr_mut(r)->light_shadows = v[1] == 'n';
        return 1;
    }
    Transmission mode = TRANSMIT_OPAQUE;
    if (strcmp(v, transmission ? "transparent" : "none") == 0)
        mode = TRANSMIT_TRANSPARENT;
    else if (strcmp(v, "Os") == 0)
        mode = TRANSMIT_OS;
    else if (strcmp(v, transmission ? "shader" : "shade") == 0)
        mode = TRANSMIT_SHADER;
    else if (strcmp(v, "opaque") != 0)
        rib_warning(r, p->line, "unknown '%s' '%s' value '%s' (taken as \"opaque\")", group,
                    p->name, v);
    rib_attr_mut(r)->transmission = mode;
    return 1;
}

/* Attribute "trace" "bias" f | "visibility" "camera"|"trace"|"transmission"|
 *         "diffuse"|"specular" i | "identifier" "name" s | "light" "nsamples" i |
 *         "trimcurve" "sense" "inside"|"outside" */
static void req_attribute(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *group = rib_take_str(r, a, &pos, "the attribute name");
    if (!group)
        return;
    RibParams ps = {0};
    if (rib_take_params_ex(r, a, pos, &ps, 1) < 0)
        goto done;
    for (int i = 0; i < ps.len; i++) {
        const RibParam *p = &ps.data[i];
        float v;
        if (p->val->is_str && rib_attribute_str(r, group, p))
            continue;
        if (strcmp(group, "render") == 0 && strcmp(p->name, "visibility") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0)
                rib_render_visibility(r, (int)v);
        } else if (strcmp(group, "trace") == 0 && strcmp(p->name, "bias") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0)
                rib_attr_mut(r)->trace_bias = v;
        } else if (strcmp(group, "visibility") == 0 && strcmp(p->name, "camera") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0)
                rib_attr_mut(r)->visible_camera = v != 0;
        } else if (strcmp(group, "visibility") == 0 && strcmp(p->name, "transmission") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0)
                rib_attr_mut(r)->transmission = v != 0 ? TRANSMIT_OS : TRANSMIT_TRANSPARENT;
        } else if (strcmp(group, "visibility") == 0 &&
                   (strcmp(p->name, "trace") == 0 || strcmp(p->name, "diffuse") == 0 ||
                    strcmp(p->name, "specular") == 0)) {
            if (rib_param_floats(r, p, &v, 1) == 0)
                rib_attr_mut(r)->visible_trace = v != 0;
        } else if (strcmp(group, "displacementbound") == 0 && strcmp(p->name, "sphere") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0) {
                if (v < 0)
                    rib_warning(r, p->line, "'displacementbound' 'sphere' %g is negative (taken "
                                "as 0)", v);
                rib_attr_mut(r)->displacement_bound = v > 0 && isfinite(v) ? v : 0;
            }
        } else if (strcmp(group, "displacementbound") == 0 &&
                   strcmp(p->name, "coordinatesystem") == 0) {
            const char *cs = rib_param_str(r, p);
            if (cs && strcmp(cs, "object") != 0 && strcmp(cs, "shader") != 0)
                rib_warning(r, p->line, "displacementbound in '%s' is taken in object space", cs);
        } else if (strcmp(group, "light") == 0 && strcmp(p->name, "nsamples") == 0) {
            if (rib_param_floats(r, p, &v, 1) == 0) {
                if (v >= 1 && v <= 1024)
                    rib_attr_mut(r)->area_samples = (int)v;
                else
                    rib_warning(r, p->line, "'light' 'nsamples' %g is outside 1..1024 (ignored)",
                                (double)v);
            }
        } else if (strcmp(group, "trimcurve") == 0 && strcmp(p->name, "sense") == 0) {
            const char *sense = rib_param_str(r, p);
            if (sense && (!strcmp(sense, "inside") || !strcmp(sense, "outside")))
                rib_attr_mut(r)->trim_outside = !strcmp(sense, "outside");
            else if (sense)
                rib_warning(r, p->line, "'trimcurve' 'sense' \"%s\" is neither \"inside\" nor "
                            "\"outside\" (ignored)", sense);
        } else if (strcmp(group, "identifier") == 0 && strcmp(p->name, "name") == 0) {
            const char *id = rib_param_str(r, p);
            if (id)
                rib_attr_mut(r)->identifier = rib_scene_str(r, id);
        } else {
            rib_warning(r, p->line, "unknown attribute '%s' '%s' (ignored)", group, p->name);
        }
    }
done:
    SL_BUF_FREE(ps);
}

/* ---- dispatch -------------------------------------------------------- */

/* RQ_FRAME: a frame/world boundary or ObjectBegin: never inside an object
 * definition (it ends one, with an error) and it ends a motion block;
 * RQ_NEST: nesting that ends a motion block; RQ_OPTION: not in an object. */
enum { RQ_FRAME = 1, RQ_NEST = 2, RQ_OPTION = 4 };

static const struct { const char *name; RibRequest *fn; int flags, variant; } rib_requests[] = {
    {"Format", req_format, RQ_OPTION, 0},
    {"Projection", req_projection, RQ_OPTION, 0},
    {"ScreenWindow", req_screenwindow, RQ_OPTION, 0},
    {"Clipping", req_clipping, RQ_OPTION, 0},
    {"PixelSamples", req_pixelsamples, RQ_OPTION, 0},
    {"PixelFilter", req_pixelfilter, RQ_OPTION, 0},
    {"Display", req_display, RQ_OPTION, 0},
    {"Option", req_option, RQ_OPTION, 0},
    {"Declare", req_declare, 0, 0},
    {"FrameBegin", req_framebegin, RQ_FRAME, 0},
    {"FrameEnd", req_frameend, RQ_FRAME, 0},
    {"WorldBegin", req_worldbegin, RQ_FRAME, 0},
    {"WorldEnd", req_worldend, RQ_FRAME, 0},
    {"AttributeBegin", req_attributebegin, RQ_NEST, 0},
    {"AttributeEnd", req_attributeend, RQ_NEST, 0},
    {"TransformBegin", req_transformbegin, RQ_NEST, 0},
    {"TransformEnd", req_transformend, RQ_NEST, 0},
    {"Identity", req_identity, 0, 0},
    {"Translate", req_translate, 0, 0},
    {"Rotate", req_rotate, 0, 0},
    {"Scale", req_scale, 0, 0},
    {"ConcatTransform", req_concattransform, 0, 0},
    {"Transform", req_transform, 0, 0},
    {"Color", req_color, 0, RIB_COLOR},
    {"Opacity", req_color, 0, RIB_OPACITY},
    {"ShadingRate", req_shadingrate, 0, 0},
    {"Surface", req_surface, 0, 0},
    {"Displacement", req_displacement, 0, RIB_DISPLACEMENT},
    {"Atmosphere", req_displacement, 0, RIB_ATMOSPHERE},
    {"Interior", req_interior, 0, 0},
    {"Exterior", req_interior, 0, 0},
    {"LightSource", req_lightsource, 0, RIB_LIGHT},
    {"AreaLightSource", req_lightsource, 0, RIB_AREALIGHT},
    {"Imager", req_imager, RQ_OPTION, 0},
    {"Illuminate", req_illuminate, 0, 0},
    {"MakeTexture", req_maketexture, RQ_OPTION, OIIO_MAKE_TEXTURE},
    {"MakeLatLongEnvironment", req_maketexture, RQ_OPTION, OIIO_MAKE_LATLONG},
    {"MakeShadow", req_maketexture, RQ_OPTION, OIIO_MAKE_SHADOW},
    {"CoordinateSystem", req_coordinatesystem, 0, 0},
    {"Attribute", req_attribute, 0, 0},
    {"Sides", req_sides, 0, 0},
    {"ReverseOrientation", req_reverseorientation, 0, 0},
    {"Orientation", req_orientation, 0, 0},
    {"Sphere", req_sphere, 0, 0},
    {"Disk", req_quadric, 0, QUAD_DISK},
    {"Cylinder", req_quadric, 0, QUAD_CYLINDER},
    {"Cone", req_quadric, 0, QUAD_CONE},
    {"Paraboloid", req_quadric, 0, QUAD_PARABOLOID},
    {"Hyperboloid", req_quadric, 0, QUAD_HYPERBOLOID},
    {"Torus", req_quadric, 0, QUAD_TORUS},
    {"Polygon", req_polygon, 0, 0},
    {"Patch", req_patch, 0, RIB_PATCH},
    {"Basis", req_basis, 0, 0},
    {"PatchMesh", req_patch, 0, RIB_PATCHMESH},
    {"NuPatch", req_nupatch, 0, 0},
    {"TrimCurve", req_trimcurve, 0, 0},
    {"PointsPolygons", req_pointspolygons, 0, 0},
    {"Blobby", req_blobby, 0, 0},
    {"Curves", req_curves, 0, 0},
    {"Points", req_points, 0, 0},
    {"version", req_version, 0, 0},
    {"FrameAspectRatio", req_frameaspectratio, RQ_OPTION, 0},
    {"CropWindow", req_cropwindow, RQ_OPTION, 0},
    {"Exposure", req_exposure, RQ_OPTION, 0},
    {"Quantize", req_quantize, RQ_OPTION, 0},
    {"Skew", req_skew, 0, 0},
    {"Perspective", req_perspective, 0, 0},
    {"Matte", req_matte, 0, 0},
    {"GeneralPolygon", req_generalpolygon, 0, 0},
    {"PointsGeneralPolygons", req_pointsgeneralpolygons, 0, 0},
    {"SubdivisionMesh", req_subdivisionmesh, 0, 0},
    {"Geometry", req_geometry, 0, 0},
    {"SolidBegin", req_solidbegin, RQ_NEST, 0},
    {"SolidEnd", req_solidend, RQ_NEST, 0},
    {"MotionBegin", req_motionbegin, 0, 0},
    {"MotionEnd", req_motionend, 0, 0},
    {"ObjectBegin", req_objectbegin, RQ_FRAME, 0},
    {"ObjectEnd", req_objectend, RQ_NEST, 0},
    {"ObjectInstance", req_objectinstance, 0, 0},
    {"ReadArchive", req_readarchive, 0, 0},
    {"ArchiveBegin", req_archivebegin, 0, 0},
    {"ArchiveEnd", req_archiveend, 0, 0},
    {"Procedural", req_procedural, 0, 0},
    {"TextureCoordinates", req_texturecoordinates, 0, 0},
    {"MakeCubeFaceEnvironment", req_makecubefaceenvironment, RQ_OPTION, 0},
    {"Hider", req_hider, RQ_OPTION, 0},
    {"Shutter", req_shutter, RQ_OPTION, 0},
    {"PixelVariance", req_pixelvariance, RQ_OPTION, 0},
    {"GeometricApproximation", req_geometricapproximation, 0, 0},
    {"GeometricRepresentation", req_geometricrepresentation, 0, 0},
    {"DepthOfField", req_depthoffield, RQ_OPTION, 0},
    {"ShadingInterpolation", req_shadinginterpolation, 0, 0},
    {"CoordSysTransform", req_coordsystransform, 0, 0},
    {"Detail", req_detail, 0, 0},
    {"DetailRange", req_detailrange, 0, 0},
};

/* Play one request whose arguments are read: recorded inside an object
 * definition, skipped after the first inside a motion block, else run. */
void rib_dispatch(Rib *r, const RibArgs *a)
{
    RibRequest *fn = NULL;
    int flags = 0, variant = 0;
    for (size_t i = 0; i < sizeof rib_requests / sizeof rib_requests[0]; i++)
        if (strcmp(rib_requests[i].name, r->req_name) == 0)
            fn = rib_requests[i].fn, flags = rib_requests[i].flags,
            variant = rib_requests[i].variant;
    if (!fn) {
        rib_warning(r, r->req_line, "unknown request '%s' (skipped)", r->req_name);
        return;
    }
    if (r->defining == 2 && fn != req_archiveend) {
        rib_record(r, a);
        return;
    }
    if (r->defining == 1 && fn != req_objectend) {
        if (flags & RQ_FRAME) {
            rib_error(r, r->req_line, "'ObjectBegin' at line %d is not closed before '%s'",
                      r->object_line, r->req_name);
            r->defining = 0;
            r->object_reqs.len = 0;
        } else if (flags & RQ_OPTION) {
            rib_error(r, r->req_line, "'%s' inside the 'ObjectBegin' at line %d (an option "
                      "cannot be part of an object)", r->req_name, r->object_line);
            return;
        } else {
            rib_record(r, a);
            return;
        }
    }
    if (r->in_motion && fn != req_motionend && fn != req_motionbegin) {
        if (flags & (RQ_FRAME | RQ_NEST)) {
            rib_error(r, r->req_line, "'MotionBegin' at line %d is not closed before '%s'",
                      r->motion_line, r->req_name);
            r->in_motion = 0;
        } else if (++r->motion_seen > 1) {
            return;          /* a later time's value: no motion blur, t0 only */
        }
    }
    fn(r, a, variant);
}

/* Read and play requests until the end of the current input. */
void rib_run_requests(Rib *r)
{
    RibArgs args = {0};
    while (!r->stop) {
        Token t = rib_lex_take(r);
        if (t.kind == TK_EOF)
            break;
        if (t.kind != TK_NAME) {
            if (t.kind != TK_BAD)
                rib_error(r, t.line, "expected a request name, found %s",
                          t.kind == TK_NUM ? "a number" : t.kind == TK_STR ? "a string" : "'['/']'");
            /* Skip to the next request name without more messages. */
            while (!r->stop) {
                Token u = rib_lex_peek(r);
                if (u.kind == TK_EOF || u.kind == TK_NAME)
                    break;
                rib_lex_take(r);
            }
            sl_arena_reset(&r->req);
            continue;
        }
        r->req_line = t.line;
        memcpy(r->req_name_buf, t.name, sizeof t.name);
        r->req_name = r->req_name_buf;
        args.len = 0;
        int errors_before = r->scene->nerrors;
        rib_read_args(r, &args);
        if (r->scene->nerrors == errors_before)
            rib_request(r, r->req_name, t.line, &args);   /* else its arguments were
                                                              malformed (and reported) */
        sl_arena_reset(&r->req);
    }
    SL_BUF_FREE(args);
}

/* A request by name with its arguments read: what the RIB reader makes of
 * each request in its input and what the C API (render/ri.c) makes of
 * each call, so both play the one table above. */
void rib_request(Rib *r, const char *name, int line, const RibArgs *a)
{
    r->req_line = line;
    if (name != r->req_name_buf) {
        snprintf(r->req_name_buf, sizeof r->req_name_buf, "%s", name);
        r->req_name = r->req_name_buf;
    }
    rib_dispatch(r, a);
}

void rib_session_end(Rib *r, const char *what)
{
    if (r->stop)
        return;
    r->req_line = r->line;
    r->req_name = what;
    if (r->defining)
        rib_warning(r, r->line, "'%s' at line %d has no '%s'",
                    r->defining == 2 ? "ArchiveBegin" : "ObjectBegin", r->object_line,
                    r->defining == 2 ? "ArchiveEnd" : "ObjectEnd");
    if (r->in_motion)
        rib_warning(r, r->line, "'MotionBegin' at line %d has no 'MotionEnd'", r->motion_line);
    if (r->in_world) {
        rib_warning(r, r->line, "'WorldBegin' at line %d has no 'WorldEnd'",
                    r->stack.len ? r->stack.data[0].line : 0);
        for (int i = r->stack.len - 1; i >= 0; i--)
            if (r->stack.data[i].kind == LV_WORLD) {
                r->stack.len = i;
                break;
            }
        rib_end_world(r);
    }
    if (r->in_frame)
        rib_warning(r, r->line, "'FrameBegin' has no 'FrameEnd'");
}

void rib_session_init(Rib *r, Scene *scene, const RibConfig *cfg, const char *name,
                      const char *dir)
{
    memset(r, 0, sizeof *r);
    r->scene = scene;
    r->diag = cfg && cfg->diag ? cfg->diag : stderr;
    r->report = cfg ? cfg->report : NULL;
    r->max_errors = cfg && cfg->max_errors > 0 ? cfg->max_errors : 20;
    r->threads_override = cfg ? cfg->threads : 0;
    r->world_end = cfg ? cfg->world_end : NULL;
    r->user = cfg ? cfg->user : NULL;
    r->max_input = cfg && cfg->max_input ? cfg->max_input : RIB_DEFAULT_MAX_INPUT;
    r->max_token = cfg ? cfg->max_token : 0;
    r->max_request = cfg ? cfg->max_request : 0;
    r->file = rib_scene_str(r, name);
    r->line = 1;

    const char *extra = cfg && cfg->searchpath ? cfg->searchpath : "";
    size_t n = strlen(extra) + strlen(dir ? dir : "") + strlen(SL_SHADER_DIR) + 8;
    char *def = sl_malloc(n);
    snprintf(def, n, "%s%s.%s%s:%s", extra, extra[0] ? ":" : "", dir ? ":" : "", dir ? dir : "",
             SL_SHADER_DIR);
    r->default_path = rib_scene_str(r, def);
    sl_free(def);
    if (r->threads_override > 0)
        scene->opt.threads = r->threads_override;

    rib_set_xform(r, ribmat_identity());
    r->world_to_camera = r->xformd;
    Attributes *at = sl_arena_alloc(&scene->arena, sizeof *at);
    at->color[0] = at->color[1] = at->color[2] = 1.0f;
    at->opacity[0] = at->opacity[1] = at->opacity[2] = 1.0f;
    at->shading_rate = 1.0f;
    at->trace_bias = -1.0f;
    at->visible_camera = 1;
    at->visible_trace = 1;
    at->sides = 2;
    at->area_light = -1;
    at->area_samples = 16;
    rib_set_basis(at, 0, "bezier");
    rib_set_basis(at, 1, "bezier");
    SL_PUSH(scene->attrs, at);
    r->attr = at;
}

void rib_session_free(Rib *r)
{
    SL_BUF_FREE(r->frame_opt.displays);
    SL_BUF_FREE(r->frame_opt.aovs);
    SL_BUF_FREE(r->stack);
    SL_BUF_FREE(r->decls);
    SL_BUF_FREE(r->bin_strings);
    SL_BUF_FREE(r->shader_cache);
    SL_BUF_FREE(r->object_reqs);
    SL_BUF_FREE(r->objects);
    SL_BUF_FREE(r->archives);
    sl_arena_free(&r->req);
}

static int rib_parse(Scene *scene, const char *text, size_t len, const char *name,
                     const char *dir, const RibConfig *cfg)
{
    Rib r;
    int errors_before = scene->nerrors;
    rib_session_init(&r, scene, cfg, name, dir);
    r.src = text;
    r.len = len;
    rib_run_requests(&r);
    rib_session_end(&r, "end of file");
    rib_session_free(&r);
    return scene->nerrors > errors_before ? -1 : 0;
}

int rib_parse_mem(Scene *scene, const char *text, size_t len, const char *name,
                  const RibConfig *cfg)
{
    return rib_parse(scene, text, len, name ? name : "<memory>", NULL, cfg);
}

/* A whole file in a malloc'd buffer, gzip-compressed or not ("-": the
 * standard input); NULL with the reason in err. */
void rib_too_large(char *err, size_t errlen, const char *text, size_t len, uint64_t limit)
{
    size_t lines = 1;
    for (const char *p = text, *end = text + len; (p = memchr(p, '\n', (size_t)(end - p))); p++)
        lines++;
    snprintf(err, errlen, "more than %llu bytes (line %zu reached), the input limit "
             "(rendrib --max-input BYTES or Option \"limits\" \"inputsize\" [bytes] raises it)",
             (unsigned long long)limit, lines);
}

RibLimits rib_limits(const Rib *r)
{
    const Options *o = &r->scene->opt;
    RibLimits l = {o->max_input ? o->max_input : r->max_input,
                   o->max_token ? o->max_token : r->max_token,
                   o->max_request ? o->max_request : r->max_request};
    return l;
}

char *rib_read_text(const char *path, size_t *lenp, const RibLimits *lim, char *err,
                    size_t errlen)
{
    uint64_t limit = lim->input ? lim->input : RIB_DEFAULT_MAX_INPUT;
    RibScan scan;
    rib_scan_init(&scan, lim->token, lim->request);
    int fd = strcmp(path, "-") == 0 ? dup(0) : open(path, O_RDONLY);
    gzFile f = fd >= 0 ? gzdopen(fd, "rb") : NULL;
    if (!f) {
        snprintf(err, errlen, "%s", strerror(errno ? errno : ENOMEM));
        if (fd >= 0)
            close(fd);
        return NULL;
    }
    size_t cap = 1 << 16, len = 0;
    char *text = sl_malloc(cap);
    int got, endless = 0;
    while ((got = gzread(f, text + len, (unsigned)(cap - len))) > 0) {
        endless = rib_scan(&scan, text + len, (size_t)got, err, errlen) < 0;
        len += (size_t)got;
        if (len > limit || endless)
            break;
        if (len == cap)
            text = sl_realloc(text, cap *= 2);
    }
    int zerr = 0;
    const char *why = got < 0 ? gzerror(f, &zerr) : NULL;
    if (why)
        snprintf(err, errlen, "%s", zerr == Z_ERRNO ? strerror(errno) : why);
    else if (len > limit && !endless)
        rib_too_large(err, errlen, text, (size_t)limit, limit);
    gzclose(f);
    if (why || len > limit || endless) {
        sl_free(text);
        return NULL;
    }
    *lenp = len;
    return text;
}

int rib_parse_file(Scene *scene, const char *path, const RibConfig *cfg)
{
    FILE *diag = cfg && cfg->diag ? cfg->diag : stderr;
    char err[512];
    size_t len = 0;
    RibLimits lim = {cfg ? cfg->max_input : 0, cfg ? cfg->max_token : 0,
                     cfg ? cfg->max_request : 0};
    char *text = rib_read_text(path, &len, &lim, err, sizeof err);
    if (!text) {
        fprintf(diag, "%s: error: cannot read RIB file: %s\n", path, err);
        scene->nerrors++;
        return -1;
    }
    int in = strcmp(path, "-") == 0;
    const char *slash = in ? NULL : strrchr(path, '/');
    char *dir = slash ? sl_strndup(path, (size_t)(slash - path) + (slash == path)) : NULL;
    int rc = rib_parse(scene, text, len, in ? "<stdin>" : path, dir, cfg);
    sl_free(dir);
    sl_free(text);
    return rc;
}
