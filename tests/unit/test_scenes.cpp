// The exhaustive hard-case suite on the shipped scenes (docs/accuracy.md):
// for each map in data/*.SCN and each precision variant, every POV of
// tools/accuracy/hard_cases.h's scene_cases (open grid corners x the exact
// diagonals, boundary points x the axis rays, near-axial sweeps, grazing
// rays along long faces, POVs 1 unit and MIN_DISTANCE from faces), every
// column against the exact float64 hit of the ray the variant means to cast,
// within the tolerance the variant states (accuracy.h: tolerance).  Count
// guards keep it from passing by checking nothing.
#include <gtest/gtest.h>
#include <dirent.h>
#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include "accuracy.h"
#include "hard_cases.h"

namespace {

using namespace acc;

const World &scene(const std::string &name)
{
    static std::map<std::string, World *> loaded;
    World *&w = loaded[name];
    if (!w) {
        w = new World;
        EXPECT_TRUE(w->load(std::string(RC_SOURCE_DIR) + "/data/" + name)) << name;
    }
    return *w;
}

const char *const MAPS[] = {"FIG1.SCN", "DEMO.SCN", "HARD.SCN"};

// The fewest POVs of each kind a map must give (FIG1 is one small room: no
// long faces inside but its border, few corners).
long floor_of(const std::string &map, Kind k)
{
    bool small = map == "FIG1.SCN";
    switch (k) {
    case Kind::CORNER_DIAGONAL: return small ? 40 : 2000;
    case Kind::BOUNDARY_AXIS: return small ? 40 : 2000;
    case Kind::NEAR_AXIAL: return small ? 4 : 800;
    case Kind::GRAZING: return small ? 16 : 200;
    default: return small ? 40 : 1000;
    }
}

using Param = std::tuple<int, Precision>;
class Scenes : public ::testing::TestWithParam<Param> {};

TEST_P(Scenes, EveryColumnWithinTolerance)
{
    const std::string map = MAPS[std::get<0>(GetParam())];
    Precision p = std::get<1>(GetParam());
    const World &w = scene(map);
    Tally kinds[KINDS];
    int reported = 0;
    for (const SceneCase &c : scene_cases(w)) {
        std::string f = check_view(p, w, c.x, c.y, c.angle, &kinds[(int)c.kind]);
        if (!f.empty() && reported++ < 20)
            ADD_FAILURE() << PRECISION_NAMES[(int)p] << " " << map << " /POV:" << c.x << "," << c.y << ","
                          << c.angle / 4.0 << " (" << kind_name(c.kind) << "):" << f.substr(0, 400);
    }
    Tally all;
    for (int k = 0; k < KINDS; ++k) {
        all.add(kinds[k]);
        EXPECT_GE(kinds[k].povs, floor_of(map, (Kind)k)) << kind_name((Kind)k);
        EXPECT_GE(kinds[k].hits, kinds[k].povs * 60) << kind_name((Kind)k) << ": too few columns hit a wall";
        EXPECT_EQ(kinds[k].failures, 0) << kind_name((Kind)k);
    }
    EXPECT_EQ(all.columns, all.povs * VIEW_W);
    RecordProperty("povs", (int)all.povs);
    RecordProperty("ties", (int)all.ties);
}

INSTANTIATE_TEST_SUITE_P(All, Scenes,
                         ::testing::Combine(::testing::Range(0, 3),
                                            ::testing::Values(Precision::SEED, Precision::FINE, Precision::DDA,
                                                              Precision::FLOAT)),
                         [](const auto &info) {
                             std::string m = MAPS[std::get<0>(info.param)];
                             return m.substr(0, m.find('.')) + "_" + PRECISION_NAMES[(int)std::get<1>(info.param)];
                         });

// Every shipped scene's map is one of MAPS (the effect-set scenes reuse the
// demo maze), so the suite covers them all.
TEST(Scenes, EveryShippedMapIsCovered)
{
    DIR *d = opendir((std::string(RC_SOURCE_DIR) + "/data").c_str());
    ASSERT_NE(d, nullptr);
    int scenes = 0;
    while (dirent *e = readdir(d)) {
        std::string n = e->d_name;
        if (n.size() < 4 || n.substr(n.size() - 4) != ".SCN") continue;
        ++scenes;
        const World &w = scene(n);
        bool covered =
            std::any_of(std::begin(MAPS), std::end(MAPS), [&](const char *m) { return scene(m).cells == w.cells; });
        EXPECT_TRUE(covered) << n << " has a map of its own: add it to MAPS";
    }
    closedir(d);
    EXPECT_GE(scenes, 3);
}

// No far clamp inside the map: every column of every suite POV that hits a
// wall keeps its own distance (the raw one, only raised to MIN_DISTANCE),
// which the suite above holds to the exact hit; in every variant.  Before
// MAX_DISTANCE covered the map's diagonal, every column past 2047 units
// (counted here on DEMO and HARD, so the suite really goes that far) was
// cut to 2047.
TEST(Scenes, NoDistanceInsideTheMapIsClamped)
{
    for (const char *map : MAPS) {
        const World &w = scene(map);
        for (Precision p : {Precision::SEED, Precision::FINE, Precision::DDA, Precision::FLOAT}) {
            long far = 0, bad = 0;
            for (const SceneCase &c : scene_cases(w)) {
                View v;
                i32 raw[VIEW_W];
                run(p, w, c.x, c.y, c.angle, &v, raw);
                for (int i = 0; i < VIEW_W; ++i) {
                    const Slice &s = v.slice[i];
                    if (!s.style) continue;
                    far += raw[i] >= 2048;
                    if (s.distance != std::max<i32>(raw[i], MIN_DISTANCE) && bad++ < 5)
                        ADD_FAILURE() << PRECISION_NAMES[(int)p] << " " << map << " /POV:" << c.x << "," << c.y << ","
                                      << c.angle / 4.0 << " col " << i << ": distance " << s.distance << ", raw "
                                      << raw[i];
                }
            }
            EXPECT_EQ(bad, 0) << PRECISION_NAMES[(int)p] << " " << map;
            if (std::string(map) != "FIG1.SCN") // one small room: nothing that far
                EXPECT_GE(far, 1000) << PRECISION_NAMES[(int)p] << " " << map;
        }
    }
}

// DEMO.SCN's start looks down the 60-cell north corridor: its seven centre
// columns, whose walls are 2444..3744 units away, each get the exact
// distance and no longer one shared height (they were all 2047, 4 rows).
TEST(Scenes, TheStartCorridorsFarEndKeepsItsDistances)
{
    const World &w = scene("DEMO.SCN");
    HeightTables h;
    build_heights(&h, HEIGHT_SCALE_DEFAULT);
    View v;
    gen_view(w.walls.get(), w.trig.get(), 224, 288, 0, &v);
    std::set<int> heights;
    for (int i = 117; i <= 123; ++i) {
        double th = intended(Precision::SEED, w, 0, i), perp = exact(w, 224, 288, th).length * std::cos(th);
        EXPECT_GT(perp, 2048) << i;
        EXPECT_NEAR(v.slice[i].distance, perp, std::max(1.5, 0.01 * perp)) << i;
        heights.insert(h.height[v.slice[i].distance]);
    }
    EXPECT_GE(heights.size(), 2u); // 4 rows at 2444, 2 at 3667 and 3744
}

// The seed's exact diagonals from open corners: the rays that leaked through
// wall joints (issue 12) hit walls at the corner, and all of them are
// counted, so the suite sees real corner hits.
TEST(Scenes, SeedDiagonalsEnterTheCornerCell)
{
    const World &w = scene("HARD.SCN");
    RayHit h = cast_ray(w.walls.get(), w.trig.get(), 3392, 1472, 900);
    EXPECT_EQ(h.style, 3);
    EXPECT_NEAR(h.length / 65536.0, 452.55, 0.01);
    const World &d = scene("DEMO.SCN");
    h = cast_ray(d.walls.get(), d.trig.get(), 1216, 704, 900);
    EXPECT_NEAR(h.length / 65536.0 * std::cos(0.0), 271.5, 1.0);
}

} // namespace

namespace {
// POVs whose rays hit faces exactly at their ends, on map w: every grid
// corner with its own cell open and a solid cell touching it (the rays
// back across its two lines hit those faces at distance 0, exactly at the
// corner), and with `diagonals` points on the two diagonals through every
// open cell's corner, 13 and 32 units from it (the seed's exact 45 degree
// rays then meet the faces at grid corners).
std::vector<std::pair<int, int>> face_end_povs(const World &w, bool diagonals)
{
    std::vector<std::pair<int, int>> povs;
    auto solid = [&w](int r, int c) { return r < 0 || c < 0 || r >= 64 || c >= 64 || w.cells[r * 64 + c]; };
    for (int r = 1; r < 64; ++r)
        for (int c = 1; c < 64; ++c) {
            if (solid(r, c)) continue;
            if (solid(r - 1, c - 1) || solid(r - 1, c) || solid(r, c - 1)) povs.push_back({c * 64, r * 64});
            if (!diagonals) continue;
            for (int d : {13, 32})
                for (auto [x, y] : {std::pair{c * 64 + d, r * 64 + d}, {c * 64 + d, r * 64 + 64 - d}})
                    if (w.open(x, y)) povs.push_back({x, y});
        }
    return povs;
}
} // namespace

// A hit exactly at a face's end shows that face's own column: at the far
// end (the ray reaching the line toward smaller cross) its last, 63 before
// the orientation, never the next face's 0; at the start its first.  For
// seed, fine and float, every column of six fans (all 1440 angles) from
// face_end_povs whose exact ray ends exactly on a grid line and which hits
// that wall (style and axis) has the exact texture column, counted by
// quadrant, wall and end, so that each case the rule has is met: far ends
// on X walls looking north (quadrants 2, 3), on Y walls looking west (1,
// 2), both orientations; starts on X walls looking south (0, 1), on Y
// walls looking east (0, 3).  The diagonals are the seed's: the others'
// rays are never exactly 45 degrees.  (dda is left out: at
// distance 0 its walk starts in the POV's own cell, not the one the ray
// enters; its hits a hair past a face's end are the suite's, above.)
TEST(Scenes, FaceEndsShowTheFacesOwnColumn)
{
    for (Precision p : {Precision::SEED, Precision::FINE, Precision::FLOAT}) {
        long far[4][2] = {}, start[4][2] = {}; // [quadrant][x wall]
        long bad = 0;
        for (const char *map : MAPS) {
            const World &w = scene(map);
            for (auto [x, y] : face_end_povs(w, p == Precision::SEED))
                for (int a = HALF_FOV; a < ANGLES; a += VIEW_W) {
                    View v;
                    run(p, w, x, y, a, &v, nullptr);
                    for (int i = 0; i < VIEW_W; ++i) {
                        double th = intended(p, w, a, i);
                        Exact e = exact(w, x, y, th);
                        const Slice &s = v.slice[i];
                        bool on_line = e.style && (e.far_end || e.cross == (e.unit & ~(TEX - 1)));
                        if (!on_line || s.style != e.style || (s.side == 1) != !e.x_wall) continue;
                        int q = (std::sin(th) < 0) * 2 + ((std::cos(th) < 0) != (std::sin(th) < 0));
                        ++(e.far_end ? far : start)[q][e.x_wall];
                        if (s.texcol != exact_texcol(e, th) && bad++ < 5)
                            ADD_FAILURE()
                                << PRECISION_NAMES[(int)p] << " " << map << " /POV:" << x << "," << y << "," << a / 4.0
                                << " col " << i << ": texcol " << (int)s.texcol << ", the "
                                << (e.far_end ? "far end" : "start") << " of its face is " << exact_texcol(e, th);
                    }
                }
        }
        EXPECT_EQ(bad, 0) << PRECISION_NAMES[(int)p];
        const char *name = PRECISION_NAMES[(int)p];
        for (auto [q, xw] : {std::pair{2, 1}, {2, 0}}) // every variant: distance 0 at a corner
            EXPECT_GE(far[q][xw], 100) << name << " far ends, quadrant " << q << (xw ? " X" : " Y");
        if (p != Precision::SEED) continue;
        for (auto [q, xw] : {std::pair{3, 1}, {1, 0}}) // the seed's diagonals, also far from the POV
            EXPECT_GE(far[q][xw], 100) << name << " far ends, quadrant " << q << (xw ? " X" : " Y");
        for (auto [q, xw] : {std::pair{0, 1}, {1, 1}, {0, 0}, {3, 0}})
            EXPECT_GE(start[q][xw], 100) << name << " starts, quadrant " << q << (xw ? " X" : " Y");
    }
}
