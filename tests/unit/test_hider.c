/* test_hider.c: sampling, z-test, transparency, sides, filters. Grids are
 * built directly in raster space (one micropolygon each). */
#include "check.h"
#include "../../render/hider.h"

/* A one-micropolygon grid over the raster rectangle [x0,x1] x [y0,y1] at
 * depth z with colour c and opacity o (premultiplied colour). */
static Grid quad(SlArena *a, float x0, float y0, float x1, float y1, float z, const float c[3],
                 float o)
{
    Grid g;
    memset(&g, 0, sizeof g);
    g.nu = g.nv = 2;
    g.n = 4;
    g.stride = vm_pad(4);
    g.facing = 1.0f;
    int S = g.stride;
    g.raster = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    g.slab[GL_Ci] = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    g.slab[GL_Oi] = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    float xs[4] = { x0, x1, x0, x1 }, ys[4] = { y0, y0, y1, y1 };
    for (int k = 0; k < 4; k++) {
        g.raster[k] = xs[k];
        g.raster[S + k] = ys[k];
        g.raster[2 * S + k] = z;
        for (int q = 0; q < 3; q++) {
            g.slab[GL_Ci][q * S + k] = c[q];
            g.slab[GL_Oi][q * S + k] = o;
        }
    }
    return g;
}

static const float white[3] = { 1, 1, 1 }, red[3] = { 1, 0, 0 }, blue[3] = { 0, 0, 1 };
static const float green[3] = { 0, 1, 0 }, half_red[3] = { 0.5f, 0, 0 };
static const float box1[2] = { 1, 1 };

static float *px(Film *f, int x, int y) { return f->rgba + ((size_t)y * f->width + x) * 4; }

TEST(opaque_quad_coverage)
{
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 8, 8, 4, 4, 1e-4f, 1e30f);
    Grid g = quad(&a, 2.0f, 3.0f, 6.0f, 5.0f, 1.0f, white, 1.0f);
    hider_grid(&hb, &g, 2);
    Film f;
    film_init(&f, 8, 8);
    CHECK(hider_filter(&hb, &a, FILTER_BOX, box1, 0, 0, 8, 8, &f) == 0);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            int in = x >= 2 && x < 6 && y >= 3 && y < 5;
            CHECK(px(&f, x, y)[3] == (in ? 1.0f : 0.0f));
            CHECK(px(&f, x, y)[0] == (in ? 1.0f : 0.0f));
        }
    CHECK(hb.samples_hit == 4 * 2 * 16);
    film_free(&f);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(edge_alpha_is_area_fraction)
{
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 8, 8, 4, 4, 1e-4f, 1e30f);
    /* left edge at x = 2.5 (on a stratum boundary: exactly half), right
     * edge at 5.3 (about 0.3 of pixel 5) */
    Grid g = quad(&a, 2.5f, 1.0f, 5.3f, 7.0f, 1.0f, white, 1.0f);
    hider_grid(&hb, &g, 2);
    Film f;
    film_init(&f, 8, 8);
    hider_filter(&hb, &a, FILTER_BOX, box1, 0, 0, 8, 8, &f);
    CHECK(px(&f, 2, 4)[3] == 0.5f);
    CHECK_NEAR(px(&f, 5, 4)[3], 0.3, 0.13);
    CHECK(px(&f, 3, 4)[3] == 1.0f && px(&f, 6, 4)[3] == 0.0f);
    float sum = 0;
    for (int y = 0; y < 8; y++)
        sum += px(&f, 5, y)[3];
    CHECK_NEAR(sum / 6.0, 0.3, 0.06);
    film_free(&f);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(shared_edges_hit_once)
{
    /* Two transparent quads tiling [1,7] x [1,7] side by side: every
     * sample under them sees exactly one layer, also on the shared edge
     * and the triangles' diagonals. */
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 8, 8, 2, 2, 1e-4f, 1e30f);
    float o = 0.5f, c[3] = { 0.5f, 0.5f, 0.5f };
    Grid g0 = quad(&a, 1.0f, 1.0f, 4.25f, 7.0f, 1.0f, c, o);
    Grid g1 = quad(&a, 4.25f, 1.0f, 7.0f, 7.0f, 1.0f, c, o);
    hider_grid(&hb, &g0, 2);
    hider_grid(&hb, &g1, 2);
    for (int i = 0; i < 8 * 8 * 4; i++) {
        const HiderSample *s = &hb.samples[i];
        int in = s->x > 1 && s->x < 7 && s->y > 1 && s->y < 7;
        CHECK(s->count == (in ? 1 : 0));
    }
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(sample_on_shared_edge_hit_once)
{
    /* a vertical edge through a sample's exact position, and a horizontal
     * one: the sample belongs to exactly one of the two quads */
    for (int horizontal = 0; horizontal < 2; horizontal++) {
        SlArena a = { 0 };
        HiderBuf hb;
        memset(&hb, 0, sizeof hb);
        hider_begin(&hb, &a, 0, 0, 8, 8, 2, 2, 1e-4f, 1e30f);
        int si = (3 * 8 + 3) * 4 + 1;
        float ex = hb.samples[si].x, ey = hb.samples[si].y;
        float c[3] = { 0.5f, 0.5f, 0.5f };
        Grid g0 = horizontal ? quad(&a, 1, 1, 7, ey, 1, c, 0.5f) : quad(&a, 1, 1, ex, 7, 1, c, 0.5f);
        Grid g1 = horizontal ? quad(&a, 1, ey, 7, 7, 1, c, 0.5f) : quad(&a, ex, 1, 7, 7, 1, c, 0.5f);
        hider_grid(&hb, &g0, 2);
        hider_grid(&hb, &g1, 2);
        CHECK(hb.samples[si].count == 1);
        hider_free(&hb);
        sl_arena_free(&a);
    }
}

TEST(rows_end_where_their_pixels_do)
{
    /* the samples are tested eight at a time along a row's run: with one
     * to three samples a pixel, a run of a row's pixels ends inside a
     * group of eight, whose last lanes are the next row's first samples;
     * a transparent quad across every column and down to y = 3.5 gives
     * each sample above that line one layer, none two, and the others none */
    for (int xs = 1; xs <= 3; xs++) {
        SlArena a = { 0 };
        HiderBuf hb;
        memset(&hb, 0, sizeof hb);
        hider_begin(&hb, &a, 0, 0, 5, 5, xs, 1, 1e-4f, 1e30f);
        float c[3] = { 0.5f, 0.5f, 0.5f };
        Grid g = quad(&a, -0.5f, -0.5f, 5.5f, 3.5f, 1.0f, c, 0.5f);
        hider_grid(&hb, &g, 2);
        int right = 0, in = 0;
        for (int i = 0; i < 5 * 5 * xs; i++) {
            const HiderSample *sm = &hb.samples[i];
            in += sm->y < 3.5f;
            right += sm->count == (sm->y < 3.5f ? 1 : 0);
        }
        CHECK(in > 5 * 3 * xs);
        CHECK(right == 5 * 5 * xs);
        hider_free(&hb);
        sl_arena_free(&a);
    }
}

TEST(z_test_independent_of_order)
{
    for (int order = 0; order < 2; order++) {
        SlArena a = { 0 };
        HiderBuf hb;
        memset(&hb, 0, sizeof hb);
        hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1e-4f, 1e30f);
        Grid near = quad(&a, 0, 0, 4, 4, 1.0f, red, 1.0f);
        Grid far = quad(&a, 0, 0, 4, 4, 2.0f, green, 1.0f);
        hider_grid(&hb, order ? &far : &near, 2);
        hider_grid(&hb, order ? &near : &far, 2);
        Film f;
        film_init(&f, 4, 4);
        hider_filter(&hb, &a, FILTER_BOX, box1, 0, 0, 4, 4, &f);
        CHECK(px(&f, 1, 2)[0] == 1.0f && px(&f, 1, 2)[1] == 0.0f && px(&f, 1, 2)[3] == 1.0f);
        film_free(&f);
        hider_free(&hb);
        sl_arena_free(&a);
    }
}

TEST(opaque_grid_keeps_its_order_and_matte)
{
    /* an opaque micropolygon drawn into empty samples records its grid's
     * place in the scene's order (of two at one depth the earlier grid
     * wins, whichever comes first) and whether it is a Matte object's */
    for (int first = 0; first < 2; first++) {
        SlArena a = { 0 };
        HiderBuf hb;
        memset(&hb, 0, sizeof hb);
        hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1e-4f, 1e30f);
        Grid early = quad(&a, 0.5f, 0.5f, 3.5f, 3.5f, 2.0f, blue, 1.0f);
        Grid late = quad(&a, 0.5f, 0.5f, 3.5f, 3.5f, 2.0f, red, 1.0f);
        for (int k = 0; k < 2; k++) {
            int e = k == first;
            hb.order = e ? 3 : 5;
            hider_grid(&hb, e ? &early : &late, 2);
        }
        int si = (1 * 4 + 1) * 4;
        CHECK(hb.samples[si].c[2] == 1.0f && hb.samples[si].c[0] == 0.0f);
        CHECK(hb.samples[si].order == 3);
        hider_free(&hb);
        sl_arena_free(&a);
    }
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1e-4f, 1e30f);
    Grid m = quad(&a, 0.5f, 0.5f, 3.5f, 3.5f, 2.0f, red, 1.0f);
    hider_grid(&hb, &m, 2 | HIDER_MATTE);
    float rgba[4];
    hider_resolve(&hb, (1 * 4 + 1) * 4, rgba);
    CHECK(hb.samples[(1 * 4 + 1) * 4].matte == 1);
    CHECK(rgba[0] == 0.0f && rgba[3] == 0.0f);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(transparent_over_opaque_composites)
{
    for (int order = 0; order < 2; order++) {
        SlArena a = { 0 };
        HiderBuf hb;
        memset(&hb, 0, sizeof hb);
        hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1e-4f, 1e30f);
        Grid front = quad(&a, 0, 0, 4, 4, 1.0f, half_red, 0.5f);
        Grid back = quad(&a, 0, 0, 4, 4, 3.0f, blue, 1.0f);
        Grid hidden = quad(&a, 0, 0, 4, 4, 5.0f, green, 0.5f);
        hider_grid(&hb, order ? &back : &front, 2);
        hider_grid(&hb, &hidden, 2);
        hider_grid(&hb, order ? &front : &back, 2);
        Film f;
        film_init(&f, 4, 4);
        hider_filter(&hb, &a, FILTER_BOX, box1, 0, 0, 4, 4, &f);
        float *p = px(&f, 2, 1);
        CHECK_NEAR(p[0], 0.5, 1e-6);
        CHECK_NEAR(p[1], 0.0, 1e-6);
        CHECK_NEAR(p[2], 0.5, 1e-6);
        CHECK_NEAR(p[3], 1.0, 1e-6);
        film_free(&f);
        hider_free(&hb);
        sl_arena_free(&a);
    }
}

TEST(transparent_alone_gives_partial_alpha)
{
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 2, 2, 1, 1, 1e-4f, 1e30f);
    float c[3] = { 0.1f, 0.1f, 0.1f }, o[3] = { 0.1f, 0.1f, 0.1f };
    /* more layers than a sample's list holds: the farthest get merged */
    for (int i = 0; i < 40; i++)
        hider_add(&hb, 0, 1.0f + (float)((i * 7) % 40), c, o);
    CHECK(hb.samples[0].count <= HIDER_MAX_FRAGS);
    CHECK(hb.frags.len <= HIDER_MAX_FRAGS + 1);   /* merged ones are reused */
    float rgba[4];
    hider_resolve(&hb, 0, rgba);
    CHECK_NEAR(rgba[3], 1.0 - pow(0.9, 40), 1e-5);
    CHECK_NEAR(rgba[0], 1.0 - pow(0.9, 40), 1e-5);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(opaque_alone_resolves_to_its_colour)
{
    /* one opaque fragment: its colour (a -0 channel as +0) and alpha 1;
     * a matte one: 0 and alpha 0; none: 0 */
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 3, 1, 1, 1, 1e-4f, 1e30f);
    float c[3] = { 0.3f, -0.0f, 0.7f }, one[3] = { 1, 1, 1 };
    hider_add(&hb, 0, 2.0f, c, one);
    hider_add_matte(&hb, 1, 2.0f, c, one, 1);
    float rgba[3][4];
    for (int i = 0; i < 3; i++)
        hider_resolve(&hb, i, rgba[i]);
    CHECK(rgba[0][0] == 0.3f && rgba[0][2] == 0.7f && rgba[0][3] == 1.0f);
    CHECK(rgba[0][1] == 0.0f && !signbit(rgba[0][1]));
    CHECK(rgba[1][0] == 0.0f && rgba[1][1] == 0.0f && rgba[1][2] == 0.0f && rgba[1][3] == 0.0f);
    CHECK(rgba[2][0] == 0.0f && rgba[2][3] == 0.0f);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(dropped_fragments_are_reused)
{
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 1, 1, 1, 1, 1e-4f, 1e30f);
    float c[3] = { 0.1f, 0.1f, 0.1f }, o[3] = { 0.5f, 0.5f, 0.5f }, one[3] = { 1, 1, 1 };
    for (int i = 0; i < 10; i++)
        hider_add(&hb, 0, 5.0f + (float)i, c, o);
    hider_add(&hb, 0, 1.0f, blue, one);          /* hides all ten */
    CHECK(hb.samples[0].count == 0);
    hider_add(&hb, 0, 0.5f, half_red, o);
    CHECK(hb.frags.len == 10);
    float rgba[4];
    hider_resolve(&hb, 0, rgba);
    CHECK_NEAR(rgba[0], 0.5, 1e-6);
    CHECK_NEAR(rgba[2], 0.5, 1e-6);
    CHECK_NEAR(rgba[3], 1.0, 1e-6);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(sides_one_culls_back_faces)
{
    for (int sides = 1; sides <= 2; sides++)
        for (int facing = -1; facing <= 1; facing += 2) {
            SlArena a = { 0 };
            HiderBuf hb;
            memset(&hb, 0, sizeof hb);
            hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1e-4f, 1e30f);
            Grid g = quad(&a, 0, 0, 4, 4, 1.0f, red, 1.0f);
            g.facing = (float)facing;
            hider_grid(&hb, &g, sides);
            int expect_hit = sides == 2 || facing > 0;
            CHECK((hb.samples_hit > 0) == expect_hit);
            hider_free(&hb);
            sl_arena_free(&a);
        }
}

TEST(near_and_far_clipping)
{
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, 0, 0, 4, 4, 2, 2, 1.0f, 10.0f);
    Grid before = quad(&a, 0, 0, 4, 4, 0.5f, red, 1.0f);
    Grid beyond = quad(&a, 0, 0, 4, 4, 11.0f, red, 1.0f);
    hider_grid(&hb, &before, 2);
    hider_grid(&hb, &beyond, 2);
    CHECK(hb.samples_hit == 0);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(samples_deterministic_and_stratified)
{
    float x, y, x2, y2;
    int distinct = 1;
    for (int k = 0; k < 16; k++) {
        hider_sample_pos(5, -3, k, 4, 4, &x, &y);
        hider_sample_pos(5, -3, k, 4, 4, &x2, &y2);
        CHECK(x == x2 && y == y2);
        int i = k % 4, j = k / 4;
        CHECK(x > 5 + i / 4.0f && x < 5 + (i + 1) / 4.0f);
        CHECK(y > -3 + j / 4.0f && y < -3 + (j + 1) / 4.0f);
        hider_sample_pos(6, -3, k, 4, 4, &x2, &y2);
        if (x2 - 1.0f == x && y2 == y)
            distinct = 0;
    }
    CHECK(distinct);
    /* the buffer's samples are the positions of their pixels, wherever the
     * buffer starts */
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, -2, 3, 4, 4, 2, 2, 1e-4f, 1e30f);
    hider_sample_pos(-1, 5, 3, 2, 2, &x, &y);
    const HiderSample *s = &hb.samples[((5 - 3) * 4 + (-1 + 2)) * 4 + 3];
    CHECK(s->x == x && s->y == y);
    hider_free(&hb);
    sl_arena_free(&a);
}

TEST(buffer_samples_are_sample_pos)
{
    /* hider_begin places four samples at a time; each is where
     * hider_sample_pos puts it, bit for bit, for strata that are powers of
     * two and not, a count that is not a multiple of four, and a buffer
     * across the origin and far from it */
    static const int strata[][2] = { { 1, 1 }, { 2, 2 }, { 3, 3 }, { 4, 1 }, { 3, 2 }, { 5, 4 } };
    static const int origin[][2] = { { -3, -2 }, { 40000, 123 } };
    int same = 0, n = 0;
    for (int q = 0; q < 6; q++)
        for (int o = 0; o < 2; o++) {
            SlArena a = { 0 };
            HiderBuf hb;
            memset(&hb, 0, sizeof hb);
            int xs = strata[q][0], ys = strata[q][1], x0 = origin[o][0], y0 = origin[o][1];
            hider_begin(&hb, &a, x0, y0, 5, 4, xs, ys, 1e-4f, 1e30f);
            for (int py = 0; py < 4; py++)
                for (int px = 0; px < 5; px++)
                    for (int k = 0; k < xs * ys; k++, n++) {
                        float x, y;
                        hider_sample_pos(x0 + px, y0 + py, k, xs, ys, &x, &y);
                        int i = (py * 5 + px) * xs * ys + k;
                        const HiderSample *sm = &hb.samples[i];
                        same += memcmp(&sm->x, &x, sizeof x) == 0 &&
                                memcmp(&sm->y, &y, sizeof y) == 0 && hb.sx[i] == x &&
                                hb.sy[i] == y && sm->z == INFINITY && sm->head < 0;
                    }
            hider_free(&hb);
            sl_arena_free(&a);
        }
    CHECK(n == 2 * 20 * (1 + 4 + 9 + 4 + 6 + 20));
    CHECK(same == n);
}

TEST(samples_lie_inside_their_pixel)
{
    /* far from the origin px + jitter can round onto the pixel's edge,
     * where the filter's open reach counts it for no pixel; every sample
     * must lie strictly inside its own pixel */
    int outside = 0;
    for (int py = 0; py < 64; py++)
        for (int px = 0; px < 4096; px++) {
            float x, y;
            hider_sample_pos(px, py * 61, 0, 1, 1, &x, &y);
            outside += !(x > (float)px && x < (float)px + 1.0f);
            outside += !(y > (float)(py * 61) && y < (float)(py * 61) + 1.0f);
            hider_sample_pos(px, py * 61, 3, 2, 2, &x, &y);
            outside += !(x > (float)px && x < (float)px + 1.0f);
        }
    CHECK(outside == 0);
}

TEST(hash_split_is_the_same_hash)
{
    /* the hider hashes a pixel's (x, y) once for all its samples */
    int same = 1, spread = 0;
    for (uint32_t a = 0; a < 40; a++)
        for (uint32_t c = 0; c < 20; c++) {
            uint32_t b = a * 7u + 3u, h = grid_hash(a, b, c);
            same &= h == grid_hash_c(grid_hash_ab(a, b), c);
            spread += h != grid_hash(a, b, c + 1u);
        }
    CHECK(same);
    CHECK(spread == 40 * 20);
}

TEST(filter_weights)
{
    CHECK(filter_weight(FILTER_BOX, 1, 1, 0.49f, -0.49f) == 1.0f);
    CHECK(filter_weight(FILTER_BOX, 1, 1, 0.5f, 0.0f) == 0.0f);
    CHECK_NEAR(filter_weight(FILTER_GAUSSIAN, 2, 2, 0, 0), 1.0, 1e-7);
    CHECK_NEAR(filter_weight(FILTER_GAUSSIAN, 2, 2, 0.5f, 0), exp(-0.5), 1e-6);
    CHECK(filter_weight(FILTER_GAUSSIAN, 2, 2, 1.0f, 0) == 0.0f);
    CHECK_NEAR(filter_weight(FILTER_TRIANGLE, 2, 2, 0.5f, 0.5f), 0.25, 1e-7);
    CHECK_NEAR(filter_weight(FILTER_CATMULLROM, 4, 4, 0, 0), 1.0, 1e-7);
    CHECK(filter_weight(FILTER_CATMULLROM, 4, 4, 1.5f, 0) < 0.0f);
    CHECK_NEAR(filter_weight(FILTER_CATMULLROM, 4, 4, 1.0f, 0), 0.0, 1e-6);
    float w2[2] = { 2, 2 }, w4[2] = { 4, 3 };
    CHECK(filter_margin(box1) == 1 && filter_margin(w2) == 1 && filter_margin(w4) == 2);
}

TEST(filter_nonneg_column_holds)
{
    /* hider_filter skips the pixels that see only empty samples for the
     * filters the list calls nonneg: none of their weights may be below 0 */
    int negative_seen = 0;
    for (int f = 0; f < FILTER_COUNT; f++) {
        float lo = 0.0f;
        for (int j = -40; j <= 40; j++)
            for (int i = -40; i <= 40; i++) {
                float w = filter_weight((FilterType)f, 4, 3, 0.05f * (float)i, 0.04f * (float)j);
                lo = w < lo ? w : lo;
            }
        if (filter_nonneg((FilterType)f))
            CHECK(lo == 0.0f);
        negative_seen |= lo < 0.0f;
    }
    CHECK(negative_seen);
    CHECK(filter_nonneg(FILTER_GAUSSIAN) && !filter_nonneg(FILTER_CATMULLROM));
}

TEST(gaussian_filter_normalises)
{
    /* a uniformly covered buffer filters to exactly its colour, through
     * interpolation across a big, skewed micropolygon */
    SlArena a = { 0 };
    HiderBuf hb;
    memset(&hb, 0, sizeof hb);
    hider_begin(&hb, &a, -1, -1, 6, 6, 3, 3, 1e-4f, 1e30f);
    Grid g = quad(&a, -2, -2, 7, 7, 1.0f, white, 1.0f);
    g.raster[3] = 7.3f;
    g.raster[g.stride + 2] = 7.7f;
    hider_grid(&hb, &g, 2);
    Film f;
    film_init(&f, 4, 4);
    float w2[2] = { 2, 2 };
    hider_filter(&hb, &a, FILTER_GAUSSIAN, w2, 0, 0, 4, 4, &f);
    for (int i = 0; i < 16 * 4; i++)
        CHECK(f.rgba[i] == 1.0f);   /* exactly: a flat value stays flat */
    film_free(&f);
    hider_free(&hb);
    sl_arena_free(&a);
}

/* An n x n lattice of points over [x0, x0 + span]^2 (raster), warped so its
 * micropolygons are skewed and some fold, with depth and colour varying. */
static Grid lattice(SlArena *a, int n, float x0, float span)
{
    Grid g;
    memset(&g, 0, sizeof g);
    g.nu = g.nv = n;
    g.n = n * n;
    g.stride = vm_pad(g.n);
    g.facing = 1.0f;
    int S = g.stride;
    g.raster = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    g.slab[GL_Ci] = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    g.slab[GL_Oi] = sl_arena_alloc_aligned(a, (size_t)S * 3 * sizeof(float), VM_ALIGN);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int k = j * n + i;
            float u = (float)i / (float)(n - 1), v = (float)j / (float)(n - 1);
            g.raster[k] = x0 + span * (u + 0.07f * sinf(9.0f * v + 3.0f * u));
            g.raster[S + k] = x0 + span * (v + 0.09f * cosf(7.0f * u - 2.0f * v));
            g.raster[2 * S + k] = 1.0f + u + 0.5f * v;
            for (int q = 0; q < 3; q++) {
                g.slab[GL_Ci][q * S + k] = 0.25f * (float)q + u * v;
                g.slab[GL_Oi][q * S + k] = 1.0f;
            }
        }
    return g;
}

TEST(buckets_hit_as_one_buffer)
{
    /* one grid across a 12 x 12 buffer from (-2, -2) and across the nine
     * 4 x 4 buffers tiling it: every sample of a small buffer gets what
     * the same sample of the large one got (sample positions depend only
     * on the pixel), so no micropolygon is lost at a buffer's edges */
    SlArena a = { 0 };
    Grid g = lattice(&a, 13, -4.0f, 16.0f);
    HiderBuf big;
    memset(&big, 0, sizeof big);
    hider_begin(&big, &a, -2, -2, 12, 12, 2, 2, 1e-4f, 1e30f);
    hider_grid(&big, &g, 2);
    int hit = 0, differ = 0;
    for (int by = 0; by < 3; by++)
        for (int bx = 0; bx < 3; bx++) {
            HiderBuf hb;
            memset(&hb, 0, sizeof hb);
            hider_begin(&hb, &a, -2 + 4 * bx, -2 + 4 * by, 4, 4, 2, 2, 1e-4f, 1e30f);
            hider_grid(&hb, &g, 2);
            for (int y = 0; y < 4; y++)
                for (int x = 0; x < 4; x++)
                    for (int k = 0; k < 4; k++) {
                        const HiderSample *s = &hb.samples[(y * 4 + x) * 4 + k];
                        const HiderSample *t =
                            &big.samples[((4 * by + y) * 12 + 4 * bx + x) * 4 + k];
                        hit += s->z < INFINITY;
                        differ += memcmp(&s->z, &t->z, sizeof s->z) != 0 ||
                                  memcmp(s->c, t->c, sizeof s->c) != 0;
                    }
            hider_free(&hb);
        }
    CHECK(hit > 12 * 12 * 4 / 2);
    CHECK(differ == 0);
    hider_free(&big);
    sl_arena_free(&a);
}

int main(void)
{
    RUN(opaque_quad_coverage);
    RUN(edge_alpha_is_area_fraction);
    RUN(shared_edges_hit_once);
    RUN(sample_on_shared_edge_hit_once);
    RUN(rows_end_where_their_pixels_do);
    RUN(z_test_independent_of_order);
    RUN(opaque_grid_keeps_its_order_and_matte);
    RUN(transparent_over_opaque_composites);
    RUN(transparent_alone_gives_partial_alpha);
    RUN(dropped_fragments_are_reused);
    RUN(sides_one_culls_back_faces);
    RUN(near_and_far_clipping);
    RUN(samples_deterministic_and_stratified);
    RUN(samples_lie_inside_their_pixel);
    RUN(buffer_samples_are_sample_pos);
    RUN(hash_split_is_the_same_hash);
    RUN(filter_weights);
    RUN(filter_nonneg_column_holds);
    RUN(gaussian_filter_normalises);
    RUN(opaque_alone_resolves_to_its_colour);
    RUN(buckets_hit_as_one_buffer);
    CHECK_EXIT();
}
