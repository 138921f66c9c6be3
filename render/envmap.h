/* envmap.h: an environment map convolved with a lobe, made once per map
 * and read at the cost of one bilinear lookup (render/envmap.c).
 *
 * The input is a lat-long map in RISpec's layout (z up, s the longitude
 * from +x towards +y, t = 0 the zenith), w x h texels of nch interleaved
 * channels, texel (i, j) the light from the direction of its centre over
 * its exact solid angle. ENVMAP_IRRADIANCE gives E(n) / pi, the radiance
 * a white Lambertian surface of normal n reflects: (1/pi) times the sum
 * over every texel of L max(0, n . w) dOmega. Its table holds the sum for
 * the normals at the texel centres of a 128 x 64 lat-long grid, taken
 * over the map reduced to at most 256 x 128 cells, each cell's light
 * placed at its light-weighted mean direction (so a sun smaller than a
 * cell keeps its direction); a lookup interpolates the table bilinearly.
 * The bound: E(n) is the clamped cosine convolved with the map, whose
 * second derivative is at most Phi/pi (Phi the map's whole light, the
 * integral of L dOmega); bilinear interpolation errs by at most
 * dtheta^2/8 of it (3e-4 at the table's 2.8 degrees) away from the
 * terminator of a point light, and by up to dtheta/4 of that light's
 * share within one table cell of its terminator. tests/scripts/
 * irradiance.sh measures it against the sum over every texel on a smooth
 * sky, a 5-degree sun at 50x and at 1000x and a
 * detailed map (relative RMS over the sphere of normals). */
#ifndef RENDER_ENVMAP_H
#define RENDER_ENVMAP_H

typedef enum { ENVMAP_IRRADIANCE, ENVMAP_BLUR } EnvmapKind;

typedef struct {
    EnvmapKind kind;
    int w, h, nch;     /* the table: w x h directions at texel centres */
    float *px;         /* interleaved, nch channels */
    float pole[2][4];  /* the values at +z and -z */
} Envmap;

/* The convolved map of the w x h x nch lat-long map L (nch 1 to 4); NULL
 * when the sizes are out of range. Non-finite or negative texels count
 * as 0. width: ENVMAP_BLUR's lobe diameter in radians (above 0; 2 pi
 * and more: the whole sphere); the others ignore it. */
Envmap *envmap_build(EnvmapKind kind, float width, const float *L, int w, int h, int nch);

/* The blurs a blurred lookup is made of: level k is the blur
 * ENVMAP_BLUR_MIN 2^(k/4) (a lobe 2 pi times it across: the blur is a
 * fraction of the map's width), k below ENVMAP_BLUR_LEVELS, the last
 * level 1 (a lobe over the whole sphere); envmap_blur_bracket gives the
 * level k below a blur and the weight f of level k + 1 (0 below the
 * first level), in proportion to the lobes' solid angles. */
#define ENVMAP_BLUR_MIN 0.02f
#define ENVMAP_BLUR_LEVELS 24
float envmap_blur_level(int k);
int envmap_blur_bracket(float blur, float *f);
void envmap_free(Envmap *e);
/* The convolved value along the direction d (need not be unit; zero gives
 * the zenith's) into out[0..nch-1]. */
void envmap_lookup(const Envmap *e, const float d[3], float *out);

/* The direction of lat-long coordinates (s, t) and back: s in [0, 1). */
void envmap_direction(double s, double t, double d[3]);
void envmap_st(const float d[3], float *s, float *t);

#endif
