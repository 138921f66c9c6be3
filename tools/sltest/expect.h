/* expect.h: shader tests whose expectations are written inside the .sl
 * file, as comments, shared by the project's own runner
 * (tests/tools/shadertest.c) and the users' one (bin/sltest). One row of
 * ST_DIRECTIVES per kind of comment; the parser, the usage text and both
 * runners read it.
 *
 * st_check compiles a file in-process and checks the compiler's errors and
 * warnings; unless the test renders a scene, it then shades a grid of N
 * points on the VM with test services and checks what the shader printed
 * and the warnings it raised. The grid: P = (u, 0, 1) for u = i/(N-1) (u
 * ramps over [0, 1]), N = Ng = (0, 0, -1) facing the eye at the origin,
 * I = P, s = t = u, Cs = Os = 1; rayhittest answers from the plane z = 2
 * (rays with dz > 0 hit it, others miss); named spaces: "world" is camera
 * space moved by (1, 2, 3), "double" camera space scaled by 2, "shear"
 * x_camera = x + z, "shader" and "object" camera space.
 *
 * A file may define several shaders: the first that is not a light is the
 * one run, and every light shader in the file shines on it (in the order
 * written, with their default parameters, their shader space = current
 * space). A file of light shaders alone runs its first one. */
#ifndef TOOLS_SLTEST_EXPECT_H
#define TOOLS_SLTEST_EXPECT_H

#include <stddef.h>
#include <stdint.h>
#include "../../base/base.h"

/* X(ID, spelling after "// ", argument, meaning) */
#define ST_DIRECTIVES(X)                                                                          \
    X(ST_EXPECT, "expect:", "TEXT", "the next line the shader prints (printf) must be TEXT")      \
    X(ST_ERROR, "expect error:", "L:C MSG",                                                       \
      "compiling must fail with \"FILE:L:C: error: MSG...\" (several such lines: every one "      \
      "must be reported)")                                                                        \
    X(ST_ERROR_COUNT, "expect error count:", "N", "exactly N errors (no cascades)")               \
    X(ST_CWARNING, "expect compile warning:", "L:C MSG",                                          \
      "compiling must warn \"FILE:L:C: warning: MSG...\"; a compile warning no line expects "     \
      "fails the test")                                                                           \
    X(ST_WARNING, "expect warning:", "L MSG",                                                     \
      "running must report one warning, at line L, containing MSG (once per grid, not per "       \
      "point); any other fails the test")                                                         \
    X(ST_GRID, "grid:", "N", "shade N points (default 1)")                                        \
    X(ST_PARAM, "param:", "NAME VALUE", "set a float parameter of the shader run")                \
    X(ST_SCENE, "scene:", "FILE.rib",                                                             \
      "(sltest) render this scene, relative to the test, instead of shading the grid")            \
    X(ST_IMAGE, "image:", "NU NV",                                                                \
      "(sltest) without a scene, the size of the grid whose Ci a golden compares (default "      \
      "64 64)")                                                                                   \
    X(ST_GOLDEN, "golden:", "IMAGE [METRIC]",                                                     \
      "(sltest) IMAGE, as the scene writes it (or Ci of the grid without a scene), must match "   \
      "golden/IMAGE; METRIC is any of: fail T (a pixel fails when a channel differs by more than " \
      "T; default 1e-6), failpercent P (at most P% of the pixels may fail; default 0), max M "    \
      "(no channel may differ by more than M), rms R (the RMS difference at most R)")

typedef enum {
#define ST_ID(id, spelling, arg, meaning) id,
    ST_DIRECTIVES(ST_ID)
#undef ST_ID
    ST_NDIRECTIVES
} StDirective;

typedef struct {
    const char *spelling, *arg, *meaning;
} StDirectiveInfo;

extern const StDirectiveInfo st_directives[ST_NDIRECTIVES];

/* One golden image and the metric it is compared by (as idiff counts it). */
typedef struct {
    char *image;          /* the file the test writes, and golden/<image> */
    double fail;          /* per-pixel threshold, default 1e-6 */
    double failpercent;   /* allowed % of failing pixels, default 0 */
    double max;           /* largest allowed difference, default: none */
    double rms;           /* largest allowed RMS, default: none */
    int line;
} StGolden;

typedef struct {
    SL_BUF(char *) expect;        /* expected output lines */
    SL_BUF(char *) errors;        /* expected compile errors, "L:C MSG" */
    SL_BUF(char *) cwarnings;     /* expected compile warnings, "L:C MSG" */
    int error_count;              /* -1: any */
    char *expect_warning;         /* "L MSG" */
    int grid;
    SL_BUF(char *) params;        /* "NAME VALUE" */
    char *scene;                  /* "FILE.rib" as written, or NULL */
    int image[2];                 /* grid image size */
    SL_BUF(StGolden) goldens;
    int ndirectives;              /* how many directive lines the file has */
} StExpect;

/* Reads the directives of the file at path: 0, or -1 with a reason (the
 * file cannot be read, or a directive's argument is malformed). */
int st_read(const char *path, StExpect *e, char *why, size_t n);
void st_free(StExpect *e);

typedef struct {
    const char *incdir;       /* the include path */
    int opt;                  /* optimisation level, -1: slc_init's */
    uint64_t runaway;         /* the VM's runaway budget, 0: its default */
    const char *limit_hint;   /* how to raise it, named in the runaway error (NULL: none) */
    const char *slo_dir;      /* when set, each compiled shader is written there as NAME.slo */
} StOptions;

#define ST_MAX_SHADERS 16

/* The shaders a file compiled to, in the order written. */
typedef struct {
    int n;
    char name[ST_MAX_SHADERS][128];
    int light[ST_MAX_SHADERS];
} StCompiled;

/* Compiles and checks the file (and shades the grid unless e->scene):
 * 1 when every expectation holds, 0 with the first difference in why.
 * compiled (may be NULL) receives the names of the shaders compiled. */
int st_check(const char *path, const StExpect *e, const StOptions *o, StCompiled *compiled,
             char *why, size_t n);

/* The printed output and warnings of a run elsewhere (a render) against
 * the file's "expect:" and "expect warning:" lines: warnings is the text
 * of the run's "FILE:L: warning: MSG" lines; 1 when they agree. */
int st_compare_output(const StExpect *e, const char *out, const char *warnings, int nwarnings,
                      char *why, size_t n);

#endif
