/* trace_avx512.c: the ray service's any-hit set-up (trace.c's unit_dir
 * and any_prep) sixteen lanes at a time in AVX-512, the same operations in
 * the same order, so the same rays to the bit. Compiled for AVX-512
 * whatever the build's flags; trace.c calls it only where the BVH's own
 * traversal is AVX-512 (a processor that has it). Empty elsewhere than
 * x86-64. */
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

int trace_prep_avx512(const float *const o[3], const float *const d[3], const unsigned char *mask, int n,
                      float bias, const StartPoint *sp, float *const org[3], float *const dir[3],
                      uint32_t *own, float *own_tmin, float *lead, unsigned char *good)
{
    const __m512 zero = _mm512_setzero_ps(), inf = _mm512_set1_ps(INFINITY), vbias = _mm512_set1_ps(bias);
    const int start = sp && sp->ok;
    __m512 P[3], un[3], side[3], org0[3], org1[3], step0[3], step1[3];
    for (int a = 0; a < 3 && start; a++) {
        P[a] = _mm512_set1_ps(sp->P[a]);
        un[a] = _mm512_set1_ps(sp->un[a]);
        side[a] = _mm512_set1_ps(sp->side[a]);
        org0[a] = _mm512_set1_ps(sp->org[0][a]);
        org1[a] = _mm512_set1_ps(sp->org[1][a]);
        step0[a] = _mm512_set1_ps(sp->step[0][a]);
        step1[a] = _mm512_set1_ps(sp->step[1][a]);
    }
    int left = 0;
    for (int j = 0; j < n; j += 16) {
        const int cnt = n - j < 16 ? n - j : 16;
        const __mmask16 lanes = (__mmask16)((1u << cnt) - 1);
        unsigned char mb[16] = { 0 };
        memcpy(mb, mask + j, (size_t)cnt);
        __mmask16 active = _mm512_cmp_epi32_mask(_mm512_cvtepu8_epi32(_mm_loadu_si128((const __m128i *)mb)),
                                                 _mm512_setzero_si512(), _MM_CMPINT_NE) & lanes;
        __m512 vo[3], vd[3], u[3];
        for (int a = 0; a < 3; a++) {
            vo[a] = _mm512_maskz_loadu_ps(lanes, o[a] + j);
            vd[a] = _mm512_maskz_loadu_ps(lanes, d[a] + j);
        }
        /* unit_dir's common case, and a finite origin */
        __m512 l2 = dot3(vd, vd);
        __mmask16 ok = active & _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e-30f), _CMP_GT_OQ) &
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
        if (start) {
            __mmask16 at = _mm512_cmp_ps_mask(vo[0], P[0], _CMP_EQ_OQ) &
                           _mm512_cmp_ps_mask(vo[1], P[1], _CMP_EQ_OQ) &
                           _mm512_cmp_ps_mask(vo[2], P[2], _CMP_EQ_OQ);
            __m512 dn = dot3(un, u);
            if (sp->own != UINT32_MAX) {
                /* fabsf(dn) > min ? fabsf(dn) : min, a NaN giving min */
                __m512 cosine = _mm512_max_ps(_mm512_abs_ps(dn), _mm512_set1_ps(TRACE_OWN_MIN_COS));
                vown = _mm512_mask_mov_epi32(vown, at, _mm512_set1_epi32((int)sp->own));
                vown_tmin = _mm512_mask_mov_ps(vown_tmin, at, _mm512_div_ps(_mm512_set1_ps(sp->own_tol2), cosine));
            }
            if (sp->has_side && sp->sn != 0) {
                __m512 sd = dot3(side, u);
                __mmask16 sdneg = _mm512_cmp_ps_mask(sd, zero, _CMP_LT_OQ);
                __mmask16 same = sp->sn < 0 ? sdneg : (__mmask16)~sdneg;
                __mmask16 set = _mm512_cmp_ps_mask(sd, zero, _CMP_NEQ_UQ);
                __m512 flip = _mm512_mask_mov_ps(_mm512_set1_ps(-1.0f), same, _mm512_set1_ps(1.0f));
                dn = _mm512_mask_mov_ps(dn, set, flip);
            }
            __mmask16 s1 = _mm512_cmp_ps_mask(dn, zero, _CMP_LT_OQ);
            __m512 l = zero;
            for (int a = 0; a < 3; a++) {
                ro[a] = _mm512_mask_mov_ps(ro[a], at, _mm512_mask_mov_ps(org0[a], s1, org1[a]));
                l = _mm512_add_ps(l, _mm512_mul_ps(_mm512_mask_mov_ps(step0[a], s1, step1[a]), u[a]));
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
