/* test_frames.c: the --frames and --tile arguments, the tile grid (every
 * pixel in exactly one tile for any count, edges on buckets when there are
 * enough, too many tiles refused), image names with the frame number and
 * the tile, and the description of missing frames. */
#include <stdlib.h>
#include "check.h"
#include "../../render/frames.h"

TEST(range_parse)
{
    char err[256];
    int a = 0, b = 0;
    CHECK(frames_parse_range("10-20", &a, &b, err, sizeof err) == 0 && a == 10 && b == 20);
    CHECK(frames_parse_range("7", &a, &b, err, sizeof err) == 0 && a == 7 && b == 7);
    CHECK(frames_parse_range("-3--1", &a, &b, err, sizeof err) == 0 && a == -3 && b == -1);
    CHECK(frames_parse_range("20-10", &a, &b, err, sizeof err) < 0);
    CHECK(strstr(err, "'--frames 20-10'") != NULL);
    CHECK(frames_parse_range("1-", &a, &b, err, sizeof err) < 0);
    CHECK(frames_parse_range("x", &a, &b, err, sizeof err) < 0);
    CHECK(frames_parse_range("1-2x", &a, &b, err, sizeof err) < 0);
    CHECK(frames_parse_range("", &a, &b, err, sizeof err) < 0);
}

TEST(tile_parse)
{
    char err[256];
    int i = 0, n = 0;
    CHECK(frames_parse_tile("3/4", &i, &n, err, sizeof err) == 0 && i == 3 && n == 4);
    CHECK(frames_parse_tile("1/1", &i, &n, err, sizeof err) == 0 && i == 1 && n == 1);
    CHECK(frames_parse_tile("0/4", &i, &n, err, sizeof err) < 0);
    CHECK(frames_parse_tile("5/4", &i, &n, err, sizeof err) < 0);
    CHECK(frames_parse_tile("4", &i, &n, err, sizeof err) < 0);
    CHECK(frames_parse_tile("1/4/2", &i, &n, err, sizeof err) < 0);
    CHECK(strstr(err, "'--tile 1/4/2'") != NULL);
}

/* Every pixel of area in exactly one of count tiles. */
static int covers_once(const int area[4], int bucket, int count)
{
    int w = area[2] - area[0] + 1, h = area[3] - area[1] + 1;
    int *hit = calloc((size_t)w * (size_t)h, sizeof *hit);
    int ok = 1;
    for (int t = 1; t <= count && ok; t++) {
        int r[4];
        if (frames_tile_rect(area, bucket, t, count, r) < 0 || r[0] > r[2] || r[1] > r[3])
            ok = 0;
        for (int y = r[1]; ok && y <= r[3]; y++)
            for (int x = r[0]; x <= r[2]; x++) {
                if (x < area[0] || x > area[2] || y < area[1] || y > area[3]) {
                    ok = 0;
                    break;
                }
                hit[(size_t)(y - area[1]) * (size_t)w + (size_t)(x - area[0])]++;
            }
    }
    for (size_t i = 0; ok && i < (size_t)w * (size_t)h; i++)
        ok = hit[i] == 1;
    free(hit);
    return ok;
}

TEST(tile_grid_covers)
{
    const int areas[][4] = {{0, 0, 1279, 959}, {0, 0, 63, 47}, {13, 7, 50, 40}, {0, 0, 4, 0}};
    for (size_t a = 0; a < sizeof areas / sizeof areas[0]; a++)
        for (int n = 1; n <= 12; n++) {
            int w = areas[a][2] - areas[a][0] + 1, h = areas[a][3] - areas[a][1] + 1;
            if (n > w * h)
                continue;
            int r[4];
            if (frames_tile_rect(areas[a], 32, 1, n, r) < 0)
                continue;     /* no grid of n fits (a prime beyond both sides) */
            CHECK(covers_once(areas[a], 32, n));
            CHECK(covers_once(areas[a], 1, n));
        }
    int r[4];
    const int one_row[4] = {0, 0, 4, 0};
    CHECK(frames_tile_rect(one_row, 32, 1, 6, r) < 0);
    CHECK(frames_tile_rect(one_row, 32, 5, 5, r) == 0 && r[0] == 4 && r[2] == 4);
}

TEST(tile_grid_buckets)
{
    /* 1280x960 in 4: 2 x 2 of 640 x 480, on the 32-pixel buckets */
    const int area[4] = {0, 0, 1279, 959};
    int r[4];
    CHECK(frames_tile_rect(area, 32, 1, 4, r) == 0 && r[0] == 0 && r[1] == 0 && r[2] == 639 &&
          r[3] == 479);
    CHECK(frames_tile_rect(area, 32, 4, 4, r) == 0 && r[0] == 640 && r[1] == 480 &&
          r[2] == 1279 && r[3] == 959);
    /* 3 tiles: three columns (the most square), each edge on a bucket edge */
    for (int t = 1; t <= 3; t++) {
        CHECK(frames_tile_rect(area, 32, t, 3, r) == 0 && r[1] == 0 && r[3] == 959);
        CHECK(r[0] % 32 == 0 && (r[2] + 1) % 32 == 0);
    }
    /* a crop window off the bucket grid: inner edges still on it */
    const int crop[4] = {10, 5, 200, 100};
    CHECK(frames_tile_rect(crop, 32, 1, 2, r) == 0 && r[0] == 10 && (r[2] + 1) % 32 == 0);
    /* fewer buckets than rows: pixels shared evenly; a tie of shapes cuts rows */
    const int small[4] = {0, 0, 9, 9};
    CHECK(frames_tile_rect(small, 32, 1, 2, r) == 0 && r[2] == 9 && r[3] == 4);
}

TEST(image_names)
{
    char out[64];
    CHECK(frames_image_name("beauty.%04d.exr", 7, 0, 0, out, sizeof out) == 0);
    CHECK_STR(out, "beauty.0007.exr");
    CHECK(frames_image_name("b.%d.%4d.png", 12, 0, 0, out, sizeof out) == 0);
    CHECK_STR(out, "b.12.  12.png");
    CHECK(frames_image_name("100%%.%s.tif", 3, 0, 0, out, sizeof out) == 0);
    CHECK_STR(out, "100%.%s.tif");
    CHECK(frames_image_name("beauty.%04d.exr", 7, 2, 4, out, sizeof out) == 0);
    CHECK_STR(out, "beauty.0007.tile2of4.exr");
    CHECK(frames_image_name("dir.v2/noext", 1, 3, 3, out, sizeof out) == 0);
    CHECK_STR(out, "dir.v2/noext.tile3of3");
    CHECK(frames_image_name(".hidden", 1, 1, 2, out, sizeof out) == 0);
    CHECK_STR(out, ".hidden.tile1of2");
    CHECK(frames_image_name("x.%0999999999d", 1, 0, 0, out, sizeof out) == 0);
    CHECK_STR(out, "x.%0999999999d");
    CHECK(frames_image_name("a-long-name.%08d.exr", 1, 10, 10, out, 24) < 0);
    CHECK(frames_tile_name("f.%04d.exr", 1, 2, out, sizeof out) == 0);
    CHECK_STR(out, "f.%04d.tile1of2.exr");
}

TEST(describe_missing)
{
    char out[128];
    const int have[] = {3, 1, 2, 7, 2};
    frames_describe(have, 5, out, sizeof out);
    CHECK_STR(out, "1-3, 7");
    CHECK(frames_missing(have, 5, 1, 3, out, sizeof out) == 0);
    CHECK(frames_missing(have, 5, 0, 9, out, sizeof out) == 6);
    CHECK_STR(out, "0, 4-6, 8-9");
    CHECK(frames_missing(have, 5, 10, 20, out, sizeof out) == 11);
    CHECK_STR(out, "10-20");
    CHECK(frames_missing(NULL, 0, 5, 5, out, sizeof out) == 1);
    CHECK_STR(out, "5");
    CHECK(frames_missing(have, 5, -2147483647, 2147483647, out, sizeof out) ==
          4294967295LL - 4);
}

int main(void)
{
    RUN(range_parse);
    RUN(tile_parse);
    RUN(tile_grid_covers);
    RUN(tile_grid_buckets);
    RUN(image_names);
    RUN(describe_missing);
    CHECK_EXIT();
}
