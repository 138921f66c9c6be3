/* tribvh_generic.c: the traversal of tribvh_body.h in portable C, for
 * processors without AVX2: eight-lane vectors as arrays and every
 * operation a loop over the lanes (which the compiler vectorises as far as
 * the target allows). */
#include <string.h>
#include "tribvh_impl.h"

typedef struct {
    float f[8];
} V;

static inline V v_load(const float *p)
{
    V v;
    memcpy(v.f, p, sizeof v.f);
    return v;
}

static inline void v_store(float *p, V v)
{
    memcpy(p, v.f, sizeof v.f);
}

static inline V v_set1(float x)
{
    V v;
    for (int l = 0; l < 8; l++)
        v.f[l] = x;
    return v;
}

#define TRIBVH_OP(name, expr)                       \
    static inline V name(V a, V b)                  \
    {                                               \
        V r;                                        \
        for (int l = 0; l < 8; l++)                 \
            r.f[l] = expr;                          \
        return r;                                   \
    }
TRIBVH_OP(v_add, a.f[l] + b.f[l])
TRIBVH_OP(v_sub, a.f[l] - b.f[l])
TRIBVH_OP(v_mul, a.f[l] * b.f[l])
TRIBVH_OP(v_div, a.f[l] / b.f[l])
TRIBVH_OP(v_min, a.f[l] < b.f[l] ? a.f[l] : b.f[l])
TRIBVH_OP(v_max, a.f[l] > b.f[l] ? a.f[l] : b.f[l])
#undef TRIBVH_OP

#define TRIBVH_CMP(name, op)                        \
    static inline unsigned name(V a, V b)           \
    {                                               \
        unsigned m = 0;                             \
        for (int l = 0; l < 8; l++)                 \
            m |= (unsigned)(a.f[l] op b.f[l]) << l;     \
        return m;                                   \
    }
TRIBVH_CMP(m_le, <=)
TRIBVH_CMP(m_lt, <)
TRIBVH_CMP(m_gt, >)
TRIBVH_CMP(m_eq, ==)
#undef TRIBVH_CMP

static inline int pack_hits(unsigned m, V tn, const uint32_t *child, float *tt, uint32_t *cc)
{
    int k = 0;
    while (m) {
        int l = __builtin_ctz(m);
        m &= m - 1;
        tt[k] = tn.f[l];
        cc[k++] = child[l];
    }
    return k;
}

#define TRIBVH_FN(name) tribvh_##name##_generic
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
