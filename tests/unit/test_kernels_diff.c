/* test_kernels_diff.c: the differential test of the builtin kernels. Every
 * row of stdlib/builtins.def runs over seeded random inputs (several
 * variants per row: spline bases and lengths, filterstep parameter lists,
 * colour spaces) under four masks: all on, all off, lane 5 alone, random.
 * Each active lane must match
 *   - a scalar reference written here in double precision, independently
 *     of the kernel (a direct segment lookup for spline, numerical
 *     integration for filterstep, ...), within the row's stated tolerance,
 *   - and, bit for bit, the same kernel run as a uniform call on that lane
 *     alone (the one-point path), which is the reference for the rows
 *     whose values are pinned elsewhere (noise).
 * Inactive lanes and the padding must keep their sentinel bit for bit. A
 * row with no reference here, and not listed as tested elsewhere (random,
 * rayhittest, the string rows, the derivative rows of test_deriv.c),
 * fails the test, so a new row cannot go unchecked. A second sweep feeds
 * extreme finite inputs and checks that no NaN comes out. The first
 * mismatch of a test is printed with row, variant, mask, lane and
 * component. */
#include <float.h>
#include <stdlib.h>
#include "check.h"
#include "../../vm/kernels.h"

#define N 37
#define SENTINEL 777.0f
#define MAXA 24
#define NVARIANTS 5

static uint32_t rng(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}
static float frand(uint32_t *s, float lo, float hi)
{
    return lo + (hi - lo) * (float)(rng(s) >> 8) / 16777216.0f;
}

/* ---- the arguments of one call ------------------------------------------ */

typedef struct {
    int nargs;
    SlType type[MAXA];
    int out[MAXA];
    const char *str[MAXA];
} Plan;

static const char *color_spaces[] = {"hsv", "hsl", "xyz", "xyY", "YIQ", "rgb"};
static const char *spline_bases[] = {"catmull-rom", "b-spline", "bezier", "hermite", "linear"};

static void plan_add(Plan *p, SlType t, int out, const char *s)
{
    p->type[p->nargs] = t;
    p->out[p->nargs] = out;
    p->str[p->nargs++] = s;
}

/* The argument list of a row in a variant: its fixed arguments, then the
 * variadic part the row's kernel documents. */
static void make_plan(int row, int variant, Plan *p)
{
    SlSignature sig;
    sl_builtin_signature(row, &sig);
    memset(p, 0, sizeof *p);
    const char *name = sl_builtins[row].name;
    for (int a = 0; a < sig.nargs; a++)
        plan_add(p, sig.args[a], sig.is_output[a], NULL);
    if (!strcmp(name, "spline")) {
        if (sig.args[0] == SLT_STRING)
            p->str[0] = spline_bases[variant % 5];
        for (int k = 0; k < variant * 2 % 7; k++)
            plan_add(p, sig.ret, 0, NULL);
    } else if ((!strcmp(name, "min") || !strcmp(name, "max")) && sig.variadic) {
        for (int k = 0; k < variant % 3; k++)
            plan_add(p, sig.ret, 0, NULL);
    } else if (!strcmp(name, "ctransform")) {
        p->str[0] = color_spaces[variant % 6];
        if (p->nargs == 3)
            p->str[1] = color_spaces[(variant * 5 + 3) % 6];
    } else if (!strcmp(name, "filterstep")) {
        static const char *fil[NVARIANTS] = {NULL, "box", NULL, "triangle", "gaussian"};
        if (fil[variant]) {
            plan_add(p, SLT_STRING, 0, "filter");
            plan_add(p, SLT_STRING, 0, fil[variant]);
        }
        if (variant >= 2) {
            plan_add(p, SLT_STRING, 0, variant == 4 ? "swidth" : "width");
            plan_add(p, SLT_FLOAT, 0, NULL);
        }
    }
}

/* An input value for argument a of the row in lane i. */
static float make_input(const char *name, const Plan *p, int a, int comp, int i, uint32_t *s)
{
    float v = frand(s, -3, 3);
    if (!strcmp(name, "pow") && a == 1 && i % 3 == 0)
        return floorf(v);                          /* integer exponents too */
    if (!strcmp(name, "ctransform"))
        return frand(s, 0, 1);
    if ((!strcmp(name, "acos") || !strcmp(name, "asin")) && a == 0)
        return i % 7 == 0 ? 1.0f + 1e-7f * (float)(i % 3) : v * 0.33f;
    if (!strcmp(name, "mod") && a == 1 && i % 9 == 0)
        return 0.0f;
    if (!strcmp(name, "log") && a == 0 && i % 8 == 0)
        return 0.0f;
    if (!strcmp(name, "log") && a == 1)
        return i % 11 == 0 ? 1.0f : fabsf(v) + 0.1f;
    if (!strcmp(name, "spline") && p->type[a] == SLT_FLOAT && (a == 0 || p->type[a - 1] == SLT_STRING))
        return frand(s, -0.2f, 1.2f);
    return v;
}

/* ---- scalar references --------------------------------------------------- */

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double clampd(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

static double filter_weight(const char *f, double z)
{
    double a = fabs(z);
    if (a >= 1)
        return 0;
    if (!strcmp(f, "box"))
        return 1;
    if (!strcmp(f, "triangle"))
        return 1 - a;
    if (!strcmp(f, "gaussian"))
        return exp(-2 * z * z);
    double r = 2 * a;
    return r < 1 ? 1.5 * r * r * r - 2.5 * r * r + 1 : -0.5 * r * r * r + 2.5 * r * r - 4 * r + 2;
}

/* filterstep by midpoint integration of filter * step over the support,
 * clamped to [0, 1] as the kernel's contract says (Catmull-Rom's lobes). */
static double ref_filterstep(const Plan *p, double in[][16])
{
    const char *f = "catmull-rom";
    double w = 1;
    for (int a = 3; a + 1 < p->nargs; a += 2) {
        if (!strcmp(p->str[a], "filter"))
            f = p->str[a + 1];
        else
            w = in[a + 1][0];
    }
    double e = in[0][0], s1 = in[1][0], s2 = in[2][0];
    double c = (s1 + s2) / 2, h = fabs(s2 - s1) / 2 * fabs(w);
    if (h <= 0)
        return c >= e;
    double num = 0, den = 0;
    for (int k = 0; k < 4000; k++) {
        double z = -1 + (k + 0.5) / 2000.0, wt = filter_weight(f, z);
        den += wt;
        num += c + z * h >= e ? wt : 0;
    }
    double r = num / den;
    return r < 0 ? 0 : r > 1 ? 1 : r;
}

/* spline by looking up the segment and applying the basis matrix. */
static void ref_spline(const char *sig, const Plan *p, double in[][16], double *out)
{
    static const double cr[4][4] = {{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}};
    static const double bs[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    static const double bz[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
    static const double he[4][4] = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}};
    const double(*m)[4] = cr;
    double scale = 0.5;
    int step = 1, first = p->type[0] == SLT_STRING, linear = 0;
    if (first) {
        const char *b = p->str[0];
        if (!strcmp(b, "b-spline"))
            m = bs, scale = 1.0 / 6;
        else if (!strcmp(b, "bezier"))
            m = bz, scale = 1, step = 3;
        else if (!strcmp(b, "hermite"))
            m = he, scale = 1, step = 2;
        else if (!strcmp(b, "linear"))
            linear = 1;
    }
    int nv = p->nargs - first - 1, nseg = (nv - 4) / step + 1;
    double t = clampd(in[first][0], 0, 1) * nseg;
    int seg = (int)floor(t);
    if (seg > nseg - 1)
        seg = nseg - 1;
    double u = t - seg;
    int nc = sig[0] == 'f' ? 1 : 3;
    for (int k = 0; k < nc; k++) {
        double v[4];
        for (int j = 0; j < 4; j++)
            v[j] = in[first + 1 + seg * step + j][k];
        if (linear) {
            out[k] = v[1] * (1 - u) + v[2] * u;
            continue;
        }
        double uu[4] = {u * u * u, u * u, u, 1}, r = 0;
        for (int row = 0; row < 4; row++)
            for (int j = 0; j < 4; j++)
                r += uu[row] * m[row][j] * v[j];
        out[k] = r * scale;
    }
}

/* Colour spaces in double, written from the definitions rather than as
 * the kernel computes them. */
static const double m_xyz[3][3] = {{0.412453, 0.357580, 0.180423},
                                   {0.212671, 0.715160, 0.072169},
                                   {0.019334, 0.119193, 0.950227}};
static const double m_yiq[3][3] = {{0.299, 0.587, 0.114}, {0.596, -0.274, -0.322},
                                   {0.211, -0.523, 0.312}};

static void apply(const double m[3][3], double *c)
{
    double r[3];
    for (int k = 0; k < 3; k++)
        r[k] = m[k][0] * c[0] + m[k][1] * c[1] + m[k][2] * c[2];
    memcpy(c, r, sizeof r);
}

/* c := m^-1 c, by Cramer's rule */
static void solve(const double m[3][3], double *c)
{
    double det = 0, r[3];
    for (int k = 0; k < 3; k++)
        det += m[0][k] * (m[1][(k + 1) % 3] * m[2][(k + 2) % 3] - m[1][(k + 2) % 3] * m[2][(k + 1) % 3]);
    for (int col = 0; col < 3; col++) {
        double a[3][3];
        memcpy(a, m, sizeof a);
        for (int k = 0; k < 3; k++)
            a[k][col] = c[k];
        double d = 0;
        for (int k = 0; k < 3; k++)
            d += a[0][k] * (a[1][(k + 1) % 3] * a[2][(k + 2) % 3] - a[1][(k + 2) % 3] * a[2][(k + 1) % 3]);
        r[col] = d / det;
    }
    memcpy(c, r, sizeof r);
}

static void ref_to_rgb(const char *sp, double *c)
{
    double h = c[0] - floor(c[0]), s = c[1], v = c[2], r[3];
    if (!strcmp(sp, "hsv")) {
        static const int nn[3] = {5, 3, 1};
        for (int k = 0; k < 3; k++) {
            double q = fmod(nn[k] + h * 6, 6);
            r[k] = v - v * s * fmax(0, fmin(fmin(q, 4 - q), 1));
        }
        memcpy(c, r, sizeof r);
    } else if (!strcmp(sp, "hsl")) {
        static const int nn[3] = {0, 8, 4};
        double a = s * fmin(v, 1 - v);
        for (int k = 0; k < 3; k++) {
            double q = fmod(nn[k] + h * 12, 12);
            r[k] = v - a * fmax(-1, fmin(fmin(q - 3, 9 - q), 1));
        }
        memcpy(c, r, sizeof r);
    } else if (!strcmp(sp, "xyz")) {
        solve(m_xyz, c);
    } else if (!strcmp(sp, "xyY")) {
        double X = c[1] ? c[0] * c[2] / c[1] : 0, Z = c[1] ? (1 - c[0] - c[1]) * c[2] / c[1] : 0;
        c[0] = X;
        c[1] = c[1] ? c[2] : 0;
        c[2] = Z;
        solve(m_xyz, c);
    } else if (!strcmp(sp, "YIQ")) {
        solve(m_yiq, c);
    }
}

static void ref_from_rgb(const char *sp, double *c)
{
    double mx = fmax(c[0], fmax(c[1], c[2])), mn = fmin(c[0], fmin(c[1], c[2])), d = mx - mn, h = 0;
    if (d > 0) {
        double deg = mx == c[0] ? 60 * fmod((c[1] - c[2]) / d + 6, 6)
                   : mx == c[1] ? 60 * ((c[2] - c[0]) / d + 2) : 60 * ((c[0] - c[1]) / d + 4);
        h = deg / 360;
    }
    if (!strcmp(sp, "hsv")) {
        c[0] = h;
        c[1] = mx > 0 ? d / mx : 0;
        c[2] = mx;
    } else if (!strcmp(sp, "hsl")) {
        double l = (mx + mn) / 2;
        c[0] = h;
        c[1] = d > 0 ? d / (1 - fabs(2 * l - 1)) : 0;
        c[2] = l;
    } else if (!strcmp(sp, "xyz")) {
        apply(m_xyz, c);
    } else if (!strcmp(sp, "xyY")) {
        apply(m_xyz, c);
        double sum = c[0] + c[1] + c[2], Y = c[1];
        c[0] = c[0] / sum;
        c[1] = Y / sum;
        c[2] = Y;
    } else if (!strcmp(sp, "YIQ")) {
        apply(m_yiq, c);
    }
}

/* Matrices in double: row-major, row vectors (p' = p M). */
static void mmul(const double *a, const double *b, double *r)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            r[i * 4 + j] = 0;
            for (int k = 0; k < 4; k++)
                r[i * 4 + j] += a[i * 4 + k] * b[k * 4 + j];
        }
}

/* Determinant by Gaussian elimination with partial pivoting. */
static double mdet(const double *m, int n)
{
    double a[16], d = 1;
    memcpy(a, m, sizeof(double) * (size_t)(n * n));
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[p * n + c]))
                p = r;
        if (a[p * n + c] == 0)
            return 0;
        if (p != c) {
            for (int k = 0; k < n; k++) {
                double t = a[c * n + k];
                a[c * n + k] = a[p * n + k];
                a[p * n + k] = t;
            }
            d = -d;
        }
        d *= a[c * n + c];
        for (int r = c + 1; r < n; r++) {
            double f = a[r * n + c] / a[c * n + c];
            for (int k = c; k < n; k++)
                a[r * n + k] -= f * a[c * n + k];
        }
    }
    return d;
}

static int index4(double x) { return x >= 3 ? 3 : x >= 2 ? 2 : x >= 1 ? 1 : 0; }

/* The inverse of m by Gauss-Jordan elimination; 0 when m is singular. */
static int minv(const double *m, double *r)
{
    double a[16];
    memcpy(a, m, sizeof a);
    for (int k = 0; k < 16; k++)
        r[k] = k % 5 == 0;
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int row = c + 1; row < 4; row++)
            if (fabs(a[row * 4 + c]) > fabs(a[piv * 4 + c]))
                piv = row;
        if (a[piv * 4 + c] == 0)
            return 0;
        for (int k = 0; k < 4; k++) {
            double x = a[c * 4 + k], y = r[c * 4 + k];
            a[c * 4 + k] = a[piv * 4 + k], r[c * 4 + k] = r[piv * 4 + k];
            a[piv * 4 + k] = x, r[piv * 4 + k] = y;
        }
        double d = a[c * 4 + c];
        for (int k = 0; k < 4; k++)
            a[c * 4 + k] /= d, r[c * 4 + k] /= d;
        for (int row = 0; row < 4; row++)
            if (row != c) {
                double f = a[row * 4 + c];
                for (int k = 0; k < 4; k++)
                    a[row * 4 + k] -= f * a[c * 4 + k], r[row * 4 + k] -= f * r[c * 4 + k];
            }
    }
    return 1;
}

/* The matrix operator rows slc lowers expressions to (builtins.def). */
static int ref_matrix_ops(const char *name, const char *sig, double in[][16], double *out)
{
    if (!strcmp(name, "__matrix")) {
        for (int k = 0; k < 16; k++)
            out[k] = sig[3] == ')' ? (k % 5 == 0 ? in[0][0] : 0) : in[k][0];
        return 1;
    }
    if (!strcmp(name, "__mmul") && sig[3] == 'f') {
        for (int k = 0; k < 16; k++)
            out[k] = in[0][k] * in[1][0];
        return 1;
    }
    if (!strcmp(name, "__mmul")) {
        mmul(in[0], in[1], out);
        return 1;
    }
    if (!strcmp(name, "__meq") || !strcmp(name, "__mne")) {
        int eq = !memcmp(in[0], in[1], 16 * sizeof(double));
        out[0] = eq == (name[3] == 'e');
        return 1;
    }
    if (!strcmp(name, "inverse") || !strcmp(name, "__mdiv")) {
        double inv[16];
        const double *b = name[0] == 'i' ? in[0] : in[1];
        if (!minv(b, inv))
            memset(inv, 0, sizeof inv);
        if (name[0] == 'i')
            memcpy(out, inv, sizeof inv);
        else
            mmul(in[0], inv, out);
        return 1;
    }
    return 0;
}

static int ref_matrix(const char *name, double in[][16], double *out)
{
    double t[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const double *m = in[0], *v = in[1];
    if (!strcmp(name, "determinant")) {
        out[0] = mdet(m, 4);
        return 1;
    }
    if (!strcmp(name, "comp")) {
        out[0] = m[index4(in[1][0]) * 4 + index4(in[2][0])];
        return 1;
    }
    if (!strcmp(name, "setcomp")) {
        for (int k = 0; k < 16; k++)
            out[k] = k == index4(in[1][0]) * 4 + index4(in[2][0]) ? in[3][0] : SENTINEL;
        return 1;
    }
    if (!strcmp(name, "transform") || !strcmp(name, "vtransform")) {
        double p[4] = {v[0], v[1], v[2], name[0] == 't'}, r[4];
        for (int k = 0; k < 4; k++)
            r[k] = p[0] * m[k] + p[1] * m[4 + k] + p[2] * m[8 + k] + p[3] * m[12 + k];
        double w = name[0] == 't' && r[3] != 0 ? r[3] : 1;
        for (int k = 0; k < 3; k++)
            out[k] = r[k] / w;
        return 1;
    }
    if (!strcmp(name, "ntransform")) {
        /* n' such that n' . (t A) = n . t for every t: n' = n (A^-1)^T,
         * i.e. A n'^T = n^T, solved by Cramer's rule */
        double a[9];
        for (int r = 0; r < 3; r++)
            for (int k = 0; k < 3; k++)
                a[r * 3 + k] = m[r * 4 + k];
        double det = mdet(a, 3);
        for (int k = 0; k < 3; k++) {
            /* n'_k = det(A with column k replaced by n) / det(A) */
            double b[9];
            memcpy(b, a, sizeof b);
            for (int j = 0; j < 3; j++)
                b[j * 3 + k] = v[j];
            out[k] = det != 0 ? mdet(b, 3) / det : 0;
        }
        return 1;
    }
    if (!strcmp(name, "translate") || !strcmp(name, "scale")) {
        for (int k = 0; k < 3; k++) {
            if (name[0] == 't')
                t[12 + k] = v[k];
            else
                t[5 * k] = v[k];
        }
    } else if (!strcmp(name, "rotate")) {
        /* p R = p turned about the axis: build R from the images of the
         * unit vectors by Rodrigues' formula */
        double ax[3] = {in[2][0], in[2][1], in[2][2]}, l = sqrt(dot3(ax, ax)), ang = in[1][0];
        for (int r = 0; r < 3 && l > 0; r++) {
            double e[3] = {r == 0, r == 1, r == 2}, k[3] = {ax[0] / l, ax[1] / l, ax[2] / l};
            double kxe[3] = {k[1] * e[2] - k[2] * e[1], k[2] * e[0] - k[0] * e[2], k[0] * e[1] - k[1] * e[0]};
            double kd = dot3(k, e);
            for (int c = 0; c < 3; c++)
                t[r * 4 + c] = e[c] * cos(ang) + kxe[c] * sin(ang) + k[c] * kd * (1 - cos(ang));
        }
    } else {
        return 0;
    }
    mmul(t, m, out);
    return 1;
}

/* out: the result's components, then each output argument's. Returns 0
 * when the row has no reference here. */
static int reference(int row, const Plan *p, double in[][16], double *out)
{
    const char *name = sl_builtins[row].name, *sig = sl_builtins[row].sig;
    double x = in[0][0], y = in[1][0], z = in[2][0];
    char ret = sig[0];
    int f = ret == 'f' && p->nargs && p->type[0] == SLT_FLOAT;
#define IS(s) (!strcmp(name, s))
    if (IS("sqrt"))
        out[0] = x > 0 ? sqrt(x) : 0;
    else if (IS("pow"))
        out[0] = (x < 0 && y != floor(y)) || (x == 0 && y < 0) ? 0 : pow(x, y);
    else if (IS("cos"))
        out[0] = cos(x);
    else if (IS("sin"))
        out[0] = sin(x);
    else if (IS("tan"))
        out[0] = tan(x);
    else if (IS("acos"))
        out[0] = acos(clampd(x, -1, 1));
    else if (IS("asin"))
        out[0] = asin(clampd(x, -1, 1));
    else if (IS("atan") && p->nargs == 1)
        out[0] = atan(x);
    else if (IS("atan"))
        out[0] = atan2(x, y);
    else if (IS("radians"))
        out[0] = x * M_PI / 180;
    else if (IS("degrees"))
        out[0] = x * 180 / M_PI;
    else if (IS("exp"))
        out[0] = exp(x);
    else if (IS("log") && p->nargs == 1)
        out[0] = x > 0 ? log(x) : log(FLT_TRUE_MIN);
    else if (IS("log")) {
        double lx = x > 0 ? log(x) : log(FLT_TRUE_MIN), lb = y > 0 ? log(y) : log(FLT_TRUE_MIN);
        out[0] = (float)lb == 0 ? 0 : lx / lb;
    } else if (IS("inversesqrt"))
        out[0] = x > 0 ? 1 / sqrt(x) : 0;
    else if (IS("abs"))
        out[0] = fabs(x);
    else if (IS("sign"))
        out[0] = (x > 0) - (x < 0);
    else if (IS("floor"))
        out[0] = floor(x);
    else if (IS("ceil"))
        out[0] = ceil(x);
    else if (IS("round"))
        out[0] = round(x);
    else if (IS("mod")) {
        double r = y == 0 ? 0 : x - y * floor(x / y);
        out[0] = (float)r == (float)y ? 0 : r;
    } else if (IS("step"))
        out[0] = y < x ? 0 : 1;
    else if (IS("smoothstep")) {
        double t = (z - x) / (y - x);
        out[0] = z < x ? 0 : z >= y ? 1 : t * t * (3 - 2 * t);
    } else if (IS("filterstep"))
        out[0] = ref_filterstep(p, in);
    else if (IS("spline"))
        ref_spline(sig, p, in, out);
    else if (IS("min") || IS("max") || IS("clamp") || IS("mix")) {
        int nc = ret == 'f' ? 1 : 3;
        for (int k = 0; k < nc; k++) {
            double a = in[0][k], b = in[1][k];
            if (IS("min") || IS("max")) {
                out[k] = a;
                for (int j = 1; j < p->nargs; j++)
                    out[k] = IS("min") ? fmin(out[k], in[j][k]) : fmax(out[k], in[j][k]);
            }
            else if (IS("clamp"))
                out[k] = clampd(a, in[1][k], in[2][k]);   /* RISpec: lo tested first */
            else {
                double t = p->type[2] == SLT_FLOAT ? in[2][0] : in[2][k];
                out[k] = a * (1 - t) + b * t;
            }
        }
    } else if (IS("length"))
        out[0] = sqrt(dot3(in[0], in[0]));
    else if (IS("normalize")) {
        double l = sqrt(dot3(in[0], in[0]));
        for (int k = 0; k < 3; k++)
            out[k] = l > 0 ? in[0][k] / l : 0;
    } else if (IS("specularbrdf")) {
        double h[3], hl = 0, d = 0;
        for (int k = 0; k < 3; k++) {
            h[k] = in[0][k] + in[2][k];
            hl += h[k] * h[k];
        }
        hl = sqrt(hl);
        for (int k = 0; k < 3; k++)
            d += hl > 0 ? in[1][k] * h[k] / hl : 0;
        d = d > 0 ? d : 0;
        double r = in[3][0], w = d >= 1 ? 1 : r > 0 ? pow(d, 8 / r) : 0;   /* 8/r: PRMan's, BMRT's */
        out[0] = out[1] = out[2] = w;
    } else if (IS("faceforward") && p->nargs == 2) {
        double s = dot3(in[1], in[0]) < 0 ? 1 : -1;
        for (int k = 0; k < 3; k++)
            out[k] = s * in[0][k];
    } else if (IS("reflect")) {
        double d = dot3(in[0], in[1]);
        for (int k = 0; k < 3; k++)
            out[k] = in[0][k] - 2 * d * in[1][k];
    } else if (strchr(sig, 'm')) {
        return ref_matrix_ops(name, sig, in, out) || ref_matrix(name, in, out);
    } else if (IS("rotate")) {
        double ax[3], q[3], o[3];
        for (int k = 0; k < 3; k++)
            ax[k] = in[3][k] - in[2][k];
        double l = sqrt(dot3(ax, ax));
        int pt = ret == 'p';
        for (int k = 0; k < 3; k++) {
            ax[k] /= l;
            o[k] = pt ? in[2][k] : 0;
            q[k] = in[0][k] - o[k];
        }
        double c = cos(in[1][0]), s = sin(in[1][0]), t = 1 - c;
        double X = ax[0], Y = ax[1], Z = ax[2];
        double m[3][3] = {{t * X * X + c, t * X * Y - s * Z, t * X * Z + s * Y},
                          {t * X * Y + s * Z, t * Y * Y + c, t * Y * Z - s * X},
                          {t * X * Z - s * Y, t * Y * Z + s * X, t * Z * Z + c}};
        for (int k = 0; k < 3; k++)
            out[k] = m[k][0] * q[0] + m[k][1] * q[1] + m[k][2] * q[2] + o[k];
    } else if (IS("distance")) {
        double d[3] = {in[0][0] - in[1][0], in[0][1] - in[1][1], in[0][2] - in[1][2]};
        out[0] = sqrt(dot3(d, d));
    } else if (IS("ptlined")) {
        double e[3], q[3], best = 1e300;
        for (int k = 0; k < 3; k++) {
            e[k] = in[1][k] - in[0][k];
            q[k] = in[2][k] - in[0][k];
        }
        for (int s = 0; s <= 20000; s++) {           /* the nearest of many points on the segment */
            double t = s / 20000.0, d[3] = {q[0] - t * e[0], q[1] - t * e[1], q[2] - t * e[2]};
            best = fmin(best, dot3(d, d));
        }
        out[0] = sqrt(best);
    } else if (IS("faceforward")) {
        double s = dot3(in[1], in[2]) < 0 ? 1 : -1;
        for (int k = 0; k < 3; k++)
            out[k] = s * in[0][k];
    } else if (IS("refract")) {
        double eta = in[2][0], c = dot3(in[0], in[1]), k2 = 1 - eta * eta * (1 - c * c);
        for (int k = 0; k < 3; k++)
            out[k] = k2 < 0 ? 0 : eta * in[0][k] - (eta * c + sqrt(k2)) * in[1][k];
    } else if (IS("fresnel")) {
        /* from the angles: Snell's law, then the s and p amplitudes */
        double eta = fabs(in[2][0]), ci = fabs(dot3(in[0], in[1])) / sqrt(dot3(in[0], in[0]) * dot3(in[1], in[1]));
        double ti = acos(fmin(ci, 1)), st = eta * sin(ti), kr;
        if (st >= 1)
            kr = 1;
        else {
            double tt = asin(st), ct = cos(tt);
            double rs = (eta * ci - ct) / (eta * ci + ct), rp = (ci - eta * ct) / (ci + eta * ct);
            kr = (rs * rs + rp * rp) / 2;
        }
        out[0] = kr;
        out[1] = 1 - kr;
        if (p->nargs == 7) {
            double d = dot3(in[0], in[1]), e = in[2][0], k2 = 1 - e * e * (1 - d * d);
            for (int k = 0; k < 3; k++) {
                out[2 + k] = in[0][k] - 2 * d * in[1][k];
                out[5 + k] = k2 < 0 ? 0 : e * in[0][k] - (e * d + sqrt(k2)) * in[1][k];
            }
        }
    } else if (IS("setxcomp") || IS("setycomp") || IS("setzcomp") || IS("setcomp")) {
        int c = IS("setxcomp") ? 0 : IS("setycomp") ? 1 : IS("setzcomp") ? 2
              : in[1][0] >= 2 ? 2 : in[1][0] >= 1 ? 1 : 0;
        for (int k = 0; k < 3; k++)
            out[k] = k == c ? in[IS("setcomp") ? 2 : 1][0] : SENTINEL;
    } else if (IS("ctransform")) {
        int two = p->nargs == 3;
        double c[3] = {in[two + 1][0], in[two + 1][1], in[two + 1][2]};
        ref_to_rgb(two ? p->str[0] : "rgb", c);
        ref_from_rgb(p->str[two], c);
        for (int k = 0; k < 3; k++)
            out[k] = c[k];
    } else if (IS("comp")) {
        int i = y >= 2 ? 2 : y >= 1 ? 1 : 0;
        out[0] = in[0][i];
    } else if (IS("xcomp"))
        out[0] = in[0][0];
    else if (IS("ycomp"))
        out[0] = in[0][1];
    else if (IS("zcomp"))
        out[0] = in[0][2];
    else
        return 0;
    (void)f;
#undef IS
    return 1;
}

/* Tolerance (relative, plus the same absolute) of a row against its
 * reference. */
static double tolerance(const char *name)
{
    if (!strcmp(name, "filterstep"))
        return 2e-3;
    if (!strcmp(name, "ctransform"))
        return 2e-4;                 /* hue near the sextant edges, 6-digit matrices */                 /* the reference integrates numerically */
    if (!strcmp(name, "spline") || !strcmp(name, "tan"))
        return 1e-4;
    return 2e-5;
}

/* Rows checked by other tests (their behaviour is not a function of the
 * lane's inputs), or only against their own one-point path here (the
 * values are pinned in their family's test). */
static const char *elsewhere[] = {
    "random",       /* test_kernels: random_determinism */
    "__urandom",    /* random's kernels on a uniform result: tests/shaders/lang/t_uniform_random.sl */
    "rayhittest",   /* test_kernels: rayhittest_plane */
    "__rayhittest_any", /* rayhittest's kernel asking for any hit: test_hit_only.c */
    "printf",       /* test_kernels: printf_per_active_point */
    "bake",         /* the host keeps the samples: tests/scripts/bake.sh, tests/shaders/texture/bake_without_host.sl */
    "bake3d",       /* warns and returns 0: tests/shaders/builtins/bake3d_stub.sl */
    "texture3d",    /* warns and returns 0: tests/shaders/builtins/texture3d_stub.sl */
    "format",       /* test_kernels_string: format_like_printf */
    "concat",       /* test_kernels_string: concat_strings */
    "match",        /* test_kernels_string: match_regex */
    "environment",  /* traces rays: tests/shaders/environment_*.sl, hard_cases.sh */
    "raylevel",     /* the grid's ray level: tests/shaders/environment_reflection.sl */
    "rayinfo",      /* the grid's ray level: tests/shaders/gi/rayinfo.sl */
    "occlusion",    /* traces rays: tests/shaders/gi/occlusion_*.sl, tests/scripts/gi.sh */
    "transmission", /* traces rays: tests/shaders/gi/segment_*.sl */
    "visibility",   /* traces rays: tests/shaders/gi/segment_*.sl */
    "isshadowray",  /* constant: tests/shaders/gi/isshadowray.sl */
    "trace",        /* shades hits: tests/scripts/gi.sh */
    "fulltrace",    /* tests/scripts/gi.sh, tests/shaders/gi/fulltrace_miss.sl */
    "indirectdiffuse", /* tests/scripts/gi.sh */
    "__gather",     /* gather loops: tests/shaders/gi/gather_plane.sl, tests/scripts/gi.sh */
    "attribute",    /* asks the host: tests/scripts/query.sh, tests/shaders/gi */
    "option",       /* asks the host: tests/scripts/query.sh */
    "rendererinfo", /* constants: tests/shaders/gi/rendererinfo.sl */
    "lightsource",  /* message passing: tests/shaders/lights/message_*.sl */
    "surface",      /* tests/shaders/lights/message_*.sl */
    "displacement", /* tests/shaders/lights/message_*.sl */
    "atmosphere",   /* tests/shaders/lights/message_*.sl */
    "incident",     /* tests/shaders/lights/message_*.sl */
    "opposite",     /* tests/shaders/lights/message_*.sl */
    "depth",        /* asks the host: tests/scripts/query.sh */
    "Du",           /* test_deriv: neighbours on the grid, not lanes */
    "Dv",           /* test_deriv */
    "Deriv",        /* test_deriv */
    "area",         /* test_deriv */
    "calculatenormal", /* test_deriv */
};
static const char *scalar_only[] = {"noise", "pnoise", "cellnoise"};

/* Rows whose value at a point depends on its neighbours (BF_DERIV): their
 * test is test_deriv.c. */
static int elsewhere_row(int row)
{
    if (sl_builtins[row].flags & BF_DERIV)
        return 1;
    /* the light protocol needs bound lights: test_lights.c, tests/scripts/lights.sh */
    if (sl_builtins[row].flags & (BF_LIGHTS | BF_EMITS))
        return 1;
    /* texture maps need the host's texture service: test_texture.c */
    if (sl_builtins[row].flags & BF_TEXTURE)
        return 1;
    /* transforms between named spaces ask the host: tests/shaders/space and
     * tests/scripts/space.sh (the matrix forms are checked here) */
    const char *n = sl_builtins[row].name;
    if ((!strcmp(n, "transform") || !strcmp(n, "vtransform") || !strcmp(n, "ntransform") ||
         !strcmp(n, "__matrix")) &&
        strchr(sl_builtins[row].sig, 's'))
        return 1;
    for (size_t i = 0; i < sizeof elsewhere / sizeof *elsewhere; i++)
        if (!strcmp(sl_builtins[row].name, elsewhere[i]))
            return 1;
    return 0;
}

static int listed(const char *name, const char **list, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!strcmp(name, list[i]))
            return 1;
    return 0;
}

/* ---- running a kernel --------------------------------------------------- */

typedef struct {
    Plan plan;
    float *arg[MAXA];
    float *res;
    int ncomp[MAXA], rcomp;
    VmSlab slabs[MAXA];
    _Alignas(64) int32_t mask[64];
    VmCall c;
    int warned;
    _Alignas(64) float scratch[VM_KERNEL_SCRATCH * 48];
    _Alignas(64) unsigned char bytes[48];
    VmGrid grid;
    VmText text;
    int ndiag;
} KCall;

static void kdiag(void *host, VmDiagLevel l, const char *f, int line, const char *m)
{
    (*(int *)host)++;
}

static const VmServices kservices = {.diag = kdiag};

static SloShader *empty_slo(void)
{
    static SloShader s;
    return &s;
}

static void kcall_init(KCall *k, int row, int variant, int maskkind, uint32_t *seed)
{
    memset(k, 0, sizeof *k);
    make_plan(row, variant, &k->plan);
    const Plan *p = &k->plan;
    int st = vm_pad(N);
    for (int i = 0; i < N; i++)
        k->mask[i] = maskkind == 0 ? -1 : maskkind == 1 ? 0 : maskkind == 2 ? -(i == 5)
                                                            : -(int32_t)(rng(seed) & 1);
    k->c.n = N;
    k->c.stride = st;
    k->c.mask = k->mask;
    k->c.all_on = maskkind == 0;
    k->c.row = row;
    k->c.args = k->slabs;
    k->c.nargs = p->nargs;
    k->c.warned = &k->warned;
    k->c.grid = &k->grid;
    k->c.svc = &kservices;
    k->c.host = &k->ndiag;
    k->c.slo = empty_slo();
    k->c.scratch = k->scratch;
    k->c.bytes = k->bytes;
    k->c.text = &k->text;
    k->grid.n = N;
    k->grid.stride = st;
    for (int a = 0; a < p->nargs; a++) {
        int nc = sl_kind_floats(sl_type_kind(p->type[a]));
        k->ncomp[a] = nc;
        if (!nc) {
            k->slabs[a] = (VmSlab){NULL, 1, 0, 0, p->str[a] ? p->str[a] : ""};
            continue;
        }
        k->arg[a] = vm_alloc_floats((size_t)nc * st);
        for (int c = 0; c < nc; c++)
            for (int i = 0; i < st; i++)
                k->arg[a][c * st + i] = p->out[a] ? SENTINEL
                                      : make_input(sl_builtins[row].name, p, a, c, i, seed);
        k->slabs[a] = (VmSlab){k->arg[a], st, 1, nc, NULL};
    }
    /* edge cases that need two arguments equal */
    const char *name = sl_builtins[row].name;
    int same = !strcmp(name, "smoothstep") ? 0 : !strcmp(name, "filterstep") ? 1 : -1;
    for (int i = 0; same >= 0 && i < st; i += 6)
        k->arg[same + 1][i] = k->arg[same][i];    /* e0 == e1; s1 == s2 */
    int rc = sl_kind_floats(sl_type_kind(sl_type_from_code(sl_builtins[row].sig[0])));
    k->rcomp = rc;
    if (rc) {
        k->res = vm_alloc_floats((size_t)rc * st);
        for (int i = 0; i < rc * st; i++)
            k->res[i] = SENTINEL;
        k->c.res = (VmSlab){k->res, st, 1, rc, NULL};
    }
}

static void kcall_free(KCall *k)
{
    for (int a = 0; a < MAXA; a++)
        vm_free(k->arg[a]);
    vm_free(k->res);
    SL_BUF_FREE(k->text);
}

/* The floats a call wrote in lane i: result components, then output
 * arguments'. Returns their number. */
static int lane_outputs(const KCall *k, int i, float *o)
{
    int st = k->c.stride, no = 0;
    for (int c = 0; c < k->rcomp; c++)
        o[no++] = k->res[c * st + i];
    for (int a = 0; a < k->plan.nargs; a++)
        if (k->plan.out[a])
            for (int c = 0; c < k->ncomp[a]; c++)
                o[no++] = k->arg[a][c * st + i];
    return no;
}

/* Runs the row's kernel as a uniform call on lane i's inputs alone. */
static int one_point(const KCall *k, int i, float *o)
{
    int st = k->c.stride;
    float vals[MAXA][16], res[16];
    VmSlab slabs[MAXA];
    for (int a = 0; a < k->plan.nargs; a++) {
        slabs[a] = k->slabs[a];
        if (!k->ncomp[a])
            continue;
        for (int c = 0; c < k->ncomp[a]; c++)
            vals[a][c] = k->plan.out[a] ? SENTINEL : k->arg[a][c * st + i];
        slabs[a].p = vals[a];
        slabs[a].cs = 1;
        slabs[a].varying = 0;
    }
    static const int32_t on = -1;
    float scratch[VM_KERNEL_SCRATCH];
    unsigned char bytes[1];
    int warned = 0, ndiag = 0;
    VmText text = {0};
    VmCall c = k->c;
    c.n = 1;
    c.stride = 1;
    c.mask = &on;
    c.all_on = 1;
    c.args = slabs;
    c.scratch = scratch;
    c.bytes = bytes;
    c.warned = &warned;
    c.host = &ndiag;
    c.text = &text;
    if (k->rcomp)
        c.res = (VmSlab){res, 1, 0, k->rcomp, NULL};
    vm_kernels[k->c.row](&c);
    SL_BUF_FREE(text);
    int no = 0;
    for (int r = 0; r < k->rcomp; r++)
        o[no++] = res[r];
    for (int a = 0; a < k->plan.nargs; a++)
        if (k->plan.out[a])
            for (int r = 0; r < k->ncomp[a]; r++)
                o[no++] = vals[a][r];
    return no;
}

static const char *mask_names[] = {"all on", "all off", "lane 5", "random"};

TEST(every_row_has_a_reference)
{
    double in[MAXA][16] = {{0}}, out[16];
    for (int row = 0; row < sl_builtin_count; row++) {
        const char *name = sl_builtins[row].name;
        if (elsewhere_row(row) || listed(name, scalar_only, sizeof scalar_only / sizeof *scalar_only))
            continue;
        Plan p;
        make_plan(row, 0, &p);
        for (int a = 0; a < MAXA; a++)
            for (int c = 0; c < 16; c++)
                in[a][c] = 0.5;
        if (!reference(row, &p, in, out) && !check_failed_++)
            printf("  no reference for row '%s %s'\n", name, sl_builtins[row].sig);
    }
}

TEST(kernels_match_reference)
{
    uint32_t seed = 2024;
    int st = vm_pad(N);
    for (int row = 0; row < sl_builtin_count; row++) {
        const char *name = sl_builtins[row].name;
        if (elsewhere_row(row))
            continue;
        int scalar = listed(name, scalar_only, sizeof scalar_only / sizeof *scalar_only);
        double tol = tolerance(name);
        for (int variant = 0; variant < NVARIANTS; variant++)
            for (int maskkind = 0; maskkind < 4; maskkind++) {
                KCall k;
                kcall_init(&k, row, variant, maskkind, &seed);
                vm_kernels[row](&k.c);
                for (int i = 0; i < N; i++) {
                    float got[16], one[16];
                    double in[MAXA][16] = {{0}}, want[16] = {0};
                    int no = lane_outputs(&k, i, got), on = k.mask[i] != 0;
                    for (int a = 0; a < k.plan.nargs; a++)
                        for (int c = 0; c < k.ncomp[a]; c++)
                            in[a][c] = k.arg[a][c * st + i];
                    int have = !scalar && reference(row, &k.plan, in, want);
                    one_point(&k, i, one);
                    for (int c = 0; c < no; c++) {
                        int ok;
                        const char *what;
                        double exp_;
                        if (!on) {
                            ok = memcmp(&got[c], &(float){SENTINEL}, 4) == 0;
                            what = "inactive lane changed";
                            exp_ = SENTINEL;
                        } else if (memcmp(&got[c], &one[c], 4) != 0) {
                            ok = 0;
                            what = "differs from the one-point path";
                            exp_ = one[c];
                        } else {
                            ok = !have || fabs(got[c] - want[c]) <= tol * (1 + fabs(want[c]));
                            what = "differs from the reference";
                            exp_ = want[c];
                        }
                        if (!ok && !check_failed_++)
                            printf("  '%s %s' variant %d, mask %s, lane %d, comp %d: %.9g, %s %.9g\n",
                                   name, sl_builtins[row].sig, variant, mask_names[maskkind], i, c,
                                   got[c], what, exp_);
                    }
                }
                for (int i = N; i < st; i++)
                    for (int c = 0; c < k.rcomp; c++)
                        CHECK(k.res[c * st + i] == SENTINEL);
                kcall_free(&k);
            }
    }
}

/* Extreme finite inputs (and infinities for one-argument float rows):
 * nothing NaN comes out. */
TEST(no_nan_from_finite_inputs)
{
    static const float extremes[] = {0.0f, -0.0f, 1e-30f, -1e-30f, 1e-6f, -1e-6f, 1.0f, -1.0f,
                                     0.5f, -2.5f, 1e6f, -1e6f, 1e10f, -1e10f, 3.0f, 7.0f};
    uint32_t seed = 77;
    int st = vm_pad(N);
    for (int row = 0; row < sl_builtin_count; row++) {
        const char *name = sl_builtins[row].name;
        if (elsewhere_row(row))
            continue;
        for (int variant = 0; variant < NVARIANTS; variant++) {
            KCall k;
            kcall_init(&k, row, variant, 0, &seed);
            int one_float = k.plan.nargs == 1 && k.plan.type[0] == SLT_FLOAT;
            for (int a = 0; a < k.plan.nargs; a++)
                for (int c = 0; c < k.ncomp[a] && !k.plan.out[a]; c++)
                    for (int i = 0; i < N; i++)
                        k.arg[a][c * st + i] = extremes[(i * (a + 3) + c * 5 + variant) % 16];
            if (one_float) {
                k.arg[0][0] = INFINITY;
                k.arg[0][1] = -INFINITY;
                k.arg[0][2] = FLT_MAX;
                k.arg[0][3] = -FLT_MAX;
                k.arg[0][4] = FLT_TRUE_MIN;
            }
            vm_kernels[row](&k.c);
            for (int i = 0; i < N; i++) {
                float got[16];
                int no = lane_outputs(&k, i, got);
                for (int c = 0; c < no; c++)
                    if (isnan(got[c]) && !check_failed_++)
                        printf("  '%s %s' variant %d lane %d comp %d: NaN from finite inputs\n", name,
                               sl_builtins[row].sig, variant, i, c);
            }
            kcall_free(&k);
        }
    }
}

int main(void)
{
    long before = sl_alloc_count();
    RUN(every_row_has_a_reference);
    RUN(kernels_match_reference);
    RUN(no_nan_from_finite_inputs);
    if (sl_alloc_count() != before) {
        printf("FAIL no_leaks (%ld allocations left)\n", sl_alloc_count() - before);
        return 1;
    }
    CHECK_EXIT();
}
