/* tribvh_avx2.c: the traversal of tribvh_body.h in AVX2: one 256-bit
 * operation per plane of a node's eight boxes and per step of the
 * watertight test over a leaf's eight triangles, lane masks by movemask.
 * Compiled for AVX2 whatever the build's flags; tribvh.c calls it only on
 * a processor that has it. Empty elsewhere than x86-64. */
#include "tribvh_impl.h"

#if defined(__x86_64__)
#pragma GCC target("avx2")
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
static inline unsigned m_le(V a, V b) { return (unsigned)_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_LE_OQ)); }
static inline unsigned m_lt(V a, V b) { return (unsigned)_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_LT_OQ)); }
static inline unsigned m_gt(V a, V b) { return (unsigned)_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_GT_OQ)); }
static inline unsigned m_eq(V a, V b) { return (unsigned)_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_EQ_OQ)); }

static inline int pack_hits(unsigned m, V tn, const uint32_t *child, float *tt, uint32_t *cc)
{
    float t[8];
    _mm256_storeu_ps(t, tn);
    int k = 0;
    while (m) {
        int l = __builtin_ctz(m);
        m &= m - 1;
        tt[k] = t[l];
        cc[k++] = child[l];
    }
    return k;
}

#define TRIBVH_FN(name) tribvh_##name##_avx2
#include "tribvh_body.h"

void TRIBVH_FN(any_rays)(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                         unsigned char *out, TriBvhPlan *plan)
{
    (void)plan;
    trace_rays_each(tb, r, n, t, hit, out);
}

void TRIBVH_FN(closest_batch)(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out)
{
    trace_each(tb, rays, n, hit, out, 0);
}
#endif
