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
    for (int c = 2; c <= 61; ++c) set(29, c, 5), set(31, c, 5);   // corridor: row 30, cols 2..61
    set(30, 1, 6), set(30, 62, 7);
    set(10, 10, 3), set(11, 11, 4);                               // touching at (704, 704)
    set(24, 24, 8), set(20, 40, 9), set(45, 20, 10), set(45, 45, 11);
    w->build();
}
inline void make_open(World *w)
{
    w->name = "open";
    w->build();
}

struct HardCase {
    int world;             // 0 pillars, 1 open
    int x, y, angle;       // world units, 1/4 degrees
    std::string what;
};

inline std::vector<HardCase> hard_cases()
{
    std::vector<HardCase> c;
    auto add = [&c](int wd, int x, int y, int a, const std::string &what) { c.push_back({wd, x, y, ((a % ANGLES) + ANGLES) % ANGLES, what}); };
    // axial and diagonal rays (the seed's column 120 is the POV's angle), one table step either side
    struct P { int x, y; const char *where; };
    const P spots[] = {{1312, 1312, "cell centre"}, {1280, 1300, "on x boundary"}, {1300, 1280, "on y boundary"},
                       {1280, 1280, "on grid corner"}, {64, 2000, "at the map edge wall"}, {3000, 3000, "open floor"}};
    for (const P &s : spots)
        for (int k = 0; k < 8; ++k)
            for (int d = -1; d <= 1; ++d)
                for (int wd = 0; wd < 2; ++wd) add(wd, s.x, s.y, k * 180 + d, std::string(s.where) + " " + std::to_string(k * 45) + (d ? (d < 0 ? "-step" : "+step") : ""));
    // the map edge itself (open map: x or y = 0)
    for (int a : {0, 180, 360, 540, 720, 900, 1080, 1260}) add(1, 0, 0, a, "map corner (0,0)"), add(1, 0, 2048, a, "map edge x=0"), add(1, 4095, 4095, a, "map corner (4095,4095)");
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
    // the 60-cell corridor, end to end (beyond MAX_DISTANCE)
    for (int d = -4; d <= 4; ++d) add(0, 130, 1952, d, "60-cell corridor east"), add(0, 3960, 1952, ANGLE_180 + d, "60-cell corridor west");
    // through the corner where two cubes touch diagonally (704, 704)
    for (int r : {40, 200, 600})
        for (int d = -2; d <= 2; ++d) add(0, 704 - r, 704 + r, 1260 + d, "diagonal cubes' corner, " + std::to_string(r) + " away"),
                                      add(0, 704 + r, 704 - r, 540 + d, "diagonal cubes' corner, other side");
    // largest tangents times the largest extents: near-axial rays across the whole open map
    for (int a : {ANGLE_90 - 1, ANGLE_90 + 1, ANGLE_270 - 1, ANGLE_270 + 1, 1, ANGLES - 1, ANGLE_180 - 1, ANGLE_180 + 1})
        add(1, 1, 1, a, "near-axial across the map"), add(1, 4095, 4095, a, "near-axial across the map"), add(1, 2048, 2048, a, "near-axial from the centre");
    return c;
}

}  // namespace acc
