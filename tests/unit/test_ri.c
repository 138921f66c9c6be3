/* test_ri.c: the RenderMan C API (include/ri.h, render/ri.c): what the
 * calls write as RIB (numbers that read back to the same floats, the
 * parameter lists counted from each token's class and the primitive, the
 * ...V forms), the written RIB read back by the RIB reader into the
 * scene the calls describe, and the errors a program can make, each
 * reported through the error handler with its code and never a crash. */
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>
#include "check.h"
#include "../../include/ri.h"
#include "../../render/rib.h"

static char logbuf[8192];
static int nlog;
static RtInt last_code, last_severity;

static RtVoid collect(RtInt code, RtInt severity, char *message)
{
    size_t n = strlen(logbuf);
    snprintf(logbuf + n, sizeof logbuf - n, "%d %s\n", (int)code, message);
    nlog++;
    last_code = code;
    last_severity = severity;
}

static void log_reset(void)
{
    logbuf[0] = 0;
    nlog = 0;
    last_code = last_severity = -1;
    RiLastError = RIE_NOERROR;
}

/* The whole of a file, malloc'd. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    size_t got = fread(s, 1, (size_t)n, f);
    s[got] = 0;
    fclose(f);
    return s;
}

static char tmpdir[64];

static const char *tmp(const char *name)
{
    static char path[128];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    return path;
}

/* Writes the calls of fn as RIB and returns the text. */
static char *write_rib(void (*fn)(void))
{
    const char *path = tmp("out.rib");
    RiBegin((RtToken)path);
    fn();
    RiEnd();
    return slurp(path);
}

static void scene_basic(void)
{
    RtFloat fov = 0.1f;
    RiFormat(64, 48, 1);
    RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
    RiTranslate(0.1f, 1e-7f, 3);
    RiWorldBegin();
    RtColor c = {0.25f, 0.5f, 1.0f / 3};
    RiColor(c);
    RtFloat kd = 0.7f;
    RiSurface("matte", "Kd", &kd, RI_NULL);
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiWorldEnd();
}

TEST(ri_writes_exact_numbers)
{
    char *text = write_rib(scene_basic);
    CHECK(text != NULL);
    if (!text)
        return;
    CHECK(strstr(text, "##RenderMan RIB\nversion 3.04\n") == text);
    CHECK(strstr(text, "Format 64 48 1\n"));
    CHECK(strstr(text, "Projection \"perspective\" \"fov\" [0.100000001]\n"));
    CHECK(strstr(text, "Translate 0.100000001 1.00000001e-07 3\n"));
    CHECK(strstr(text, "  Color [0.25 0.5 0.333333343]\n"));
    CHECK(strstr(text, "  Surface \"matte\" \"Kd\" [0.699999988]\n"));
    CHECK(strstr(text, "  Sphere 1 -1 1 360\n"));
    CHECK(strstr(text, "WorldEnd\n"));
    free(text);
}

/* The parameter counts follow the class: vertex P per vertex, a uniform
 * value per face, facevarying per face corner, constant once. */
static void scene_counts(void)
{
    RiWorldBegin();
    RtInt nverts[2] = {3, 3}, verts[6] = {0, 1, 2, 2, 1, 3};
    RtFloat P[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    RtFloat face[2] = {5, 6}, fv[6] = {1, 2, 3, 4, 5, 6}, k = 9;
    RtToken tokens[4] = {"P", "uniform float f", "facevarying float g", "constant float k"};
    RtPointer parms[4] = {P, face, fv, &k};
    RiPointsPolygonsV(2, nverts, verts, 4, tokens, parms);
    RtFloat width[2] = {0.5f, 0.25f};
    RtInt nc[1] = {4};
    RtFloat cp[12] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
    RiCurves(RI_CUBIC, 1, nc, RI_NONPERIODIC, RI_P, cp, "varying float width", width, RI_NULL);
    RiDeclare("myname", "uniform string");
    RtString s = "a \"quoted\" \\ name";
    RiAttribute("identifier", "myname", &s, RI_NULL);
    RiWorldEnd();
}

TEST(ri_counts_parameters_by_class)
{
    char *text = write_rib(scene_counts);
    CHECK(text != NULL);
    if (!text)
        return;
    CHECK(strstr(text, "  PointsPolygons [3 3] [0 1 2 2 1 3] \"P\" [0 0 0 1 0 0 0 1 0 1 1 0] "
                       "\"uniform float f\" [5 6] \"facevarying float g\" [1 2 3 4 5 6] "
                       "\"constant float k\" [9]\n"));
    /* one cubic segment of the bezier basis: two varying values */
    CHECK(strstr(text, "\"varying float width\" [0.5 0.25]\n"));
    CHECK(strstr(text, "  Declare \"myname\" \"uniform string\"\n"));
    CHECK(strstr(text, "  Attribute \"identifier\" \"myname\" [\"a \\\"quoted\\\" \\\\ name\"]\n"));
    free(text);
}

/* What the API writes, the RIB reader reads back: the same primitives
 * with the same bits in their transforms. */
TEST(ri_written_rib_reads_back)
{
    char *text = write_rib(scene_basic);
    CHECK(text != NULL);
    if (!text)
        return;
    Scene s;
    scene_init(&s);
    RibConfig cfg;
    memset(&cfg, 0, sizeof cfg);
    CHECK(rib_parse_mem(&s, text, strlen(text), "written.rib", &cfg) == 0);
    CHECK(s.prims.len == 1);
    if (s.prims.len == 1) {
        const Prim *p = &s.prims.data[0];
        CHECK(p->obj_to_camera.m[3][0] == 0.1f && p->obj_to_camera.m[3][1] == 1e-7f);
        CHECK(p->attr->color[2] == 1.0f / 3);
    }
    CHECK(s.opt.fov == 0.1f && s.opt.xres == 64);
    scene_free(&s);
    free(text);
}

TEST(ri_error_world_twice)
{
    log_reset();
    RiErrorHandler(collect);
    RiBegin("launch:test");
    RiWorldBegin();
    RiWorldBegin();
    CHECK_STR(logbuf, "43 RiWorldBegin: 'WorldBegin' inside a world\n");
    CHECK(last_severity == RIE_ERROR && RiLastError == RIE_CONSISTENCY);
    log_reset();
    RiWorldEnd();   /* not rendered: the frame had an error */
    CHECK(strstr(logbuf, "not rendered because of errors"));
    RiEnd();
    RiErrorHandler(RiErrorPrint);
}

TEST(ri_error_unknown_token)
{
    log_reset();
    RiErrorHandler(collect);
    RiBegin((RtToken)tmp("bad.rib"));
    RiWorldBegin();
    RtFloat v = 1;
    RiSphere(1, -1, 1, 360, "frobnicity", &v, RI_NULL);
    CHECK_STR(logbuf, "41 RiSphere: unknown token 'frobnicity' in the parameter list (declare "
                      "it with RiDeclare or inline, as \"uniform float frobnicity\")\n");
    CHECK(RiLastError == RIE_BADTOKEN);
    log_reset();
    RiSphere(1, -1, 1, 360, "bogus v", &v, RI_NULL);
    CHECK_STR(logbuf, "43 RiSphere: unknown parameter type 'bogus' in 'bogus v'\n");
    RiWorldEnd();
    RiEnd();
    char *text = slurp(tmp("bad.rib"));
    CHECK(text && !strstr(text, "Sphere"));   /* a call in error writes nothing */
    free(text);
    RiErrorHandler(RiErrorPrint);
}

/* A token only the shader declares needs no RiDeclare: its type comes
 * from the shader's .slo on the search path, in both modes; writing, the
 * token is written with that type unless it is a standard name of it. A token the shader lacks, or one of a
 * shader not found, is an error naming both. */
static void shader_tokens(const char *begin)
{
    log_reset();
    RiErrorHandler(collect);
    RiBegin((RtToken)begin);
    RiWorldBegin();
    RtFloat v = 1, half = 0.5f;
    RiLightSource("ambientlight", "intensity", &half, RI_NULL);
    RiSurface("occlusion", "doBendNormal", &v, RI_NULL);
    CHECK_STR(logbuf, "");
    RiSurface("occlusion", "frob", &v, RI_NULL);
    CHECK_STR(logbuf, "41 RiSurface: unknown token 'frob': shader 'occlusion' has no parameter "
                      "'frob' and it is not declared (RiDeclare, or inline as \"uniform float "
                      "frob\")\n");
    CHECK(RiLastError == RIE_BADTOKEN);
    log_reset();
    RiDisplacement("nosuchshader", "frob", &v, RI_NULL);
    CHECK(strstr(logbuf, "41 RiDisplacement: unknown token 'frob': shader 'nosuchshader' that "
                         "would declare it is not found on the path '.:") == logbuf);
    CHECK(RiLastError == RIE_BADTOKEN && nlog == 1);
    RiWorldEnd();
    RiEnd();
    RiErrorHandler(RiErrorPrint);
}

TEST(ri_shader_declared_tokens)
{
    shader_tokens("launch:test");
    shader_tokens(tmp("tokens.rib"));
    char *text = slurp(tmp("tokens.rib"));
    CHECK(text != NULL);
    if (!text)
        return;
    CHECK(strstr(text, "  LightSource \"ambientlight\" 1 \"intensity\" [0.5]\n"));
    CHECK(strstr(text, "  Surface \"occlusion\" \"float doBendNormal\" [1]\n"));
    CHECK(!strstr(text, "frob"));
    free(text);
}

/* Interior and Exterior type their tokens by the volume shader as the
 * other shader calls do; rendering, one warning says they are not run. */
TEST(ri_interior_exterior)
{
    log_reset();
    RiErrorHandler(collect);
    RiBegin((RtToken)tmp("volumes.rib"));
    RiWorldBegin();
    RtFloat v = 1;
    RiInterior("depthcue", "mindistance", &v, RI_NULL);
    RiExterior("fog", "distance", &v, RI_NULL);
    CHECK_STR(logbuf, "");
    RiInterior("depthcue", "frob", &v, RI_NULL);
    CHECK(strstr(logbuf, "41 RiInterior: unknown token 'frob': shader 'depthcue' has no "
                         "parameter 'frob'") == logbuf);
    RiWorldEnd();
    RiEnd();
    char *text = slurp(tmp("volumes.rib"));
    CHECK(text && strstr(text, "  Interior \"depthcue\" \"float mindistance\" [1]\n"));
    CHECK(text && strstr(text, "  Exterior \"fog\" \"float distance\" [1]\n"));
    free(text);

    log_reset();
    RiBegin("launch:test");
    RiWorldBegin();
    RiInterior("depthcue", "mindistance", &v, RI_NULL);
    RiExterior("fog", "distance", &v, RI_NULL);
    CHECK_STR(logbuf, "43 RiInterior: 'Interior': rendrib runs no interior or exterior volume "
                      "shaders ('depthcue' and the later ones are ignored)\n");
    CHECK(last_severity == RIE_WARNING && RiLastError == RIE_NOERROR);
    log_reset();
    RiExterior("matte", RI_NULL);
    CHECK_STR(logbuf, "43 RiExterior: 'matte' is a surface shader, not a volume (no "
                      "exterior volume)\n");
    RiEnd();
    RiErrorHandler(RiErrorPrint);
}

/* Contexts: a second RiBegin leaves the first open, RiContext switches
 * between them, and each keeps its own requests, handles and frame: a
 * render in one is not disturbed by a file written in the other. */
TEST(ri_contexts)
{
    log_reset();
    RiErrorHandler(collect);
    CHECK(RiGetContext() == RI_NULL);
    RiBegin("launch:test");
    RtContextHandle a = RiGetContext();
    RiFormat(8, 6, 1);
    RtString exr = "float";
    RiDisplay((char *)tmp("ctx.exr"), "openexr", RI_RGBA, "string exrpixeltype", &exr, RI_NULL);
    RiBegin((RtToken)tmp("ctx.rib"));
    RtContextHandle b = RiGetContext();
    CHECK(a != RI_NULL && b != RI_NULL && a != b);
    RiFormat(16, 12, 1);
    RiContext(a);
    RiTranslate(0, 0, 3);
    RiWorldBegin();
    RtLightHandle la = RiLightSource("ambientlight", RI_NULL);
    RiContext(b);
    RiWorldBegin();
    RtLightHandle lb = RiLightSource("pointlight", RI_NULL);
    RiIlluminate(lb, RI_FALSE);
    RiSphere(2, -2, 2, 360, RI_NULL);
    RiContext(a);
    RiIlluminate(la, RI_TRUE);
    RiSurface("constant", RI_NULL);
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiWorldEnd();
    RiEnd();
    CHECK(RiGetContext() == RI_NULL);
    RiSphere(1, -1, 1, 360, RI_NULL);
    CHECK(strstr(logbuf, "23 RiSphere: called outside RiBegin/RiEnd\n") == logbuf);
    log_reset();
    RiContext(a);
    CHECK_STR(logbuf, "44 RiContext: not the handle of an open context (RiGetContext's, "
                      "before its RiEnd)\n");
    log_reset();
    RiContext(b);
    RiWorldEnd();
    RiEnd();
    CHECK_STR(logbuf, "");
    char *text = slurp(tmp("ctx.rib"));
    CHECK(text && strstr(text, "version 3.04\nFormat 16 12 1\nWorldBegin\n  LightSource "
                               "\"pointlight\" 1\n  Illuminate 1 0\n  Sphere 2 -2 2 360\n"
                               "WorldEnd\n"));
    CHECK(text && !strstr(text, "Format 8") && !strstr(text, "constant"));
    free(text);
    FILE *f = fopen(tmp("ctx.exr"), "rb");
    CHECK(f != NULL);   /* a's frame rendered */
    if (f)
        fclose(f);
    RiErrorHandler(RiErrorPrint);
}

static RtFloat own_filter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth)
{
    return 1;
}

TEST(ri_error_bad_counts)
{
    log_reset();
    RiErrorHandler(collect);
    RiBegin(RI_NULL);
    RiWorldBegin();
    RtFloat P[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    RtInt nv[2] = {3, -2}, verts[3] = {0, 1, -5};
    RiPointsPolygons(2, nv, verts, RI_P, P, RI_NULL);
    CHECK_STR(logbuf, "42 RiPointsPolygons: nvertices[1] is -2 (at least 0)\n");
    log_reset();
    RiPointsPolygons(1, nv, verts, RI_P, P, RI_NULL);
    CHECK_STR(logbuf, "42 RiPointsPolygons: vertices[2] is -5\n");
    log_reset();
    RiPolygon(-3, RI_P, P, RI_NULL);
    CHECK_STR(logbuf, "42 RiPolygon: nvertices is -3\n");
    log_reset();
    RiPolygon(2, RI_P, P, RI_NULL);   /* the scene code's own check */
    CHECK(nlog == 1 && last_severity == RIE_ERROR && strncmp(logbuf, "43 RiPolygon: ", 14) == 0);
    log_reset();
    RiGeneralPolygon(2, NULL, RI_P, P, RI_NULL);
    CHECK_STR(logbuf, "46 RiGeneralPolygon: no nvertices\n");
    log_reset();
    RtInt tri[3] = {0, 1, 2};
    RiSubdivisionMesh("catmull-clark", 1, nv, tri, 1, NULL, NULL, NULL, NULL, RI_P, P, RI_NULL);
    CHECK_STR(logbuf, "46 RiSubdivisionMesh: an array of 2 values is NULL\n");
    log_reset();
    RiIlluminate((RtLightHandle)(intptr_t)7, 1);
    CHECK_STR(logbuf, "44 RiIlluminate: not a handle RiLightSource or RiAreaLightSource "
                      "returned\n");
    log_reset();
    RiPixelFilter(RiCatmullRomFilter, 2, 2);
    CHECK(nlog == 0);
    RiMakeTexture("a.tif", "a.tx", "periodic", "periodic", own_filter, 1, 1, RI_NULL);
    CHECK(strstr(logbuf, "12 RiMakeTexture: only RiBoxFilter"));
    RiWorldEnd();
    RiEnd();
    RiErrorHandler(RiErrorPrint);
}

TEST(ri_error_outside_begin)
{
    log_reset();
    RiErrorHandler(collect);
    RiSphere(1, -1, 1, 360, RI_NULL);
    CHECK_STR(logbuf, "23 RiSphere: called outside RiBegin/RiEnd\n");
    log_reset();
    RiErrorHandler(RiErrorIgnore);
    RiWorldEnd();
    CHECK(nlog == 0 && RiLastError == RIE_NOTSTARTED);
    RiErrorHandler(RiErrorPrint);
}

/* RiErrorAbort prints the message and exits at the first error. */
TEST(ri_error_abort)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stderr);
        RiErrorHandler(RiErrorAbort);
        RiBegin(RI_NULL);
        RiWorldBegin();
        RiWorldBegin();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 1);
}

static int freed;
static RtVoid proc_sphere(RtPointer data, RtFloat detail)
{
    RiSphere(*(RtFloat *)data, -1, 1, 360, RI_NULL);
}
static RtVoid proc_free(RtPointer data) { freed++; }

/* Handles, bases, motion, procedurals and the V forms as RIB. */
static void scene_structure(void)
{
    RiBasis(RiCatmullRomBasis, RI_CATMULLROMSTEP, RiBSplineBasis, RI_BSPLINESTEP);
    RiWorldBegin();
    RtLightHandle l = RiLightSource(RI_POINTLIGHT, RI_NULL);
    RiIlluminate(l, 0);
    RtObjectHandle o = RiObjectBegin();
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiObjectEnd();
    RiObjectInstance(o);
    RtFloat times[2] = {0, 1};
    RiMotionBeginV(2, times);
    RiTranslate(1, 0, 0);
    RiTranslate(2, 0, 0);
    RiMotionEnd();
    /* catmull-rom (step 1) in u over 5 periodic points: 5 patches; b-spline
     * in v over 4 points: 1 patch, 2 varying rows */
    RtFloat P[60], c[10];
    for (int i = 0; i < 60; i++)
        P[i] = (float)i;
    for (int i = 0; i < 10; i++)
        c[i] = (float)i;
    RtToken tok[2] = {"P", "varying float c"};
    RtPointer val[2] = {P, c};
    RiPatchMeshV(RI_BICUBIC, 5, RI_PERIODIC, 4, RI_NONPERIODIC, 2, tok, val);
    RtFloat r = 0.5f;
    RtBound b = {-1, 1, -1, 1, -1, 1};
    RiProcedural(&r, b, proc_sphere, proc_free);
    RiWorldEnd();
}

TEST(ri_structure_as_rib)
{
    freed = 0;
    char *text = write_rib(scene_structure);
    CHECK(text != NULL);
    if (!text)
        return;
    CHECK(strstr(text, "Basis \"catmull-rom\" 1 \"b-spline\" 1\n"));
    CHECK(strstr(text, "  LightSource \"pointlight\" 1\n  Illuminate 1 0\n"));
    CHECK(strstr(text, "  ObjectBegin 1\n    Sphere 1 -1 1 360\n  ObjectEnd\n  ObjectInstance 1\n"));
    CHECK(strstr(text, "  MotionBegin [0 1]\n    Translate 1 0 0\n    Translate 2 0 0\n  MotionEnd\n"));
    CHECK(strstr(text, "\"varying float c\" [0 1 2 3 4 5 6 7 8 9]\n"));
    CHECK(strstr(text, "  AttributeBegin\n    Sphere 0.5 -1 1 360\n  AttributeEnd\n"));
    CHECK(freed == 1);
    free(text);
}

/* A file the program reads keeps its own names and lines in messages. */
TEST(ri_read_archive_messages)
{
    FILE *f = fopen(tmp("arch.rib"), "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("AttributeBegin\nSphere 1\nAttributeEnd\n", f);
    fclose(f);
    log_reset();
    RiErrorHandler(collect);
    RiBegin(RI_NULL);
    RiWorldBegin();
    RiReadArchive((RtToken)tmp("arch.rib"), NULL, RI_NULL);
    char want[256];
    snprintf(want, sizeof want, "43 %s:2: 'Sphere' expects 4 numbers\n", tmp("arch.rib"));
    CHECK_STR(logbuf, want);
    RiErrorHandler(RiErrorIgnore);
    RiWorldEnd();
    RiEnd();
    RiErrorHandler(RiErrorPrint);
}

/* The filter functions are the renderer's own weights. */
TEST(ri_filter_functions)
{
    CHECK(RiBoxFilter(0.2f, 0.2f, 1, 1) > 0);
    CHECK(RiGaussianFilter(0, 0, 2, 2) > RiGaussianFilter(0.5f, 0.5f, 2, 2));
    CHECK(RiTriangleFilter(1.5f, 0, 2, 2) == 0);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/test_ri.XXXXXX");
    if (!mkdtemp(tmpdir))
        return 1;
    RUN(ri_writes_exact_numbers);
    RUN(ri_counts_parameters_by_class);
    RUN(ri_written_rib_reads_back);
    RUN(ri_error_world_twice);
    RUN(ri_error_unknown_token);
    RUN(ri_shader_declared_tokens);
    RUN(ri_interior_exterior);
    RUN(ri_contexts);
    RUN(ri_error_bad_counts);
    RUN(ri_error_outside_begin);
    RUN(ri_error_abort);
    RUN(ri_filter_functions);
    RUN(ri_structure_as_rib);
    RUN(ri_read_archive_messages);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    if (system(cmd) != 0)
        return 1;
    CHECK_EXIT();
}
