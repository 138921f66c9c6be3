/* texture.c: the texture service over the OIIO bridge (see texture.h).
 *
 * Arranged as: the shared system and its lazy loading of the bridge (one
 * mutex, taken only until the bridge is loaded or has failed); the
 * per-thread record with its table of named maps (name -> handle, or the
 * reason it cannot be read, found once per thread); the lookups, which
 * translate a VmTexBatch into the bridge's OiioLookup (texture and
 * environment directly, shadow as percentage-closer filtering over
 * nearest-texel depth lookups; an environment lookup with a lobe,
 * "irradiance", a blur or "glossy", reads the map convolved with it
 * (envmap.h), made once per map and level at its first such lookup under
 * its own mutex and kept by the system, or read from the tables stored
 * beside the map, which tex_make_stored writes); and the file facts of
 * textureinfo. A map of PRMan's txmake, which OIIO does not read, is
 * decoded (texture_prman.h) and made an ordinary texture at its first
 * naming, which every lookup of it then reads.
 * Read errors are noted once per file for the whole system: a map stored
 * in scanlines is read through once when first named (OIIO reads a
 * missing strip as black without a word), and the first failed lookup of
 * a file gives the reason every later failure of it, on any thread,
 * reports, so the user sees one warning per file and call site. */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "texture.h"
#include "bridge.h"
#include "oiio_bridge.h"
#include "scene.h"
#include "envmap.h"
#include "texture_prman.h"
#include "../base/base.h"

#ifndef SL_BRIDGE_PATH
#define SL_BRIDGE_PATH "liboiiobridge.so"
#endif

typedef struct {
    OiioTexNewFn tex_new;
    OiioTexFreeFn tex_free;
    OiioTexThreadNewFn thread_new;
    OiioTexThreadFreeFn thread_free;
    OiioTexHandleFn handle;
    OiioTexLookupFn lookup;
    OiioTexInfoFn info;
    OiioMakeTextureFn make_texture;
    OiioWriteFloatImageFn write_image;
    OiioReadImageFn read_image;
    OiioFreeFn free_image;
    OiioCheckFileFn check_file;
} Bridge;

/* A stored table's head (texture.h): what it holds and its size. */
typedef struct {
    uint32_t kind, level, channel, w, h, nch;
    float pole[2][4];
} StoredHead;

/* A map convolved with a lobe (envmap.h), made at its first lookup for
 * one first channel, or found in the file of stored tables and read from
 * it at its first lookup; or (kind -1) the map's texels as read to be
 * convolved; NULL map (and px, and not stored): it could not be, for the
 * reason in err. */
typedef struct {
    char *name;
    int channel;
    int kind;                /* an EnvmapKind, -1: px, -2: the stored tables were looked
                              * for, -3: a stored table that could not be read */
    int level;               /* ENVMAP_BLUR, ENVMAP_GLOSSY: the level */
    Envmap *map;
    float *px;
    int w, h, nch;
    int stored;              /* 1: in the stored tables, not read yet; 2: read */
    StoredHead head;         /* stored: its head, its place in the file and its number */
    long offset;
    int index, count;
    char err[320];
} Convolved;

/* A map of PRMan's txmake (texture_prman.h) made an OIIO texture: the
 * file it became, or (path NULL) why it could not be. */
typedef struct {
    char *name;
    char *path;
    char err[320];
} PrmanMap;

/* What is known of a file's readability: "" fine, else the reason. */
typedef struct {
    char *name;
    char err[320];
} FileNote;

struct TexSystem {
    pthread_mutex_t lock;
    char *bridge_path;
    atomic_int state;        /* 0 not tried, 1 loaded, -1 failed */
    void *dl;
    void *ts;                /* OIIO TextureSystem */
    Bridge fn;
    char why[320];           /* the reason loading failed */
    float shadow_bias;
    pthread_mutex_t notes_lock;
    SL_BUF(FileNote) notes;  /* every map named so far */
    pthread_mutex_t conv_lock; /* held while a convolved map is made */
    SL_BUF(Convolved) convs;
    pthread_mutex_t prman_lock; /* held while a txmake map is made a texture */
    SL_BUF(PrmanMap) prman;
    char prman_dir[300];     /* where those textures are, "" until the first */
    int no_stored;           /* making tables: read no stored ones */
    atomic_int n_convolved, n_stored;
    void (*warn)(void *ctx, const char *msg);
    void *warn_ctx;
};

typedef struct {
    char *name;
    void *handle;            /* NULL: unreadable, see err */
    char err[320];
    int shadow_ready;        /* matrices fetched: 1 found, -1 missing */
    float w2c[16], w2s[16];
    float res[2];            /* a shadow map's resolution */
    int nchan;               /* the file's channels; 0 until asked */
} TexMap;

struct TexThread {
    TexSystem *sys;
    void *pt;                /* OIIO per-thread record */
    SL_BUF(TexMap) maps;
    float *buf;              /* shadow scratch: s, t, map depth, receiver depth, slope bias and a mask, cap lanes each */
    int cap;
};

/* ---- the shared system ------------------------------------------------- */

TexSystem *tex_system_new(const char *bridge_path)
{
    TexSystem *ts = sl_calloc(1, sizeof *ts);
    pthread_mutex_init(&ts->lock, NULL);
    pthread_mutex_init(&ts->notes_lock, NULL);
    pthread_mutex_init(&ts->conv_lock, NULL);
    pthread_mutex_init(&ts->prman_lock, NULL);
    ts->bridge_path = sl_strdup(bridge_path ? bridge_path : SL_BRIDGE_PATH);
    ts->shadow_bias = 0.01f;
    return ts;
}

void tex_system_free(TexSystem *ts)
{
    if (!ts)
        return;
    if (ts->ts)
        ts->fn.tex_free(ts->ts);
    if (ts->dl)
        bridge_close(ts->dl);
    pthread_mutex_destroy(&ts->lock);
    pthread_mutex_destroy(&ts->notes_lock);
    pthread_mutex_destroy(&ts->conv_lock);
    pthread_mutex_destroy(&ts->prman_lock);
    for (int i = 0; i < ts->prman.len; i++) {
        if (ts->prman.data[i].path)
            unlink(ts->prman.data[i].path);
        sl_free(ts->prman.data[i].name);
        sl_free(ts->prman.data[i].path);
    }
    SL_BUF_FREE(ts->prman);
    if (ts->prman_dir[0])
        rmdir(ts->prman_dir);
    for (int i = 0; i < ts->notes.len; i++)
        sl_free(ts->notes.data[i].name);
    SL_BUF_FREE(ts->notes);
    for (int i = 0; i < ts->convs.len; i++) {
        sl_free(ts->convs.data[i].name);
        sl_free(ts->convs.data[i].px);
        envmap_free(ts->convs.data[i].map);
    }
    SL_BUF_FREE(ts->convs);
    sl_free(ts->bridge_path);
    sl_free(ts);
}

int tex_system_loaded(const TexSystem *ts) { return atomic_load(&ts->state) == 1; }

void tex_system_set_shadow_bias(TexSystem *ts, float bias)
{
    ts->shadow_bias = isfinite(bias) ? bias : 0.0f;
}

void tex_system_set_warn(TexSystem *ts, void (*warn)(void *ctx, const char *msg), void *ctx)
{
    ts->warn = warn;
    ts->warn_ctx = ctx;
}

void tex_system_env_counts(TexSystem *ts, int *convolved, int *stored)
{
    *convolved = atomic_load(&ts->n_convolved);
    *stored = atomic_load(&ts->n_stored);
}

static void tex_warn(TexSystem *ts, const char *msg)
{
    if (ts->warn)
        ts->warn(ts->warn_ctx, msg);
    else
        fprintf(stderr, "warning: %s\n", msg);
}

#define SYM(field, name) BRIDGE_SYM(ts->dl, name, ts->fn.field)

/* Load the bridge and make the texture system, once. 0 or -1. */
static int tex_load(TexSystem *ts)
{
    int st = atomic_load_explicit(&ts->state, memory_order_acquire);
    if (st)
        return st > 0 ? 0 : -1;
    pthread_mutex_lock(&ts->lock);
    st = atomic_load(&ts->state);
    if (!st) {
        st = -1;
        ts->dl = bridge_open(ts->bridge_path, ts->why, sizeof ts->why);
        if (!ts->dl) {
            /* bridge_open wrote the reason */
        } else if (!SYM(tex_new, OIIO_BRIDGE_TEX_NEW) || !SYM(tex_free, OIIO_BRIDGE_TEX_FREE) ||
                   !SYM(thread_new, OIIO_BRIDGE_TEX_THREAD_NEW) ||
                   !SYM(thread_free, OIIO_BRIDGE_TEX_THREAD_FREE) ||
                   !SYM(handle, OIIO_BRIDGE_TEX_HANDLE) || !SYM(lookup, OIIO_BRIDGE_TEX_LOOKUP) ||
                   !SYM(info, OIIO_BRIDGE_TEX_INFO) ||
                   !SYM(make_texture, OIIO_BRIDGE_MAKE_TEXTURE) ||
                   !SYM(write_image, OIIO_BRIDGE_WRITE_FLOAT_IMAGE) ||
                   !SYM(read_image, OIIO_BRIDGE_READ_IMAGE) || !SYM(free_image, OIIO_BRIDGE_FREE) ||
                   !SYM(check_file, OIIO_BRIDGE_CHECK_FILE)) {
            snprintf(ts->why, sizeof ts->why, "'%s' lacks the texture functions", ts->bridge_path);
        } else if (!(ts->ts = ts->fn.tex_new(ts->why, sizeof ts->why))) {
            /* the bridge wrote the reason */
        } else {
            st = 1;
        }
        if (st < 0 && ts->dl) {
            bridge_close(ts->dl);
            ts->dl = NULL;
        }
        atomic_store_explicit(&ts->state, st, memory_order_release);
    }
    pthread_mutex_unlock(&ts->lock);
    return st > 0 ? 0 : -1;
}

/* The note on file `name` copied to out ("" when it reads): made on first
 * call by checking the file, or, when `failure` is given (a lookup of the
 * file failed), set to it unless an earlier reason is there. */
static void tex_note(TexSystem *ts, const char *name, const char *failure, char *out,
                     size_t outlen)
{
    pthread_mutex_lock(&ts->notes_lock);
    FileNote *n = NULL;
    for (int i = 0; i < ts->notes.len && !n; i++)
        if (strcmp(ts->notes.data[i].name, name) == 0)
            n = &ts->notes.data[i];
    if (!n) {
        FileNote f;
        memset(&f, 0, sizeof f);
        f.name = sl_strdup(name);
        if (!failure && ts->fn.check_file(name, f.err, sizeof f.err) == 0)
            f.err[0] = 0;
        SL_PUSH(ts->notes, f);
        n = &ts->notes.data[ts->notes.len - 1];
    }
    if (failure && !n->err[0])
        snprintf(n->err, sizeof n->err, "%s", failure);
    snprintf(out, outlen, "%s", n->err);
    pthread_mutex_unlock(&ts->notes_lock);
}

/* ---- maps of PRMan's txmake -------------------------------------------- */

/* Numbers the textures made of txmake maps across every system of the
 * process: OIIO's one cache knows a file by its name, so a name is never
 * used twice. */
static atomic_int prman_serial;

/* Map `name` (a txmake file) as an OIIO texture: its finest readable level
 * (texture_prman.c) written as a float image and made a tiled MIP-mapped
 * texture, with its wrap modes (and a shadow map's matrices), by the same
 * make_texture MakeTexture, MakeShadow and MakeLatLongEnvironment use. So
 * each lookup of it (filters, MIP levels, wraps, environment directions,
 * shadow()'s depth comparison) is the one every other map gets, rather
 * than a second lookup path. Made once per
 * system, in a folder of its own under TMPDIR removed with it. The path,
 * or -1 with the reason in err. */
static int prman_texture(TexSystem *ts, const char *name, char *path, size_t pathlen, char *err,
                         size_t errlen)
{
    pthread_mutex_lock(&ts->prman_lock);
    PrmanMap *p = NULL;
    for (int i = 0; i < ts->prman.len && !p; i++)
        if (strcmp(ts->prman.data[i].name, name) == 0)
            p = &ts->prman.data[i];
    if (!p) {
        PrmanMap e = {.name = sl_strdup(name)};
        TxmImage im;
        char why[320], src[400], out[400];
        const char *tmp = getenv("TMPDIR");
        int serial = atomic_fetch_add(&prman_serial, 1);
        if (!ts->prman_dir[0]) {
            snprintf(ts->prman_dir, sizeof ts->prman_dir, "%s/slprmanXXXXXX", tmp && *tmp ? tmp : "/tmp");
            if (!mkdtemp(ts->prman_dir))
                ts->prman_dir[0] = 0;
        }
        snprintf(src, sizeof src, "%s/%d.tif", ts->prman_dir, serial);
        snprintf(out, sizeof out, "%s/%d.tx", ts->prman_dir, serial);
        static const char *const z[1] = {"Z"};
        if (!ts->prman_dir[0]) {
            snprintf(e.err, sizeof e.err, "'%.200s': no temporary folder to make it a texture "
                     "in: %.60s", name, strerror(errno));
        } else if (txm_read(name, &im, why, sizeof why) < 0) {
            snprintf(e.err, sizeof e.err, "'%.100s' is a map of PRMan's txmake this reader "
                     "cannot read (%.90s): make it from its source image with MakeTexture or "
                     "maketx", name, why);
        } else {
            if (im.skipped[0]) {
                char msg[600];
                snprintf(msg, sizeof msg, "'%s': its %d x %d level is read in place of its finest, "
                         "%d x %d, which has %s", name, im.w, im.h, im.full_w, im.full_h,
                         im.skipped);
                tex_warn(ts, msg);
            }
            if (ts->fn.write_image(src, im.w, im.h, NULL, im.nch, im.px, im.shadow ? z : NULL,
                                   im.shadow ? im.w2c : NULL, im.shadow ? im.w2s : NULL, NULL,
                                   NULL, why, sizeof why) < 0 ||
                ts->fn.make_texture(im.shadow    ? OIIO_MAKE_SHADOW
                                    : im.latlong ? OIIO_MAKE_LATLONG
                                                 : OIIO_MAKE_TEXTURE,
                                    src, out, NULL, im.swrap, im.twrap, why, sizeof why) < 0)
                snprintf(e.err, sizeof e.err, "'%.120s': the texture made of it could not be "
                         "written: %.150s", name, why);
            else
                e.path = sl_strdup(out);
            unlink(src);
            txm_free(&im);
        }
        SL_PUSH(ts->prman, e);
        p = &ts->prman.data[ts->prman.len - 1];
    }
    int rc = p->path ? 0 : -1;
    if (p->path)
        snprintf(path, pathlen, "%s", p->path);
    else
        snprintf(err, errlen, "%s", p->err);
    pthread_mutex_unlock(&ts->prman_lock);
    return rc;
}

/* ---- per thread -------------------------------------------------------- */

TexThread *tex_thread_new(TexSystem *ts)
{
    TexThread *tt = sl_calloc(1, sizeof *tt);
    tt->sys = ts;
    return tt;
}

void tex_thread_free(TexThread *tt)
{
    if (!tt)
        return;
    for (int i = 0; i < tt->maps.len; i++)
        sl_free(tt->maps.data[i].name);
    SL_BUF_FREE(tt->maps);
    if (tt->pt)
        tt->sys->fn.thread_free(tt->sys->ts, tt->pt);
    sl_free(tt->buf);
    sl_free(tt);
}

/* The thread's entry for a map name, looked up in OIIO on first use; NULL
 * (with the reason in err) when the bridge cannot be loaded. */
static TexMap *tex_map(TexThread *tt, const char *name, char *err, size_t errlen)
{
    TexSystem *ts = tt->sys;
    if (tex_load(ts) < 0) {
        snprintf(err, errlen, "%s: %s", name, ts->why);
        return NULL;
    }
    if (!tt->pt)
        tt->pt = ts->fn.thread_new(ts->ts);
    for (int i = 0; i < tt->maps.len; i++)
        if (strcmp(tt->maps.data[i].name, name) == 0)
            return &tt->maps.data[i];
    TexMap m;
    memset(&m, 0, sizeof m);
    m.name = sl_strdup(name);
    if (!*name) {
        snprintf(m.err, sizeof m.err, "a map needs a file name");
    } else if (access(name, R_OK) != 0) {
        /* said the same way by every thread (OIIO words its second report
         * of a file it could not open differently), so it warns once */
        snprintf(m.err, sizeof m.err, "%s: %s", name, strerror(errno));
    } else if (txm_is_prman(name)) {
        char path[400], why[256];
        if (prman_texture(ts, name, path, sizeof path, m.err, sizeof m.err) == 0 &&
            !(m.handle = ts->fn.handle(ts->ts, tt->pt, path, why, sizeof why)))
            snprintf(m.err, sizeof m.err, "'%.120s': the texture made of it cannot be read: %.150s",
                     name, why);
    } else {
        char why[256];
        m.handle = ts->fn.handle(ts->ts, tt->pt, name, why, sizeof why);
        /* the file is there but no format OIIO knows: other renderers'
         * own formats */
        if (!m.handle) {
            snprintf(m.err, sizeof m.err, "'%s' cannot be read by OpenImageIO (a texture made "
                     "by PRMan's txmake?): make it from its source image with MakeTexture or "
                     "maketx", name);
        } else {
            tex_note(ts, name, NULL, m.err, sizeof m.err);
            if (m.err[0])
                m.handle = NULL;
        }
    }
    SL_PUSH(tt->maps, m);
    return &tt->maps.data[tt->maps.len - 1];
}

/* ---- lookups ----------------------------------------------------------- */

static void fill_lanes(const VmTexBatch *b, float *const out[3])
{
    for (int k = 0; k < b->nchannels; k++)
        for (int i = 0; i < b->n; i++)
            if (b->mask[i])
                out[k][i] = b->fill;
}

static int interp_of(VmTexFilter f)
{
    return f == VM_TEX_FILTER_CLOSEST ? OIIO_INTERP_CLOSEST
           : f == VM_TEX_FILTER_GAUSSIAN ? OIIO_INTERP_BICUBIC
                                         : OIIO_INTERP_BILINEAR;
}

/* p (row vector, w = 1) times m: x, y, z and w. */
static void xform4(const float m[16], const float p[3], float r[4])
{
    for (int k = 0; k < 4; k++)
        r[k] = p[0] * m[k] + p[1] * m[4 + k] + p[2] * m[8 + k] + m[12 + k];
}

/* Map coordinates (s, t) of a world point through worldtoscreen; 0 when it
 * is behind the light or not finite. */
static int shadow_st(const TexMap *m, const float p[3], float *s, float *t)
{
    float r[4];
    xform4(m->w2s, p, r);
    if (!(r[3] > 0.0f))
        return 0;
    *s = 0.5f * (r[0] / r[3] + 1.0f);
    *t = 0.5f * (1.0f - r[1] / r[3]);
    return isfinite(*s) && isfinite(*t);
}

/* A deterministic jitter in [0,1) from a lane, a sample and an axis. */
static float jitter(uint32_t i, uint32_t k, uint32_t axis)
{
    uint32_t h = i * 0x9e3779b9u ^ (k * 0x85ebca6bu + axis * 0xc2b2ae35u);
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return (float)(h >> 8) * (1.0f / 16777216.0f);
}

/* The depth a receiver changes by across one texel of the map, from how its
 * depth and map coordinates change along the footprint's dx and dy: a
 * curved or slanted receiver and the occluder depth the map stored at the
 * texel's centre differ by up to this much where nothing is in the way.
 * At most 2% of the point's depth (a receiver edge-on to the light). */
static float slope_bias(const TexMap *m, const VmTexBatch *b, int i)
{
    if (!(m->res[0] > 0.0f) || !b->dx[0] || !b->dy[0])
        return 0.0f;
    float p[3] = {b->dir[0][i], b->dir[1][i], b->dir[2][i]}, r[4], s0, t0;
    if (!shadow_st(m, p, &s0, &t0))
        return 0.0f;
    xform4(m->w2c, p, r);
    float z0 = r[2], ds[2], dt[2], dz[2];
    for (int ax = 0; ax < 2; ax++) {
        const float *const *d = ax ? b->dy : b->dx;
        float q[3], s1, t1;
        for (int c = 0; c < 3; c++)
            q[c] = p[c] + (isfinite(d[c][i]) ? d[c][i] : 0.0f);
        if (!shadow_st(m, q, &s1, &t1))
            return 0.0f;
        xform4(m->w2c, q, r);
        ds[ax] = s1 - s0, dt[ax] = t1 - t0, dz[ax] = r[2] - z0;
    }
    float cap = 0.02f * fabsf(z0), det = ds[0] * dt[1] - dt[0] * ds[1];
    if (!(fabsf(det) > 0.0f))
        return cap;
    float a = (dz[0] * dt[1] - dt[0] * dz[1]) / det, c = (ds[0] * dz[1] - dz[0] * ds[1]) / det;
    float bias = fabsf(a) / m->res[0] + fabsf(c) / m->res[1];
    return isfinite(bias) && bias < cap ? bias : cap;
}

static int tex_shadow(TexThread *tt, TexMap *m, const VmTexBatch *b, float *const out[3],
                      char *err, size_t errlen)
{
    TexSystem *ts = tt->sys;
    if (!m->shadow_ready) {
        int a = ts->fn.info(ts->ts, tt->pt, m->handle, "worldtocamera", m->w2c, 16);
        int c = ts->fn.info(ts->ts, tt->pt, m->handle, "worldtoscreen", m->w2s, 16);
        m->shadow_ready = a == 16 && c == 16 ? 1 : -1;
        if (ts->fn.info(ts->ts, tt->pt, m->handle, "resolution", m->res, 2) != 2)
            m->res[0] = m->res[1] = 0.0f;
    }
    if (m->shadow_ready < 0) {
        snprintf(err, errlen, "%s: not a shadow map (no worldtocamera and worldtoscreen matrices)",
                 b->name);
        return -1;
    }
    int n = b->n;
    if (tt->cap < n) {
        sl_free(tt->buf);
        tt->cap = n;
        tt->buf = sl_malloc(sizeof(float) * 6 * (size_t)n);
    }
    float *ss = tt->buf, *st = tt->buf + n, *depth = tt->buf + 2 * n, *zr = tt->buf + 3 * n;
    float *slope = tt->buf + 4 * n;
    unsigned char *on = (unsigned char *)(tt->buf + 5 * n);
    for (int i = 0; i < n; i++)
        slope[i] = b->mask[i] ? slope_bias(m, b, i) : 0.0f;
    int samples = b->samples < 1 ? 1 : b->samples > 256 ? 256 : b->samples;
    int side = 1;
    while (side * side < samples)
        side++;
    for (int k = 0; k < b->nchannels; k++)
        for (int i = 0; i < n; i++)
            if (b->mask[i])
                out[k][i] = 0.0f;
    float *frac = out[0];
    int rc = 0;
    for (int smp = 0; smp < samples && rc == 0; smp++) {
        for (int i = 0; i < n; i++) {
            on[i] = 0;
            if (!b->mask[i])
                continue;
            /* a stratified point of the footprint p + u dx + v dy, on the
             * receiver's tangent plane: it is compared with the map at its
             * own depth from the light, so a slanted receiver does not
             * shadow itself across its footprint */
            float u = samples == 1 ? 0.0f : ((float)(smp % side) + jitter((uint32_t)i, (uint32_t)smp, 0)) / (float)side - 0.5f;
            float v = samples == 1 ? 0.0f : ((float)(smp / side) + jitter((uint32_t)i, (uint32_t)smp, 1)) / (float)side - 0.5f;
            float q[3];
            for (int c = 0; c < 3; c++) {
                float dx = b->dx[0] && isfinite(b->dx[c][i]) ? b->dx[c][i] : 0.0f;
                float dy = b->dy[0] && isfinite(b->dy[c][i]) ? b->dy[c][i] : 0.0f;
                q[c] = b->dir[c][i] + u * dx + v * dy;
            }
            float s0, t0, r[4];
            if (!shadow_st(m, q, &s0, &t0))
                continue;
            s0 += u * (b->sblur && b->sblur[i] > 0 ? b->sblur[i] : 0.0f);
            t0 += v * (b->tblur && b->tblur[i] > 0 ? b->tblur[i] : 0.0f);
            /* outside the map the light sees nothing in the way */
            if (!(s0 >= 0.0f && s0 <= 1.0f && t0 >= 0.0f && t0 <= 1.0f))
                continue;
            xform4(m->w2c, q, r);
            ss[i] = s0, st[i] = t0, zr[i] = r[2];
            on[i] = 1;
        }
        OiioLookup q;
        memset(&q, 0, sizeof q);
        q.kind = OIIO_LOOKUP_TEXTURE;
        q.n = n;
        q.mask = on;
        q.firstchannel = b->channel;
        q.nchannels = 1;
        q.coord[0] = ss;
        q.coord[1] = st;
        q.fill = 1e30f;
        q.interp = OIIO_INTERP_CLOSEST;
        q.out[0] = depth;
        char why[320] = "";
        rc = ts->fn.lookup(ts->ts, tt->pt, m->handle, &q, why, sizeof why);
        if (rc < 0) {
            char failure[400];
            snprintf(failure, sizeof failure, "%s: %s", b->name, why);
            tex_note(ts, b->name, failure, err, errlen);
        }
        for (int i = 0; i < n && rc == 0; i++) {
            if (!on[i])
                continue;
            float bias = b->bias && isfinite(b->bias[i]) ? b->bias[i] : ts->shadow_bias;
            if (zr[i] - bias - slope[i] > depth[i])
                frac[i] += 1.0f;
        }
    }
    if (rc < 0) {
        fill_lanes(b, out);
        return -1;
    }
    for (int i = 0; i < n; i++)
        if (b->mask[i]) {
            frac[i] /= (float)samples;
            for (int k = 1; k < b->nchannels; k++)
                out[k][i] = frac[i];
        }
    return 0;
}

/* The map's channel count, asked once (OIIO asserts on a first channel
 * past the file's last). */
static int map_channels(TexThread *tt, TexMap *m)
{
    if (m->nchan == 0) {
        float v[16];
        TexSystem *ts = tt->sys;
        m->nchan = ts->fn.info(ts->ts, tt->pt, m->handle, "channels", v, 16) == 1 ? (int)v[0] : -1;
    }
    return m->nchan;
}

/* The largest grid a map is read on to be convolved: larger maps are
 * read with each sample filtered over its cell. */
enum { CONV_READ_W = 1024, CONV_READ_H = 512 };

/* The map's light at the texel centres of a w x h lat-long grid, nch
 * channels from `channel`, read through the same environment lookup as
 * every other (so the map's layout is the one lookups see); a grid
 * coarser than the file filters each sample over its cell. */
static float *read_latlong(TexThread *tt, TexMap *m, int channel, int nch, int w, int h,
                           int filtered, char *why, size_t whylen)
{
    TexSystem *ts = tt->sys;
    float *px = sl_malloc((size_t)w * (size_t)h * (size_t)nch * sizeof(float));
    float *sl = sl_malloc((size_t)w * (12 + (size_t)nch) * sizeof(float));
    unsigned char *on = sl_malloc((size_t)w);
    memset(on, 1, (size_t)w);
    OiioLookup q;
    memset(&q, 0, sizeof q);
    q.kind = OIIO_LOOKUP_ENVIRONMENT;
    q.n = w;
    q.mask = on;
    q.firstchannel = channel;
    q.nchannels = nch;
    for (int k = 0; k < 3; k++) {
        q.coord[k] = sl + (size_t)k * (size_t)w;
        if (filtered) {
            q.dx[k] = sl + (size_t)(3 + k) * (size_t)w;
            q.dy[k] = sl + (size_t)(6 + k) * (size_t)w;
        }
    }
    for (int k = 0; k < nch; k++)
        q.out[k] = sl + (size_t)(12 + k) * (size_t)w;
    q.interp = OIIO_INTERP_BILINEAR;
    int rc = 0;
    for (int y = 0; y < h && rc == 0; y++) {
        double th = M_PI * (y + 0.5) / h;
        for (int x = 0; x < w; x++) {
            double ph = 2 * M_PI * (x + 0.5) / w - M_PI;   /* envmap_direction's */
            float *c[9];
            for (int k = 0; k < 9; k++)
                c[k] = sl + (size_t)k * (size_t)w + (size_t)x;
            *c[0] = (float)(sin(th) * cos(ph)), *c[1] = (float)(sin(th) * sin(ph)), *c[2] = (float)cos(th);
            *c[3] = (float)(-sin(th) * sin(ph) * 2 * M_PI / w);
            *c[4] = (float)(sin(th) * cos(ph) * 2 * M_PI / w), *c[5] = 0.0f;
            *c[6] = (float)(cos(th) * cos(ph) * M_PI / h);
            *c[7] = (float)(cos(th) * sin(ph) * M_PI / h), *c[8] = (float)(-sin(th) * M_PI / h);
        }
        rc = ts->fn.lookup(ts->ts, tt->pt, m->handle, &q, why, whylen);
        for (int x = 0; x < w; x++)
            for (int k = 0; k < nch; k++)
                px[((size_t)y * (size_t)w + (size_t)x) * (size_t)nch + (size_t)k] =
                    q.out[k][x];
    }
    sl_free(sl);
    sl_free(on);
    if (rc < 0) {
        sl_free(px);
        return NULL;
    }
    return px;
}

/* The entry of (map, channel, kind, level) in the system's list; NULL
 * when there is none. Called with conv_lock held. */
static Convolved *find_convolved(TexSystem *ts, const char *name, int channel, int kind, int level)
{
    for (int i = 0; i < ts->convs.len; i++) {
        Convolved *c = &ts->convs.data[i];
        if (c->channel == channel && c->kind == kind && c->level == level && !strcmp(c->name, name))
            return c;
    }
    return NULL;
}

static Convolved *push_convolved(TexSystem *ts, const char *name, int channel, int kind, int level)
{
    Convolved c;
    memset(&c, 0, sizeof c);
    c.name = sl_strdup(name);
    c.channel = channel;
    c.kind = kind;
    c.level = level;
    SL_PUSH(ts->convs, c);
    return &ts->convs.data[ts->convs.len - 1];
}

/* ---- stored tables ----------------------------------------------------- */

/* The file beside map `name` that holds its stored tables (texture.h). */
static char *stored_path(const char *name)
{
    size_t n = strlen(name) + sizeof TEX_STORED_SUFFIX;
    char *p = sl_malloc(n);
    snprintf(p, n, "%s%s", name, TEX_STORED_SUFFIX);
    return p;
}

/* FNV-1a over 64-bit words (then the tail's bytes), each step folded down
 * so every bit of a word reaches the low bits. */
static uint64_t hash_bytes(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (; n >= 8; n -= 8, b += 8) {
        uint64_t w;
        memcpy(&w, b, 8);
        h = (h ^ w) * 0x100000001b3ull;
        h ^= h >> 29;
    }
    for (; n; n--, b++)
        h = (h ^ *b) * 0x100000001b3ull;
    return h;
}

#define HASH_SEED 0xcbf29ce484222325ull

/* The map file's size and the hash of its bytes; -1 when it cannot be
 * read. */
static int map_signature(const char *name, uint64_t sig[2])
{
    FILE *f = fopen(name, "rb");
    if (!f)
        return -1;
    enum { CHUNK = 1 << 20 };
    unsigned char *buf = sl_malloc(CHUNK);
    uint64_t h = HASH_SEED, size = 0;
    size_t got;
    while ((got = fread(buf, 1, CHUNK, f)) > 0) {
        h = hash_bytes(h, buf, got);
        size += got;
    }
    int bad = ferror(f);
    fclose(f);
    sl_free(buf);
    sig[0] = size, sig[1] = h;
    return bad ? -1 : 0;
}

/* The tables stored beside map `name` entered in the system's list
 * (conv_lock held), once per map, each to be read at its first lookup
 * (stored_read): a file whose signature is not the map's is ignored with a
 * warning, and a table cut short or out of range ends the list with a
 * warning (the tables before it are kept; the rest are convolved at their
 * first lookup). */
static void stored_load(TexSystem *ts, const char *name)
{
    if (ts->no_stored || find_convolved(ts, name, -1, -2, 0))
        return;
    push_convolved(ts, name, -1, -2, 0);
    char *path = stored_path(name);
    FILE *f = fopen(path, "rb");
    if (!f) {
        sl_free(path);
        return;
    }
    char msg[700], magic[8];
    uint32_t nrec = 0;
    uint64_t sig[2], want[2] = {0, 0};
    const char *bad = NULL;
    uint32_t at = 0;             /* the table that is bad, from 1; 0: the head */
    long size = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
    rewind(f);
    if (fread(magic, 1, 8, f) != 8 || memcmp(magic, TEX_STORED_MAGIC, 8) != 0 ||
        fread(&nrec, sizeof nrec, 1, f) != 1 || fread(want, sizeof want, 1, f) != 1)
        bad = "is not a file of stored tables";
    else if (map_signature(name, sig) < 0)
        bad = "was made for another version of the map (its size or content differ)";
    else if (sig[0] != want[0] || sig[1] != want[1])   /* tables are stored in the host's order */
        bad = __builtin_bswap64(want[0]) == sig[0] && __builtin_bswap64(want[1]) == sig[1]
                  ? "was written on a machine of the other byte order"
                  : "was made for another version of the map (its size or content differ)";
    for (uint32_t r = 0; r < nrec && !bad; r++) {
        StoredHead hd;
        at = r + 1;
        if (fread(&hd, sizeof hd, 1, f) != 1) {
            bad = "is cut short";
            break;
        }
        if (hd.kind > ENVMAP_GLOSSY || hd.level >= ENVMAP_LEVELS || hd.channel > 64 ||
            hd.w < 1 || hd.h < 1 || hd.w > 4096 || hd.h > 4096 || hd.nch < 1 || hd.nch > 4) {
            bad = "is of impossible size";
            break;
        }
        long off = ftell(f), n = (long)hd.w * (long)hd.h * (long)hd.nch;
        long end = off + n * (long)sizeof(float) + (long)sizeof(uint64_t);
        if (off < 0 || end > size || fseek(f, end, SEEK_SET) != 0) {
            bad = "is cut short";
            break;
        }
        if (find_convolved(ts, name, (int)hd.channel, (int)hd.kind, (int)hd.level))
            continue;
        Convolved *c = push_convolved(ts, name, (int)hd.channel, (int)hd.kind, (int)hd.level);
        c->stored = 1;
        c->head = hd;
        c->offset = off;
        c->index = (int)r + 1, c->count = (int)nrec;
    }
    fclose(f);
    if (bad && at)
        snprintf(msg, sizeof msg, "%.300s: stored table %u of %u %s: %s convolved at its first "
                 "lookup instead", path, (unsigned)at, (unsigned)nrec, bad,
                 at > 1 ? "it and the tables after it are" : "the map is");
    else if (bad)
        snprintf(msg, sizeof msg, "%.300s %s: the map is convolved at its first lookup instead",
                 path, bad);
    if (bad)
        tex_warn(ts, msg);
    sl_free(path);
}

/* Stored table c read from its file (conv_lock held): 0, or -1 with a
 * warning when it is cut short, is not what its hash says or holds a
 * value that is no light (then it is convolved instead). */
static int stored_read(TexSystem *ts, Convolved *c)
{
    const StoredHead *hd = &c->head;
    char *path = stored_path(c->name);
    size_t n = (size_t)hd->w * (size_t)hd->h * (size_t)hd->nch;
    Envmap *e = sl_calloc(1, sizeof *e);
    e->kind = (EnvmapKind)hd->kind;
    e->w = (int)hd->w, e->h = (int)hd->h, e->nch = (int)hd->nch;
    memcpy(e->pole, hd->pole, sizeof hd->pole);
    e->px = sl_malloc(n * sizeof(float));
    const char *bad = NULL;
    uint64_t hash;
    FILE *f = fopen(path, "rb");
    if (!f || fseek(f, c->offset, SEEK_SET) != 0 || fread(e->px, sizeof(float), n, f) != n ||
        fread(&hash, sizeof hash, 1, f) != 1)
        bad = "is cut short";
    else if (hash_bytes(hash_bytes(HASH_SEED, hd, sizeof *hd), e->px, n * sizeof(float)) != hash)
        bad = "is damaged (its hash differs)";
    for (size_t i = 0; i < n + 8 && !bad; i++) {
        float v = i < n ? e->px[i] : hd->pole[(i - n) / 4][(i - n) % 4];
        if (!(v >= 0.0f && v < INFINITY))
            bad = "holds a value that is not a light";
    }
    if (f)
        fclose(f);
    if (bad) {
        char msg[700];
        snprintf(msg, sizeof msg, "%.300s: stored table %d of %d %s: it is convolved at its "
                 "first lookup instead", path, c->index, c->count, bad);
        tex_warn(ts, msg);
        envmap_free(e);
        c->kind = -3;
        c->stored = 0;
    } else {
        c->map = e;
        c->stored = 2;
        atomic_fetch_add(&ts->n_stored, 1);
    }
    sl_free(path);
    return bad ? -1 : 0;
}

/* The texels of the batch's map and channel as read to be convolved
 * (conv_lock held): read once, kept for every lobe made of them. */
static Convolved *map_texels(TexThread *tt, TexMap *m, const VmTexBatch *b)
{
    TexSystem *ts = tt->sys;
    Convolved *c = find_convolved(ts, b->name, b->channel, -1, 0);
    if (c)
        return c;
    float res[2];
    int nch = m->nchan - b->channel, w = 0, h = 0, filtered = 0;
    nch = nch > 3 ? 3 : nch;
    char why[320] = "";
    float *px = NULL;
    if (ts->fn.info(ts->ts, tt->pt, m->handle, "resolution", res, 2) != 2 || !(res[0] >= 1) ||
        !(res[1] >= 1) || nch < 1) {
        snprintf(why, sizeof why, "the map's resolution or channels are unknown");
    } else {
        w = (int)res[0], h = (int)res[1], filtered = w > CONV_READ_W || h > CONV_READ_H;
        w = w > CONV_READ_W ? CONV_READ_W : w;
        h = h > CONV_READ_H ? CONV_READ_H : h;
        px = read_latlong(tt, m, b->channel, nch, w, h, filtered, why, sizeof why);
    }
    c = push_convolved(ts, b->name, b->channel, -1, 0);
    c->px = px, c->w = w, c->h = h, c->nch = nch;
    if (!px)
        snprintf(c->err, sizeof c->err, "%.200s: %.110s", b->name, why);
    return c;
}

/* The batch's map convolved with lobe `kind` (at blur level `level`), or
 * NULL with the reason in err: made at the first lookup that asks (every
 * thread asking for a convolved map meanwhile waits), found in the
 * system's list after. The list's entries move as it grows; the maps
 * they point to do not. */
static const Envmap *convolved(TexThread *tt, TexMap *m, const VmTexBatch *b, EnvmapKind kind,
                               int level, char *err, size_t errlen)
{
    TexSystem *ts = tt->sys;
    pthread_mutex_lock(&ts->conv_lock);
    Convolved *cv = find_convolved(ts, b->name, b->channel, (int)kind, level);
    if (!cv) {
        stored_load(ts, b->name);
        cv = find_convolved(ts, b->name, b->channel, (int)kind, level);
    }
    if (cv && cv->stored == 1 && stored_read(ts, cv) < 0)
        cv = NULL;
    if (!cv) {
        const Convolved *src = map_texels(tt, m, b);
        float *px = src->px;
        int w = src->w, h = src->h, nch = src->nch;
        char why[320];
        snprintf(why, sizeof why, "%s", src->err);
        float width = kind == ENVMAP_BLUR     ? 2.0f * (float)M_PI * envmap_level(kind, level)
                      : kind == ENVMAP_GLOSSY ? envmap_level(kind, level)
                                              : 0.0f;
        Envmap *e = px ? envmap_build(kind, width, px, w, h, nch) : NULL;
        if (px)
            atomic_fetch_add(&ts->n_convolved, 1);
        cv = push_convolved(ts, b->name, b->channel, (int)kind, level);
        cv->map = e;
        if (!px)
            snprintf(cv->err, sizeof cv->err, "%s", why);
        else if (!e)
            snprintf(cv->err, sizeof cv->err, "%s: cannot be convolved", b->name);
    }
    const Envmap *e = cv->map;
    if (!e)
        snprintf(err, errlen, "%s", cv->err);
    pthread_mutex_unlock(&ts->conv_lock);
    return e;
}

/* Write the tables of map `name` in the system's list (those of channel 0
 * made so far) to the file beside it, through a temporary file renamed
 * into place. */
static int stored_write(TexSystem *ts, const char *name, char *err, size_t errlen)
{
    uint64_t sig[2];
    if (map_signature(name, sig) < 0) {
        snprintf(err, errlen, "%s: cannot be read back: %s", name, strerror(errno));
        return -1;
    }
    char *path = stored_path(name);
    size_t tn = strlen(path) + 8;
    char *tmp = sl_malloc(tn);
    snprintf(tmp, tn, "%s.part", path);
    FILE *f = fopen(tmp, "wb");
    int rc = f ? 0 : -1;
    uint32_t nrec = 0;
    for (int i = 0; i < ts->convs.len; i++) {
        const Convolved *c = &ts->convs.data[i];
        nrec += c->kind >= 0 && c->map && !strcmp(c->name, name);
    }
    if (f && (fwrite(TEX_STORED_MAGIC, 1, 8, f) != 8 || fwrite(&nrec, sizeof nrec, 1, f) != 1 ||
              fwrite(sig, sizeof sig, 1, f) != 1))
        rc = -1;
    for (int i = 0; i < ts->convs.len && rc == 0; i++) {
        const Convolved *c = &ts->convs.data[i];
        if (c->kind < 0 || !c->map || strcmp(c->name, name))
            continue;
        const Envmap *e = c->map;
        StoredHead hd;
        memset(&hd, 0, sizeof hd);
        hd.kind = (uint32_t)c->kind, hd.level = (uint32_t)c->level;
        hd.channel = (uint32_t)c->channel;
        hd.w = (uint32_t)e->w, hd.h = (uint32_t)e->h, hd.nch = (uint32_t)e->nch;
        memcpy(hd.pole, e->pole, sizeof hd.pole);
        size_t n = (size_t)e->w * (size_t)e->h * (size_t)e->nch;
        uint64_t hash = hash_bytes(hash_bytes(HASH_SEED, &hd, sizeof hd), e->px, n * sizeof(float));
        if (fwrite(&hd, sizeof hd, 1, f) != 1 || fwrite(e->px, sizeof(float), n, f) != n ||
            fwrite(&hash, sizeof hash, 1, f) != 1)
            rc = -1;
    }
    if (f && fclose(f) != 0)
        rc = -1;
    if (rc == 0 && rename(tmp, path) != 0)
        rc = -1;
    if (rc < 0) {
        snprintf(err, errlen, "%s: cannot be written: %s", path, strerror(errno));
        unlink(tmp);
    }
    sl_free(tmp);
    sl_free(path);
    return rc;
}

int tex_make_stored(TexSystem *ts, const char *name, unsigned what, char *err, size_t errlen)
{
    char *path = stored_path(name);
    int gone = unlink(path) == 0 || errno == ENOENT;
    sl_free(path);
    if (!gone) {
        snprintf(err, errlen, "%s%s: cannot be replaced: %s", name, TEX_STORED_SUFFIX,
                 strerror(errno));
        return -1;
    }
    if (!what)
        return 0;
    ts->no_stored = 1;
    TexThread *tt = tex_thread_new(ts);
    TexMap *m = tex_map(tt, name, err, errlen);
    int rc = m && m->handle && map_channels(tt, m) > 0 ? 0 : -1;
    if (m && !m->handle)
        snprintf(err, errlen, "%s", m->err);
    VmTexBatch b;
    memset(&b, 0, sizeof b);
    b.name = name;
    static const struct {
        unsigned bit;
        EnvmapKind kind;
    } wanted[] = {
        {TEX_STORE_IRRADIANCE, ENVMAP_IRRADIANCE},
        {TEX_STORE_GLOSSY, ENVMAP_GLOSSY},
        {TEX_STORE_BLUR, ENVMAP_BLUR},
    };
    for (size_t k = 0; k < sizeof wanted / sizeof wanted[0] && rc == 0; k++) {
        /* every level a lookup can reach: up to the one above the widest
         * lobe's */
        float f;
        int levels = wanted[k].kind == ENVMAP_IRRADIANCE
                         ? 1
                         : envmap_bracket(wanted[k].kind, 1.0f, &f) + 2;
        for (int lv = 0; lv < levels && rc == 0 && (what & wanted[k].bit); lv++)
            if (!convolved(tt, m, &b, wanted[k].kind, lv, err, errlen))
                rc = -1;
    }
    if (rc == 0)
        rc = stored_write(ts, name, err, errlen);
    tex_thread_free(tt);
    ts->no_stored = 0;
    return rc;
}

/* An environment lookup of a convolved map: one bilinear lookup of its
 * table per lane; channels past the map's take the fill value. */
static int tex_convolved(TexThread *tt, TexMap *m, const VmTexBatch *b, float *const out[3],
                         char *err, size_t errlen)
{
    const Envmap *e = convolved(tt, m, b, ENVMAP_IRRADIANCE, 0, err, errlen);
    if (!e) {
        fill_lanes(b, out);
        return -1;
    }
    for (int i = 0; i < b->n; i++) {
        if (!b->mask[i])
            continue;
        float d[3] = {b->dir[0][i], b->dir[1][i], b->dir[2][i]}, v[4];
        envmap_lookup(e, d, v);
        for (int k = 0; k < b->nchannels; k++)
            out[k][i] = k < e->nch ? v[k] : b->fill;
    }
    return 0;
}

/* The blur of lane i (the mean of its sblur and tblur) or its glossy
 * roughness, within [0, 1]. */
static float lane_width(const VmTexBatch *b, EnvmapKind kind, int i)
{
    float v;
    if (kind == ENVMAP_GLOSSY) {
        v = b->roughness && isfinite(b->roughness[i]) ? b->roughness[i] : 0.0f;
    } else {
        float s = b->sblur && isfinite(b->sblur[i]) ? b->sblur[i] : 0.0f;
        float t = b->tblur && isfinite(b->tblur[i]) ? b->tblur[i] : 0.0f;
        v = 0.5f * ((s > 0.0f ? s : 0.0f) + (t > 0.0f ? t : 0.0f));
    }
    return v > 1.0f ? 1.0f : v > 0.0f ? v : 0.0f;
}

static int tex_plain(TexThread *tt, TexMap *m, const VmTexBatch *b, const unsigned char *mask,
                     float *const out[3], char *err, size_t errlen);

/* A blurred or glossy environment lookup: the map convolved with the
 * lobe of the lane's blur (envmap.h: 360 degrees x blur across, the blur
 * a fraction of the map's width as in PRMan, 1 the whole map) or
 * roughness, between the two nearest of its levels in proportion; below
 * the first level, between the unblurred lookup and that level. The
 * result changes continuously with the blur or roughness and the
 * direction. */
static int tex_lobed(TexThread *tt, TexMap *m, const VmTexBatch *b, EnvmapKind kind,
                     float *const out[3], char *err, size_t errlen)
{
    const Envmap *lv[ENVMAP_LEVELS] = {0};
    unsigned char *low = sl_calloc((size_t)b->n, 1);
    int nlow = 0;
    for (int i = 0; i < b->n; i++)
        if (b->mask[i] && lane_width(b, kind, i) < ENVMAP_LEVEL_MIN)
            low[i] = 1, nlow++;
    int rc = 0;
    if (nlow)
        rc = tex_plain(tt, m, b, low, out, err, errlen);
    for (int i = 0; i < b->n && rc == 0; i++) {
        if (!b->mask[i])
            continue;
        float bl = lane_width(b, kind, i), f, v0[4], v1[4];
        if (!(bl > 0.0f))
            continue;
        int k = envmap_bracket(kind, bl, &f);
        for (int j = 0; j < (low[i] ? 1 : 2) && rc == 0; j++)
            if (!lv[k + j] && !(lv[k + j] = convolved(tt, m, b, kind, k + j, err, errlen)))
                rc = -1;
        if (rc)
            break;
        float d[3] = {b->dir[0][i], b->dir[1][i], b->dir[2][i]};
        envmap_lookup(lv[k], d, v0);
        if (low[i]) {
            f = bl / ENVMAP_LEVEL_MIN;
            for (int c = 0; c < b->nchannels; c++)
                out[c][i] += f * ((c < lv[k]->nch ? v0[c] : b->fill) - out[c][i]);
            continue;
        }
        envmap_lookup(lv[k + 1], d, v1);
        for (int c = 0; c < b->nchannels; c++)
            out[c][i] = c < lv[k]->nch ? v0[c] + f * (v1[c] - v0[c]) : b->fill;
    }
    sl_free(low);
    if (rc < 0)
        fill_lanes(b, out);
    return rc;
}

int tex_lookup(TexThread *tt, const VmTexBatch *b, float *const out[3], char *err, size_t errlen)
{
    TexMap *m = tex_map(tt, b->name ? b->name : "", err, errlen);
    if (m && !m->handle)
        snprintf(err, errlen, "%s", m->err);
    if (!m || !m->handle) {
        fill_lanes(b, out);
        return -1;
    }
    int nchan = map_channels(tt, m);
    if (b->channel < 0 || (nchan > 0 && b->channel >= nchan)) {
        snprintf(err, errlen, "channel %d asked, but the map's channels are 0..%d", b->channel,
                 nchan - 1);
        fill_lanes(b, out);
        return -1;
    }
    if (b->kind == VM_TEX_SHADOW)
        return tex_shadow(tt, m, b, out, err, errlen);
    if (b->kind == VM_TEX_ENVIRONMENT && b->lobe == VM_TEX_LOBE_IRRADIANCE)
        return tex_convolved(tt, m, b, out, err, errlen);
    if (b->kind == VM_TEX_ENVIRONMENT && b->lobe == VM_TEX_LOBE_GLOSSY)
        return tex_lobed(tt, m, b, ENVMAP_GLOSSY, out, err, errlen);
    if (b->kind == VM_TEX_ENVIRONMENT && (b->sblur || b->tblur))
        return tex_lobed(tt, m, b, ENVMAP_BLUR, out, err, errlen);
    return tex_plain(tt, m, b, b->mask, out, err, errlen);
}

/* The lanes of mask looked up through OIIO's filtered lookup: a texture
 * with its blur, an environment unblurred (tex_lobed blurs it). */
static int tex_plain(TexThread *tt, TexMap *m, const VmTexBatch *b, const unsigned char *mask,
                     float *const out[3], char *err, size_t errlen)
{
    OiioLookup q;
    memset(&q, 0, sizeof q);
    q.kind = b->kind == VM_TEX_ENVIRONMENT ? OIIO_LOOKUP_ENVIRONMENT : OIIO_LOOKUP_TEXTURE;
    q.n = b->n;
    q.mask = mask;
    q.firstchannel = b->channel;
    q.nchannels = b->nchannels;
    int nc = b->kind == VM_TEX_ENVIRONMENT ? 3 : 2;
    for (int k = 0; k < nc; k++) {
        q.coord[k] = b->kind == VM_TEX_ENVIRONMENT ? b->dir[k] : b->st[k];
        q.dx[k] = b->dx[k];
        q.dy[k] = b->dy[k];
    }
    if (b->kind == VM_TEX_TEXTURE) {
        q.sblur = b->sblur;
        q.tblur = b->tblur;
    }
    q.fill = b->fill;
    q.interp = interp_of(b->filter);
    for (int k = 0; k < b->nchannels && k < 3; k++)
        q.out[k] = out[k];
    TexSystem *ts = tt->sys;
    char why[320] = "";
    if (ts->fn.lookup(ts->ts, tt->pt, m->handle, &q, why, sizeof why) < 0) {
        char failure[400];
        snprintf(failure, sizeof failure, "%s: %s", b->name, why);
        tex_note(ts, b->name, failure, err, errlen);
        fill_lanes(b, out);
        return -1;
    }
    return 0;
}

int tex_info(TexThread *tt, const char *name, const char *data, float *vals, int max)
{
    char err[320];
    TexMap *m = tex_map(tt, name ? name : "", err, sizeof err);
    if (!m || !m->handle || !data)
        return -1;
    TexSystem *ts = tt->sys;
    const char *key = !strcmp(data, "viewingmatrix")      ? "worldtocamera"
                      : !strcmp(data, "projectionmatrix") ? "worldtoscreen"
                                                          : data;
    if (!strcmp(key, "worldtocamera") || !strcmp(key, "worldtoscreen")) {
        float mat[16];
        if (max < 16 || ts->fn.info(ts->ts, tt->pt, m->handle, key, mat, 16) != 16)
            return -1;
        memcpy(vals, mat, sizeof mat);
        return 16;
    }
    if (strcmp(key, "resolution") && strcmp(key, "channels") && strcmp(key, "type"))
        return -1;
    return ts->fn.info(ts->ts, tt->pt, m->handle, key, vals, max);
}

/* ---- making textures --------------------------------------------------- */

int tex_make_texture(TexSystem *ts, int mode, const char *in, const char *out,
                     const char *filter, const char *swrap, const char *twrap, char *err,
                     size_t errlen)
{
    if (tex_load(ts) < 0) {
        snprintf(err, errlen, "%s: %s", in, ts->why);
        return -1;
    }
    return ts->fn.make_texture(mode, in, out, filter, swrap, twrap, err, errlen);
}

int tex_write_image(TexSystem *ts, const char *path, int w, int h, int nchannels,
                    const float *pixels, const char *const *chnames, const float *worldtocamera,
                    const float *worldtoscreen, char *err, size_t errlen)
{
    if (tex_load(ts) < 0) {
        snprintf(err, errlen, "%s: %s", path, ts->why);
        return -1;
    }
    return ts->fn.write_image(path, w, h, NULL, nchannels, pixels, chnames, worldtocamera, worldtoscreen,
                              NULL, NULL, err, errlen);
}

/* ---- cube faces -------------------------------------------------------- */

const float tex_cube_rotate[6][4] = {
    {-90, 0, 1, 0}, {90, 0, 1, 0}, {90, 1, 0, 0}, {-90, 1, 0, 0}, {0, 0, 1, 0}, {180, 0, 1, 0},
};

typedef struct {
    int w, h, nch;
    float *px;
    Mat4 view;
} CubeFace;

/* Bilinear, clamped at the edges, of channel c at pixel coordinates
 * (x, y) (centres at +0.5). */
static float cube_sample(const CubeFace *f, float x, float y, int c)
{
    x -= 0.5f, y -= 0.5f;
    float fx = floorf(x), fy = floorf(y), ax = x - fx, ay = y - fy;
    int x0 = (int)fx, y0 = (int)fy, x1 = x0 + 1, y1 = y0 + 1;
    x0 = x0 < 0 ? 0 : x0 >= f->w ? f->w - 1 : x0;
    x1 = x1 < 0 ? 0 : x1 >= f->w ? f->w - 1 : x1;
    y0 = y0 < 0 ? 0 : y0 >= f->h ? f->h - 1 : y0;
    y1 = y1 < 0 ? 0 : y1 >= f->h ? f->h - 1 : y1;
#define CUBE_PX(xx, yy) f->px[((size_t)(yy) * (size_t)f->w + (size_t)(xx)) * (size_t)f->nch + (size_t)c]
    float top = CUBE_PX(x0, y0) + ax * (CUBE_PX(x1, y0) - CUBE_PX(x0, y0));
    float bot = CUBE_PX(x0, y1) + ax * (CUBE_PX(x1, y1) - CUBE_PX(x0, y1));
#undef CUBE_PX
    return top + ay * (bot - top);
}

int tex_make_cube_latlong(TexSystem *ts, const char *const faces[6], const char *out, float fov,
                          const char *filter, char *err, size_t errlen)
{
    if (tex_load(ts) < 0) {
        snprintf(err, errlen, "%s: %s", faces[0], ts->why);
        return -1;
    }
    if (!(fov > 0 && fov < 180)) {
        snprintf(err, errlen, "%s: field of view %g must lie in (0, 180)", out, (double)fov);
        return -1;
    }
    CubeFace f[6];
    memset(f, 0, sizeof f);
    int rc = -1, nch = 4, size = 1;
    for (int i = 0; i < 6; i++) {
        float *p = NULL;
        if (ts->fn.read_image(faces[i], &f[i].w, &f[i].h, &f[i].nch, &p, err, errlen) < 0)
            goto done;
        size_t n = (size_t)f[i].w * (size_t)f[i].h * (size_t)f[i].nch;
        f[i].px = sl_malloc(n * sizeof(float));
        memcpy(f[i].px, p, n * sizeof(float));
        ts->fn.free_image(p);
        nch = f[i].nch < nch ? f[i].nch : nch;
        size = f[i].w > size ? f[i].w : size;
        f[i].view = mat4_rotate(tex_cube_rotate[i][0], tex_cube_rotate[i][1], tex_cube_rotate[i][2],
                                tex_cube_rotate[i][3]);
    }
    /* a lat-long map of 4 texels a face texel around, 2 from pole to pole */
    int W = 4 * size, H = 2 * size;
    if (W > 16384)
        W = 16384, H = 8192;
    float tan_half = tanf(fov * (float)(M_PI / 360.0));
    float *ll = sl_malloc((size_t)W * (size_t)H * (size_t)nch * sizeof(float));
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            float phi = 2.0f * (float)M_PI * ((float)i + 0.5f) / (float)W - (float)M_PI;
            float th = (float)M_PI * ((float)j + 0.5f) / (float)H;
            float d[3] = {sinf(th) * cosf(phi), sinf(th) * sinf(phi), cosf(th)}, c[3], best[3] = {0};
            int bf = 0;
            for (int k = 0; k < 6; k++) {
                mat4_vector(&f[k].view, d, c);
                if (k == 0 || c[2] > best[2])
                    bf = k, memcpy(best, c, sizeof c);
            }
            float sx = (best[0] / best[2] / tan_half + 1.0f) * 0.5f;
            float sy = (1.0f - best[1] / best[2] / tan_half) * 0.5f;
            float *o = ll + ((size_t)j * (size_t)W + (size_t)i) * (size_t)nch;
            for (int ch = 0; ch < nch; ch++)
                o[ch] = cube_sample(&f[bf], sx * (float)f[bf].w, sy * (float)f[bf].h, ch);
        }
    size_t on = strlen(out) + 16;
    char *tmp = sl_malloc(on);
    snprintf(tmp, on, "%s.faces.tif", out);
    rc = ts->fn.write_image(tmp, W, H, NULL, nch, ll, NULL, NULL, NULL, "tiff", NULL, err, errlen);
    sl_free(ll);
    if (rc == 0)
        rc = ts->fn.make_texture(OIIO_MAKE_LATLONG, tmp, out, filter, NULL, NULL, err, errlen);
    unlink(tmp);
    sl_free(tmp);
done:
    for (int i = 0; i < 6; i++)
        sl_free(f[i].px);
    return rc;
}
