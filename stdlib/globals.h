/* globals.h: the shader global variables, the one list of them.
 *
 * Each global has a fixed id (its bit in the .slo "needs" mask: new ones go
 * at the end), a type, a storage class, and for each of the five shader
 * types whether a shader of that type may read it, write it or not see it
 * at all (RISpec 3.2, chapter 15: the tables of predefined variables per
 * shader type; L, Cl and Ol are for surfaces and volumes inside
 * illuminance). As the spec says, the results of a shader type and Cs, Os,
 * N, s and t wherever they are readable may be written, and P in a surface
 * (as PRMan and BMRT allow: the shading position moves for the rest of the
 * run, the hider's does not) and I in a surface (Pixie's mirror.sl
 * normalises it; what runs after on the grid sees it so); the rest are
 * read-only. Beyond the spec's tables, as Aqsis and Pixie give them: a
 * light reads I, the incident ray at the point being lit (Ps - E, the
 * surface's I: Pixie's ambient lights face N by it) and Ns, the normal at
 * the point being lit (Aqsis's occlusion lights pass occlusion(Ps, Ns);
 * vm/lights.h says which normal), and an imager reads s
 * and t, the pixel's raster position (x + 1/2, y + 1/2, as Aqsis sets
 * them: its filmgrain.sl draws noise(s, t)). An imager leaves its result in Ci and Oi, and may write alpha
 * (BMRT's background.sl sets it; the pixel's alpha is then the alpha it
 * leaves, else the mean of its Oi). The renderer fills the ones a shader's
 * needs mask names and reads back the outputs; one it leaves NULL reads as zero. ncomps is
 * 3 whatever the host gives. */
#ifndef VM_GLOBALS_H
#define VM_GLOBALS_H

#include "types.h"

/* X(enum, source name, type, storage, access, meaning)
 * access: one letter per shader type in SlShaderType order (surface, light,
 * displacement, volume, imager): '-' not defined there, 'r' read-only,
 * 'w' writable. */
#define SL_GLOBAL_LIST(X)                                                                   \
    X(GL_P,      "P",      SLT_POINT,  SLS_VARYING, "wrwrr", "surface position (current space)") \
    X(GL_N,      "N",      SLT_NORMAL, SLS_VARYING, "www--", "shading normal")                 \
    X(GL_Ng,     "Ng",     SLT_NORMAL, SLS_VARYING, "rrr--", "geometric normal")               \
    X(GL_I,      "I",      SLT_VECTOR, SLS_VARYING, "wrrr-", "incident ray, eye to P")         \
    X(GL_E,      "E",      SLT_POINT,  SLS_VARYING, "rrrr-", "eye position")                   \
    X(GL_s,      "s",      SLT_FLOAT,  SLS_VARYING, "www-r", "texture coordinate s")           \
    X(GL_t,      "t",      SLT_FLOAT,  SLS_VARYING, "www-r", "texture coordinate t")           \
    X(GL_u,      "u",      SLT_FLOAT,  SLS_VARYING, "rrr--", "surface parameter u")            \
    X(GL_v,      "v",      SLT_FLOAT,  SLS_VARYING, "rrr--", "surface parameter v")            \
    X(GL_du,     "du",     SLT_FLOAT,  SLS_VARYING, "rrr--", "change in u between grid points") \
    X(GL_dv,     "dv",     SLT_FLOAT,  SLS_VARYING, "rrr--", "change in v between grid points") \
    X(GL_dPdu,   "dPdu",   SLT_VECTOR, SLS_VARYING, "rrr--", "derivative of P along u")        \
    X(GL_dPdv,   "dPdv",   SLT_VECTOR, SLS_VARYING, "rrr--", "derivative of P along v")        \
    X(GL_Cs,     "Cs",     SLT_COLOR,  SLS_VARYING, "w----", "surface colour")                 \
    X(GL_Os,     "Os",     SLT_COLOR,  SLS_VARYING, "w----", "surface opacity")                \
    X(GL_Ci,     "Ci",     SLT_COLOR,  SLS_VARYING, "w--ww", "output colour")                  \
    X(GL_Oi,     "Oi",     SLT_COLOR,  SLS_VARYING, "w--ww", "output opacity")                 \
    X(GL_L,      "L",      SLT_VECTOR, SLS_VARYING, "rw-r-", "direction to light (illuminance)") \
    X(GL_Cl,     "Cl",     SLT_COLOR,  SLS_VARYING, "rw-r-", "light colour (illuminance)")     \
    X(GL_Ol,     "Ol",     SLT_COLOR,  SLS_VARYING, "rw-r-", "light opacity (illuminance)")    \
    X(GL_Ps,     "Ps",     SLT_POINT,  SLS_VARYING, "-r---", "surface point being lit (lights)") \
    X(GL_ncomps, "ncomps", SLT_FLOAT,  SLS_UNIFORM, "rrrrr", "number of colour components")    \
    X(GL_time,   "time",   SLT_FLOAT,  SLS_UNIFORM, "rrrrr", "current shutter time")           \
    X(GL_dtime,  "dtime",  SLT_FLOAT,  SLS_UNIFORM, "rrrrr", "shutter interval")               \
    X(GL_dPdtime,"dPdtime",SLT_VECTOR, SLS_VARYING, "r-r--", "derivative of P in time")        \
    X(GL_alpha,  "alpha",  SLT_FLOAT,  SLS_VARYING, "----w", "pixel coverage (imagers)") \
    X(GL_Ns,     "Ns",     SLT_NORMAL, SLS_VARYING, "-r---", "normal at the point being lit (lights)")

/* Globals a shader type lacks that name another one there, as BMRT and
 * Aqsis read them: X(global, shader type, the global it stands for). Ps in
 * a surface is the point being shaded, P (the RenderMan Companion's
 * windowhighlight.sl reads it). */
#define SL_GLOBAL_ALIAS_LIST(X) \
    X(GL_Ps, SL_SURFACE, GL_P)

/* What a shader of one type may do with a global. */
typedef enum { SL_ACCESS_NONE, SL_ACCESS_READ, SL_ACCESS_WRITE } SlAccess;

typedef enum {
#define X(e, name, type, storage, access, doc) e,
    SL_GLOBAL_LIST(X)
#undef X
    GL_COUNT
} SlGlobal;

#define GL_BIT(g) (1u << (g))

const char *sl_global_name(SlGlobal g);
SlType sl_global_type(SlGlobal g);
SlStorage sl_global_storage(SlGlobal g);
SlAccess sl_global_access(SlGlobal g, SlShaderType t);
int sl_global_writable(SlGlobal g);          /* in a surface shader */
SlGlobal sl_global_lookup(const char *name); /* GL_COUNT when not a global */
SlGlobal sl_global_alias(SlGlobal g, SlShaderType t); /* GL_COUNT when none */

#endif
