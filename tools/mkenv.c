/* mkenv.c: a photographed chrome (mirror) sphere to a lat-long environment
 * map for environment(), as section 5.2 of Landis's "Production-Ready
 * Global Illumination" makes one.
 *
 *   mkenv [options] -o OUT IMAGE[:TIME]...
 *
 *   -o OUT            the texture to write: tiled and MIP-mapped by
 *                     OpenImageIO's make_texture (.tx/.tif: TIFF, .exr)
 *   --size W          the map's width in texels (its height is W/2); default
 *                     twice the width of the sphere image
 *   --view X Y Z      the direction the camera looked in, in the map's
 *                     (world) space; default 1 0 0
 *   --up X Y Z        the camera's up; default 0 0 1 (the map's pole)
 *   --gamma G         the inputs' values are raised to G first (2.2 for
 *                     camera JPEGs; default 1: the inputs are linear)
 *   --expand MAX --start LUM --exponent E
 *                     Listing 5.1's expansion of the bright range: a texel
 *                     of luminance lum = .3 R + .59 G + .11 B above LUM is
 *                     mixed towards MAX times itself by
 *                     ((lum - LUM) / (1 - LUM))^E (the mix held at 1 for
 *                     lum past 1, the listing being written for maps in
 *                     0..1); LUM default 0.5, E default 2
 *   --cube PREFIX     also write the six cube faces PREFIX{px,nx,py,ny,pz,nz}.exr
 *                     (float, 90 degrees wide, the map's width / 4 texels
 *                     square), each as the camera of RISpec's
 *                     MakeCubeFaceEnvironment saw it (texture.h)
 *   --no-irradiance   do not store the map's irradiance table beside it
 *   --glossy          also store its 26 glossy levels
 *   --blur            also store its 24 blur levels
 *
 * Stored tables. Beside OUT, mkenv writes OUT.envconv, the map convolved
 * as environment()'s "irradiance" (by default), "glossy" and "blur"
 * lookups read it (render/texture.h), so that no lookup convolves the map
 * at render time. The irradiance table costs about 0.5 s here and 100 KB;
 * the glossy and blur levels cost seconds and megabytes (bench/README.md)
 * and are stored only when asked.
 *
 * The sphere image. The camera looks at the sphere from afar (an
 * orthographic view: a long lens), and the image is cropped to the
 * sphere's silhouette: a square whose inscribed circle is the sphere's
 * outline, x to the right and y up as the camera saw them. Image point
 * (x, y) in [-1, 1]^2 then shows the sphere where its normal, in the
 * camera's left-handed space (x right, y up, z the view direction), is
 * N = (x, y, -sqrt(1 - x^2 - y^2)), and reflects the direction
 * R = I - 2 (N.I) N, I = (0, 0, 1): the centre shows what lies behind the
 * camera, the rim what lies behind the sphere, which the sphere hides.
 * The camera's axes in the map's space are z = view, y = up made
 * perpendicular to it, x = y ^ z; with the defaults the camera's right is
 * the map's +y.
 *
 * The map. Texel (i, j) of a W x W/2 map, row 0 at the top, holds the
 * direction of longitude phi = 2 pi (i + .5) / W - pi from +x towards +y
 * and colatitude theta = pi (j + .5) / (W/2) from +z: (sin theta cos phi,
 * sin theta sin phi, cos theta), the layout environment() reads
 * (render/envmap.h: +x at the centre, as PRMan, Pixie and Aqsis read
 * lat-long maps). With the default view the hidden direction (+x) lies at
 * the map's centre and the direction towards the camera on its left and
 * right edges at mid height. Each
 * texel averages 2 x 2 directions across it, each sampled bilinearly from
 * the sphere image.
 *
 * Bracketed exposures. Several images of one sphere, each with its
 * exposure time (IMAGE:TIME, TIME a number or a fraction such as 1/60;
 * default 1), are merged into one radiance image before unwrapping: a
 * pixel is the weighted mean of value / time over the exposures, weighted
 * by the hat min(z, 1 - z) of the exposure's largest channel z, and an
 * exposure with z >= 0.98 (clipped) or z <= 0.002 counts not at all. A
 * pixel no exposure measures takes the shortest exposure's value / time
 * when that is bright, the longest's otherwise. The inputs must be linear
 * (or made so by --gamma) and of one size.
 *
 * Errors (a missing or unreadable image, a non-square image, brackets of
 * different sizes, a bad option) name the file or option and exit 1;
 * usage errors exit 2. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"
#include "../render/bridge.h"
#include "../render/oiio_bridge.h"
#include "../render/scene.h"
#include "../render/texture.h"

#ifndef SL_BRIDGE_PATH
#define SL_BRIDGE_PATH "liboiiobridge.so"
#endif

#define MAX_INPUTS 32

typedef struct {
    OiioReadImageFn read_image;
    OiioFreeFn free_image;
    OiioWriteFloatImageFn write_image;
    OiioMakeTextureFn make_texture;
} Oiio;

/* An RGB image, interleaved, rows top to bottom. */
typedef struct {
    int w, h;
    float *px;
} Rgb;

typedef struct {
    const char *path;
    char *owned;             /* path, when cut from IMAGE:TIME */
    double time;
} Input;

typedef struct {
    const char *out, *cube;
    int size;
    unsigned store;          /* TEX_STORE_ bits */
    float view[3], up[3];
    double gamma;
    double expand, start, exponent;
    int ninputs;
    Input in[MAX_INPUTS];
} MkOptions;

static void usage(void)
{
    fprintf(stderr, "usage: mkenv [--size W] [--view X Y Z] [--up X Y Z] [--gamma G]\n"
                    "             [--expand MAX [--start LUM] [--exponent E]] [--cube PREFIX]\n"
                    "             [--no-irradiance] [--glossy] [--blur]\n"
                    "             -o OUT IMAGE[:TIME]...\n");
}

/* A number of an option, or a fraction "a/b". */
static int parse_number(const char *s, double *v)
{
    char *end;
    double a = strtod(s, &end);
    if (end == s)
        return -1;
    if (*end == '/') {
        const char *d = end + 1;
        double b = strtod(d, &end);
        if (end == d || !(b != 0))
            return -1;
        a /= b;
    }
    if (*end || !isfinite(a))
        return -1;
    *v = a;
    return 0;
}

static int option_number(int argc, char **argv, int *i, double *v)
{
    if (*i + 1 >= argc || parse_number(argv[*i + 1], v) < 0) {
        fprintf(stderr, "mkenv: '%s' takes a number\n", argv[*i]);
        return -1;
    }
    (*i)++;
    return 0;
}

static int option_vector(int argc, char **argv, int *i, float v[3])
{
    const char *name = argv[*i];
    for (int k = 0; k < 3; k++) {
        double x;
        if (*i + 1 >= argc || parse_number(argv[*i + 1], &x) < 0) {
            fprintf(stderr, "mkenv: '%s' takes three numbers\n", name);
            return -1;
        }
        v[k] = (float)x;
        (*i)++;
    }
    return 0;
}

/* IMAGE[:TIME]: a name that exists as it stands is a file name, colons
 * and all. */
static int parse_input(const char *arg, Input *in)
{
    in->path = arg;
    in->time = 1.0;
    FILE *f = fopen(arg, "rb");
    if (f) {
        fclose(f);
        return 0;
    }
    const char *colon = strrchr(arg, ':');
    if (!colon)
        return 0;
    double t;
    if (parse_number(colon + 1, &t) < 0 || !(t > 0)) {
        fprintf(stderr, "mkenv: %s: the exposure time after ':' must be a positive number\n", arg);
        return -1;
    }
    in->path = in->owned = sl_strndup(arg, (size_t)(colon - arg));
    in->time = t;
    return 0;
}

static void free_inputs(MkOptions *o)
{
    for (int i = 0; i < o->ninputs; i++)
        sl_free(o->in[i].owned);
}

/* 0, 1 when the run cannot go on, 2 on a usage error. */
static int parse_args(int argc, char **argv, MkOptions *o)
{
    memset(o, 0, sizeof *o);
    o->view[0] = 1.0f;
    o->up[2] = 1.0f;
    o->gamma = 1.0;
    o->expand = 1.0;
    o->start = 0.5;
    o->exponent = 2.0;
    o->store = TEX_STORE_IRRADIANCE;
    int have_start = 0, have_exponent = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        double v;
        if (!strcmp(a, "-o")) {
            if (++i >= argc) {
                usage();
                return 2;
            }
            o->out = argv[i];
        } else if (!strcmp(a, "--cube")) {
            if (++i >= argc) {
                usage();
                return 2;
            }
            o->cube = argv[i];
        } else if (!strcmp(a, "--no-irradiance")) {
            o->store &= ~(unsigned)TEX_STORE_IRRADIANCE;
        } else if (!strcmp(a, "--glossy")) {
            o->store |= TEX_STORE_GLOSSY;
        } else if (!strcmp(a, "--blur")) {
            o->store |= TEX_STORE_BLUR;
        } else if (!strcmp(a, "--size")) {
            if (option_number(argc, argv, &i, &v) < 0)
                return 1;
            if (!(v >= 4 && v <= 65536) || v != floor(v) || (int)v % 2) {
                fprintf(stderr, "mkenv: --size %g: the width must be an even whole number in 4..65536\n", v);
                return 1;
            }
            o->size = (int)v;
        } else if (!strcmp(a, "--view") || !strcmp(a, "--up")) {
            float *dst = a[2] == 'v' ? o->view : o->up;
            if (option_vector(argc, argv, &i, dst) < 0)
                return 1;
        } else if (!strcmp(a, "--gamma")) {
            if (option_number(argc, argv, &i, &o->gamma) < 0)
                return 1;
            if (!(o->gamma > 0)) {
                fprintf(stderr, "mkenv: --gamma must be positive\n");
                return 1;
            }
        } else if (!strcmp(a, "--expand")) {
            if (option_number(argc, argv, &i, &o->expand) < 0)
                return 1;
            if (!(o->expand > 0)) {
                fprintf(stderr, "mkenv: --expand must be positive\n");
                return 1;
            }
        } else if (!strcmp(a, "--start")) {
            if (option_number(argc, argv, &i, &o->start) < 0)
                return 1;
            if (!(o->start >= 0 && o->start < 1)) {
                fprintf(stderr, "mkenv: --start must lie in [0, 1)\n");
                return 1;
            }
            have_start = 1;
        } else if (!strcmp(a, "--exponent")) {
            if (option_number(argc, argv, &i, &o->exponent) < 0)
                return 1;
            if (!(o->exponent > 0)) {
                fprintf(stderr, "mkenv: --exponent must be positive\n");
                return 1;
            }
            have_exponent = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "mkenv: unknown option '%s'\n", a);
            usage();
            return 2;
        } else {
            if (o->ninputs == MAX_INPUTS) {
                fprintf(stderr, "mkenv: at most %d exposures\n", MAX_INPUTS);
                return 1;
            }
            if (parse_input(a, &o->in[o->ninputs]) < 0)
                return 1;
            o->ninputs++;
        }
    }
    if (!o->out || !o->ninputs) {
        usage();
        return 2;
    }
    if ((have_start || have_exponent) && o->expand == 1.0) {
        fprintf(stderr, "mkenv: --start and --exponent shape --expand MAX, which is not given\n");
        return 1;
    }
    return 0;
}

/* ---- reading and merging the exposures --------------------------------- */

static int read_rgb(const Oiio *io, const char *path, double gamma, Rgb *im)
{
    char err[512];
    int w, h, nc;
    float *p;
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "mkenv: %s: %s\n", path, strerror(errno));
        return -1;
    }
    fclose(f);
    if (io->read_image(path, &w, &h, &nc, &p, err, sizeof err) < 0) {
        fprintf(stderr, "mkenv: %s\n", err);
        return -1;
    }
    if (w != h) {
        fprintf(stderr, "mkenv: %s: %dx%d is not square: crop the image to the sphere's outline\n",
                path, w, h);
        io->free_image(p);
        return -1;
    }
    im->w = w, im->h = h;
    im->px = sl_malloc((size_t)w * (size_t)h * 3 * sizeof(float));
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        for (int c = 0; c < 3; c++) {
            float v = p[i * (size_t)nc + (size_t)(nc >= 3 ? c : 0)];
            v = isfinite(v) && v > 0 ? v : 0.0f;
            im->px[i * 3 + (size_t)c] = gamma == 1.0 ? v : (float)pow(v, gamma);
        }
    io->free_image(p);
    return 0;
}

static float hat(const float *rgb)
{
    float z = rgb[0] > rgb[1] ? rgb[0] : rgb[1];
    z = z > rgb[2] ? z : rgb[2];
    if (z >= 0.98f || z <= 0.002f)
        return 0.0f;
    return z < 0.5f ? z : 1.0f - z;
}

/* The exposures as one radiance image in *out. */
static int merge_inputs(const Oiio *io, const MkOptions *o, Rgb *out)
{
    Rgb im[MAX_INPUTS];
    int n = 0, rc = -1;
    for (; n < o->ninputs; n++) {
        if (read_rgb(io, o->in[n].path, o->gamma, &im[n]) < 0)
            goto done;
        if (n > 0 && im[n].w != im[0].w) {
            fprintf(stderr, "mkenv: %s: %dx%d, but %s is %dx%d: brackets must be one size\n",
                    o->in[n].path, im[n].w, im[n].h, o->in[0].path, im[0].w, im[0].h);
            sl_free(im[n].px);
            goto done;
        }
    }
    out->w = im[0].w, out->h = im[0].h;
    if (n == 1 && o->in[0].time == 1.0) {
        out->px = im[0].px;
        return 0;
    }
    int shortest = 0, longest = 0;
    for (int k = 1; k < n; k++) {
        if (o->in[k].time < o->in[shortest].time)
            shortest = k;
        if (o->in[k].time > o->in[longest].time)
            longest = k;
    }
    size_t np = (size_t)out->w * (size_t)out->h;
    out->px = sl_malloc(np * 3 * sizeof(float));
    for (size_t i = 0; i < np; i++) {
        double sum[3] = {0, 0, 0}, wsum = 0;
        for (int k = 0; k < n; k++) {
            const float *v = im[k].px + i * 3;
            double w = hat(v);
            for (int c = 0; c < 3; c++)
                sum[c] += w * v[c] / o->in[k].time;
            wsum += w;
        }
        if (!(wsum > 0)) {
            const float *s = im[shortest].px + i * 3;
            int k = s[0] + s[1] + s[2] >= 1.5f ? shortest : longest;
            for (int c = 0; c < 3; c++)
                sum[c] = im[k].px[i * 3 + (size_t)c] / o->in[k].time;
            wsum = 1;
        }
        for (int c = 0; c < 3; c++)
            out->px[i * 3 + (size_t)c] = (float)(sum[c] / wsum);
    }
    rc = 0;
done:
    for (int k = 0; k < n; k++)
        sl_free(im[k].px);
    return rc;
}

/* ---- unwrapping -------------------------------------------------------- */

static void normalize3(float v[3])
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

/* The camera's axes in the map's space (x = y ^ z: a rotation), or -1
 * when view is zero or parallel to up. */
static int camera_axes(const MkOptions *o, float ax[3][3])
{
    float *x = ax[0], *y = ax[1], *z = ax[2];
    memcpy(z, o->view, sizeof o->view);
    memcpy(y, o->up, sizeof o->up);
    float lz = sqrtf(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    if (!(lz > 0))
        return -1;
    normalize3(z);
    float d = y[0] * z[0] + y[1] * z[1] + y[2] * z[2];
    for (int k = 0; k < 3; k++)
        y[k] -= d * z[k];
    float ly = sqrtf(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    if (!(ly > 1e-6f))
        return -1;
    normalize3(y);
    x[0] = y[1] * z[2] - y[2] * z[1];
    x[1] = y[2] * z[0] - y[0] * z[2];
    x[2] = y[0] * z[1] - y[1] * z[0];
    return 0;
}

/* Bilinear, clamped at the edges; (fx, fy) in pixels, centres at +0.5. */
static void sample_rgb(const Rgb *im, float fx, float fy, float out[3])
{
    fx -= 0.5f, fy -= 0.5f;
    float x0f = floorf(fx), y0f = floorf(fy), ax = fx - x0f, ay = fy - y0f;
    int x0 = (int)x0f, y0 = (int)y0f, x1 = x0 + 1, y1 = y0 + 1;
    x0 = x0 < 0 ? 0 : x0 >= im->w ? im->w - 1 : x0;
    x1 = x1 < 0 ? 0 : x1 >= im->w ? im->w - 1 : x1;
    y0 = y0 < 0 ? 0 : y0 >= im->h ? im->h - 1 : y0;
    y1 = y1 < 0 ? 0 : y1 >= im->h ? im->h - 1 : y1;
    for (int c = 0; c < 3; c++) {
#define PX(xx, yy) im->px[((size_t)(yy) * (size_t)im->w + (size_t)(xx)) * 3 + (size_t)c]
        float top = PX(x0, y0) + ax * (PX(x1, y0) - PX(x0, y0));
        float bot = PX(x0, y1) + ax * (PX(x1, y1) - PX(x0, y1));
#undef PX
        out[c] = top + ay * (bot - top);
    }
}

/* The sphere image's colour of the world direction d. */
static void sphere_lookup(const Rgb *im, const float ax[3][3], const float d[3], float out[3])
{
    float r[3];
    for (int k = 0; k < 3; k++)
        r[k] = d[0] * ax[k][0] + d[1] * ax[k][1] + d[2] * ax[k][2];
    /* N is along R - I; the hidden direction R = I takes the rim */
    float n[3] = {r[0], r[1], r[2] - 1.0f};
    float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float x = l > 1e-12f ? n[0] / l : 1.0f, y = l > 1e-12f ? n[1] / l : 0.0f;
    sample_rgb(im, (x + 1.0f) * 0.5f * (float)im->w, (1.0f - y) * 0.5f * (float)im->h, out);
}

static void expand_range(const MkOptions *o, float *c)
{
    float lum = 0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2];
    if (!(o->expand > 1) || !(lum > o->start))
        return;
    double m = pow((lum - o->start) / (1.0 - o->start), o->exponent);
    m = m < 1 ? m : 1;
    for (int k = 0; k < 3; k++)
        c[k] = (float)(c[k] + (c[k] * o->expand - c[k]) * m);
}

static float *unwrap(const Rgb *im, const MkOptions *o, const float ax[3][3], int W)
{
    int H = W / 2;
    float *ll = sl_malloc((size_t)W * (size_t)H * 3 * sizeof(float));
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            float acc[3] = {0, 0, 0};
            for (int sy = 0; sy < 2; sy++)
                for (int sx = 0; sx < 2; sx++) {
                    float phi = 2.0f * (float)M_PI * ((float)i + 0.25f + 0.5f * (float)sx) / (float)W -
                                (float)M_PI;
                    float th = (float)M_PI * ((float)j + 0.25f + 0.5f * (float)sy) / (float)H;
                    float d[3] = {sinf(th) * cosf(phi), sinf(th) * sinf(phi), cosf(th)}, c[3];
                    sphere_lookup(im, ax, d, c);
                    for (int k = 0; k < 3; k++)
                        acc[k] += 0.25f * c[k];
                }
            expand_range(o, acc);
            memcpy(ll + ((size_t)j * (size_t)W + (size_t)i) * 3, acc, sizeof acc);
        }
    return ll;
}

/* ---- cube faces -------------------------------------------------------- */

static int write_cube(const Oiio *io, const Rgb *im, const MkOptions *o, const float ax[3][3], int W)
{
    static const char *const names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
    int side = W / 4 < 1 ? 1 : W / 4;
    float *face = sl_malloc((size_t)side * (size_t)side * 3 * sizeof(float));
    int rc = 0;
    for (int f = 0; f < 6 && rc == 0; f++) {
        Mat4 view = mat4_rotate(tex_cube_rotate[f][0], tex_cube_rotate[f][1],
                                tex_cube_rotate[f][2], tex_cube_rotate[f][3]);
        for (int j = 0; j < side; j++)
            for (int i = 0; i < side; i++) {
                /* the face camera's direction through the pixel, to the
                 * map's space by the rotation's transpose */
                float c[3] = {2.0f * ((float)i + 0.5f) / (float)side - 1.0f,
                              1.0f - 2.0f * ((float)j + 0.5f) / (float)side, 1.0f};
                float d[3];
                for (int k = 0; k < 3; k++)
                    d[k] = view.m[k][0] * c[0] + view.m[k][1] * c[1] + view.m[k][2] * c[2];
                normalize3(d);
                float *px = face + ((size_t)j * (size_t)side + (size_t)i) * 3;
                sphere_lookup(im, ax, d, px);
                expand_range(o, px);
            }
        size_t len = strlen(o->cube) + 8;
        char *path = sl_malloc(len);
        snprintf(path, len, "%s%s.exr", o->cube, names[f]);
        char err[512];
        if (io->write_image(path, side, side, NULL, 3, face, NULL, NULL, NULL, NULL, NULL, err, sizeof err) < 0) {
            fprintf(stderr, "mkenv: %s\n", err);
            rc = -1;
        }
        sl_free(path);
    }
    sl_free(face);
    return rc;
}

/* The convolved tables of the map just made, stored beside it. */
static int store_tables(const char *out, unsigned store, char *err, size_t errlen)
{
    TexSystem *ts = tex_system_new(SL_BRIDGE_PATH);
    int rc = tex_make_stored(ts, out, store, err, errlen);
    tex_system_free(ts);
    return rc;
}

int main(int argc, char **argv)
{
    MkOptions o;
    int rc = parse_args(argc, argv, &o);
    float ax[3][3];
    if (!rc && camera_axes(&o, ax) < 0) {
        fprintf(stderr, "mkenv: --view must be a direction not parallel to --up\n");
        rc = 1;
    }
    if (rc) {
        free_inputs(&o);
        return rc;
    }
    char err[512];
    void *dl = bridge_open(SL_BRIDGE_PATH, err, sizeof err);
    Oiio io;
    if (!dl || !BRIDGE_SYM(dl, OIIO_BRIDGE_READ_IMAGE, io.read_image) ||
        !BRIDGE_SYM(dl, OIIO_BRIDGE_FREE, io.free_image) ||
        !BRIDGE_SYM(dl, OIIO_BRIDGE_WRITE_FLOAT_IMAGE, io.write_image) ||
        !BRIDGE_SYM(dl, OIIO_BRIDGE_MAKE_TEXTURE, io.make_texture)) {
        fprintf(stderr, "mkenv: %s\n", dl ? "the OpenImageIO bridge lacks its image functions" : err);
        bridge_close(dl);
        free_inputs(&o);
        return 1;
    }
    Rgb im;
    rc = 1;
    if (merge_inputs(&io, &o, &im) == 0) {
        int W = o.size ? o.size : 2 * im.w;
        float *ll = unwrap(&im, &o, ax, W);
        size_t len = strlen(o.out) + 16;
        char *tmp = sl_malloc(len);
        snprintf(tmp, len, "%s.latlong.tif", o.out);
        if (io.write_image(tmp, W, W / 2, NULL, 3, ll, NULL, NULL, NULL, "tiff", NULL, err, sizeof err) < 0 ||
            io.make_texture(OIIO_MAKE_LATLONG, tmp, o.out, NULL, NULL, NULL, err, sizeof err) < 0)
            fprintf(stderr, "mkenv: %s\n", err);
        else if (!o.cube || write_cube(&io, &im, &o, ax, W) == 0)
            rc = 0;
        if (rc == 0 && store_tables(o.out, o.store, err, sizeof err) < 0)
            fprintf(stderr, "mkenv: warning: %s: the map is convolved at its first lookup instead\n",
                    err);
        remove(tmp);
        sl_free(tmp);
        sl_free(ll);
        sl_free(im.px);
    }
    bridge_close(dl);
    free_inputs(&o);
    return rc;
}
