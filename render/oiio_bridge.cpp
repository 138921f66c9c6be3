// oiio_bridge.cpp: OpenImageIO behind a few C functions (see oiio_bridge.h).
//
// Built as its own shared library and loaded with dlopen by the renderer
// only when an image format other than EXR is asked for. Each function
// catches everything so no C++ exception crosses into C.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <OpenImageIO/imageio.h>
#include "oiio_bridge.h"

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

static void set_err(char *err, size_t errlen, const char *path, const std::string &msg)
{
    if (err && errlen)
        std::snprintf(err, errlen, "%s: %s", path, msg.empty() ? "unknown error" : msg.c_str());
}

extern "C" int oiio_write_image(const char *path, int w, int h, int nchannels, const void *data,
                                int bits, char *err, size_t errlen)
{
    try {
        if (w <= 0 || h <= 0 || nchannels <= 0 || (bits != 8 && bits != 16)) {
            set_err(err, errlen, path, "bad image size or bit depth");
            return -1;
        }
        std::unique_ptr<ImageOutput> out = ImageOutput::create(path);
        if (!out) {
            set_err(err, errlen, path, OIIO::geterror());
            return -1;
        }
        TypeDesc fmt = bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8;
        ImageSpec spec(w, h, nchannels, fmt);
        if (nchannels == 4)
            spec.alpha_channel = 3;
        if (!out->open(path, spec)) {
            set_err(err, errlen, path, out->geterror());
            return -1;
        }
        if (!out->write_image(fmt, data)) {
            set_err(err, errlen, path, out->geterror());
            out->close();
            return -1;
        }
        if (!out->close()) {
            set_err(err, errlen, path, out->geterror());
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
