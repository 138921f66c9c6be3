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
 * detailed map (relative RMS over the sphere of normals).
 * ENVMAP_BLUR and ENVMAP_GLOSSY average the map's light over a lobe about
 * the direction (a blur's smooth (1 - u)^2 of a stated diameter, a glossy
 * reflection's Phong lobe), on a table whose spacing follows the lobe's
 * width: tests/unit/test_envmap.c and tests/scripts/envblur.sh,
 * envglossy.sh measure them against the lobes integrated over every
 * texel. The tables are made at a map's first lookup or, stored ahead of
 * time beside the map by the environment-making requests and mkenv, read
 * from that file (render/texture.h: why a file of its own, its layout
 * and its checks). */
#ifndef RENDER_ENVMAP_H
#define RENDER_ENVMAP_H

typedef enum { ENVMAP_IRRADIANCE, ENVMAP_BLUR, ENVMAP_GLOSSY } EnvmapKind;

typedef struct {
    EnvmapKind kind;
    int w, h, nch;     /* the table: w x h directions at texel centres */
    float *px;         /* interleaved, nch channels */
    float pole[2][4];  /* the values at +z and -z */
} Envmap;

/* The convolved map of the w x h x nch lat-long map L (nch 1 to 4); NULL
 * when the sizes are out of range. Non-finite or negative texels count
 * as 0. width: ENVMAP_BLUR's lobe diameter in radians (above 0; 2 pi
 * and more: the whole sphere), ENVMAP_GLOSSY's roughness m (0 to 1: the
 * lobe cos^n, n = 2 / m^2 - 2, about the direction); ENVMAP_IRRADIANCE
 * ignores it. A blur and a glossy lobe are normalised: the table holds
 * the lobe's average of the map's light. */
Envmap *envmap_build(EnvmapKind kind, float width, const float *L, int w, int h, int nch);
void envmap_free(Envmap *e);
/* The convolved value along the direction d (need not be unit; zero gives
 * the zenith's) into out[0..nch-1]. */
void envmap_lookup(const Envmap *e, const float d[3], float *out);

/* The blurs (fractions of the map's width: a lobe 2 pi b across) and the
 * roughnesses a blurred or glossy lookup is made of, level k below
 * ENVMAP_LEVELS: a blur ENVMAP_LEVEL_MIN 2^(k/4) up to 1 (the whole
 * sphere), a roughness whose lobe's peak (n + 1) is that of
 * ENVMAP_LEVEL_MIN over 2^(k/2), up to 1 (the hemisphere, n = 0), so
 * the lobes of neighbouring levels differ alike in width; envmap_bracket
 * gives the level k below a blur or roughness v and the weight f of
 * level k + 1 (0 below the first level), in proportion to the lobes'
 * solid angles. */
#define ENVMAP_LEVEL_MIN 0.02f
#define ENVMAP_LEVELS 26
float envmap_level(EnvmapKind kind, int k);
int envmap_bracket(EnvmapKind kind, float v, float *f);

/* The direction of lat-long coordinates (s, t) and back: s in [0, 1).
 * t = 0 is +z, t = 1 is -z; s = 0.5 is +x, s = 0.75 is +y and the left
 * and right edges are -x: s = (atan2(y, x) + pi) / 2 pi, the layout in
 * which PRMan's, Pixie's and Aqsis's lat-long maps are read. RISpec's text
 * ("longitude 0 at the left", at +x) is half a turn from them; the maps
 * people bring were made for the renderers (README.md, environment maps). */
void envmap_direction(double s, double t, double d[3]);
void envmap_st(const float d[3], float *s, float *t);

#endif
