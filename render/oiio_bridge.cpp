// oiio_bridge.cpp: OpenImageIO behind a few C functions (see oiio_bridge.h).
//
// Built as its own shared library and loaded with dlopen by the renderer
// only when an image format other than EXR is asked for, or a shader
// reads a texture. Each function catches everything so no C++ exception
// crosses into C. Arranged as: image read/write (whole, or a file written
// row by row as a render's rows arrive), the tiles of a frame (where an
// image lies, pasting tiles into one), the comparison of two
// images (ImageBufAlgo::compare, as idiff counts), make_texture, then the
// texture system (creation, handles, the batched lookup with the one
// conversion of lat-long directions, file facts, the check that a
// scanline map is whole).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <strings.h>
#include <string>
#include <vector>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>
#include "oiio_bridge.h"

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TextureOpt;
using OIIO::TextureSystem;
using OIIO::TypeDesc;
using OIIO::ustring;

static void set_err(char *err, size_t errlen, const char *path, const std::string &msg)
{
    if (err && errlen)
        std::snprintf(err, errlen, "%s: %s", path, msg.empty() ? "unknown error" : msg.c_str());
}

// Write one image of the spec's size from data in fmt: 0, or -1 with err set.
// format names the file format (NULL: the name's extension says).
static int write_spec(const char *path, const char *format, const ImageSpec &spec, TypeDesc fmt,
                      const void *data, char *err, size_t errlen)
{
    std::unique_ptr<ImageOutput> out = ImageOutput::create(format && *format ? format : path);
    if (!out) {
        set_err(err, errlen, path, OIIO::geterror());
        return -1;
    }
    if (!out->open(path, spec) || !out->write_image(fmt, data)) {
        set_err(err, errlen, path, out->geterror());
        out->close();
        return -1;
    }
    if (!out->close()) {
        set_err(err, errlen, path, out->geterror());
        return -1;
    }
    return 0;
}

// Where the pixels sit in their frame (oiio_bridge.h's origin).
static void set_origin(ImageSpec &spec, const int *origin)
{
    if (!origin)
        return;
    spec.x = origin[0];
    spec.y = origin[1];
    spec.full_x = spec.full_y = 0;
    spec.full_width = origin[2];
    spec.full_height = origin[3];
}

// A TIFF "compression" as OIIO names it ("deflate" is its "zip").
static void set_compression(ImageSpec &spec, const char *compression)
{
    if (compression && *compression)
        spec.attribute("compression", std::strcmp(compression, "deflate") == 0 ? "zip" : compression);
}

// The spec of an image to write: its size, pixel type, channel names
// (OIIO's defaults when NULL), alpha when the fourth channel is "A", the
// view's matrices when given, its place in the frame and its compression.
static ImageSpec out_spec(int w, int h, int nchannels, TypeDesc fmt, const char *const *chnames,
                          const float *worldtocamera, const float *worldtoscreen,
                          const int *origin, const char *compression)
{
    ImageSpec spec(w, h, nchannels, fmt);
    if (chnames)
        for (int c = 0; c < nchannels; c++)
            spec.channelnames[c] = chnames[c];
    if (nchannels == 4 && spec.channelnames[3] == "A")
        spec.alpha_channel = 3;
    if (worldtocamera)
        spec.attribute("worldtocamera", OIIO::TypeMatrix, worldtocamera);
    if (worldtoscreen)
        spec.attribute("worldtoscreen", OIIO::TypeMatrix, worldtoscreen);
    set_origin(spec, origin);
    set_compression(spec, compression);
    return spec;
}

extern "C" int oiio_write_image(const char *path, int w, int h, const int *origin, int nchannels,
                                const void *data, int bits, const char *format, const char *compression, char *err,
                                size_t errlen)
{
    try {
        if (w <= 0 || h <= 0 || nchannels <= 0 || (bits != 8 && bits != 16)) {
            set_err(err, errlen, path, "bad image size or bit depth");
            return -1;
        }
        TypeDesc fmt = bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8;
        ImageSpec spec = out_spec(w, h, nchannels, fmt, nullptr, nullptr, nullptr, origin,
                                  compression);
        return write_spec(path, format, spec, fmt, data, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_read_image(const char *path, int *w, int *h, int *nchannels, float **pixels,
                               char *err, size_t errlen)
{
    *pixels = nullptr;
    try {
        std::unique_ptr<ImageInput> in = ImageInput::open(path);
        if (!in) {
            set_err(err, errlen, path, OIIO::geterror());
            return -1;
        }
        const ImageSpec &spec = in->spec();
        size_t n = (size_t)spec.width * (size_t)spec.height * (size_t)spec.nchannels;
        float *buf = static_cast<float *>(std::malloc(n ? n * sizeof(float) : 1));
        if (!buf) {
            set_err(err, errlen, path, "out of memory");
            return -1;
        }
        if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf)) {
            set_err(err, errlen, path, in->geterror());
            std::free(buf);
            return -1;
        }
        *w = spec.width;
        *h = spec.height;
        *nchannels = spec.nchannels;
        *pixels = buf;
        in->close();
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

extern "C" void oiio_free(void *p) { std::free(p); }

extern "C" int oiio_write_float_image(const char *path, int w, int h, const int *origin,
                                      int nchannels, const float *data, const char *const *chnames,
                                      const float *worldtocamera, const float *worldtoscreen,
                                      const char *format, const char *compression, char *err,
                                      size_t errlen)
{
    try {
        if (w <= 0 || h <= 0 || nchannels <= 0 || nchannels > 64) {
            set_err(err, errlen, path, "bad image size or channel count");
            return -1;
        }
        ImageSpec spec = out_spec(w, h, nchannels, TypeDesc::FLOAT, chnames, worldtocamera,
                                  worldtoscreen, origin, compression);
        return write_spec(path, format, spec, TypeDesc::FLOAT, data, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

// A file opened for rows in order (oiio_open_image): the output, its path
// and the bytes of one row.
struct RowOut {
    std::unique_ptr<ImageOutput> out;
    std::string path;
    TypeDesc fmt;
    size_t row_bytes;
};

extern "C" void *oiio_open_image(const char *path, int w, int h, const int *origin, int nchannels,
                                 int bits,
                                 const char *const *chnames, const float *worldtocamera,
                                 const float *worldtoscreen, const char *format,
                                 const char *compression, char *err, size_t errlen)
{
    try {
        if (w <= 0 || h <= 0 || nchannels <= 0 || nchannels > 64 ||
            (bits != 8 && bits != 16 && bits != 32)) {
            set_err(err, errlen, path, "bad image size, channel count or bit depth");
            return nullptr;
        }
        TypeDesc fmt = bits == 32 ? TypeDesc::FLOAT : bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8;
        ImageSpec spec = out_spec(w, h, nchannels, fmt, chnames, worldtocamera, worldtoscreen,
                                  origin, compression);
        std::unique_ptr<RowOut> r(new RowOut);
        r->out = ImageOutput::create(format && *format ? format : path);
        if (!r->out) {
            set_err(err, errlen, path, OIIO::geterror());
            return nullptr;
        }
        if (!r->out->open(path, spec)) {
            set_err(err, errlen, path, r->out->geterror());
            r->out->close();
            return nullptr;
        }
        r->path = path;
        r->fmt = fmt;
        r->row_bytes = (size_t)w * (size_t)nchannels * fmt.size();
        return r.release();
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return nullptr;
}

extern "C" int oiio_write_rows(void *handle, int y0, int y1, const void *data, char *err,
                               size_t errlen)
{
    RowOut *r = static_cast<RowOut *>(handle);
    try {
        const ImageSpec &spec = r->out->spec();
        if (!r->out->write_scanlines(spec.y + y0, spec.y + y1, 0, r->fmt, data)) {
            set_err(err, errlen, r->path.c_str(), r->out->geterror());
            return -1;
        }
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, r->path.c_str(), e.what());
    } catch (...) {
        set_err(err, errlen, r->path.c_str(), "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_close_image(void *handle, char *err, size_t errlen)
{
    RowOut *r = static_cast<RowOut *>(handle);
    int rc = 0;
    try {
        if (!r->out->close()) {
            set_err(err, errlen, r->path.c_str(), r->out->geterror());
            rc = -1;
        }
    } catch (...) {
        set_err(err, errlen, r->path.c_str(), "exception in OpenImageIO");
        rc = -1;
    }
    delete r;
    return rc;
}

// ---- tiles --------------------------------------------------------------

extern "C" int oiio_image_geometry(const char *path, int geom[6], int *nchannels, char *err,
                                   size_t errlen)
{
    try {
        std::unique_ptr<ImageInput> in = ImageInput::open(path);
        if (!in) {
            set_err(err, errlen, path, OIIO::geterror());
            return -1;
        }
        const ImageSpec &spec = in->spec();
        bool keeps_frame = std::strcmp(in->format_name(), "png") != 0;
        geom[0] = spec.x;
        geom[1] = spec.y;
        geom[2] = spec.width;
        geom[3] = spec.height;
        geom[4] = keeps_frame ? spec.full_x + spec.full_width : 0;
        geom[5] = keeps_frame ? spec.full_y + spec.full_height : 0;
        *nchannels = spec.nchannels;
        in->close();
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_merge_images(const char *path, const char *format, const char *const *tiles,
                                 int n, const int rect[4], const int full[2], char *err,
                                 size_t errlen)
{
    try {
        ImageSpec spec;
        std::vector<unsigned char> px;
        size_t pixel = 0;
        for (int i = 0; i < n; i++) {
            std::unique_ptr<ImageInput> in = ImageInput::open(tiles[i]);
            if (!in) {
                set_err(err, errlen, tiles[i], OIIO::geterror());
                return -1;
            }
            const ImageSpec &ts = in->spec();
            if (i == 0) {
                spec = ts;
                spec.x = rect[0];
                spec.y = rect[1];
                spec.width = rect[2];
                spec.height = rect[3];
                spec.full_x = spec.full_y = 0;
                spec.full_width = full[0];
                spec.full_height = full[1];
                spec.tile_width = spec.tile_height = spec.tile_depth = 0;
                pixel = spec.pixel_bytes(true);
                px.assign((size_t)rect[2] * (size_t)rect[3] * pixel, 0);
            } else if (ts.format != spec.format || ts.nchannels != spec.nchannels) {
                set_err(err, errlen, tiles[i], "its pixel type or channels differ from the first "
                        "tile's");
                return -1;
            }
            std::vector<unsigned char> tp((size_t)ts.width * (size_t)ts.height * pixel);
            if (!in->read_image(0, 0, 0, ts.nchannels, spec.format, tp.data())) {
                set_err(err, errlen, tiles[i], in->geterror());
                return -1;
            }
            for (int y = 0; y < ts.height; y++)
                std::memcpy(&px[((size_t)(ts.y - rect[1] + y) * (size_t)rect[2] +
                                 (size_t)(ts.x - rect[0])) * pixel],
                            &tp[(size_t)y * (size_t)ts.width * pixel], (size_t)ts.width * pixel);
            in->close();
        }
        return write_spec(path, format, spec, spec.format, px.data(), err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

// Both images read whole as float; 0, or -1 with err set when either
// cannot be read or their sizes or channel counts differ.
static int read_pair(const char *a, const char *b, OIIO::ImageBuf &A, OIIO::ImageBuf &B, char *err,
                     size_t errlen)
{
    A.reset(a);
    B.reset(b);
    if (!A.read(0, 0, true, TypeDesc::FLOAT)) {
        set_err(err, errlen, a, A.geterror());
        return -1;
    }
    if (!B.read(0, 0, true, TypeDesc::FLOAT)) {
        set_err(err, errlen, b, B.geterror());
        return -1;
    }
    const ImageSpec &sa = A.spec(), &sb = B.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        std::snprintf(err, errlen, "%s is %dx%d with %d channels, %s %dx%d with %d", a, sa.width,
                      sa.height, sa.nchannels, b, sb.width, sb.height, sb.nchannels);
        return -1;
    }
    return 0;
}

extern "C" int oiio_compare_images(const char *a, const char *b, double failthresh,
                                   OiioCompare *out, char *err, size_t errlen)
{
    try {
        OIIO::ImageBuf A, B;
        if (read_pair(a, b, A, B, err, errlen) != 0)
            return -1;
        OIIO::ImageBufAlgo::CompareResults cr =
            OIIO::ImageBufAlgo::compare(A, B, (float)failthresh, (float)failthresh);
        // cr.error is set whenever some pixel fails: a reading error shows in the buffers
        if (A.has_error() || B.has_error()) {
            set_err(err, errlen, A.has_error() ? a : b, A.has_error() ? A.geterror() : B.geterror());
            return -1;
        }
        out->meanerror = cr.meanerror;
        out->rms = cr.rms_error;
        out->psnr = cr.PSNR;
        out->maxerror = cr.maxerror;
        out->maxx = cr.maxx;
        out->maxy = cr.maxy;
        out->maxc = cr.maxc;
        out->nfail = cr.nfail;
        out->npixels = (long long)A.spec().width * A.spec().height;
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, a, e.what());
    } catch (...) {
        set_err(err, errlen, a, "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_write_difference(const char *a, const char *b, const char *path, char *err,
                                     size_t errlen)
{
    try {
        OIIO::ImageBuf A, B;
        if (read_pair(a, b, A, B, err, errlen) != 0)
            return -1;
        OIIO::ImageBuf D = OIIO::ImageBufAlgo::absdiff(A, B);
        if (D.has_error() || !D.write(path, TypeDesc::FLOAT)) {
            set_err(err, errlen, path, D.geterror());
            return -1;
        }
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_make_texture(int mode, const char *in, const char *out, const char *filter,
                                 const char *swrap, const char *twrap, char *err, size_t errlen)
{
    try {
        // A lat-long map written as EXR by MakeTxEnvLatl follows OpenEXR's
        // envmap layout (y up, texel centres on the borders), not RISpec's:
        // there it is made as a plain texture wrapping around in s, which
        // environment() reads in our layout.
        size_t len = std::strlen(out);
        bool exr = len >= 4 && !strcasecmp(out + len - 4, ".exr");
        OIIO::ImageBufAlgo::MakeTextureMode m = mode == OIIO_MAKE_SHADOW ? OIIO::ImageBufAlgo::MakeTxShadow
                                                : mode == OIIO_MAKE_LATLONG && !exr ? OIIO::ImageBufAlgo::MakeTxEnvLatl
                                                : OIIO::ImageBufAlgo::MakeTxTexture;
        if (mode == OIIO_MAKE_LATLONG && exr) {
            swrap = swrap && *swrap ? swrap : "periodic";
            twrap = twrap && *twrap ? twrap : "clamp";
        }
        ImageSpec config;
        config.tile_width = config.tile_height = 64;
        if (filter && *filter)
            config.attribute("maketx:filtername", filter);
        // the wrap modes go into the file, where the texture system reads them
        std::string sw = swrap && *swrap ? swrap : "black", tw = twrap && *twrap ? twrap : "black";
        config.attribute("wrapmodes", sw + "," + tw);
        // a name OIIO does not know a format for (prman's .tex, .shad,
        // .tdl) is written as TIFF, as those files are
        if (!std::unique_ptr<ImageOutput>(ImageOutput::create(out)))
            config.attribute("maketx:fileformatname", "tiff");
        if (!OIIO::ImageBufAlgo::make_texture(m, in, out, config)) {
            set_err(err, errlen, in, OIIO::geterror());
            return -1;
        }
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, in, e.what());
    } catch (...) {
        set_err(err, errlen, in, "exception in OpenImageIO");
    }
    return -1;
}

// ---- the texture system ---------------------------------------------------

extern "C" void *oiio_tex_new(char *err, size_t errlen)
{
    try {
        // The process's shared system: OIIO 2.4 deletes a private one
        // through the base class (a sized-delete mismatch AddressSanitizer
        // stops on), and one render per process wants one cache anyway.
        TextureSystem *ts = TextureSystem::create(true);
        if (!ts) {
            set_err(err, errlen, "texture system", OIIO::geterror());
            return nullptr;
        }
        ts->attribute("autotile", 64);
        ts->attribute("automip", 1);
        ts->attribute("latlong_up", "z");
        return ts;
    } catch (const std::exception &e) {
        set_err(err, errlen, "texture system", e.what());
    } catch (...) {
        set_err(err, errlen, "texture system", "exception in OpenImageIO");
    }
    return nullptr;
}

extern "C" void oiio_tex_free(void *ts)
{
    try {
        if (ts) {
            // the next render's system must see files as they are then
            static_cast<TextureSystem *>(ts)->invalidate_all(true);
            TextureSystem::destroy(static_cast<TextureSystem *>(ts), false);
        }
    } catch (...) {
    }
}

extern "C" void *oiio_tex_thread_new(void *ts)
{
    try {
        return static_cast<TextureSystem *>(ts)->create_thread_info();
    } catch (...) {
    }
    return nullptr;
}

extern "C" void oiio_tex_thread_free(void *ts, void *thread)
{
    try {
        if (thread)
            static_cast<TextureSystem *>(ts)->destroy_thread_info(
                static_cast<TextureSystem::Perthread *>(thread));
    } catch (...) {
    }
}

// The first line of an OIIO error message (they can run to several),
// without the "Invalid image file "name": " it puts before the reason.
static std::string first_line(std::string m)
{
    size_t nl = m.find('\n');
    if (nl != std::string::npos)
        m.resize(nl);
    const std::string lead = "Invalid image file \"";
    size_t end = m.find("\": ", lead.size());
    if (m.compare(0, lead.size(), lead) == 0 && end != std::string::npos)
        m.erase(0, end + 3);
    return m;
}

extern "C" void *oiio_tex_handle(void *tsv, void *thread, const char *name, char *err,
                                 size_t errlen)
{
    try {
        TextureSystem *ts = static_cast<TextureSystem *>(tsv);
        auto *pt = static_cast<TextureSystem::Perthread *>(thread);
        TextureSystem::TextureHandle *h = ts->get_texture_handle(ustring(name), pt);
        int res[2] = {0, 0};
        if (h && ts->good(h) &&
            ts->get_texture_info(h, pt, 0, ustring("resolution"), TypeDesc(TypeDesc::INT, 2), res) &&
            res[0] > 0 && res[1] > 0)
            return h;
        std::string m = first_line(ts->geterror());
        set_err(err, errlen, name, m.empty() ? "cannot be read as an image" : m);
    } catch (const std::exception &e) {
        set_err(err, errlen, name, e.what());
    } catch (...) {
        set_err(err, errlen, name, "exception in OpenImageIO");
    }
    return nullptr;
}

// Is the lat-long map's up axis y (a maketx --envlatl EXR says so)?
static bool env_y_up(TextureSystem *ts, TextureSystem::Perthread *pt,
                     TextureSystem::TextureHandle *h)
{
    ustring up;
    return ts->get_texture_info(h, pt, 0, ustring("oiio:updirection"), TypeDesc::STRING, &up) &&
           up == "y";
}

static float finite_or(float v, float d) { return std::isfinite(v) ? v : d; }

// Inputs OIIO can digest: finite and within +-lim (its filters assert on
// some extremes, and a coordinate of 1e30 means nothing in any map).
static float tame(float v, float lim)
{
    if (!std::isfinite(v))
        return 0.0f;
    return v < -lim ? -lim : v > lim ? lim : v;
}

extern "C" int oiio_tex_lookup(void *tsv, void *thread, void *handle, const OiioLookup *q,
                               char *err, size_t errlen)
{
    try {
        TextureSystem *ts = static_cast<TextureSystem *>(tsv);
        auto *pt = static_cast<TextureSystem::Perthread *>(thread);
        auto *h = static_cast<TextureSystem::TextureHandle *>(handle);
        TextureOpt opt;
        opt.firstchannel = q->firstchannel;
        opt.fill = q->fill;
        opt.interpmode = q->interp == OIIO_INTERP_CLOSEST ? TextureOpt::InterpClosest
                         : q->interp == OIIO_INTERP_BICUBIC ? TextureOpt::InterpSmartBicubic
                                                             : TextureOpt::InterpBilinear;
        bool yup = q->kind == OIIO_LOOKUP_ENVIRONMENT && env_y_up(ts, pt, h);
        int nch = q->nchannels < 1 ? 1 : q->nchannels > 4 ? 4 : q->nchannels;
        float res[4];
        bool ok = true;
        for (int i = 0; i < q->n; i++) {
            if (!q->mask[i])
                continue;
            float dx[3] = {0, 0, 0}, dy[3] = {0, 0, 0};
            for (int k = 0; k < 3; k++) {
                if (q->dx[k])
                    dx[k] = tame(q->dx[k][i], 1e3f);
                if (q->dy[k])
                    dy[k] = tame(q->dy[k][i], 1e3f);
            }
            // blur: a fraction of the map, 0 to 1
            opt.sblur = q->sblur ? tame(q->sblur[i], 1.0f) : 0.0f;
            opt.tblur = q->tblur ? tame(q->tblur[i], 1.0f) : 0.0f;
            opt.sblur = opt.sblur > 0 ? opt.sblur : 0.0f;
            opt.tblur = opt.tblur > 0 ? opt.tblur : 0.0f;
            bool r;
            if (q->kind == OIIO_LOOKUP_ENVIRONMENT) {
                float x = tame(q->coord[0][i], 1e6f), y = tame(q->coord[1][i], 1e6f),
                      z = tame(q->coord[2][i], 1e6f);
                // Ours (render/envmap.h): s = (atan2(y, x) + pi)/2pi, t =
                // acos(z)/pi, OIIO's z-up layout; its y-up map takes (-y, z, x).
                auto conv = [yup](float a, float b, float c) {
                    return yup ? OIIO::V3fParam(-b, c, a) : OIIO::V3fParam(a, b, c);
                };
                opt.sblur *= (float)M_PI;
                opt.tblur *= (float)M_PI;
                r = ts->environment(h, pt, opt, conv(x, y, z), conv(dx[0], dx[1], dx[2]),
                                    conv(dy[0], dy[1], dy[2]), nch, res);
            } else {
                float s = tame(q->coord[0][i], 1e6f), t = tame(q->coord[1][i], 1e6f);
                r = ts->texture(h, pt, opt, s, t, dx[0], dx[1], dy[0], dy[1], nch, res);
            }
            if (!r) {
                ok = false;
                for (int k = 0; k < nch; k++)
                    res[k] = q->fill;
            }
            for (int k = 0; k < nch; k++)
                q->out[k][i] = finite_or(res[k], q->fill);
        }
        if (!ok) {
            std::string m = first_line(ts->geterror());
            set_err(err, errlen, "texture", m.empty() ? "lookup failed" : m);
            return -1;
        }
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, "texture", e.what());
    } catch (...) {
        set_err(err, errlen, "texture", "exception in OpenImageIO");
    }
    return -1;
}

extern "C" int oiio_tex_info(void *tsv, void *thread, void *handle, const char *data, float *vals,
                             int max)
{
    try {
        TextureSystem *ts = static_cast<TextureSystem *>(tsv);
        auto *pt = static_cast<TextureSystem::Perthread *>(thread);
        auto *h = static_cast<TextureSystem::TextureHandle *>(handle);
        std::string d = data;
        if (d == "resolution" && max >= 2) {
            int r[2];
            if (!ts->get_texture_info(h, pt, 0, ustring("resolution"), TypeDesc(TypeDesc::INT, 2), r))
                return -1;
            vals[0] = (float)r[0], vals[1] = (float)r[1];
            return 2;
        }
        if (d == "channels" && max >= 1) {
            int c;
            if (!ts->get_texture_info(h, pt, 0, ustring("channels"), TypeDesc::INT, &c))
                return -1;
            vals[0] = (float)c;
            return 1;
        }
        if (d == "type" && max >= 1) {
            ustring f;
            vals[0] = 0;
            if (ts->get_texture_info(h, pt, 0, ustring("textureformat"), TypeDesc::STRING, &f)) {
                if (f == "Shadow" || f == "Deep Shadow")
                    vals[0] = 2;
                else if (f == "LatLong Environment")
                    vals[0] = 1;
            }
            return 1;
        }
        if ((d == "worldtocamera" || d == "worldtoscreen") && max >= 16) {
            float m[16];
            if (!ts->get_texture_info(h, pt, 0, ustring(d), OIIO::TypeMatrix, m))
                return -1;
            for (int k = 0; k < 16; k++)
                vals[k] = m[k];
            return 16;
        }
    } catch (...) {
    }
    return -1;
}

extern "C" int oiio_check_file(const char *path, char *err, size_t errlen)
{
    try {
        auto in = ImageInput::open(path);
        if (!in) {
            set_err(err, errlen, path, first_line(OIIO::geterror()));
            return -1;
        }
        const ImageSpec spec = in->spec();
        if (spec.tile_width > 0 || spec.deep || spec.depth > 1)
            return 0;
        const int rows = 64;
        std::vector<unsigned char> buf(spec.scanline_bytes(true) * rows);
        for (int y = spec.y; y < spec.y + spec.height; y += rows) {
            int end = y + rows < spec.y + spec.height ? y + rows : spec.y + spec.height;
            if (!in->read_scanlines(0, 0, y, end, 0, 0, spec.nchannels, TypeDesc::UNKNOWN,
                                    buf.data()) ||
                in->has_error()) {
                std::string m = first_line(in->geterror());
                set_err(err, errlen, path, m.empty() ? "read error" : m);
                return -1;
            }
        }
        return 0;
    } catch (const std::exception &e) {
        set_err(err, errlen, path, e.what());
    } catch (...) {
        set_err(err, errlen, path, "exception in OpenImageIO");
    }
    return -1;
}

