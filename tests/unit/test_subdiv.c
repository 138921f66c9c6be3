/* test_subdiv.c: SubdivisionMesh against answers found without OpenSubdiv
 * (closed forms of Catmull-Clark limits, the convex-hull property, straight
 * creases) and against OpenSubdiv's own exact vertex limits; the request's
 * checks of bad input. */
#include "check.h"
#include "rib_env.h"
#include "../../render/prim.h"
#include "../../render/primvar.h"
#include "../../render/subdiv.h"
#include "../../render/tess.h"

/* The cube -1..1, faces wound counter-clockwise seen from outside. */
#define CUBE_P "\"P\" [-1 -1 1  1 -1 1  -1 1 1  1 1 1  -1 1 -1  1 1 -1  -1 -1 -1  1 -1 -1]\n"
#define CUBE_FACES "[4 4 4 4 4 4] [0 1 3 2  2 3 5 4  4 5 7 6  6 7 1 0  1 7 5 3  6 0 2 4]\n"
static const int cube_faces[6][4] = {{0, 1, 3, 2}, {2, 3, 5, 4}, {4, 5, 7, 6},
                                     {6, 7, 1, 0}, {1, 7, 5, 3}, {6, 0, 2, 4}};
static const float cube_P[8][3] = {{-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1},
                                   {-1, 1, -1}, {1, 1, -1}, {-1, -1, -1}, {1, -1, -1}};

static void parse_world(Env *e, const char *body)
{
    char buf[8192];
    snprintf(buf, sizeof buf, "WorldBegin\n%sWorldEnd\n", body);
    env_parse(e, buf);
}

static double len3d(const float p[3])
{
    return sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
}

/* Catmull-Clark's limit of a cube of side 2 lies between two spheres whose
 * radii are closed forms: through the face centres, 68/81 (one subdivision
 * step puts the face point at the centre (0,0,1), its edge points at
 * 3/4 and corner points at 5/9; the regular limit mask (16, 4, 1) / 36
 * gives z = 68/81), and through the corners, sqrt(3)/2 (the valence-3
 * mask below). Sampled on 65 x 65 points of every face, every point lies in
 * between (1e-6), the extremes are reached, and the normal points out. */
TEST(cube_limit_between_spheres)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"catmull-clark\" " CUBE_FACES CUBE_P);
    CHECK(e.rc == 0);
    CHECK(e.s.prims.len == 6);
    double rmin = 9, rmax = 0, rin = 68.0 / 81.0, rout = sqrt(3.0) / 2;
    int outward = 1;
    for (int i = 0; i < e.s.prims.len; i++)
        for (int j = 0; j <= 64; j++)
            for (int k = 0; k <= 64; k++) {
                PrimPoint pt;
                prim_eval(&e.s.prims.data[i], (float)k / 64, (float)j / 64, &pt);
                double r = len3d(pt.P);
                rmin = r < rmin ? r : rmin;
                rmax = r > rmax ? r : rmax;
                double d = (pt.N[0] * pt.P[0] + pt.N[1] * pt.P[1] + pt.N[2] * pt.P[2]) / r;
                outward &= d > 0.9;
            }
    CHECK_NEAR(rmin, rin, 1e-6);
    CHECK_NEAR(rmax, rout, 1e-6);
    CHECK(outward);
    env_free(&e);
}

/* At the cube's corners the limit is the valence-n mask of the control
 * mesh, (n^2 v + 4 sum(edge neighbours) + sum(diagonal neighbours)) /
 * (n (n + 5)), and OpenSubdiv's own exact vertex limit
 * (Far::PrimvarRefiner::Limit, no patches); each face's corners evaluate
 * to both within 1e-6. */
TEST(cube_matches_vertex_limits)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"catmull-clark\" " CUBE_FACES CUBE_P);
    CHECK(e.s.prims.len == 6);
    if (e.s.prims.len != 6) {
        env_free(&e);
        return;
    }
    const SubdivMesh *m = e.s.prims.data[0].u.subdiv.mesh;
    double osd[8][3];
    m->api->limit_points(m->osd, &osd[0][0]);
    double mask[8][3] = {{0}};
    for (int v = 0; v < 8; v++) {
        double es[3] = {0, 0, 0}, ds[3] = {0, 0, 0};
        int n = 0;
        for (int f = 0; f < 6; f++)
            for (int c = 0; c < 4; c++)
                if (cube_faces[f][c] == v) {
                    n++;
                    const float *b = cube_P[cube_faces[f][(c + 1) % 4]];
                    const float *d = cube_P[cube_faces[f][(c + 3) % 4]];
                    const float *g = cube_P[cube_faces[f][(c + 2) % 4]];
                    for (int k = 0; k < 3; k++) {
                        es[k] += 0.5 * (b[k] + d[k]);   /* each edge is in two faces */
                        ds[k] += g[k];
                    }
                }
        for (int k = 0; k < 3; k++)
            mask[v][k] = (n * n * cube_P[v][k] + 4 * es[k] + ds[k]) / (n * (n + 5));
    }
    static const float corner_uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; f++)
        for (int c = 0; c < 4; c++) {
            PrimPoint pt;
            prim_eval(&e.s.prims.data[f], corner_uv[c][0], corner_uv[c][1], &pt);
            int v = cube_faces[f][c];
            for (int k = 0; k < 3; k++) {
                CHECK_NEAR(pt.P[k], mask[v][k], 1e-6);
                CHECK_NEAR(pt.P[k], osd[v][k], 1e-6);
            }
        }
    env_free(&e);
}

/* Loop: the octahedron's vertices (valence 4) go to Loop's limit mask,
 * (1 - n b) v + b sum(neighbours) with b = 1 / (n + 3 / (8 beta)) and
 * beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n: for (0, 1, 0), whose
 * neighbours sum to 0, y = 1 - 4 b; each triangle's corners evaluate to
 * it and to OpenSubdiv's vertex limit (1e-6), and the normals point out. */
TEST(loop_octahedron)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"loop\" [3 3 3 3 3 3 3 3]\n"
                    "[0 4 2  0 3 4  0 5 3  0 2 5  1 2 4  1 4 3  1 3 5  1 5 2]\n"
                    "\"P\" [0 1 0  0 -1 0  1 0 0  -1 0 0  0 0 1  0 0 -1]\n");
    CHECK(e.rc == 0 && e.s.prims.len == 8);
    if (e.s.prims.len == 8) {
        double beta = (5.0 / 8 - pow(3.0 / 8 + cos(2 * M_PI / 4) / 4, 2)) / 4;
        double b = 1 / (4 + 3 / (8 * beta)), y = 1 - 4 * b;
        const SubdivMesh *m = e.s.prims.data[0].u.subdiv.mesh;
        double osd[6][3];
        m->api->limit_points(m->osd, &osd[0][0]);
        PrimPoint pt;
        prim_eval(&e.s.prims.data[0], 0, 0, &pt);   /* vertex 0 of face 0 */
        CHECK_NEAR(pt.P[1], y, 1e-6);
        CHECK_NEAR(osd[0][1], y, 1e-6);
        CHECK_NEAR(pt.P[0], 0, 1e-6);
        prim_eval(&e.s.prims.data[4], 0, 1, &pt);   /* vertex 4 of face 4 (the v = 1 edge) */
        CHECK_NEAR(pt.P[2], y, 1e-6);
        int outward = 1;
        for (int i = 0; i < 8; i++)
            for (int j = 0; j <= 8; j++)
                for (int k = 0; k <= 8; k++) {
                    prim_eval(&e.s.prims.data[i], k / 8.0f, j / 8.0f, &pt);
                    outward &= pt.N[0] * pt.P[0] + pt.N[1] * pt.P[1] + pt.N[2] * pt.P[2] > 0;
                }
        CHECK(outward);
    }
    env_free(&e);
}

/* "bilinear": the limit is the bilinear patch through each face's
 * corners, the control cube itself (1e-6). */
TEST(bilinear_is_the_cage)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"bilinear\" " CUBE_FACES CUBE_P);
    CHECK(e.rc == 0 && e.s.prims.len == 6);
    for (int f = 0; f < e.s.prims.len; f++)
        for (int j = 0; j <= 4; j++)
            for (int k = 0; k <= 4; k++) {
                float u = k / 4.0f, v = j / 4.0f;
                PrimPoint pt;
                prim_eval(&e.s.prims.data[f], u, v, &pt);
                const int *q = cube_faces[f];
                for (int a = 0; a < 3; a++) {
                    double want = (1 - u) * (1 - v) * cube_P[q[0]][a] + u * (1 - v) * cube_P[q[1]][a] +
                                  u * v * cube_P[q[2]][a] + (1 - u) * v * cube_P[q[3]][a];
                    CHECK_NEAR(pt.P[a], want, 1e-6);
                }
            }
    env_free(&e);
}

/* Every point of a piece lies in its bound, for pieces down to 1/8 of a
 * primitive, on the cube, on a mesh of a triangle, a pentagon and quads
 * (quartered) and on a bent Loop fan with its boundary interpolated. */
TEST(bounds_hold_their_pieces)
{
    const char *meshes[3] = {
        "SubdivisionMesh \"catmull-clark\" " CUBE_FACES CUBE_P,
        "SubdivisionMesh \"catmull-clark\" [3 5 4] [0 1 2  1 3 4 5 2  3 6 7 4]\n"
        "[\"interpolateboundary\"] [0 0] [] []\n"
        "\"P\" [0 0 0  1 0 0.5  0 1 0  2 0 0  2 1 1  1 1.5 0  3 0 0  3 1 -0.5]\n",
        "SubdivisionMesh \"loop\" [3 3 3 3 3 3] [0 1 2  0 2 3  0 3 4  0 4 5  0 5 6  0 6 1]\n"
        "[\"interpolateboundary\"] [0 0] [] []\n"
        "\"P\" [0 0 1  1 0 0  0.5 0.87 0.5  -0.5 0.87 0  -1 0 0.7  -0.5 -0.87 0  0.5 -0.87 -0.4]\n"};
    for (int mi = 0; mi < 3; mi++) {
        Env e;
        parse_world(&e, meshes[mi]);
        CHECK(e.rc == 0 && e.s.prims.len > 0);
        int inside = 1;
        for (int i = 0; i < e.s.prims.len; i++) {
            const Prim *p = &e.s.prims.data[i];
            for (int pu = 0; pu < 8; pu++)
                for (int pv = 0; pv < 8; pv++) {
                    PrimPiece pc = {p, pu / 8.0f, (pu + 1) / 8.0f, pv / 8.0f, (pv + 1) / 8.0f, 6};
                    float lo[3], hi[3];
                    prim_bound(&pc, lo, hi);
                    for (int j = 0; j <= 8; j++)
                        for (int k = 0; k <= 8; k++) {
                            PrimPoint pt;
                            float c[3];
                            prim_eval(p, pc.u0 + (pc.u1 - pc.u0) * k / 8, pc.v0 + (pc.v1 - pc.v0) * j / 8, &pt);
                            mat4_point(&p->obj_to_camera, pt.P, c);
                            for (int a = 0; a < 3; a++)
                                inside &= c[a] >= lo[a] - 1e-6f && c[a] <= hi[a] + 1e-6f;
                        }
                }
        }
        CHECK(inside);
        env_free(&e);
    }
}

/* A ridge of collinear vertices (y = 0, z = 1) across a strip of quads with
 * its boundary interpolated: creased at sharpness 10, the limit along the
 * ridge is the straight line itself (1e-6); without the crease it sags
 * below it. */
TEST(crease_keeps_edge_straight)
{
#define RIDGE \
        "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4]\n" \
        "[0 1 5 4  1 2 6 5  2 3 7 6  4 5 9 8  5 6 10 9  6 7 11 10]\n" \
        "[\"interpolateboundary\" %s] [1 0 %s] [1 %s] [%s]\n" \
        "\"P\" [0 -1 0  1 -1 0  2 -1 0  3 -1 0  0 0 1  1 0 1  2 0 1  3 0 1" \
        "  0 1 0  1 1 0  2 1 0  3 1 0]\n"
    double worst[2] = {0, 0};
    for (int creased = 0; creased < 2; creased++) {
        char buf[1024];
        snprintf(buf, sizeof buf, RIDGE, creased ? "\"crease\"" : "", creased ? "4 1" : "",
                 creased ? "4 5 6 7" : "", creased ? "10" : "");
        Env e;
        parse_world(&e, buf);
        CHECK(e.rc == 0 && e.s.prims.len == 6);
        /* faces 0..2 have the ridge as their v = 1 edge */
        for (int f = 0; f < 3 && f < e.s.prims.len; f++)
            for (int k = 0; k <= 16; k++) {
                PrimPoint pt;
                prim_eval(&e.s.prims.data[f], (float)k / 16, 1.0f, &pt);
                double d = fabs(pt.P[1]) + fabs(pt.P[2] - 1.0);
                worst[creased] = d > worst[creased] ? d : worst[creased];
            }
        env_free(&e);
    }
    CHECK(worst[0] > 0.1);
    CHECK(worst[1] < 1e-6);
}

/* The orientation of a face is a polygon's: a flat quad's normal is the
 * one PointsPolygons gives the same quad. */
TEST(orientation_as_polygons)
{
    Env e;
    parse_world(&e, "PointsPolygons [4] [0 1 2 3] \"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\n"
                    "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"interpolateboundary\"] [0 0] [] []"
                    " \"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\n");
    CHECK(e.s.prims.len == 2);
    if (e.s.prims.len == 2) {
        PrimPoint a, b;
        prim_eval(&e.s.prims.data[0], 0.5f, 0.5f, &a);
        prim_eval(&e.s.prims.data[1], 0.5f, 0.5f, &b);
        CHECK_NEAR(a.Ng[0] * b.Ng[0] + a.Ng[1] * b.Ng[1] + a.Ng[2] * b.Ng[2], 1.0, 1e-6);
        /* interpolated boundary and corners: the face's corners are its own */
        prim_eval(&e.s.prims.data[1], 1.0f, 1.0f, &b);
        CHECK_NEAR(b.P[0], 1.0, 1e-6);
        CHECK_NEAR(b.P[1], 1.0, 1e-6);
    }
    env_free(&e);
}

static const PrimVar *find_pv(const Prim *p, const char *name)
{
    for (int i = 0; i < p->npv; i++)
        if (!strcmp(p->pv[i].name, name))
            return &p->pv[i];
    return NULL;
}

/* Primitive variables: a vertex variable equal to P's z is evaluated at
 * the limit as P is (1e-6); a varying one takes the control values at a
 * quad's corners; a uniform one the face's value. */
TEST(primvar_classes)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"catmull-clark\" " CUBE_FACES CUBE_P
                    "\"vertex float h\" [1 1 1 1 -1 -1 -1 -1]"
                    " \"varying float w\" [1 1 1 1 -1 -1 -1 -1]"
                    " \"uniform float id\" [0 1 2 3 4 5]\n");
    CHECK(e.rc == 0 && e.s.prims.len == 6);
    for (int i = 0; i < e.s.prims.len; i++) {
        const Prim *p = &e.s.prims.data[i];
        const PrimVar *h = find_pv(p, "h"), *w = find_pv(p, "w"), *id = find_pv(p, "id");
        CHECK(h && w && id);
        if (!h || !w || !id)
            break;
        CHECK(id->nvals == 1 && id->v[0] == (float)i);
        CHECK(w->nvals == 4 && w->v[0] == cube_P[cube_faces[i][0]][2] &&
              w->v[3] == cube_P[cube_faces[i][2]][2]);
        for (int j = 0; j <= 4; j++) {
            PrimPoint pt;
            float x;
            prim_eval(p, j / 4.0f, 0.3f, &pt);
            subdiv_var(p, h->limit, j / 4.0f, 0.3f, &x);
            CHECK_NEAR(x, pt.P[2], 1e-6);
        }
    }
    env_free(&e);
}

/* Face-varying st across a seam: two quads of a strip share an edge where
 * their st differ (0.5 on the left, 0.7 on the right). Each face is its own
 * st region, all of whose corners are sharp (OpenSubdiv's corners-only
 * face-varying rule), so st is bilinear on each face and each side of the
 * shared edge keeps its own value; a vertex st is continuous there. */
TEST(facevarying_st_seam)
{
    Env e;
    parse_world(&e, "SubdivisionMesh \"catmull-clark\" [4 4] [0 1 4 3  1 2 5 4]\n"
                    "[\"interpolateboundary\"] [0 0] [] []\n"
                    "\"P\" [0 0 0  1 0 0  2 0 0  0 1 0  1 1 0  2 1 0]\n"
                    "\"facevarying float[2] st\" [0 0  0.5 0  0.5 1  0 1   0.7 0  1 0  1 1  0.7 1]\n");
    CHECK(e.rc == 0 && e.s.prims.len == 2);
    if (e.s.prims.len == 2) {
        PrimPoint a, b;
        prim_eval(&e.s.prims.data[0], 1.0f, 0.5f, &a);
        prim_eval(&e.s.prims.data[1], 0.0f, 0.5f, &b);
        CHECK_NEAR(a.s, 0.5, 1e-6);
        CHECK_NEAR(b.s, 0.7, 1e-6);
        CHECK_NEAR(a.t, 0.5, 1e-6);
        CHECK_NEAR(b.t, 0.5, 1e-6);
        CHECK_NEAR(a.P[0], b.P[0], 1e-6);
    }
    env_free(&e);
    parse_world(&e, "SubdivisionMesh \"catmull-clark\" [4 4] [0 1 4 3  1 2 5 4]\n"
                    "[\"interpolateboundary\"] [0 0] [] []\n"
                    "\"P\" [0 0 0  1 0 0  2 0 0  0 1 0  1 1 0  2 1 0]\n"
                    "\"vertex float[2] st\" [0 0  0.5 0  1 0  0 1  0.5 1  1 1]\n");
    if (e.s.prims.len == 2) {
        PrimPoint a, b;
        prim_eval(&e.s.prims.data[0], 1.0f, 0.5f, &a);
        prim_eval(&e.s.prims.data[1], 0.0f, 0.5f, &b);
        CHECK_NEAR(a.s, b.s, 1e-6);
    }
    env_free(&e);
}

/* A hole has no primitives; without interpolateboundary (PRMan's default)
 * the faces on the boundary have no surface either. */
TEST(holes_and_boundary)
{
#define GRID \
        "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4 4 4 4]\n" \
        "[0 1 5 4  1 2 6 5  2 3 7 6  4 5 9 8  5 6 10 9  6 7 11 10  8 9 13 12  9 10 14 13  10 11 15 14]\n" \
        "%s\"P\" [0 0 0  1 0 0  2 0 0  3 0 0  0 1 0  1 1 0  2 1 0  3 1 0  0 2 0  1 2 0  2 2 0  3 2 0" \
        "  0 3 0  1 3 0  2 3 0  3 3 0]\n"
    /* the last as MayaMan writes them, a float after each tag's integers */
    const char *tags[4] = {"[\"interpolateboundary\"] [0 0] [] []\n",
                           "[\"interpolateboundary\" \"hole\"] [0 0 1 0] [4] []\n", "",
                           "[\"hole\" \"interpolateboundary\"] [1 1 1 1] [4 1] [0 1]\n"};
    int want[4] = {9, 8, 1, 8};
    for (int k = 0; k < 4; k++) {
        char buf[2048];
        snprintf(buf, sizeof buf, GRID, tags[k]);
        Env e;
        parse_world(&e, buf);
        CHECK(e.rc == 0);
        CHECK(e.s.prims.len == want[k]);
        if (k == 1 || k == 3)
            for (int i = 0; i < e.s.prims.len; i++)
                CHECK(e.s.prims.data[i].u.subdiv.ptex != 4);
        if (k == 3)
            CHECK(has(&e, "warning: 'SubdivisionMesh': 'hole' takes face indices only (1 float "
                          "arguments ignored)"));
        env_free(&e);
    }
}

/* An edge of the triangle mesh, its two points in a fixed order. */
typedef struct {
    float a[3], b[3];
} Edge;

static int cmp3(const float *a, const float *b)
{
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k] ? -1 : 1;
    return 0;
}

static int cmp_edge(const void *x, const void *y)
{
    const Edge *e = x, *f = y;
    int c = cmp3(e->a, f->a);
    return c ? c : cmp3(e->b, f->b);
}

/* Whether every edge of the triangles is used exactly twice. */
static int closed_mesh(const TessTriBuf *t)
{
    size_t n = (size_t)t->len * 3;
    Edge *e = malloc(sizeof *e * n);
    for (int i = 0; i < t->len; i++)
        for (int k = 0; k < 3; k++) {
            const float *p = t->data[i].p[k], *q = t->data[i].p[(k + 1) % 3];
            int swap = cmp3(p, q) > 0;
            memcpy(e[i * 3 + k].a, swap ? q : p, sizeof(float) * 3);
            memcpy(e[i * 3 + k].b, swap ? p : q, sizeof(float) * 3);
        }
    qsort(e, n, sizeof *e, cmp_edge);
    int ok = 1;
    for (size_t i = 0; i < n && ok;) {
        size_t j = i;
        while (j < n && !cmp_edge(&e[i], &e[j]))
            j++;
        ok = j - i == 2;
        i = j;
    }
    free(e);
    return ok;
}

/* The distance from c to the nearest point of p found by Gauss-Newton
 * steps from (u, v) = uv (a point of the surface: an upper bound). */
static double surface_distance(const Prim *p, const float c[3], float uv[2])
{
    double best = INFINITY;
    for (int it = 0; it < 6; it++) {
        PrimPoint pt;
        prim_eval(p, uv[0], uv[1], &pt);
        double r[3], a = 0, b = 0, cc = 0, g0 = 0, g1 = 0, d = 0;
        for (int k = 0; k < 3; k++) {
            r[k] = (double)c[k] - pt.P[k];
            d += r[k] * r[k];
            a += (double)pt.dPdu[k] * pt.dPdu[k];
            b += (double)pt.dPdu[k] * pt.dPdv[k];
            cc += (double)pt.dPdv[k] * pt.dPdv[k];
            g0 += (double)pt.dPdu[k] * r[k];
            g1 += (double)pt.dPdv[k] * r[k];
        }
        best = fmin(best, sqrt(d));
        double det = a * cc - b * b;
        if (!(fabs(det) > 0))
            break;
        uv[0] = fminf(1, fmaxf(0, uv[0] + (float)((cc * g0 - b * g1) / det)));
        uv[1] = fminf(1, fmaxf(0, uv[1] + (float)((a * g1 - b * g0) / det)));
    }
    return best;
}

/* Ray geometry: every face of a mesh (a cube, and one with triangles and a
 * pentagon, so quartered quads meet n-gon corners) is cut on one grid for
 * the mesh's tolerance, so the triangles close up: every edge of the whole
 * triangle mesh is shared by exactly two triangles (points compared
 * exactly). And each triangle's centre lies within tol of a point of the
 * surface found from it by Gauss-Newton steps (which bounds its distance
 * from the surface), at tolerances from 1/50 to 1/1000 of the size: every
 * triangle at a corner of a face (where the extraordinary points are) and
 * every 16th of the others. */
TEST(ray_tessellation_closed_and_within_tolerance)
{
    const char *meshes[2] = {
        "SubdivisionMesh \"catmull-clark\" " CUBE_FACES CUBE_P,
        "SubdivisionMesh \"catmull-clark\" [4 3 3 4 5 5 4]\n"
        "[0 1 3 2  2 3 5  2 5 4  4 5 7 6  6 7 8 1 0  1 8 7 5 3  6 0 2 4]\n"
        "\"P\" [-1 -1 1  1 -1 1  -1 1 1  1 1 1  -1 1 -1  1 1 -1  -1 -1 -1  1 -1 -1  1.3 -1.3 0]\n"};
    const double tols[2] = {0.02, 0.001};
    for (int mi = 0; mi < 2; mi++)
        for (int ti = 0; ti < 2; ti++) {
            Env e;
            parse_world(&e, meshes[mi]);
            CHECK(e.rc == 0 && e.s.prims.len > 0);
            TessTriBuf tris = {0};
            Mat4 id = mat4_identity();
            for (int i = 0; i < e.s.prims.len; i++)
                tess_prim(&e.s.prims.data[i], &id, (uint32_t)i, tols[ti], &tris);
            CHECK(tris.len > 0);
            int closed = closed_mesh(&tris), within = 1;
            double worst = 0;
            for (int i = 0; i < tris.len; i++) {
                const TessTri *t = &tris.data[i];
                int at_corner = 0;
                for (int a = 0; a < 3; a++)
                    at_corner |= (t->uv[a][0] == 0 || t->uv[a][0] == 1) &&
                                 (t->uv[a][1] == 0 || t->uv[a][1] == 1);
                if (!at_corner && i % 16)
                    continue;
                float c[3], uv[2] = {0, 0};
                for (int k = 0; k < 3; k++)
                    c[k] = (t->p[0][k] + t->p[1][k] + t->p[2][k]) / 3;
                for (int a = 0; a < 3; a++)
                    for (int k = 0; k < 2; k++)
                        uv[k] += t->uv[a][k] / 3;
                double d = surface_distance(&e.s.prims.data[t->prim], c, uv);
                worst = d > worst ? d : worst;
                within &= d <= tols[ti];
            }
            if (getenv("SUBDIV_VERBOSE") || !closed || !within)
                printf("  mesh %d tol %g: %d triangles, worst %g\n", mi, tols[ti], tris.len, worst);
            CHECK(closed);
            CHECK(within);
            SL_BUF_FREE(tris);
            env_free(&e);
        }
}

/* Bad input: a located error (or, for what can be skipped, a warning). */
TEST(bad_input)
{
    static const struct { const char *body, *msg; int error; } cases[] = {
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 9] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "t.rib:2: error: 'SubdivisionMesh': vertex 9 out of range (4 points)", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "t.rib:2: error: 'SubdivisionMesh': nverts adds up to 4 but verts has 3", 1},
        {"SubdivisionMesh \"catmull-clark\" [2] [0 1] \"P\" [0 0 0 1 0 0]\n",
         "error: 'SubdivisionMesh': face 0 has 2 vertices", 1},
        {"SubdivisionMesh \"loop\" [4] [0 1 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh' \"loop\": face 0 has 4 vertices", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"bogus\"] [0 0] [] []"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "t.rib:2: warning: unknown 'SubdivisionMesh' tag 'bogus' (ignored)", 0},
        {"SubdivisionMesh \"butterfly\" [4] [0 1 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "t.rib:2: warning: unknown subdivision scheme 'butterfly'", 0},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 1] []"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': nargs asks for 2 integer, 1 float arguments; intargs has 2, "
         "floatargs 0", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2] [0 1] [1]"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': nargs has 1 values for 1 tags", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [1 1] [0] [1]"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': 'crease' needs two or more vertices", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 7] [1]"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': vertex 7 out of range", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"corner\"] [1 1] [0] [-2]"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': 'corner' sharpness -2 is not a finite number >= 0", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"hole\"] [1 0] [3] []"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': hole face 3 out of range (1 faces)", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"interpolateboundary\"] [1 0] [7] []"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': 'interpolateboundary' takes at most one integer, 0 to 2", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"interpolateboundary\"] [1 1] [1] [0]"
         " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "t.rib:2: warning: 'SubdivisionMesh': 'interpolateboundary' takes no float arguments (1 "
         "ignored)", 0},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] \"N\" [0 0 1 0 0 1 0 0 1 0 0 1]\n",
         "error: 'SubdivisionMesh' without \"P\"", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]"
         " \"vertex float h\" [1 2 3]\n",
         "error: 'SubdivisionMesh': vertex primitive variable 'h' needs 4 values, found 3", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] \"P\" [0 0 0 1 0 0 1 1 0]\n",
         "error: 'SubdivisionMesh': vertex 3 out of range (3 points)", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] [0 -1 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh': verts holds -1, not a non-negative integer", 1},
        {"SubdivisionMesh \"catmull-clark\" [4] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n",
         "error: 'SubdivisionMesh' expects a scheme, [nverts] and [verts]", 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        Env e;
        parse_world(&e, cases[i].body);
        int ok = has(&e, cases[i].msg) && (e.rc != 0) == cases[i].error;
        if (!ok)
            printf("  case %zu: rc %d, diagnostics:\n%s", i, e.rc, e.diag ? e.diag : "");
        CHECK(ok);
        env_free(&e);
    }
}

int main(void)
{
    RUN(cube_limit_between_spheres);
    RUN(cube_matches_vertex_limits);
    RUN(loop_octahedron);
    RUN(bilinear_is_the_cage);
    RUN(bounds_hold_their_pieces);
    RUN(crease_keeps_edge_straight);
    RUN(orientation_as_polygons);
    RUN(primvar_classes);
    RUN(facevarying_st_seam);
    RUN(holes_and_boundary);
    RUN(ray_tessellation_closed_and_within_tolerance);
    RUN(bad_input);
    CHECK_EXIT();
}
