/* tribvh_body.h: the traversal of tribvh.h, instantiated once per
 * instruction set. The file that includes it defines the vector type V
 * (eight floats) and its operations: v_load (32-byte aligned), v_store,
 * v_set1, v_add, v_sub, v_mul, v_div, v_min, v_max, the compares m_le,
 * m_lt, m_gt and m_eq (a lane mask, bit l for lane l), pack_hits (the
 * lanes of a mask compressed to the front of two arrays), and TRIBVH_FN,
 * which names the two entry points.
 *
 * A node's eight boxes are tested as pbrt's slab test, near planes chosen
 * by the sign of the direction, far distances widened by TRIBVH_SLAB_GROW
 * and entry distances narrowed by TRIBVH_ENTRY_SHRINK; along an axis the
 * ray does not move, a box is entered when its slab holds the origin.
 * The children hit are pushed in order of entry distance, the nearest
 * taken next; a popped entry is skipped when it starts beyond the nearest
 * hit found so far. A leaf's triangles go through the watertight test
 * lane by lane in tribvh_tri_scalar's operations and order; a lane with an
 * edge function exactly zero is redone by tribvh_tri_scalar itself. Among
 * the hits the least (distance, index) is kept, so the answer is the same
 * whatever order the leaves come in. */

/* node_hits for a ray with no direction along some axis: there the slab
 * test's clamped reciprocal would put the exit of a box whose face plane
 * holds the origin at distance 0, so along such an axis a child is entered
 * when its slab holds the origin, at any distance. */
static unsigned node_hits_flat(const TriBvhNode *n, const TriRayPre *r, const V o[3],
                               const V inv[3], V tmin, V tmax, V *tn)
{
    V nr[3], fr[3];
    unsigned inside = (1u << TRIBVH_WIDTH) - 1;
    for (int a = 0; a < 3; a++) {
        if (r->flat >> a & 1) {
            inside &= m_le(v_load(n->b[0][a]), o[a]) & m_le(o[a], v_load(n->b[1][a]));
            nr[a] = v_set1(-INFINITY);
            fr[a] = v_set1(INFINITY);
        } else {
            nr[a] = v_mul(v_sub(v_load(n->b[r->near[a]][a]), o[a]), inv[a]);
            fr[a] = v_mul(v_sub(v_load(n->b[1 - r->near[a]][a]), o[a]), inv[a]);
        }
    }
    V t0 = v_mul(v_max(v_max(v_max(nr[0], nr[1]), nr[2]), tmin), v_set1(TRIBVH_ENTRY_SHRINK));
    V t1 = v_min(v_mul(v_min(v_min(fr[0], fr[1]), fr[2]), v_set1(TRIBVH_SLAB_GROW)), tmax);
    *tn = t0;
    return m_le(t0, t1) & inside;
}

/* The children of n the ray enters within [tmin, tmax], and their entry
 * distances in *tn. */
__attribute__((always_inline))
static inline unsigned node_hits(const TriBvhNode *n, const TriRayPre *r, const V o[3],
                                 const V inv[3], V tmin, V tmax, V *tn)
{
    if (r->flat)
        return node_hits_flat(n, r, o, inv, tmin, tmax, tn);
    const char *base = (const char *)n;
    V nx = v_mul(v_sub(v_load((const float *)(base + r->near_off[0])), o[0]), inv[0]);
    V ny = v_mul(v_sub(v_load((const float *)(base + r->near_off[1])), o[1]), inv[1]);
    V nz = v_mul(v_sub(v_load((const float *)(base + r->near_off[2])), o[2]), inv[2]);
    V fx = v_mul(v_sub(v_load((const float *)(base + r->far_off[0])), o[0]), inv[0]);
    V fy = v_mul(v_sub(v_load((const float *)(base + r->far_off[1])), o[1]), inv[1]);
    V fz = v_mul(v_sub(v_load((const float *)(base + r->far_off[2])), o[2]), inv[2]);
    V t0 = v_mul(v_max(v_max(v_max(nx, ny), nz), tmin), v_set1(TRIBVH_ENTRY_SHRINK));
    V t1 = v_min(v_mul(v_min(v_min(fx, fy), fz), v_set1(TRIBVH_SLAB_GROW)), tmax);
    *tn = t0;
    return m_le(t0, t1);
}

/* The lanes of the leaf (of `valid` triangles) the ray meets in
 * (tmin, tmax], their distances in t[]. */
__attribute__((always_inline))
static inline unsigned leaf_hits(const TriBvhLeaf *lf, unsigned valid, const TriRayPre *r,
                                 float tmin, float tmax, float *t)
{
    const int kx = r->kx, ky = r->ky, kz = r->kz;
    V okx = v_set1(r->org[kx]), oky = v_set1(r->org[ky]), okz = v_set1(r->org[kz]);
    V sx = v_set1(r->sx), sy = v_set1(r->sy);
    V az = v_sub(v_load(lf->v[0][kz]), okz);
    V bz = v_sub(v_load(lf->v[1][kz]), okz);
    V cz = v_sub(v_load(lf->v[2][kz]), okz);
    V ax = v_sub(v_sub(v_load(lf->v[0][kx]), okx), v_mul(sx, az));
    V ay = v_sub(v_sub(v_load(lf->v[0][ky]), oky), v_mul(sy, az));
    V bx = v_sub(v_sub(v_load(lf->v[1][kx]), okx), v_mul(sx, bz));
    V by = v_sub(v_sub(v_load(lf->v[1][ky]), oky), v_mul(sy, bz));
    V cx = v_sub(v_sub(v_load(lf->v[2][kx]), okx), v_mul(sx, cz));
    V cy = v_sub(v_sub(v_load(lf->v[2][ky]), oky), v_mul(sy, cz));
    V u = v_sub(v_mul(cx, by), v_mul(cy, bx));
    V v = v_sub(v_mul(ax, cy), v_mul(ay, cx));
    V w = v_sub(v_mul(bx, ay), v_mul(by, ax));
    V zero = v_set1(0.0f);
    unsigned edge = (m_eq(u, zero) | m_eq(v, zero) | m_eq(w, zero)) & valid;
    unsigned neg = m_lt(u, zero) | m_lt(v, zero) | m_lt(w, zero);
    unsigned pos = m_gt(u, zero) | m_gt(v, zero) | m_gt(w, zero);
    unsigned in = valid & ~edge & ~(neg & pos);
    if (!(in | edge))
        return 0;
    V det = v_add(v_add(u, v), w);
    V tv = v_div(v_mul(v_add(v_add(v_mul(u, az), v_mul(v, bz)), v_mul(w, cz)), v_set1(r->sz)), det);
    unsigned ok = in & ~m_eq(det, zero) & m_gt(tv, v_set1(tmin)) & m_le(tv, v_set1(tmax));
    v_store(t, tv);
    while (edge) {
        int l = __builtin_ctz(edge);
        edge &= edge - 1;
        float ts = tribvh_lane_scalar(lf, l, r, tmin, tmax);
        if (ts >= 0) {
            t[l] = ts;
            ok |= 1u << l;
        }
    }
    return ok;
}

/* Any hit in leaf ref: the ray's tmax and *hit set on a hit. */
__attribute__((always_inline))
static inline int leaf_any(const TriBvh *tb, uint32_t ref, const TriRayPre *r, TriRay *ray,
                           float tmin, float tmax, uint32_t *hit)
{
    const TriBvhLeaf *lf = &tb->leaves[(ref & ~TRIBVH_LEAF) >> 3];
    float tt[TRIBVH_WIDTH];
    unsigned ok = leaf_hits(lf, (2u << (ref & 7)) - 1, r, tmin, tmax, tt);
    while (ok) {
        int l = __builtin_ctz(ok);
        ok &= ok - 1;
        if (tt[l] < ray->own_tmin && lf->prim[l] == ray->own)
            continue;
        if (ray->seen && !(ray->seen[lf->prim[l]] & ray->want))
            continue;
        ray->tmax = tt[l];
        *hit = lf->idx[l];
        return 1;
    }
    return 0;
}

/* The ray (set up in r) through the subtree under start; a closest hit
 * must beat (ray->tmax, best0): a hit at exactly tmax counts when its
 * index is below best0. */
__attribute__((always_inline))
static inline int traverse_from(const TriBvh *tb, const TriRayPre *pre, TriRay *ray, uint32_t *hit,
                                const int any, uint32_t start, uint32_t best0)
{
    const TriRayPre r = *pre;
    V o[3], inv[3];
    for (int a = 0; a < 3; a++) {
        o[a] = v_set1(r.org[a]);
        inv[a] = v_set1(r.inv[a]);
    }
    V tminv = v_set1(r.tmin);
    const float ttmin = ray->tmin;
    float tmax = ray->tmax;
    uint32_t best = best0;
    int found = 0;
    uint32_t stack[TRIBVH_STACK];
    float stack_t[TRIBVH_STACK];
    int sp = 0;
    uint32_t cur = start;
    for (;;) {
        if (!(cur & TRIBVH_LEAF)) {
            const TriBvhNode *n = &tb->nodes[cur];
            V tn;
            unsigned m = node_hits(n, &r, o, inv, tminv, v_set1(tmax), &tn);
            if (m) {
                if (!(m & (m - 1))) {
                    cur = n->child[__builtin_ctz(m)];
                    continue;
                }
                float tt[TRIBVH_WIDTH];
                uint32_t cc[TRIBVH_WIDTH];
                int k = pack_hits(m, tn, n->child, tt, cc);
                if (any) {
                    /* leaves at once (a hit ends the ray), then the first
                     * inner node, the others pushed */
                    int next = -1;
                    for (int i = 0; i < k; i++) {
                        if (cc[i] & TRIBVH_LEAF) {
                            if (leaf_any(tb, cc[i], &r, ray, ttmin, tmax, hit))
                                return 1;
                        } else if (next < 0) {
                            next = i;
                        } else {
                            stack_t[sp] = tt[i];
                            stack[sp++] = cc[i];
                        }
                    }
                    if (next >= 0) {
                        cur = cc[next];
                        continue;
                    }
                    goto pop;
                }
                /* far to near from the bottom up: the nearest on top */
                int base = sp;
                for (int i = 0; i < k; i++) {
                    int j = sp++;
                    while (j > base && stack_t[j - 1] < tt[i]) {
                        stack_t[j] = stack_t[j - 1];
                        stack[j] = stack[j - 1];
                        j--;
                    }
                    stack_t[j] = tt[i];
                    stack[j] = cc[i];
                }
                cur = stack[--sp];
                continue;
            }
        } else {
            const TriBvhLeaf *lf = &tb->leaves[(cur & ~TRIBVH_LEAF) >> 3];
            unsigned valid = (2u << (cur & 7)) - 1;
            float tt[TRIBVH_WIDTH];
            unsigned ok = leaf_hits(lf, valid, &r, ttmin, tmax, tt);
            while (ok) {
                int l = __builtin_ctz(ok);
                ok &= ok - 1;
                float t = tt[l];
                if (t < ray->own_tmin && lf->prim[l] == ray->own)
                    continue;
                if (ray->seen && !(ray->seen[lf->prim[l]] & ray->want))
                    continue;
                uint32_t idx = lf->idx[l];
                if (any) {
                    ray->tmax = t;
                    *hit = idx;
                    return 1;
                }
                if (t < tmax || (t == tmax && idx < best)) {
                    tmax = t;
                    best = idx;
                    found = 1;
                }
            }
        }
    pop:
        for (;;) {
            if (sp == 0)
                goto done;
            sp--;
            if (stack_t[sp] <= tmax)
                break;
        }
        cur = stack[sp];
    }
done:
    if (found) {
        ray->tmax = tmax;
        *hit = best;
    }
    return found;
}

__attribute__((always_inline))
static inline int traverse(const TriBvh *tb, TriRay *ray, uint32_t *hit, const int any)
{
    if (tb->ntris == 0)
        return 0;
    TriRayPre r;
    if (!tribvh_setup(ray, &r))
        return 0;
    return traverse_from(tb, &r, ray, hit, any, tb->root, UINT32_MAX);
}

int TRIBVH_FN(closest)(const TriBvh *tb, TriRay *ray, uint32_t *hit)
{
    return traverse(tb, ray, hit, 0);
}

int TRIBVH_FN(any)(const TriBvh *tb, TriRay *ray, uint32_t *hit)
{
    return traverse(tb, ray, hit, 1);
}

/* Any or closest hit for each of rays[0 .. n), one ray after another. */
static inline void trace_each(const TriBvh *tb, TriRay *rays, int n, uint32_t *hit, unsigned char *out,
                              const int any)
{
    for (int i = 0; i < n; i++)
        out[i] = (unsigned char)traverse(tb, &rays[i], &hit[i], any);
}

/* Any hits for rays 0 .. n of r one by one. */
static inline void trace_rays_each(const TriBvh *tb, const TriRays *r, int n, float *t, uint32_t *hit,
                                   unsigned char *out)
{
    for (int i = 0; i < n; i++) {
        TriRay ray;
        tribvh_rays_get(r, i, &ray);
        out[i] = (unsigned char)traverse(tb, &ray, &hit[i], 1);
        t[i] = ray.tmax;
        if (!out[i])
            hit[i] = UINT32_MAX;
    }
}
