/* fuzz_slo.c: libFuzzer entry for the .slo loader and the VM. The input is
 * the bytes of a .slo file; one the loader accepts (it validates every
 * index, operand and jump once) is instantiated with its defaults and run
 * on a 4 x 4 grid whose globals all hold fixed finite values, under a small
 * runaway budget, with no lights and a host that offers only diagnostics
 * (dropped, as is printf's output).
 * Crashes and sanitizer reports are findings; load errors and runtime
 * errors are the expected answers to bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"
#include "../vm/slo.h"
#include "../vm/vm.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len);

static void quiet(void *host, VmDiagLevel level, const char *file, int line, const char *msg) {}
static void no_print(void *host, const char *text) {}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len)
{
    char err[512];
    SloShader *slo = slo_read_mem(data, len, "fuzz.slo", err, sizeof err);
    if (!slo)
        return 0;
    VmShader *sh = vm_shader_from_slo(slo, err, sizeof err);
    if (!sh)
        return 0;
    VmInstance *inst = vm_instance_new(sh);
    VmServices svc;
    memset(&svc, 0, sizeof svc);
    svc.diag = quiet;
    svc.print = no_print;
    VmExec *e = vm_exec_new(&svc, NULL);
    vm_exec_set_insn_limit(e, 100000);
    VmGrid g;
    memset(&g, 0, sizeof g);
    g.n = 16;
    g.nu = g.nv = 4;
    g.stride = vm_pad(g.n);
    g.seed = 1;
    for (int q = 0; q < GL_COUNT; q++) {
        int nf = sl_kind_floats(sl_type_kind(sl_global_type((SlGlobal)q)));
        g.g[q] = vm_alloc_floats((size_t)nf * (size_t)g.stride);
        for (int i = 0; i < nf * g.stride; i++)
            g.g[q][i] = 0.25f + 0.5f * (float)((i * 7 + q) % 5) - (float)(i % 3);
    }
    vm_run(e, inst, &g);
    for (int q = 0; q < GL_COUNT; q++)
        vm_free(g.g[q]);
    vm_exec_free(e);
    vm_instance_free(inst);
    vm_shader_free(sh);
    return 0;
}
