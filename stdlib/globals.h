/* globals.h: the shader global variables, the one list of them.
 *
 * Each global has a fixed id (its bit in the .slo "needs" mask), a type, and
 * whether a surface shader may write it. The renderer fills the ones a
 * shader's needs mask names and reads back the outputs. */
#ifndef VM_GLOBALS_H
#define VM_GLOBALS_H

#include "types.h"

/* X(enum, source name, type, writable in a surface shader, meaning) */
#define SL_GLOBAL_LIST(X)                                                     \
    X(GL_P,     "P",     SLT_POINT,  0, "surface position (current space)")   \
    X(GL_N,     "N",     SLT_NORMAL, 1, "shading normal")                      \
    X(GL_Ng,    "Ng",    SLT_NORMAL, 0, "geometric normal")                    \
    X(GL_I,     "I",     SLT_VECTOR, 0, "incident ray, eye to P")              \
    X(GL_E,     "E",     SLT_POINT,  0, "eye position")                        \
    X(GL_s,     "s",     SLT_FLOAT,  0, "texture coordinate s")                \
    X(GL_t,     "t",     SLT_FLOAT,  0, "texture coordinate t")                \
    X(GL_u,     "u",     SLT_FLOAT,  0, "surface parameter u")                 \
    X(GL_v,     "v",     SLT_FLOAT,  0, "surface parameter v")                 \
    X(GL_du,    "du",    SLT_FLOAT,  0, "change in u between grid points")     \
    X(GL_dv,    "dv",    SLT_FLOAT,  0, "change in v between grid points")     \
    X(GL_dPdu,  "dPdu",  SLT_VECTOR, 0, "derivative of P along u")             \
    X(GL_dPdv,  "dPdv",  SLT_VECTOR, 0, "derivative of P along v")             \
    X(GL_Cs,    "Cs",    SLT_COLOR,  0, "surface colour")                      \
    X(GL_Os,    "Os",    SLT_COLOR,  0, "surface opacity")                     \
    X(GL_Ci,    "Ci",    SLT_COLOR,  1, "output colour")                       \
    X(GL_Oi,    "Oi",    SLT_COLOR,  1, "output opacity")                      \
    X(GL_L,     "L",     SLT_VECTOR, 0, "direction to light (illuminance)")    \
    X(GL_Cl,    "Cl",    SLT_COLOR,  0, "light colour (illuminance)")          \
    X(GL_Ol,    "Ol",    SLT_COLOR,  0, "light opacity (illuminance)")         \
    X(GL_Ps,    "Ps",    SLT_POINT,  0, "surface point being lit (lights)")

typedef enum {
#define X(e, name, type, writable, doc) e,
    SL_GLOBAL_LIST(X)
#undef X
    GL_COUNT
} SlGlobal;

#define GL_BIT(g) (1u << (g))

const char *sl_global_name(SlGlobal g);
SlType sl_global_type(SlGlobal g);
int sl_global_writable(SlGlobal g);
SlGlobal sl_global_lookup(const char *name); /* GL_COUNT when not a global */

#endif
