/* kernels.c: the kernel table and what every kernel file shares: the
 * table vm_kernels, one kernel per row of stdlib/builtins.def, bound by
 * expanding that table (it is indexed by row, so there is no second list
 * of builtins); call-site diagnostics; vm_run_lanes, which hands a call's
 * slabs to the lane functions KERNEL generates (kernels_lanes.h); and the
 * kernels that talk to the host or the grid's identity: random and
 * rayhittest. The other families live in kernels_math.c, kernels_noise.c,
 * kernels_geom.c, kernels_matrix.c, kernels_color.c, kernels_string.c and
 * kernels_deriv.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include "kernels_lanes.h"
#include "sampling.h"

void vm_call_diag(VmCall *c, VmDiagLevel level, const char *msg)
{
    const char *file = NULL;
    uint32_t line = 0;
    slo_line_of(c->slo, c->pc, &file, &line);
    if (c->svc && c->svc->diag)
        c->svc->diag(c->host, level, file, (int)line, msg);
    else
        fprintf(stderr, "%s:%u: %s: %s\n", file ? file : "?", (unsigned)line,
                level == VM_DIAG_ERROR ? "error" : "warning", msg);
}

void vm_call_warn_once(VmCall *c, const char *msg)
{
    if (*c->warned)
        return;
    *c->warned = 1;
    vm_call_diag(c, VM_DIAG_WARNING, msg);
}

/* ---- the lane machinery --------------------------------------------- */

/* Every row's parsed signature, parsed once for the process: a call pays
 * no string parsing. */
enum {
    VM_ROWS = 0
#define B(name, sig, kernel, ...) +1
#include "../stdlib/builtins.def"
#undef B
};
static SlSignature row_sigs[VM_ROWS];
static pthread_once_t row_sigs_once = PTHREAD_ONCE_INIT;
static int row_sigs_ready;    /* set (release) once row_sigs is filled */

static void parse_row_sigs(void)
{
    for (int r = 0; r < VM_ROWS; r++)
        sl_builtin_signature(r, &row_sigs[r]);
    __atomic_store_n(&row_sigs_ready, 1, __ATOMIC_RELEASE);
}

int32_t vm_run_lanes(VmCall *c, LaneFn on, LaneFn masked, LaneFn one, float k0, uint32_t u0)
{
    float *s[24];             /* o0..o7, then i0..i15 */
    int no = 0, ni = 0;
    if (!__atomic_load_n(&row_sigs_ready, __ATOMIC_ACQUIRE))
        pthread_once(&row_sigs_once, parse_row_sigs);
    const SlSignature *sig = &row_sigs[c->row];
    for (int k = 0; k < c->res.ncomp && no < 8; k++)
        s[no++] = CMP(c->res, k);
    for (int a = 0; a < c->nargs && a < sig->nargs; a++)
        for (int k = 0; k < c->args[a].ncomp; k++) {
            if (sig->is_output[a] && no < 8)
                s[no++] = CMP(c->args[a], k);
            else if (!sig->is_output[a] && ni < 16)
                s[8 + ni++] = (float *)CMP(c->args[a], k);
        }
    for (int k = no; k < 8; k++)
        s[k] = NULL;
    for (int k = 8 + ni; k < 24; k++)
        s[k] = NULL;
    LaneFn f = c->stride == 1 ? one : c->all_on ? on : masked;
    return f(s, c->mask, c->n, k0, u0);
}

/* ---- random ---------------------------------------------------------- */


/* The stream of one call site's one execution: depends on the grid's seed,
 * the site, how often the site ran before in this vm_run and the component;
 * each lane then mixes in its point index (in a grid of blocks, vm.h, the
 * block's seed and the index within the block). Never thread or time. */
static uint32_t random_stream(const VmCall *c, uint32_t seed, uint32_t comp)
{
    uint32_t h = vm_mix32(seed ^ 0x9e3779b9u);
    h = vm_mix32(h ^ (c->stream * 0x85ebca6bu));
    h = vm_mix32(h ^ (c->count * 0xc2b2ae35u));
    return vm_mix32(h ^ (comp * 0x27d4eb2fu + 0x165667b1u));
}

static inline float random_value(uint32_t stream, uint32_t i)
{
    uint32_t h = vm_mix32(stream ^ vm_mix32(i * 0x9e3779b9u + 0x7f4a7c15u));
    return (float)(h >> 8) * (1.0f / 16777216.0f);
}

/* u0: the stream; o0: the values in [0, 1) */
KERNEL_LANES(k_random_lanes_f, PUT(o0, i, random_value(u0, (uint32_t)i)))

/* The low-discrepancy form: the site's execution count is the sample
 * index, and the sites' ordinals pair up as the sequence's two dimensions
 * (Listing 5.3's two random() calls a sample are one 2D point); a
 * triple's other components take pairs of their own. */
static void random_fill_lds(VmCall *c, float *d, uint32_t comp)
{
    uint32_t dim = c->stream + comp * 0x10000u;
    for (int i = 0; i < c->n; i++) {
        if (!c->mask[i])
            continue;
        int local;
        uint32_t seed = vm_lane_seed(c->grid, i, &local);
        uint32_t pt = vm_mix32(seed ^ vm_mix32((uint32_t)local * 0x9e3779b9u + 0x7f4a7c15u));
        uint32_t run = vm_mix32(pt ^ (dim >> 1) * 0x85ebca6bu);
        uint32_t shift = vm_mix32(run ^ ((dim & 1u) ? 0x27d4eb2fu : 0x165667b1u));
        d[i] = c->count < 0x10000u ? vm_lds(dim, c->count, run >> 16, shift)
                                   : random_value(random_stream(c, seed, comp), (uint32_t)local);
    }
}

/* A grid of blocks: each block's stream, each point's index within it. */
static void random_fill(VmCall *c, float *d, uint32_t comp)
{
    const VmGrid *g = c->grid;
    if (g->sampling == VM_SAMPLING_LDS) {
        random_fill_lds(c, d, comp);
        return;
    }
    if (g->blocks && g->nblocks > 0 && c->stride > 1) {
        for (int q = 0; q < g->nblocks; q++) {
            const VmBlock *b = &g->blocks[q];
            uint32_t stream = random_stream(c, g->seed ^ b->seed, comp);
            int end = b->off + b->nu * b->nv;
            for (int i = b->off < 0 ? 0 : b->off; i < end && i < c->n; i++)
                if (c->mask[i])
                    d[i] = random_value(stream, (uint32_t)(i - b->off + b->first));
        }
        return;
    }
    VmCall one = *c;
    one.res.p = d;
    one.res.ncomp = 1;
    RUN_LANES(&one, k_random_lanes_f, 0.0f, random_stream(c, g->seed, comp));
}

void k_random_f(VmCall *c) { random_fill(c, c->res.p, 0); }

void k_random_t(VmCall *c)
{
    for (int k = 0; k < 3; k++)
        random_fill(c, CMP(c->res, k), (uint32_t)k);
}

/* ---- ray tracing ----------------------------------------------------- */

/* rayhittest(P, dir, out Ph, out Nh): one batched service call for the
 * grid's active lanes. The hits land in scratch prefilled with the miss
 * values (dist VM_RAY_MISS, Ph = P, Nh = 0), then blend into the result and
 * outputs, so inactive lanes stay untouched whatever the service does. */
void k_rayhittest(VmCall *c)
{
    int n = c->n, st = c->stride;
    float *restrict tmp = c->scratch;
    float *restrict td = tmp, *restrict tph = tmp + st, *restrict tnh = tmp + 4 * st;
    int active = 0;
    for (int k = 0; k < 3; k++) {
        const float *restrict p = CMP(c->args[0], k);
        VM_FOR(i, n, { tph[k * st + i] = p[i]; tnh[k * st + i] = 0.0f; });
    }
    VM_FOR(i, n, { td[i] = VM_RAY_MISS; });
    for (int i = 0; i < n; i++) {
        c->bytes[i] = c->mask[i] != 0;
        active += c->bytes[i];
    }
    if (active && c->svc && c->svc->rayhittest) {
        VmRayBatch rays = {.n = n,
                           .mask = c->bytes,
                           .raylevel = c->grid->raylevel,
                           .any_hit = (sl_builtins[c->row].flags & BF_ANY_HIT) != 0,
                           .transmission = 1};
        VmRayHits hits = {td, {tph, tph + st, tph + 2 * st}, {tnh, tnh + st, tnh + 2 * st}, {0}};
        for (int k = 0; k < 3; k++) {
            rays.org[k] = CMP(c->args[0], k);
            rays.dir[k] = CMP(c->args[1], k);
        }
        c->svc->rayhittest(c->host, &rays, &hits);
    } else if (active) {
        vm_call_warn_once(c, "rayhittest: the renderer offers no ray tracing; every ray misses");
    }
    float *restrict d = c->res.p;
    KLOOP(c, i, { PUT(d, i, td[i]); });
    for (int k = 0; k < 3; k++) {
        float *restrict ph = CMP(c->args[2], k), *restrict nh = CMP(c->args[3], k);
        const float *restrict sp = tph + k * st, *restrict sn = tnh + k * st;
        KLOOP(c, i, { PUT(ph, i, sp[i]); PUT(nh, i, sn[i]); });
    }
}

/* ---- the table --------------------------------------------------------- */

const VmKernel vm_kernels[] = {
#define B(name, sig, kernel, ...) kernel,
#include "../stdlib/builtins.def"
#undef B
};
const int vm_kernel_count = (int)(sizeof vm_kernels / sizeof vm_kernels[0]);

const VmLanes *const vm_kernel_lanes[] = {
#define B(name, sig, kernel, ...) &kernel##_lanes_set,
#include "../stdlib/builtins.def"
#undef B
};
