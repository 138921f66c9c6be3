/* reportcalc.c: the numbers of `make report` (tools/report.sh), computed
 * from EXR images so that every figure of the report comes from the run:
 *
 *   reportcalc rmse A B [C0 C1]
 *       the root-mean-square difference of channels C0..C1 (default 0..0)
 *       over every pixel of two images of one size
 *   reportcalc latlong-rmse A B
 *       the same over channels 0-2 of two lat-long images, each row
 *       weighted by its solid angle (so every direction counts alike),
 *       and the relative error: that RMS over the RMS of B
 *   reportcalc latlong-max A B
 *       the largest relative error of A against B over the directions of
 *       two lat-long images: |A - B| / B, both the mean of channels 0-2
 *   reportcalc irradiance ENV W H OUT
 *       the diffuse light of the lat-long map ENV (RISpec layout: z up,
 *       s the longitude from +x towards +y, t = 0 the zenith) arriving at
 *       a surface of normal n, E(n) / pi = 1/pi sum over every texel j of
 *       L_j max(0, n . w_j) dOmega_j (dOmega_j the texel's exact solid
 *       angle), for n at the texel centres of a W x H lat-long image,
 *       written as the float EXR OUT: a constant map gives that constant
 *   reportcalc glossy ENV M W H OUT
 *       the light of ENV averaged over the glossy lobe of roughness M
 *       about each direction (the texel centres of a W x H lat-long
 *       image), as environment(map, R, "glossy", M) defines it: sum
 *       over every texel j of L_j K(R . w_j) dOmega_j over the sum of
 *       K(R . w_j) dOmega_j, K(c) = c^n for c > 0, n = 2 / M^2 - 2
 *   reportcalc errimage A B SCALE OUT
 *       |A - B| averaged over channels 0-2, times SCALE, as a grey EXR
 *
 * Exit 0, or 1 with a message naming the file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../render/display.h"
#include "../base/base.h"

typedef struct {
    int w, h, n;
    float *px;
} Img;

static int load(const char *path, Img *im)
{
    char err[512];
    if (display_read_exr(path, &im->w, &im->h, &im->n, &im->px, err, sizeof err) != 0) {
        fprintf(stderr, "reportcalc: %s\n", err);
        return -1;
    }
    return 0;
}

static int load_pair(const char *a, const char *b, Img *ia, Img *ib)
{
    if (load(a, ia) < 0)
        return -1;
    if (load(b, ib) < 0) {
        sl_free(ia->px);
        return -1;
    }
    if (ia->w != ib->w || ia->h != ib->h) {
        fprintf(stderr, "reportcalc: %s is %dx%d, %s %dx%d\n", a, ia->w, ia->h, b, ib->w, ib->h);
        sl_free(ia->px);
        sl_free(ib->px);
        return -1;
    }
    return 0;
}

static float chan(const Img *im, size_t i, int c)
{
    return im->px[i * (size_t)im->n + (size_t)(c < im->n ? c : im->n - 1)];
}

static int cmd_rmse(int argc, char **argv)
{
    Img a, b;
    if (argc < 2 || load_pair(argv[0], argv[1], &a, &b) < 0)
        return 1;
    int c0 = argc > 2 ? atoi(argv[2]) : 0, c1 = argc > 3 ? atoi(argv[3]) : c0;
    double sum = 0;
    size_t n = (size_t)a.w * a.h, k = 0;
    for (size_t i = 0; i < n; i++)
        for (int c = c0; c <= c1; c++, k++) {
            double d = (double)chan(&a, i, c) - chan(&b, i, c);
            sum += d * d;
        }
    printf("%.6g\n", sqrt(sum / (double)k));
    sl_free(a.px);
    sl_free(b.px);
    return 0;
}

/* the solid angle of the texels of row y of an h-row lat-long map, w wide */
static double row_solid_angle(int y, int w, int h)
{
    double t0 = M_PI * y / h, t1 = M_PI * (y + 1) / h;
    return (cos(t0) - cos(t1)) * 2 * M_PI / w;
}

static int cmd_latlong_rmse(int argc, char **argv)
{
    Img a, b;
    if (argc < 2 || load_pair(argv[0], argv[1], &a, &b) < 0)
        return 1;
    double sum = 0, ref = 0, wsum = 0;
    for (int y = 0; y < a.h; y++) {
        double dw = row_solid_angle(y, a.w, a.h);
        for (int x = 0; x < a.w; x++) {
            size_t i = (size_t)y * a.w + x;
            for (int c = 0; c < 3; c++) {
                double d = (double)chan(&a, i, c) - chan(&b, i, c), r = chan(&b, i, c);
                sum += dw * d * d;
                ref += dw * r * r;
                wsum += dw;
            }
        }
    }
    printf("%.6g %.6g\n", sqrt(sum / wsum), sqrt(sum / ref));
    sl_free(a.px);
    sl_free(b.px);
    return 0;
}

static int cmd_latlong_max(int argc, char **argv)
{
    Img a, b;
    if (argc < 2 || load_pair(argv[0], argv[1], &a, &b) < 0)
        return 1;
    double worst = 0;
    for (size_t i = 0; i < (size_t)a.w * a.h; i++) {
        double d = 0, r = 0;
        for (int c = 0; c < 3; c++) {
            d += (double)chan(&a, i, c) - chan(&b, i, c);
            r += chan(&b, i, c);
        }
        double e = r > 0 ? fabs(d) / r : d != 0 ? INFINITY : 0;
        worst = e > worst ? e : worst;
    }
    printf("%.6g\n", worst);
    sl_free(a.px);
    sl_free(b.px);
    return 0;
}

static void direction(double s, double t, double d[3])
{
    double phi = 2 * M_PI * s, theta = M_PI * t;
    d[0] = sin(theta) * cos(phi);
    d[1] = sin(theta) * sin(phi);
    d[2] = cos(theta);
}

static int write_exr(const char *path, int w, int h, int n, const float *px)
{
    char err[512];
    if (display_write_exr(path, w, h, n, px, 0, 1, err, sizeof err) != 0) {
        fprintf(stderr, "reportcalc: %s\n", err);
        return -1;
    }
    return 0;
}

static int cmd_irradiance(int argc, char **argv)
{
    Img e;
    if (argc < 4 || load(argv[0], &e) < 0)
        return 1;
    int w = atoi(argv[1]), h = atoi(argv[2]);
    if (w < 1 || h < 1 || w > 4096 || h > 4096) {
        fprintf(stderr, "reportcalc: irradiance: bad size %s x %s\n", argv[1], argv[2]);
        sl_free(e.px);
        return 1;
    }
    /* every texel of the map as a direction, its light times its solid angle */
    size_t ne = (size_t)e.w * e.h;
    double *dir = sl_malloc(ne * 3 * sizeof *dir), *lw = sl_malloc(ne * 3 * sizeof *lw);
    for (int y = 0; y < e.h; y++) {
        double dw = row_solid_angle(y, e.w, e.h);
        for (int x = 0; x < e.w; x++) {
            size_t j = (size_t)y * e.w + x;
            direction((x + 0.5) / e.w, (y + 0.5) / e.h, dir + 3 * j);
            for (int c = 0; c < 3; c++)
                lw[3 * j + c] = chan(&e, j, c) * dw;
        }
    }
    float *out = sl_malloc((size_t)w * h * 3 * sizeof *out);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double n[3], acc[3] = {0, 0, 0};
            direction((x + 0.5) / w, (y + 0.5) / h, n);
            for (size_t j = 0; j < ne; j++) {
                double c = n[0] * dir[3 * j] + n[1] * dir[3 * j + 1] + n[2] * dir[3 * j + 2];
                if (c > 0)
                    for (int k = 0; k < 3; k++)
                        acc[k] += c * lw[3 * j + k];
            }
            for (int k = 0; k < 3; k++)
                out[((size_t)y * w + x) * 3 + k] = (float)(acc[k] / M_PI);
        }
    int rc = write_exr(argv[3], w, h, 3, out) < 0;
    sl_free(out);
    sl_free(dir);
    sl_free(lw);
    sl_free(e.px);
    return rc;
}

static int cmd_glossy(int argc, char **argv)
{
    Img e;
    if (argc < 5 || load(argv[0], &e) < 0)
        return 1;
    double m = atof(argv[1]);
    int w = atoi(argv[2]), h = atoi(argv[3]);
    if (!(m > 0 && m <= 1) || w < 1 || h < 1 || w > 4096 || h > 4096) {
        fprintf(stderr, "reportcalc: glossy: bad roughness %s or size %s x %s\n", argv[1], argv[2], argv[3]);
        sl_free(e.px);
        return 1;
    }
    double n = 2 / (m * m) - 2;
    size_t ne = (size_t)e.w * e.h;
    double *dir = sl_malloc(ne * 3 * sizeof *dir), *dw = sl_malloc(ne * sizeof *dw);
    for (int y = 0; y < e.h; y++)
        for (int x = 0; x < e.w; x++) {
            size_t j = (size_t)y * e.w + x;
            direction((x + 0.5) / e.w, (y + 0.5) / e.h, dir + 3 * j);
            dw[j] = row_solid_angle(y, e.w, e.h);
        }
    float *out = sl_malloc((size_t)w * h * 3 * sizeof *out);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double r[3], acc[3] = {0, 0, 0}, norm = 0;
            direction((x + 0.5) / w, (y + 0.5) / h, r);
            for (size_t j = 0; j < ne; j++) {
                double c = r[0] * dir[3 * j] + r[1] * dir[3 * j + 1] + r[2] * dir[3 * j + 2];
                if (c <= 0)
                    continue;
                double k = (n > 0 ? pow(c, n) : 1) * dw[j];
                for (int ch = 0; ch < 3; ch++)
                    acc[ch] += k * chan(&e, j, ch);
                norm += k;
            }
            for (int ch = 0; ch < 3; ch++)
                out[((size_t)y * w + x) * 3 + ch] = (float)(norm > 0 ? acc[ch] / norm : 0);
        }
    int rc = write_exr(argv[4], w, h, 3, out) < 0;
    sl_free(out);
    sl_free(dir);
    sl_free(dw);
    sl_free(e.px);
    return rc;
}

static int cmd_errimage(int argc, char **argv)
{
    Img a, b;
    if (argc < 4 || load_pair(argv[0], argv[1], &a, &b) < 0)
        return 1;
    double scale = atof(argv[2]);
    size_t n = (size_t)a.w * a.h;
    float *out = sl_malloc(n * 3 * sizeof *out);
    for (size_t i = 0; i < n; i++) {
        double d = 0;
        for (int c = 0; c < 3; c++)
            d += fabs((double)chan(&a, i, c) - chan(&b, i, c)) / 3;
        for (int c = 0; c < 3; c++)
            out[3 * i + c] = (float)(d * scale);
    }
    int rc = write_exr(argv[3], a.w, a.h, 3, out) < 0;
    sl_free(out);
    sl_free(a.px);
    sl_free(b.px);
    return rc;
}

int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        int (*fn)(int, char **);
    } cmds[] = {{"rmse", cmd_rmse}, {"latlong-rmse", cmd_latlong_rmse},
                {"latlong-max", cmd_latlong_max},
                {"irradiance", cmd_irradiance}, {"glossy", cmd_glossy},
                {"errimage", cmd_errimage}};
    for (size_t i = 0; argc > 1 && i < sizeof cmds / sizeof cmds[0]; i++)
        if (strcmp(argv[1], cmds[i].name) == 0)
            return cmds[i].fn(argc - 2, argv + 2);
    fprintf(stderr, "usage: reportcalc rmse A B [C0 C1] | latlong-rmse A B | latlong-max A B"
                    " | irradiance ENV W H OUT | glossy ENV M W H OUT"
                    " | errimage A B SCALE OUT\n");
    return 2;
}
