/* texture_prman.c: reads the maps of PRMan's old txmake (texture_prman.h
 * has the layout). No library reads this format (OpenImageIO opens none of
 * them), so this small reader does, by hand: it checks the header, picks
 * the finest level whose tiles it can decode, decodes every tile of every
 * channel (raw, one value, runs, or zlib-packed differences) into one
 * float image, and for a shadow map takes its two matrices. Every offset
 * and length is checked against the file: a damaged or cut-short map is
 * an error naming what is wrong, never a read outside the bytes. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <zlib.h>
#include "texture_prman.h"
#include "../base/base.h"

enum {
    TILE_BYTES = 4096,
    V2_LEVEL = 56, V2_CHANNEL = 4 + 12 * 56,
    V3_LEVEL = 64, V3_CHANNEL = 4 + 14 * 64,
    LEVELS_AT = 0x48,
    MAX_LOG2 = 15,
    MAX_CHANNELS = 16
};
#define MAX_FLOATS ((size_t)1 << 26)
#define MAX_FILE ((long)1 << 30)

/* Result of decoding a level: read, damaged, or an encoding not known. */
enum { LEVEL_OK = 0, LEVEL_BAD = -1, LEVEL_UNKNOWN = -2 };

typedef struct {
    const unsigned char *d;
    size_t n;
    int be;
    int version, kind;
    int minw, lw, minh, lh;   /* log2 sizes of the coarsest and finest levels */
    int nch, bpt;             /* channels, bytes per texel (1 or 4) */
} Head;

static int get16(const Head *h, size_t off, unsigned *v)
{
    if (off > h->n || h->n - off < 2)
        return -1;
    const unsigned char *p = h->d + off;
    *v = h->be ? (unsigned)p[0] << 8 | p[1] : (unsigned)p[1] << 8 | p[0];
    return 0;
}

static int get32(const Head *h, size_t off, uint32_t *v)
{
    if (off > h->n || h->n - off < 4)
        return -1;
    const unsigned char *p = h->d + off;
    *v = h->be ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
               : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
    return 0;
}

static float float_of(uint32_t bits)
{
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

static const char *wrap_name(int code)
{
    return code == 2 ? "clamp" : code == 3 ? "periodic" : "black";
}

int txm_is_prman(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    unsigned char b[2];
    int ok = fread(b, 1, 2, f) == 2 && ((b[0] == 0xce && b[1] == 0xfa) || (b[0] == 0xfa && b[1] == 0xce));
    fclose(f);
    return ok;
}

static int parse_head(Head *h, TxmImage *im, char *err, size_t errlen)
{
    const unsigned char *d = h->d;
    if (h->n < 2 || !((d[0] == 0xce && d[1] == 0xfa) || (d[0] == 0xfa && d[1] == 0xce))) {
        snprintf(err, errlen, "not a txmake map (no 0xface at its start)");
        return -1;
    }
    h->be = d[0] == 0xfa;
    unsigned version;
    if (h->n < LEVELS_AT || get16(h, 2, &version) < 0) {
        snprintf(err, errlen, "cut short in its header (%zu bytes)", h->n);
        return -1;
    }
    if (version != 2 && version != 3) {
        snprintf(err, errlen, "version %u of the txmake format is not known (2 and 3 are read)",
                 version);
        return -1;
    }
    h->version = (int)version;
    h->kind = d[8];
    h->minw = d[0xc], h->lw = d[0xd], h->minh = d[0xe], h->lh = d[0xf];
    if (h->lw > MAX_LOG2 || h->lh > MAX_LOG2 || h->minw > h->lw || h->minh > h->lh ||
        h->lw - h->minw != h->lh - h->minh) {
        snprintf(err, errlen, "its level sizes (2^%d..2^%d x 2^%d..2^%d) make no MIP map",
                 h->minw, h->lw, h->minh, h->lh);
        return -1;
    }
    if (h->lw < h->lh || (h->version == 2 && h->lw != h->lh)) {
        snprintf(err, errlen, "a %d x %d map of version %d, a shape this reader does not know",
                 1 << h->lw, 1 << h->lh, h->version);
        return -1;
    }
    h->nch = d[0x12];
    if (h->nch < 1 || h->nch > MAX_CHANNELS) {
        snprintf(err, errlen, "%d channels", h->nch);
        return -1;
    }
    int type = d[0x14];
    for (int c = 1; c < h->nch; c++)
        if (d[0x14 + c] != type) {
            snprintf(err, errlen, "channels of different texel types (%d, %d): not read", type,
                     d[0x14 + c]);
            return -1;
        }
    if (type != 1 && type != 4) {
        snprintf(err, errlen, "texel type %d (only bytes, 1, and floats, 4, are read)", type);
        return -1;
    }
    h->bpt = type == 1 ? 1 : 4;
    im->swrap = wrap_name(d[0x10]);
    im->twrap = wrap_name(d[0x11]);
    im->full_w = 1 << h->lw, im->full_h = 1 << h->lh;
    im->nch = h->nch;
    im->shadow = h->kind == 2;
    im->latlong = h->kind == 3;
    if (im->shadow) {
        uint32_t at;
        if (h->nch != 1 || h->bpt != 4) {
            snprintf(err, errlen, "a shadow map of %d channels of %d-byte texels (one of floats "
                     "is read)", h->nch, h->bpt);
            return -1;
        }
        get32(h, 0x40, &at);
        for (int k = 0; k < 32; k++) {
            uint32_t bits;
            if (get32(h, (size_t)at + 4 * (size_t)k, &bits) < 0) {
                snprintf(err, errlen, "its shadow matrices lie past the end of the file");
                return -1;
            }
            (k < 16 ? im->w2s : im->w2c)[k % 16] = float_of(bits);
        }
    }
    return 0;
}

/* One value per texel of a raw run of bytes in file order. */
static void take_values(const Head *h, const unsigned char *p, int bpt, int count, uint32_t *out)
{
    for (int i = 0; i < count; i++, p += bpt)
        out[i] = bpt == 1 ? p[0]
                 : h->be ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
                         : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

/* A tile of `count` texels encoded as `code`, stored at off (len bytes),
 * into out (byte values or float bits). */
static int tile_decode(const Head *h, unsigned code, uint32_t off, unsigned len, int count,
                       uint32_t *out, unsigned char *scratch, char *err, size_t errlen)
{
    int bpt = h->bpt;
    size_t need = (size_t)count * (size_t)bpt;
    if (code == 1 && bpt == 1) {
        for (int i = 0; i < count; i++)
            out[i] = off >> 24;
        return LEVEL_OK;
    }
    if (code != 0 && code != 2 && code != 6) {
        snprintf(err, errlen, "tiles encoded in a way this reader does not know (code %u)", code);
        return LEVEL_UNKNOWN;
    }
    if (off > h->n || h->n - off < len) {
        snprintf(err, errlen, "a tile lies past the end of the file (cut short?)");
        return LEVEL_BAD;
    }
    const unsigned char *p = h->d + off;
    if (code == 0) {
        if (len != need) {
            snprintf(err, errlen, "a raw tile of %u bytes where %zu are due", len, need);
            return LEVEL_BAD;
        }
        take_values(h, p, bpt, count, out);
        return LEVEL_OK;
    }
    if (code == 2) {
        int k = 0;
        for (unsigned i = 0; i < len && k < count;) {
            unsigned c = p[i++];
            unsigned run = c < 128 ? c + 1 : c - 127, stored = (c < 128 ? 1 : run) * (unsigned)bpt;
            if (len - i < stored)
                break;
            for (unsigned r = 0; r < run && k < count; r++)
                take_values(h, p + i + (c < 128 ? 0 : r * (unsigned)bpt), bpt, 1, out + k++);
            i += stored;
        }
        if (k != count) {
            snprintf(err, errlen, "a tile of runs that does not make %d texels", count);
            return LEVEL_BAD;
        }
        return LEVEL_OK;
    }
    z_stream z;
    memset(&z, 0, sizeof z);
    if (inflateInit(&z) != Z_OK) {
        snprintf(err, errlen, "zlib could not start");
        return LEVEL_BAD;
    }
    z.next_in = (unsigned char *)p;
    z.avail_in = len;
    z.next_out = scratch;
    z.avail_out = (unsigned)need;
    int zr = inflate(&z, Z_FINISH);
    size_t got = z.total_out;
    inflateEnd(&z);
    if (zr != Z_STREAM_END || got != need) {
        snprintf(err, errlen, "a zlib-packed tile that does not unpack to %zu bytes", need);
        return LEVEL_BAD;
    }
    take_values(h, scratch, bpt, count, out);
    uint32_t mask = bpt == 1 ? 0xffu : 0xffffffffu;
    for (int i = 1; i < count; i++)
        out[i] = (out[i] + out[i - 1]) & mask;
    return LEVEL_OK;
}

/* Level 2^j high (2^(j + d) wide) of every channel into im. */
static int read_level(const Head *h, int j, TxmImage *im, char *err, size_t errlen)
{
    int dw = h->lw - h->lh, w = 1 << (j + dw), hh = 1 << j, side = h->bpt == 1 ? 64 : 32;
    int tw = w < side ? w : side, th = hh < side ? hh : side;
    int ntx = w / tw, nty = hh / th, nt = ntx * nty, count = tw * th;
    size_t nf = (size_t)w * (size_t)hh * (size_t)h->nch;
    if (nf > MAX_FLOATS) {
        snprintf(err, errlen, "a %d x %d map of %d channels, too large to read", w, hh, h->nch);
        return LEVEL_BAD;
    }
    /* every channel's table (version 3) or texels (2) inside the file
     * before the texels are made room for */
    uint32_t tables[MAX_CHANNELS];
    size_t extent = h->version == 2 ? (size_t)nt * (size_t)count * (size_t)h->bpt
                                    : 8 + 6 * (size_t)nt;
    for (int c = 0; c < h->nch; c++) {
        size_t at = h->version == 2
                        ? LEVELS_AT + (size_t)c * V2_CHANNEL + (size_t)(j - h->minh) * V2_LEVEL
                        : LEVELS_AT + (size_t)c * V3_CHANNEL + (size_t)j * V3_LEVEL + 4 * (size_t)dw;
        if (get32(h, at, &tables[c]) < 0 || tables[c] > h->n || h->n - tables[c] < extent) {
            snprintf(err, errlen, "its %d x %d level lies past the end of the file (cut short?)",
                     w, hh);
            return LEVEL_BAD;
        }
    }
    float *px = sl_malloc(nf * sizeof *px);
    uint32_t vals[TILE_BYTES];
    unsigned char scratch[TILE_BYTES];
    int rc = LEVEL_OK;
    for (int c = 0; c < h->nch && rc == LEVEL_OK; c++) {
        uint32_t table = tables[c];
        for (int k = 0; k < nt && rc == LEVEL_OK; k++) {
            uint32_t off;
            unsigned word, code, len;
            if (h->version == 2) {
                size_t bytes = (size_t)count * (size_t)h->bpt;
                code = 0, len = (unsigned)bytes;
                off = table + (uint32_t)(bytes * (size_t)k);
            } else if (get32(h, (size_t)table + 8 + 4 * (size_t)k, &off) < 0 ||
                       get16(h, (size_t)table + 8 + 4 * (size_t)nt + 2 * (size_t)k, &word) < 0) {
                snprintf(err, errlen, "its tile table lies past the end of the file");
                rc = LEVEL_BAD;
                break;
            } else {
                code = word >> 13, len = word & 0x1fff;
            }
            rc = tile_decode(h, code, off, len, count, vals, scratch, err, errlen);
            int x0 = (k % ntx) * tw, y0 = (k / ntx) * th;
            for (int y = 0; y < th && rc == LEVEL_OK; y++)
                for (int x = 0; x < tw; x++) {
                    uint32_t v = vals[y * tw + x];
                    px[((size_t)(y0 + y) * (size_t)w + (size_t)(x0 + x)) * (size_t)h->nch + (size_t)c] =
                        h->bpt == 1 ? (float)v / 255.0f : float_of(v);
                }
        }
    }
    if (rc != LEVEL_OK) {
        sl_free(px);
        return rc;
    }
    im->w = w, im->h = hh, im->px = px;
    return LEVEL_OK;
}

int txm_decode(const unsigned char *data, size_t n, TxmImage *im, char *err, size_t errlen)
{
    memset(im, 0, sizeof *im);
    Head h = {.d = data, .n = n};
    if (parse_head(&h, im, err, errlen) < 0)
        return -1;
    char first[200] = "";
    for (int j = h.lh; j >= h.minh && j >= h.lh - TXM_MAX_COARSER; j--) {
        char why[200];
        int rc = read_level(&h, j, im, why, sizeof why);
        if (rc == LEVEL_OK) {
            for (size_t k = 0; k < (size_t)im->w * (size_t)im->h * (size_t)im->nch; k++)
                if (!(im->px[k] == im->px[k])) {
                    txm_free(im);
                    snprintf(err, errlen, "a texel that is not a number");
                    return -1;
                }
            snprintf(im->skipped, sizeof im->skipped, "%s", first);
            return 0;
        }
        if (!first[0])
            snprintf(first, sizeof first, "%s", why);
        if (rc == LEVEL_BAD || im->shadow)
            break;
    }
    snprintf(err, errlen, "%s", first);
    return -1;
}

int txm_read(const char *path, TxmImage *im, char *err, size_t errlen)
{
    memset(im, 0, sizeof *im);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot be opened");
        return -1;
    }
    long size = -1;
    if (fseek(f, 0, SEEK_END) == 0)
        size = ftell(f);
    if (size < 0 || size > MAX_FILE || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        snprintf(err, errlen, "cannot be read whole");
        return -1;
    }
    unsigned char *data = sl_malloc((size_t)size + 1);
    size_t got = fread(data, 1, (size_t)size, f);
    fclose(f);
    int rc = got == (size_t)size ? txm_decode(data, got, im, err, errlen) : -1;
    if (got != (size_t)size)
        snprintf(err, errlen, "cannot be read whole");
    sl_free(data);
    return rc;
}

void txm_free(TxmImage *im)
{
    sl_free(im->px);
    im->px = NULL;
}
