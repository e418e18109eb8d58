// The fixed-point casts against the exact float64 grid intersection, over
// the shipped scenes, a grid of positions (cell centres, boundaries, grid
// corners) and all 1440 angles.
#include <gtest/gtest.h>
#include <cmath>
#include <memory>
#include <string>
#include <vector>
#include "render/cast.h"
#include "accuracy.h"
#include "world.h"

namespace {

// Positions: cell centres, points on x and y boundaries and grid corners of
// open cells, plus a few off-grid points, every `stride` cells.
std::vector<std::pair<int, int>> positions(const World &w, int stride)
{
    std::vector<std::pair<int, int>> p;
    for (int r = 0; r < 64; r += stride)
        for (int c = 0; c < 64; c += stride) {
            int x = c * 64, y = r * 64;
            for (auto d : {std::pair{32, 32}, {0, 17}, {45, 0}, {0, 0}, {7, 61}})
                if (w.open(x + d.first, y + d.second) && w.open(x + d.first - 1, y + d.second - 1))
                    p.push_back({x + d.first, y + d.second});
        }
    return p;
}

// What the sweep did with each ray: every ray is exactly one of compared
// (style, wall, length and texture column checked against the exact hit),
// corner_style (a tie at a grid corner, the other wall taken) or missed
// (the exact ray leaves the map and so does the cast).
struct Tally {
    long rays = 0, compared = 0, corner_style = 0, missed = 0;
};

void check_ray(const World &w, int x, int y, int a, Tally *t)
{
    RayHit h = cast_ray(w.walls.get(), w.trig.get(), x, y, a);
    ExactHit e = exact_cast(w.scene->cells, x, y, exact_angle(a));
    ++t->rays;
    if (h.style != e.style || h.x_wall != e.x_wall) {
        // Only a ray through (a hair from) a grid corner may pick the other
        // wall: the two axis hits are then equally long within the 16.16
        // length precision.
        bool tie = e.other_length >= 0 && std::fabs(e.other_length - e.length) < 2e-5 * e.length + 0.02;
        ASSERT_TRUE(tie) << "pov " << x << "," << y << " angle " << a << ": style " << (int)h.style << " vs exact "
                         << e.style;
        ++t->corner_style;
        return;
    }
    if (!e.style) {
        ++t->missed;
        return;
    }
    ASSERT_NEAR(h.length / 65536.0, e.length, 1e-4 * e.length + 0.02) << x << "," << y << " a=" << a;
    ASSERT_TRUE(exact_column_ok(h.texcol, e, exact_angle(a), acc::tolerance(Precision::SEED).edge))
        << x << "," << y << " a=" << a << ": texcol " << (int)h.texcol << " vs exact "
        << exact_texcol(e, exact_angle(a)) << " (cross " << e.cross << ")";
    ++t->compared;
}

// Every ray from `expected_positions` positions at all 1440 angles, each
// checked (a count guard: a sweep that silently checks fewer cases fails).
// `missed`: how many of those rays leave the map (0 for an enclosed scene).
void sweep(const char *scene, int stride, size_t expected_positions, long missed)
{
    World w(scene);
    Tally t;
    std::vector<std::pair<int, int>> p = positions(w, stride);
    for (auto [x, y] : p)
        for (int a = 0; a < ANGLES; ++a) {
            check_ray(w, x, y, a, &t);
            if (::testing::Test::HasFatalFailure()) return;
        }
    EXPECT_EQ(p.size(), expected_positions) << scene << " stride " << stride;
    EXPECT_EQ(t.rays, (long)expected_positions * ANGLES);
    EXPECT_EQ(t.compared + t.corner_style + t.missed, t.rays);
    EXPECT_EQ(t.missed, missed);
    EXPECT_LT(t.corner_style, t.rays / 1000); // ties are rare
}
} // namespace

// The counts follow the shipped layouts (tools/mkscenes.py; the test
// mkscenes_reproduces_data keeps data/ equal to it).
TEST(Cast, DemoMazeMatchesExactIntersection) { sweep("DEMO.SCN", 3, 802, 0); }
// HARD.SCN: the corner rule (a ray through a grid corner enters the cell it
// moves into) turned 361 of its rays from hits into misses, in the engine
// and the reference alike; every ray is still compared one by one.
TEST(Cast, HardCasesMatchExactIntersection) { sweep("HARD.SCN", 2, 4046, 191199); }
TEST(Cast, Figure1RoomMatchesExactIntersection) { sweep("FIG1.SCN", 1, 101, 0); }

TEST(Cast, SeedSkipsAxisRaysThatCannotHit)
{
    World w("FIG1.SCN");
    for (int a : {ANGLE_90, ANGLE_270}) EXPECT_EQ(ray_xz(w.walls.get(), w.trig.get(), 96, 96, a, NO_REACH).face, 0);
    for (int a : {0, ANGLE_180}) EXPECT_EQ(ray_yz(w.walls.get(), w.trig.get(), 96, 96, a, NO_REACH).face, 0);
}

TEST(Cast, PerpendicularDistanceHasNoFishEye)
{
    // Facing a flat wall square on, every column sees the same plane distance.
    World w("FIG1.SCN");
    View v;
    gen_view(w.walls.get(), w.trig.get(), 96, 96, 0, &v);
    ExactHit centre = exact_cast(w.scene->cells, 96, 96, exact_angle(0));
    int compared = 0;
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &c = v.slice[i];
        ExactHit e = exact_cast(w.scene->cells, 96, 96, exact_angle(c.angle));
        if (!e.x_wall || e.style != centre.style) continue;
        ++compared;
        EXPECT_NEAR(c.distance, centre.length, 0.6) << i;
    }
    // 99 of the 240 columns see the faced wall's style; a filter that let
    // none through would pass the loop above.
    EXPECT_GE(compared, VIEW_W / 3) << "columns compared: those whose exact ray hits the faced wall";
}

TEST(Cast, RaysLeavingAnOpenMapEdgeHitNothing)
{
    World w("HARD.SCN");
    int found = 0;
    for (auto [x, y] : positions(w, 1))
        for (int a = 0; a < ANGLES; a += 4) {
            ExactHit e = exact_cast(w.scene->cells, x, y, exact_angle(a));
            if (e.style) continue;
            ++found;
            RayHit h = cast_ray(w.walls.get(), w.trig.get(), x, y, a);
            ASSERT_EQ(h.style, 0) << x << "," << y << " a=" << a;
        }
    EXPECT_GT(found, 0) << "HARD.SCN should have an unwalled stretch of map edge";
}
