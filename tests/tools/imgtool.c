/* imgtool.c: image checks for the tests, on EXR files (read through
 * render/display.c, no OIIO).
 *
 *   imgtool stats FILE [x0 y0 x1 y1]
 *       prints "min MIN max MAX mean MEAN nonfinite N mean_r R mean_g G
 *       mean_b B mean_a A" over RGB of the pixels in the half-open rectangle
 *       [x0,x1) x [y0,y1) (default: the whole image); mean_a is the mean
 *       of the fourth channel (1 for an image without one: opaque)
 *   imgtool pixel FILE X Y
 *       prints the channels of pixel (X, Y), row 0 at the top
 *   imgtool diff TEST REF --rms T --max M [--diffimage OUT.exr]
 *       RMS and largest absolute difference over RGBA; fails (exit 1) when
 *       RMS > T or the largest difference > M, or sizes differ. When it
 *       fails on images of one size, --diffimage writes |TEST - REF| per
 *       channel to OUT.exr (float) and prints "difference image: OUT.exr"
 *   imgtool aosphere FILE r h sw samples
 *       the ambient-occlusion accuracy check: FILE is an orthographic top
 *       view of the ground plane y = 0 over the screen window [-sw, sw]^2 with
 *       a sphere of radius r centred at height h above the origin (invisible
 *       to the camera). The closed form accessibility of a ground point at
 *       distance d from the centre is 1 - r^2 h / d^3. Each pixel must lie
 *       within 5 sigma of it, sigma = sqrt(p (1 - p) / samples) the standard
 *       deviation of one shading point's estimate; the mean error over the
 *       image must lie within 4 sigma_mean, sigma_mean = rms(sigma) /
 *       sqrt(pixels) (pixels ~ independent shading points at ShadingRate 1).
 *       With --scale k the sphere takes k of the light of the rays that
 *       meet it (a partly transparent sphere): the occlusion is k r^2 h / d^3.
 *       With --rms B the check is instead the RMS error over the image at
 *       most B and the mean error within B / 2 (an interpolating cache,
 *       whose pixels are not independent estimates).
 *
 *   imgtool diskarea FILE R h sw tol
 *       the area-light check: FILE is the same top view of the ground lit
 *       only by a Lambertian disk light of radius R facing down from height
 *       h above the origin, whose samples average to its mean over the
 *       disk (arealight.sl, intensity 1). The closed form is the form
 *       factor from a ground point at distance rho from the axis to the
 *       disk, F = (1 - (h^2 + rho^2 - R^2) / sqrt((h^2 + rho^2 + R^2)^2 -
 *       4 R^2 rho^2)) / 2, divided by the disk's area over pi: E = F / R^2.
 *       Every pixel where E > 0.01 must be within tol of it relatively,
 *       and the mean relative error within tol / 4.
 *
 *   imgtool cracks FILE margin
 *       the no-cracks check of a closed surface against an empty
 *       background: every pixel further than `margin` pixels (in x or y)
 *       from any pixel of alpha 0 and from the image's edge lies inside the
 *       silhouette and must have alpha 1; prints how many such pixels there
 *       are and how many of them do not (it fails when any does not, or
 *       when there are none)
 *
 * FILE may be a .png or .tif (read through the OIIO bridge, values in [0, 1]).
 * Every command prints one "PASS name" or "FAIL name" line when given
 * --name NAME (the test protocol of tests/run.sh), and its figures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../render/display.h"
#include "../../base/base.h"

typedef struct {
    int w, h, nchan;
    float *px;
} Image;

static int load(const char *path, Image *im)
{
    char err[512];
    const char *dot = strrchr(path, '.');
    if (dot && (strcmp(dot, ".png") == 0 || strcmp(dot, ".tif") == 0)) {
        /* PNG/TIFF through the OIIO bridge, as floats in [0, 1] */
        DisplayCtx d;
        display_init(&d, stderr);
        int rc = display_read_image(&d, path, &im->w, &im->h, &im->nchan, &im->px, err, sizeof err);
        display_close(&d);
        if (rc != 0)
            fprintf(stderr, "imgtool: %s\n", err);
        return rc;
    }
    if (display_read_exr(path, &im->w, &im->h, &im->nchan, &im->px, err, sizeof err) != 0) {
        fprintf(stderr, "imgtool: %s\n", err);
        return -1;
    }
    return 0;
}

static const char *test_name = NULL;

static int verdict(int ok)
{
    if (test_name)
        printf("%s %s\n", ok ? "PASS" : "FAIL", test_name);
    return ok ? 0 : 1;
}

static int cmd_stats(int argc, char **argv)
{
    Image im;
    if (argc < 1 || load(argv[0], &im) != 0)
        return verdict(0);
    int x0 = 0, y0 = 0, x1 = im.w, y1 = im.h;
    if (argc >= 5) {
        x0 = atoi(argv[1]), y0 = atoi(argv[2]), x1 = atoi(argv[3]), y1 = atoi(argv[4]);
    }
    double mn = INFINITY, mx = -INFINITY, sum = 0, csum[3] = {0, 0, 0}, asum = 0;
    long n = 0, bad = 0, na = 0;
    for (int y = y0; y < y1 && y < im.h; y++)
        for (int x = x0; x < x1 && x < im.w; x++) {
            if (im.nchan >= 4) {
                asum += im.px[((size_t)y * im.w + x) * im.nchan + 3];
                na++;
            }
            for (int c = 0; c < 3 && c < im.nchan; c++) {
                float v = im.px[((size_t)y * im.w + x) * im.nchan + c];
                if (!isfinite(v)) {
                    bad++;
                    continue;
                }
                mn = v < mn ? v : mn;
                mx = v > mx ? v : mx;
                sum += v;
                csum[c] += v;
                n++;
            }
        }
    long per = n / (im.nchan < 3 ? im.nchan : 3);
    printf("min %.9g max %.9g mean %.9g nonfinite %ld mean_r %.9g mean_g %.9g mean_b %.9g "
           "mean_a %.9g\n", mn, mx, n ? sum / n : 0.0, bad, per ? csum[0] / per : 0.0,
           per ? csum[1] / per : 0.0, per ? csum[2] / per : 0.0, im.nchan >= 4 ? (na ? asum / na : 0.0) : 1.0);
    sl_free(im.px);
    return 0;
}

static int cmd_pixel(int argc, char **argv)
{
    Image im;
    if (argc < 3 || load(argv[0], &im) != 0)
        return verdict(0);
    int x = atoi(argv[1]), y = atoi(argv[2]);
    if (x < 0 || y < 0 || x >= im.w || y >= im.h) {
        fprintf(stderr, "imgtool: pixel %d,%d is outside the %dx%d image\n", x, y, im.w, im.h);
        sl_free(im.px);
        return 2;
    }
    for (int c = 0; c < im.nchan; c++)
        printf("%s%.6g", c ? " " : "", im.px[((size_t)y * im.w + x) * im.nchan + c]);
    printf("\n");
    sl_free(im.px);
    return 0;
}

/* |a - b| per channel as a float EXR (1 to 8 channels), non-finite as 1e30. */
static void write_difference(const char *path, const Image *a, const Image *b)
{
    static const char *const names[8] = {"R", "G", "B", "A", "C4", "C5", "C6", "C7"};
    size_t n = (size_t)a->w * a->h * a->nchan;
    float *d = sl_malloc(n * sizeof *d);
    for (size_t i = 0; i < n; i++) {
        float v = fabsf(a->px[i] - b->px[i]);
        d[i] = isfinite(v) ? v : 1e30f;
    }
    char err[512];
    int rc = a->nchan == 3 || a->nchan == 4
                 ? display_write_exr(path, a->w, a->h, a->nchan, d, 0, 1, err, sizeof err)
             : a->nchan <= 8 ? display_write_exr_named(path, a->w, a->h, NULL, a->nchan, names, d, 0, 0, 1, err,
                                                      sizeof err)
                             : (snprintf(err, sizeof err, "%s: %d channels", path, a->nchan), -1);
    if (rc == 0)
        printf("difference image: %s\n", path);
    else
        fprintf(stderr, "imgtool: cannot write the difference image: %s\n", err);
    sl_free(d);
}

static int cmd_diff(int argc, char **argv)
{
    Image a, b;
    double tol_rms = 0, tol_max = 0;
    const char *diffimage = NULL;
    for (int i = 2; i + 1 < argc; i++) {
        if (strcmp(argv[i], "--rms") == 0)
            tol_rms = atof(argv[++i]);
        else if (strcmp(argv[i], "--max") == 0)
            tol_max = atof(argv[++i]);
        else if (strcmp(argv[i], "--diffimage") == 0)
            diffimage = argv[++i];
    }
    if (argc < 2 || load(argv[0], &a) != 0)
        return verdict(0);
    if (load(argv[1], &b) != 0) {
        sl_free(a.px);
        return verdict(0);
    }
    if (a.w != b.w || a.h != b.h || a.nchan != b.nchan) {
        printf("size differs: %dx%dx%d vs %dx%dx%d\n", a.w, a.h, a.nchan, b.w, b.h, b.nchan);
        sl_free(a.px);
        sl_free(b.px);
        return verdict(0);
    }
    double se = 0, worst = 0;
    int wx = 0, wy = 0;
    size_t n = (size_t)a.w * a.h * a.nchan;
    for (size_t i = 0; i < n; i++) {
        double d = fabs((double)a.px[i] - b.px[i]);
        if (!isfinite(d))
            d = INFINITY;
        se += d * d;
        if (d > worst) {
            worst = d;
            wx = (int)(i / a.nchan % a.w);
            wy = (int)(i / a.nchan / a.w);
        }
    }
    double rms = sqrt(se / n);
    printf("rms %.6g (tolerance %g), max %.6g at pixel %d,%d (tolerance %g)\n", rms, tol_rms, worst,
           wx, wy, tol_max);
    int ok = rms <= tol_rms && worst <= tol_max;
    if (!ok && diffimage)
        write_difference(diffimage, &a, &b);
    sl_free(a.px);
    sl_free(b.px);
    return verdict(ok);
}

static int cmd_aosphere(int argc, char **argv)
{
    Image im;
    if (argc < 5 || load(argv[0], &im) != 0)
        return verdict(0);
    double r = atof(argv[1]), h = atof(argv[2]), sw = atof(argv[3]), samples = atof(argv[4]);
    double k = 1, rms_bound = -1;
    for (int a = 5; a + 1 < argc; a++)
        if (!strcmp(argv[a], "--scale"))
            k = atof(argv[a + 1]);
        else if (!strcmp(argv[a], "--rms"))
            rms_bound = atof(argv[a + 1]);
    double sum_err = 0, sum_var = 0, worst_z = 0, sum_sq = 0;
    long n = 0, outliers = 0, bad = 0;
    for (int y = 0; y < im.h; y++)
        for (int x = 0; x < im.w; x++) {
            double gx = -sw + 2 * sw * (x + 0.5) / im.w;
            double gz = sw - 2 * sw * (y + 0.5) / im.h;
            double d = sqrt(gx * gx + gz * gz + h * h);
            double p = 1 - k * r * r * h / (d * d * d);
            float v = im.px[((size_t)y * im.w + x) * im.nchan];
            if (!isfinite(v)) {
                bad++;
                continue;
            }
            double sigma = sqrt(p * (1 - p) / samples);
            double err = v - p;
            double z = fabs(err) / (sigma > 1e-6 ? sigma : 1e-6);
            if (z > 5)
                outliers++;
            worst_z = z > worst_z ? z : worst_z;
            sum_err += err;
            sum_sq += err * err;
            sum_var += sigma * sigma;
            n++;
        }
    double mean_err = sum_err / n;
    double sigma_mean = sqrt(sum_var / n) / sqrt((double)n);
    printf("aosphere: %ld pixels, mean error %.5f (bound 4 sigma_mean = %.5f), rms error %.5f "
           "(rms sigma of one point %.5f), worst |error|/sigma %.2f, pixels beyond 5 sigma %ld, "
           "non-finite %ld\n",
           n, mean_err, 4 * sigma_mean, sqrt(sum_sq / n), sqrt(sum_var / n), worst_z, outliers, bad);
    sl_free(im.px);
    if (rms_bound >= 0)
        return verdict(bad == 0 && n > 0 && sqrt(sum_sq / n) <= rms_bound &&
                       fabs(mean_err) <= rms_bound / 2);
    return verdict(bad == 0 && outliers == 0 && fabs(mean_err) <= 4 * sigma_mean);
}

static int cmd_diskarea(int argc, char **argv)
{
    Image im;
    if (argc < 5 || load(argv[0], &im) != 0)
        return verdict(0);
    double R = atof(argv[1]), h = atof(argv[2]), sw = atof(argv[3]), tol = atof(argv[4]);
    double sum = 0, worst = 0;
    long n = 0, bad = 0;
    for (int y = 0; y < im.h; y++)
        for (int x = 0; x < im.w; x++) {
            double gx = -sw + 2 * sw * (x + 0.5) / im.w;
            double gz = sw - 2 * sw * (y + 0.5) / im.h;
            double r2 = gx * gx + gz * gz, a = h * h + r2 + R * R;
            double F = 0.5 * (1 - (h * h + r2 - R * R) / sqrt(a * a - 4 * R * R * r2));
            double E = F / (R * R);
            float v = im.px[((size_t)y * im.w + x) * im.nchan];
            if (!isfinite(v)) {
                bad++;
                continue;
            }
            if (E <= 0.01)
                continue;
            double rel = (v - E) / E;
            sum += rel;
            worst = fabs(rel) > worst ? fabs(rel) : worst;
            n++;
        }
    double mean = n ? sum / n : 1;
    printf("diskarea: %ld pixels, mean relative error %.5f (bound %.5f), worst %.5f (bound %.5f), "
           "non-finite %ld\n", n, mean, tol / 4, worst, tol, bad);
    sl_free(im.px);
    return verdict(bad == 0 && n > 0 && worst <= tol && fabs(mean) <= tol / 4);
}

static int cmd_cracks(int argc, char **argv)
{
    Image im;
    if (argc < 2 || load(argv[0], &im) != 0)
        return verdict(0);
    int m = atoi(argv[1]);
    long inside = 0, open = 0;
    if (im.nchan < 4) {
        fprintf(stderr, "imgtool: %s has no alpha\n", argv[0]);
        sl_free(im.px);
        return verdict(0);
    }
    for (int y = m; y < im.h - m; y++)
        for (int x = m; x < im.w - m; x++) {
            int near_empty = 0;
            for (int j = y - m; j <= y + m && !near_empty; j++)
                for (int i = x - m; i <= x + m; i++)
                    if (im.px[((size_t)j * im.w + i) * im.nchan + 3] == 0.0f) {
                        near_empty = 1;
                        break;
                    }
            if (near_empty)
                continue;
            inside++;
            open += im.px[((size_t)y * im.w + x) * im.nchan + 3] != 1.0f;
        }
    printf("cracks: %ld pixels inside, %ld not covered\n", inside, open);
    sl_free(im.px);
    return verdict(inside > 0 && open == 0);
}

int main(int argc, char **argv)
{
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--name") == 0) {
            test_name = argv[i + 1];
            memmove(argv + i, argv + i + 2, (size_t)(argc - i - 1) * sizeof *argv);
            argc -= 2;
            break;
        }
    if (argc < 2) {
        fprintf(stderr, "usage: imgtool stats|pixel|diff|aosphere|diskarea|cracks ... [--name TEST]\n");
        return 2;
    }
    if (strcmp(argv[1], "stats") == 0)
        return cmd_stats(argc - 2, argv + 2);
    if (strcmp(argv[1], "pixel") == 0)
        return cmd_pixel(argc - 2, argv + 2);
    if (strcmp(argv[1], "diff") == 0)
        return cmd_diff(argc - 2, argv + 2);
    if (strcmp(argv[1], "aosphere") == 0)
        return cmd_aosphere(argc - 2, argv + 2);
    if (strcmp(argv[1], "diskarea") == 0)
        return cmd_diskarea(argc - 2, argv + 2);
    if (strcmp(argv[1], "cracks") == 0)
        return cmd_cracks(argc - 2, argv + 2);
    fprintf(stderr, "imgtool: unknown command '%s'\n", argv[1]);
    return 2;
}
