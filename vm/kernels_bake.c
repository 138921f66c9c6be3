/* kernels_bake.c: PRMan 11's bake(file, s, t, value), over services->bake.
 *
 * The call hands the host one batch per grid: the active lanes' s, t and
 * value (a float, or a triple of any kind: a color, point, vector or
 * normal is baked as its three floats, in the space the shader computed
 * it in). The host keeps the samples and writes the file; a host without
 * the service, or one that refuses the batch, warns once at the call site
 * and the shader runs on. The bake file itself and the texture made from
 * it are the host's (render/bake.h, bin/bake2tex).
 *
 * PRMan's point-cloud calls bake3d(file, channels, P, N, ...) and
 * texture3d(file, P, N, ...) are accepted and do nothing but warn once at
 * their call site: rendrib writes and reads no point clouds (its
 * occlusion and indirectdiffuse ray trace what the point-based forms
 * read from them). Both return 0, PRMan's value for a failed call, and
 * texture3d leaves its outputs unchanged. */
#include <stdio.h>
#include "kernels_lanes.h"

void k_bake(VmCall *c)
{
    const char *name = c->args[0].s ? c->args[0].s : "";
    if (!c->svc || !c->svc->bake) {
        vm_call_warn_once(c, "bake: the renderer keeps no bake files (nothing baked)");
        return;
    }
    if (!*name) {
        vm_call_warn_once(c, "bake: a bake file needs a name (nothing baked)");
        return;
    }
    VmBakeBatch b = {.name = name, .n = c->n, .mask = c->bytes, .s = c->args[1].p,
                     .t = c->args[2].p, .nchannels = c->args[3].ncomp == 1 ? 1 : 3};
    for (int k = 0; k < b.nchannels; k++)
        b.v[k] = CMP(c->args[3], k);
    int any = 0;
    for (int i = 0; i < c->n; i++) {
        c->bytes[i] = c->mask[i] != 0;
        any |= c->bytes[i];
    }
    if (!any)
        return;
    char err[320] = "";
    if (c->svc->bake(c->host, &b, err, sizeof err) < 0) {
        char msg[400];
        snprintf(msg, sizeof msg, "bake: %s (nothing baked)", err);
        vm_call_warn_once(c, msg);
    }
}

static void point_cloud_call(VmCall *c, const char *msg)
{
    vm_call_warn_once(c, msg);
    float *restrict d = c->res.p;
    KLOOP(c, i, { PUT(d, i, 0.0f); });
}

void k_bake3d(VmCall *c)
{
    char msg[320];
    snprintf(msg, sizeof msg, "bake3d: point clouds are not written here; nothing is baked to "
             "'%s' (returns 0)", c->args[0].s ? c->args[0].s : "");
    point_cloud_call(c, msg);
}

void k_texture3d(VmCall *c)
{
    char msg[320];
    snprintf(msg, sizeof msg, "texture3d: point clouds are not read here; '%s' is not looked up "
             "(returns 0, the outputs keep their values)", c->args[0].s ? c->args[0].s : "");
    point_cloud_call(c, msg);
}
