/* kernels_geom.c: the geometry family of builtins: length, distance,
 * normalize, faceforward, reflect, rotate, the reading (comp, xcomp ...)
 * of triple components, then ptlined, refract, fresnel and the writing
 * (setcomp, setxcomp ...) of components. Each kernel's
 * comment states its result where the geometry degenerates: normalize(0)
 * is 0, a zero rotation axis returns Q and warns, refract is 0 under
 * total internal reflection, fresnel and ptlined are defined for zero
 * vectors and segments. */
#include <float.h>
#include <math.h>
#include <string.h>
#include "kernels_lanes.h"

KERNEL(k_length, PUT(o0, i, length3(i0[i], i1[i], i2[i])))

KERNEL(k_normalize,
       float x = i0[i]; float y = i1[i]; float z = i2[i];
       unit3(&x, &y, &z);
       PUT(o0, i, x); PUT(o1, i, y); PUT(o2, i, z))

/* faceforward(N, I): N turned to face against I, using N itself as the
 * reference: N when I . N < 0, else -N.  N = i0..i2, I = i3..i5 */
KERNEL(k_faceforward,
       float d = i3[i] * i0[i] + i4[i] * i1[i] + i5[i] * i2[i];
       float s = vm_blend(-1.0f, 1.0f, vm_lane(d < 0.0f));
       PUT(o0, i, s * i0[i]); PUT(o1, i, s * i1[i]); PUT(o2, i, s * i2[i]))

/* reflect(I, N) = I - 2 (I . N) N.  I = i0..i2, N = i3..i5 */
KERNEL(k_reflect,
       float d2 = 2.0f * (i0[i] * i3[i] + i1[i] * i4[i] + i2[i] * i5[i]);
       PUT(o0, i, i0[i] - d2 * i3[i]); PUT(o1, i, i1[i] - d2 * i4[i]);
       PUT(o2, i, i2[i] - d2 * i5[i]))

/* rotate(Q, angle, P0, P1): Q turned by angle radians about the axis
 * through P0 towards P1, right-handed (looking from P1 back to P0 a positive
 * angle turns counter-clockwise), by Rodrigues' formula. A point is turned
 * about the axis line; a vector or normal (rows v(vfpp), n(nfpp)) is a
 * direction and is turned about the axis direction only (k0 = 0). An axis
 * shorter than 1e-12 of the points' size leaves Q unchanged and warns once.
 * Q = i0..i2, angle = i3, P0 = i4..i6, P1 = i7..i9. rotate_one turns one
 * lane by the angle's cosine and sine; its mask is 0 where Q is kept. */
typedef struct { float x, y, z; int32_t ok; } Turned;
static inline __attribute__((always_inline)) Turned
rotate_one(float qx, float qy, float qz, float p0x, float p0y, float p0z, float p1x, float p1y,
           float p1z, float co, float si, float k0)
{
    float ax = p1x - p0x; float ay = p1y - p0y; float az = p1z - p0z;
    float len2 = ax * ax + ay * ay + az * az;
    float size2 = p0x * p0x + p0y * p0y + p0z * p0z + p1x * p1x + p1y * p1y + p1z * p1z;
    int32_t ok = vm_lane(len2 > 1e-24f * size2) & vm_lane(len2 > 0.0f);
    float inv = vm_blend(0.0f, 1.0f / sqrtf(vm_blend(1.0f, len2, ok)), ok);
    ax *= inv; ay *= inv; az *= inv;
    float ox = k0 * p0x; float oy = k0 * p0y; float oz = k0 * p0z;
    float px = qx - ox; float py = qy - oy; float pz = qz - oz;
    float dt = (ax * px + ay * py + az * pz) * (1.0f - co);
    return (Turned){vm_blend(qx, px * co + (ay * pz - az * py) * si + ax * dt + ox, ok),
                    vm_blend(qy, py * co + (az * px - ax * pz) * si + ay * dt + oy, ok),
                    vm_blend(qz, pz * co + (ax * py - ay * px) * si + az * dt + oz, ok), ok};
}

KERNEL_LANES(k_rotate,
    Turned r = rotate_one(i0[i], i1[i], i2[i], i4[i], i5[i], i6[i], i7[i], i8[i], i9[i],
                          safe_cos(i3[i]), safe_sin(i3[i]), k0);
    acc_ |= ~r.ok & on_;
    PUT(o0, i, r.x);
    PUT(o1, i, r.y);
    PUT(o2, i, r.z))

/* The same over a wide call's lanes with the angle's cosine and sine
 * given (co, si): the arithmetic in one vector loop, the libm calls
 * outside it. Q = q*, P0 = a*, P1 = b*, result r*; k0 as above. */
__attribute__((noinline)) static int32_t
rotate_lanes(const float *restrict qx_, const float *restrict qy_, const float *restrict qz_,
             const float *restrict ax_, const float *restrict ay_, const float *restrict az_,
             const float *restrict bx_, const float *restrict by_, const float *restrict bz_,
             const float *restrict co_, const float *restrict si_, float *restrict rx_,
             float *restrict ry_, float *restrict rz_, const int32_t *restrict m_, float k0, int n)
{
    const float *i0 = VM_ALIGNED(qx_), *i1 = VM_ALIGNED(qy_), *i2 = VM_ALIGNED(qz_);
    const float *i4 = VM_ALIGNED(ax_), *i5 = VM_ALIGNED(ay_), *i6 = VM_ALIGNED(az_);
    const float *i7 = VM_ALIGNED(bx_), *i8 = VM_ALIGNED(by_), *i9 = VM_ALIGNED(bz_);
    const float *cs = VM_ALIGNED(co_), *sn = VM_ALIGNED(si_);
    float *o0 = VM_ALIGNED(rx_), *o1 = VM_ALIGNED(ry_), *o2 = VM_ALIGNED(rz_);
    const int32_t *m = VM_ALIGNED(m_);
    int32_t acc_ = 0;
    VM_FOR(i, n, {
        const int32_t on_ = m[i];
        Turned r = rotate_one(i0[i], i1[i], i2[i], i4[i], i5[i], i6[i], i7[i], i8[i], i9[i],
                              cs[i], sn[i], k0);
        acc_ |= ~r.ok & on_;
        PUT(o0, i, r.x);
        PUT(o1, i, r.y);
        PUT(o2, i, r.z);
    });
    return acc_;
}

void k_rotate(VmCall *c)
{
    float is_point = sl_builtins[c->row].sig[0] == 'p' ? 1.0f : 0.0f;
    int32_t bad;
    if (c->stride == 1 || c->nargs != 4 || c->res.ncomp != 3) {
        bad = RUN_LANES(c, k_rotate, is_point, 0);
    } else {
        /* sincosf gives the bits of cosf and sinf, with one range reduction */
        float *co = c->scratch, *si = c->scratch + c->stride;
        const float *ang = c->args[1].p;
        for (int i = 0; i < c->n; i++) {
            float x = ang[i];
            co[i] = si[i] = 0.0f;
            if (c->mask[i] && isfinite(x))
                sincosf(x, &si[i], &co[i]);
        }
        const VmSlab *q = &c->args[0], *p0 = &c->args[2], *p1 = &c->args[3];
        bad = rotate_lanes(CMP(*q, 0), CMP(*q, 1), CMP(*q, 2), CMP(*p0, 0), CMP(*p0, 1),
                           CMP(*p0, 2), CMP(*p1, 0), CMP(*p1, 1), CMP(*p1, 2), co, si,
                           CMP(c->res, 0), CMP(c->res, 1), CMP(c->res, 2), c->mask, is_point,
                           c->n);
    }
    if (bad)
        vm_call_warn_once(c, "rotate: axis from P0 to P1 has zero length; Q returned unchanged");
}

/* comp(v, i): component i of v, i clamped to 0..2 (NaN reads 0). */
KERNEL(k_comp,
       float k = i3[i];
       PUT(o0, i, vm_blend(i0[i], vm_blend(i1[i], i2[i], vm_lane(k >= 2.0f)), vm_lane(k >= 1.0f))))

KERNEL(k_xcomp, PUT(o0, i, i0[i]))
KERNEL(k_ycomp, PUT(o0, i, i1[i]))
KERNEL(k_zcomp, PUT(o0, i, i2[i]))


/* distance(P, Q).  P = i0..i2, Q = i3..i5 */
KERNEL(k_distance,
       PUT(o0, i, length3(i0[i] - i3[i], i1[i] - i4[i], i2[i] - i5[i])))

/* ptlined(P0, P1, Q): the distance from Q to the segment P0 P1 (to P0
 * when the segment has zero length).  P0 = i0..i2, P1 = i3..i5, Q = i6..i8 */
KERNEL(k_ptlined,
       float ex = i3[i] - i0[i]; float ey = i4[i] - i1[i]; float ez = i5[i] - i2[i];
       float qx = i6[i] - i0[i]; float qy = i7[i] - i1[i]; float qz = i8[i] - i2[i];
       float len2 = ex * ex + ey * ey + ez * ez;
       float t = (qx * ex + qy * ey + qz * ez) / vm_blend(1.0f, len2, vm_lane(len2 > 0.0f));
       t = vm_blend(0.0f, clamp01(t), vm_lane(len2 > 0.0f));
       float dx = qx - t * ex; float dy = qy - t * ey; float dz = qz - t * ez;
       PUT(o0, i, sqrtf(dx * dx + dy * dy + dz * dz)))

/* faceforward(N, I, Nref): N when I . Nref < 0, else -N.
 * N = i0..i2, I = i3..i5, Nref = i6..i8 */
KERNEL(k_faceforward3,
       float d = i3[i] * i6[i] + i4[i] * i7[i] + i5[i] * i8[i];
       float s = vm_blend(-1.0f, 1.0f, vm_lane(d < 0.0f));
       PUT(o0, i, s * i0[i]); PUT(o1, i, s * i1[i]); PUT(o2, i, s * i2[i]))

/* refract(I, N, eta) = eta I - (eta (I.N) + sqrt(k)) N with
 * k = 1 - eta^2 (1 - (I.N)^2), as RISpec; 0 on total internal reflection
 * (k < 0, or k overflowing). I and N are used as given (unit length for a
 * unit result). */
/* eta beyond 1e18 is 1e18, so eta^2 stays finite */
static inline float refract_k(float idn, float eta)
{
    eta = fmin_(fabsf(eta), 1e18f);
    return 1.0f - eta * eta * (1.0f - idn * idn);
}

#define REFRACT_INTO(ox, oy, oz, ix, iy, iz, nx, ny, nz, eta)                 \
    float idn_ = ix * nx + iy * ny + iz * nz;                                 \
    float k_ = refract_k(idn_, eta);                                          \
    int32_t ok_ = vm_lane(k_ >= 0.0f) & vm_lane(k_ <= FLT_MAX);               \
    float b_ = eta * idn_ + sqrtf(vm_blend(0.0f, k_, ok_));                   \
    float ox = vm_blend(0.0f, eta * ix - b_ * nx, ok_);                       \
    float oy = vm_blend(0.0f, eta * iy - b_ * ny, ok_);                       \
    float oz = vm_blend(0.0f, eta * iz - b_ * nz, ok_)

/* I = i0..i2, N = i3..i5, eta = i6 */
KERNEL(k_refract,
       REFRACT_INTO(tx, ty, tz, i0[i], i1[i], i2[i], i3[i], i4[i], i5[i], i6[i]);
       PUT(o0, i, tx); PUT(o1, i, ty); PUT(o2, i, tz))

/* fresnel(I, N, eta, Kr, Kt [, R, T]): the reflected and transmitted
 * fractions of unpolarised light by the Fresnel equations for a
 * dielectric, eta the ratio of the index on I's side to the index
 * entered. The angle comes from the normalised I and N, with
 * cos(i) = |I.N| (a back-facing N is taken as facing I); under total
 * internal reflection, or at exactly grazing incidence with eta = 1,
 * Kr = 1; a negative eta reads as |eta|. Kt = 1 - Kr. R and T are reflect(I, N) and refract(I, N, eta)
 * of the arguments as given. Zero-length I or N read as grazing. */
static inline float fresnel_kr(float ix, float iy, float iz, float nx, float ny, float nz, float eta)
{
    eta = fmin_(fabsf(eta), 1e18f);          /* eta^2 stays finite */
    float li = ix * ix + iy * iy + iz * iz, ln = nx * nx + ny * ny + nz * nz;
    float den = sqrtf(li * ln);
    float ci = den > 0.0f ? fabsf(ix * nx + iy * ny + iz * nz) / den : 0.0f;
    ci = fmin_(ci, 1.0f);
    float st2 = eta * eta * (1.0f - ci * ci);
    if (!(st2 < 1.0f))
        return isnan(st2) ? st2 : 1.0f;
    float ct = sqrtf(1.0f - st2);
    float ds = eta * ci + ct, dp = ci + eta * ct;
    float rs = ds != 0.0f ? (eta * ci - ct) / ds : 1.0f;
    float rp = dp != 0.0f ? (ci - eta * ct) / dp : 1.0f;
    return fmin_(0.5f * (rs * rs + rp * rp), 1.0f);
}

/* outputs Kr = o0, Kt = o1 */
KERNEL(k_fresnel,
       float kr = fresnel_kr(i0[i], i1[i], i2[i], i3[i], i4[i], i5[i], i6[i]);
       PUT(o0, i, kr); PUT(o1, i, 1.0f - kr))

/* outputs Kr = o0, Kt = o1, R = o2..o4, T = o5..o7 */
KERNEL(k_fresnel_rt,
       float kr = fresnel_kr(i0[i], i1[i], i2[i], i3[i], i4[i], i5[i], i6[i]);
       PUT(o0, i, kr); PUT(o1, i, 1.0f - kr);
       float d2 = 2.0f * (i0[i] * i3[i] + i1[i] * i4[i] + i2[i] * i5[i]);
       PUT(o2, i, i0[i] - d2 * i3[i]); PUT(o3, i, i1[i] - d2 * i4[i]);
       PUT(o4, i, i2[i] - d2 * i5[i]);
       REFRACT_INTO(tx, ty, tz, i0[i], i1[i], i2[i], i3[i], i4[i], i5[i], i6[i]);
       PUT(o5, i, tx); PUT(o6, i, ty); PUT(o7, i, tz))

/* setxcomp(P, x) ...: the output argument is read and written: P = o0..o2,
 * the value i0. setcomp(P, k, x): component k (clamped to 0..2, NaN
 * reads 0, as comp) set to x = i1, k = i0. */
KERNEL(k_setxcomp, PUT(o0, i, i0[i]))
KERNEL(k_setycomp, PUT(o1, i, i0[i]))
KERNEL(k_setzcomp, PUT(o2, i, i0[i]))
KERNEL(k_setcomp,
       float k = i0[i]; float x = i1[i];
       int32_t c2 = vm_lane(k >= 2.0f), c1 = vm_lane(k >= 1.0f) & ~c2, c0 = ~(c1 | c2);
       PUT(o0, i, vm_blend(o0[i], x, c0)); PUT(o1, i, vm_blend(o1[i], x, c1));
       PUT(o2, i, vm_blend(o2[i], x, c2)))
