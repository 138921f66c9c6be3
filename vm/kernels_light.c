/* kernels_light.c: the lighting builtins and the internal rows slc lowers
 * illuminance, illuminate and solar to (stdlib/builtins.def), over the
 * light cache of vm/lights.c.
 *
 * Surface side: __lightcount gives the number of bound lights, and
 * __illuminance(i, category, pos, axis, angle, L, Cl, Ol) fetches light i
 * at pos and returns 1 where it reaches the point inside the cone (the
 * angle between L and axis at most angle; a zero axis or an angle of PI or
 * more accepts every direction), with L turned to point from the surface to
 * the light. ambient() sums the Cl of the ambient lights; diffuse(),
 * specular() and phong() are RISpec's definitions as loops over the lit
 * lights in the hemisphere of N, written directly over the cached slabs:
 *   diffuse   Cl * (normalize(L) . Nn)
 *   specular  Cl * specularbrdf(normalize(L), Nn, Vn, roughness)
 *   phong     Cl * max(0, R . normalize(L))^size, R = reflect(-Vn, Nn)
 * with Nn and Vn the normalized arguments, P the grid's, and
 * specularbrdf(L, N, V, r) = max(0, N . normalize(L + V))^(8/r), the
 * exponent PRMan, BMRT and Aqsis use (a roughness of 0 or less gives the
 * limit: 1 on the mirror direction, else 0). RISpec prints 1/r, which
 * makes highlights about three times wider than the renderers the classic
 * shaders were tuned on; the host's option "shading:specularmodel" = "rispec"
 * (RIB: Option "shading" "specularmodel" "rispec") selects it. A light whose
 * uniform float __nondiffuse is not 0 is left out of diffuse(), one with
 * __nonspecular out of specular() and phong() (a fill light that makes no
 * highlight, an environment reflection that gives no diffuse light), as
 * PRMan and BMRT do. Without bound lights every one of them returns 0.
 *
 * Light side: __illuminate(Ps, from, axis, angle, L) sets L = Ps - from
 * and returns 1 inside the light's cone; __solar(axis, angle, L) sets
 * L = axis and returns 1. Both mark the lanes they return 1 for in the
 * grid's lit bytes, which is what makes a light reach a point.
 *
 * Message passing: lightsource(name, out v) inside an illuminance body
 * reads the output parameter `name` of the light of that iteration (as it
 * was left by the light's run on this grid); surface(name, out v) in a
 * light or atmosphere shader reads the parameter of the surface it runs
 * for; displacement(name, out v) an output parameter of the grid's
 * displacement shader; atmosphere(), incident() and opposite() find
 * nothing (no shader runs before a surface as a volume); 1 when the
 * parameter exists with v's type. */
#include "kernels_lanes.h"
#include "lights.h"

/* dot(d, axis) >= cos(angle) |d| |axis|, or every direction. */
static inline int in_cone(float dx, float dy, float dz, float ax, float ay, float az, float cosa,
                          int all)
{
    if (all)
        return 1;
    float d = dx * ax + dy * ay + dz * az;
    float la = sqrtf(dx * dx + dy * dy + dz * dz) * sqrtf(ax * ax + ay * ay + az * az);
    return d >= cosa * la;
}

static inline float lane_len(float x, float y, float z) { return sqrtf(x * x + y * y + z * z); }

void k_lightcount(VmCall *c) { c->res.p[0] = (float)vm_lights_count(c->lights); }

/* Light idx at pos with the normal nrm (NULL for none) for the call's
 * active lanes into *lr, or kind NONE; a light of another kind than `want`
 * is not run. The result is written in place: a copy of the record read
 * back with wider loads than vm_lights_get's stores waits for them. */
static void fetch(VmCall *c, int idx, const char *category, const VmSlab *pos, const VmSlab *nrm,
                  VmLightKind want, VmLightResult *lr)
{
    if (vm_lights_kind(c->lights, idx) != want) {
        lr->kind = VM_LIGHT_NONE;
        return;
    }
    const int32_t *mask = c->all_on || c->n != c->grid->n ? NULL : c->mask;
    const float *p[3] = {CMP(*pos, 0), CMP(*pos, 1), CMP(*pos, 2)};
    const float *nv[3] = {NULL, NULL, NULL};
    if (nrm)
        for (int k = 0; k < 3; k++)
            nv[k] = CMP(*nrm, k);
    if (!c->lights || vm_lights_get(c->lights, idx, category, c->grid, p, nrm ? nv : NULL, mask, lr) != 0)
        lr->kind = VM_LIGHT_NONE;
}

void k_illuminance(VmCall *c)
{
    VmSlab *a = c->args;
    float *res = c->res.p;
    float idxf = a[0].p[0];
    int idx = isfinite(idxf) ? (int)idxf : -1;
    VmLightResult lr;
    fetch(c, idx, a[1].s, &a[2], &a[3], VM_LIGHT_SOLID, &lr);
    vm_lights_set_current(c->lights, idx);
    if (lr.kind != VM_LIGHT_SOLID) {
        KLOOP(c, i, { PUT(res, i, 0.0f); });
        return;
    }
    const float *ax = CMP(a[3], 0), *ay = CMP(a[3], 1), *az = CMP(a[3], 2), *ang = a[4].p;
    float *oL[3], *oC[3], *oO[3];
    for (int k = 0; k < 3; k++) {
        oL[k] = CMP(a[5], k);
        oC[k] = CMP(a[6], k);
        oO[k] = CMP(a[7], k);
    }
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        float lx = -lr.L[0][i], ly = -lr.L[1][i], lz = -lr.L[2][i];
        float angle = ang[i];
        int all = !(angle < 3.14159265f) || (ax[i] == 0.0f && ay[i] == 0.0f && az[i] == 0.0f);
        int lit = lr.lit[i] && (all || in_cone(lx, ly, lz, ax[i], ay[i], az[i], cosf(angle), 0));
        res[i] = lit ? 1.0f : 0.0f;
        oL[0][i] = lx, oL[1][i] = ly, oL[2][i] = lz;
        for (int k = 0; k < 3; k++) {
            oC[k][i] = lr.Cl[k][i];
            oO[k][i] = lr.Ol[k][i];
        }
    }
}

/* Mark the lanes a light reaches: 1 from an illuminate position, 2 along
 * a solar direction (shadow("raytrace") tells them apart). */
static void mark_lanes(unsigned char *restrict lit, const float *restrict res,
                       const int32_t *restrict m, unsigned char how, int n)
{
    VM_FOR(i, n, lit[i] = (m[i] != 0) & (res[i] != 0.0f) ? how : lit[i]);
}

static void mark_lit(VmCall *c, const float *res, unsigned char how)
{
    if (c->grid->lit)
        mark_lanes(c->grid->lit, res, c->mask, how, c->n);
}

/* cos(angle) when every lane has the same angle (the usual uniform one),
 * else NAN: the lanes then take their own. */
static float same_cos(const float *ang, int n)
{
    int same = 1;
    for (int i = 0; i < n; i++)
        same &= ang[i] == ang[0];
    return same ? cosf(ang[0]) : NAN;
}

/* k_illuminate's lanes when every lane has the same cone (cosine cosa):
 * restrict, aligned slabs and 32-bit lanes, so that it vectorises. */
__attribute__((noinline)) static void
illuminate_lanes(const float *restrict px_, const float *restrict py_, const float *restrict pz_,
                 const float *restrict fx_, const float *restrict fy_, const float *restrict fz_,
                 const float *restrict xx_, const float *restrict xy_, const float *restrict xz_,
                 const float *restrict ang_, float *restrict lx_, float *restrict ly_,
                 float *restrict lz_, float *restrict res_, const int32_t *restrict m_, float cosa,
                 int n)
{
    const float *px = VM_ALIGNED(px_), *py = VM_ALIGNED(py_), *pz = VM_ALIGNED(pz_);
    const float *fx = VM_ALIGNED(fx_), *fy = VM_ALIGNED(fy_), *fz = VM_ALIGNED(fz_);
    const float *xx = VM_ALIGNED(xx_), *xy = VM_ALIGNED(xy_), *xz = VM_ALIGNED(xz_);
    const float *ang = VM_ALIGNED(ang_);
    float *lx = VM_ALIGNED(lx_), *ly = VM_ALIGNED(ly_), *lz = VM_ALIGNED(lz_);
    float *res = VM_ALIGNED(res_);
    const int32_t *m = VM_ALIGNED(m_);
    VM_FOR(i, n, {
        float x = px[i] - fx[i], y = py[i] - fy[i], z = pz[i] - fz[i];
        int32_t all = vm_lane(!(ang[i] < 3.14159265f)) |
                      (vm_lane(xx[i] == 0.0f) & vm_lane(xy[i] == 0.0f) & vm_lane(xz[i] == 0.0f));
        float d = x * xx[i] + y * xy[i] + z * xz[i];
        float la = sqrtf((x * x + y * y + z * z) * (xx[i] * xx[i] + xy[i] * xy[i] + xz[i] * xz[i]));
        int32_t on = m[i];
        lx[i] = vm_blend(lx[i], x, on);
        ly[i] = vm_blend(ly[i], y, on);
        lz[i] = vm_blend(lz[i], z, on);
        res[i] = vm_blend(res[i], vm_blend(0.0f, 1.0f, all | vm_lane(d >= cosa * la)), on);
    });
}

/* k_illuminate's lanes when the light's position, axis and angle are
 * uniform (a point light's, a spot light's): the cone's facts once, and
 * no cone test at all when it takes every direction. */
__attribute__((noinline)) static void
illuminate_from(const float *restrict px_, const float *restrict py_, const float *restrict pz_,
                float fx, float fy, float fz, float xx, float xy, float xz, int all, float cosa,
                float *restrict lx_, float *restrict ly_, float *restrict lz_, float *restrict res_,
                const int32_t *restrict m_, int n)
{
    const float *px = VM_ALIGNED(px_), *py = VM_ALIGNED(py_), *pz = VM_ALIGNED(pz_);
    float *lx = VM_ALIGNED(lx_), *ly = VM_ALIGNED(ly_), *lz = VM_ALIGNED(lz_);
    float *res = VM_ALIGNED(res_);
    const int32_t *m = VM_ALIGNED(m_);
    if (all) {
        VM_FOR(i, n, {
            int32_t on = m[i];
            lx[i] = vm_blend(lx[i], px[i] - fx, on);
            ly[i] = vm_blend(ly[i], py[i] - fy, on);
            lz[i] = vm_blend(lz[i], pz[i] - fz, on);
            res[i] = vm_blend(res[i], 1.0f, on);
        });
        return;
    }
    float ax2 = xx * xx + xy * xy + xz * xz;
    VM_FOR(i, n, {
        float x = px[i] - fx, y = py[i] - fy, z = pz[i] - fz;
        float d = x * xx + y * xy + z * xz;
        float la = sqrtf((x * x + y * y + z * z) * ax2);
        int32_t on = m[i];
        lx[i] = vm_blend(lx[i], x, on);
        ly[i] = vm_blend(ly[i], y, on);
        lz[i] = vm_blend(lz[i], z, on);
        res[i] = vm_blend(res[i], vm_blend(0.0f, 1.0f, vm_lane(d >= cosa * la)), on);
    });
}

/* Component k of argument a at every lane: its slab, or the one value of
 * a uniform argument (BF_UNIFORM_ARGS) broadcast into dst. */
static const float *lanes_of(const VmCall *c, const VmSlab *a, int k, float *dst)
{
    if (a->varying)
        return CMP(*a, k);
    float v = a->p[k];
    for (int i = 0; i < c->n; i++)
        dst[i] = v;
    return dst;
}

void k_illuminate(VmCall *c)
{
    VmSlab *a = c->args;
    float *restrict res = c->res.p;
    float *restrict lx = CMP(a[4], 0), *restrict ly = CMP(a[4], 1), *restrict lz = CMP(a[4], 2);
    if (a[0].varying && !a[1].varying && !a[2].varying && !a[3].varying) {
        const float *f = a[1].p, *x = a[2].p, ang = a[3].p[0];
        int all = !(ang < 3.14159265f) || (x[0] == 0.0f && x[1] == 0.0f && x[2] == 0.0f);
        illuminate_from(CMP(a[0], 0), CMP(a[0], 1), CMP(a[0], 2), f[0], f[1], f[2], x[0], x[1],
                        x[2], all, all ? 1.0f : cosf(ang), lx, ly, lz, res, c->mask, c->n);
        mark_lit(c, res, 1);
        return;
    }
    float *sc = c->scratch;
    size_t st = (size_t)c->stride;
    const float *restrict ang = lanes_of(c, &a[3], 0, sc);
    const float *restrict px = lanes_of(c, &a[0], 0, sc + st), *restrict py = lanes_of(c, &a[0], 1, sc + 2 * st),
                          *restrict pz = lanes_of(c, &a[0], 2, sc + 3 * st);
    const float *restrict fx = lanes_of(c, &a[1], 0, sc + 4 * st), *restrict fy = lanes_of(c, &a[1], 1, sc + 5 * st),
                          *restrict fz = lanes_of(c, &a[1], 2, sc + 6 * st);
    const float *restrict xx = lanes_of(c, &a[2], 0, sc + 7 * st), *restrict xy = lanes_of(c, &a[2], 1, sc + 8 * st),
                          *restrict xz = lanes_of(c, &a[2], 2, sc + 9 * st);
    float cos1 = same_cos(ang, c->n);
    if (isnan(cos1)) {
        KLOOP(c, i, {
            float x = px[i] - fx[i], y = py[i] - fy[i], z = pz[i] - fz[i];
            float ca = cosf(ang[i]);
            int all = !(ang[i] < 3.14159265f) || (xx[i] == 0.0f && xy[i] == 0.0f && xz[i] == 0.0f);
            float d = x * xx[i] + y * xy[i] + z * xz[i];
            float la = sqrtf((x * x + y * y + z * z) * (xx[i] * xx[i] + xy[i] * xy[i] + xz[i] * xz[i]));
            PUT(lx, i, x); PUT(ly, i, y); PUT(lz, i, z);
            PUT(res, i, all || d >= ca * la ? 1.0f : 0.0f);
        });
    } else {
        illuminate_lanes(px, py, pz, fx, fy, fz, xx, xy, xz, ang, lx, ly, lz, res, c->mask, cos1, c->n);
    }
    mark_lit(c, res, 1);
}

void k_solar(VmCall *c)
{
    VmSlab *a = c->args;
    float *res = c->res.p;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        for (int k = 0; k < 3; k++)
            CMP(a[2], k)[i] = CMP(a[0], k)[i];
        res[i] = 1.0f;
    }
    mark_lit(c, res, 2);
}

/* The grid's P as three slabs (zeros when the host gave none). */
static VmSlab grid_P(VmCall *c)
{
    VmSlab p = {c->grid->g[GL_P], c->stride, 1, 3, NULL};
    if (!p.p) {
        p.p = c->scratch;
        memset(p.p, 0, 3 * (size_t)c->stride * sizeof(float));
    }
    return p;
}

void k_ambient(VmCall *c)
{
    float *r[3] = {CMP(c->res, 0), CMP(c->res, 1), CMP(c->res, 2)};
    KLOOP(c, i, { PUT(r[0], i, 0.0f); PUT(r[1], i, 0.0f); PUT(r[2], i, 0.0f); });
    VmSlab P = grid_P(c);
    for (int l = 0; l < vm_lights_count(c->lights); l++) {
        VmLightResult lr;
        fetch(c, l, "", &P, NULL, VM_LIGHT_AMBIENT, &lr);
        if (lr.kind != VM_LIGHT_AMBIENT)
            continue;
        for (int k = 0; k < 3; k++) {
            float *restrict d = r[k];
            const float *restrict cl = lr.Cl[k];
            KLOOP(c, i, { PUT(d, i, d[i] + cl[i]); });
        }
    }
}

enum { M_DIFFUSE, M_SPECULAR, M_PHONG };   /* index into base_lanes */

/* The vector loops below take their slabs as restrict, aligned parameters
 * and only 32-bit lanes, which is what gcc's vectoriser needs at -O2. */
__attribute__((noinline)) static void unit_lanes(const float *restrict x_, const float *restrict y_, const float *restrict z_,
                       float *restrict dx_, float *restrict dy_, float *restrict dz_, int n)
{
    const float *x = VM_ALIGNED(x_), *y = VM_ALIGNED(y_), *z = VM_ALIGNED(z_);
    float *dx = VM_ALIGNED(dx_), *dy = VM_ALIGNED(dy_), *dz = VM_ALIGNED(dz_);
    VM_FOR(i, n, {
        float a = x[i], b = y[i], c = z[i];
        unit3(&a, &b, &c);
        dx[i] = a, dy[i] = b, dz[i] = c;
    });
}

/* Unit copy of triple a into 3 slabs at d (0 where a is 0). */
static void unit(const VmCall *c, const VmSlab *a, float *d)
{
    int st = c->stride;
    unit_lanes(CMP(*a, 0), CMP(*a, 1), CMP(*a, 2), d, d + st, d + 2 * st, c->n);
}

/* The per-light weight w of each lane, -1 where the lane takes nothing
 * from the light (off, not lit, or outside the hemisphere of N):
 * diffuse N.Ln; specular the base N.normalize(Ln + V) of its power; phong
 * the base R.Ln with R = reflect(-V, N) = 2 (N.V) N - V. One function
 * each: gcc vectorises each loop alone. */
#define BASE_PARAMS                                                                      \
    const float *restrict lx_, const float *restrict ly_, const float *restrict lz_,      \
        const float *restrict nx_, const float *restrict ny_, const float *restrict nz_,  \
        const float *restrict vx_, const float *restrict vy_, const float *restrict vz_,  \
        const float *restrict litf_, const int32_t *restrict m_, float *restrict w_, int n
#define BASE_SLABS                                                                       \
    const float *lx = VM_ALIGNED(lx_), *ly = VM_ALIGNED(ly_), *lz = VM_ALIGNED(lz_);     \
    const float *nx = VM_ALIGNED(nx_), *ny = VM_ALIGNED(ny_), *nz = VM_ALIGNED(nz_);     \
    const float *vx = VM_ALIGNED(vx_), *vy = VM_ALIGNED(vy_), *vz = VM_ALIGNED(vz_);     \
    const float *litf = VM_ALIGNED(litf_);                                               \
    const int32_t *m = VM_ALIGNED(m_);                                                   \
    float *w = VM_ALIGNED(w_);                                                           \
    (void)vx, (void)vy, (void)vz
#define BASE_ON(i)                                                                       \
    float ndl = lx[i] * nx[i] + ly[i] * ny[i] + lz[i] * nz[i];                           \
    int32_t on = m[i] & vm_lane(litf[i] != 0.0f) & vm_lane(ndl >= 0.0f)

typedef void (*BaseFn)(BASE_PARAMS);

__attribute__((noinline)) static void diffuse_lanes(BASE_PARAMS)
{
    BASE_SLABS;
    VM_FOR(i, n, { BASE_ON(i); w[i] = vm_blend(-1.0f, ndl, on); });
}

__attribute__((noinline)) static void specular_lanes(BASE_PARAMS)
{
    BASE_SLABS;
    VM_FOR(i, n, {
        BASE_ON(i);
        float hx = lx[i] + vx[i], hy = ly[i] + vy[i], hz = lz[i] + vz[i];
        float hl2 = hx * hx + hy * hy + hz * hz;
        float inv = vm_blend(0.0f, 1.0f / sqrtf(hl2), vm_lane(hl2 > 0.0f));
        w[i] = vm_blend(-1.0f, fmax_((nx[i] * hx + ny[i] * hy + nz[i] * hz) * inv, 0.0f), on);
    });
}

__attribute__((noinline)) static void phong_lanes(BASE_PARAMS)
{
    BASE_SLABS;
    VM_FOR(i, n, {
        BASE_ON(i);
        float nv = nx[i] * vx[i] + ny[i] * vy[i] + nz[i] * vz[i];
        float b = (2.0f * nv * nx[i] - vx[i]) * lx[i] + (2.0f * nv * ny[i] - vy[i]) * ly[i] +
                  (2.0f * nv * nz[i] - vz[i]) * lz[i];
        w[i] = vm_blend(-1.0f, fmax_(b, 0.0f), on);
    });
}

static const BaseFn base_lanes[] = {diffuse_lanes, specular_lanes, phong_lanes};

/* d += Cl * w where w > 0, for the three components at once. */
__attribute__((noinline)) static void
accumulate_lanes(float *restrict d0_, float *restrict d1_, float *restrict d2_,
                 const float *restrict c0_, const float *restrict c1_, const float *restrict c2_,
                 const float *restrict w_, int n)
{
    float *d0 = VM_ALIGNED(d0_), *d1 = VM_ALIGNED(d1_), *d2 = VM_ALIGNED(d2_);
    const float *c0 = VM_ALIGNED(c0_), *c1 = VM_ALIGNED(c1_), *c2 = VM_ALIGNED(c2_);
    const float *w = VM_ALIGNED(w_);
    VM_FOR(i, n, {
        int32_t on = vm_lane(w[i] > 0.0f);
        d0[i] += vm_blend(0.0f, c0[i] * w[i], on);
        d1[i] += vm_blend(0.0f, c1[i] * w[i], on);
        d2[i] += vm_blend(0.0f, c2[i] * w[i], on);
    });
}

/* The lit-light sums of diffuse, specular and phong: N and V normalized
 * once, the direction to each light taken from the cache. Per light, a
 * vector pass computes the cosine (or the base of the power), a scalar
 * pass raises to the power only the lanes that need it, and a vector pass
 * accumulates. */
/* The numerator of specularbrdf's exponent: 8, or 1 where the host asks
 * for RISpec's printed form. */
static float specular_scale(const VmCall *c)
{
    float v[16];
    const char *s = NULL;
    if (c->svc && c->svc->query &&
        c->svc->query(c->host, VM_QUERY_OPTION, "shading:specularmodel", v, 16, &s) == 0 && s &&
        !strcmp(s, "rispec"))
        return 1.0f;
    return 8.0f;
}

/* Triple argument a as a varying slab: itself, or its one value
 * (BF_UNIFORM_ARGS) broadcast into the three slabs at d. */
static VmSlab varying_triple(const VmCall *c, const VmSlab *a, float *d)
{
    if (a->varying)
        return *a;
    VmSlab v = {.p = d, .cs = c->stride, .varying = 1, .ncomp = 3};
    for (int k = 0; k < 3; k++)
        lanes_of(c, a, k, d + (size_t)k * c->stride);
    return v;
}

/* specular's exponent scale / roughness, phong's size, at one lane. */
static float exponent(int model, float scale, float e)
{
    if (model == M_SPECULAR)
        return e > 0.0f ? scale / e : INFINITY;
    return e;
}

/* specular and phong take their uniform arguments as they are
 * (BF_UNIFORM_ARGS): a uniform exponent is worked out once, not lane by
 * lane, and a uniform N or V is broadcast here. */
static void light_sum(VmCall *c, int model)
{
    float *r[3] = {CMP(c->res, 0), CMP(c->res, 1), CMP(c->res, 2)};
    KLOOP(c, i, { PUT(r[0], i, 0.0f); PUT(r[1], i, 0.0f); PUT(r[2], i, 0.0f); });
    int nl = vm_lights_count(c->lights);
    if (nl == 0)
        return;
    int st = c->stride, n = c->n;
    float *nn = c->scratch + 3 * (size_t)st, *vv = c->scratch + 6 * (size_t)st;
    float *w = c->scratch + 9 * (size_t)st;
    VmSlab P = grid_P(c);
    VmSlab N = varying_triple(c, &c->args[0], c->scratch + 10 * (size_t)st);
    unit(c, &N, nn);
    if (model != M_DIFFUSE) {
        VmSlab V = varying_triple(c, &c->args[1], c->scratch + 13 * (size_t)st);
        unit(c, &V, vv);
    }
    float scale = model == M_SPECULAR ? specular_scale(c) : 1.0f;
    int skip = model == M_DIFFUSE ? VM_LIGHT_NONDIFFUSE : VM_LIGHT_NONSPECULAR;
    int one_ex = model != M_DIFFUSE && !c->args[2].varying;
    float ex1 = one_ex ? exponent(model, scale, c->args[2].p[0]) : 0.0f;
    for (int l = 0; l < nl; l++) {
        if (vm_lights_skips(c->lights, l, skip))
            continue;
        VmLightResult lr;
        fetch(c, l, "", &P, &N, VM_LIGHT_SOLID, &lr);
        if (lr.kind != VM_LIGHT_SOLID)
            continue;
        base_lanes[model](lr.Ln[0], lr.Ln[1], lr.Ln[2], nn, nn + st, nn + 2 * st, vv, vv + st, vv + 2 * st,
                   lr.litf, c->mask, w, n);
        if (model != M_DIFFUSE) {
            const float *ex = c->args[2].p;
            for (int i = 0; i < n; i++) {
                if (w[i] < 0.0f || w[i] >= 1.0f)
                    continue;
                float p = powf(w[i], one_ex ? ex1 : exponent(model, scale, ex[i]));
                w[i] = isfinite(p) ? p : 0.0f;
            }
        }
        accumulate_lanes(r[0], r[1], r[2], lr.Cl[0], lr.Cl[1], lr.Cl[2], w, n);
    }
}

void k_diffuse(VmCall *c) { light_sum(c, M_DIFFUSE); }
void k_specular(VmCall *c) { light_sum(c, M_SPECULAR); }
void k_phong(VmCall *c) { light_sum(c, M_PHONG); }

/* i0..2 L, i3..5 N, i6..8 V, i9 roughness, k0 the exponent's numerator */
KERNEL_LANES(specularbrdf, {
    float hx = i0[i] + i6[i], hy = i1[i] + i7[i], hz = i2[i] + i8[i];
    float hl = sqrtf(hx * hx + hy * hy + hz * hz);
    float d = hl > 0.0f ? (i3[i] * hx + i4[i] * hy + i5[i] * hz) / hl : 0.0f;
    d = fmax_(d, 0.0f);
    float e = i9[i] > 0.0f ? k0 / i9[i] : INFINITY;
    float w = d >= 1.0f ? 1.0f : powf(d, e);
    w = isfinite(w) ? w : 0.0f;
    PUT(o0, i, w); PUT(o1, i, w); PUT(o2, i, w);
})

void k_specularbrdf(VmCall *c) { RUN_LANES(c, specularbrdf, specular_scale(c), 0); }

/* Message passing: copy parameter v into the output argument when it has
 * the type the row declares for it; the result says whether it did. */
static void message(VmCall *c, const VmParamView *v, int found)
{
    VmSlab *o = &c->args[1];
    SlType want = sl_type_from_code(sl_builtins[c->row].sig[4]);
    int ok = found && v->type == want;
    if (ok && o->ncomp == 0)
        o->s = v->str;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        if (ok)
            for (int k = 0; k < o->ncomp; k++)
                o->p[k * o->cs + i] = v->vals[k * v->stride + (v->varying ? i : 0)];
        c->res.p[c->res.varying ? i : 0] = ok ? 1.0f : 0.0f;
    }
}

void k_lightsource(VmCall *c)
{
    VmParamView v;
    int found = c->args[0].s && vm_lights_output(c->lights, c->args[0].s, &v) == 0;
    message(c, &v, found);
}

void k_surface(VmCall *c)
{
    VmParamView v;
    int found = c->args[0].s && vm_exec_param(c->parent, c->args[0].s, 0, &v) == 0;
    message(c, &v, found);
}

void k_displacement(VmCall *c)
{
    VmParamView v;
    int found = c->args[0].s && vm_exec_param(c->displaced, c->args[0].s, 1, &v) == 0;
    message(c, &v, found);
}

void k_atmosphere(VmCall *c)
{
    VmParamView v = {0};
    message(c, &v, 0);
}
