/* ri_private.h: what render/ri.c (the C API's context, values, writer and
 * non-geometric requests) and render/ri_geom.c (its primitives) share.
 * Nothing else includes it. */
#ifndef RENDER_RI_PRIVATE_H
#define RENDER_RI_PRIVATE_H

#include <stdarg.h>
#include "../include/ri.h"
#include "rib.h"
#include "rib_private.h"

/* The sizes of a primitive's storage classes: how many values a
 * parameter of each class has (constant always 1). */
typedef struct { long uniform, varying, vertex, facevarying; } RiSizes;
extern const RiSizes ri_one;

/* The start of every call (`call` names it in messages): 0 when a context
 * is open, else -1 after an error. */
int ri_enter(const char *call);
/* An error the API finds in the arguments of the call being made: the
 * call is then not played. */
void ri_error(RtInt code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int ri_in_error(void);
/* 1 after an error when an array the count asks n values of is NULL. */
int ri_missing(const void *p, long n);

/* The request's values, in RIB's order: a bare number, an array of
 * numbers or integers, a string, an array of strings; then the parameter
 * list, each token's values counted by its class from sz. */
void ri_num(float f);
void ri_floats(const float *f, long n);
void ri_ints(const RtInt *x, long n);
void ri_str(const char *s);
void ri_strs(RtToken *s, long n);
void ri_params(const RiSizes *sz, RtInt n, RtToken tokens[], RtPointer parms[]);
/* The end of every call that makes a request: written or played, unless
 * the call was in error. */
void ri_play(const char *request);

/* The basis steps in effect (u, v) and RiBasis's new ones. */
void ri_steps(int step[2]);
void ri_set_steps(int ustep, int vstep);

/* A varargs parameter list as (n, tokens, parms), at most RI_MAX_VARARGS
 * pairs: RI_VARARGS(last named argument, list). */
#define RI_MAX_VARARGS 256
typedef struct { RtInt n; RtToken tokens[RI_MAX_VARARGS]; RtPointer parms[RI_MAX_VARARGS]; } RiList;
void ri_collect(RiList *l, va_list ap);
#define RI_VARARGS(last, list)                                                \
    RiList list;                                                              \
    do {                                                                      \
        va_list ap_;                                                          \
        va_start(ap_, last);                                                  \
        ri_collect(&list, ap_);                                               \
        va_end(ap_);                                                          \
    } while (0)

#endif
