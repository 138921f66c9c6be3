/* rib_private.h: what the RIB reader's files share: the reader's state,
 * tokens, request arguments and typed parameters (rib_args.c reads them;
 * rib.c, rib_shade.c, rib_geom.c and rib_blocks.c turn requests into the
 * scene), and the handlers rib.c's request table names. Nothing outside
 * render/rib*.c and the C API over them (render/ri.c) includes it. */
#ifndef RENDER_RIB_PRIVATE_H
#define RENDER_RIB_PRIVATE_H

#include <stdarg.h>
#include <stdio.h>
#include "rib.h"
#include "scene.h"

/* ---- lexer ---------------------------------------------------------- */

typedef enum { TK_EOF, TK_NUM, TK_STR, TK_LBRACK, TK_RBRACK, TK_NAME, TK_BAD } TokKind;

typedef struct {
    TokKind kind;
    int line;
    double num;
    char *str;          /* TK_STR: in the request arena */
    char name[64];      /* TK_NAME: held here, it outlives the arena reset */
} Token;

/* ---- arguments and parameters --------------------------------------- */

typedef struct {
    int is_str;
    int bracketed;
    int n;
    float *f;           /* n numbers (is_str == 0) */
    char **s;           /* n strings (is_str == 1) */
    int line;
} RibVal;

typedef enum {
    RT_UNKNOWN, RT_FLOAT, RT_INT, RT_COLOR, RT_POINT, RT_VECTOR, RT_NORMAL,
    RT_HPOINT, RT_MATRIX, RT_MPOINT, RT_STRING
} RibType;



/* A primitive variable's storage class (RISpec section 5): RC_NONE when
 * the declaration names none (uniform, as RISpec defaults). "facevertex"
 * is read as facevarying. */
typedef enum { RC_NONE, RC_CONSTANT, RC_UNIFORM, RC_VARYING, RC_VERTEX, RC_FACEVARYING } RibClass;

typedef struct {
    RibType type;
    int arraylen;       /* elements of the type, 1 unless declared "type[n]" */
    RibClass cls;
} RibDeclType;

typedef struct {
    const char *name;   /* scene arena */
    RibDeclType t;
} RibDecl;


typedef struct {
    const char *name;   /* the parameter name without its declaration */
    RibDeclType t;
    int bare;           /* no type was written in the request */
    const RibVal *val;
    int line;
} RibParam;

/* ---- graphics state -------------------------------------------------- */

/* LV_SOLID only checks SolidBegin/SolidEnd balance (it restores nothing);
 * LV_OBJECT brackets an ObjectInstance's replay like an attribute block. */
typedef enum { LV_ATTRIBUTE, LV_TRANSFORM, LV_WORLD, LV_FRAME, LV_SOLID, LV_OBJECT } LevelKind;

/* The current transform is kept in double precision and composed in it,
 * so that a world and a camera far from the origin (1e9 units away) cancel
 * to the small numbers of camera space; Rib.xform is its float copy, what
 * primitives and shaders take. */
typedef struct { double m[4][4]; } RibMat;

typedef struct {
    LevelKind kind;
    int line;
    Mat4 xform;
    RibMat xformd;
    Attributes *attr;
} RibLevel;

typedef struct {
    const char *name;   /* as written in Surface */
    VmShader *shader;   /* NULL: not found or failed to load */
} RibShaderEntry;

/* A request inside ObjectBegin/ObjectEnd, kept (in the scene arena) for
 * ObjectInstance to play again where it is instanced. */
typedef struct {
    char name[64];
    const char *file;
    int line;
    RibVal *vals;
    int nvals;
} RibRecorded;

typedef struct {
    const char *handle;        /* a number or a string, as written */
    RibRecorded *reqs;
    int nreqs;
} RibObject;
typedef SL_BUF(RibObject) RibObjectBuf;

/* ReadArchive and ObjectInstance nest at most this deep. */
#define RIB_MAX_NESTING 100
#define RIB_MAX_WARNINGS RIB_MAX_WARNINGS_SHOWN

typedef struct {
    Scene *scene;
    FILE *diag;
    RibReportFn report;
    int max_errors;
    int threads_override;
    RibWorldFn world_end;
    void *user;
    const char *file;          /* scene arena */
    const char *default_path;  /* shader search path before any Option */

    const char *src;
    size_t len, pos;
    int line;
    Token look;
    int have_look;
    /* binary RIB (RISpec 3.2 Appendix C): requests and strings defined by
     * code, and the floats of an encoded array still to come */
    const char *bin_requests[256];
    SL_BUF(const char *) bin_strings;
    int bin_floats_left;

    SlArena req;               /* this request's tokens and values */
    int req_line;
    const char *req_name;
    char req_name_buf[64];

    SL_BUF(RibLevel) stack;
    Mat4 xform;                /* float copy of xformd */
    RibMat xformd;
    RibMat world_to_camera;    /* the camera transform at WorldBegin */
    Attributes *attr;
    int attr_shared;           /* attr is referenced elsewhere: copy before changing */
    int in_world, in_frame;
    Options frame_opt;         /* options saved at FrameBegin */
    int last_frame;            /* the number of the latest FrameBegin (0 before any) */
    int stop;                  /* too many errors */

    SL_BUF(RibDecl) decls;
    SL_BUF(RibShaderEntry) shader_cache;

    int nwarnings_shown;       /* warnings printed; beyond RIB_MAX_WARNINGS only counted */
    int nest;                  /* ReadArchive / ObjectInstance depth */
    int defining, object_line; /* inside ObjectBegin (1) or ArchiveBegin (2) of that
                                  line: requests are recorded */
    const char *object_handle;
    SL_BUF(RibRecorded) object_reqs;
    RibObjectBuf objects;
    RibObjectBuf archives;   /* ArchiveBegin: named inline archives */
    int in_motion, motion_line, motion_times, motion_seen; /* MotionBegin [times] */
    int solid_warned, dof_warned, interp_warned, lod_warned, volume_warned;
    int filter_line;           /* the PixelFilter, for the checks at WorldBegin */
    int display_line;
    int *light_buf;            /* the light list made last (scene arena): a list
                                  that is all of its light_used entries grows in place */
    int light_used, light_cap;
    uint64_t max_input;        /* RibConfig's, or RIB_DEFAULT_MAX_INPUT */
    uint64_t max_token, max_request; /* RibConfig's, or 0 for the defaults */
} Rib;

typedef SL_BUF(RibVal) RibArgs;
typedef SL_BUF(RibParam) RibParams;

/* "file:line: error: message" / "...: warning: ..." on the diagnostic stream. */
void rib_error(Rib *r, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void rib_warning(Rib *r, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The next token without taking it, and taking it. */
Token rib_lex_peek(Rib *r);
Token rib_lex_take(Rib *r);
void rib_read_args(Rib *r, RibArgs *args);
int rib_take_nums(Rib *r, const RibArgs *a, int *pos, float *out, int want);
const char *rib_take_str(Rib *r, const RibArgs *a, int *pos, const char *what);
int rib_no_more(Rib *r, const RibArgs *a, int pos);
int rib_type_floats(RibType t);
const char *rib_type_name(RibType t);
int rib_parse_decl(Rib *r, int line, const char *decl, RibDeclType *t, const char **name,
                   int want_name);
/* The type of a bare parameter name: Declare first, then the standard
 * names; RT_UNKNOWN when neither knows it. */
void rib_lookup_name(Rib *r, const char *name, RibDeclType *t);
int rib_take_params_ex(Rib *r, const RibArgs *a, int pos, RibParams *out,
                       int bare_unchecked);
int rib_take_params(Rib *r, const RibArgs *a, int pos, RibParams *out);
int rib_param_floats(Rib *r, const RibParam *p, float *out, int want);
const char *rib_param_str(Rib *r, const RibParam *p);

/* ---- requests --------------------------------------------------------- */

/* A request handler, as rib.c's request table names it. Requests that
 * share a handler differ by the table's variant column, handed over as
 * `variant` (the handler's enum below, or 0). */
typedef void RibRequest(Rib *r, const RibArgs *a, int variant);

/* Variants: Displacement or Atmosphere; LightSource or AreaLightSource;
 * Patch or PatchMesh. MakeTexture, MakeLatLongEnvironment and MakeShadow
 * pass their OIIO_MAKE_* mode, the quadrics their QuadricKind, Color and
 * Opacity RIB_COLOR and RIB_OPACITY. */
enum { RIB_DISPLACEMENT, RIB_ATMOSPHERE };
enum { RIB_LIGHT, RIB_AREALIGHT };
enum { RIB_PATCH, RIB_PATCHMESH };
enum { RIB_COLOR, RIB_OPACITY };

/* rib.c: the graphics state the other request files change, and the
 * request loop that ObjectInstance and ReadArchive go back through. */
Attributes *rib_attr_mut(Rib *r);
void rib_push(Rib *r, LevelKind kind);
int rib_pop(Rib *r, LevelKind kind);
const char *rib_scene_str(Rib *r, const char *s);
int rib_need_world(Rib *r);
/* A bracketed array of non-negative integers (`what` names it in errors)
 * into *out (free with sl_free); 0, or -1 after a located error. */
int rib_int_array(Rib *r, const RibVal *v, const char *what, int **out);
Prim *rib_new_prim(Rib *r, PrimType type);
void rib_dispatch(Rib *r, const RibArgs *a);
void rib_run_requests(Rib *r);
/* A reader with no input of its own yet: the state RiBegin makes, or a
 * file's before its first request (`name` names it in messages, `dir` is
 * searched for shaders). rib_request plays one request, rib_session_end
 * closes what is still open at the end of the input (`what` names that
 * point in messages), rib_session_free frees the state. */
void rib_session_init(Rib *r, Scene *scene, const RibConfig *cfg, const char *name,
                      const char *dir);
void rib_request(Rib *r, const char *name, int line, const RibArgs *a);
void rib_session_end(Rib *r, const char *what);
void rib_session_free(Rib *r);
/* The byte limits on RIB input: the whole, one token, one request. */
typedef struct {
    uint64_t input, token, request;   /* 0: the defaults of rib.h */
} RibLimits;

/* The whole of a RIB file (gzip or not; "-": the standard input), malloc'd.
 * NULL with the reason in err when it cannot be read, has more than the
 * input limit's bytes (the reason then names the line reached and the
 * limit), or holds a token or request past its limit (rib_scan). */
char *rib_read_text(const char *path, size_t *lenp, const RibLimits *lim, char *err,
                    size_t errlen);
/* The reason for input past the limit, for rib_read_text and RunProgram. */
void rib_too_large(char *err, size_t errlen, const char *text, size_t len, uint64_t limit);
/* The limits in effect: Option "limits" "inputsize", "tokensize" and
 * "requestsize", else the command line's. */
RibLimits rib_limits(const Rib *r);

/* rib_scan.c: follows input as it is read, in pieces, far enough to see a
 * token or a request that does not end (rib_scan: -1 with the reason and
 * the line where it began in err). */
typedef struct {
    uint64_t max_token, max_request;
    int state, len_left, unit;
    uint64_t token, request, skip, len_value;
    size_t line, token_line, request_line;
} RibScan;
void rib_scan_init(RibScan *s, uint64_t max_token, uint64_t max_request);
int rib_scan(RibScan *s, const char *text, size_t n, char *err, size_t errlen);

/* rib_shade.c: shaders, lights, textures and named spaces. */
RibRequest req_surface, req_displacement, req_interior, req_imager, req_lightsource,
    req_maketexture,
    req_makecubefaceenvironment,
    req_illuminate, req_coordinatesystem;
int rib_file_exists(const char *path);
/* How a parameter list types the bare name `token` for request `request`
 * naming shader `shader`: the shader's own declaration of it (aliases
 * included), which beats Declare and the standard names. RIB_SHADER_DECLARES
 * sets *t (type and array length); the shader is looked for along the
 * search path and kept as the request will load it, but one not found is
 * not reported here. */
enum { RIB_SHADER_DECLARES, RIB_SHADER_LACKS, RIB_SHADER_NOT_FOUND, RIB_NOT_A_SHADER_REQUEST };
int rib_shader_token(Rib *r, const char *request, const char *shader, const char *token,
                     RibDeclType *t);
/* The shader search path in effect: Option "searchpath" "shader", else the default. */
const char *rib_shader_path(Rib *r);
const char *rib_handle(Rib *r, const RibArgs *a, int *pos, const char *what);

/* rib_geom.c: primitives and their bases. */
/* TextureCoordinates: a patch's default (s, t) corners, which run as (u,
 * v) over the patch or mesh, mapped bilinearly onto the four given. */
void rib_texcoords(const Rib *r, float st[4][2]);
RibRequest req_quadric, req_sphere, req_generalpolygon, req_polygon, req_basis, req_patch,
    req_texturecoordinates,
    req_pointspolygons, req_pointsgeneralpolygons, req_geometry;
int rib_set_basis(Attributes *at, int which, const char *name);
/* A request's primitive variable (a parameter other than the standard
 * ones), its values as given. */
typedef struct {
    const char *name;        /* scene arena */
    SlType type;
    int arraylen;            /* 0: not an array */
    RibClass cls;            /* RC_NONE: uniform */
    int nf;                  /* floats per value, 0 for strings */
    int n;                   /* values given */
    const float *f;
    const char *const *s;    /* scene arena */
    int line;
} RibPv;
/* Parameter p as a primitive variable; 0 when it is one, 1 when it is
 * skipped with a warning, -1 on error. */
int rib_take_primvar(Rib *r, const RibParam *p, RibPv *out);
/* A warning when some of the n points lies beyond float-safe range. */
void rib_check_extent(Rib *r, int line, const float *P, int n);
/* Count arrays: the sum of c[0..n), each at least `least`, or -1 after a
 * located error ("'Request': ITEM i has c[i] UNITS"). */
long rib_count_sum(Rib *r, int line, const int *c, int n, int least, const char *item,
                   const char *units);

/* Whether every index of v[0..n) names one of npoints points (a located
 * error when one does not). */
int rib_check_indices(Rib *r, int line, const int *v, int n, int npoints);

/* rib_subdiv.c: SubdivisionMesh. */
RibRequest req_subdivisionmesh;

/* rib_curves.c: Curves and Points. */
RibRequest req_curves, req_points;

/* rib_nurbs.c: NURBS patches and trim curves. */
RibRequest req_nupatch, req_trimcurve;

/* rib_blocks.c: solids, motion blocks, objects and archives. */
RibRequest req_solidbegin, req_solidend, req_motionbegin, req_motionend, req_objectbegin,
    req_objectend, req_objectinstance, req_readarchive, req_procedural, req_archivebegin, req_archiveend;
/* rib_blobby.c */
RibRequest req_blobby;
/* rib_lod.c: Detail and DetailRange; the detail of a bound reaching the eye. */
#define RIB_DETAIL_MAX 1e38f
RibRequest req_detail, req_detailrange;
void rib_record(Rib *r, const RibArgs *a);

#endif
