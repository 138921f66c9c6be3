/* envmap.c: lat-long environment maps convolved with a lobe (envmap.h).
 *
 * Made in two steps. The map is first reduced to cells: each cell keeps
 * the light of its texels times their solid angles and the light-weighted
 * mean of their directions, so the cells are point lights that carry the
 * map's whole energy and a sun keeps its direction. Then every direction
 * of a lat-long table sums the lobe over the cells. Irradiance (the
 * clamped cosine) sums over all CELLS_W x CELLS_H cells for a TABLE_W x
 * TABLE_H table, cells outside and the table's directions inside, over
 * structure-of-arrays slabs with no reduction, so the compiler vectorises
 * it: 8192 x 32768 terms take ~0.2 s once per map. A blur or glossy lobe
 * is narrower: its table and cells are sized from its width, and each
 * direction gathers only the cells its lobe reaches, normalised by the
 * lobe's sum over them. A lookup is a bilinear interpolation of the
 * table, wrapping in s, clamped in t and going to the pole's own value
 * within half a row of it. */
#include <math.h>
#include <string.h>
#include "envmap.h"
#include "../base/base.h"

enum { CELLS_W = 256, CELLS_H = 128, TABLE_W = 128, TABLE_H = 64, LOBE_TABLE_H = 512, LOBE_CELLS_H = 512 };

void envmap_direction(double s, double t, double d[3])
{
    double phi = 2 * M_PI * s - M_PI, theta = M_PI * t;
    d[0] = sin(theta) * cos(phi);
    d[1] = sin(theta) * sin(phi);
    d[2] = cos(theta);
}

void envmap_st(const float d[3], float *s, float *t)
{
    float l = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(l > 0.0f) || !isfinite(l)) {
        *s = 0.0f, *t = 0.0f;
        return;
    }
    float z = d[2] / l;
    z = z > 1.0f ? 1.0f : z < -1.0f ? -1.0f : z;
    float a = atan2f(d[1], d[0]) * (float)(0.5 / M_PI) + 0.5f;
    *s = a < 0.0f ? a + 1.0f : a >= 1.0f ? a - 1.0f : a;
    *t = acosf(z) * (float)(1.0 / M_PI);
}

/* The solid angle of a texel of row y of an h-row lat-long map, w wide. */
static double texel_solid_angle(int y, int w, int h)
{
    return (cos(M_PI * y / h) - cos(M_PI * (y + 1) / h)) * 2 * M_PI / w;
}

typedef struct {
    int n;             /* cells kept */
    int cw, ch;        /* the grid of cells (all kept: cell (x, y) is y cw + x) */
    float *dir[3];     /* each cell's mean direction, unit */
    float *pow[4];     /* its light times its solid angle, per channel */
    float *area;       /* its solid angle */
} Cells;

static void cells_free(Cells *c)
{
    for (int k = 0; k < 3; k++)
        sl_free(c->dir[k]);
    for (int k = 0; k < 4; k++)
        sl_free(c->pow[k]);
    sl_free(c->area);
}

/* The map reduced to at most maxw x maxh cells; `all` keeps every cell
 * in grid order (a dark one at the centre of its solid angle), else only
 * those with light. A map of fewer texels than cells is first cut into
 * as many pieces of its texels (each keeping its texel's light), so that
 * a coarse map's texel still spreads its light over its solid angle. */
static void reduce(const float *L, int w, int h, int nch, int maxw, int maxh, int all, Cells *out)
{
    int fx = (maxw + w - 1) / w, fy = (maxh + h - 1) / h;
    int sw = w * fx, sh = h * fy;
    int cw = sw < maxw ? sw : maxw, ch = sh < maxh ? sh : maxh;
    size_t nc = (size_t)cw * (size_t)ch;
    /* per cell: light times solid angle of 4 channels, the light-weighted
     * and the plain direction sums, the solid angle */
    enum { A = 11 };
    double *acc = sl_calloc(nc * A, sizeof *acc);
    for (int y = 0; y < sh; y++) {
        double dw = texel_solid_angle(y, sw, sh);
        int cy = (int)((long long)y * ch / sh);
        for (int x = 0; x < sw; x++) {
            int cx = (int)((long long)x * cw / sw);
            double *a = acc + A * ((size_t)cy * (size_t)cw + (size_t)cx), d[3], lum = 0;
            envmap_direction((x + 0.5) / sw, (y + 0.5) / sh, d);
            const float *px = L + ((size_t)(y / fy) * (size_t)w + (size_t)(x / fx)) * (size_t)nch;
            for (int c = 0; c < nch; c++) {
                double v = isfinite(px[c]) && px[c] > 0 ? px[c] : 0.0;
                a[c] += v * dw;
                lum += v;
            }
            for (int k = 0; k < 3; k++) {
                a[4 + k] += lum * dw * d[k];
                a[7 + k] += dw * d[k];
            }
            a[10] += dw;
        }
    }
    memset(out, 0, sizeof *out);
    out->cw = cw, out->ch = ch;
    for (int k = 0; k < 3; k++)
        out->dir[k] = sl_malloc(nc * sizeof(float));
    for (int k = 0; k < 4; k++)
        out->pow[k] = sl_calloc(nc, sizeof(float));
    out->area = sl_malloc(nc * sizeof(float));
    for (size_t i = 0; i < nc; i++) {
        const double *a = acc + A * i;
        double any = 0;
        for (int c = 0; c < nch; c++)
            any += a[c];
        double l = sqrt(a[4] * a[4] + a[5] * a[5] + a[6] * a[6]);
        const double *dv = a + 4;
        if (!(any > 0) || !(l > 0)) {
            if (!all)
                continue;
            dv = a + 7;
            l = sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
        }
        int j = out->n++;
        for (int k = 0; k < 3; k++)
            out->dir[k][j] = (float)(l > 0 ? dv[k] / l : k == 2);
        for (int c = 0; c < nch; c++)
            out->pow[c][j] = (float)a[c];
        out->area[j] = (float)a[10];
    }
    sl_free(acc);
}

/* E(n) / pi over the cells for the table's directions, channel-planar
 * (planes holds 4 planes of tw x th), and for the two poles. */
static void convolve_irradiance(const Cells *cl, int nch, int tw, int th, float *planes,
                                float pole[2][4])
{
    size_t n = (size_t)tw * (size_t)th;
    float *nx = sl_malloc(n * sizeof(float)), *ny = sl_malloc(n * sizeof(float));
    float *nz = sl_malloc(n * sizeof(float));
    for (int y = 0; y < th; y++)
        for (int x = 0; x < tw; x++) {
            double d[3];
            envmap_direction((x + 0.5) / tw, (y + 0.5) / th, d);
            size_t i = (size_t)y * (size_t)tw + (size_t)x;
            nx[i] = (float)d[0], ny[i] = (float)d[1], nz[i] = (float)d[2];
        }
    memset(planes, 0, n * 4 * sizeof(float));
    float *restrict o0 = planes, *restrict o1 = planes + n;
    float *restrict o2 = planes + 2 * n, *restrict o3 = planes + 3 * n;
    for (int k = 0; k < cl->n; k++) {
        float dx = cl->dir[0][k], dy = cl->dir[1][k], dz = cl->dir[2][k], p[4] = {0, 0, 0, 0};
        for (int c = 0; c < nch; c++)
            p[c] = cl->pow[c][k] * (float)(1.0 / M_PI);
        /* n . d <= cos(theta_n - theta_d): only rows within 90 degrees of
         * the cell's colatitude see it */
        double td = acos(dz > 1 ? 1 : dz < -1 ? -1 : dz) * th / M_PI;
        int r0 = (int)floor(td - th / 2.0 - 1), r1 = (int)ceil(td + th / 2.0 + 1);
        r0 = r0 < 0 ? 0 : r0;
        r1 = r1 > th ? th : r1;
        size_t i0 = (size_t)r0 * (size_t)tw, i1 = (size_t)r1 * (size_t)tw;
        /* three channels at once (a grey map adds zeros), a fourth apart */
        for (size_t i = i0; i < i1; i++) {
            float cs = nx[i] * dx + ny[i] * dy + nz[i] * dz;
            cs = cs > 0.0f ? cs : 0.0f;
            o0[i] += cs * p[0];
            o1[i] += cs * p[1];
            o2[i] += cs * p[2];
        }
        if (nch == 4)
            for (size_t i = i0; i < i1; i++) {
                float cs = nx[i] * dx + ny[i] * dy + nz[i] * dz;
                o3[i] += (cs > 0.0f ? cs : 0.0f) * p[3];
            }
    }
    sl_free(nx);
    sl_free(ny);
    sl_free(nz);
    for (int c = 0; c < 4; c++) {
        double up = 0, down = 0;
        for (int k = 0; k < cl->n && c < nch; k++) {
            double dz = cl->dir[2][k], p = cl->pow[c][k] / M_PI;
            up += dz > 0 ? dz * p : 0;
            down += dz < 0 ? -dz * p : 0;
        }
        pole[0][c] = (float)up, pole[1][c] = (float)down;
    }
}

/* A lobe about a direction, of the angle a from it through c = cos a:
 * a blur's (1 - u)^2 for u = (1 - cos a) / (1 - cos r) below 1, r its
 * radius, which falls to 0 with zero slope at r, so the blurred map
 * changes smoothly as the direction moves and as cells enter and leave
 * the lobe; or a glossy reflection's Phong lobe c^n over the hemisphere,
 * cut where it falls below 1e-3 of its peak (r). */
typedef struct {
    int phong;
    double r, cr, inv;   /* the radius, its cosine, 1 / (1 - cos r) */
    float n;
} Lobe;

static double lobe_at(const Lobe *l, double c)
{
    if (c <= l->cr)
        return 0;
    if (l->phong)
        return l->n > 0 ? expf(l->n * logf((float)c)) : 1;
    double u = (1 - c) * l->inv;
    return (1 - u) * (1 - u);
}

static Lobe blur_lobe(double r)
{
    Lobe l = {0, r, cos(r), 1 / (1 - cos(r)), 0};
    return l;
}

/* The Phong exponent as wide as a Beckmann distribution of roughness m,
 * 2 / m^2 - 2 (Walter et al. 2007), and the lobe cut at 1e-3 of its peak
 * (what lies beyond is below 0.1% of its integral). */
static Lobe glossy_lobe(double m)
{
    double n = 2 / (m * m) - 2;
    n = n > 0 ? n : 0;
    double r = n > 0 ? acos(exp(log(1e-3) / n)) : M_PI / 2;
    r = r < M_PI / 2 ? r : M_PI / 2;
    Lobe l = {1, r, cos(r), 0, (float)n};
    return l;
}

/* The lobe about n averaged over the cells (grid order), into
 * out[0..nch-1]: the sum of lobe x light over the sum of lobe x solid
 * angle, so a constant map stays constant. Only the cell rows and
 * columns the lobe can reach are visited, a cell to spare on each side
 * for the cells' mean directions. */
static void gather(const Cells *cl, int nch, const Lobe *lobe, const double n[3], float *out)
{
    double r = lobe->r, th = acos(n[2] > 1 ? 1 : n[2] < -1 ? -1 : n[2]);
    double ph = atan2(n[1], n[0]) + M_PI, drow = M_PI / cl->ch, dcol = 2 * M_PI / cl->cw;
    int j0 = (int)floor((th - r) / drow) - 1, j1 = (int)ceil((th + r) / drow) + 1;
    j0 = j0 < 0 ? 0 : j0;
    j1 = j1 > cl->ch - 1 ? cl->ch - 1 : j1;
    /* the half-width in longitude of a cap of radius r about colatitude th */
    double half = M_PI;
    if (th - r - drow > 0 && th + r + drow < M_PI) {
        double sr = sin(r) / sin(th);
        half = sr < 1 ? asin(sr) : M_PI;
    }
    int ncol = half >= M_PI ? cl->cw : 2 * (int)ceil(half / dcol) + 5;
    ncol = ncol > cl->cw ? cl->cw : ncol;
    int c0 = ncol == cl->cw ? 0 : (int)floor((ph - half) / dcol) - 1;
    double acc[4] = {0, 0, 0, 0}, norm = 0;
    for (int j = j0; j <= j1; j++)
        for (int q = 0; q < ncol; q++) {
            int i = ((c0 + q) % cl->cw + cl->cw) % cl->cw;
            size_t k = (size_t)j * (size_t)cl->cw + (size_t)i;
            double c = n[0] * cl->dir[0][k] + n[1] * cl->dir[1][k] + n[2] * cl->dir[2][k];
            double wgt = lobe_at(lobe, c);
            if (wgt <= 0)
                continue;
            for (int ch = 0; ch < nch; ch++)
                acc[ch] += wgt * cl->pow[ch][k];
            norm += wgt * cl->area[k];
        }
    if (!(norm > 0)) {
        /* a lobe narrower than the cells: the cell n lies in */
        int j = (int)(th / drow), i = (int)((ph < 0 ? ph + 2 * M_PI : ph) / dcol);
        j = j < 0 ? 0 : j >= cl->ch ? cl->ch - 1 : j;
        i = i < 0 ? 0 : i >= cl->cw ? cl->cw - 1 : i;
        size_t k = (size_t)j * (size_t)cl->cw + (size_t)i;
        for (int ch = 0; ch < nch; ch++)
            acc[ch] = cl->pow[ch][k];
        norm = cl->area[k];
    }
    for (int ch = 0; ch < nch; ch++)
        out[ch] = (float)(acc[ch] / norm);
}

/* The map convolved with a lobe on a th-row table over cells of ch rows
 * (within the table's and the cells' limits, neither finer than half the
 * map's texels: finer ones only cost). */
static Envmap *build_lobe(EnvmapKind kind, const Lobe *lobe, const float *L, int w, int h, int nch,
                          int th, int ch)
{
    int chmax = 2 * h < LOBE_CELLS_H ? 2 * h : LOBE_CELLS_H;
    int thmax = 2 * h < LOBE_TABLE_H ? 2 * h : LOBE_TABLE_H;
    th = th > thmax ? thmax : th;
    th = th < 32 ? 32 : th;
    ch = ch > chmax ? chmax : ch;
    ch = ch < 32 ? 32 : ch;
    Cells cl;
    reduce(L, w, h, nch, 2 * ch, ch, 1, &cl);
    Envmap *e = sl_calloc(1, sizeof *e);
    e->kind = kind;
    e->w = 2 * th, e->h = th, e->nch = nch;
    e->px = sl_malloc((size_t)e->w * (size_t)e->h * (size_t)nch * sizeof(float));
    for (int y = 0; y < e->h; y++)
        for (int x = 0; x < e->w; x++) {
            double d[3];
            envmap_direction((x + 0.5) / e->w, (y + 0.5) / e->h, d);
            gather(&cl, nch, lobe, d, e->px + ((size_t)y * (size_t)e->w + (size_t)x) * (size_t)nch);
        }
    for (int p = 0; p < 2; p++) {
        double d[3] = {0, 0, p ? -1 : 1};
        gather(&cl, nch, lobe, d, e->pole[p]);
    }
    cells_free(&cl);
    return e;
}

Envmap *envmap_build(EnvmapKind kind, float width, const float *L, int w, int h, int nch)
{
    if (!L || w < 1 || h < 1 || w > 65536 || h > 65536 || nch < 1 || nch > 4)
        return NULL;
    if (kind == ENVMAP_BLUR) {
        /* a table of spacing r/6 (bilinear interpolation of the lobe's
         * peak then loses at most ~2%) over cells of about r/4 (the lobe
         * spans 8 cells across) */
        if (!(width > 0 && width < 7))
            return NULL;
        Lobe l = blur_lobe(width < 2 * M_PI ? width / 2 : M_PI);
        return build_lobe(kind, &l, L, w, h, nch, (int)ceil(6 * M_PI / l.r), (int)ceil(4 * M_PI / l.r));
    }
    if (kind == ENVMAP_GLOSSY) {
        /* spacing and cells a third of the lobe's half-width, the angle
         * where it falls to half its peak */
        if (!(width > 0 && width <= 1))
            return NULL;
        Lobe l = glossy_lobe(width);
        double half = l.n > 0 ? acos(exp(log(0.5) / l.n)) : M_PI / 3;
        return build_lobe(kind, &l, L, w, h, nch, (int)ceil(3 * M_PI / half), (int)ceil(3 * M_PI / half));
    }
    Cells cl;
    reduce(L, w, h, nch, CELLS_W, CELLS_H, 0, &cl);
    Envmap *e = sl_calloc(1, sizeof *e);
    e->kind = kind;
    e->w = TABLE_W, e->h = TABLE_H, e->nch = nch;
    size_t n = (size_t)e->w * (size_t)e->h;
    float *planes = sl_malloc(n * 4 * sizeof(float));
    convolve_irradiance(&cl, nch, e->w, e->h, planes, e->pole);
    e->px = sl_malloc(n * (size_t)nch * sizeof(float));
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < nch; c++)
            e->px[i * (size_t)nch + (size_t)c] = planes[(size_t)c * n + i];
    sl_free(planes);
    cells_free(&cl);
    return e;
}

/* A glossy lobe's normalised peak, n + 1 = 2 / m^2 - 1, at the first
 * level (m = ENVMAP_LEVEL_MIN) */
#define GLOSSY_PEAK0 (2.0 / (ENVMAP_LEVEL_MIN * ENVMAP_LEVEL_MIN) - 1)

/* Where v lies among the levels, as a real index. */
static double level_index(EnvmapKind kind, double v)
{
    if (kind == ENVMAP_GLOSSY)
        return 2 * log2(GLOSSY_PEAK0 / (2 / (v * v) - 1));
    return 4 * log2(v / ENVMAP_LEVEL_MIN);
}

float envmap_level(EnvmapKind kind, int k)
{
    double v;
    if (kind == ENVMAP_GLOSSY) {
        double peak = GLOSSY_PEAK0 * pow(2, -0.5 * k);
        v = sqrt(2 / ((peak > 1 ? peak : 1) + 1));
    } else {
        v = ENVMAP_LEVEL_MIN * pow(2, 0.25 * k);
    }
    return v < 1 ? (float)v : 1.0f;
}

/* The solid angle a lobe spreads over, up to a constant factor: a
 * blur's 1 - cos(pi b), a Phong lobe's 2 pi / (n + 1). */
static double lobe_spread(EnvmapKind kind, double v)
{
    if (kind == ENVMAP_GLOSSY)
        return v * v / (2 - v * v);
    return 1 - cos(M_PI * v);
}

int envmap_bracket(EnvmapKind kind, float v, float *f)
{
    if (!(v > ENVMAP_LEVEL_MIN)) {
        *f = 0.0f;
        return 0;
    }
    double x = level_index(kind, v > 1 ? 1 : v);
    int k = (int)floor(x);
    k = k < 0 ? 0 : k > ENVMAP_LEVELS - 2 ? ENVMAP_LEVELS - 2 : k;
    /* in proportion to the lobes' solid angles: the blend spreads as far
     * as the lobe asked */
    double a = lobe_spread(kind, v), a0 = lobe_spread(kind, envmap_level(kind, k));
    double a1 = lobe_spread(kind, envmap_level(kind, k + 1));
    double t = a1 > a0 ? (a - a0) / (a1 - a0) : 1;
    *f = t < 0 ? 0.0f : t > 1 ? 1.0f : (float)t;
    return k;
}

void envmap_free(Envmap *e)
{
    if (!e)
        return;
    sl_free(e->px);
    sl_free(e);
}

void envmap_lookup(const Envmap *e, const float d[3], float *out)
{
    float s, t;
    envmap_st(d, &s, &t);
    float x = s * (float)e->w - 0.5f, y = t * (float)e->h - 0.5f;
    float fx = floorf(x), fy = floorf(y), ax = x - fx, ay = y - fy;
    int x0 = (int)fx, y0 = (int)fy, x1 = x0 + 1, y1 = y0 + 1;
    x0 = (x0 % e->w + e->w) % e->w;
    x1 = (x1 % e->w + e->w) % e->w;
    /* within half a row of a pole: from the last row to the pole's value */
    const float *pole = NULL;
    float ap = 0.0f;
    if (y0 < 0)
        y0 = 0, pole = e->pole[0], ap = 1.0f - 2.0f * (t * (float)e->h);
    if (y1 > e->h - 1)
        y1 = e->h - 1, pole = e->pole[1], ap = 1.0f - 2.0f * ((1.0f - t) * (float)e->h), y0 = y1;
    ap = ap < 0.0f ? 0.0f : ap > 1.0f ? 1.0f : ap;
    const float *r0 = e->px + (size_t)y0 * (size_t)e->w * (size_t)e->nch;
    const float *r1 = e->px + (size_t)y1 * (size_t)e->w * (size_t)e->nch;
    for (int c = 0; c < e->nch; c++) {
        float top = r0[x0 * e->nch + c] + ax * (r0[x1 * e->nch + c] - r0[x0 * e->nch + c]);
        float bot = r1[x0 * e->nch + c] + ax * (r1[x1 * e->nch + c] - r1[x0 * e->nch + c]);
        float v = top + ay * (bot - top);
        out[c] = pole ? v + ap * (pole[c] - v) : v;
    }
}
