/* test_sampling.c: the low-discrepancy sampler of vm/sampling.h. Every
 * aligned run of 2^m samples of its two dimensions holds one point in each
 * elementary interval of area 2^-m (a (0,m,2)-net), also after the random
 * digital shift; dimension 0 is the radical inverse and dimension 1 the
 * Sobol dimension of x + 1, as known from their first points. */
#include <stdint.h>
#include "check.h"
#include "../../vm/sampling.h"

/* One point of the 2^m samples from `first` in each 2^k x 2^(m-k) cell? */
static int is_net(int m, uint32_t run, uint32_t s0, uint32_t s1)
{
    int n = 1 << m;
    for (int k = 0; k <= m; k++) {
        int count[1 << 10] = {0};
        for (int j = 0; j < n; j++) {
            float x = vm_lds(0, (uint32_t)j, run, s0), y = vm_lds(1, (uint32_t)j, run, s1);
            if (!(x >= 0.0f && x < 1.0f && y >= 0.0f && y < 1.0f))
                return 0;
            int cx = (int)(x * (float)(1 << k)), cy = (int)(y * (float)(1 << (m - k)));
            count[cy * (1 << k) + cx]++;
        }
        for (int c = 0; c < n; c++)
            if (count[c] != 1)
                return 0;
    }
    return 1;
}

TEST(first_points)
{
    CHECK(vm_sobol(0, 1) == 0x80000000u && vm_sobol(0, 2) == 0x40000000u &&
          vm_sobol(0, 3) == 0xc0000000u);
    /* direction numbers 1, 3, 5, 15: v = 0.1, 0.11, 0.101, 0.1111 in binary */
    CHECK(vm_sobol(1, 1) == 0x80000000u && vm_sobol(1, 2) == 0xc0000000u &&
          vm_sobol(1, 4) == 0xa0000000u && vm_sobol(1, 8) == 0xf0000000u);
    CHECK(vm_sobol(1, 3) == (0x80000000u ^ 0xc0000000u));
}

/* Dimension 1 against its definition: the xor of m_k 2^(32-k) over the
 * set bits k of j, m_1 = 1, m_k = 2 m_{k-1} xor m_{k-1}. */
TEST(dimension_1_recurrence)
{
    uint32_t h = 12345;
    for (int t = 0; t < 2000; t++) {
        h = h * 1664525u + 1013904223u;
        uint32_t j = t < 1000 ? (uint32_t)t : h, x = 0;
        uint64_t m = 1;
        for (int k = 1; k <= 32; k++) {
            if ((j >> (k - 1)) & 1u)
                x ^= (uint32_t)(m << (32 - k));
            m = (m << 1) ^ m;
        }
        CHECK(vm_sobol(1, j) == x);
    }
}

TEST(runs_are_nets)
{
    for (int m = 1; m <= 10; m++)
        CHECK(is_net(m, 0, 0, 0));
    CHECK(is_net(6, 12345, 0x9e3779b9u, 0x7f4a7c15u));
    CHECK(is_net(8, 0xffff, 0x12345678u, 0xdeadbeefu));
}

TEST(shifts_differ)
{
    int same = 0;
    for (uint32_t j = 0; j < 64; j++)
        same += vm_lds(0, j, 7, 0x11111111u) == vm_lds(0, j, 7, 0x22222222u);
    CHECK(same < 4);
}

int main(void)
{
    RUN(first_points);
    RUN(dimension_1_recurrence);
    RUN(runs_are_nets);
    RUN(shifts_differ);
    CHECK_EXIT();
}
