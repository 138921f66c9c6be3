/* scene.c: the Scene's lifetime and the 4x4 matrix helpers.
 *
 * Matrices follow the RenderMan Interface: row-major, applied to row vectors
 * (p' = p * M), so mat4_mul(a, b) is "a, then b". Inversion runs
 * Gauss-Jordan elimination with partial pivoting in double precision. The
 * scene owns its strings, attributes and primitives' side data in one arena,
 * and the shaders and instances it loaded, which scene_free releases. */
#include <math.h>
#include <string.h>
#include "scene.h"
#include "frames.h"
#include "prim.h"
#include "subdiv.h"

Mat4 mat4_identity(void)
{
    Mat4 m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 4; i++)
        m.m[i][i] = 1.0f;
    return m;
}

Mat4 mat4_mul(Mat4 a, Mat4 b)
{
    Mat4 r;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += (double)a.m[i][k] * b.m[k][j];
            r.m[i][j] = (float)s;
        }
    return r;
}

Mat4 mat4_translate(float x, float y, float z)
{
    Mat4 m = mat4_identity();
    m.m[3][0] = x;
    m.m[3][1] = y;
    m.m[3][2] = z;
    return m;
}

Mat4 mat4_scale(float x, float y, float z)
{
    Mat4 m = mat4_identity();
    m.m[0][0] = x;
    m.m[1][1] = y;
    m.m[2][2] = z;
    return m;
}

/* The rotation by `degrees` about the axis (x, y, z) through the origin:
 * Rotate 90 0 0 1 takes the x axis to the y axis. A zero axis gives the
 * identity. */
Mat4 mat4_rotate(float degrees, float x, float y, float z)
{
    Mat4 m = mat4_identity();
    double len = sqrt((double)x * x + (double)y * y + (double)z * z);
    if (!(len > 0.0) || !isfinite(len))
        return m;
    double a[3] = {x / len, y / len, z / len};
    double th = degrees * (M_PI / 180.0);
    double c = cos(th), s = sin(th), t = 1.0 - c;
    /* Column-vector rotation R = cI + t aa^T + s [a]x; the row-vector form is
     * its transpose. */
    double r[3][3] = {
        {c + t * a[0] * a[0], t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1]},
        {t * a[1] * a[0] + s * a[2], c + t * a[1] * a[1], t * a[1] * a[2] - s * a[0]},
        {t * a[2] * a[0] - s * a[1], t * a[2] * a[1] + s * a[0], c + t * a[2] * a[2]},
    };
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m.m[i][j] = (float)r[j][i];
    return m;
}

/* The inverse of an affine matrix (row vectors: last column 0 0 0 1):
 * the 3 x 3 part by its cofactors, singular only when its determinant is
 * negligible against the product of its rows' lengths (so a uniform scale
 * of 1e-12 or 1e12 is as regular as 1), and the translation carried back
 * through it (so no translation, however far, makes a matrix singular). */
static int mat4_invert_affine(const Mat4 *m, Mat4 *out)
{
    double a[3][3], c[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a[i][j] = m->m[i][j];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            c[j][i] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];   /* adjugate */
        }
    double det = a[0][0] * c[0][0] + a[0][1] * c[1][0] + a[0][2] * c[2][0];
    double rows = 1.0;
    for (int i = 0; i < 3; i++)
        rows *= sqrt(a[i][0] * a[i][0] + a[i][1] * a[i][1] + a[i][2] * a[i][2]);
    if (!(rows > 0.0) || !isfinite(rows) || !isfinite(det) || !(fabs(det) > 1e-9 * rows))
        return -1;
    double inv[3][3], t[3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            inv[i][j] = c[i][j] / det;
    for (int j = 0; j < 3; j++) {
        t[j] = 0.0;
        for (int k = 0; k < 3; k++)
            t[j] -= (double)m->m[3][k] * inv[k][j];
        if (!isfinite(t[j]))
            return -1;
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            out->m[i][j] = (float)inv[i][j];
        out->m[i][3] = 0.0f;
    }
    for (int j = 0; j < 3; j++)
        out->m[3][j] = (float)t[j];
    out->m[3][3] = 1.0f;
    return 0;
}

/* Other matrices (projections) by Gauss-Jordan with partial pivoting on
 * rows scaled to a largest element of 1, so the singularity test does not
 * depend on the scale of any one row (a translation's, say). */
int mat4_invert(Mat4 m, Mat4 *out)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (!isfinite(m.m[i][j]))
                return -1;
    if (m.m[0][3] == 0.0f && m.m[1][3] == 0.0f && m.m[2][3] == 0.0f && m.m[3][3] == 1.0f)
        return mat4_invert_affine(&m, out);
    double a[4][8], rs[4];
    for (int i = 0; i < 4; i++) {
        rs[i] = 0.0;
        for (int j = 0; j < 4; j++)
            rs[i] = fmax(rs[i], fabs((double)m.m[i][j]));
        if (!(rs[i] > 0.0))
            return -1;
        for (int j = 0; j < 4; j++) {
            a[i][j] = m.m[i][j] / rs[i];
            a[i][j + 4] = i == j ? 1.0 : 0.0;
        }
    }
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        if (!(fabs(a[piv][col]) > 1e-12))
            return -1;
        if (piv != col)
            for (int j = 0; j < 8; j++) {
                double tmp = a[col][j];
                a[col][j] = a[piv][j];
                a[piv][j] = tmp;
            }
        double inv = 1.0 / a[col][col];
        for (int j = 0; j < 8; j++)
            a[col][j] *= inv;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0.0)
                continue;
            double f = a[r][col];
            for (int j = 0; j < 8; j++)
                a[r][j] -= f * a[col][j];
        }
    }
    /* (D m)^-1 = m^-1 D^-1: column j of the result divided by row j's scale */
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = a[i][j + 4] / rs[j];
            if (!isfinite(v))
                return -1;
            out->m[i][j] = (float)v;
        }
    return 0;
}

void mat4_point(const Mat4 *m, const float p[3], float out[3])
{
    double r[4];
    for (int j = 0; j < 4; j++)
        r[j] = (double)p[0] * m->m[0][j] + (double)p[1] * m->m[1][j] +
               (double)p[2] * m->m[2][j] + m->m[3][j];
    /* w is 1 exactly under an affine transform, where r * (1 / 1) is r:
     * the division is skipped, not its result */
    if (r[3] == 1.0) {
        for (int j = 0; j < 3; j++)
            out[j] = (float)r[j];
        return;
    }
    double w = r[3] != 0.0 ? 1.0 / r[3] : 1.0;
    for (int j = 0; j < 3; j++)
        out[j] = (float)(r[j] * w);
}

void mat4_vector(const Mat4 *m, const float v[3], float out[3])
{
    float r[3];
    for (int j = 0; j < 3; j++)
        r[j] = v[0] * m->m[0][j] + v[1] * m->m[1][j] + v[2] * m->m[2][j];
    memcpy(out, r, sizeof r);
}

void mat4_normal(const Mat4 *inverse, const float n[3], float out[3])
{
    float r[3];
    for (int j = 0; j < 3; j++)
        r[j] = n[0] * inverse->m[j][0] + n[1] * inverse->m[j][1] + n[2] * inverse->m[j][2];
    memcpy(out, r, sizeof r);
}

void scene_init(Scene *s)
{
    memset(s, 0, sizeof *s);
    Options *o = &s->opt;
    o->xres = 640;
    o->yres = 480;
    o->pixel_aspect = 1.0f;
    o->projection = PROJ_ORTHOGRAPHIC;
    o->fov = 90.0f;
    o->near_clip = 1e-10f;
    o->far_clip = 1e30f;
    o->xsamples = o->ysamples = 2;
    o->filter = FILTER_GAUSSIAN;
    o->filter_width[0] = o->filter_width[1] = 2.0f;
    o->bucket_size = 32;
    o->threads = 0;
    o->trace_maxdepth = 4;
    o->world_to_camera = mat4_identity();
    o->exposure[0] = o->exposure[1] = 1.0f;
    o->crop[0] = o->crop[2] = 0.0f;
    o->crop[1] = o->crop[3] = 1.0f;
}

static int crop_clamp(double v, int n)
{
    return v < 0 ? 0 : v > n - 1 ? n - 1 : (int)v;
}

void options_crop_rect(const Options *o, int rect[4])
{
    int w = o->xres > 0 ? o->xres : 1, h = o->yres > 0 ? o->yres : 1;
    rect[0] = crop_clamp(ceil((double)w * o->crop[0]), w);
    rect[2] = crop_clamp(ceil((double)w * o->crop[1] - 1.0), w);
    rect[1] = crop_clamp(ceil((double)h * o->crop[2]), h);
    rect[3] = crop_clamp(ceil((double)h * o->crop[3] - 1.0), h);
    int tile[4];
    if (o->ntiles > 0 &&
        frames_tile_rect(rect, o->bucket_size, o->tile, o->ntiles, tile) == 0)
        memcpy(rect, tile, sizeof tile);
}

void scene_free(Scene *s)
{
    for (int i = 0; i < s->instances.len; i++)
        vm_instance_free(s->instances.data[i]);
    for (int i = 0; i < s->shaders.len; i++)
        vm_shader_free(s->shaders.data[i]);
    SL_BUF_FREE(s->instances);
    SL_BUF_FREE(s->spaces);
    for (int i = 0; i < s->subdivs.len; i++)
        subdiv_mesh_free(s->subdivs.data[i]);
    SL_BUF_FREE(s->subdivs);
    for (int i = 0; i < s->lights.len; i++) {
        SL_BUF_FREE(s->lights.data[i].area_prims);
        sl_free(s->lights.data[i].sample_P);
        sl_free(s->lights.data[i].sample_N);
        sl_free(s->lights.data[i].sample_w);
    }
    SL_BUF_FREE(s->lights);
    SL_BUF_FREE(s->shaders);
    SL_BUF_FREE(s->prims);
    SL_BUF_FREE(s->attrs);
    SL_BUF_FREE(s->opt.displays);
    SL_BUF_FREE(s->opt.aovs);
    sl_arena_free(&s->arena);
    memset(s, 0, sizeof *s);
}

/* The camera-space area element |dP/du x dP/dv| of p at (u, v). */
static float area_element(const Prim *p, float u, float v)
{
    PrimPoint pt;
    prim_eval(p, u, v, &pt);
    float du[3], dv[3];
    mat4_vector(&p->obj_to_camera, pt.dPdu, du);
    mat4_vector(&p->obj_to_camera, pt.dPdv, dv);
    float cx = du[1] * dv[2] - du[2] * dv[1], cy = du[2] * dv[0] - du[0] * dv[2];
    float cz = du[0] * dv[1] - du[1] * dv[0];
    float a = sqrtf(cx * cx + cy * cy + cz * cz);
    return isfinite(a) ? a : 0.0f;
}

/* Two jitters in [0, 1) for sample k of light li, the same on every run. */
static void sample_jitter(int li, int k, float *ju, float *jv)
{
    uint32_t h = 0x9e3779b9u * (uint32_t)(k + 1) ^ 0x85ebca6bu * (uint32_t)(li + 1);
    h ^= h >> 15, h *= 0x2c1b3c6du, h ^= h >> 12, h *= 0x297a2d39u, h ^= h >> 15;
    *ju = (float)(h & 0xffff) / 65536.0f;
    *jv = (float)(h >> 16) / 65536.0f;
}

/* Sample k of a light at (u, v) of p: its camera-space point and unit
 * normal (turned as the primitive's orientation says). */
static void put_sample(Light *l, int k, const Prim *p, float u, float v)
{
    PrimPoint pt;
    prim_eval(p, u, v, &pt);
    mat4_point(&p->obj_to_camera, pt.P, l->sample_P + 3 * k);
    float nn[3];
    mat4_normal(&p->camera_to_obj, pt.N, nn);
    float len = sqrtf(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (p->attr && p->attr->orientation_inside)
        len = -len;
    for (int c = 0; c < 3; c++)
        l->sample_N[3 * k + c] = len != 0 && isfinite(len) ? nn[c] / len : 0.0f;
}

/* At most this many samples per light: every sample is a light of its own
 * on every grid, with slabs of its own in the light cache. */
#define AREA_MAX_SAMPLES 1024

void scene_sample_area_lights(Scene *s)
{
    for (int li = 0; li < s->lights.len; li++) {
        Light *l = &s->lights.data[li];
        if (!l->area)
            continue;
        sl_free(l->sample_P);
        sl_free(l->sample_N);
        sl_free(l->sample_w);
        l->sample_P = l->sample_N = l->sample_w = NULL;
        int np = l->area_prims.len, want = l->nsamples, n, side = 1;
        if (np == 0 || want <= 0) {
            l->nsamples = 0;
            continue;
        }
        /* Few primitives: a jittered side x side grid of (u, v) cells on
         * each, side the least that gives the samples asked for (within
         * the cap). Many: the samples pick primitives by area. */
        int by_cells = np <= want;
        if (by_cells) {
            while (side * side * np < want)
                side++;
            while (side > 1 && side * side * np > AREA_MAX_SAMPLES)
                side--;
            n = side * side * np;
        } else {
            n = want;
        }
        l->nsamples = n;
        l->sample_P = sl_malloc((size_t)n * 3 * sizeof(float));
        l->sample_N = sl_malloc((size_t)n * 3 * sizeof(float));
        l->sample_w = sl_malloc((size_t)n * sizeof(float));
        double total = 0;
        if (by_cells) {
            int cells = side * side;
            for (int k = 0; k < n; k++) {
                const Prim *p = &s->prims.data[l->area_prims.data[k / cells]];
                int cu = k % cells % side, cv = k % cells / side;
                float ju, jv;
                sample_jitter(li, k, &ju, &jv);
                put_sample(l, k, p, ((float)cu + ju) / (float)side, ((float)cv + jv) / (float)side);
                /* the sample's weight is its cell's area, taken at the
                 * cell's centre so that jitter does not make it noisy:
                 * equal (u, v) cells need not be equal on the surface (a
                 * disk's centre, a sphere's poles) */
                l->sample_w[k] = area_element(p, ((float)cu + 0.5f) / (float)side,
                                              ((float)cv + 0.5f) / (float)side);
                total += l->sample_w[k];
            }
        } else {
            /* each primitive's area (midpoint rule on 2 x 2 cells), then
             * sample k takes the primitive where (k + jitter) / n falls on
             * their running sum: a primitive is chosen as often as its
             * share of the area, and each sample weighs its area element
             * over its primitive's area */
            double *cdf = sl_malloc((size_t)np * sizeof *cdf), sum = 0;
            for (int i = 0; i < np; i++) {
                const Prim *p = &s->prims.data[l->area_prims.data[i]];
                double a = 0;
                for (int c = 0; c < 4; c++)
                    a += 0.25 * area_element(p, 0.25f + 0.5f * (float)(c & 1),
                                             0.25f + 0.5f * (float)(c >> 1));
                sum += a;
                cdf[i] = sum;
            }
            /* (position on the running sum, v) is a Hammersley set
             * (van der Corput in v), shifted once per light: the samples
             * stay stratified across primitives too small to hold one */
            float shift_u, shift_v;
            sample_jitter(li, -1, &shift_u, &shift_v);
            for (int k = 0, i = 0; k < n; k++) {
                uint32_t bits = (uint32_t)k;
                bits = (bits << 16) | (bits >> 16);
                bits = ((bits & 0x00ff00ffu) << 8) | ((bits & 0xff00ff00u) >> 8);
                bits = ((bits & 0x0f0f0f0fu) << 4) | ((bits & 0xf0f0f0f0u) >> 4);
                bits = ((bits & 0x33333333u) << 2) | ((bits & 0xccccccccu) >> 2);
                bits = ((bits & 0x55555555u) << 1) | ((bits & 0xaaaaaaaau) >> 1);
                float v = (float)bits * 0x1p-32f + shift_v;
                v -= v >= 1.0f ? 1.0f : 0.0f;
                double at = ((double)k + shift_u) / (double)n * sum;
                while (i < np - 1 && cdf[i] <= at)
                    i++;
                const Prim *p = &s->prims.data[l->area_prims.data[i]];
                double lo = i ? cdf[i - 1] : 0.0, ai = cdf[i] - lo;
                float u = ai > 0 ? (float)((at - lo) / ai) : 0.5f;
                u = u < 0.0f ? 0.0f : u > 1.0f ? 1.0f : u;
                put_sample(l, k, p, u, v);
                l->sample_w[k] = ai > 0 ? (float)(area_element(p, u, v) / ai) : 0.0f;
                total += l->sample_w[k];
            }
            sl_free(cdf);
        }
        for (int k = 0; k < n; k++)
            l->sample_w[k] = total > 0 ? (float)(l->sample_w[k] / total) : 1.0f / (float)n;
    }
}
