/* fuzz_slc.c: libFuzzer entry for the compiler. The input is shading
 * language source (compiled at -O2 when its length is odd, -O0 when even);
 * every shader it yields is written to .slo bytes, read back by the
 * loader, which validates it, and written again: the two byte strings must
 * be equal, so the round trip loses nothing. Diagnostics go to /dev/null;
 * crashes, sanitizer reports and a round trip that differs are findings. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../base/base.h"
#include "../slc/slc.h"
#include "../vm/slo.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len);

static FILE *devnull(void)
{
    static FILE *f;
    if (!f)
        f = fopen("/dev/null", "w");
    return f;
}

static void round_trip(SloShader *s)
{
    unsigned char *a = NULL, *b = NULL;
    size_t na = 0, nb = 0;
    char err[512];
    if (slo_write_mem(s, &a, &na) != 0)
        abort();
    SloShader *r = slo_read_mem(a, na, "fuzz.slo", err, sizeof err);
    if (!r) {
        fprintf(stderr, "a shader slc wrote does not load: %s\n", err);
        abort();
    }
    if (slo_write_mem(r, &b, &nb) != 0 || na != nb || memcmp(a, b, na) != 0) {
        fprintf(stderr, "a shader read back writes other bytes (%zu, %zu)\n", na, nb);
        abort();
    }
    slo_free(r);
    sl_free(a);
    sl_free(b);
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len)
{
    char *text = malloc(len + 1);
    if (!text)
        return 0;
    memcpy(text, data, len);
    text[len] = 0;
    Slc c;
    slc_init(&c);
    c.opt_level = len & 1 ? 2 : 0;
    c.diag.out = devnull();
    int count = 0;
    SloShader **sh = slc_compile_source(&c, "fuzz.sl", text, &count);
    for (int i = 0; i < count; i++) {
        round_trip(sh[i]);
        slo_free(sh[i]);
    }
    sl_free(sh);
    slc_free(&c);
    free(text);
    return 0;
}
