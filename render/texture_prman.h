/* texture_prman.h: the texture and shadow maps of PRMan's old txmake (the
 * "0xface" files), which OpenImageIO does not read: one level of such a
 * file decoded into floats, which texture.c makes an ordinary texture of.
 *
 * The layout, as read here (worked out from maps of that era; what is not
 * listed is not read). Every number is in the file's byte order: the file
 * opens with 0xface as a uint16, bytes ce fa little-endian, fa ce
 * big-endian.
 *   0x00 u16 0xface, 0x02 u16 version: 2 (tiles stored raw) or 3 (tiles
 *        encoded one by one)
 *   0x08 u8  kind: 1 a texture, 2 a shadow map, 3 a lat-long environment
 *   0x0c u8  log2 of the coarsest level's width, 0x0d of the finest's;
 *   0x0e, 0x0f the same of the heights (the width halves with the height
 *        from level to level, so both differ by one number d = 0x0d - 0x0f)
 *   0x10 u8  s wrap, 0x11 t wrap: 1 black, 2 clamp, 3 periodic (a
 *        lat-long map's are 3 and 2)
 *   0x12 u8  channels; 0x14 + c u8 channel c's texel type: 1 an unsigned
 *        byte (value / 255), 4 a 32-bit float
 *   0x40 u32 (shadow maps) where 32 floats lie: the matrices world to
 *        screen, then world to camera, as row vectors; the depth is the
 *        camera's z
 *   0x48     the levels, channel by channel (channels are stored apart):
 *        version 2: channel c, level k (0 the coarsest) at
 *          0x48 + 676 c + 56 k: u32 offset of the level's texels, its tiles
 *          one after another, raw;
 *        version 3: channel c, the level 2^j high at
 *          0x48 + 900 c + 64 j + 4 d: u32 offset of the level's tile table:
 *          8 bytes, then per tile its u32 offset, then per tile a u16 whose
 *          top 3 bits say how the tile is encoded and whose low 13 its
 *          stored length.
 * A tile is 4096 bytes of texels: 64 x 64 bytes or 32 x 32 floats (or the
 * whole level where it is smaller), row by row; a level's tiles go row by
 * row. Tile encodings (version 3):
 *   0 raw;
 *   1 one value for the whole tile, held in the top byte of its offset
 *     word (byte texels);
 *   2 runs: a byte c < 128 repeats the texel after it c + 1 times,
 *     c >= 128 is followed by c - 127 texels to copy; texels past the
 *     tile's end are dropped (many tiles of txmake's own end with one
 *     more);
 *   6 a zlib stream of differences: texel i (in the tile's row order) is
 *     texel i - 1 plus the stored value, modulo 2^8 for bytes, modulo 2^32
 *     for floats (as 32-bit words).
 * Encodings 3, 4, 5 and 7 are not known: the finest level that uses none
 * of them is read instead, if it is at most TXM_MAX_COARSER levels down. */
#ifndef RENDER_TEXTURE_PRMAN_H
#define RENDER_TEXTURE_PRMAN_H

#include <stddef.h>

enum { TXM_MAX_COARSER = 2 };

typedef struct {
    int w, h, nch;            /* the level read */
    int full_w, full_h;       /* the finest level's size */
    float *px;                /* w * h * nch, rows from the top, channels interleaved */
    int shadow;               /* a depth map with the two matrices */
    int latlong;              /* a lat-long environment map */
    float w2s[16], w2c[16];
    const char *swrap, *twrap; /* "black", "periodic" or "clamp" */
    char skipped[200];        /* why the finer levels were not read ("" when none were skipped) */
} TxmImage;

/* Does the file start as a txmake map does? 1 or 0 (also when it cannot
 * be opened). */
int txm_is_prman(const char *path);

/* The finest readable level of the map in `data` (n bytes), or of the file
 * at `path`. 0, or -1 with the reason in err (the file's name is the
 * caller's to add). */
int txm_decode(const unsigned char *data, size_t n, TxmImage *im, char *err, size_t errlen);
int txm_read(const char *path, TxmImage *im, char *err, size_t errlen);
void txm_free(TxmImage *im);

#endif
