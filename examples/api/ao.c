/* examples/api/ao.c: examples/ao/ao.rib's scene built through the RenderMan
 * C API (include/ri.h) instead of read from a file: Listing 5.3's
 * occlusion on a sphere and a box on a ground plane, its two passes as two
 * frames.
 *
 *   ao               renders ao.exr, ao.png, ao_bent.exr, ao_bent.png here
 *   ao scene.rib     writes the calls as RIB instead of rendering
 *   ao -g [FILE]     the golden-image test's size (tests/scenes/golden_ao.rib:
 *                    80x60, 2x2 samples, 16 rays) into golden_ao.exr and
 *                    golden_ao_bent.exr
 *
 * Build (from the top of the tree, after make):
 *   cc examples/api/ao.c -Iinclude lib/libri.a -lOpenEXRCore-3_1 -lpng16 -ltiff -lz \
 *      -lmicrohttpd -lm -lpthread -ldl -o ao */
#include <stdio.h>
#include <string.h>
#include <ri.h>

static void frame(int n, int golden, RtFloat bend)
{
    RtFloat fov = 32, samples = golden ? 16 : 64;
    RtString pixeltype = "float";
    char exr[32], png[32];
    snprintf(exr, sizeof exr, "%s%s.exr", golden ? "golden_ao" : "ao", bend ? "_bent" : "");
    snprintf(png, sizeof png, "+ao%s.png", bend ? "_bent" : "");

    RiFrameBegin(n);
    RiFormat(golden ? 80 : 320, golden ? 60 : 240, 1);
    RiPixelSamples(golden ? 2 : 3, golden ? 2 : 3);
    RiShadingRate(1);
    RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
    RiDisplay(exr, "openexr", RI_RGBA, "string exrpixeltype", &pixeltype, RI_NULL);
    if (!golden)
        RiDisplay(png, "png", RI_RGB, RI_NULL);
    RiRotate(-14, 1, 0, 0);
    RiTranslate(0, -2.2f, 7);
    RiWorldBegin();
    if (bend)
        RiSurface("occlusion", "float samples", &samples, "float doBendNormal", &bend, RI_NULL);
    else
        RiSurface("occlusion", "float samples", &samples, RI_NULL);

    RtPoint ground[4] = {{-20, 0, -20}, {-20, 0, 20}, {20, 0, 20}, {20, 0, -20}};
    RiPolygon(4, RI_P, ground, RI_NULL);

    RiAttributeBegin();
    RiTranslate(-1, 1, 0);
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiAttributeEnd();

    RtInt nverts[6] = {4, 4, 4, 4, 4, 4};
    RtInt verts[24] = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
    RtPoint box[8] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                      {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
    RiAttributeBegin();
    RiTranslate(1.3f, 0.6f, 0.6f);
    RiRotate(30, 0, 1, 0);
    RiScale(0.6f, 0.6f, 0.6f);
    RiPointsPolygons(6, nverts, verts, RI_P, box, RI_NULL);
    RiAttributeEnd();
    RiWorldEnd();
    RiFrameEnd();
}

int main(int argc, char **argv)
{
    int golden = argc > 1 && strcmp(argv[1], "-g") == 0;
    const char *out = argc > 1 + golden ? argv[1 + golden] : RI_NULL;
    RiBegin((RtToken)out);
    frame(1, golden, 0);
    frame(2, golden, 1);
    RiEnd();
    return RiLastError != RIE_NOERROR;
}
