/* trace_avx512.c: the ray service's any-hit set-up (trace.c's unit_dir,
 * start_point and any_prep) sixteen lanes at a time in AVX-512, the same
 * operations in the same order, so the same rays to the bit. Compiled for
 * AVX-512 whatever the build's flags; trace.c calls it only where the
 * BVH's own traversal is AVX-512 (a processor that has it). Empty
 * elsewhere than x86-64. */
#include <float.h>
#include <math.h>
#include <string.h>
#include "trace_prep.h"

#if defined(__x86_64__)
#pragma GCC target("avx2,avx512f,avx512vl")
#include <immintrin.h>

static inline __m512 dot3(const __m512 a[3], const __m512 b[3])
{
    return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(a[0], b[0]), _mm512_mul_ps(a[1], b[1])),
                         _mm512_mul_ps(a[2], b[2]));
}

/* StartPoint's numbers for sixteen lanes: ok the lanes that start on
 * their surface, snz those whose side normal has a non-zero sn, own_ok
 * those with an own primitive. */
typedef struct {
    __m512 P[3], un[3], side[3], sn, org[2][3], step[2][3], own_tol2;
    __m512i own;
    __mmask16 ok, snz, own_ok;
} StartLanes;

static void start_broadcast(const StartPoint *sp, StartLanes *s)
{
    memset(s, 0, sizeof *s);
    s->ok = sp && sp->ok ? 0xffff : 0;
    if (!s->ok)
        return;
    for (int a = 0; a < 3; a++) {
        s->P[a] = _mm512_set1_ps(sp->P[a]);
        s->un[a] = _mm512_set1_ps(sp->un[a]);
        s->side[a] = _mm512_set1_ps(sp->side[a]);
        for (int k = 0; k < 2; k++) {
            s->org[k][a] = _mm512_set1_ps(sp->org[k][a]);
            s->step[k][a] = _mm512_set1_ps(sp->step[k][a]);
        }
    }
    s->sn = _mm512_set1_ps(sp->sn);
    s->snz = sp->has_side && sp->sn != 0 ? 0xffff : 0;
    s->own_ok = sp->own != UINT32_MAX ? 0xffff : 0;
    s->own = _mm512_set1_epi32((int)sp->own);
    s->own_tol2 = _mm512_set1_ps(sp->own_tol2);
}

/* start_point for points i .. i + 16 of ps->st (lanes of `lanes`); *left
 * gets the lanes whose normal unit_dir would rescale (left to the scalar
 * code). */
static void start_lanes(const PrepStart *ps, int i, __mmask16 lanes, StartLanes *s, __mmask16 *left)
{
    const TraceStart *st = ps->st;
    const __m512 zero = _mm512_setzero_ps(), inf = _mm512_set1_ps(INFINITY);
    __mmask16 ok = lanes;
    if (i + 16 > st->n)
        ok &= st->n > i ? (__mmask16)((1u << (st->n - i)) - 1) : 0;
    __m512 n[3], w[3];
    for (int a = 0; a < 3; a++) {
        s->P[a] = _mm512_maskz_loadu_ps(ok, st->P[a] + i);
        n[a] = _mm512_maskz_loadu_ps(ok, st->nrm[a] + i);
    }
    __m512 l2 = dot3(n, n);
    __mmask16 fast = _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e-30f), _CMP_GT_OQ) &
                     _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e30f), _CMP_LT_OQ);
    *left = ok & ~fast;
    ok &= fast;
    __m512 il = _mm512_div_ps(_mm512_set1_ps(1.0f), _mm512_sqrt_ps(l2));
    for (int a = 0; a < 3; a++)
        s->un[a] = _mm512_mul_ps(n[a], il);
    /* coord_eps */
    __m512 m = _mm512_max_ps(_mm512_abs_ps(s->P[0]), _mm512_abs_ps(s->P[1]));
    m = _mm512_max_ps(_mm512_abs_ps(s->P[2]), m);
    __m512 cw = _mm512_max_ps(m, _mm512_set1_ps(ps->tw));
    __m512 eps = _mm512_mul_ps(_mm512_set1_ps(32.0f * FLT_EPSILON), _mm512_max_ps(cw, _mm512_set1_ps(1e-6f)));
    __m512 off = _mm512_max_ps(_mm512_set1_ps(st->offset), eps);
    ok &= _mm512_cmp_ps_mask(_mm512_abs_ps(off), inf, _CMP_LT_OQ);
    /* the own primitive */
    s->own = _mm512_set1_epi32(-1);
    s->own_tol2 = zero;
    s->own_ok = 0;
    if (st->prim) {
        __m512i own = _mm512_maskz_loadu_epi32(ok, st->prim + i);
        __mmask16 in = ok & _mm512_cmp_epi32_mask(own, _mm512_setzero_si512(), _MM_CMPINT_NLT) &
                       _mm512_cmp_epi32_mask(own, _mm512_set1_epi32(ps->nprims), _MM_CMPINT_LT);
        __m512 tol = _mm512_mask_i32gather_ps(zero, in, own, ps->prim_tol, 4);
        s->own_ok = in & _mm512_cmp_ps_mask(tol, zero, _CMP_GT_OQ);
        s->own = _mm512_mask_mov_epi32(s->own, s->own_ok, own);
        s->own_tol2 = _mm512_maskz_mul_ps(s->own_ok, _mm512_set1_ps(2.0f), tol);
    }
    s->snz = 0;
    if (st->side[0]) {
        for (int a = 0; a < 3; a++)
            s->side[a] = _mm512_maskz_loadu_ps(ok, st->side[a] + i);
        s->sn = dot3(s->side, s->un);
        s->snz = _mm512_cmp_ps_mask(s->sn, zero, _CMP_NEQ_UQ);
    } else {
        s->sn = zero;
        for (int a = 0; a < 3; a++)
            s->side[a] = zero;
    }
    /* start_inward */
    for (int a = 0; a < 3; a++)
        w[a] = st->in[0] ? _mm512_maskz_loadu_ps(ok, st->in[a] + i) : zero;
    if (st->in[0]) {
        __m512 l = _mm512_sqrt_ps(dot3(w, w));
        __mmask16 fin = _mm512_cmp_ps_mask(_mm512_abs_ps(l), inf, _CMP_LT_OQ);
        __m512 four = _mm512_mul_ps(_mm512_set1_ps(4.0f), eps);
        __mmask16 grow = fin & _mm512_cmp_ps_mask(l, zero, _CMP_GT_OQ) & _mm512_cmp_ps_mask(l, four, _CMP_LT_OQ);
        __m512 f = _mm512_div_ps(four, l);
        for (int a = 0; a < 3; a++)
            w[a] = _mm512_maskz_mov_ps(fin, _mm512_mask_mul_ps(w[a], grow, w[a], f));
    }
    for (int k = 0; k < 2; k++) {
        __m512 side = k ? _mm512_sub_ps(zero, off) : off;
        for (int a = 0; a < 3; a++) {
            s->org[k][a] = _mm512_add_ps(_mm512_add_ps(s->P[a], _mm512_mul_ps(side, s->un[a])), w[a]);
            s->step[k][a] = _mm512_sub_ps(s->org[k][a], s->P[a]);
        }
    }
    s->ok = ok;
}

int trace_prep_avx512(const float *const o[3], const float *const d[3], const unsigned char *mask, int n,
                      float bias, const PrepStart *ps, float *const org[3], float *const dir[3],
                      uint32_t *own, float *own_tmin, float *lead, unsigned char *good)
{
    const __m512 zero = _mm512_setzero_ps(), inf = _mm512_set1_ps(INFINITY), vbias = _mm512_set1_ps(bias);
    StartLanes s;
    const int each = ps && !ps->sp && ps->st;
    start_broadcast(ps ? ps->sp : NULL, &s);
    int left = 0;
    for (int j = 0; j < n; j += 16) {
        const int cnt = n - j < 16 ? n - j : 16;
        const __mmask16 lanes = (__mmask16)((1u << cnt) - 1);
        unsigned char mb[16] = { 0 };
        memcpy(mb, mask + j, (size_t)cnt);
        __mmask16 active = _mm512_cmp_epi32_mask(_mm512_cvtepu8_epi32(_mm_loadu_si128((const __m128i *)mb)),
                                                 _mm512_setzero_si512(), _MM_CMPINT_NE) & lanes;
        __mmask16 rescale = 0;
        if (each)
            start_lanes(ps, ps->first + j, active, &s, &rescale);
        __m512 vo[3], vd[3], u[3];
        for (int a = 0; a < 3; a++) {
            vo[a] = _mm512_maskz_loadu_ps(lanes, o[a] + j);
            vd[a] = _mm512_maskz_loadu_ps(lanes, d[a] + j);
        }
        /* unit_dir's common case, and a finite origin */
        __m512 l2 = dot3(vd, vd);
        __mmask16 ok = active & ~rescale & _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e-30f), _CMP_GT_OQ) &
                       _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e30f), _CMP_LT_OQ);
        for (int a = 0; a < 3; a++)
            ok &= _mm512_cmp_ps_mask(_mm512_abs_ps(vo[a]), inf, _CMP_LT_OQ);
        __m512 il = _mm512_div_ps(_mm512_set1_ps(1.0f), _mm512_sqrt_ps(l2));
        for (int a = 0; a < 3; a++)
            u[a] = _mm512_mul_ps(vd[a], il);
        /* any_prep: from the point's origin on its side where the lane
         * leaves the point, else from its own moved by the bias */
        __m512 ro[3], vlead = vbias, vown_tmin = zero;
        __m512i vown = _mm512_set1_epi32(-1);
        for (int a = 0; a < 3; a++)
            ro[a] = _mm512_add_ps(vo[a], _mm512_mul_ps(vbias, u[a]));
        if (s.ok) {
            __mmask16 at = s.ok & _mm512_cmp_ps_mask(vo[0], s.P[0], _CMP_EQ_OQ) &
                           _mm512_cmp_ps_mask(vo[1], s.P[1], _CMP_EQ_OQ) &
                           _mm512_cmp_ps_mask(vo[2], s.P[2], _CMP_EQ_OQ);
            __m512 dn = dot3(s.un, u);
            __mmask16 mine = at & s.own_ok;
            if (mine) {
                /* fabsf(dn) > min ? fabsf(dn) : min, a NaN giving min */
                __m512 cosine = _mm512_max_ps(_mm512_abs_ps(dn), _mm512_set1_ps(TRACE_OWN_MIN_COS));
                vown = _mm512_mask_mov_epi32(vown, mine, s.own);
                vown_tmin = _mm512_mask_mov_ps(vown_tmin, mine, _mm512_div_ps(s.own_tol2, cosine));
            }
            if (s.snz) {
                __m512 sd = dot3(s.side, u);
                __mmask16 sdneg = _mm512_cmp_ps_mask(sd, zero, _CMP_LT_OQ);
                __mmask16 snneg = _mm512_cmp_ps_mask(s.sn, zero, _CMP_LT_OQ);
                __mmask16 same = (__mmask16)~(sdneg ^ snneg);
                __mmask16 set = s.snz & _mm512_cmp_ps_mask(sd, zero, _CMP_NEQ_UQ);
                __m512 flip = _mm512_mask_mov_ps(_mm512_set1_ps(-1.0f), same, _mm512_set1_ps(1.0f));
                dn = _mm512_mask_mov_ps(dn, set, flip);
            }
            __mmask16 s1 = _mm512_cmp_ps_mask(dn, zero, _CMP_LT_OQ);
            __m512 l = zero;
            for (int a = 0; a < 3; a++) {
                ro[a] = _mm512_mask_mov_ps(ro[a], at, _mm512_mask_mov_ps(s.org[0][a], s1, s.org[1][a]));
                l = _mm512_add_ps(l, _mm512_mul_ps(_mm512_mask_mov_ps(s.step[0][a], s1, s.step[1][a]), u[a]));
            }
            vlead = _mm512_mask_mov_ps(vlead, at, l);
        }
        for (int a = 0; a < 3; a++) {
            _mm512_mask_storeu_ps(org[a] + j, lanes, ro[a]);
            _mm512_mask_storeu_ps(dir[a] + j, lanes, u[a]);
        }
        _mm512_mask_storeu_epi32(own + j, lanes, vown);
        _mm512_mask_storeu_ps(own_tmin + j, lanes, vown_tmin);
        _mm512_mask_storeu_ps(lead + j, lanes, vlead);
        unsigned char gb[16];
        _mm_storeu_si128((__m128i *)gb, _mm512_cvtepi32_epi8(_mm512_maskz_mov_epi32(ok, _mm512_set1_epi32(1))));
        memcpy(good + j, gb, (size_t)cnt);
        left += cnt - __builtin_popcount(ok);
    }
    return left;
}
#endif
