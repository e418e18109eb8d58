// The precision variants (src/variants/variants.h) on the hard cases of
// tools/accuracy/hard_cases.h: every variant hits where the exact ray hits,
// with the right style (or the other one of a tie at a grid corner), a
// distance within 1 % or 1.5 units before the clamps, the exact texture
// column on the exact ray's wall, and no intermediate outside 32 bits
// (checked.h counts them).  Also: View conventions shared
// with gen_view, and /P: parsing.
#include <gtest/gtest.h>
#include <sstream>
#include "accuracy.h"
#include "hard_cases.h"
#include "game/options.h"

namespace {

using namespace acc;

struct Worlds {
    World w[2];
    Worlds()
    {
        make_pillars(&w[0]);
        make_open(&w[1]);
    }
};
const Worlds &worlds()
{
    static Worlds *ws = new Worlds;
    return *ws;
}
const HeightTables &heights()
{
    static HeightTables *h = [] {
        auto *t = new HeightTables;
        build_heights(t, HEIGHT_SCALE_DEFAULT);
        return t;
    }();
    return *h;
}

// Column i's texture column, where it hits the exact ray's wall (style and
// axis): the exact hit's, not modulo 64 (accuracy.h: column_error, and
// within the variant's slack as the scene suite allows it).
bool texcol_exact(Precision p, const World &w, int x, int y, int a, int i, const Slice &s, i32 raw)
{
    double th = intended(p, w, a, i);
    Exact e = exact(w, x, y, th);
    if (!e.style || s.style != e.style || (s.side == 1) != !e.x_wall) return true;
    Tolerance tol = tolerance(p);
    tol.rel = tol.units = 1e9; // the distance is checked on its own above
    bool tie;
    double pov_rad = a * M_PI / 720.0;
    return column_error(tol, w, s, raw, e, th, pov_rad, tol.edge, &tie).empty() ||
        (tol.slack > 0 && within_slack(tol, w, x, y, s, raw, th, e, pov_rad));
}

// Failures of one variant on one POV, as text (empty: all good).
std::string check_pov(Precision p, const World &w, int x, int y, int a)
{
    View v;
    i32 raw[VIEW_W];
    u32 before = range_violations;
    run(p, w, x, y, a, &v, raw);
    std::ostringstream out;
    if (range_violations != before) out << " [" << range_violations - before << " intermediates beyond 32 bits]";
    for (int i = 0; i < VIEW_W; ++i) {
        ColumnCheck c = check_column(p, w, x, y, a, i, v, raw, heights());
        if (c.see_through) out << " col " << i << ": see-through (exact " << c.exact_perp << ")";
        else if (!c.style_ok) out << " col " << i << ": style " << (int)v.slice[i].style;
        else if (c.exact_hit && c.dist_err > std::max(1.5, 0.01 * c.exact_perp))
            out << " col " << i << ": distance " << c.raw << " vs exact " << c.exact_perp;
        else if (!texcol_exact(p, w, x, y, a, i, v.slice[i], raw[i]))
            out << " col " << i << ": texcol " << (int)v.slice[i].texcol;
        if (!c.exact_hit && c.variant_hit) out << " col " << i << ": hit where the exact ray hits nothing";
        if (v.slice[i].distance < MIN_DISTANCE || v.slice[i].distance >= MAX_DISTANCE)
            out << " col " << i << ": unclamped";
        if (v.slice[i].texcol >= TEX) out << " col " << i << ": texcol";
    }
    return out.str();
}

class Hard : public ::testing::TestWithParam<Precision> {};

// How many hard cases tools/accuracy/hard_cases.h lists: a count guard, so
// a list that comes out empty or short fails the loops over it.
constexpr size_t HARD_CASES = 398;

TEST_P(Hard, EveryHardCaseIsStable)
{
    Precision p = GetParam();
    int bad = 0;
    size_t checked = 0;
    for (const HardCase &hc : hard_cases()) {
        ++checked;
        const World &w = worlds().w[hc.world];
        ASSERT_TRUE(w.open(hc.x, hc.y) || hc.x == 0 || hc.y == 0) << hc.what;
        std::string f = check_pov(p, w, hc.x, hc.y, hc.angle);
        if (!f.empty()) {
            ++bad;
            ADD_FAILURE() << PRECISION_NAMES[(int)p] << " " << w.name << " " << hc.x << "," << hc.y << " angle "
                          << hc.angle << " (" << hc.what << "):" << f.substr(0, 600);
        }
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(checked, HARD_CASES);
}

// The seed variant is gen_view itself.
TEST(Variants, SeedIsGenView)
{
    const World &w = worlds().w[0];
    size_t checked = 0;
    for (const HardCase &hc : hard_cases()) {
        ++checked;
        View a, b;
        i32 raw[VIEW_W];
        gen_view(w.walls.get(), w.trig.get(), hc.x, hc.y, hc.angle, &a);
        gen_view_seed(w.walls.get(), w.trig.get(), hc.x, hc.y, hc.angle, &b, raw);
        ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a));
    }
    EXPECT_EQ(checked, HARD_CASES);
}

// Slice.angle: the nearest quarter degree of the variant's ray.
TEST(Variants, ColumnAngleIsTheNearestQuarterDegree)
{
    const World &w = worlds().w[1];
    for (Precision p : {Precision::FINE, Precision::DDA, Precision::FLOAT})
        for (int pov : {0, 1, 719, 1439}) {
            View v;
            run(p, w, 2048, 2048, pov, &v, nullptr);
            for (int i = 0; i < VIEW_W; ++i) {
                double q = intended(p, w, pov, i) * 720.0 / M_PI;
                double d = std::fmod(v.slice[i].angle - q + 2 * ANGLES + 0.0, (double)ANGLES);
                d = std::min(d, ANGLES - d);
                ASSERT_LE(d, 0.5 + 1e-9) << PRECISION_NAMES[(int)p] << " pov " << pov << " col " << i;
            }
        }
}

TEST(Variants, FineTables)
{
    const FineTables &f = *worlds().w[0].fine;
    for (int k = 0; k < FINE_Q; ++k) {
        double th = (k + 0.5) * M_PI / 2880.0;
        ASSERT_NEAR(f.tan_q[k] / 1048576.0, std::tan(th), 2e-6 * std::tan(th) + 1e-6) << k;
        ASSERT_NEAR(f.sec_q[k] / 1048576.0, 1 / std::cos(th), 2e-6 / std::cos(th) + 1e-6) << k;
        ASSERT_GT(f.tan_q[k], 0);
    }
    for (int i = 0; i < VIEW_W; ++i) {
        ASSERT_EQ(f.offset[i], (int)std::floor(std::atan((i - 119.5) / FOCAL) * 2880.0 / M_PI)) << i;
        ASSERT_EQ(f.offset[i], -f.offset[VIEW_W - 1 - i] - 1);
    }
}

TEST(Variants, SwitchP)
{
    for (int p = 0; p < PRECISIONS; ++p) {
        Options o;
        Text err;
        std::string sw = std::string("/p:") + PRECISION_NAMES[p];
        const char *argv[] = {"x", sw.c_str()};
        ASSERT_TRUE(parse_options(2, argv, &o, &err)) << err.c_str();
        EXPECT_EQ((int)o.precision, p);
    }
    Options o;
    Text err;
    const char *argv[] = {"x", "/P:double"};
    EXPECT_FALSE(parse_options(2, argv, &o, &err));
    EXPECT_NE(std::string(err.c_str()).find("bad value"), std::string::npos) << err.c_str();
}

INSTANTIATE_TEST_SUITE_P(All, Hard,
                         ::testing::Values(Precision::SEED, Precision::FINE, Precision::DDA, Precision::FLOAT),
                         [](const auto &info) { return std::string(PRECISION_NAMES[(int)info.param]); });

} // namespace

// Slice.side (sidelight): every variant marks a hit on a wall of constant
// y, as the exact hit of the ray it means to cast says, except at a tie (a
// ray through a grid corner, the other wall as near).
TEST(Variants, SideIsTheExactRaysWall)
{
    const World &w = worlds().w[0];
    for (Precision p : {Precision::SEED, Precision::FINE, Precision::DDA, Precision::FLOAT}) {
        int hits = 0;
        for (const HardCase &hc : hard_cases()) {
            View v;
            run(p, w, hc.x, hc.y, hc.angle, &v, nullptr);
            for (int i = 0; i < VIEW_W; ++i) {
                Exact e = exact(w, hc.x, hc.y, intended(p, w, hc.angle, i));
                bool tie = e.other_length >= 0 && std::fabs(e.other_length - e.length) < 1e-3 * e.length + 0.5;
                if (!v.slice[i].style || !e.style || tie) continue;
                ++hits;
                ASSERT_EQ(v.slice[i].side, e.x_wall ? 0 : 1)
                    << PRECISION_NAMES[(int)p] << " " << hc.x << "," << hc.y << " col " << i;
            }
        }
        EXPECT_GT(hits, 10000) << PRECISION_NAMES[(int)p];
    }
}
