/* test_kernels_noise.c: noise, pnoise and cellnoise: pinned values (so the
 * patterns never change silently), range and mean over many samples,
 * 0.5 at lattice points, continuity, the periods of pnoise, cellnoise
 * constant per cell, independent components of triple results. The
 * batched and masked paths are checked against the one-point path in
 * test_kernels_diff.c. */
#include <float.h>
#include "check.h"
#include "kcall.h"

static uint32_t seed_ = 99;
static float frand(float lo, float hi)
{
    seed_ ^= seed_ << 13;
    seed_ ^= seed_ >> 17;
    seed_ ^= seed_ << 5;
    return lo + (hi - lo) * (float)(seed_ >> 8) / 16777216.0f;
}

/* One call of a noise row at x[0..3] (as the row's arguments take them),
 * periods p[0..3] for pnoise; r gets 1 or 3 floats. */
static void noise_at(const char *key, const float *x, const float *p, float *r)
{
    const char *args = strchr(key, '(') + 1;
    KArg a[4];
    int na = 0, xi = 0, pi = 0, periodic = !strncmp(key, "pnoise", 6);
    int ncoord = 0;
    for (const char *q = args; *q != ')'; q++)
        ncoord += *q == 'p' ? 3 : 1;
    if (periodic)
        ncoord /= 2;
    for (const char *q = args; *q != ')'; q++) {
        const float *src = xi < ncoord ? x + xi : p + pi;
        int n = *q == 'p' ? 3 : 1;
        a[na++] = n == 3 ? KT(src[0], src[1], src[2]) : KF(src[0]);
        if (xi < ncoord)
            xi += n;
        else
            pi += n;
    }
    kc_run(key, a, na, r);
}

static const char *noise_rows[] = {
    "noise f(f)", "noise f(ff)", "noise f(p)", "noise f(pf)", "noise c(f)", "noise c(ff)",
    "noise c(p)", "noise c(pf)", "noise p(p)", "noise v(pf)", "pnoise f(ff)", "pnoise f(ffff)",
    "pnoise f(pp)", "pnoise f(pfpf)", "pnoise c(pp)", "pnoise v(pfpf)", "pnoise p(ff)",
};
#define NROWS (int)(sizeof noise_rows / sizeof *noise_rows)

TEST(pinned_values)
{
    float r[3];
    KArg a[2];
    a[0] = KF(0.3f);
    kc_run("noise f(f)", a, 1, r);
    CHECK(r[0] == 0.493081927f);
    a[0] = KF(1.7f);
    a[1] = KF(-2.25f);
    kc_run("noise f(ff)", a, 2, r);
    CHECK(r[0] == 0.470620245f);
    a[0] = KT(0.5f, 1.25f, -3.75f);
    kc_run("noise f(p)", a, 1, r);
    CHECK(r[0] == 0.249413371f);
    kc_run("noise c(p)", a, 1, r);
    CHECK(r[0] == 0.249413371f && r[1] == 0.613685787f && r[2] == 0.534386873f);
    a[1] = KF(0.8f);
    kc_run("noise f(pf)", a, 2, r);
    CHECK(r[0] == 0.629639089f);
    a[1] = KT(4, 4, 4);
    kc_run("pnoise f(pp)", a, 2, r);
    CHECK(r[0] == 0.75666821f);
    kc_run("cellnoise f(p)", a, 1, r);
    CHECK(r[0] == 0.196413517f);
    a[0] = KF(2.5f);
    kc_run("cellnoise f(f)", a, 1, r);
    CHECK(r[0] == 0.43427825f);
}

TEST(range_and_mean)
{
    for (int k = 0; k < NROWS; k++) {
        double sum = 0, lo = 1, hi = 0;
        int n = 4000, nc = strchr(noise_rows[k], '(')[-1] == 'f' ? 1 : 3;
        for (int s = 0; s < n; s++) {
            float x[4], p[4], r[3];
            for (int j = 0; j < 4; j++) {
                x[j] = frand(-40, 40);
                p[j] = (float)(1 + s % 7);
            }
            noise_at(noise_rows[k], x, p, r);
            for (int c = 0; c < nc; c++) {
                CHECK(r[c] >= 0.0f && r[c] <= 1.0f);
                sum += r[c];
                lo = fmin(lo, r[c]);
                hi = fmax(hi, r[c]);
            }
        }
        if (fabs(sum / (n * nc) - 0.5) > 0.02 || hi - lo < 0.5) {
            if (!check_failed_++)
                printf("  %s: mean %g, range [%g, %g]\n", noise_rows[k], sum / (n * nc), lo, hi);
        }
    }
    for (int d = 0; d < 4; d++) {
        static const char *cell[] = {"cellnoise f(f)", "cellnoise f(ff)", "cellnoise c(p)", "cellnoise v(pf)"};
        double sum = 0;
        for (int s = 0; s < 4000; s++) {
            float x[4] = {frand(-1e4f, 1e4f), frand(-1e4f, 1e4f), frand(-1e4f, 1e4f), frand(-1e4f, 1e4f)}, r[3];
            noise_at(cell[d], x, NULL, r);
            CHECK(r[0] >= 0.0f && r[0] < 1.0f);
            sum += r[0];
        }
        CHECK_NEAR(sum / 4000, 0.5, 0.02);
    }
}

/* The spread of each dimension's noise against the classic RenderMan noise
 * as Pixie 2.2 and Aqsis 1.8 make it: the standard deviation of the [0, 1]
 * value, and the mean of |2 noise - 1| (the signed use, as in turbulence),
 * over 1024 x 1024 point samples of a plane cutting thousands of lattice
 * cells (one sample a pixel, constant shading). The peers' figures:
 *            std Pixie  std Aqsis  |2n-1| Pixie  |2n-1| Aqsis
 *   1-d      0.1127     0.1207     0.171         0.181
 *   2-d      0.1236     0.1221     0.202         0.199
 *   3-d      0.1266     0.1263     0.207         0.206
 *   4-d      0.1284     0.1295     0.209         0.210
 * Ours over 40000 uniform random points of [-3000, 3000]^d must be within 0.006 of the
 * peers' mean std and 0.012 of their mean |2n-1|, with mean 0.5 +- 0.005
 * and every value in [0, 1]. */
TEST(spread_matches_peers)
{
    static const struct { const char *key; double sd, absdev; } dims[] = {
        {"noise f(f)", 0.1167, 0.176}, {"noise f(ff)", 0.1229, 0.2005},
        {"noise f(p)", 0.1265, 0.2065}, {"noise f(pf)", 0.1290, 0.2095},
        {"noise c(ff)", 0.1229, 0.2005}, {"pnoise f(ffff)", 0.1229, 0.2005},
    };
    for (size_t k = 0; k < sizeof dims / sizeof *dims; k++) {
        double sum = 0, sq = 0, dev = 0;
        int n = 40000, inside = 1;
        for (int s = 0; s < n; s++) {
            float x[4], p[4] = {64, 64, 64, 64}, r[3];
            for (int j = 0; j < 4; j++)
                x[j] = frand(-3000, 3000);
            noise_at(dims[k].key, x, p, r);
            inside &= r[0] >= 0.0f && r[0] <= 1.0f;
            sum += r[0];
            sq += (double)r[0] * r[0];
            dev += fabs(2.0 * r[0] - 1.0);
        }
        double mean = sum / n, sd = sqrt(sq / n - mean * mean);
        CHECK(inside);
        CHECK_NEAR(mean, 0.5, 0.005);
        CHECK_NEAR(sd, dims[k].sd, 0.006);
        CHECK_NEAR(dev / n, dims[k].absdev, 0.012);
    }
}

TEST(half_at_lattice_points_and_continuous)
{
    for (int k = 0; k < NROWS; k++) {
        float x[4] = {3, -7, 12, 0}, p[4] = {5, 5, 5, 5}, r[3], r2[3];
        noise_at(noise_rows[k], x, p, r);
        CHECK(r[0] == 0.5f);
        for (int s = 0; s < 200; s++) {
            float y[4], z[4];
            for (int j = 0; j < 4; j++) {
                y[j] = frand(-9, 9);
                z[j] = y[j] + 1e-3f;
            }
            noise_at(noise_rows[k], y, p, r);
            noise_at(noise_rows[k], z, p, r2);
            CHECK(fabsf(r[0] - r2[0]) < 0.01f);
        }
    }
}

TEST(pnoise_is_periodic)
{
    static const char *rows[] = {"pnoise f(ff)", "pnoise f(ffff)", "pnoise f(pp)", "pnoise f(pfpf)",
                                 "pnoise c(pp)"};
    for (int k = 0; k < 5; k++)
        for (int s = 0; s < 200; s++) {
            float x[4], y[4], p[4], r[3], r2[3];
            for (int j = 0; j < 4; j++) {
                p[j] = (float)(1 + (s + j) % 6) + (j == 1 ? 0.2f : 0.0f);   /* rounds to integer */
                x[j] = (float)((int)(frand(-512, 512))) / 64.0f;            /* exact sums */
                y[j] = x[j] + (float)((s + j) % 5 - 2) * roundf(p[j]);
            }
            noise_at(rows[k], x, p, r);
            noise_at(rows[k], y, p, r2);
            CHECK(r[0] == r2[0]);
        }
    /* period 0: not periodic along that axis */
    float r[3], r2[3];
    float x[4] = {0.25f, 0, 0, 0}, y[4] = {3.25f, 0, 0, 0}, p[4] = {0, 0, 0, 0};
    noise_at("pnoise f(ff)", x, p, r);
    noise_at("pnoise f(ff)", y, p, r2);
    float q[4] = {0}, n1[3], n2[3];
    noise_at("noise f(f)", x, q, n1);
    noise_at("noise f(f)", y, q, n2);
    CHECK(r[0] == n1[0] && r2[0] == n2[0] && r[0] != r2[0]);
}

TEST(cellnoise_constant_per_cell)
{
    int differ = 0;
    for (int s = 0; s < 200; s++) {
        float base[4], x[4], y[4], r[3], r2[3];
        for (int j = 0; j < 4; j++) {
            base[j] = floorf(frand(-100, 100));
            x[j] = base[j] + 0.01f;
            y[j] = base[j] + 0.99f;
        }
        noise_at("cellnoise c(pf)", x, NULL, r);
        noise_at("cellnoise c(pf)", y, NULL, r2);
        CHECK(r[0] == r2[0] && r[1] == r2[1] && r[2] == r2[2]);
        differ += r[0] != r[1] && r[1] != r[2];
        y[0] = base[0] + 1.01f;
        noise_at("cellnoise c(pf)", y, NULL, r2);
        differ += r[0] != r2[0];
    }
    CHECK(differ >= 395);
}

TEST(triple_components_independent)
{
    double corr = 0, s0 = 0, s1 = 0;
    for (int s = 0; s < 2000; s++) {
        float x[4] = {frand(-20, 20), frand(-20, 20), frand(-20, 20), 0}, r[3], f[3];
        noise_at("noise c(p)", x, NULL, r);
        noise_at("noise f(p)", x, NULL, f);
        CHECK(f[0] == r[0]);
        corr += (r[0] - 0.5) * (r[1] - 0.5);
        s0 += (r[0] - 0.5) * (r[0] - 0.5);
        s1 += (r[1] - 0.5) * (r[1] - 0.5);
    }
    CHECK(fabs(corr / sqrt(s0 * s1)) < 0.1);
}

TEST(extreme_coordinates_finite)
{
    static const float xs[] = {FLT_MAX, -FLT_MAX, INFINITY, -INFINITY, NAN, 1e20f, -1e9f};
    for (int k = 0; k < NROWS; k++)
        for (size_t s = 0; s < sizeof xs / sizeof *xs; s++) {
            float x[4] = {xs[s], xs[s], xs[s], xs[s]}, p[4] = {xs[s], 3, xs[s], 2}, r[3];
            noise_at(noise_rows[k], x, p, r);
            CHECK(r[0] >= 0.0f && r[0] <= 1.0f);
        }
}

/* "noise f(p)" and "noise c(p)" over 37 lanes (eight at a time, then one
 * by one), all on and every other lane on, against the one-point path,
 * bit for bit, on extreme, lattice and ordinary coordinates. */
TEST(batched_noise3_same_bits)
{
    static const float special[] = {FLT_MAX, -FLT_MAX, INFINITY, -INFINITY, NAN, 1e20f, -1e9f,
                                    0.0f, -0.0f, 1.0f, -1.0f, 2.5f, 1073741824.0f, -1073741824.0f};
    const char *keys[2] = {"noise f(p)", "noise c(p)"};
    enum { NL = 37 };
    int st = vm_pad(NL), same = 1;
    for (int kk = 0; kk < 2; kk++)
        for (int mk = 0; mk < 2; mk++) {
            int row = sl_builtin_find_key(keys[kk]);
            int rc = kk ? 3 : 1;
            float *x = vm_alloc_floats(3 * (size_t)st), *res = vm_alloc_floats(3 * (size_t)st);
            int32_t mask[64];
            for (int i = 0; i < st; i++)
                for (int c = 0; c < 3; c++) {
                    int j = (i * 3 + c) % 23;
                    x[c * st + i] = j < 14 ? special[(j + c) % 14] : frand(-40.0f, 40.0f);
                }
            for (int i = 0; i < 3 * st; i++)
                res[i] = 777.0f;
            for (int i = 0; i < NL; i++)
                mask[i] = mk ? -(int32_t)(i & 1) : -1;
            static const SloShader slo;
            VmServices svc = {0};
            int warned = 0;
            float scratch[VM_KERNEL_SCRATCH * 64];
            unsigned char bytes[64];
            VmText text = {0};
            VmGrid grid = {.n = NL, .stride = st};
            VmSlab arg = {x, st, 1, 3, NULL};
            VmCall c = {.n = NL, .stride = st, .mask = mask, .all_on = !mk, .args = &arg,
                        .nargs = 1, .row = row, .warned = &warned, .grid = &grid, .svc = &svc,
                        .slo = &slo, .scratch = scratch, .bytes = bytes, .text = &text};
            c.res = (VmSlab){res, st, 1, rc, NULL};
            SlArena arena = {0};
            c.arena = &arena;
            vm_kernels[row](&c);
            for (int i = 0; i < NL; i++) {
                KArg a = KT(x[i], x[st + i], x[2 * st + i]);
                float one[3];
                kc_run(keys[kk], &a, 1, one);
                for (int q = 0; q < rc; q++) {
                    float want = mask[i] ? one[q] : 777.0f;
                    same &= memcmp(&res[q * st + i], &want, sizeof want) == 0;
                }
            }
            sl_arena_free(&arena);
            vm_free(x);
            vm_free(res);
        }
    CHECK(same);
}

int main(void)
{
    RUN(pinned_values);
    RUN(range_and_mean);
    RUN(spread_matches_peers);
    RUN(half_at_lattice_points_and_continuous);
    RUN(pnoise_is_periodic);
    RUN(cellnoise_constant_per_cell);
    RUN(triple_components_independent);
    RUN(extreme_coordinates_finite);
    RUN(batched_noise3_same_bits);
    CHECK_EXIT();
}
