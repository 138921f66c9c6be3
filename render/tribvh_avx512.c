/* tribvh_avx512.c: the traversal of tribvh_body.h with AVX-512 (F and VL)
 * on 256-bit vectors: compares write mask registers directly and the
 * children a ray enters are packed to the front by compresses. Compiled for
 * AVX-512 whatever the build's flags; tribvh.c calls it only on a
 * processor that has it. Empty elsewhere than x86-64. */
#include "tribvh_impl.h"

#if defined(__x86_64__)
#pragma GCC target("avx2,avx512f,avx512vl")
#include <immintrin.h>

typedef __m256 V;

static inline V v_load(const float *p) { return _mm256_load_ps(p); }
static inline void v_store(float *p, V v) { _mm256_storeu_ps(p, v); }
static inline V v_set1(float x) { return _mm256_set1_ps(x); }
static inline V v_add(V a, V b) { return _mm256_add_ps(a, b); }
static inline V v_sub(V a, V b) { return _mm256_sub_ps(a, b); }
static inline V v_mul(V a, V b) { return _mm256_mul_ps(a, b); }
static inline V v_div(V a, V b) { return _mm256_div_ps(a, b); }
static inline V v_min(V a, V b) { return _mm256_min_ps(a, b); }
static inline V v_max(V a, V b) { return _mm256_max_ps(a, b); }
static inline unsigned m_le(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_LE_OQ); }
static inline unsigned m_lt(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_LT_OQ); }
static inline unsigned m_gt(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_GT_OQ); }
static inline unsigned m_eq(V a, V b) { return _mm256_cmp_ps_mask(a, b, _CMP_EQ_OQ); }

static inline int pack_hits(unsigned m, V tn, const uint32_t *child, float *tt, uint32_t *cc)
{
    _mm256_storeu_ps(tt, _mm256_maskz_compress_ps((__mmask8)m, tn));
    _mm256_storeu_si256((__m256i *)cc, _mm256_maskz_compress_epi32(
                            (__mmask8)m, _mm256_load_si256((const __m256i *)child)));
    return __builtin_popcount(m);
}

#define TRIBVH_FN(name) tribvh_##name##_avx512
#include "tribvh_body.h"
#endif
