// hard_cases.h -- host-only: the POVs that must stay numerically stable
// (docs/accuracy.md), on two synthetic maps and the shipped scenes.
#pragma once
#include <string>
#include <vector>
#include "accuracy.h"

namespace acc {

// "pillars": walls on the border, a 60-cell corridor, two cubes touching
// diagonally, a few pillars.  "open": no wall at all (rays reach the edge).
inline void make_pillars(World *w)
{
    w->name = "pillars";
    auto set = [w](int r, int c, u8 s) { w->cells[r * 64 + c] = s; };
    for (int i = 0; i < 64; ++i) set(0, i, 1), set(63, i, 1), set(i, 0, 1), set(i, 63, 1);
    for (int c = 2; c <= 61; ++c) set(29, c, 5), set(31, c, 5); // corridor: row 30, cols 2..61
    set(30, 1, 6), set(30, 62, 7);
    set(10, 10, 3), set(11, 11, 4); // touching at (704, 704)
    set(24, 24, 8), set(20, 40, 9), set(45, 20, 10), set(45, 45, 11);
    w->build();
}
inline void make_open(World *w)
{
    w->name = "open";
    w->build();
}

struct HardCase {
    int world;       // 0 pillars, 1 open
    int x, y, angle; // world units, 1/4 degrees
    std::string what;
};

inline std::vector<HardCase> hard_cases()
{
    std::vector<HardCase> c;
    auto add = [&c](int wd, int x, int y, int a, const std::string &what) {
        c.push_back({wd, x, y, ((a % ANGLES) + ANGLES) % ANGLES, what});
    };
    // axial and diagonal rays (the seed's column 120 is the POV's angle), one table step either side
    struct P {
        int x, y;
        const char *where;
    };
    const P spots[] = {{1312, 1312, "cell centre"},        {1280, 1300, "on x boundary"},
                       {1300, 1280, "on y boundary"},      {1280, 1280, "on grid corner"},
                       {64, 2000, "at the map edge wall"}, {3000, 3000, "open floor"}};
    for (const P &s : spots)
        for (int k = 0; k < 8; ++k)
            for (int d = -1; d <= 1; ++d)
                for (int wd = 0; wd < 2; ++wd)
                    add(wd, s.x, s.y, k * 180 + d,
                        std::string(s.where) + " " + std::to_string(k * 45) + (d ? (d < 0 ? "-step" : "+step") : ""));
    // the map edge itself (open map: x or y = 0)
    for (int a : {0, 180, 360, 540, 720, 900, 1080, 1260})
        add(1, 0, 0, a, "map corner (0,0)"), add(1, 0, 2048, a, "map edge x=0"),
            add(1, 4095, 4095, a, "map corner (4095,4095)");
    // minimum distance: 1 unit from a face, and exactly on it, facing it
    add(0, 64, 2000, ANGLE_180, "on the west wall face facing it");
    add(0, 65, 2000, ANGLE_180, "1 unit from the west wall");
    add(0, 74, 2000, ANGLE_180, "MIN_DISTANCE from the west wall");
    add(0, 2000, 64, ANGLE_270, "on the north wall face facing it");
    add(0, 1000, 1855, ANGLE_90, "1 unit from the corridor wall");
    // grazing along a wall face: on the corridor's face lines, looking along them
    for (int d = -1; d <= 1; ++d) {
        add(0, 140, 1920, d, "grazing the corridor's north face");
        add(0, 140, 1983, d, "grazing the corridor's south face (1 unit off)");
        add(0, 3900, 1920, ANGLE_180 + d, "grazing back along the north face");
    }
    // the 60-cell corridor, end to end (3840 units: no column clamped)
    for (int d = -4; d <= 4; ++d)
        add(0, 130, 1952, d, "60-cell corridor east"), add(0, 3960, 1952, ANGLE_180 + d, "60-cell corridor west");
    // through the corner where two cubes touch diagonally (704, 704)
    for (int r : {40, 200, 600})
        for (int d = -2; d <= 2; ++d)
            add(0, 704 - r, 704 + r, 1260 + d, "diagonal cubes' corner, " + std::to_string(r) + " away"),
                add(0, 704 + r, 704 - r, 540 + d, "diagonal cubes' corner, other side");
    // largest tangents times the largest extents: near-axial rays across the whole open map
    for (int a :
         {ANGLE_90 - 1, ANGLE_90 + 1, ANGLE_270 - 1, ANGLE_270 + 1, 1, ANGLES - 1, ANGLE_180 - 1, ANGLE_180 + 1})
        add(1, 1, 1, a, "near-axial across the map"), add(1, 4095, 4095, a, "near-axial across the map"),
            add(1, 2048, 2048, a, "near-axial from the centre");
    return c;
}

} // namespace acc

namespace acc {

// ---- the exhaustive suite on the shipped scenes (tests/unit/test_scenes.cpp,
// docs/accuracy.md's counts): every POV of each kind on one map.
enum class Kind : u8 { CORNER_DIAGONAL, BOUNDARY_AXIS, NEAR_AXIAL, GRAZING, NEAR_FACE };
constexpr int KINDS = 5;
inline const char *kind_name(Kind k)
{
    static const char *const names[KINDS] = {"corner x diagonal", "boundary x axis", "near-axial", "grazing",
                                             "near face"};
    return names[(int)k];
}
struct SceneCase {
    int x, y, angle; // world units, 1/4 degrees
    Kind kind;
};

inline std::vector<SceneCase> scene_cases(const World &w)
{
    std::vector<SceneCase> c;
    auto solid = [&w](int r, int col) { return r < 0 || col < 0 || r >= 64 || col >= 64 || w.cells[r * 64 + col]; };
    auto add = [&c, &w](int x, int y, int a, Kind k) {
        if (w.open(x, y)) c.push_back({x, y, ((a % ANGLES) + ANGLES) % ANGLES, k});
    };
    // Every grid corner with its four cells open, x the four exact diagonals
    // (the seed's column 120 is the POV's angle, so that ray is exact).
    for (int r = 1; r < 64; ++r)
        for (int col = 1; col < 64; ++col)
            if (!solid(r - 1, col - 1) && !solid(r - 1, col) && !solid(r, col - 1) && !solid(r, col))
                for (int a = ANGLE_90 / 2; a < ANGLES; a += ANGLE_90) add(col * 64, r * 64, a, Kind::CORNER_DIAGONAL);
    // Open points on every boundary line (one cell in three, the offset along
    // the line varying), x the four axis rays.
    for (int k = 1; k < 64; ++k)
        for (int j = (k % 3); j < 64; j += 3) {
            int o = 1 + (j * 37 + k * 11) % 63;
            for (int a = 0; a < ANGLES; a += ANGLE_90)
                add(k * 64, j * 64 + o, a, Kind::BOUNDARY_AXIS), add(j * 64 + o, k * 64, a, Kind::BOUNDARY_AXIS);
        }
    // Near-axial sweeps: 0..8 table steps either side of each axis from a
    // grid of points (every 8th cell, the position in the cell varying).
    for (int r = 3; r < 64; r += 8)
        for (int col = 3; col < 64; col += 8)
            for (int axis = 0; axis < ANGLES; axis += ANGLE_90)
                for (int d = -8; d <= 8; ++d)
                    add(col * 64 + 5 + (r * 13) % 54, r * 64 + 5 + (col * 29) % 54, axis + d, Kind::NEAR_AXIAL);
    // Grazing: along every face run of 4 or more cells on one boundary line
    // (the open side the same), from each end, on the face line and 1 unit
    // off it (1 and 2 below a line: the line belongs to the cell above), the
    // axis ray and one step either side.
    for (int xaxis = 0; xaxis < 2; ++xaxis)
        for (int k = 1; k < 64; ++k)
            for (int side = 0; side < 2; ++side) { // 0: the open cell is the one below the line (index k - 1)
                auto open_here = [&](int j) {      // cell j along the line: face there, open on `side`
                    int r0 = xaxis ? j : k - 1, c0 = xaxis ? k - 1 : j, r1 = xaxis ? j : k, c1 = xaxis ? k : j;
                    bool lo = !solid(r0, c0), hi = !solid(r1, c1);
                    return side == 0 ? lo && !hi : hi && !lo;
                };
                for (int j = 0; j < 64;) {
                    if (!open_here(j)) {
                        ++j;
                        continue;
                    }
                    int e = j;
                    while (e + 1 < 64 && open_here(e + 1)) ++e;
                    if (e - j + 1 >= 4)
                        for (int off : {0, 1}) {
                            // the line itself belongs to the upper cell: below it, 1 and 2 units off
                            int p = side ? k * 64 + off : k * 64 - 1 - off;
                            int along0 = j * 64 + 1, along1 = (e + 1) * 64 - 1;
                            int fwd = xaxis ? ANGLE_90 : 0, back = fwd + ANGLE_180;
                            for (int d = -1; d <= 1; ++d) {
                                if (xaxis)
                                    add(p, along0, fwd + d, Kind::GRAZING), add(p, along1, back + d, Kind::GRAZING);
                                else add(along0, p, fwd + d, Kind::GRAZING), add(along1, p, back + d, Kind::GRAZING);
                            }
                        }
                    j = e + 1;
                }
            }
    // 1 unit and MIN_DISTANCE from every face with an open side, facing it.
    for (int xaxis = 0; xaxis < 2; ++xaxis)
        for (int k = 1; k < 64; ++k)
            for (int j = 0; j < 64; ++j) {
                int r0 = xaxis ? j : k - 1, c0 = xaxis ? k - 1 : j, r1 = xaxis ? j : k, c1 = xaxis ? k : j;
                bool lo = !solid(r0, c0), hi = !solid(r1, c1);
                if (lo == hi) continue;
                int along = j * 64 + 3 + (j * 23 + k * 7) % 58;
                for (int dist : {1, MIN_DISTANCE}) {
                    int p = k * 64 + (hi ? dist : -dist);
                    int a = xaxis ? (hi ? ANGLE_180 : 0) : (hi ? ANGLE_270 : ANGLE_90); // facing the face
                    if (xaxis) add(p, along, a, Kind::NEAR_FACE);
                    else add(along, p, a, Kind::NEAR_FACE);
                }
            }
    return c;
}

// A deterministic sample of scene_cases(w) for the emulator check
// (tests/emu/hardcases.js, `accuracy --list`): n POVs spread over the kinds
// (the first n % KINDS kinds get one more), each kind's picked evenly along
// its list.
inline std::vector<SceneCase> scene_sample(const World &w, int n)
{
    std::vector<SceneCase> all = scene_cases(w), out;
    for (int k = 0; k < KINDS; ++k) {
        std::vector<SceneCase> kind;
        for (const SceneCase &c : all)
            if ((int)c.kind == k) kind.push_back(c);
        size_t want = std::min(kind.size(), (size_t)(n / KINDS + (k < n % KINDS)));
        for (size_t j = 0; j < want; ++j) out.push_back(kind[(2 * j + 1) * kind.size() / (2 * want)]);
    }
    return out;
}

} // namespace acc
