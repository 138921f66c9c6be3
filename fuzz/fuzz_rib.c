/* fuzz_rib.c: libFuzzer entry for the RIB reader and a tiny render. The
 * input is a RIB file (text, gzip or binary encoding). The scene is made in
 * sandbox mode (no program run, no file written: RunProgram and the Make*
 * requests are refused, bake files dropped; images are never written) with
 * a 1 MB input limit, and every WorldEnd without errors renders on one
 * thread at most 16 x 16 pixels, 2 x 2 samples, under a small runaway
 * budget, into a film that is then dropped. Worlds that read texture maps
 * are parsed but not rendered (OpenImageIO is not instrumented). Crashes,
 * hangs and sanitizer reports are findings. */
#include <stdio.h>
#include <string.h>
#include "../render/rib.h"
#include "../render/reyes.h"
#include "../render/trace.h"
#include "../stdlib/builtins.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len);

static void tiny_render(Scene *s, void *user)
{
    Options *o = &s->opt;
    if (s->nerrors || ((s->needs_services | s->needs_light_services) & SL_NEED_TEXTURE))
        return;
    o->xres = o->xres < 1 ? 1 : o->xres > 16 ? 16 : o->xres;
    o->yres = o->yres < 1 ? 1 : o->yres > 16 ? 16 : o->yres;
    o->xsamples = o->xsamples > 2 ? 2 : o->xsamples;
    o->ysamples = o->ysamples > 2 ? 2 : o->ysamples;
    o->threads = 1;
    o->runaway = 100000;
    char err[256];
    TraceScene *ts = s->needs_services & SL_NEED_TRACE ? trace_build(s, err, sizeof err) : NULL;
    Film f;
    memset(&f, 0, sizeof f);
    RenderStats st;
    reyes_render(s, ts, &f, &st);
    film_free(&f);
    trace_free(ts);
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t len)
{
    static FILE *devnull;
    if (!devnull)
        devnull = fopen("/dev/null", "w");
    Scene s;
    scene_init(&s);
    s.opt.sandbox = 1;
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.diag = devnull;
    cfg.threads = 1;
    cfg.max_input = 1 << 20;
    cfg.world_end = tiny_render;
    rib_parse_mem(&s, (const char *)data, len, "fuzz.rib", &cfg);
    scene_free(&s);
    return 0;
}
