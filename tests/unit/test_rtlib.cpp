// Host checks of the runtime pieces RAYCASTR.EXE links instead of libgcc.
#include <gtest/gtest.h>
#include <random>
#include <vector>
#include "rtlib.h"

TEST(Rtlib, Udivmod64MatchesNative)
{
    std::mt19937_64 rng(1995);
    for (int i = 0; i < 20000; ++i) {
        u64 n = rng() >> (rng() % 64), d = (rng() >> (rng() % 64)) | 1;
        u64 r, q = rt::udivmod64(n, d, &r);
        ASSERT_EQ(q, n / d) << n << " / " << d;
        ASSERT_EQ(r, n % d);
    }
}

TEST(Rtlib, SignedDivisionTruncatesLikeC)
{
    const i64 v[] = {-1234567890123, 98765, -7, 7, 1, -1, (i64)1 << 62, -((i64)1 << 62) + 3};
    for (i64 a : v)
        for (i64 b : v) {
            EXPECT_EQ(rt::sdiv64(a, b), a / b) << a << " / " << b;
            EXPECT_EQ(rt::smod64(a, b), a % b) << a << " % " << b;
        }
}

TEST(Rtlib, HeapAllocatesFreesAndCoalesces)
{
    std::vector<u8> arena(4096);
    rt::Heap h;
    h.init(arena.data() + 1, 4000);               // misaligned on purpose
    u32 all = h.largest_free();
    EXPECT_GT(all, 3900u);
    void *a = h.alloc(100), *b = h.alloc(200), *c = h.alloc(300);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ((uptr)a % 4, 0u);
    EXPECT_LT((u8 *)a + 100, (u8 *)b);
    h.free(b);
    EXPECT_EQ(h.alloc(200), b);                   // first fit reuses the hole
    h.free(a);
    h.free(b);
    h.free(c);
    EXPECT_EQ(h.largest_free(), all);             // everything merged again
    EXPECT_EQ(h.alloc(all + 1), nullptr);
    EXPECT_NE(h.alloc(all), nullptr);
}
