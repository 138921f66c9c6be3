/* builtins.h: the builtin function catalogue, read from builtins.def.
 *
 * A row is identified across the .slo boundary by its key, "name sig"
 * (e.g. "normalize v(v)"), never by its index, so the table can grow without
 * invalidating compiled shaders. */
#ifndef STDLIB_BUILTINS_H
#define STDLIB_BUILTINS_H

#include <stddef.h>
#include "types.h"

/* Services a shader calls; the .slo needs_services mask. The renderer reads
 * it to build only what a scene needs (no BVH when no shader traces). */
#define SL_NEED_TRACE   (1u << 0)  /* rayhittest, trace, occlusion */
#define SL_NEED_TEXTURE (1u << 1)  /* texture, environment, shadow */
#define SL_NEED_DERIVS  (1u << 2)  /* Du, Dv, area, calculatenormal */
#define SL_NEED_LIGHTS  (1u << 3)  /* illuminance, ambient, diffuse, specular */
#define SL_NEED_PRINT   (1u << 4)  /* printf */
#define SL_NEED_EMITS   (1u << 5)  /* a light shader with illuminate or solar:
                                      without it a light is an ambient light */

enum {
    BF_PURE    = 1u << 0,  /* no side effects, result depends only on args */
    BF_VARYING = 1u << 1,  /* result is varying even when all args are uniform */
    BF_DERIV   = 1u << 2,  /* takes derivatives on the grid */
    BF_TRACE   = 1u << 3,  /* calls the ray-tracing service */
    BF_TEXTURE = 1u << 4,  /* calls the texture service */
    BF_LIGHTS  = 1u << 5,  /* runs the light loop */
    BF_PRINT   = 1u << 6,  /* writes output */
    BF_WARNS   = 1u << 7,  /* may report a runtime warning for its call site */
    BF_INTERNAL = 1u << 8, /* reached only through slc's lowering of a statement
                              (illuminance, illuminate, solar); a shader that
                              names it calls an unknown function */
    BF_CHANNEL = 1u << 9,  /* texture-style call: the first argument is a map
                              name that may carry [channel]; slc passes the
                              channel as the second argument (0 without one),
                              so the row's signature starts "(sf" */
    BF_EMITS   = 1u << 10, /* the light-shader side of the light protocol */
    BF_RANDOM  = 1u << 11, /* draws from a per-call-site random stream */
    BF_COMP_X  = 1u << 12, /* reads component 0 of its triple argument (xcomp):
                              slc emits the comp instruction */
    BF_COMP_Y  = 1u << 13, /* component 1 (ycomp) */
    BF_COMP_Z  = 1u << 14, /* component 2 (zcomp) */
    BF_COMP_K  = 1u << 15, /* comp(x, k): component k of a triple, the comp
                              instruction when k is a constant 0, 1 or 2 */
    BF_PER_GRID = 1u << 16, /* one draw per grid: the row slc puts for the
                               BF_RANDOM row of the same signature when that
                               call is the whole value of a uniform variable
                               (uniform float r = random()) */
    BF_OPEN_ARRAY = 1u << 17, /* takes a function's a[] parameter (no length
                                 until the function is inlined) whole: slc
                                 checks it as 4 values and spreads it where
                                 the function is inlined (spline's control
                                 points) */
    BF_NG_DEFAULT = 1u << 18, /* the short form means the row of one more 'v'
                                 argument with Ng there, where the shader type
                                 has Ng (faceforward(N, I), RISpec 3.2) */
    BF_RAYMAP  = 1u << 19, /* the map name "raytrace" traces rays instead of
                              reading a map (sl_builtin_ray_map) */
    BF_REFLMAP = 1u << 20, /* so does the map name "reflection" */
    BF_HIT_TEST = 1u << 21, /* returns a hit distance, more than 1e20 on a
                               miss: a call whose distance is only compared
                               against 1e20 or more and whose outputs are
                               never read takes the BF_ANY_HIT row of its
                               signature (slc/uv_hit.c) */
    BF_ANY_HIT = 1u << 22, /* asks the host for any hit, not the nearest */
    BF_UNIFORM_ARGS = 1u << 23, /* the kernel takes its uniform arguments as
                               they are (one value, varying 0) in a call over
                               the grid too, instead of broadcast into slabs */
    BF_READS_EYE = 1u << 24, /* reads the grid's E and I, which no register of
                                the call names (rayinfo's "origin" and
                                "direction"): the VM adds both to the globals
                                a shader reads (vm_shader_globals) */
};

typedef struct {
    const char *name;
    const char *sig;      /* "r(args)" in type codes, see builtins.def */
    unsigned flags;
    const char *options;  /* the optional "name", value parameters, see
                             builtins.def; NULL when unchecked */
} SlBuiltin;

/* The optional parameters of the texture, environment and shadow rows
 * (vm/kernels_texture.c; the ray-traced forms honour a subset). */
#define SL_TEXTURE_OPTIONS "blur:f sblur:f tblur:f width:f swidth:f twidth:f bias:f fill:f " \
                           "samples:f filter:s(box|gaussian|disk|radial-bspline|closest|point)"
/* environment() also takes "irradiance", 1 (E(N)/pi of the map) and
 * "glossy", roughness (the map over a glossy lobe) */
#define SL_ENVIRONMENT_OPTIONS SL_TEXTURE_OPTIONS " irradiance:f glossy:f"

/* The parameters of PRMan's point-based occlusion and indirectdiffuse
 * (over a baked point cloud), which the ray-traced rows accept and ignore;
 * a call that gives one, or Aqsis's occlusion from shadow maps, stands in
 * for those forms by ray tracing and casts SL_STANDIN_SAMPLES rays where
 * its samples argument (which those forms ignore) is below 1. */
#define SL_STANDIN_SAMPLES 32
#define SL_POINTBASED_OPTIONS "pointbased:f! filename:s! coordsystem:s! hitsides:s! " \
                              "maxsolidangle:f! clamp:f! sortbleeding:f! microbufres:f!"

extern const SlBuiltin sl_builtins[];
extern const int sl_builtin_count;

/* gather's outputs, in the order of the output arguments of its internal
 * row (__gather in builtins.def): X(name, type, shades: asking for it has
 * the hits shaded). */
#define SL_GATHER_OUTPUTS(X)                                                  \
    X("surface:Ci", SLT_COLOR, 1)                                             \
    X("surface:Oi", SLT_COLOR, 1)                                             \
    X("ray:length", SLT_FLOAT, 0)                                             \
    X("ray:direction", SLT_VECTOR, 0)                                         \
    X("ray:origin", SLT_POINT, 0)                                             \
    X("primitive:P", SLT_POINT, 0)                                            \
    X("primitive:N", SLT_NORMAL, 0)
#define SL_GATHER_NOUTPUTS 7

/* The light statements and gather, which slc lowers to calls of internal
 * rows (slc/lower.c): X(id, keyword, key of the row that guards the body
 * (a light statement: `if (row(...) != 0) body`) or runs each sample
 * (gather), the shader types it may appear in (SL_STMT_IN bits), whether
 * it is a light statement). */
#define SL_STMT_IN(t) (1u << (t))
#define SL_STMT_IN_ALL ((1u << SL_SHADERTYPE_COUNT) - 1)
#define SL_STATEMENTS(X)                                                      \
    X(SL_STMT_ILLUMINANCE, "illuminance", "__illuminance f(fspvfovococ)",     \
      SL_STMT_IN(SL_SURFACE) | SL_STMT_IN(SL_VOLUME), 1)                      \
    X(SL_STMT_ILLUMINATE, "illuminate", "__illuminate f(ppvfov)",             \
      SL_STMT_IN(SL_LIGHT), 1)                                                \
    X(SL_STMT_SOLAR, "solar", "__solar f(vfov)", SL_STMT_IN(SL_LIGHT), 1)     \
    X(SL_STMT_GATHER, "gather", "__gather f(ffspvfococofovopoponf*)",         \
      SL_STMT_IN_ALL, 0)

typedef enum {
#define X(id, keyword, key, types, light) id,
    SL_STATEMENTS(X)
#undef X
    SL_STMT_COUNT
} SlStatement;

typedef struct {
    const char *keyword;
    const char *key;       /* "name sig" of its row */
    unsigned types;        /* SL_STMT_IN bits */
    int light;             /* illuminance, illuminate, solar */
} SlStatementInfo;
extern const SlStatementInfo sl_statements[SL_STMT_COUNT];

/* The statement spelt `keyword`, SL_STMT_COUNT when none is. */
SlStatement sl_statement_lookup(const char *keyword);
/* The statement whose row is `row`, SL_STMT_COUNT when none is. */
SlStatement sl_statement_of_row(int row);

/* Rows by name: the first row named `name` at or after `from`, -1 when
 * none is (for (r = sl_builtin_next(nm, 0); r >= 0; r = sl_builtin_next(nm,
 * r + 1))); the flags of all rows of that name, or'd. */
int sl_builtin_next(const char *name, int from);
unsigned sl_builtin_name_flags(const char *name);
/* Does a call of row `row` whose map name is `map` trace rays instead of
 * reading a map (BF_RAYMAP, BF_REFLMAP)? */
int sl_builtin_ray_map(int row, const char *map);

/* The type of row `row`'s optional parameter `name`, SLT_COUNT when it
 * has none of that name. */
SlType sl_builtin_option(int row, const char *name);
/* Optional parameter i (0, 1, ...) of row `row`: its name into buf, its
 * type into *type; 0 when there are not that many. */
int sl_builtin_option_at(int row, int i, char *buf, size_t len, SlType *type);
/* Value v (0, 1, ...) a string option lists ("filter:s(box|gaussian)"):
 * into buf, 0 when there are not that many (or the option lists none). */
int sl_builtin_option_value_at(int row, const char *name, int v, char *buf, size_t len);
/* Is option `name` of row `row` one its kernel accepts and does not honour
 * (marked '!' in builtins.def)? */
int sl_builtin_option_ignored(int row, const char *name);
/* May option `name` of row `row` be `value`: one it lists, or any when it
 * lists none? */
int sl_builtin_option_takes(int row, const char *name, const char *value);

/* Row index of "name sig" or -1. */
int sl_builtin_find_key(const char *key);
/* Write "name sig" of row i into buf. */
void sl_builtin_key(int row, char *buf, size_t len);

/* Parsed signature of row i. */
typedef struct {
    SlType ret;
    int nargs;
    SlType args[16];
    int is_output[16];
    int variadic;
} SlSignature;
int sl_builtin_signature(int row, SlSignature *out);

/* SL_NEED_* service bits implied by a row's flags. */
unsigned sl_builtin_needs(int row);

#endif
