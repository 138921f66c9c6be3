/* blobby.c: RiBlobby's field and its polygonisation (see blobby.h).
 *
 * No library in Debian polygonises RenderMan's blob programs, and the
 * method is short: the field is sampled at the corners of a lattice of
 * cubic cells over the leaves' bound, each cell is cut into six
 * tetrahedra along its main diagonal, and each tetrahedron crossing the
 * threshold gives one or two triangles whose corners lie on its edges at
 * the linear estimate of the crossing. An edge's crossing is computed from
 * its two lattice corners taken in one fixed order, so neighbouring
 * tetrahedra get the very same point and the mesh is watertight. Normals
 * are the field's gradient by central differences, pointing out (down the
 * field). */
#include "blobby.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"

enum { BLOB_MAX_ITEMS = 1 << 20 };

static void build_bins(Blobby *b);

static void box_add(float bmin[3], float bmax[3], const float p[3])
{
    for (int k = 0; k < 3; k++) {
        if (p[k] < bmin[k])
            bmin[k] = p[k];
        if (p[k] > bmax[k])
            bmax[k] = p[k];
    }
}

/* The object-space box of the leaf-space box [lo, hi] carried by m. */
static void leaf_bound(const Mat4 *m, const float lo[3], const float hi[3], BlobItem *it)
{
    for (int k = 0; k < 3; k++) {
        it->bmin[k] = INFINITY;
        it->bmax[k] = -INFINITY;
    }
    for (int c = 0; c < 8; c++) {
        float q[3] = {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]}, o[3];
        mat4_point(m, q, o);
        box_add(it->bmin, it->bmax, o);
    }
}

static int read_matrix(const float *f, Mat4 *m, Mat4 *inv)
{
    for (int i = 0; i < 16; i++) {
        if (!isfinite(f[i]))
            return -1;
        m->m[i / 4][i % 4] = f[i];
    }
    return mat4_invert(*m, inv);
}

int blobby_compile(Blobby *b, int nleaf, const int *code, int ncode, const float *flt, int nflt,
                   int nstr, char *err, size_t errlen)
{
    memset(b, 0, sizeof *b);
    SL_BUF(BlobItem) items = {0};
    SL_BUF(int) ops = {0};
    for (int k = 0; k < 3; k++) {
        b->bmin[k] = INFINITY;
        b->bmax[k] = -INFINITY;
    }
    int c = 0, leaves = 0;
    while (c < ncode) {
        int at = c, op = code[c++], item = items.len;
        BlobItem it;
        memset(&it, 0, sizeof it);
        /* the operands an item needs after its opcode */
        int nargs = op <= 3 || op == 9000 ? (c < ncode ? code[c] + 1 : 1)
                    : op <= 5 ? 2 : op <= 7 ? 1 : op == 1003 ? 2 : op == 1004 ? 5 : 1;
        if (op < 0 || (op > 7 && (op < 1000 || op > 1004) && op != 9000)) {
            snprintf(err, errlen, "code %d (item %d): unknown opcode %d", at, item, op);
            goto fail;
        }
        if (nargs < 1 || c + nargs > ncode) {
            snprintf(err, errlen, "code %d (item %d): opcode %d needs %d more value%s, the code "
                     "has %d", at, item, op, nargs, nargs == 1 ? "" : "s", ncode - c);
            goto fail;
        }
        if (items.len >= BLOB_MAX_ITEMS) {
            snprintf(err, errlen, "more than %d items", BLOB_MAX_ITEMS);
            goto fail;
        }
        if (op <= 7) {
            static const BlobKind kinds[] = {BLOB_ADD, BLOB_MUL, BLOB_MAX, BLOB_MIN,
                                             BLOB_SUB, BLOB_DIV, BLOB_NEG, BLOB_IDENTITY};
            it.kind = kinds[op];
            const int *args = code + c + (op <= 3);
            int n = op <= 3 ? code[c] : nargs;
            if (op <= 3 && n < 1) {
                snprintf(err, errlen, "code %d (item %d): an operator of %d operands", at, item, n);
                goto fail;
            }
            it.first = ops.len;
            it.count = n;
            for (int i = 0; i < n; i++) {
                if (args[i] < 0 || args[i] >= item) {
                    snprintf(err, errlen, "code %d (item %d): operand %d is not an earlier item",
                             at, item, args[i]);
                    goto fail;
                }
                SL_PUSH(ops, args[i]);
            }
        } else {
            it.leaf = leaves++;
            int fi = code[c];
            int need = op == 1000 ? 1 : op == 1001 ? 16 : op == 1002 ? 23 : 0;
            if (op == 9000)
                fi = 0;
            if (op == 1003)
                fi = code[c + 1], need = 4;
            if (need && (fi < 0 || fi + need > nflt)) {
                snprintf(err, errlen, "code %d (item %d): float index %d needs %d floats, there "
                         "are %d", at, item, fi, need, nflt);
                goto fail;
            }
            if (op == 1003 && (code[c] < 0 || code[c] >= nstr)) {
                snprintf(err, errlen, "code %d (item %d): string index %d, there are %d", at,
                         item, code[c], nstr);
                goto fail;
            }
            Mat4 m;
            if (op == 1000) {
                it.kind = BLOB_CONSTANT;
                it.value = flt[fi];
                if (!isfinite(it.value)) {
                    snprintf(err, errlen, "code %d (item %d): the constant is not finite", at, item);
                    goto fail;
                }
            } else if (op == 1001 || op == 1002) {
                it.kind = op == 1001 ? BLOB_ELLIPSOID : BLOB_SEGMENT;
                const float *f = flt + fi + (op == 1002 ? 7 : 0);
                if (read_matrix(f, &m, &it.to_unit) < 0) {
                    snprintf(err, errlen, "code %d (item %d): the leaf's matrix is singular or "
                             "not finite", at, item);
                    goto fail;
                }
                float lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
                if (op == 1002) {
                    float r = flt[fi + 6];
                    for (int k = 0; k < 3; k++) {
                        it.p0[k] = flt[fi + k];
                        it.p1[k] = flt[fi + 3 + k];
                        lo[k] = fminf(it.p0[k], it.p1[k]) - fabsf(r);
                        hi[k] = fmaxf(it.p0[k], it.p1[k]) + fabsf(r);
                    }
                    if (!(fabsf(r) > 0) || !isfinite(r) || !isfinite(lo[0] + lo[1] + lo[2] + hi[0] +
                                                                     hi[1] + hi[2])) {
                        snprintf(err, errlen, "code %d (item %d): a segment needs finite ends and "
                                 "a radius that is not 0", at, item);
                        goto fail;
                    }
                    it.inv_radius = 1.0f / fabsf(r);
                }
                leaf_bound(&m, lo, hi, &it);
                box_add(b->bmin, b->bmax, it.bmin);
                box_add(b->bmin, b->bmax, it.bmax);
                b->bounded = 1;
            } else {
                it.kind = BLOB_ZERO;
                b->unsupported |= op == 1003 ? 1 : 2;
            }
        }
        c += nargs;
        SL_PUSH(items, it);
    }
    if (!items.len) {
        snprintf(err, errlen, "the code has no item");
        goto fail;
    }
    if (leaves != nleaf) {
        snprintf(err, errlen, "nleaf is %d but the code has %d lea%s", nleaf, leaves,
                 leaves == 1 ? "f" : "ves");
        goto fail;
    }
    b->items = items.data;
    b->nitems = items.len;
    b->nleaf = leaves;
    b->ops = ops.data;
    build_bins(b);
    return 0;
fail:
    SL_BUF_FREE(items);
    SL_BUF_FREE(ops);
    return -1;
}

void blobby_free(Blobby *b)
{
    sl_free(b->items);
    sl_free(b->ops);
    sl_free(b->rest);
    sl_free(b->bin_start);
    sl_free(b->steps);
    sl_free(b->bin_ops);
    memset(b, 0, sizeof *b);
}

static float kernel(float r2)
{
    if (!(r2 < 1.0f))
        return 0.0f;
    float t = 1.0f - r2;
    return t * t * t;
}

static float leaf_value(const BlobItem *it, const float p[3])
{
    if (it->kind == BLOB_CONSTANT)
        return it->value;
    if (it->kind == BLOB_ZERO)
        return 0.0f;
    for (int k = 0; k < 3; k++)
        if (p[k] < it->bmin[k] || p[k] > it->bmax[k])
            return 0.0f;
    float q[3];
    mat4_point(&it->to_unit, p, q);
    if (it->kind == BLOB_ELLIPSOID)
        return kernel(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    float d[3], e[3], dd = 0, ee = 0;
    for (int k = 0; k < 3; k++) {
        d[k] = it->p1[k] - it->p0[k];
        e[k] = q[k] - it->p0[k];
        dd += d[k] * d[k];
        ee += d[k] * e[k];
    }
    float t = dd > 0 ? ee / dd : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    float r2 = 0;
    for (int k = 0; k < 3; k++) {
        float x = (e[k] - t * d[k]) * it->inv_radius;
        r2 += x * x;
    }
    return kernel(r2);
}

/* The value of operator it over the operands o[0 .. count) in vals. */
static float op_value(const BlobItem *it, const int *o, int count, const float *vals)
{
    float v;
    switch (it->kind) {
    case BLOB_ADD:
        v = 0;
        for (int k = 0; k < count; k++)
            v += vals[o[k]];
        return v;
    case BLOB_MUL:
        v = 1;
        for (int k = 0; k < count; k++)
            v *= vals[o[k]];
        return v;
    case BLOB_MAX:
    case BLOB_MIN:
        v = vals[o[0]];
        for (int k = 1; k < count; k++)
            v = it->kind == BLOB_MAX ? fmaxf(v, vals[o[k]]) : fminf(v, vals[o[k]]);
        return v;
    case BLOB_SUB: return vals[o[0]] - vals[o[1]];
    case BLOB_DIV: return vals[o[1]] != 0 ? vals[o[0]] / vals[o[1]] : 0;
    case BLOB_NEG: return -vals[o[0]];
    default: return vals[o[0]];
    }
}

static int is_leaf(BlobKind k) { return k >= BLOB_CONSTANT; }

/* Every item in order, with vals as scratch (nitems floats); far (no point)
 * gives each item's value where no leaf reaches. */
static float field_every(const Blobby *b, const float *p, float *vals, float *leaves)
{
    for (int i = 0; i < b->nitems; i++) {
        const BlobItem *it = &b->items[i];
        float v;
        if (!is_leaf(it->kind))
            v = op_value(it, b->ops + it->first, it->count, vals);
        else if (p)
            v = leaf_value(it, p);
        else
            v = it->kind == BLOB_CONSTANT ? it->value : 0.0f;
        if (leaves && is_leaf(it->kind))
            leaves[it->leaf] = v;
        vals[i] = isfinite(v) ? v : 0.0f;
    }
    return vals[b->nitems - 1];
}

static int axis_bin(const Blobby *b, int k, float x)
{
    float t = (x - b->bin_lo[k]) * b->bin_inv[k];
    return !(t >= 0) ? 0 : t >= (float)b->bin_n[k] ? b->bin_n[k] - 1 : (int)t;
}

static int bin_of(const Blobby *b, const float p[3])
{
    return (axis_bin(b, 2, p[2]) * b->bin_n[1] + axis_bin(b, 1, p[1])) * b->bin_n[0] +
           axis_bin(b, 0, p[0]);
}

/* The field by the steps of p's bin. vals holds rest but for the steps of
 * bin *cur, whose values it puts back when the bin changes. */
static float field_binned(const Blobby *b, const float p[3], float *vals, int *cur, float *leaves)
{
    int bin = bin_of(b, p);
    if (bin != *cur) {
        if (*cur >= 0)
            for (int s = b->bin_start[*cur]; s < b->bin_start[*cur + 1]; s++)
                vals[b->steps[s].item] = b->rest[b->steps[s].item];
        *cur = bin;
    }
    for (int s = b->bin_start[bin]; s < b->bin_start[bin + 1]; s++) {
        const BlobStep *st = &b->steps[s];
        const BlobItem *it = &b->items[st->item];
        float v = is_leaf(it->kind) ? leaf_value(it, p)
                  : op_value(it, (st->own ? b->bin_ops : b->ops) + st->first, st->count, vals);
        vals[st->item] = isfinite(v) ? v : 0.0f;
    }
    if (leaves)
        for (int i = 0; i < b->nitems; i++)
            if (is_leaf(b->items[i].kind))
                leaves[b->items[i].leaf] = vals[i];
    return vals[b->nitems - 1];
}

float blobby_field(const Blobby *b, const float p[3], float *leaves)
{
    float *vals = sl_malloc(sizeof *vals * (size_t)b->nitems);
    memcpy(vals, b->rest, sizeof *vals * (size_t)b->nitems);
    int cur = -1;
    float v = field_binned(b, p, vals, &cur, leaves);
    sl_free(vals);
    return v;
}

float blobby_field_every(const Blobby *b, const float p[3], float *leaves)
{
    float *vals = sl_malloc(sizeof *vals * (size_t)b->nitems);
    float v = field_every(b, p, vals, leaves);
    sl_free(vals);
    return v;
}

int blobby_bin_steps(const Blobby *b, const float p[3])
{
    int bin = bin_of(b, p);
    return b->bin_start[bin + 1] - b->bin_start[bin];
}

typedef struct {
    int u, pos;
} BlobUse;

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

static int cmp_use(const void *a, const void *b)
{
    const BlobUse *x = a, *y = b;
    return x->u != y->u ? (x->u > y->u) - (x->u < y->u) : (x->pos > y->pos) - (x->pos < y->pos);
}

static int has_box(const BlobItem *it)
{
    return it->kind == BLOB_ELLIPSOID || it->kind == BLOB_SEGMENT;
}

enum { BLOB_MAX_BIN_AXIS = 256, BLOB_MAX_BIN_LEAVES = 1 << 24 };

/* The lattice of bins: cells about the mean size of a leaf's box, at most
 * 8 per leaf; one bin when the leaves' boxes would fill too many. */
static void bin_lattice(Blobby *b, int single)
{
    double ext[3] = {0, 0, 0};
    int nb = 0;
    for (int i = 0; i < b->nitems; i++)
        if (has_box(&b->items[i])) {
            nb++;
            for (int k = 0; k < 3; k++)
                ext[k] += b->items[i].bmax[k] - b->items[i].bmin[k];
        }
    double prod = 1;
    for (int k = 0; k < 3; k++) {
        double len = nb ? b->bmax[k] - b->bmin[k] : 0, mean = nb ? ext[k] / nb : 0;
        double n = !single && len > 0 && mean > 0 ? ceil(len / mean) : 1;
        b->bin_n[k] = n > BLOB_MAX_BIN_AXIS ? BLOB_MAX_BIN_AXIS : (int)n;
        prod *= b->bin_n[k];
    }
    double cap = 8.0 * nb + 1;
    if (prod > cap) {
        double f = cbrt(cap / prod);
        for (int k = 0; k < 3; k++)
            b->bin_n[k] = b->bin_n[k] * f < 1 ? 1 : (int)(b->bin_n[k] * f);
    }
    for (int k = 0; k < 3; k++) {
        float len = nb ? b->bmax[k] - b->bmin[k] : 0;
        b->bin_lo[k] = nb ? b->bmin[k] : 0;
        b->bin_inv[k] = len > 0 ? (float)b->bin_n[k] / len : 0;
    }
}

/* The leaves whose boxes meet each bin (lists in leaf_start / leaf_of);
 * -1 when they would be too many. */
static int bin_leaves(const Blobby *b, int nbin, int **leaf_start, int **leaf_of)
{
    int *start = sl_calloc((size_t)nbin + 1, sizeof *start);
    long total = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < b->nitems; i++) {
            const BlobItem *it = &b->items[i];
            if (!has_box(it))
                continue;
            int lo[3], hi[3];
            for (int k = 0; k < 3; k++) {
                lo[k] = axis_bin(b, k, it->bmin[k]);
                hi[k] = axis_bin(b, k, it->bmax[k]);
            }
            for (int z = lo[2]; z <= hi[2]; z++)
                for (int y = lo[1]; y <= hi[1]; y++)
                    for (int x = lo[0]; x <= hi[0]; x++) {
                        int bin = (z * b->bin_n[1] + y) * b->bin_n[0] + x;
                        if (pass == 0) {
                            start[bin + 1]++;
                            if (++total > BLOB_MAX_BIN_LEAVES) {
                                sl_free(start);
                                return -1;
                            }
                        } else {
                            (*leaf_of)[start[bin]++] = i;
                        }
                    }
        }
        if (pass == 0) {
            for (int bin = 0; bin < nbin; bin++)
                start[bin + 1] += start[bin];
            *leaf_of = sl_malloc(sizeof **leaf_of * (size_t)(total ? total : 1));
        }
    }
    for (int bin = nbin; bin > 0; bin--)
        start[bin] = start[bin - 1];
    start[0] = 0;
    *leaf_start = start;
    return 0;
}

/* rest, and the steps of every bin: the items that depend on a leaf
 * meeting the bin, in order; a sum keeps, of its operands, those items and
 * those whose rest is not 0 (adding 0 changes no sum). */
static void build_bins(Blobby *b)
{
    int n = b->nitems;
    b->rest = sl_malloc(sizeof *b->rest * (size_t)n);
    field_every(b, NULL, b->rest, NULL);
    int *leaf_start = NULL, *leaf_of = NULL;
    bin_lattice(b, 0);
    int nbin = b->bin_n[0] * b->bin_n[1] * b->bin_n[2];
    if (bin_leaves(b, nbin, &leaf_start, &leaf_of) < 0) {
        bin_lattice(b, 1);
        nbin = 1;
        bin_leaves(b, nbin, &leaf_start, &leaf_of);
    }
    /* the users of each item, and each sum's operands whose rest is not 0 */
    int *use_start = sl_calloc((size_t)n + 1, sizeof *use_start);
    int *kept_start = sl_calloc((size_t)n + 1, sizeof *kept_start);
    for (int i = 0; i < n; i++) {
        const BlobItem *it = &b->items[i];
        kept_start[i + 1] = kept_start[i];
        if (is_leaf(it->kind))
            continue;
        for (int k = 0; k < it->count; k++) {
            use_start[b->ops[it->first + k] + 1]++;
            kept_start[i + 1] += it->kind == BLOB_ADD && b->rest[b->ops[it->first + k]] != 0;
        }
    }
    for (int i = 0; i < n; i++)
        use_start[i + 1] += use_start[i];
    BlobUse *uses = sl_malloc(sizeof *uses * (size_t)(use_start[n] ? use_start[n] : 1));
    int *kept = sl_malloc(sizeof *kept * (size_t)(kept_start[n] ? kept_start[n] : 1));
    int *fill = sl_malloc(sizeof *fill * (size_t)n);
    memcpy(fill, use_start, sizeof *fill * (size_t)n);
    for (int i = 0; i < n; i++) {
        const BlobItem *it = &b->items[i];
        if (is_leaf(it->kind))
            continue;
        int kk = kept_start[i];
        for (int k = 0; k < it->count; k++) {
            int o = b->ops[it->first + k];
            uses[fill[o]++] = (BlobUse){.u = i, .pos = k};
            if (it->kind == BLOB_ADD && b->rest[o] != 0)
                kept[kk++] = k;
        }
    }
    sl_free(fill);
    int *mark = sl_malloc(sizeof *mark * (size_t)n);
    for (int i = 0; i < n; i++)
        mark[i] = -1;
    SL_BUF(int) live = {0};
    SL_BUF(int) pos = {0};
    SL_BUF(BlobUse) edges = {0};
    SL_BUF(BlobStep) steps = {0};
    SL_BUF(int) bops = {0};
    b->bin_start = sl_malloc(sizeof *b->bin_start * ((size_t)nbin + 1));
    b->bin_start[0] = 0;
    for (int bin = 0; bin < nbin; bin++) {
        live.len = edges.len = 0;
        for (int j = leaf_start[bin]; j < leaf_start[bin + 1]; j++)
            if (mark[leaf_of[j]] != bin) {
                mark[leaf_of[j]] = bin;
                SL_PUSH(live, leaf_of[j]);
            }
        for (int j = 0; j < live.len; j++)
            for (int e = use_start[live.data[j]]; e < use_start[live.data[j] + 1]; e++) {
                int u = uses[e].u;
                if (b->items[u].kind == BLOB_ADD)
                    SL_PUSH(edges, uses[e]);
                if (mark[u] != bin) {
                    mark[u] = bin;
                    SL_PUSH(live, u);
                }
            }
        if (live.len > 1)
            qsort(live.data, (size_t)live.len, sizeof *live.data, cmp_int);
        if (edges.len > 1)
            qsort(edges.data, (size_t)edges.len, sizeof *edges.data, cmp_use);
        int e = 0;
        for (int j = 0; j < live.len; j++) {
            int i = live.data[j];
            const BlobItem *it = &b->items[i];
            BlobStep st = {.item = i, .first = it->first, .count = is_leaf(it->kind) ? 0 : it->count};
            if (it->kind == BLOB_ADD) {
                pos.len = 0;
                while (e < edges.len && edges.data[e].u < i)
                    e++;
                for (; e < edges.len && edges.data[e].u == i; e++)
                    SL_PUSH(pos, edges.data[e].pos);
                for (int k = kept_start[i]; k < kept_start[i + 1]; k++)
                    SL_PUSH(pos, kept[k]);
                if (pos.len > 1)
                    qsort(pos.data, (size_t)pos.len, sizeof *pos.data, cmp_int);
                st.own = 1;
                st.first = bops.len;
                for (int k = 0; k < pos.len; k++)
                    if (k == 0 || pos.data[k] != pos.data[k - 1])
                        SL_PUSH(bops, b->ops[it->first + pos.data[k]]);
                st.count = bops.len - st.first;
            }
            SL_PUSH(steps, st);
        }
        b->bin_start[bin + 1] = steps.len;
    }
    b->steps = steps.data;
    b->bin_ops = bops.data;
    SL_BUF_FREE(live);
    SL_BUF_FREE(pos);
    SL_BUF_FREE(edges);
    sl_free(mark);
    sl_free(uses);
    sl_free(kept);
    sl_free(use_start);
    sl_free(kept_start);
    sl_free(leaf_start);
    sl_free(leaf_of);
}

typedef struct {
    const Blobby *b;
    float *vals, *leaves;
    float h;                 /* gradient step */
    int weights, bin;        /* bin: the one vals holds the steps of */
    SL_BUF(float) P, N, w;
} Poly;

/* Append one mesh vertex at p with its normal and weights. */
static void put_vertex(Poly *g, const float p[3], const float fallback[3])
{
    float grad[3], n2 = 0;
    for (int k = 0; k < 3; k++) {
        float a[3] = {p[0], p[1], p[2]}, c[3] = {p[0], p[1], p[2]};
        a[k] += g->h;
        c[k] -= g->h;
        grad[k] = field_binned(g->b, c, g->vals, &g->bin, NULL) -
                  field_binned(g->b, a, g->vals, &g->bin, NULL);
        n2 += grad[k] * grad[k];
    }
    float inv = n2 > 0 && isfinite(n2) ? 1.0f / sqrtf(n2) : 0.0f;
    for (int k = 0; k < 3; k++) {
        SL_PUSH(g->P, p[k]);
        SL_PUSH(g->N, inv > 0 ? grad[k] * inv : fallback[k]);
    }
    if (g->weights) {
        field_binned(g->b, p, g->vals, &g->bin, g->leaves);
        float sum = 0;
        for (int i = 0; i < g->b->nleaf; i++)
            sum += fmaxf(g->leaves[i], 0.0f);
        for (int i = 0; i < g->b->nleaf; i++)
            SL_PUSH(g->w, sum > 0 ? fmaxf(g->leaves[i], 0.0f) / sum : 0.0f);
    }
}

/* A triangle through a, b, c turned to face `out` (from the inside of the
 * blob to the outside); degenerate ones are dropped. */
static void put_triangle(Poly *g, const float *a, const float *b, const float *c, const float out[3])
{
    float e1[3], e2[3], n[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = b[k] - a[k];
        e2[k] = c[k] - a[k];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    float l2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (!(l2 > 0) || !isfinite(l2))
        return;
    if (n[0] * out[0] + n[1] * out[1] + n[2] * out[2] < 0) {
        const float *t = b;
        b = c;
        c = t;
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    }
    float l = sqrtf(l2);
    for (int k = 0; k < 3; k++)
        n[k] /= l;
    put_vertex(g, a, n);
    put_vertex(g, b, n);
    put_vertex(g, c, n);
}

/* The threshold crossing on the edge between lattice corners i and j
 * (global indices, the lower first so every tetrahedron sharing the edge
 * computes the same point). */
static void crossing(const float (*pos)[3], const float *d, int i, int j, float out[3])
{
    if (j < i) {
        int t = i;
        i = j;
        j = t;
    }
    float t = d[i] / (d[i] - d[j]);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    for (int k = 0; k < 3; k++)
        out[k] = pos[i][k] + t * (pos[j][k] - pos[i][k]);
}

static void tetra(Poly *g, const float (*pos)[3], const float *d, const int v[4])
{
    int in[4], out[4], ni = 0, no = 0;
    for (int k = 0; k < 4; k++) {
        if (d[v[k]] > 0)
            in[ni++] = v[k];
        else
            out[no++] = v[k];
    }
    if (ni == 0 || ni == 4)
        return;
    float dir[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++) {
        for (int a = 0; a < no; a++)
            dir[k] += pos[out[a]][k] / (float)no;
        for (int a = 0; a < ni; a++)
            dir[k] -= pos[in[a]][k] / (float)ni;
    }
    float p[4][3];
    if (ni == 1 || ni == 3) {
        int apex = ni == 1 ? in[0] : out[0];
        const int *rest = ni == 1 ? out : in;
        for (int a = 0; a < 3; a++)
            crossing(pos, d, apex, rest[a], p[a]);
        put_triangle(g, p[0], p[1], p[2], dir);
    } else {
        crossing(pos, d, in[0], out[0], p[0]);
        crossing(pos, d, in[0], out[1], p[1]);
        crossing(pos, d, in[1], out[1], p[2]);
        crossing(pos, d, in[1], out[0], p[3]);
        put_triangle(g, p[0], p[1], p[2], dir);
        put_triangle(g, p[0], p[2], p[3], dir);
    }
}

void blobby_polygonize(const Blobby *b, int res, int weights, BlobbyMesh *out)
{
    memset(out, 0, sizeof *out);
    if (!b->bounded || res < 1)
        return;
    float lo[3], len[3], L = 0;
    for (int k = 0; k < 3; k++) {
        float pad = 0.01f * (b->bmax[k] - b->bmin[k]) + 1e-6f;
        lo[k] = b->bmin[k] - pad;
        len[k] = b->bmax[k] - b->bmin[k] + 2 * pad;
        L = fmaxf(L, len[k]);
    }
    float h = L / (float)res;
    int n[3];
    for (int k = 0; k < 3; k++) {
        n[k] = (int)ceilf(len[k] / h);
        n[k] = n[k] < 1 ? 1 : n[k] > res ? res : n[k];
    }
    int sx = n[0] + 1, sy = n[1] + 1, sz = n[2] + 1;
    size_t ncorner = (size_t)sx * (size_t)sy * (size_t)sz;
    float (*pos)[3] = sl_malloc(sizeof *pos * ncorner);
    float *d = sl_malloc(sizeof *d * ncorner);
    Poly g;
    memset(&g, 0, sizeof g);
    g.b = b;
    g.vals = sl_malloc(sizeof *g.vals * (size_t)b->nitems);
    memcpy(g.vals, b->rest, sizeof *g.vals * (size_t)b->nitems);
    g.bin = -1;
    g.leaves = sl_malloc(sizeof *g.leaves * (size_t)(b->nleaf ? b->nleaf : 1));
    g.h = 0.1f * h;
    g.weights = weights;
    for (int z = 0; z < sz; z++)
        for (int y = 0; y < sy; y++)
            for (int x = 0; x < sx; x++) {
                size_t i = ((size_t)z * sy + y) * sx + x;
                pos[i][0] = lo[0] + h * (float)x;
                pos[i][1] = lo[1] + h * (float)y;
                pos[i][2] = lo[2] + h * (float)z;
                d[i] = field_binned(b, pos[i], g.vals, &g.bin, NULL) - BLOBBY_THRESHOLD;
            }
    /* the six tetrahedra of a cell: the paths 000 -> 111 along each order
     * of the axes */
    static const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int step[3] = {1, sx, sx * sy};
    for (int z = 0; z < n[2]; z++)
        for (int y = 0; y < n[1]; y++)
            for (int x = 0; x < n[0]; x++) {
                int base = (z * sy + y) * sx + x;
                int any_in = 0, any_out = 0;
                for (int c = 0; c < 8; c++) {
                    float v = d[base + (c & 1) * step[0] + (c >> 1 & 1) * step[1] +
                                (c >> 2) * step[2]];
                    any_in |= v > 0;
                    any_out |= !(v > 0);
                }
                if (!any_in || !any_out)
                    continue;
                for (int t = 0; t < 6; t++) {
                    int v[4];
                    v[0] = base;
                    v[1] = v[0] + step[order[t][0]];
                    v[2] = v[1] + step[order[t][1]];
                    v[3] = v[2] + step[order[t][2]];
                    tetra(&g, (const float (*)[3])pos, d, v);
                }
            }
    out->P = g.P.data;
    out->N = g.N.data;
    out->w = g.w.data;
    out->ntris = g.P.len / 9;
    sl_free(pos);
    sl_free(d);
    sl_free(g.vals);
    sl_free(g.leaves);
}

void blobby_mesh_free(BlobbyMesh *m)
{
    sl_free(m->P);
    sl_free(m->N);
    sl_free(m->w);
    memset(m, 0, sizeof *m);
}
