/* test_texture_prman.c: maps of PRMan's old txmake (render/texture_prman.h
 * has their layout) read through the texture service. The maps are
 * written here, by a small writer following that layout, from known
 * texels: a 128 x 64 RGB byte map whose two tiles per channel use every
 * encoding the reader knows (zlib-packed differences, raw, runs, one
 * value), in either byte order; a version-2 (raw) map; a lat-long
 * environment map; a float shadow map with identity matrices; a map whose finest level is encoded in a
 * way not known, with a readable level below it; and damaged ones. A
 * closest-texel lookup at texel centres gives each texel back exactly;
 * bilinear lookups anywhere give what OIIO gives for the same texels
 * read from a TIFF. */
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>
#include <zlib.h>
#include "check.h"
#include "../../render/oiio_bridge.h"
#include "../../render/texture.h"
#include "../../render/texture_prman.h"
#include "../../base/base.h"

static char dir_[64];

static const char *path_of(const char *name)
{
    static char buf[4][256];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir_, name);
    return buf[k];
}

/* ---- a writer of the format -------------------------------------------- */

typedef struct {
    unsigned char *d;
    size_t n, cap;
    int be;
} Buf;

static void grow(Buf *b, size_t n)
{
    if (n <= b->n)
        return;
    if (n > b->cap) {
        b->cap = n * 2;
        b->d = sl_realloc(b->d, b->cap);
    }
    memset(b->d + b->n, 0, n - b->n);
    b->n = n;
}

static void put8(Buf *b, size_t at, unsigned v)
{
    grow(b, at + 1);
    b->d[at] = (unsigned char)v;
}

static void put16(Buf *b, size_t at, unsigned v)
{
    put8(b, at + (b->be ? 0 : 1), v >> 8);
    put8(b, at + (b->be ? 1 : 0), v & 0xff);
}

static void put32(Buf *b, size_t at, uint32_t v)
{
    for (int k = 0; k < 4; k++)
        put8(b, at + (size_t)(b->be ? k : 3 - k), (v >> (24 - 8 * k)) & 0xff);
}

static size_t append(Buf *b, const unsigned char *p, size_t n)
{
    size_t at = b->n;
    grow(b, at + n);
    memcpy(b->d + at, p, n);
    return at;
}

enum { ENC_RAW = 0, ENC_ONE = 1, ENC_RUNS = 2, ENC_UNKNOWN = 5, ENC_ZDIFF = 6 };

/* The header of a version-3 map: finest level 2^lw x 2^lh, coarsest
 * 2^minh high, nch channels of `type` texels. */
static void head(Buf *b, int version, int kind, int lw, int lh, int minh, int nch, int type,
                 int swrap, int twrap)
{
    grow(b, 0x48 + (size_t)nch * (version == 2 ? 676 : 900));
    put16(b, 0, 0xface);
    put16(b, 2, (unsigned)version);
    put16(b, 4, 4096);
    put8(b, 8, (unsigned)kind);
    put8(b, 0xc, (unsigned)(minh + lw - lh)), put8(b, 0xd, (unsigned)lw);
    put8(b, 0xe, (unsigned)minh), put8(b, 0xf, (unsigned)lh);
    put8(b, 0x10, (unsigned)swrap), put8(b, 0x11, (unsigned)twrap);
    put8(b, 0x12, (unsigned)nch);
    for (int c = 0; c < nch; c++)
        put8(b, 0x14 + (size_t)c, (unsigned)type);
}

/* n texels of bpt bytes each into p at `at`, in the file's byte order. */
static size_t put_texels(const Buf *b, unsigned char *p, size_t at, const uint32_t *v, int n,
                         int bpt)
{
    for (int i = 0; i < n; i++)
        for (int k = 0; k < bpt; k++)
            p[at++] = (unsigned char)(v[i] >> (8 * (b->be ? bpt - 1 - k : k)));
    return at;
}

/* A tile's stored bytes: values (count of them, bpt bytes each) encoded. */
static size_t encode(Buf *b, int enc, const uint32_t *v, int count, int bpt, unsigned *len,
                     uint32_t *one)
{
    unsigned char raw[4096], packed[8192];
    size_t n = 0;
    if (enc == ENC_ONE) {
        *one = v[0] << 24;
        *len = 0;
        return 0;
    }
    if (enc == ENC_RUNS) {
        /* runs of equal bytes, literals of the bytes between them */
        for (int i = 0; i < count;) {
            int r = 1;
            while (i + r < count && r < 128 && v[i + r] == v[i])
                r++;
            if (r > 1) {
                packed[n++] = (unsigned char)(r - 1);
                n = put_texels(b, packed, n, v + i, 1, bpt);
                i += r;
                continue;
            }
            int l = 1;
            while (i + l < count && l < 128 && v[i + l] != v[i + l - 1] &&
                   !(i + l + 1 < count && v[i + l + 1] == v[i + l]))
                l++;
            packed[n++] = (unsigned char)(127 + l);
            n = put_texels(b, packed, n, v + i, l, bpt);
            i += l;
        }
        /* as txmake's own often do, one texel more than the tile holds */
        packed[n++] = 128;
        n = put_texels(b, packed, n, v, 1, bpt);
        *len = (unsigned)n;
        return append(b, packed, n);
    }
    for (int i = 0; i < count; i++) {
        uint32_t x = enc == ENC_ZDIFF && i ? v[i] - v[i - 1] : v[i];
        put_texels(b, raw, (size_t)(i * bpt), &x, 1, bpt);
    }
    if (enc == ENC_RAW || enc == ENC_UNKNOWN) {
        *len = (unsigned)(count * bpt);
        return append(b, raw, (size_t)(count * bpt));
    }
    uLongf zn = sizeof packed;
    compress(packed, &zn, raw, (uLong)(count * bpt));
    *len = (unsigned)zn;
    return append(b, packed, zn);
}

/* Level 2^j high of channel c: texel (x, y) = texel(c, x, y), tile k
 * encoded enc[k]. */
typedef uint32_t (*TexelFn)(int c, int x, int y);

static void level3(Buf *b, int c, int j, int d, int bpt, TexelFn texel, const int *enc)
{
    int w = 1 << (j + d), h = 1 << j, side = bpt == 1 ? 64 : 32;
    int tw = w < side ? w : side, th = h < side ? h : side, ntx = w / tw, nt = ntx * (h / th);
    size_t table = b->n;
    grow(b, table + 8 + 6 * (size_t)nt + 4);
    put32(b, 0x48 + (size_t)c * 900 + (size_t)j * 64 + 4 * (size_t)d, (uint32_t)table);
    for (int k = 0; k < nt; k++) {
        uint32_t v[4096], one = 0;
        for (int y = 0; y < th; y++)
            for (int x = 0; x < tw; x++)
                v[y * tw + x] = texel(c, (k % ntx) * tw + x, (k / ntx) * th + y);
        unsigned len;
        size_t at = encode(b, enc[k], v, tw * th, bpt, &len, &one);
        put32(b, table + 8 + 4 * (size_t)k, enc[k] == ENC_ONE ? one : (uint32_t)at);
        put16(b, table + 8 + 4 * (size_t)nt + 2 * (size_t)k, (unsigned)enc[k] << 13 | len);
    }
}

static int save(const Buf *b, const char *name, size_t n)
{
    FILE *f = fopen(path_of(name), "wb");
    if (!f)
        return -1;
    int ok = fwrite(b->d, 1, n, f) == n;
    return fclose(f) == 0 && ok ? 0 : -1;
}

/* The RGB map's texels: R varies everywhere, G in runs of 8 then varies
 * (runs and literals), B is one value. */
static uint32_t rgb_texel(int c, int x, int y)
{
    return c == 0   ? (uint32_t)(x * 3 + y * 5) & 0xff
           : c == 1 ? (uint32_t)(x < 32 ? x / 8 * 16 + y : x * 5 + y) & 0xff
                    : 200;
}

static const int rgb_enc[3][2] = {{ENC_ZDIFF, ENC_RAW}, {ENC_RUNS, ENC_ZDIFF}, {ENC_ONE, ENC_ONE}};

static void rgb_map(Buf *b, int be)
{
    memset(b, 0, sizeof *b);
    b->be = be;
    head(b, 3, 1, 7, 6, 6, 3, 1, 1, 1);
    for (int c = 0; c < 3; c++)
        level3(b, c, 6, 1, 1, rgb_texel, rgb_enc[c]);
}

static uint32_t v2_texel(int c, int x, int y) { return (uint32_t)(x * 7 + y * 11 + 3) & 0xff; }

static uint32_t depth_bits(int c, int x, int y)
{
    float z = x >= 32 ? 1e30f : y % 2 ? 1.0f + 0.001f * (float)x : 1.0f + 0.01f * (float)(x / 8);
    uint32_t bits;
    memcpy(&bits, &z, sizeof bits);
    return bits;
}

/* A 64 x 32 shadow map: depth about 1 at x < 0 (its left half, a tile of
 * runs), far on the right (zlib-packed); identity matrices (screen =
 * camera = world). */
static void shadow_map(Buf *b)
{
    memset(b, 0, sizeof *b);
    head(b, 3, 2, 6, 5, 5, 1, 4, 1, 1);
    size_t at = b->n;
    for (int k = 0; k < 32; k++)
        put32(b, at + 4 * (size_t)k, (k % 16) % 5 == 0 ? 0x3f800000u : 0);
    put32(b, 0x40, (uint32_t)at);
    level3(b, 0, 5, 1, 4, depth_bits, (const int[]){ENC_RUNS, ENC_ZDIFF});
}

/* A 32 x 16 lat-long environment map (kind 3, s periodic, t clamped). */
static uint32_t env_texel(int c, int x, int y)
{
    return c == 0 ? (uint32_t)x * 8 : c == 1 ? (uint32_t)y * 16 : (uint32_t)((x + y) & 1) * 255;
}

static int write_maps(TexSystem *ts)
{
    Buf b;
    char err[512];
    rgb_map(&b, 0);
    int rc = save(&b, "rgb.tx", b.n);
    /* cut short in the tiles, and in the header */
    rc |= save(&b, "cut_tiles.tx", b.n - 100);
    rc |= save(&b, "cut_head.tx", 40);
    /* a tile of zlib garbage */
    size_t first = 0x48 + 6 * 64 + 4;
    uint32_t table = (uint32_t)b.d[first] | (uint32_t)b.d[first + 1] << 8;
    uint32_t tile0 = (uint32_t)b.d[table + 8] | (uint32_t)b.d[table + 9] << 8;
    b.d[tile0] ^= 0xff, b.d[tile0 + 1] ^= 0x55;
    rc |= save(&b, "garbled.tx", b.n);
    put16(&b, 2, 9);
    rc |= save(&b, "version9.tx", b.n);
    sl_free(b.d);

    rgb_map(&b, 1);
    rc |= save(&b, "rgb_be.tx", b.n);
    sl_free(b.d);

    /* version 2: one 64 x 64 level of raw bytes */
    memset(&b, 0, sizeof b);
    head(&b, 2, 1, 6, 6, 6, 1, 1, 3, 2);
    put32(&b, 0x48, (uint32_t)b.n);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            put8(&b, b.n, v2_texel(0, x, y));
    rc |= save(&b, "v2.tx", b.n);
    sl_free(b.d);

    /* the finest level (128 x 128) in an encoding not known, 64 x 64 below */
    memset(&b, 0, sizeof b);
    head(&b, 3, 1, 7, 7, 6, 1, 1, 1, 1);
    level3(&b, 0, 7, 0, 1, v2_texel, (const int[]){ENC_UNKNOWN, ENC_RAW, ENC_RAW, ENC_RAW});
    level3(&b, 0, 6, 0, 1, v2_texel, (const int[]){ENC_ZDIFF});
    rc |= save(&b, "coarser.tx", b.n);
    sl_free(b.d);

    shadow_map(&b);
    rc |= save(&b, "shadow.shd", b.n);
    sl_free(b.d);

    memset(&b, 0, sizeof b);
    head(&b, 3, 3, 5, 4, 4, 3, 1, 3, 2);
    for (int c = 0; c < 3; c++)
        level3(&b, c, 4, 1, 1, env_texel, (const int[]){ENC_ZDIFF});
    rc |= save(&b, "env.tx", b.n);
    sl_free(b.d);
    float env[32 * 16 * 3];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 32; x++)
            for (int c = 0; c < 3; c++)
                env[(y * 32 + x) * 3 + c] = (float)env_texel(c, x, y) / 255.0f;
    if (tex_write_image(ts, path_of("env.tif"), 32, 16, 3, env, NULL, NULL, NULL, err,
                        sizeof err) < 0 ||
        tex_make_texture(ts, OIIO_MAKE_LATLONG, path_of("env.tif"), path_of("env_ref.tx"), NULL,
                         "periodic", "clamp", err, sizeof err) < 0) {
        printf("  %s\n", err);
        return -1;
    }

    /* the RGB map's texels as a float TIFF, for OIIO to read */
    float px[128 * 64 * 3];
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 128; x++)
            for (int c = 0; c < 3; c++)
                px[(y * 128 + x) * 3 + c] = (float)rgb_texel(c, x, y) / 255.0f;
    if (rc || tex_write_image(ts, path_of("rgb.tif"), 128, 64, 3, px, NULL, NULL, NULL, err,
                              sizeof err) < 0) {
        printf("  %s\n", rc ? "cannot write the maps" : err);
        return -1;
    }
    return 0;
}

/* ---- lookups ----------------------------------------------------------- */

static TexSystem *sys_;
static TexThread *tt_;
static char warned_[600];
static int nwarned_;

static void on_warn(void *ctx, const char *msg)
{
    nwarned_++;
    snprintf(warned_, sizeof warned_, "%s", msg);
}

/* n texture lookups of channels 0..nch-1 at (s, t) into out (component
 * major, n each); the service's return, with its reason in err. */
static int look(const char *name, int n, const float *s, const float *t, int nch, VmTexFilter f,
                float *out, char *err, size_t errlen)
{
    static unsigned char mask[4096];
    memset(mask, 1, sizeof mask);
    VmTexBatch b = {.kind = VM_TEX_TEXTURE, .name = name, .n = n, .mask = mask,
                    .nchannels = nch, .st = {s, t}, .fill = -7.0f, .filter = f, .samples = 1};
    float *o[3] = {out, out + (nch > 1 ? n : 0), out + (nch > 2 ? 2 * n : 0)};
    err[0] = 0;
    return tex_lookup(tt_, &b, o, err, errlen);
}

static void check_rgb(const char *name)
{
    enum { N = 128 };
    float s[N], t[N], out[3 * N];
    char err[400];
    for (int k = 0; k < N; k++) {
        int x = (k * 37) % 128, y = (k * 11) % 64;
        s[k] = ((float)x + 0.5f) / 128.0f, t[k] = ((float)y + 0.5f) / 64.0f;
    }
    CHECK(look(path_of(name), N, s, t, 3, VM_TEX_FILTER_CLOSEST, out, err, sizeof err) == 0);
    for (int k = 0; k < N; k++) {
        int x = (k * 37) % 128, y = (k * 11) % 64;
        for (int c = 0; c < 3; c++)
            CHECK_NEAR(out[c * N + k], (float)rgb_texel(c, x, y) / 255.0f, 1e-6);
    }
}

TEST(texels_come_back_exactly)
{
    check_rgb("rgb.tx");
}

TEST(big_endian_map)
{
    check_rgb("rgb_be.tx");
}

/* Bilinear lookups between texel centres, over both tiles: the same
 * values as OIIO's of the same texels read from a TIFF. */
TEST(same_as_oiio_reading_a_tiff)
{
    enum { N = 200 };
    float s[N], t[N], a[3 * N], b[3 * N];
    char err[400];
    for (int k = 0; k < N; k++)
        s[k] = 0.02f + 0.96f * (float)((k * 53) % N) / N, t[k] = 0.03f + 0.94f * (float)k / N;
    CHECK(look(path_of("rgb.tx"), N, s, t, 3, VM_TEX_FILTER_BOX, a, err, sizeof err) == 0);
    CHECK(look(path_of("rgb.tif"), N, s, t, 3, VM_TEX_FILTER_BOX, b, err, sizeof err) == 0);
    int differ = 0;
    for (int k = 0; k < 3 * N; k++)
        differ += !(fabsf(a[k] - b[k]) <= 1e-6f);
    CHECK(differ == 0);
}

TEST(version_2_raw_map_and_wraps)
{
    enum { N = 64 };
    float s[N], t[N], out[N];
    char err[400];
    for (int k = 0; k < N; k++)
        s[k] = ((float)((k * 13) % 64) + 0.5f) / 64.0f, t[k] = ((float)k + 0.5f) / 64.0f;
    CHECK(look(path_of("v2.tx"), N, s, t, 1, VM_TEX_FILTER_CLOSEST, out, err, sizeof err) == 0);
    for (int k = 0; k < N; k++)
        CHECK_NEAR(out[k], (float)v2_texel(0, (k * 13) % 64, k) / 255.0f, 1e-6);
    /* its s wrap, code 3, is periodic: one map further on, the same texel;
     * its t wrap, code 2, clamps: below the map, its last row */
    for (int k = 0; k < N; k++)
        s[k] += 1.0f;
    float again[N];
    CHECK(look(path_of("v2.tx"), N, s, t, 1, VM_TEX_FILTER_CLOSEST, again, err, sizeof err) == 0);
    for (int k = 0; k < N; k++)
        CHECK_NEAR(again[k], out[k], 1e-6);
    for (int k = 0; k < N; k++)
        s[k] -= 1.0f, t[k] = 1.5f;
    CHECK(look(path_of("v2.tx"), N, s, t, 1, VM_TEX_FILTER_CLOSEST, again, err, sizeof err) == 0);
    for (int k = 0; k < N; k++)
        CHECK_NEAR(again[k], (float)v2_texel(0, (k * 13) % 64, 63) / 255.0f, 1e-6);
    /* and code 1 black: off rgb.tx the lookup is 0 */
    float off[3], so[1] = {1.5f}, to[1] = {0.5f};
    CHECK(look(path_of("rgb.tx"), 1, so, to, 3, VM_TEX_FILTER_CLOSEST, off, err, sizeof err) == 0);
    CHECK_NEAR(off[0], 0, 0);
}

TEST(coarser_level_when_finest_unknown)
{
    enum { N = 32 };
    float s[N], t[N], out[N];
    char err[400];
    for (int k = 0; k < N; k++)
        s[k] = ((float)((k * 5) % 64) + 0.5f) / 64.0f, t[k] = ((float)(k * 2) + 0.5f) / 64.0f;
    int before = nwarned_;
    CHECK(look(path_of("coarser.tx"), N, s, t, 1, VM_TEX_FILTER_CLOSEST, out, err, sizeof err) == 0);
    for (int k = 0; k < N; k++)
        CHECK_NEAR(out[k], (float)v2_texel(0, (k * 5) % 64, k * 2) / 255.0f, 1e-6);
    CHECK(nwarned_ == before + 1);
    CHECK(strstr(warned_, "coarser.tx") && strstr(warned_, "64 x 64 level") &&
          strstr(warned_, "128 x 128") && strstr(warned_, "code 5"));
    float v[2];
    CHECK(tex_info(tt_, path_of("coarser.tx"), "resolution", v, 2) == 2);
    CHECK_NEAR(v[0], 64, 0);
}

/* A lat-long map looks up as MakeLatLongEnvironment's of the same texels:
 * directions all round, across the seam and near the poles. */
TEST(latlong_environment)
{
    enum { N = 96 };
    float d[3 * N], a[3 * N], r[3 * N];
    for (int k = 0; k < N; k++) {
        float phi = 6.2831853f * (float)k / N, z = -0.98f + 1.96f * (float)((k * 7) % N) / N;
        float rho = sqrtf(1.0f - z * z);
        d[k] = rho * cosf(phi), d[N + k] = rho * sinf(phi), d[2 * N + k] = z;
    }
    unsigned char mask[N];
    memset(mask, 1, sizeof mask);
    const char *names[2] = {path_of("env.tx"), path_of("env_ref.tx")};
    float *outs[2] = {a, r};
    for (int m = 0; m < 2; m++) {
        VmTexBatch b = {.kind = VM_TEX_ENVIRONMENT, .name = names[m], .n = N, .mask = mask,
                        .nchannels = 3, .dir = {d, d + N, d + 2 * N}, .fill = -7.0f,
                        .samples = 1};
        float *o[3] = {outs[m], outs[m] + N, outs[m] + 2 * N};
        char err[400] = "";
        CHECK(tex_lookup(tt_, &b, o, err, sizeof err) == 0);
    }
    int differ = 0, coloured = 0;
    for (int k = 0; k < 3 * N; k++) {
        differ += !(fabsf(a[k] - r[k]) <= 1e-6f);
        coloured += a[k] > 0.05f;
    }
    CHECK(differ == 0);
    CHECK(coloured > N);
    /* and says what it is, as the texture and the shadow map do */
    float type[1];
    CHECK(tex_info(tt_, path_of("env.tx"), "type", type, 1) == 1 && type[0] == 1);
    CHECK(tex_info(tt_, path_of("rgb.tx"), "type", type, 1) == 1 && type[0] == 0);
    CHECK(tex_info(tt_, path_of("shadow.shd"), "type", type, 1) == 1 && type[0] == 2);
}

/* The identity matrices: screen x, y = world x, y; depth = world z. */
TEST(shadow_map_depths)
{
    enum { N = 4 };
    float P[3 * N] = {-0.5f, 0.5f, -0.5f, -0.5f, 0, 0, 0, 0, 5, 5, 0.5f, 1.0f}, r[3 * N];
    unsigned char mask[N] = {1, 1, 1, 1};
    VmTexBatch b = {.kind = VM_TEX_SHADOW, .name = path_of("shadow.shd"), .n = N, .mask = mask,
                    .nchannels = 1, .dir = {P, P + N, P + 2 * N}, .fill = -7.0f, .samples = 1};
    float *o[3] = {r, r + N, r + 2 * N};
    char err[400] = "";
    CHECK(tex_lookup(tt_, &b, o, err, sizeof err) == 0);
    CHECK_NEAR(r[0], 1, 0);     /* behind the occluder */
    CHECK_NEAR(r[1], 0, 0);     /* right half: nothing near */
    CHECK_NEAR(r[2], 0, 0);     /* in front of it */
    CHECK_NEAR(r[3], 0, 0);     /* on it: the bias keeps it lit */
    float m[16], res[2];
    CHECK(tex_info(tt_, path_of("shadow.shd"), "resolution", res, 2) == 2);
    CHECK_NEAR(res[0], 64, 0);
    CHECK_NEAR(res[1], 32, 0);
    /* read as a texture, every depth comes back */
    enum { M = 64 * 32 };
    static float s[M], t[M], z[M];
    for (int k = 0; k < M; k++)
        s[k] = ((float)(k % 64) + 0.5f) / 64.0f, t[k] = ((float)(k / 64) + 0.5f) / 32.0f;
    CHECK(look(path_of("shadow.shd"), M, s, t, 1, VM_TEX_FILTER_CLOSEST, z, err, sizeof err) == 0);
    int wrong = 0;
    for (int k = 0; k < M; k++) {
        uint32_t bits = depth_bits(0, k % 64, k / 64);
        float want;
        memcpy(&want, &bits, sizeof want);
        wrong += z[k] != want;
    }
    CHECK(wrong == 0);
    CHECK(tex_info(tt_, path_of("shadow.shd"), "viewingmatrix", m, 16) == 16);
    CHECK_NEAR(m[0], 1, 0);
    CHECK_NEAR(m[1], 0, 0);
    CHECK_NEAR(m[15], 1, 0);
}

/* Damaged maps: the fill value and a reason naming the file, no crash. */
TEST(damaged_maps_fill_and_say_why)
{
    static const struct {
        const char *name, *why;
    } cases[] = {
        {"cut_tiles.tx", "past the end of the file"},
        {"cut_head.tx", "cut short in its header"},
        {"garbled.tx", "does not unpack"},
        {"version9.tx", "version 9"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        float s[1] = {0.5f}, t[1] = {0.5f}, out[3];
        char err[400];
        CHECK(look(path_of(cases[i].name), 1, s, t, 3, VM_TEX_FILTER_BOX, out, err, sizeof err) ==
              -1);
        CHECK(strstr(err, cases[i].name) != NULL);
        CHECK(strstr(err, cases[i].why) != NULL);
        CHECK(strstr(err, "txmake") != NULL);
        CHECK_NEAR(out[0], -7, 0);
        CHECK_NEAR(out[2], -7, 0);
    }
}

/* Every cut of a map, and every byte of its header flipped: decoded or
 * refused, never a read outside it. */
TEST(every_truncation_and_flip_is_safe)
{
    Buf b;
    rgb_map(&b, 0);
    int ok = 0, refused = 0;
    for (size_t n = 0; n <= b.n; n += n < 0x48 + 2700 ? 7 : 61) {
        unsigned char *copy = sl_malloc(n + 1);
        memcpy(copy, b.d, n);
        TxmImage im;
        char err[200];
        if (txm_decode(copy, n, &im, err, sizeof err) == 0) {
            ok++;
            txm_free(&im);
        } else {
            refused++;
            CHECK(err[0] != 0);
        }
        sl_free(copy);
    }
    CHECK(refused > 0);
    for (size_t at = 0; at < 0x48 + 3 * 900; at += 3) {
        unsigned char saved = b.d[at];
        b.d[at] ^= 0xa5;
        TxmImage im;
        char err[200];
        if (txm_decode(b.d, b.n, &im, err, sizeof err) == 0)
            ok++, txm_free(&im);
        b.d[at] = saved;
    }
    TxmImage im;
    char err[200];
    CHECK(txm_decode(b.d, b.n, &im, err, sizeof err) == 0 && im.w == 128 && im.h == 64);
    txm_free(&im);
    sl_free(b.d);
}

int main(void)
{
    snprintf(dir_, sizeof dir_, "/tmp/sltxmXXXXXX");
    if (!mkdtemp(dir_)) {
        printf("FAIL texture_prman_setup (no temporary folder)\n");
        return 1;
    }
    sys_ = tex_system_new(NULL);
    tex_system_set_warn(sys_, on_warn, NULL);
    tt_ = tex_thread_new(sys_);
    if (write_maps(sys_) < 0) {
        printf("FAIL texture_prman_setup (cannot write the maps)\n");
        return 1;
    }
    RUN(texels_come_back_exactly);
    RUN(big_endian_map);
    RUN(same_as_oiio_reading_a_tiff);
    RUN(version_2_raw_map_and_wraps);
    RUN(coarser_level_when_finest_unknown);
    RUN(latlong_environment);
    RUN(shadow_map_depths);
    RUN(damaged_maps_fill_and_say_why);
    RUN(every_truncation_and_flip_is_safe);
    tex_thread_free(tt_);
    tex_system_free(sys_);
    const char *names[] = {"rgb.tx", "rgb_be.tx", "cut_tiles.tx", "cut_head.tx", "garbled.tx",
                           "version9.tx", "v2.tx", "coarser.tx", "shadow.shd", "rgb.tif",
                           "env.tx", "env.tif", "env_ref.tx"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        unlink(path_of(names[i]));
    rmdir(dir_);
    CHECK_EXIT();
}
