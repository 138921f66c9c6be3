/* texture.h: the renderer's side of the texture service (VmServices
 * texture and textureinfo) over OpenImageIO's TextureSystem.
 *
 * One TexSystem per render holds the one texture system every thread
 * shares (one cache). It loads nothing when made: the OIIO bridge library
 * is dlopen'd at the first lookup, so a render that reads no texture never
 * pays OIIO's start-up. Each thread owns a TexThread (OIIO's per-thread
 * record, the handles of the maps it has named, scratch for shadow
 * samples), so lookups take no lock once the bridge is loaded.
 *
 * Shadow maps are depth images (one channel: camera-space z seen from the
 * light) carrying the matrices "worldtocamera" and "worldtoscreen", as
 * OIIO's make_texture(MakeTxShadow) and prman write them. A shadow lookup
 * projects each world-space point into the map, compares its depth less
 * the bias against the nearest texel at `samples` stratified positions of
 * the footprint (percentage-closer filtering) and returns the occluded
 * fraction; points off the map or behind the light are lit. OIIO 2.4's own
 * shadow() is not implemented, hence this. */
#ifndef RENDER_TEXTURE_H
#define RENDER_TEXTURE_H

#include <stddef.h>
#include "../vm/services.h"

typedef struct TexSystem TexSystem;
typedef struct TexThread TexThread;

/* bridge_path NULL: the built-in SL_BRIDGE_PATH. Never fails. */
TexSystem *tex_system_new(const char *bridge_path);
/* After every TexThread of it is freed. */
void tex_system_free(TexSystem *ts);
/* Has the bridge been loaded (some lookup happened)? */
int tex_system_loaded(const TexSystem *ts);
/* The depth bias of shadow lookups that give none (default 0.01). */
void tex_system_set_shadow_bias(TexSystem *ts, float bias);

TexThread *tex_thread_new(TexSystem *ts);
void tex_thread_free(TexThread *tt);

/* The VmServices texture and textureinfo calls, for the thread's host. */
int tex_lookup(TexThread *tt, const VmTexBatch *b, float *const out[3], char *err, size_t errlen);
int tex_info(TexThread *tt, const char *name, const char *data, float *vals, int max);

/* Through the bridge (loading it): convert an image into a tiled,
 * MIP-mapped texture (mode OIIO_MAKE_TEXTURE, OIIO_MAKE_SHADOW or
 * OIIO_MAKE_LATLONG of oiio_bridge.h; filter, swrap, twrap may be NULL),
 * as MakeTexture, MakeShadow and MakeLatLongEnvironment want; and write a
 * float image with optional shadow matrices (4x4 row vectors). 0, or -1
 * with "file: reason" in err. */
int tex_make_texture(TexSystem *ts, int mode, const char *in, const char *out,
                     const char *filter, const char *swrap, const char *twrap, char *err,
                     size_t errlen);
int tex_write_image(TexSystem *ts, const char *path, int w, int h, int nchannels,
                    const float *pixels, const char *const *chnames, const float *worldtocamera,
                    const float *worldtoscreen, char *err, size_t errlen);

/* Stored tables. An environment lookup with a lobe ("irradiance",
 * "glossy", a blur) reads the map convolved with it (envmap.h). Made at
 * the first such lookup, that costs 0.46 s of CPU for irradiance on a
 * 1024 x 512 map, 14 s for the narrowest glossy levels (bench/README.md);
 * tex_make_stored makes them ahead of time
 * (mkenv, MakeLatLongEnvironment and MakeCubeFaceEnvironment call it) and
 * writes them to the file NAME.envconv beside map NAME, which a lookup
 * reads in their stead. A file of its own, not subimages of the map: a
 * TIFF texture (.tx) holds MIP levels or subimages but not both, and
 * appending to an OpenEXR one would rewrite the map; beside it, the map
 * stays the file every other tool reads. The file: the 8 bytes
 * TEX_STORED_MAGIC, the number of tables (uint32), the map file's size
 * and a hash of its bytes (two uint64, the signature), then per table its
 * head (kind, blur or glossy level, first channel, width, height and
 * channels as uint32, the poles' values as 8 floats), its w x h x nch
 * floats and a hash of head and floats (uint64), all in the host's byte
 * order. A file whose signature is not the map's (the map was remade or
 * edited) is ignored with a warning; a table cut short, out of range or
 * whose hash differs ends the reading with a warning naming the file; in
 * both cases what is missing is convolved at its first lookup. The tables
 * are made by the same code, on the same texels read the same way, as the
 * first-lookup ones: a lookup gives the same bits either way. what: the
 * TEX_STORE_ bits; 0 only removes a stale file. 0, or -1 with "file:
 * reason" in err. */
#define TEX_STORED_SUFFIX ".envconv"
#define TEX_STORED_MAGIC "SLENVCV2"
enum { TEX_STORE_IRRADIANCE = 1, TEX_STORE_GLOSSY = 2, TEX_STORE_BLUR = 4 };
int tex_make_stored(TexSystem *ts, const char *name, unsigned what, char *err, size_t errlen);
/* How many convolved maps lookups have made, and how many stored tables
 * they have read instead, so far. */
void tex_system_env_counts(TexSystem *ts, int *convolved, int *stored);
/* Where warnings of lookups that still succeed go (a stale or damaged
 * stored table); NULL: stderr. */
void tex_system_set_warn(TexSystem *ts, void (*warn)(void *ctx, const char *msg), void *ctx);

/* The rotations (RIB "Rotate angle x y z" before WorldBegin) of the
 * cameras that rendered the six faces, +x -x +y -y +z -z, as RISpec's
 * MakeCubeFaceEnvironment expects them (the RenderMan Companion's). */
extern const float tex_cube_rotate[6][4];

/* MakeCubeFaceEnvironment: OpenImageIO's environment() reads lat-long maps
 * only, so the six faces (+x -x +y -y +z -z, each rendered by a camera at
 * the origin turned as RISpec's table says, fov degrees wide) are
 * resampled (bilinear, the face nearest each direction) into a lat-long
 * map 4 face widths around, then made a lat-long environment as
 * MakeLatLongEnvironment does. 0, or -1 with "file: reason" in err. */
int tex_make_cube_latlong(TexSystem *ts, const char *const faces[6], const char *out, float fov,
                          const char *filter, char *err, size_t errlen);

#endif
