/* scene.h: the renderer's scene description, what the RIB reader builds and
 * the rest of the renderer consumes (data flows one way: rib.c fills a Scene,
 * reyes.c renders it into a Film, display.c writes the Film).
 *
 * Spaces: every primitive keeps its object-to-camera matrix. Camera space is
 * the shading language's "current" space (x right, y up, z into the screen,
 * left-handed). World space is what the BVH traces in (world_to_camera maps
 * between). Matrices are row-major 4x4 applied to row vectors as in the
 * RenderMan Interface (p' = p * M), so a RIB ConcatTransform's 16 numbers load
 * directly. */
#ifndef RENDER_SCENE_H
#define RENDER_SCENE_H

#include <stdint.h>
#include "../base/base.h"
#include "../vm/vm.h"
#include "filter.h"

typedef struct { float m[4][4]; } Mat4;

Mat4 mat4_identity(void);
Mat4 mat4_mul(Mat4 a, Mat4 b);                  /* a then b: p * a * b */
Mat4 mat4_translate(float x, float y, float z);
Mat4 mat4_scale(float x, float y, float z);
Mat4 mat4_rotate(float degrees, float x, float y, float z); /* RiRotate */
int mat4_invert(Mat4 m, Mat4 *out);             /* 0 on success, -1 singular */
void mat4_point(const Mat4 *m, const float p[3], float out[3]);   /* w divide */
void mat4_vector(const Mat4 *m, const float v[3], float out[3]);  /* no translation */
/* Normals transform by the inverse transpose: pass the inverse of the point matrix. */
void mat4_normal(const Mat4 *inverse, const float n[3], float out[3]);

typedef enum { PROJ_PERSPECTIVE, PROJ_ORTHOGRAPHIC } Projection;

/* RiNuPatch and RiTrimCurve data (render/nurbs.h). */
typedef struct NuPatch NuPatch;
typedef struct NuTrim NuTrim;

/* The finest shading rate diced (pixels of area a micropolygon): finer
 * rates are clamped to it, with a warning. */
#define SHADING_RATE_MIN 0.01f

/* The deepest Option "trace" "maxdepth" allowed (ray levels shaded). */
#define SHADE_DEPTH_LIMIT 8

/* The output variables one Display may write side by side, and their
 * channels in all (the EXR writer's limit). */
#define DISPLAY_MAX_VARS 8
#define DISPLAY_MAX_CHANNELS 8

typedef struct {
    char *name;          /* file name, e.g. "ao.exr" */
    char *type;          /* "file", "openexr", "png", "tiff", ... as given */
    char *mode;          /* "rgb" or "rgba" */
    int exr_half;        /* 1: half (default for .exr), 0: float ("exrpixeltype" "float") */
    int exr_uncompressed; /* "compression" "none"; default zip */
    const char *compression; /* a TIFF's "compression" (lzw, packbits, zip, none); NULL:
                                OIIO's default */
    int depth_file;      /* type "zfile" or "shadow": a depth TIFF whatever the name */
    int bits;            /* PNG/TIFF bits per channel ("int bits" 8|16); 0: 8 PNG, 16 TIFF */
    int nvars;           /* output variables written: 0 (a standard mode), one, or a
                            comma list of them ("occl,bent") in one image */
    const char *vars[DISPLAY_MAX_VARS];
    int var_channels[DISPLAY_MAX_VARS]; /* each one's channels: 1 (a float) or 3; 0 until
                                           WorldEnd finds its type */
    const char *src_file; /* the Display request, for messages */
    int src_line;
    /* filled from the Options by display_write_all: */
    int have_crop;       /* CropWindow: only pixels x0 y0 x1 y1 (inclusive) are written */
    int crop[4];
    int have_exposure;
    float gain, gamma;   /* Exposure: rgb = (rgb * gain)^(1/gamma) */
    int have_quantize;   /* Quantize "rgba": integer code = round(one * v + dither * r) */
    float qone, qmin, qmax, qdither;
} DisplaySpec;

typedef struct {
    int xres, yres;
    float pixel_aspect;
    Projection projection;
    float fov;               /* degrees, perspective */
    int have_screenwindow;   /* 1: ScreenWindow; 2: the default from FrameAspectRatio */
    float screenwindow[4];   /* left right bottom top */
    float near_clip, far_clip;
    int xsamples, ysamples;  /* PixelSamples */
    FilterType filter;
    float filter_width[2];   /* PixelFilter widths in pixels */
    int bucket_size;         /* pixels, default 32 */
    int threads;             /* 0 = all cores */
    int face_grids;          /* Option "render" "facegrids" 1: every face of a mesh
                                dices into grids of its own (render/meshgrid.h
                                packs small faces together otherwise) */
    int sampling;            /* Option "render" "sampler" "lowdiscrepancy": random() and
                                the sample directions of occlusion, gather and
                                environment from a scrambled low-discrepancy
                                sequence (VM_SAMPLING_LDS); "independent" (the
                                default, VM_SAMPLING_INDEPENDENT): independent draws */
    int keep_hidden;         /* Option "render" "occlusioncull" 0: shade every grid,
                                also those hidden behind what a bucket has drawn
                                (render/reyes.c culls them otherwise) */
    int trace_maxdepth;      /* Option "trace" "maxdepth": ray levels shaded (default 4) */
    int specular_rispec;     /* Option "shading" "specularmodel" "rispec": specular() raises N.H
                                to 1/roughness as RISpec prints it, not 8/roughness */
    uint64_t runaway;        /* Option "limits" "runaway": the work one shader run may do
                                (vm_exec_set_insn_limit); 0: the VM's default */
    int sandbox;             /* set by the caller (the fuzzers): RunProgram and the Make*
                                requests are refused and bake files not written, so
                                no input runs a program or writes a file */
    uint64_t max_input;      /* Option "limits" "inputsize": the bytes a RIB file, an
                                archive or a program's output may have; 0: the
                                command line's or RIB_DEFAULT_MAX_INPUT */
    uint64_t max_token, max_request; /* Option "limits" "tokensize" and "requestsize":
                                the bytes of one token and of one request in that
                                input (render/rib_scan.c); 0: the command line's */
    int progress;            /* Option "statistics" "progress" 1: rendrib reports the
                                buckets done as it renders (render/progress.h) */
    int fb_port;             /* Option "framebuffer" "port": where a framebuffer display
                                is served (render/webfb.h); 0: a free port */
    float fb_wait;           /* Option "framebuffer" "wait": seconds rendrib waits for a
                                page before the first frame and for the last one to
                                reach a page (default 0) */
    char *shader_path;       /* Option "searchpath" "shader", ':' separated; may be NULL */
    SL_BUF(DisplaySpec) displays;
    SL_BUF(const char *) aovs;  /* arbitrary output variables the displays name
                                  (a global or a surface shader's parameter) */
    float exposure[2];       /* Exposure gain gamma (1 1) */
    int have_quantize;       /* Quantize "rgba" one min max ditheramplitude was given */
    float quantize[4];
    float crop[4];           /* CropWindow xmin xmax ymin ymax (0 1 0 1) */
    float frame_aspect;      /* FrameAspectRatio; 0: xres * pixel_aspect / yres */
    int have_frame, frame;   /* inside FrameBegin: its number (the previous frame's plus 1
                                when it gives none), a Display name's %d (frames.h) */
    int tile, ntiles;        /* set by rendrib --tile I/N: only tile I of N of the crop
                                window is rendered and written, to NAME.tileIofN.EXT
                                (frames.h); 0 0: the whole */
    Mat4 world_to_camera;    /* the transform current at WorldBegin */
    const VmInstance *imager; /* Imager "name" params, or NULL */
} Options;

/* How transmission rays (shadows, occlusion(), transmission(), visibility(),
 * rayhittest()) see a primitive: Attribute "visibility" "transmission", as
 * PRMan 11-12 write it. A ray passes a surface of opacity o keeping 1 - o of
 * its light (render/shade.c). */
typedef enum {
    TRANSMIT_OS,             /* "Os": as opaque as its Opacity or its "Os" variable
                                (the default; fully opaque unless given) */
    TRANSMIT_OPAQUE,         /* "opaque": blocks every ray */
    TRANSMIT_SHADER,         /* "shader": its surface shader's Oi at the hit */
    TRANSMIT_TRANSPARENT     /* "transparent" (or 0): not seen at all */
} Transmission;

typedef struct {
    float color[3];          /* Color (Cs) */
    float opacity[3];        /* Opacity (Os) */
    float shading_rate;      /* ShadingRate, in pixels of area per micropolygon, at
                                least SHADING_RATE_MIN */
    const VmInstance *surface; /* Surface instance, NULL: the default (matte-like) */
    Mat4 shader_to_camera;   /* "shader" space: the transform current at Surface */
    const VmInstance *displacement; /* Displacement instance, or NULL */
    Mat4 displacement_to_camera;    /* its "shader" space */
    float displacement_bound; /* Attribute "displacementbound" "sphere": how far,
                                 in object space, displacement may move a point */
    const VmInstance *atmosphere;   /* Atmosphere (volume) instance, or NULL */
    Mat4 atmosphere_to_camera;
    float trace_bias;        /* Attribute "trace" "bias"; < 0: automatic */
    int visible_camera;      /* Attribute "visibility" "camera" */
    int visible_trace;       /* Attribute "visibility" "trace": trace rays (trace(),
                                gather, indirectdiffuse, environment("reflection"))
                                see it */
    Transmission transmission; /* how transmission rays see it */
    int sides;               /* Sides 1 or 2 */
    int matte;               /* Matte 1: hides what is behind, adds no colour or alpha */
    float basis[2][16];      /* Basis: u and v, row-major 4x4 (RISpec's matrices) */
    int basis_step[2];
    int orientation_inside;  /* ReverseOrientation / Orientation "inside"|"lh"... */
    const char *identifier;  /* Attribute "identifier" "name", or NULL */
    const char *source_file; /* RIB file and line that created the primitive, for messages */
    int source_line;
    int area_light;          /* the AreaLightSource whose surface the primitives
                                made now are (index into Scene.lights), or -1 */
    int area_samples;        /* Attribute "light" "nsamples" (default 16) */
    int have_texcoords;      /* TextureCoordinates s1 t1 .. s4 t4 other than 0 0 1 0 0 1 1 1: */
    float texcoords[4][2];   /* the (s, t) of a patch's (u, v) corners 00 10 01 11 */
    int light_shadows;       /* BMRT's Attribute "light" "shadows" "on": lights made
                                now trace their shadows */
    const NuTrim *trim;      /* TrimCurve: the loops that trim the NuPatches made
                                now, or NULL */
    int trim_outside;        /* Attribute "trimcurve" "sense" "outside" */
    int have_detail;         /* Detail was given: */
    float detail;            /* the raster area of its bound, in pixels */
    int detail_hidden;       /* DetailRange leaves out the primitives made now */
    const int *lights;       /* indices into Scene.lights that shine on the
                                primitive (LightSource turns a light on,
                                Illuminate switches it); shared, read-only */
    int nlights;
} Attributes;

/* The primitive types, one row each: X(ENUM, name). A row's name is the
 * stem of its functions, which must all exist (a missing one is a link
 * error): prim_<name>_bound and prim_<name>_eval (render/prim.h) and
 * tess_<name> (render/tess.c). */
#define PRIM_LIST(X) \
    X(SPHERE, sphere)   \
    X(PATCH, patch)     \
    X(QUADRIC, quadric) \
    X(BICUBIC, bicubic) \
    X(CURVE, curve)     \
    X(POINT, point)     \
    X(NURBS, nurbs)     \
    X(SUBDIV, subdiv)

typedef enum {
#define PRIM_ENUM_ROW(E, name) PRIM_##E,
    PRIM_LIST(PRIM_ENUM_ROW)
#undef PRIM_ENUM_ROW
    PRIM_COUNT
} PrimType;

/* The quadrics other than the sphere (render/prim_quadric.c). */
typedef enum { QUAD_DISK, QUAD_CYLINDER, QUAD_CONE, QUAD_PARABOLOID, QUAD_HYPERBOLOID,
               QUAD_TORUS } QuadricKind;

/* Every primitive is a parametric surface over (u, v) in [0,1]^2 that the
 * REYES path splits and dices:
 *   PRIM_SPHERE  radius, zmin, zmax, thetamax (RiSphere, degrees)
 *   PRIM_PATCH   a bilinear patch through 4 points (a Polygon is cut into
 *                patches: a quad is one patch, a triangle a degenerate one,
 *                an n-gon a fan of them), with optional per-corner normals,
 *                s,t and u,v ranges as RiPolygon defines them
 *   PRIM_CURVE   one segment of a RiCurves curve, a ribbon (render/prim_curves.c)
 *   PRIM_POINT   one point of RiPoints, a disc (render/prim_points.c)
 *   PRIM_NURBS   a NuPatch over its rendered knot range (render/nurbs.h)
 *   PRIM_SUBDIV  a (ptex) face of a SubdivisionMesh (render/subdiv.h) */
typedef struct PrimVar PrimVar;   /* render/primvar.h */
typedef struct SubdivMesh SubdivMesh; /* render/subdiv.h */

typedef struct {
    PrimType type;
    uint32_t id;             /* unique, stable across runs: used to seed random() */
    const Attributes *attr;  /* shared, owned by the scene */
    Mat4 obj_to_camera;
    Mat4 camera_to_obj;
    const PrimVar *pv;       /* its primitive variables (scene arena), npv of them */
    int npv;
    union {
        struct {
            float radius, zmin, zmax, thetamax;
            int has_st;      /* TextureCoordinates gave st, the (s, t) at the
                                corners; else s = u, t = v */
            float st[4][2];
        } sphere;
        struct { const NuPatch *np; } nurbs;   /* scene arena */
        struct {
            float P[16][3];  /* Bezier control points, object space, u fastest */
            float st[4][2];  /* texture coordinates at the corners */
        } bicubic;
        struct {
            const SubdivMesh *mesh; /* a face of a subdivision mesh (render/subdiv.h) */
            int ptex;        /* its ptex face: (u, v) maps to (u0 + u * scale, v0 + v * scale) */
            float u0, v0, scale;
            float st[4][2];  /* (s, t) at the corners, unless the mesh evaluates "st" */
            /* where its boundary is evaluated, so that every face through a
             * point evaluates it the same way: each edge (v = 0, u = 1,
             * v = 1, u = 0; parameter t = u or v) at (U0 + t dU, V0 + t dV)
             * of ptex face `ptex`, each corner ((0,0) (1,0) (0,1) (1,1)) at
             * (U, V) of its ptex face */
            struct { int ptex; float U0, V0, dU, dV; } edge[4];
            struct { int ptex; float U, V; } corner[4];
        } subdiv;
        struct {
            QuadricKind kind;
            float a[7];      /* the request's numbers, thetamax (degrees) last:
                                Disk height radius; Cylinder radius zmin zmax;
                                Cone height radius; Paraboloid rmax zmin zmax;
                                Hyperboloid x1 y1 z1 x2 y2 z2; Torus rmajor
                                rminor phimin phimax (degrees) */
            float thetamax;
            int has_st;      /* as the sphere's */
            float st[4][2];
        } quadric;
        struct {
            float cv[4][3];  /* its centre line's Bezier control points, object space */
            float w[4];      /* its width's Bezier coefficients */
            int has_N;       /* oriented by "N" (Bezier coefficients N), else facing */
            float N[4][3];
            float v0, v1;    /* the segment's range of the curve's v */
            int ortho;       /* facing the camera is facing along z, not the eye */
        } curve;
        struct {
            float P[3];      /* object space */
            float radius;
            int ortho;
            int has_N;       /* oriented by "N", else facing the camera */
            float N[3];
            float X[3], Y[3], n[3]; /* its frame (prim_point_frame) */
        } point;
        struct {
            float P[4][3];   /* object space, order (0,0) (1,0) (0,1) (1,1) */
            int has_N;
            float N[4][3];
            float st[4][2];  /* texture coordinates at the corners */
            int has_Cs, has_Os;   /* per-vertex "Cs" / "Os" given */
            float Cs[4][3], Os[4][3];
        } patch;
    } u;
} Prim;

/* A LightSource: its shader instance and the transform current when it was
 * given (the light's "shader" space). */
typedef struct {
    const VmInstance *inst;
    const char *handle;      /* the RIB handle, a number or a name, as written */
    Mat4 to_camera, from_camera;
    /* an AreaLightSource: the primitives that follow it in its attribute
     * block are its surface, sampled at nsamples points (camera space,
     * with their unit normals and their shares of the area, which sum to
     * 1; made by scene_sample_area_lights) */
    int area, nsamples;
    SL_BUF(int) area_prims;
    float *sample_P, *sample_N, *sample_w;
    int shadows;             /* the renderer shadows it (VmLightDef.shadows) */
} Light;

/* A CoordinateSystem: a name for the transform current when it was given. */
typedef struct {
    char *name;
    Mat4 to_camera;
} NamedSpace;

typedef struct {
    SlArena arena;           /* everything the scene owns */
    Options opt;
    SL_BUF(Prim) prims;
    SL_BUF(Attributes *) attrs;
    SL_BUF(VmShader *) shaders;       /* loaded once per name */
    SL_BUF(VmInstance *) instances;
    SL_BUF(NamedSpace) spaces;        /* CoordinateSystem names, latest last */
    SL_BUF(Light) lights;             /* every LightSource, in order */
    SL_BUF(SubdivMesh *) subdivs;     /* the subdivision meshes the prims refer to */
    unsigned needs_services;          /* OR over every surface, displacement and
                                         atmosphere shader in the scene */
    unsigned needs_light_services;    /* OR over every light shader: a light that
                                         can trace gets a BVH at its first ray */
    int nwarnings, nerrors;
} Scene;

void scene_init(Scene *s);
/* The raster pixels CropWindow selects (RISpec's rounding): x0 y0 x1 y1,
 * inclusive, inside the xres x yres image. */
/* The pixels rendered and written (inclusive): the CropWindow's, or under
 * --tile the tile's of them (frames_tile_rect; all of them when there
 * cannot be so many tiles, which rendrib refuses first). */
void options_crop_rect(const Options *o, int rect[4]);
void scene_free(Scene *s);
/* The sample points of every area light on its primitives (render/scene.c,
 * once the world is complete): stratified and fixed, so images do not
 * depend on threads. */
void scene_sample_area_lights(Scene *s);

#endif
