// Table values against <cmath>: every entry within one unit in the last
// place of its fixed-point format.
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <memory>
#include "render/tables.h"

namespace {
double rad(int a) { return a * M_PI / 720.0; }

struct Trig : ::testing::Test {
    std::unique_ptr<TrigTables> t = std::make_unique<TrigTables>();
    void SetUp() override { build_trig(t.get()); }
};
} // namespace

TEST_F(Trig, SineCosineAre2_30WithinOneUlp)
{
    for (int a = 0; a < ANGLES; ++a) {
        ASSERT_NEAR(t->sine[a], std::sin(rad(a)) * (1 << 30), 1.0) << a;
        ASSERT_NEAR(t->cosine[a], std::cos(rad(a)) * (1 << 30), 1.0) << a;
    }
    EXPECT_EQ(t->sine[0], 0);
    EXPECT_EQ(t->sine[ANGLE_90], 1 << 30);
    EXPECT_EQ(t->cosine[ANGLE_180], -(1 << 30));
}

TEST_F(Trig, StepAndReciprocalTablesAre16_16WithinOneUlp)
{
    for (int a = 0; a < ANGLES; ++a) {
        double s = std::sin(rad(a)), c = std::cos(rad(a));
        if (a % ANGLE_180 != ANGLE_90) {
            ASSERT_NEAR(t->xstep_y[a], 64 * s / std::fabs(c) * 65536, 1.0) << a;
            ASSERT_NEAR(t->sec_abs[a], 1 / std::fabs(c) * 65536, 1.0) << a;
        } else {
            EXPECT_EQ(t->xstep_y[a], 0);
            EXPECT_EQ(t->sec_abs[a], 0);
        }
        if (a % ANGLE_180 != 0) {
            ASSERT_NEAR(t->ystep_x[a], 64 * c / std::fabs(s) * 65536, 1.0) << a;
            ASSERT_NEAR(t->csc_abs[a], 1 / std::fabs(s) * 65536, 1.0) << a;
        }
    }
}

TEST_F(Trig, ViewCosineCoversTheFieldOfView)
{
    for (int i = 0; i < VIEW_W; ++i) ASSERT_NEAR(t->view_cos[i], std::cos(rad(i - VIEW_W / 2)) * (1 << 30), 1.0) << i;
    EXPECT_EQ(t->view_cos[VIEW_W / 2], 1 << 30);
}

// asm/cast.asm casts in runs of one open octant and tests cast_ray's
// steep/shallow choice (csc && csc < sec) once a run: it must not change
// inside an octant.  The rounded tables keep 1/|sin| and 1/|cos| in order
// there; 45 degrees is a run of its own.
TEST_F(Trig, SteepOrShallowIsTheSameAcrossEachOpenOctant)
{
    const i32 OCTANT = ANGLE_90 / 2;
    for (i32 o = 0; o < 8; ++o) {
        auto steep = [&](i32 a) { return t->csc_abs[a] && t->csc_abs[a] < t->sec_abs[a]; };
        bool first = steep(o * OCTANT + 1);
        EXPECT_EQ(first, o % 4 == 1 || o % 4 == 2) << "octant " << o; // 45..135 degrees and 225..315: steep
        for (i32 a = o * OCTANT + 1; a < (o + 1) * OCTANT; ++a) EXPECT_EQ(steep(a), first) << "angle " << a;
    }
}

TEST(Heights, HeightIsScaleOverDistanceAndScaleNeverOverrunsATexture)
{
    HeightTables h;
    for (int hs : {HEIGHT_SCALE_MIN, HEIGHT_SCALE_DEFAULT, HEIGHT_SCALE_MAX, 1, 9, 10, 10239, 10241, 65535}) {
        build_heights(&h, hs);
        for (int d = 0; d <= MAX_DISTANCE; ++d)
            ASSERT_EQ(h.height[d], std::min(hs / std::max(d, MIN_DISTANCE), MAX_HEIGHT)) << hs << " " << d;
        for (int rows = 1; rows <= MAX_HEIGHT; ++rows) {
            ASSERT_LT((int64_t)h.scale[rows] * (rows - 1), 64 << 16) << rows; // last texel < 64
            ASSERT_NEAR(h.scale[rows], 64.0 * 65536 / rows, 1.0) << rows;
        }
        EXPECT_EQ(h.scale[0], 0);
    }
}

// build_trig folds the octants (one Taylor sum and four divisions per 1/4
// degree of 0..45); it must give the per-angle reference's bits exactly.
TEST(TrigBuild, EqualsThePerAngleReferenceBitForBit)
{
    auto fast = std::make_unique<TrigTables>(), ref = std::make_unique<TrigTables>();
    memset(fast.get(), 0x5A, sizeof(TrigTables)); // every byte must be written
    memset(ref.get(), 0, sizeof(TrigTables));
    build_trig(fast.get());
    build_trig_reference(ref.get());
    for (int a = 0; a < ANGLES; ++a) {
        ASSERT_EQ(fast->sine[a], ref->sine[a]) << a;
        ASSERT_EQ(fast->cosine[a], ref->cosine[a]) << a;
        ASSERT_EQ(fast->xstep_y[a], ref->xstep_y[a]) << a;
        ASSERT_EQ(fast->ystep_x[a], ref->ystep_x[a]) << a;
        ASSERT_EQ(fast->sec_abs[a], ref->sec_abs[a]) << a;
        ASSERT_EQ(fast->csc_abs[a], ref->csc_abs[a]) << a;
    }
    EXPECT_EQ(memcmp(fast.get(), ref.get(), sizeof(TrigTables)), 0);
}
