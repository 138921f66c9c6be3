/* test_dice.c: primitives' evaluation, bounds, splitting and dicing. */
#include "check.h"
#include "../../render/grid.h"

static Attributes attr_default(void)
{
    Attributes a;
    memset(&a, 0, sizeof a);
    a.color[0] = a.color[1] = a.color[2] = 1.0f;
    a.opacity[0] = a.opacity[1] = a.opacity[2] = 1.0f;
    a.shading_rate = 1.0f;
    a.visible_camera = 1;
    a.sides = 2;
    a.trace_bias = -1.0f;
    return a;
}

static void set_xform(Prim *p, Mat4 m)
{
    p->obj_to_camera = m;
    mat4_invert(m, &p->camera_to_obj);
}

static Prim sphere(float r, float zmin, float zmax, float thetamax, const Attributes *a)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_SPHERE;
    p.id = 7;
    p.attr = a;
    p.u.sphere.radius = r;
    p.u.sphere.zmin = zmin;
    p.u.sphere.zmax = zmax;
    p.u.sphere.thetamax = thetamax;
    set_xform(&p, mat4_identity());
    return p;
}

static Prim patch(const float P[4][3], const Attributes *a)
{
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_PATCH;
    p.id = 9;
    p.attr = a;
    memcpy(p.u.patch.P, P, sizeof p.u.patch.P);
    float st[4][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 } };
    memcpy(p.u.patch.st, st, sizeof st);
    set_xform(&p, mat4_identity());
    return p;
}

static Camera camera(int xres, int yres, float fov)
{
    Scene s;
    scene_init(&s);
    s.opt.xres = xres;
    s.opt.yres = yres;
    s.opt.projection = PROJ_PERSPECTIVE;
    s.opt.fov = fov;
    Camera c;
    cam_init(&c, &s.opt);
    scene_free(&s);
    return c;
}

static float len3(const float *v) { return sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static float dot3(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void at(const Grid *g, const float *slab, int k, float out[3])
{
    for (int c = 0; c < 3; c++)
        out[c] = slab[c * g->stride + k];
}

TEST(sphere_points_on_sphere_normals_outward)
{
    Attributes a = attr_default();
    Prim p = sphere(2.0f, -2.0f, 2.0f, 360.0f, &a);
    set_xform(&p, mat4_translate(0.5f, -1.0f, 6.0f));
    Camera cam = camera(64, 48, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = prim_piece_whole(&p);
    grid_dice(&g, &ar, &pc, 16, 12, &cam, NULL, GRID_DICED);
    CHECK(g.nu == 17 && g.nv == 13 && g.n == 17 * 13 && g.stride % VM_LANES == 0);
    float worst_r = 0, worst_n = 0, min_out = 1;
    for (int k = 0; k < g.n; k++) {
        float P[3], Ng[3], N[3];
        at(&g, g.slab[GL_P], k, P);
        at(&g, g.slab[GL_Ng], k, Ng);
        at(&g, g.slab[GL_N], k, N);
        float o[3] = { P[0] - 0.5f, P[1] + 1.0f, P[2] - 6.0f };
        float e = fabsf(len3(o) - 2.0f);
        if (e > worst_r) worst_r = e;
        if (fabsf(len3(Ng) - 1.0f) > worst_n) worst_n = fabsf(len3(Ng) - 1.0f);
        float out = dot3(Ng, o) / len3(o);
        if (out < min_out) min_out = out;
        CHECK(dot3(N, Ng) > 0.999f);
    }
    CHECK(worst_r <= 1e-5f * 2.0f * 4);
    CHECK(worst_n < 1e-5f);
    CHECK(min_out > 0.999f);
    CHECK(g.facing == 1.0f);
    sl_arena_free(&ar);
}

TEST(sphere_object_space_radius)
{
    Attributes a = attr_default();
    Prim p = sphere(3.0f, -3.0f, 3.0f, 360.0f, &a);
    float worst = 0;
    for (int j = 0; j <= 20; j++)
        for (int i = 0; i <= 20; i++) {
            PrimPoint pt;
            prim_eval(&p, i / 20.0f, j / 20.0f, &pt);
            float e = fabsf(len3(pt.P) - 3.0f);
            if (e > worst) worst = e;
            CHECK(isfinite(pt.Ng[0]) && isfinite(pt.Ng[1]) && isfinite(pt.Ng[2]));
            CHECK_NEAR(len3(pt.Ng), 1.0, 1e-5);
        }
    CHECK(worst <= 1e-5f * 3.0f);
}

TEST(sphere_partial_ranges)
{
    Attributes a = attr_default();
    Prim p = sphere(2.0f, 0.5f, 1.5f, 90.0f, &a);
    for (int j = 0; j <= 10; j++)
        for (int i = 0; i <= 10; i++) {
            PrimPoint pt;
            prim_eval(&p, i / 10.0f, j / 10.0f, &pt);
            float th = atan2f(pt.P[1], pt.P[0]) * 180.0f / (float)M_PI;
            CHECK(th >= -1e-3f && th <= 90.0f + 1e-3f);
            CHECK(pt.P[2] >= 0.5f - 1e-5f && pt.P[2] <= 1.5f + 1e-5f);
        }
    PrimPoint pt;
    prim_eval(&p, 1.0f, 1.0f, &pt);
    CHECK_NEAR(pt.P[0], 0.0, 1e-5);
    CHECK_NEAR(pt.P[2], 1.5, 1e-5);
    prim_eval(&p, 0.0f, 0.0f, &pt);
    CHECK_NEAR(pt.P[1], 0.0, 1e-6);
    CHECK_NEAR(pt.P[2], 0.5, 1e-5);
    /* zmax beyond the radius clamps to the pole */
    Prim q = sphere(1.0f, -5.0f, 5.0f, 360.0f, &a);
    prim_eval(&q, 0.3f, 1.0f, &pt);
    CHECK_NEAR(pt.P[2], 1.0, 1e-6);
    CHECK(isfinite(pt.Ng[0]) && pt.Ng[2] > 0.999f);
}

TEST(sphere_evaluation_is_the_same_in_any_order)
{
    /* the angle terms are looked up from earlier evaluations: spheres of
     * other parameters, points in another order and both zeros must give
     * what a fresh evaluation gives */
    Attributes a = attr_default();
    Prim s1 = sphere(1.5f, -1.0f, 0.8f, 360.0f, &a), s2 = sphere(0.7f, -0.7f, 0.7f, 250.0f, &a);
    const Prim *ps[2] = { &s1, &s2 };
    float us[5] = { 0.0f, -0.0f, 0.25f, 0.6f, 1.0f };
    PrimPoint first[2][5][5];
    for (int k = 0; k < 2; k++)
        for (int j = 0; j < 5; j++)
            for (int i = 0; i < 5; i++)
                prim_eval(ps[k], us[i], us[j], &first[k][j][i]);
    int same = 1;
    for (int rep = 0; rep < 3; rep++)
        for (int n = 0; n < 50; n++) {
            int k = (n * 7 + rep) % 2, j = (n * 3) % 5, i = (n * 11 + rep) % 5;
            PrimPoint q;
            prim_eval(ps[k], us[i], us[j], &q);
            same &= memcmp(&q.P, &first[k][j][i].P, sizeof q.P) == 0 &&
                    memcmp(&q.dPdu, &first[k][j][i].dPdu, sizeof q.dPdu) == 0 &&
                    memcmp(&q.dPdv, &first[k][j][i].dPdv, sizeof q.dPdv) == 0 &&
                    memcmp(&q.N, &first[k][j][i].N, sizeof q.N) == 0;
        }
    CHECK(same);
    /* sin(-0) is -0: the two zeros are different keys */
    CHECK(signbit(first[0][0][1].dPdu[0]) != signbit(first[0][0][0].dPdu[0]));
    CHECK(fabsf(first[1][4][4].P[2] - 0.7f) < 1e-6f);
}

/* Of 17 x 17 points of prim p, at the corners, the edges and inside, how
 * many prim_eval_P gives with prim_eval's P bit for bit. */
static int points_alone_match(const Prim *p)
{
    int same = 0;
    for (int j = 0; j <= 16; j++)
        for (int i = 0; i <= 16; i++) {
            float u = (float)i / 16.0f, v = (float)j / 16.0f * 0.9f + 0.013f * (float)(i % 2);
            PrimPoint full;
            float P[3];
            prim_eval(p, u, v, &full);
            prim_eval_P(p, u, v, P);
            same += memcmp(P, full.P, sizeof P) == 0;
        }
    return same;
}

TEST(patch_point_alone_is_the_same)
{
    /* prim_eval_P's own path for a bicubic patch gives prim_eval's P bit
     * for bit, at the corners, the edges and inside, on a curved patch */
    Attributes a = attr_default();
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_BICUBIC;
    p.attr = &a;
    set_xform(&p, mat4_identity());
    for (int k = 0; k < 16; k++) {
        p.u.bicubic.P[k][0] = (float)(k % 4) * 0.37f - 0.1f * (float)(k / 4);
        p.u.bicubic.P[k][1] = (float)(k / 4) * 0.29f + 0.05f * (float)(k % 3);
        p.u.bicubic.P[k][2] = 0.3f * sinf((float)k) + 1.7f;
    }
    CHECK(points_alone_match(&p) == 289);
    /* and the bilinear patch's, on a twisted one */
    Prim q;
    memset(&q, 0, sizeof q);
    q.type = PRIM_PATCH;
    q.attr = &a;
    set_xform(&q, mat4_identity());
    const float corners[4][3] = { { -1.1f, -0.9f, 2.0f }, { 1.3f, -1.0f, 2.6f },
                                  { -0.8f, 1.2f, 2.9f }, { 1.0f, 0.7f, 1.7f } };
    memcpy(q.u.patch.P, corners, sizeof corners);
    CHECK(points_alone_match(&q) == 289);
    /* and the sphere's, on a partial one (its P alone from the same angle
     * terms as the whole point, wherever they were looked up) */
    Prim s = sphere(1.3f, -0.6f, 1.1f, 290.0f, &a);
    CHECK(points_alone_match(&s) == 289);
}

static int same_bits(float a, double b)
{
    float f = (float)b;
    return memcmp(&a, &f, sizeof a) == 0;
}

TEST(patch_point_is_the_scalar_sum)
{
    /* a bicubic point and its derivatives are the sums of (B_i(u) B_j(v)) c
     * over j, then i, in double, each coordinate as a scalar loop makes it,
     * bit for bit, whatever lanes the build sums them in (a lane mixed up
     * with another, or a control point read from the wrong place, shows) */
    Attributes a = attr_default();
    Prim p;
    memset(&p, 0, sizeof p);
    p.type = PRIM_BICUBIC;
    p.attr = &a;
    set_xform(&p, mat4_identity());
    for (int k = 0; k < 16; k++)
        for (int c = 0; c < 3; c++)
            p.u.bicubic.P[k][c] = sinf((float)(3 * k + c)) * powf(10.0f, (float)((k + c) % 7) - 3.0f);
    int same = 0, n = 0;
    for (int j = 0; j <= 12; j++)
        for (int i = 0; i <= 12; i++) {
            float u = (float)i / 12.0f, v = (float)j / 12.0f * 0.97f + 0.011f * (float)(i % 3);
            double bu[4], du[4], bv[4], dv[4], P[3] = { 0 }, Pu[3] = { 0 }, Pv[3] = { 0 };
            prim_bernstein(u, bu, du);
            prim_bernstein(v, bv, dv);
            for (int c = 0; c < 3; c++)
                for (int jj = 0; jj < 4; jj++)
                    for (int ii = 0; ii < 4; ii++) {
                        double x = p.u.bicubic.P[jj * 4 + ii][c];
                        P[c] += (bu[ii] * bv[jj]) * x;
                        Pu[c] += (du[ii] * bv[jj]) * x;
                        Pv[c] += (bu[ii] * dv[jj]) * x;
                    }
            PrimPoint q;
            float Po[3];
            prim_eval(&p, u, v, &q);
            prim_eval_P(&p, u, v, Po);
            for (int c = 0; c < 3; c++, n += 4)
                same += same_bits(q.P[c], P[c]) + same_bits(q.dPdu[c], Pu[c]) +
                        same_bits(q.dPdv[c], Pv[c]) + same_bits(Po[c], P[c]);
        }
    CHECK(n == 13 * 13 * 12);
    CHECK(same == n);
}

TEST(filled_slab_zeroes_its_padding)
{
    /* memory reused from a reset arena holds old bytes: a filled slab's
     * points are the caller's to write, its padding past n is zero */
    SlArena a = {0};
    float *old = grid_slab(&a, 32, 3);
    memset(old, 0xff, 32 * 3 * sizeof(float));
    sl_arena_reset(&a);
    float *s = grid_slab_filled(&a, 32, 21, 3);
    int zero = 1;
    for (int r = 0; r < 3; r++)
        for (int k = 21; k < 32; k++)
            zero &= s[r * 32 + k] == 0.0f;
    CHECK(zero);
    sl_arena_free(&a);
}

TEST(sphere_bound_is_conservative)
{
    Attributes a = attr_default();
    Prim p = sphere(2.0f, -1.0f, 1.7f, 300.0f, &a);
    set_xform(&p, mat4_mul(mat4_rotate(30.0f, 1.0f, 1.0f, 0.0f), mat4_translate(1, 2, 8)));
    float ranges[][4] = { { 0, 1, 0, 1 }, { 0.1f, 0.35f, 0.2f, 0.9f }, { 0.5f, 1, 0, 0.5f },
                          { 0.24f, 0.26f, 0.49f, 0.51f } };
    for (int r = 0; r < 4; r++) {
        PrimPiece pc = { &p, ranges[r][0], ranges[r][1], ranges[r][2], ranges[r][3], 0 };
        float bmin[3], bmax[3];
        prim_bound(&pc, bmin, bmax);
        for (int j = 0; j <= 16; j++)
            for (int i = 0; i <= 16; i++) {
                float u = pc.u0 + (pc.u1 - pc.u0) * i / 16.0f, v = pc.v0 + (pc.v1 - pc.v0) * j / 16.0f;
                PrimPoint pt;
                prim_eval(&p, u, v, &pt);
                float c[3];
                mat4_point(&p.obj_to_camera, pt.P, c);
                for (int k = 0; k < 3; k++)
                    CHECK(c[k] >= bmin[k] - 1e-5f && c[k] <= bmax[k] + 1e-5f);
            }
    }
}

TEST(reverse_orientation_flips_normals)
{
    Attributes a = attr_default();
    a.orientation_inside = 1;
    Prim p = sphere(1.0f, -1.0f, 1.0f, 360.0f, &a);
    set_xform(&p, mat4_translate(0, 0, 5));
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = prim_piece_whole(&p);
    grid_dice(&g, &ar, &pc, 8, 8, &cam, NULL, GRID_DICED);
    int k = 4 * g.nu + 3;
    float P[3], Ng[3];
    at(&g, g.slab[GL_P], k, P);
    at(&g, g.slab[GL_Ng], k, Ng);
    P[2] -= 5.0f;
    CHECK(dot3(P, Ng) < 0.0f);
    CHECK(g.facing == -1.0f);
    /* a mirroring transform keeps a sphere's normals outward */
    Attributes b = attr_default();
    Prim m = sphere(1.0f, -1.0f, 1.0f, 360.0f, &b);
    set_xform(&m, mat4_mul(mat4_scale(1, 1, -1), mat4_translate(0, 0, 5)));
    pc = prim_piece_whole(&m);
    grid_dice(&g, &ar, &pc, 8, 8, &cam, NULL, GRID_DICED);
    at(&g, g.slab[GL_P], k, P);
    at(&g, g.slab[GL_Ng], k, Ng);
    P[2] -= 5.0f;
    CHECK(dot3(P, Ng) > 0.0f);
    CHECK(g.facing == -1.0f);
    sl_arena_free(&ar);
}

TEST(patch_bilinear_and_corner_order)
{
    Attributes a = attr_default();
    float P[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 1 } };
    Prim p = patch(P, &a);
    float st[4][2] = { { 0.1f, 0.2f }, { 0.9f, 0.2f }, { 0.1f, 0.6f }, { 0.9f, 0.8f } };
    memcpy(p.u.patch.st, st, sizeof st);
    float uv[4][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 } };
    for (int c = 0; c < 4; c++) {
        PrimPoint pt;
        prim_eval(&p, uv[c][0], uv[c][1], &pt);
        for (int k = 0; k < 3; k++)
            CHECK(pt.P[k] == P[c][k]);
        CHECK_NEAR(pt.s, st[c][0], 1e-6);
        CHECK_NEAR(pt.t, st[c][1], 1e-6);
    }
    PrimPoint pt;
    prim_eval(&p, 0.5f, 0.5f, &pt);
    CHECK_NEAR(pt.P[0], 0.5, 1e-6);
    CHECK_NEAR(pt.P[1], 0.5, 1e-6);
    CHECK_NEAR(pt.P[2], 0.25, 1e-6);
    CHECK_NEAR(pt.t, 0.45, 1e-6);
    prim_eval(&p, 0.25f, 0.5f, &pt);
    CHECK_NEAR(pt.dPdu[2], 0.5, 1e-6);   /* d/du of u v */
    CHECK_NEAR(pt.dPdv[2], 0.25, 1e-6);
    /* flat unit square: Ng = dPdu x dPdv = +z */
    float F[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
    Prim f = patch(F, &a);
    prim_eval(&f, 0.3f, 0.7f, &pt);
    CHECK_NEAR(pt.Ng[2], 1.0, 1e-6);
}

TEST(patch_user_normals_interpolate)
{
    Attributes a = attr_default();
    float F[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
    Prim f = patch(F, &a);
    f.u.patch.has_N = 1;
    float N[4][3] = { { 1, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 1, 0 } };
    memcpy(f.u.patch.N, N, sizeof N);
    PrimPoint pt;
    prim_eval(&f, 0.5f, 0.5f, &pt);
    CHECK_NEAR(pt.N[0], sqrt(0.5), 1e-6);
    CHECK_NEAR(pt.N[1], sqrt(0.5), 1e-6);
    CHECK_NEAR(pt.Ng[2], 1.0, 1e-6);
}

TEST(degenerate_triangle_patch_finite_normals)
{
    Attributes a = attr_default();
    float T[4][3] = { { 0, 0, 5 }, { 1, 0, 5 }, { 0, 1, 5 }, { 0, 1, 5 } };
    Prim p = patch(T, &a);
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = prim_piece_whole(&p);
    grid_dice(&g, &ar, &pc, 4, 4, &cam, NULL, GRID_DICED);
    for (int k = 0; k < g.n; k++) {
        float Ng[3], N[3];
        at(&g, g.slab[GL_Ng], k, Ng);
        at(&g, g.slab[GL_N], k, N);
        CHECK(isfinite(Ng[0]) && isfinite(Ng[1]) && isfinite(Ng[2]));
        CHECK_NEAR(Ng[2], 1.0, 1e-5);
        CHECK_NEAR(len3(N), 1.0, 1e-5);
    }
    /* a patch collapsed to a line still gets a unit normal */
    float L[4][3] = { { 0, 0, 5 }, { 1, 0, 5 }, { 0, 0, 5 }, { 1, 0, 5 } };
    Prim l = patch(L, &a);
    PrimPoint pt;
    prim_eval(&l, 0.5f, 0.5f, &pt);
    CHECK_NEAR(len3(pt.Ng), 1.0, 1e-6);
    sl_arena_free(&ar);
}

/* The unit normal dicing gives a point: its camera-space normal over its
 * length, in float, or (0, 0, -1) when that length is 0 or not finite,
 * times the orientation's sign. */
static void unit_normal_of(const Prim *p, float u, float v, float flip, float out[3])
{
    PrimPoint pt;
    prim_eval(p, u, v, &pt);
    float n[3];
    mat4_normal(&p->camera_to_obj, pt.Ng, n);
    float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    int ok = l > 0.0f && isfinite(l);
    for (int c = 0; c < 3; c++)
        out[c] = (ok ? n[c] / l : c == 2 ? -1.0f : 0.0f) * flip;
}

/* Of the points of a diced grid, how many have N and Ng equal to
 * unit_normal_of and dPdu and dPdv to mat4_vector of the point's own, bit
 * for bit (and its padding lanes 0). */
static int grid_normals_match(const Prim *p, int nu, int nv, float flip)
{
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = { p, 0.1f, 0.85f, 0.2f, 0.7f, 0 };
    grid_dice(&g, &ar, &pc, nu, nv, &cam, NULL, GRID_DICED);
    int same = 0;
    for (int k = 0; k < g.n; k++) {
        float want[3], N[3], Ng[3];
        unit_normal_of(p, g.uv[k], g.uv[g.stride + k], flip, want);
        at(&g, g.slab[GL_N], k, N);
        at(&g, g.slab[GL_Ng], k, Ng);
        PrimPoint pt;
        prim_eval(p, g.uv[k], g.uv[g.stride + k], &pt);
        float du[3], dv[3], Pu[3], Pv[3];
        mat4_vector(&p->obj_to_camera, pt.dPdu, du);
        mat4_vector(&p->obj_to_camera, pt.dPdv, dv);
        at(&g, g.slab[GL_dPdu], k, Pu);
        at(&g, g.slab[GL_dPdv], k, Pv);
        same += memcmp(N, want, sizeof N) == 0 && memcmp(Ng, want, sizeof Ng) == 0 &&
                memcmp(Pu, du, sizeof Pu) == 0 && memcmp(Pv, dv, sizeof Pv) == 0;
    }
    const int slabs[4] = { GL_N, GL_Ng, GL_dPdu, GL_dPdv };
    for (int k = g.n; k < g.stride; k++)
        for (int q = 0; q < 4; q++)
            for (int c = 0; c < 3; c++)
                same -= g.slab[slabs[q]][c * g.stride + k] != 0.0f;
    sl_arena_free(&ar);
    return same;
}

TEST(grid_normals_are_each_points_own)
{
    /* the normals and derivatives are transformed and the normals made
     * unit a slab at a time, several points at once: each is what its
     * point alone makes, on grids whose point counts
     * leave a tail (7 x 5, 4 x 4), under a scaling and rotating transform,
     * inside out, and where the normal's length is 0 or not finite */
    Attributes a = attr_default();
    Prim s = sphere(1.3f, -1.0f, 1.2f, 300.0f, &a);
    Mat4 m = mat4_identity();
    m.m[0][0] = 0.8f, m.m[0][1] = 0.6f, m.m[1][0] = -0.9f, m.m[1][1] = 1.2f;
    m.m[2][2] = 1.7f, m.m[3][2] = 6.0f;
    set_xform(&s, m);
    CHECK(grid_normals_match(&s, 6, 4, 1.0f) == 35);
    CHECK(grid_normals_match(&s, 3, 3, 1.0f) == 16);
    Attributes in = a;
    in.orientation_inside = 1;
    s.attr = &in;
    CHECK(grid_normals_match(&s, 6, 4, -1.0f) == 35);
    s.attr = &a;
    memset(&s.camera_to_obj, 0, sizeof s.camera_to_obj);
    CHECK(grid_normals_match(&s, 6, 4, 1.0f) == 35);
    s.camera_to_obj.m[0][0] = INFINITY;
    CHECK(grid_normals_match(&s, 6, 4, 1.0f) == 35);
}

TEST(mat4_point_is_the_projective_formula)
{
    /* mat4_point skips the division where w is 1 exactly (an affine
     * transform): every point is still r times (1 / w) in double, rounded
     * to float, bit for bit, under affine and projective matrices */
    Mat4 aff = mat4_identity(), proj = mat4_identity();
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 3; j++)
            aff.m[i][j] = proj.m[i][j] = 0.37f * (float)(i + 1) - 0.21f * (float)(j * j) + 0.1f;
    proj.m[2][3] = 1.0f, proj.m[3][3] = 0.0f;
    const Mat4 *ms[2] = { &aff, &proj };
    int same = 0;
    for (int k = 0; k < 2; k++)
        for (int n = 0; n < 64; n++) {
            float p[3] = { 0.3f * (float)(n % 7) - 1.1f, 1e3f * sinf((float)n), 0.05f * (float)n };
            double r[4];
            for (int j = 0; j < 4; j++)
                r[j] = (double)p[0] * ms[k]->m[0][j] + (double)p[1] * ms[k]->m[1][j] +
                       (double)p[2] * ms[k]->m[2][j] + ms[k]->m[3][j];
            double w = r[3] != 0.0 ? 1.0 / r[3] : 1.0;
            float want[3] = { (float)(r[0] * w), (float)(r[1] * w), (float)(r[2] * w) }, got[3];
            mat4_point(ms[k], p, got);
            same += memcmp(got, want, sizeof got) == 0;
        }
    CHECK(same == 128);
}

TEST(split_children_cover_parent)
{
    Attributes a = attr_default();
    Prim p = sphere(1.0f, -1.0f, 1.0f, 360.0f, &a);
    PrimPiece pc = { &p, 0.1f, 0.7f, 0.3f, 0.9f, 2 };
    for (int dir = 0; dir < 2; dir++) {
        PrimPiece k[2];
        prim_split(&pc, dir, k);
        CHECK(k[0].depth == 3 && k[1].depth == 3);
        if (dir == 0) {
            CHECK(k[0].u0 == pc.u0 && k[1].u1 == pc.u1 && k[0].u1 == k[1].u0);
            CHECK(k[0].u0 < k[0].u1 && k[1].u0 < k[1].u1);
            CHECK(k[0].v0 == pc.v0 && k[0].v1 == pc.v1 && k[1].v0 == pc.v0 && k[1].v1 == pc.v1);
        } else {
            CHECK(k[0].v0 == pc.v0 && k[1].v1 == pc.v1 && k[0].v1 == k[1].v0);
            CHECK(k[0].u0 == pc.u0 && k[0].u1 == pc.u1 && k[1].u0 == pc.u0 && k[1].u1 == pc.u1);
        }
    }
    /* sibling grids evaluate their shared edge identically */
    set_xform(&p, mat4_translate(0, 0, 4));
    PrimPiece k[2];
    prim_split(&pc, 0, k);
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g0, g1;
    grid_dice(&g0, &ar, &k[0], 5, 6, &cam, NULL, GRID_DICED);
    grid_dice(&g1, &ar, &k[1], 3, 6, &cam, NULL, GRID_DICED);
    for (int j = 0; j < g0.nv; j++) {
        int a0 = j * g0.nu + g0.nu - 1, a1 = j * g1.nu;
        for (int c = 0; c < 3; c++)
            CHECK(g0.slab[GL_P][c * g0.stride + a0] == g1.slab[GL_P][c * g1.stride + a1]);
        CHECK(g0.slab[GL_u][a0] == g1.slab[GL_u][a1]);
    }
    CHECK(g0.seed != g1.seed);
    sl_arena_free(&ar);
}

/* Distance from point q to the polyline through n points of a grid row. */
/* Where the hider puts a grid's points. */
static const float *hide(const Grid *g) { return g->Phide ? g->Phide : g->slab[GL_P]; }

static float polyline_dist(const Grid *g, int row, const float q[3])
{
    float best = INFINITY;
    for (int i = 0; i + 1 < g->nu; i++) {
        float a[3], b[3], d[3], e[3];
        at(g, hide(g), row * g->nu + i, a);
        at(g, hide(g), row * g->nu + i + 1, b);
        for (int c = 0; c < 3; c++)
            d[c] = b[c] - a[c], e[c] = q[c] - a[c];
        float t = dot3(d, d) > 0 ? dot3(e, d) / dot3(d, d) : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        float r[3] = { e[0] - t * d[0], e[1] - t * d[1], e[2] - t * d[2] };
        if (len3(r) < best)
            best = len3(r);
    }
    return best;
}

/* Some boundary point of the piece is put off the surface for the hider. */
static int gl_moved(SlArena *ar, const PrimPiece *pc, const Camera *cam)
{
    int mu = 11, mv = 5;
    const GridEdges *f = grid_edges(ar, pc, cam, 1.0f, &mu, &mv);
    Grid g;
    grid_dice(&g, ar, pc, mu, mv, cam, f, GRID_DICED);
    for (int k = 0; g.Phide && k < 3 * g.stride; k++)
        if (g.Phide[k] != g.slab[GL_P][k])
            return 1;
    return 0;
}

TEST(stitched_edges_meet)
{
    /* a coarse piece above two finer ones, diced at different rates: with
     * the canonical edges, each side's boundary points lie on the other's
     * boundary polyline where the hider puts them (no T-junction crack),
     * while the shading points stay on the sphere (a point on a chord sits
     * inside it, and its rays would hit the sphere) */
    Attributes a = attr_default();
    Prim p = sphere(2.0f, -2.0f, 2.0f, 360.0f, &a);
    set_xform(&p, mat4_translate(0, 0, 6));
    Camera cam = camera(64, 64, 60.0f);
    PrimPiece top = { &p, 0.0f, 0.25f, 0.5f, 1.0f, 3 };
    PrimPiece lo[2] = { { &p, 0.0f, 0.125f, 0.0f, 0.5f, 4 }, { &p, 0.125f, 0.25f, 0.0f, 0.5f, 4 } };
    SlArena ar = { 0 };
    int nu = 3, nv = 4;
    const GridEdges *e = grid_edges(&ar, &top, &cam, 1.0f, &nu, &nv);
    CHECK(nu >= 3 && nv >= 4);
    Grid gt;
    grid_dice(&gt, &ar, &top, nu, nv, &cam, e, GRID_DICED);
    float worst = 0, worst_plain = 0, off_surface = 0;
    for (int h = 0; h < 2; h++) {
        int mu = 11, mv = 5;   /* more points than the edge has vertices */
        const GridEdges *f = grid_edges(&ar, &lo[h], &cam, 1.0f, &mu, &mv);
        Grid gl, gp;
        grid_dice(&gl, &ar, &lo[h], mu, mv, &cam, f, GRID_DICED);
        grid_dice(&gp, &ar, &lo[h], mu, mv, &cam, NULL, GRID_DICED);
        for (int i = 0; i < gl.nu; i++) {
            float q[3];
            at(&gl, gl.slab[GL_P], (gl.nv - 1) * gl.nu + i, q);
            q[2] -= 6.0f;
            float r = len3(q) - 2.0f;
            off_surface = fabsf(r) > off_surface ? fabsf(r) : off_surface;
            at(&gl, hide(&gl), (gl.nv - 1) * gl.nu + i, q);
            float d = polyline_dist(&gt, 0, q);
            if (d > worst) worst = d;
            at(&gp, gp.slab[GL_P], (gp.nv - 1) * gp.nu + i, q);
            d = polyline_dist(&gt, 0, q);
            if (d > worst_plain) worst_plain = d;
        }
        for (int i = 0; i < gt.nu; i++) {
            float q[3];
            at(&gt, hide(&gt), i, q);
            if (gt.slab[GL_u][i] < lo[h].u0 || gt.slab[GL_u][i] > lo[h].u1)
                continue;
            float d = polyline_dist(&gl, gl.nv - 1, q);
            if (d > worst) worst = d;
        }
    }
    CHECK(worst < 1e-5f);
    CHECK(worst_plain > 1e-3f);   /* without stitching the rows disagree */
    CHECK(off_surface < 1e-5f);   /* P is the sphere's, the hider's is the chord's */
    CHECK(gl_moved(&ar, &lo[0], &cam));
    sl_arena_free(&ar);
}

TEST(grid_parametric_values)
{
    Attributes a = attr_default();
    float F[4][3] = { { -1, -1, 5 }, { 1, -1, 5 }, { -1, 1, 5 }, { 1, 1, 5 } };
    Prim p = patch(F, &a);
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = { &p, 0.5f, 1.0f, 0.0f, 0.25f, 2 };
    grid_dice(&g, &ar, &pc, 4, 2, &cam, NULL, GRID_DICED);
    /* every slab aligned for the VM, by address */
    for (int q = 0; q < GL_COUNT; q++)
        if (GRID_DICED & GL_BIT(q))
            CHECK(g.slab[q] && (uintptr_t)g.slab[q] % VM_ALIGN == 0);
    CHECK(g.slab[GL_u][0] == 0.5f && g.slab[GL_u][g.nu - 1] == 1.0f);
    CHECK(g.slab[GL_v][0] == 0.0f && g.slab[GL_v][g.n - 1] == 0.25f);
    CHECK_NEAR(g.slab[GL_du][0], 0.125, 1e-7);
    CHECK_NEAR(g.slab[GL_dv][0], 0.125, 1e-7);
    CHECK_NEAR(g.slab[GL_s][1], 0.625, 1e-6);
    /* dPdu with respect to the full-range u: the patch is 2 wide */
    CHECK_NEAR(g.slab[GL_dPdu][0], 2.0, 1e-6);
    CHECK_NEAR(g.slab[GL_dPdv][g.stride + 3], 2.0, 1e-6);
    /* I = P - E with the eye at the origin */
    CHECK(g.slab[GL_I][2 * g.stride + 5] == g.slab[GL_P][2 * g.stride + 5]);
    sl_arena_free(&ar);
}

/* Dicing fills only the globals asked for (and P, I, E), with the same
 * bits as when it fills them all. */
TEST(grid_dices_what_is_needed)
{
    Attributes a = attr_default();
    float F[4][3] = { { -1, -1, 5 }, { 1, -1, 5 }, { -1, 1, 4 }, { 1, 1, 6 } };
    Prim p = patch(F, &a);
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid all, some;
    PrimPiece pc = { &p, 0.0f, 1.0f, 0.0f, 1.0f, 0 };
    grid_dice(&all, &ar, &pc, 4, 3, &cam, NULL, GRID_DICED);
    grid_dice(&some, &ar, &pc, 4, 3, &cam, NULL, GL_BIT(GL_N) | GL_BIT(GL_t) | GL_BIT(GL_Ci));
    uint32_t want = GRID_ALWAYS | GL_BIT(GL_N) | GL_BIT(GL_t);
    for (int q = 0; q < GL_COUNT; q++) {
        CHECK((some.slab[q] != NULL) == ((want & GL_BIT(q)) != 0));
        if (some.slab[q]) {
            size_t floats = (size_t)sl_kind_floats(sl_type_kind(sl_global_type(q))) * some.stride;
            CHECK(memcmp(some.slab[q], all.slab[q], floats * sizeof(float)) == 0);
        }
    }
    sl_arena_free(&ar);
}

TEST(dicing_rate_follows_shading_rate)
{
    Attributes a = attr_default();
    /* fov 90, 64x64: screen [-1,1]^2; at z = 1, x in [-0.25, 0.25] is 16 pixels */
    float F[4][3] = { { -0.25f, -0.25f, 1 }, { 0.25f, -0.25f, 1 }, { -0.25f, 0.25f, 1 },
                      { 0.25f, 0.25f, 1 } };
    Prim p = patch(F, &a);
    Camera cam = camera(64, 64, 90.0f);
    PrimPiece pc = prim_piece_whole(&p);
    int nu, nv;
    float lu, lv;
    CHECK(grid_dice_rate(&pc, &cam, 1.0f, &nu, &nv, &lu, &lv) == 1);
    CHECK_NEAR(lu, 16.0, 1e-3);
    CHECK(nu == 16 && nv == 16);
    grid_dice_rate(&pc, &cam, 4.0f, &nu, &nv, &lu, &lv);
    CHECK(nu == 8 && nv == 8);
    grid_dice_rate(&pc, &cam, 16.0f, &nu, &nv, &lu, &lv);
    CHECK(nu == 4 && nv == 4);
    grid_dice_rate(&pc, &cam, 1000.0f, &nu, &nv, &lu, &lv);
    CHECK(nu == 1 && nv == 1);
    /* twice as far: half the raster size */
    float G[4][3] = { { -0.25f, -0.25f, 2 }, { 0.25f, -0.25f, 2 }, { -0.25f, 0.25f, 2 },
                      { 0.25f, 0.25f, 2 } };
    Prim q = patch(G, &a);
    pc = prim_piece_whole(&q);
    grid_dice_rate(&pc, &cam, 1.0f, &nu, &nv, &lu, &lv);
    CHECK(nu == 8 && nv == 8);
    /* crossing the eye plane is reported */
    float H[4][3] = { { -1, -1, -1 }, { 1, -1, -1 }, { -1, -1, 3 }, { 1, -1, 3 } };
    Prim h = patch(H, &a);
    pc = prim_piece_whole(&h);
    CHECK(grid_dice_rate(&pc, &cam, 1.0f, &nu, &nv, &lu, &lv) == 0);
}

TEST(ground_plane_from_above_faces_camera)
{
    /* Camera looking straight down at the world's y = 0 plane from y = 5:
     * world (x, y, z) -> camera (x, z, 5 - y). The polygon's vertices run
     * clockwise as seen from above (RISpec's front face in a left-handed
     * space): (-1,0,-1) (-1,0,1) (1,0,1) (1,0,-1), as corners
     * (0,0)=v0 (1,0)=v1 (0,1)=v3 (1,1)=v2. */
    Attributes a = attr_default();
    a.sides = 1;
    float P[4][3] = { { -1, 0, -1 }, { -1, 0, 1 }, { 1, 0, -1 }, { 1, 0, 1 } };
    Prim p = patch(P, &a);
    Mat4 m = mat4_identity();
    m.m[1][1] = 0.0f, m.m[1][2] = -1.0f;
    m.m[2][1] = 1.0f, m.m[2][2] = 0.0f;
    m.m[3][2] = 5.0f;
    set_xform(&p, m);
    Camera cam = camera(32, 32, 60.0f);
    SlArena ar = { 0 };
    Grid g;
    PrimPiece pc = prim_piece_whole(&p);
    grid_dice(&g, &ar, &pc, 2, 2, &cam, NULL, GRID_DICED);
    for (int k = 0; k < g.n; k++) {
        float Ng[3], N[3], I[3];
        at(&g, g.slab[GL_Ng], k, Ng);
        at(&g, g.slab[GL_N], k, N);
        at(&g, g.slab[GL_I], k, I);
        CHECK(dot3(Ng, I) < 0.0f);
        CHECK(dot3(N, I) < 0.0f);
        CHECK_NEAR(g.slab[GL_P][2 * g.stride + k], 5.0, 1e-5);
    }
    /* its raster winding reads as front-facing, so Sides 1 keeps it */
    grid_project(&g, &ar, &cam);
    int S = g.stride;
    float ax = g.raster[1] - g.raster[0], ay = g.raster[S + 1] - g.raster[S];
    float bx = g.raster[g.nu] - g.raster[0], by = g.raster[S + g.nu] - g.raster[S];
    CHECK(g.facing * (ax * by - ay * bx) > 0.0f);
    sl_arena_free(&ar);
}

TEST(camera_projection)
{
    Camera c = camera(32, 24, 90.0f);
    CHECK_NEAR(c.l, -32.0 / 24.0, 1e-6);
    CHECK_NEAR(c.t, 1.0, 1e-6);
    float p[3] = { 0, 0, 5 }, r[3];
    cam_raster(&c, p, r);
    CHECK_NEAR(r[0], 16.0, 1e-4);
    CHECK_NEAR(r[1], 12.0, 1e-4);
    float q[3] = { 0, 5, 5 };   /* screen y = 1: the top row */
    cam_raster(&c, q, r);
    CHECK_NEAR(r[1], 0.0, 1e-4);
    float bmin[3] = { 10, 10, 1 }, bmax[3] = { 11, 11, 2 };
    CHECK(!cam_box_visible(&c, bmin, bmax, 0, 0, 32, 24));
    float cmin[3] = { -0.1f, -0.1f, 4 }, cmax[3] = { 0.1f, 0.1f, 6 };
    CHECK(cam_box_visible(&c, cmin, cmax, 0, 0, 32, 24));
    CHECK(!cam_box_visible(&c, cmin, cmax, 0, 0, 8, 8));
    float behind_min[3] = { -1, -1, -5 }, behind_max[3] = { 1, 1, -1 };
    CHECK(!cam_box_visible(&c, behind_min, behind_max, 0, 0, 32, 24));
}

int main(void)
{
    RUN(sphere_points_on_sphere_normals_outward);
    RUN(sphere_object_space_radius);
    RUN(sphere_partial_ranges);
    RUN(sphere_evaluation_is_the_same_in_any_order);
    RUN(sphere_bound_is_conservative);
    RUN(reverse_orientation_flips_normals);
    RUN(patch_bilinear_and_corner_order);
    RUN(patch_user_normals_interpolate);
    RUN(degenerate_triangle_patch_finite_normals);
    RUN(grid_normals_are_each_points_own);
    RUN(mat4_point_is_the_projective_formula);
    RUN(split_children_cover_parent);
    RUN(stitched_edges_meet);
    RUN(grid_parametric_values);
    RUN(grid_dices_what_is_needed);
    RUN(dicing_rate_follows_shading_rate);
    RUN(ground_plane_from_above_faces_camera);
    RUN(camera_projection);
    RUN(patch_point_alone_is_the_same);
    RUN(patch_point_is_the_scalar_sum);
    RUN(filled_slab_zeroes_its_padding);
    CHECK_EXIT();
}
