/* ri.c: the RenderMan Interface's C binding (include/ri.h) over the RIB
 * reader's request table. Every Ri call turns its arguments into the
 * values the RIB reader would read for the same request (RibArgs:
 * positional numbers, strings and arrays, then "token" value pairs) and
 * plays them: rendering, through rib_request and the one table of
 * requests in render/rib.c, or writing, as one line of ASCII RIB that
 * reads back to the same values. So a request means the same from a
 * program and from a file, and what a program writes renders the same.
 *
 * Arrangement, in reading order:
 *   context    the current context (each RiBegin opens one; RiContext
 *              switches), the errors (the handler, RiLastError) and the
 *              in-process render
 *   values     building a request's RibArgs; a parameter list's values
 *              counted from each token's type and class and the
 *              primitive's sizes (RISpec 3.2 section 5 and Appendix A)
 *   writer     a request as a line of RIB (%.9g: floats read back exactly)
 *   requests   one short function per Ri call, in ri.h's order; the
 *              geometric primitives are ri_geom.c's (ri_private.h holds
 *              what the two share) */
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ri_private.h"
#include "display.h"
#include "filter.h"
#include "film.h"
#include "reyes.h"
#include "trace.h"

/* ---- context ---------------------------------------------------------- */

/* The sizes of a primitive's storage classes: how many values a
 * parameter of each class has (constant always 1). */
const RiSizes ri_one = {1, 1, 1, 1};

typedef struct RiState {
    int active;
    int writing;             /* RiBegin("file.rib") */
    FILE *out;
    int close_out;
    int depth;               /* block nesting, for the written RIB's indentation */
    int in_error;            /* this call reported an error: it is not played */
    int also_read;           /* writing: this call is also played to the reader (the
                                declarations and shader search paths the written
                                RIB's reader will know) */
    const char *request;     /* the request being built, and the shader it names */
    const char *shader;      /* (NULL: none), whose declarations type bare tokens */
    Scene scene;
    Rib rib;                 /* the reader's state (writing: only the declarations) */
    DisplayCtx display;
    const char *call;        /* the Ri call being made, for messages */
    const char *self;        /* the reader's name for the calls (not a file it reads) */
    int ncalls;
    int nlights, nobjects;
    int step_stack[64][2];   /* writing: the basis steps of the open blocks */
    int step[2];
    int nstep;
    RibArgs args;
    SL_BUF(char *) decls;    /* RiDeclare's returned names */
    int id;                  /* its RtContextHandle */
    struct RiState *next;    /* the open contexts */
} RiState;

/* The current context: one RiBegin made, or, when none is current, an
 * inactive one every call but RiBegin refuses. */
static RiState ri_none;
static RiState *ri = &ri_none;
static RiState *ri_open;
static int ri_last_id;
static RtErrorHandler ri_handler = RiErrorPrint;
RtInt RiLastError = RIE_NOERROR;

RtVoid RiErrorIgnore(RtInt code, RtInt severity, char *message) {}

RtVoid RiErrorPrint(RtInt code, RtInt severity, char *message)
{
    fprintf(stderr, "%s: %s\n", severity >= RIE_ERROR ? "error" : severity == RIE_WARNING
            ? "warning" : "info", message);
}

RtVoid RiErrorAbort(RtInt code, RtInt severity, char *message)
{
    RiErrorPrint(code, severity, message);
    if (severity >= RIE_ERROR)
        exit(1);
}

RtVoid RiErrorHandler(RtErrorHandler handler)
{
    ri_handler = handler ? handler : RiErrorPrint;
}

static void ri_say(RtInt code, RtInt severity, const char *msg)
{
    if (severity >= RIE_ERROR)
        RiLastError = code;
    char buf[1200];
    snprintf(buf, sizeof buf, "%s", msg);
    ri_handler(code, severity, buf);
}

void ri_error(RtInt code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void ri_error(RtInt code, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    char full[1100];
    snprintf(full, sizeof full, "%s: %s", ri->call ? ri->call : "Ri", msg);
    ri->in_error = 1;
    if (ri->active)
        ri->scene.nerrors++;
    ri_say(code, RIE_ERROR, full);
}

/* The scene code's messages (RibConfig.report): those of a call name the
 * call, those of a file it reads (ReadArchive) the file and line. */
static void ri_report(void *user, const char *file, int line, int is_error, const char *message)
{
    char full[1200];
    if (file == ri->self || !file)
        snprintf(full, sizeof full, "%s: %s", ri->call ? ri->call : "RiEnd", message);
    else
        snprintf(full, sizeof full, "%s:%d: %s", file, line, message);
    ri_say(RIE_CONSISTENCY, is_error ? RIE_ERROR : RIE_WARNING, full);
}

/* Each RiWorldEnd: the frame rendered and its Displays written. */
static void ri_render_world(Scene *scene, void *user)
{
    if (scene->nerrors) {
        ri_say(RIE_CONSISTENCY, RIE_ERROR, "RiWorldEnd: the frame is not rendered because of "
               "errors");
        return;
    }
    char err[512] = "";
    TraceScene *ts = NULL;
    if (scene->needs_services & SL_NEED_TRACE) {
        ts = trace_build(scene, err, sizeof err);
        if (!ts) {
            char msg[600];
            snprintf(msg, sizeof msg, "RiWorldEnd: cannot build the ray-tracing scene: %s",
                     err[0] ? err : "unknown reason");
            ri_say(RIE_NOMEM, RIE_ERROR, msg);
            return;
        }
    }
    Film film;
    RenderStats st;
    memset(&film, 0, sizeof film);
    memset(&st, 0, sizeof st);
    if (film_init(&film, scene->opt.xres, scene->opt.yres) < 0 ||
        reyes_render(scene, ts, &film, &st) < 0) {
        ri_say(RIE_NOMEM, RIE_ERROR, "RiWorldEnd: out of memory for the film");
    } else {
        if (st.shader_errors)
            ri_say(RIE_CONSISTENCY, RIE_ERROR, "RiWorldEnd: shaders reported runtime errors");
        if (display_write_all(&ri->display, &scene->opt, &film) < 0)
            ri_say(RIE_SYSTEM, RIE_ERROR, "RiWorldEnd: a display could not be written");
    }
    film_free(&film);
    trace_free(ts);
}

int ri_enter(const char *call)
{
    ri->call = call;
    ri->in_error = 0;
    ri->also_read = 0;
    ri->shader = NULL;
    if (!ri->active) {
        ri_error(RIE_NOTSTARTED, "called outside RiBegin/RiEnd");
        return -1;
    }
    ri->ncalls++;
    return 0;
}

/* ---- values ----------------------------------------------------------- */

static RibVal *ri_val(int is_str, int bracketed, int n)
{
    RibVal v;
    memset(&v, 0, sizeof v);
    v.is_str = is_str;
    v.bracketed = bracketed;
    v.n = n;
    v.line = ri->ncalls;
    if (n > 0 && is_str)
        v.s = sl_arena_alloc(&ri->rib.req, sizeof(char *) * (size_t)n);
    else if (n > 0)
        v.f = sl_arena_alloc(&ri->rib.req, sizeof(float) * (size_t)n);
    SL_PUSH(ri->args, v);
    return &ri->args.data[ri->args.len - 1];
}

void ri_num(float f)
{
    ri_val(0, 0, 1)->f[0] = f;
}

int ri_missing(const void *p, long n)
{
    if (n > 0 && !p) {
        ri_error(RIE_MISSINGDATA, "an array of %ld values is NULL", n);
        return 1;
    }
    return 0;
}

void ri_floats(const float *f, long n)
{
    if (ri_missing(f, n))
        return;
    RibVal *v = ri_val(0, 1, (int)n);
    if (n > 0)
        memcpy(v->f, f, sizeof(float) * (size_t)n);
}

void ri_ints(const RtInt *x, long n)
{
    if (ri_missing(x, n))
        return;
    RibVal *v = ri_val(0, 1, (int)n);
    for (long i = 0; i < n; i++)
        v->f[i] = (float)x[i];
}

void ri_str(const char *s)
{
    ri_val(1, 0, 1)->s[0] = (char *)(s ? s : "");
}

void ri_strs(RtToken *s, long n)
{
    if (ri_missing(s, n))
        return;
    RibVal *v = ri_val(1, 1, (int)n);
    for (long i = 0; i < n; i++)
        v->s[i] = s[i] ? s[i] : "";
}

/* The values of parameter `tok` on a request of sizes sz, or -1 after an
 * error (an unknown token or type). A bare token of a request naming a
 * shader is typed as the RIB reader types it: by the shader's declaration
 * first, then by RiDeclare and the standard names. *decl is the token as
 * the written RIB gives it: with the shader's declaration ("float
 * doBendNormal") where the standard names and RiDeclare know it otherwise. */
static long ri_param_count(RtToken tok, const RiSizes *sz, RibDeclType *t, const char **decl)
{
    const char *name;
    int errors = ri->scene.nerrors;
    *decl = tok;
    if (rib_parse_decl(&ri->rib, ri->ncalls, tok, t, &name, 1) < 0 || ri->scene.nerrors != errors) {
        ri->in_error = 1;
        return -1;
    }
    int found = RIB_NOT_A_SHADER_REQUEST;
    if (t->type == RT_UNKNOWN && ri->shader) {
        ri->rib.req_line = ri->ncalls;
        found = rib_shader_token(&ri->rib, ri->request, ri->shader, name, t);
    }
    RibDeclType known;
    if (found == RIB_SHADER_DECLARES)
        rib_lookup_name(&ri->rib, name, &known);
    if (found == RIB_SHADER_DECLARES &&
        (known.type != t->type || known.arraylen != t->arraylen)) {
        char arr[16] = "";
        if (t->arraylen > 1)
            snprintf(arr, sizeof arr, "[%d]", t->arraylen);
        size_t n = strlen(name) + sizeof arr + 16;
        char *d = sl_arena_alloc(&ri->rib.req, n);
        snprintf(d, n, "%s%s %s", rib_type_name(t->type), arr, name);
        *decl = d;
    } else if (t->type == RT_UNKNOWN) {
        rib_lookup_name(&ri->rib, name, t);
    }
    if (t->type == RT_UNKNOWN && found == RIB_SHADER_LACKS) {
        ri_error(RIE_BADTOKEN, "unknown token '%s': shader '%s' has no parameter '%s' and "
                 "it is not declared (RiDeclare, or inline as \"uniform float %s\")", tok,
                 ri->shader, name, name);
        return -1;
    }
    if (t->type == RT_UNKNOWN && found == RIB_SHADER_NOT_FOUND) {
        ri_error(RIE_BADTOKEN, "unknown token '%s': shader '%s' that would declare it is not "
                 "found on the path '%s' (declare it with RiDeclare or inline, as \"uniform "
                 "float %s\")", tok, ri->shader, rib_shader_path(&ri->rib), name);
        return -1;
    }
    if (t->type == RT_UNKNOWN) {
        ri_error(RIE_BADTOKEN, "unknown token '%s' in the parameter list (declare it with "
                 "RiDeclare or inline, as \"uniform float %s\")", tok, name);
        return -1;
    }
    long per = t->type == RT_STRING ? 1 : rib_type_floats(t->type);
    long count = 1;
    switch (t->cls) {
    case RC_CONSTANT: count = 1; break;
    case RC_NONE:
    case RC_UNIFORM: count = sz->uniform; break;
    case RC_VARYING: count = sz->varying; break;
    case RC_VERTEX: count = sz->vertex; break;
    case RC_FACEVARYING: count = sz->facevarying; break;
    }
    return per * t->arraylen * count;
}

/* The parameter list (n tokens and their values) after the positional
 * values already pushed. */
void ri_params(const RiSizes *sz, RtInt n, RtToken tokens[], RtPointer parms[])
{
    if (n < 0) {
        ri_error(RIE_RANGE, "%d parameters", (int)n);
        return;
    }
    for (RtInt i = 0; i < n && !ri->in_error; i++) {
        if (!tokens[i]) {
            ri_error(RIE_BADTOKEN, "parameter %d has no token", (int)i + 1);
            return;
        }
        RibDeclType t;
        const char *decl;
        long count = ri_param_count(tokens[i], sz, &t, &decl);
        if (count < 0)
            return;
        if (count > (1L << 28)) {
            ri_error(RIE_LIMIT, "parameter '%s' would have %ld values", tokens[i], count);
            return;
        }
        if (count > 0 && !parms[i]) {
            ri_error(RIE_MISSINGDATA, "parameter '%s' has no values", tokens[i]);
            return;
        }
        ri_str(ri->writing ? decl : tokens[i]);
        if (t.type == RT_STRING)
            ri_strs(parms[i], count);
        else if (t.type == RT_INT)
            ri_ints(parms[i], count);
        else
            ri_floats(parms[i], count);
    }
}

void ri_collect(RiList *l, va_list ap)
{
    l->n = 0;
    for (;;) {
        RtToken tok = va_arg(ap, RtToken);
        if (!tok)
            break;
        RtPointer p = va_arg(ap, RtPointer);
        if (l->n == RI_MAX_VARARGS) {
            ri_error(RIE_LIMIT, "more than %d parameters (use the V form)", RI_MAX_VARARGS);
            break;
        }
        l->tokens[l->n] = tok;
        l->parms[l->n++] = p;
    }
}

/* ---- writer ----------------------------------------------------------- */

static void ri_write_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(f, "\\%c", *p);
        else if (*p == '\n')
            fputs("\\n", f);
        else if (*p < 32 || *p >= 127)
            fprintf(f, "\\%03o", *p);
        else
            fputc(*p, f);
    }
    fputc('"', f);
}

static int ri_ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

static void ri_write(const char *name)
{
    FILE *f = ri->out;
    if (ri_ends_with(name, "End") && ri->depth > 0)
        ri->depth--;
    for (int i = 0; i < ri->depth; i++)
        fputs("  ", f);
    fputs(name, f);
    for (int i = 0; i < ri->args.len; i++) {
        const RibVal *v = &ri->args.data[i];
        fputc(' ', f);
        if (v->bracketed)
            fputc('[', f);
        for (int k = 0; k < v->n; k++) {
            if (k)
                fputc(' ', f);
            if (v->is_str)
                ri_write_str(f, v->s[k]);
            else
                fprintf(f, "%.9g", (double)v->f[k]);
        }
        if (v->bracketed)
            fputc(']', f);
    }
    fputc('\n', f);
    if (ri_ends_with(name, "Begin"))
        ri->depth++;
}

void ri_play(const char *request)
{
    if (!ri->in_error) {
        if (ri->writing)
            ri_write(request);
        if (!ri->writing || ri->also_read)
            rib_request(&ri->rib, request, ri->ncalls, &ri->args);
    }
    ri->args.len = 0;
    sl_arena_reset(&ri->rib.req);
}

/* The parameter list of a request named `request` whose first value is
 * the name `name`: a shader's name, when the request binds one, types its
 * bare tokens. */
static void ri_named_params(const char *request, RtToken name, RtInt n, RtToken tokens[],
                            RtPointer parms[])
{
    ri->request = request;
    ri->shader = name;
    ri_params(&ri_one, n, tokens, parms);
    ri->shader = NULL;
}

/* A request of a shader or option kind: a name, then a parameter list of
 * single values; `also_read`: writing, it is read as well. */
static void ri_named_ex(const char *call, const char *request, RtToken name, RtInt n,
                        RtToken tokens[], RtPointer parms[], int also_read)
{
    if (ri_enter(call) < 0)
        return;
    if (!name) {
        ri_error(RIE_MISSINGDATA, "no name");
        return;
    }
    ri_str(name);
    ri_named_params(request, name, n, tokens, parms);
    ri->also_read = also_read;
    ri_play(request);
}

static void ri_named(const char *call, const char *request, RtToken name, RtInt n,
                     RtToken tokens[], RtPointer parms[])
{
    ri_named_ex(call, request, name, n, tokens, parms, 0);
}

static void ri_simple(const char *call, const char *request)
{
    if (ri_enter(call) < 0)
        return;
    ri_play(request);
}

static void ri_nums(const char *call, const char *request, const float *v, int n)
{
    if (ri_enter(call) < 0)
        return;
    for (int i = 0; i < n; i++)
        ri_num(v[i]);
    ri_play(request);
}

static void ri_token(const char *call, const char *request, RtToken s)
{
    if (ri_enter(call) < 0)
        return;
    ri_str(s);
    ri_play(request);
}

/* ---- requests: declarations, filters ---------------------------------- */

RtToken RiDeclare(char *name, char *declaration)
{
    if (ri_enter("RiDeclare") < 0 || !name)
        return RI_NULL;
    ri_str(name);
    ri_str(declaration ? declaration : "");
    ri->also_read = 1;
    ri_play("Declare");
    char *copy = sl_strndup(name, strlen(name));
    SL_PUSH(ri->decls, copy);
    return copy;
}

static const struct { RtFilterFunc fn; FilterType type; } ri_filters[] = {
    {RiBoxFilter, FILTER_BOX},           {RiGaussianFilter, FILTER_GAUSSIAN},
    {RiTriangleFilter, FILTER_TRIANGLE}, {RiCatmullRomFilter, FILTER_CATMULLROM},
    {RiSincFilter, FILTER_SINC},
};

#define RI_FILTER_FN(fn, type)                                                 \
    RtFloat fn(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth)          \
    {                                                                          \
        return filter_weight(type, xwidth, ywidth, x, y);                     \
    }
RI_FILTER_FN(RiBoxFilter, FILTER_BOX)
RI_FILTER_FN(RiGaussianFilter, FILTER_GAUSSIAN)
RI_FILTER_FN(RiTriangleFilter, FILTER_TRIANGLE)
RI_FILTER_FN(RiCatmullRomFilter, FILTER_CATMULLROM)
RI_FILTER_FN(RiSincFilter, FILTER_SINC)

/* The name RIB gives filter function f; NULL after an error. */
static const char *ri_filter_name(RtFilterFunc f)
{
    for (size_t i = 0; i < sizeof ri_filters / sizeof ri_filters[0]; i++)
        if (ri_filters[i].fn == f)
            return filter_name(ri_filters[i].type);
    ri_error(RIE_UNIMPLEMENT, "only RiBoxFilter, RiGaussianFilter, RiTriangleFilter, "
             "RiCatmullRomFilter and RiSincFilter can be named in RIB");
    return NULL;
}

/* ---- requests: structure ---------------------------------------------- */

/* RiBegin makes a new context, current until RiContext names another;
 * the one current before it stays open. */
RtVoid RiBegin(RtToken name)
{
    RiState *prev = ri;
    ri = sl_malloc(sizeof *ri);
    memset(ri, 0, sizeof *ri);
    ri->call = "RiBegin";
    if (name && strncmp(name, "launch:", 7) != 0) {
        int std = strcmp(name, "-") == 0;
        ri->out = std ? stdout : fopen(name, "w");
        if (!ri->out) {
            ri_error(RIE_NOFILE, "cannot write '%s'", name);
            sl_free(ri);
            ri = prev;
            return;
        }
        ri->close_out = !std;
        ri->writing = 1;
        fputs("##RenderMan RIB\nversion 3.04\n", ri->out);
    }
    scene_init(&ri->scene);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.report = ri_report;
    cfg.max_errors = INT_MAX;
    cfg.world_end = ri->writing ? NULL : ri_render_world;
    /* the folder of the RIB written is on its reader's shader search path */
    const char *slash = ri->writing && ri->close_out ? strrchr(name, '/') : NULL;
    char *dir = slash ? sl_strndup(name, (size_t)(slash - name) + (slash == name)) : NULL;
    rib_session_init(&ri->rib, &ri->scene, &cfg, "RiBegin", dir);
    sl_free(dir);
    ri->self = ri->rib.file;
    display_init(&ri->display, stderr);
    ri->step[0] = ri->step[1] = RI_BEZIERSTEP;
    ri->active = 1;
    ri->id = ++ri_last_id;
    ri->next = ri_open;
    ri_open = ri;
}

RtContextHandle RiGetContext(void)
{
    return ri->active ? (RtContextHandle)(intptr_t)ri->id : RI_NULL;
}

RtVoid RiContext(RtContextHandle handle)
{
    for (RiState *c = ri_open; c; c = c->next)
        if ((intptr_t)handle == c->id) {
            ri = c;
            return;
        }
    ri->call = "RiContext";
    ri->in_error = 1;
    ri_say(RIE_BADHANDLE, RIE_ERROR, "RiContext: not the handle of an open context "
           "(RiGetContext's, before its RiEnd)");
}

RtVoid RiEnd(void)
{
    if (ri_enter("RiEnd") < 0)
        return;
    if (!ri->writing) {
        ri->rib.line = ri->ncalls;
        rib_session_end(&ri->rib, "RiEnd");
    } else if (ri->close_out) {
        if (fclose(ri->out) != 0)
            ri_error(RIE_SYSTEM, "the RIB file could not be written");
    } else {
        fflush(ri->out);
    }
    rib_session_free(&ri->rib);
    display_close(&ri->display);
    scene_free(&ri->scene);
    SL_BUF_FREE(ri->args);
    for (int i = 0; i < ri->decls.len; i++)
        sl_free(ri->decls.data[i]);
    SL_BUF_FREE(ri->decls);
    for (RiState **c = &ri_open; *c; c = &(*c)->next)
        if (*c == ri) {
            *c = ri->next;
            break;
        }
    sl_free(ri);
    ri = &ri_none;
}

/* Writing: the basis steps are attributes, saved by the blocks. */
static void ri_steps_push(void)
{
    if (ri->nstep < 64)
        memcpy(ri->step_stack[ri->nstep], ri->step, sizeof ri->step);
    ri->nstep++;
}

static void ri_steps_pop(void)
{
    if (ri->nstep > 0 && --ri->nstep < 64)
        memcpy(ri->step, ri->step_stack[ri->nstep], sizeof ri->step);
}

void ri_set_steps(int ustep, int vstep)
{
    ri->step[0] = ustep, ri->step[1] = vstep;
}

int ri_in_error(void)
{
    return ri->in_error;
}

void ri_steps(int step[2])
{
    if (ri->writing) {
        step[0] = ri->step[0], step[1] = ri->step[1];
    } else {
        step[0] = ri->rib.attr->basis_step[0];
        step[1] = ri->rib.attr->basis_step[1];
    }
}

RtVoid RiFrameBegin(RtInt frame)
{
    if (ri_enter("RiFrameBegin") < 0)
        return;
    ri_num((float)frame);
    ri_steps_push();
    ri_play("FrameBegin");
}

RtVoid RiFrameEnd(void)
{
    ri_steps_pop();
    ri_simple("RiFrameEnd", "FrameEnd");
}

RtVoid RiWorldBegin(void)
{
    ri_steps_push();
    ri_simple("RiWorldBegin", "WorldBegin");
}

RtVoid RiWorldEnd(void)
{
    ri_steps_pop();
    ri_simple("RiWorldEnd", "WorldEnd");
}

RtVoid RiAttributeBegin(void)
{
    ri_steps_push();
    ri_simple("RiAttributeBegin", "AttributeBegin");
}

RtVoid RiAttributeEnd(void)
{
    ri_steps_pop();
    ri_simple("RiAttributeEnd", "AttributeEnd");
}

RtVoid RiTransformBegin(void) { ri_simple("RiTransformBegin", "TransformBegin"); }
RtVoid RiTransformEnd(void) { ri_simple("RiTransformEnd", "TransformEnd"); }
RtVoid RiSolidBegin(RtToken operation) { ri_token("RiSolidBegin", "SolidBegin", operation); }
RtVoid RiSolidEnd(void) { ri_simple("RiSolidEnd", "SolidEnd"); }

RtObjectHandle RiObjectBegin(void)
{
    if (ri_enter("RiObjectBegin") < 0)
        return NULL;
    int h = ++ri->nobjects;
    ri_num((float)h);
    ri_steps_push();
    ri_play("ObjectBegin");
    return (RtObjectHandle)(intptr_t)h;
}

RtVoid RiObjectEnd(void)
{
    ri_steps_pop();
    ri_simple("RiObjectEnd", "ObjectEnd");
}

RtVoid RiObjectInstance(RtObjectHandle handle)
{
    if (ri_enter("RiObjectInstance") < 0)
        return;
    intptr_t h = (intptr_t)handle;
    if (h < 1 || h > ri->nobjects) {
        ri_error(RIE_BADHANDLE, "not a handle RiObjectBegin returned");
        return;
    }
    ri_num((float)h);
    ri_play("ObjectInstance");
}

RtVoid RiMotionBeginV(RtInt n, RtFloat times[])
{
    if (ri_enter("RiMotionBegin") < 0)
        return;
    if (n < 1 || n > 64) {
        ri_error(RIE_RANGE, "%d times (1 to 64)", (int)n);
        return;
    }
    ri_floats(times, n);
    ri_play("MotionBegin");
}

RtVoid RiMotionBegin(RtInt n, ...)
{
    RtFloat times[64];
    va_list ap;
    va_start(ap, n);
    for (RtInt i = 0; i < n && i < 64; i++)
        times[i] = (RtFloat)va_arg(ap, double);
    va_end(ap);
    RiMotionBeginV(n, times);
}

RtVoid RiMotionEnd(void) { ri_simple("RiMotionEnd", "MotionEnd"); }

RtArchiveHandle RiArchiveBeginV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiArchiveBegin", "ArchiveBegin", name, n, tokens, parms);
    return name;
}

RtArchiveHandle RiArchiveBegin(RtToken name, ...)
{
    RI_VARARGS(name, l);
    return RiArchiveBeginV(name, l.n, l.tokens, l.parms);
}

RtVoid RiArchiveEnd(void) { ri_simple("RiArchiveEnd", "ArchiveEnd"); }

/* A comment ("comment": "# ...", "structure": "## ...") or verbatim text
 * in the RIB written; nothing when rendering. */
RtVoid RiArchiveRecord(RtToken type, char *format, ...)
{
    if (ri_enter("RiArchiveRecord") < 0 || !ri->writing || !type || !format)
        return;
    char text[4096];
    va_list ap;
    va_start(ap, format);
    vsnprintf(text, sizeof text, format, ap);
    va_end(ap);
    if (strcmp(type, "verbatim") == 0) {
        fputs(text, ri->out);
        return;
    }
    const char *lead = strcmp(type, "structure") == 0 ? "##" : "#";
    for (char *line = text, *next; line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = 0;
        fprintf(ri->out, "%s%s\n", lead, line);
    }
}

RtVoid RiReadArchiveV(RtToken name, RtArchiveCallback callback, RtInt n, RtToken tokens[],
                      RtPointer parms[])
{
    ri_named("RiReadArchive", "ReadArchive", name, n, tokens, parms);
}

RtVoid RiReadArchive(RtToken name, RtArchiveCallback callback, ...)
{
    RI_VARARGS(callback, l);
    RiReadArchiveV(name, callback, l.n, l.tokens, l.parms);
}

/* ---- requests: options ------------------------------------------------ */

RtVoid RiFormat(RtInt xres, RtInt yres, RtFloat aspect)
{
    float v[3] = {(float)xres, (float)yres, aspect};
    ri_nums("RiFormat", "Format", v, 3);
}

RtVoid RiFrameAspectRatio(RtFloat aspect)
{
    ri_nums("RiFrameAspectRatio", "FrameAspectRatio", &aspect, 1);
}

RtVoid RiScreenWindow(RtFloat left, RtFloat right, RtFloat bottom, RtFloat top)
{
    float v[4] = {left, right, bottom, top};
    ri_nums("RiScreenWindow", "ScreenWindow", v, 4);
}

RtVoid RiCropWindow(RtFloat xmin, RtFloat xmax, RtFloat ymin, RtFloat ymax)
{
    float v[4] = {xmin, xmax, ymin, ymax};
    ri_nums("RiCropWindow", "CropWindow", v, 4);
}

RtVoid RiProjectionV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiProjection", "Projection", name, n, tokens, parms);
}

RtVoid RiProjection(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiProjectionV(name, l.n, l.tokens, l.parms);
}

RtVoid RiClipping(RtFloat hither, RtFloat yon)
{
    float v[2] = {hither, yon};
    ri_nums("RiClipping", "Clipping", v, 2);
}

RtVoid RiDepthOfField(RtFloat fstop, RtFloat focallength, RtFloat focaldistance)
{
    float v[3] = {fstop, focallength, focaldistance};
    ri_nums("RiDepthOfField", "DepthOfField", v, 3);
}

RtVoid RiShutter(RtFloat min, RtFloat max)
{
    float v[2] = {min, max};
    ri_nums("RiShutter", "Shutter", v, 2);
}

RtVoid RiPixelVariance(RtFloat variation)
{
    ri_nums("RiPixelVariance", "PixelVariance", &variation, 1);
}

RtVoid RiPixelSamples(RtFloat xsamples, RtFloat ysamples)
{
    float v[2] = {xsamples, ysamples};
    ri_nums("RiPixelSamples", "PixelSamples", v, 2);
}

RtVoid RiPixelFilter(RtFilterFunc filter, RtFloat xwidth, RtFloat ywidth)
{
    if (ri_enter("RiPixelFilter") < 0)
        return;
    const char *name = ri_filter_name(filter);
    if (!name)
        return;
    ri_str(name);
    ri_num(xwidth);
    ri_num(ywidth);
    ri_play("PixelFilter");
}

RtVoid RiExposure(RtFloat gain, RtFloat gamma)
{
    float v[2] = {gain, gamma};
    ri_nums("RiExposure", "Exposure", v, 2);
}

RtVoid RiImagerV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiImager", "Imager", name, n, tokens, parms);
}

RtVoid RiImager(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiImagerV(name, l.n, l.tokens, l.parms);
}

RtVoid RiQuantize(RtToken type, RtInt one, RtInt min, RtInt max, RtFloat ditheramplitude)
{
    if (ri_enter("RiQuantize") < 0)
        return;
    ri_str(type);
    ri_num((float)one);
    ri_num((float)min);
    ri_num((float)max);
    ri_num(ditheramplitude);
    ri_play("Quantize");
}

RtVoid RiDisplayV(char *name, RtToken type, RtToken mode, RtInt n, RtToken tokens[],
                  RtPointer parms[])
{
    if (ri_enter("RiDisplay") < 0)
        return;
    if (!name || !type || !mode) {
        ri_error(RIE_MISSINGDATA, "needs a name, a type and a mode");
        return;
    }
    ri_str(name);
    ri_str(type);
    ri_str(mode);
    ri_params(&ri_one, n, tokens, parms);
    ri_play("Display");
}

RtVoid RiDisplay(char *name, RtToken type, RtToken mode, ...)
{
    RI_VARARGS(mode, l);
    RiDisplayV(name, type, mode, l.n, l.tokens, l.parms);
}

RtVoid RiHiderV(RtToken type, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiHider", "Hider", type, n, tokens, parms);
}

RtVoid RiHider(RtToken type, ...)
{
    RI_VARARGS(type, l);
    RiHiderV(type, l.n, l.tokens, l.parms);
}

/* Writing, Option "searchpath" is read as well: the shaders that type
 * bare tokens are looked for where the written RIB's reader will look. */
RtVoid RiOptionV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named_ex("RiOption", "Option", name, n, tokens, parms,
                name && strcmp(name, "searchpath") == 0);
}

RtVoid RiOption(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiOptionV(name, l.n, l.tokens, l.parms);
}

/* ---- requests: attributes --------------------------------------------- */

RtVoid RiColor(RtColor color)
{
    if (ri_enter("RiColor") < 0)
        return;
    ri_floats(color, 3);
    ri_play("Color");
}

RtVoid RiOpacity(RtColor color)
{
    if (ri_enter("RiOpacity") < 0)
        return;
    ri_floats(color, 3);
    ri_play("Opacity");
}

RtVoid RiTextureCoordinates(RtFloat s1, RtFloat t1, RtFloat s2, RtFloat t2, RtFloat s3,
                            RtFloat t3, RtFloat s4, RtFloat t4)
{
    float v[8] = {s1, t1, s2, t2, s3, t3, s4, t4};
    ri_nums("RiTextureCoordinates", "TextureCoordinates", v, 8);
}

static RtLightHandle ri_light(const char *call, const char *request, RtToken name, RtInt n,
                              RtToken tokens[], RtPointer parms[])
{
    if (ri_enter(call) < 0)
        return NULL;
    if (!name) {
        ri_error(RIE_MISSINGDATA, "no shader name");
        return NULL;
    }
    int h = ++ri->nlights;
    ri_str(name);
    ri_num((float)h);
    ri_named_params(request, name, n, tokens, parms);
    int bad = ri->in_error;
    ri_play(request);
    return bad ? NULL : (RtLightHandle)(intptr_t)h;
}

RtLightHandle RiLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    return ri_light("RiLightSource", "LightSource", name, n, tokens, parms);
}

RtLightHandle RiLightSource(RtToken name, ...)
{
    RI_VARARGS(name, l);
    return RiLightSourceV(name, l.n, l.tokens, l.parms);
}

RtLightHandle RiAreaLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    return ri_light("RiAreaLightSource", "AreaLightSource", name, n, tokens, parms);
}

RtLightHandle RiAreaLightSource(RtToken name, ...)
{
    RI_VARARGS(name, l);
    return RiAreaLightSourceV(name, l.n, l.tokens, l.parms);
}

RtVoid RiIlluminate(RtLightHandle light, RtBoolean onoff)
{
    if (ri_enter("RiIlluminate") < 0)
        return;
    intptr_t h = (intptr_t)light;
    if (h < 1 || h > ri->nlights) {
        ri_error(RIE_BADHANDLE, "not a handle RiLightSource or RiAreaLightSource returned");
        return;
    }
    ri_num((float)h);
    ri_num(onoff ? 1.0f : 0.0f);
    ri_play("Illuminate");
}

RtVoid RiSurfaceV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiSurface", "Surface", name, n, tokens, parms);
}

RtVoid RiSurface(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiSurfaceV(name, l.n, l.tokens, l.parms);
}

RtVoid RiDisplacementV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiDisplacement", "Displacement", name, n, tokens, parms);
}

RtVoid RiDisplacement(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiDisplacementV(name, l.n, l.tokens, l.parms);
}

RtVoid RiAtmosphereV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiAtmosphere", "Atmosphere", name, n, tokens, parms);
}

RtVoid RiAtmosphere(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiAtmosphereV(name, l.n, l.tokens, l.parms);
}

RtVoid RiInteriorV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiInterior", "Interior", name, n, tokens, parms);
}

RtVoid RiInterior(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiInteriorV(name, l.n, l.tokens, l.parms);
}

RtVoid RiExteriorV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiExterior", "Exterior", name, n, tokens, parms);
}

RtVoid RiExterior(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiExteriorV(name, l.n, l.tokens, l.parms);
}

RtVoid RiShadingRate(RtFloat size) { ri_nums("RiShadingRate", "ShadingRate", &size, 1); }

RtVoid RiShadingInterpolation(RtToken type)
{
    ri_token("RiShadingInterpolation", "ShadingInterpolation", type);
}

RtVoid RiMatte(RtBoolean onoff)
{
    float v = onoff ? 1.0f : 0.0f;
    ri_nums("RiMatte", "Matte", &v, 1);
}

RtVoid RiDetail(RtBound bound)
{
    if (ri_enter("RiDetail") < 0)
        return;
    ri_floats(bound, 6);
    ri_play("Detail");
}

RtVoid RiDetailRange(RtFloat minvisible, RtFloat lowertransition, RtFloat uppertransition,
                     RtFloat maxvisible)
{
    float v[4] = {minvisible, lowertransition, uppertransition, maxvisible};
    ri_nums("RiDetailRange", "DetailRange", v, 4);
}

RtVoid RiGeometricApproximation(RtToken type, RtFloat value)
{
    if (ri_enter("RiGeometricApproximation") < 0)
        return;
    ri_str(type);
    ri_num(value);
    ri_play("GeometricApproximation");
}

RtVoid RiGeometricRepresentation(RtToken type)
{
    ri_token("RiGeometricRepresentation", "GeometricRepresentation", type);
}

RtVoid RiOrientation(RtToken orientation)
{
    ri_token("RiOrientation", "Orientation", orientation);
}

RtVoid RiReverseOrientation(void) { ri_simple("RiReverseOrientation", "ReverseOrientation"); }

RtVoid RiSides(RtInt nsides)
{
    float v = (float)nsides;
    ri_nums("RiSides", "Sides", &v, 1);
}

RtVoid RiAttributeV(RtToken name, RtInt n, RtToken tokens[], RtPointer parms[])
{
    ri_named("RiAttribute", "Attribute", name, n, tokens, parms);
}

RtVoid RiAttribute(RtToken name, ...)
{
    RI_VARARGS(name, l);
    RiAttributeV(name, l.n, l.tokens, l.parms);
}

/* ---- requests: transformations ---------------------------------------- */

RtVoid RiIdentity(void) { ri_simple("RiIdentity", "Identity"); }

RtVoid RiTransform(RtMatrix transform)
{
    if (ri_enter("RiTransform") < 0)
        return;
    ri_floats(&transform[0][0], 16);
    ri_play("Transform");
}

RtVoid RiConcatTransform(RtMatrix transform)
{
    if (ri_enter("RiConcatTransform") < 0)
        return;
    ri_floats(&transform[0][0], 16);
    ri_play("ConcatTransform");
}

RtVoid RiPerspective(RtFloat fov) { ri_nums("RiPerspective", "Perspective", &fov, 1); }

RtVoid RiTranslate(RtFloat dx, RtFloat dy, RtFloat dz)
{
    float v[3] = {dx, dy, dz};
    ri_nums("RiTranslate", "Translate", v, 3);
}

RtVoid RiRotate(RtFloat angle, RtFloat dx, RtFloat dy, RtFloat dz)
{
    float v[4] = {angle, dx, dy, dz};
    ri_nums("RiRotate", "Rotate", v, 4);
}

RtVoid RiScale(RtFloat sx, RtFloat sy, RtFloat sz)
{
    float v[3] = {sx, sy, sz};
    ri_nums("RiScale", "Scale", v, 3);
}

RtVoid RiSkew(RtFloat angle, RtFloat dx1, RtFloat dy1, RtFloat dz1, RtFloat dx2, RtFloat dy2,
              RtFloat dz2)
{
    float v[7] = {angle, dx1, dy1, dz1, dx2, dy2, dz2};
    ri_nums("RiSkew", "Skew", v, 7);
}

RtVoid RiCoordinateSystem(RtToken space)
{
    ri_token("RiCoordinateSystem", "CoordinateSystem", space);
}

RtVoid RiCoordSysTransform(RtToken space)
{
    ri_token("RiCoordSysTransform", "CoordSysTransform", space);
}

/* ---- requests: texture maps ------------------------------------------- */

/* The filter and widths every Make request ends its positional values with. */
static int ri_filter_widths(RtFilterFunc filter, RtFloat swidth, RtFloat twidth)
{
    const char *name = ri_filter_name(filter);
    if (!name)
        return -1;
    ri_str(name);
    ri_num(swidth);
    ri_num(twidth);
    return 0;
}

RtVoid RiMakeTextureV(char *picturename, char *texturename, RtToken swrap, RtToken twrap,
                      RtFilterFunc filter, RtFloat swidth, RtFloat twidth, RtInt n,
                      RtToken tokens[], RtPointer parms[])
{
    if (ri_enter("RiMakeTexture") < 0)
        return;
    ri_str(picturename);
    ri_str(texturename);
    ri_str(swrap);
    ri_str(twrap);
    if (ri_filter_widths(filter, swidth, twidth) == 0)
        ri_params(&ri_one, n, tokens, parms);
    ri_play("MakeTexture");
}

RtVoid RiMakeTexture(char *picturename, char *texturename, RtToken swrap, RtToken twrap,
                     RtFilterFunc filter, RtFloat swidth, RtFloat twidth, ...)
{
    RI_VARARGS(twidth, l);
    RiMakeTextureV(picturename, texturename, swrap, twrap, filter, swidth, twidth, l.n,
                   l.tokens, l.parms);
}

RtVoid RiMakeLatLongEnvironmentV(char *picturename, char *texturename, RtFilterFunc filter,
                                 RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                                 RtPointer parms[])
{
    if (ri_enter("RiMakeLatLongEnvironment") < 0)
        return;
    ri_str(picturename);
    ri_str(texturename);
    if (ri_filter_widths(filter, swidth, twidth) == 0)
        ri_params(&ri_one, n, tokens, parms);
    ri_play("MakeLatLongEnvironment");
}

RtVoid RiMakeLatLongEnvironment(char *picturename, char *texturename, RtFilterFunc filter,
                                RtFloat swidth, RtFloat twidth, ...)
{
    RI_VARARGS(twidth, l);
    RiMakeLatLongEnvironmentV(picturename, texturename, filter, swidth, twidth, l.n,
                              l.tokens, l.parms);
}

RtVoid RiMakeCubeFaceEnvironmentV(char *px, char *nx, char *py, char *ny, char *pz, char *nz,
                                  char *texturename, RtFloat fov, RtFilterFunc filter,
                                  RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                                  RtPointer parms[])
{
    if (ri_enter("RiMakeCubeFaceEnvironment") < 0)
        return;
    const char *faces[6] = {px, nx, py, ny, pz, nz};
    for (int i = 0; i < 6; i++)
        ri_str(faces[i]);
    ri_str(texturename);
    ri_num(fov);
    if (ri_filter_widths(filter, swidth, twidth) == 0)
        ri_params(&ri_one, n, tokens, parms);
    ri_play("MakeCubeFaceEnvironment");
}

RtVoid RiMakeCubeFaceEnvironment(char *px, char *nx, char *py, char *ny, char *pz, char *nz,
                                 char *texturename, RtFloat fov, RtFilterFunc filter,
                                 RtFloat swidth, RtFloat twidth, ...)
{
    RI_VARARGS(twidth, l);
    RiMakeCubeFaceEnvironmentV(px, nx, py, ny, pz, nz, texturename, fov, filter, swidth,
                               twidth, l.n, l.tokens, l.parms);
}

RtVoid RiMakeShadowV(char *picturename, char *texturename, RtInt n, RtToken tokens[],
                     RtPointer parms[])
{
    if (ri_enter("RiMakeShadow") < 0)
        return;
    ri_str(picturename);
    ri_str(texturename);
    ri_params(&ri_one, n, tokens, parms);
    ri_play("MakeShadow");
}

RtVoid RiMakeShadow(char *picturename, char *texturename, ...)
{
    RI_VARARGS(texturename, l);
    RiMakeShadowV(picturename, texturename, l.n, l.tokens, l.parms);
}

/* ---- standard tokens -------------------------------------------------- */

RtToken RI_FRAMEBUFFER = "framebuffer", RI_FILE = "file";
RtToken RI_RGB = "rgb", RI_RGBA = "rgba", RI_RGBZ = "rgbz", RI_RGBAZ = "rgbaz", RI_A = "a",
        RI_Z = "z", RI_AZ = "az";
RtToken RI_PERSPECTIVE = "perspective", RI_ORTHOGRAPHIC = "orthographic";
RtToken RI_HIDDEN = "hidden", RI_PAINT = "paint";
RtToken RI_CONSTANT = "constant", RI_SMOOTH = "smooth";
RtToken RI_FLATNESS = "flatness", RI_FOV = "fov";
RtToken RI_AMBIENTLIGHT = "ambientlight", RI_POINTLIGHT = "pointlight",
        RI_DISTANTLIGHT = "distantlight", RI_SPOTLIGHT = "spotlight";
RtToken RI_INTENSITY = "intensity", RI_LIGHTCOLOR = "lightcolor", RI_FROM = "from",
        RI_TO = "to", RI_CONEANGLE = "coneangle", RI_CONEDELTAANGLE = "conedeltaangle",
        RI_BEAMDISTRIBUTION = "beamdistribution";
RtToken RI_MATTE = "matte", RI_METAL = "metal", RI_SHINYMETAL = "shinymetal",
        RI_PLASTIC = "plastic", RI_PAINTEDPLASTIC = "paintedplastic";
RtToken RI_KA = "Ka", RI_KD = "Kd", RI_KS = "Ks", RI_ROUGHNESS = "roughness", RI_KR = "Kr",
        RI_TEXTURENAME = "texturename", RI_SPECULARCOLOR = "specularcolor";
RtToken RI_DEPTHCUE = "depthcue", RI_FOG = "fog", RI_BUMPY = "bumpy";
RtToken RI_MINDISTANCE = "mindistance", RI_MAXDISTANCE = "maxdistance",
        RI_BACKGROUND = "background", RI_DISTANCE = "distance", RI_AMPLITUDE = "amplitude";
RtToken RI_INSIDE = "inside", RI_OUTSIDE = "outside", RI_LH = "lh", RI_RH = "rh";
RtToken RI_P = "P", RI_PZ = "Pz", RI_PW = "Pw", RI_N = "N", RI_NP = "Np", RI_CS = "Cs",
        RI_OS = "Os", RI_S = "s", RI_T = "t", RI_ST = "st";
RtToken RI_BILINEAR = "bilinear", RI_BICUBIC = "bicubic", RI_LINEAR = "linear",
        RI_CUBIC = "cubic";
RtToken RI_PRIMITIVE = "primitive", RI_INTERSECTION = "intersection", RI_UNION = "union",
        RI_DIFFERENCE = "difference";
RtToken RI_PERIODIC = "periodic", RI_NONPERIODIC = "nonperiodic", RI_CLAMP = "clamp",
        RI_BLACK = "black";
RtToken RI_IGNORE = "ignore", RI_PRINT = "print", RI_ABORT = "abort", RI_HANDLER = "handler";
RtToken RI_IDENTIFIER = "identifier", RI_NAME = "name", RI_COMMENT = "comment",
        RI_STRUCTURE = "structure", RI_VERBATIM = "verbatim";
RtToken RI_WIDTH = "width", RI_CONSTANTWIDTH = "constantwidth";
RtToken RI_CURRENT = "current", RI_WORLD = "world", RI_OBJECT = "object", RI_SHADER = "shader",
        RI_RASTER = "raster", RI_NDC = "NDC", RI_SCREEN = "screen", RI_CAMERA = "camera",
        RI_EYE = "eye";
RtToken RI_CATMULLCLARK = "catmull-clark", RI_LOOP = "loop", RI_HOLE = "hole",
        RI_CREASE = "crease", RI_CORNER = "corner", RI_INTERPOLATEBOUNDARY = "interpolateboundary";
