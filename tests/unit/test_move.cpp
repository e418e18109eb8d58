// Movement: the seed's HitTest and sliding keep the POV out of every wall,
// whatever keys are held, and it slides along walls it meets at an angle;
// frames of any length move as the same time in whole ticks.
#include <gtest/gtest.h>
#include <cstring>
#include <algorithm>
#include <random>
#include <vector>
#include "game/move.h"
#include "world.h"

namespace {
Pov start(const World &w) { return Pov{w.scene->start_x << 16, w.scene->start_y << 16, w.scene->start_angle}; }
void tick(const World &w, Pov *p, u8 in) { move_for(p, in, 0, TICK, w.walls.get(), w.scene->cells, w.trig.get()); }

void random_walk(const char *file, u32 seed)
{
    World w(file);
    Pov p = start(w);
    std::mt19937 rng(seed);
    int moved = 0;
    for (int t = 0; t < 200000; ++t) {
        u8 in = (u8)(rng() % 16);
        if (rng() % 4) in |= IN_UP; // mostly forward: reach walls
        Pov before = p;
        tick(w, &p, in);
        moved += p.x != before.x || p.y != before.y;
        int x = p.x >> 16, y = p.y >> 16;
        ASSERT_TRUE(x >= 0 && x < WORLD && y >= 0 && y < WORLD) << t;
        ASSERT_EQ(cell_at(w.scene->cells, x, y), 0) << "inside a wall at tick " << t << ": " << x << "," << y;
        ASSERT_TRUE(p.angle >= 0 && p.angle < ANGLES);
    }
    EXPECT_GT(moved, 50000);
}
} // namespace

TEST(Move, RandomWalkNeverEntersAWallInTheDemoMaze) { random_walk("DEMO.SCN", 1); }
TEST(Move, RandomWalkNeverEntersAWallInTheHardCases) { random_walk("HARD.SCN", 2); }
TEST(Move, RandomWalkNeverEntersAWallInFigure1) { random_walk("FIG1.SCN", 3); }

TEST(Move, StopsShortOfAWallFacingIt)
{
    World w("FIG1.SCN"); // east wall of the room at x = 448
    Pov p{96 << 16, 96 << 16, 0};
    for (int t = 0; t < 100; ++t) tick(w, &p, IN_UP);
    int gap = 448 - (p.x >> 16);
    EXPECT_GE(gap, CHECK_DIST - MOVE_PER_TICK);
    EXPECT_LE(gap, CHECK_DIST + MOVE_PER_TICK);
    EXPECT_EQ(p.y >> 16, 96);
}

TEST(Move, SlidesAlongAWallMetAtAnAngle)
{
    World w("FIG1.SCN");
    Pov p{96 << 16, 160 << 16, 20 * DEG}; // heading east-south-east toward the east wall
    for (int t = 0; t < 100; ++t) tick(w, &p, IN_UP);
    EXPECT_GT(p.y >> 16, 160 + 40) << "kept moving south along the wall";
    EXPECT_EQ(p.angle, 20 * DEG);
}

TEST(Move, TurnsFiveDegreesPerTickAndWraps)
{
    World w("FIG1.SCN");
    Pov p = start(w);
    tick(w, &p, IN_LEFT);
    EXPECT_EQ(p.angle, ANGLES - TURN_PER_TICK);
    tick(w, &p, IN_RIGHT);
    tick(w, &p, IN_RIGHT);
    EXPECT_EQ(p.angle, TURN_PER_TICK);
}

// The open map edge is a wall to slide along: from (3900, 2590) in the hard
// cases, east to the edge, then at 295 degrees (north-east) the POV must go
// north along the edge, not stop at x = 4094.
TEST(Move, SlidesAlongTheOpenMapEdge)
{
    World w("HARD.SCN");
    Pov p{3900 << 16, 2590 << 16, 0};
    for (int t = 0; t < 40; ++t) tick(w, &p, IN_UP);
    int x = p.x >> 16;
    EXPECT_GT(x, WORLD - 1 - MOVE_PER_TICK) << "at the east edge";
    p.angle = 295 * DEG;
    int y0 = p.y >> 16;
    for (int t = 0; t < 20; ++t) tick(w, &p, IN_UP);
    EXPECT_LT(p.y >> 16, y0 - 20 * MOVE_PER_TICK / 2) << "slid north along the edge";
    EXPECT_GE(p.x >> 16, x) << "and stayed at the edge, on the map";
    EXPECT_LT(p.x >> 16, WORLD);
}

TEST(Move, StrafesSidewaysKeepingTheAngle)
{
    World w("FIG1.SCN");
    Pov p{96 << 16, 160 << 16, 0}; // facing east: strafing right goes south
    for (int t = 0; t < 5; ++t) tick(w, &p, IN_STRAFE_R);
    EXPECT_EQ(p.x >> 16, 96);
    EXPECT_EQ(p.y >> 16, 160 + 5 * MOVE_PER_TICK);
    for (int t = 0; t < 5; ++t) tick(w, &p, IN_STRAFE_L);
    EXPECT_EQ(p.y >> 16, 160);
    EXPECT_EQ(p.angle, 0);
}

TEST(Move, RunningStepsAndTurnsTwice)
{
    World w("FIG1.SCN");
    Pov p{96 << 16, 96 << 16, 0};
    for (int t = 0; t < 5; ++t) tick(w, &p, IN_UP | IN_RUN);
    EXPECT_EQ(p.x >> 16, 96 + 10 * MOVE_PER_TICK);
    tick(w, &p, IN_RIGHT | IN_RUN);
    EXPECT_EQ(p.angle, 2 * TURN_PER_TICK);
}

TEST(Move, MouseTurnWrapsBothWays)
{
    Pov p{0, 0, 10};
    turn_by(&p, -30);
    EXPECT_EQ(p.angle, ANGLES - 20);
    turn_by(&p, ANGLE_180 + 40);
    EXPECT_EQ(p.angle, ANGLE_180 + 20);
}

namespace {
// FIG1.SCN with every cell open: only the map's edge is a wall.
struct Open : World {
    Open() : World("FIG1.SCN")
    {
        memset(scene->cells, 0, sizeof scene->cells);
        build_walls(scene->cells, walls.get());
    }
};

// Frames of random lengths (a frame rate of 9 to 600 f/s) summing to
// `ticks` whole ticks, the last one filling up.
std::vector<ticks24_8> frame_times(u32 ticks, std::mt19937 *rng)
{
    std::vector<ticks24_8> dts;
    ticks24_8 left = ticks * TICK;
    while (left) {
        ticks24_8 dt = 8 + (*rng)() % 500;
        dts.push_back(dt < left ? dt : left);
        left -= dts.back();
    }
    return dts;
}
} // namespace

// The design's rounding (move.h): a turn is exact over any split of the
// same time; a step loses less than 1/65536 unit on each axis to rounding,
// so the frames and the whole ticks end less than max(steps) of those
// apart.  Walking, strafing and running from 39 angles round the circle,
// turning on the spot and while walking.
TEST(Move, FramesOfAnyLengthMoveAsTheSameTimeInWholeTicks)
{
    Open w;
    std::mt19937 rng(7);
    const u8 inputs[] = {IN_UP,   IN_STRAFE_R,       IN_UP | IN_RUN, IN_DOWN | IN_STRAFE_L,
                         IN_LEFT, IN_RIGHT | IN_RUN, IN_UP | IN_LEFT};
    for (u8 in : inputs)
        for (i32 angle = 1; angle < ANGLES; angle += 37) {
            const u32 ticks = 30;
            Pov whole{2048 << 16, 2048 << 16, angle}, frames = whole;
            for (u32 t = 0; t < ticks; ++t)
                move_for(&whole, in, t * TICK, TICK, w.walls.get(), w.scene->cells, w.trig.get());
            std::vector<ticks24_8> dts = frame_times(ticks, &rng);
            ticks24_8 at = 0;
            for (ticks24_8 dt : dts) {
                move_for(&frames, in, at, dt, w.walls.get(), w.scene->cells, w.trig.get());
                at += dt;
            }
            EXPECT_EQ(frames.angle, whole.angle) << "input " << +in << " from " << angle;
            if (in & (IN_LEFT | IN_RIGHT)) continue; // the path depends on the angle between
            i32 pieces = 0;                          // move_for's steps: a tick at most each
            for (ticks24_8 dt : dts) pieces += (i32)((dt + TICK - 1) / TICK);
            i32 keys = __builtin_popcount(in & (IN_UP | IN_DOWN | IN_STRAFE_L | IN_STRAFE_R));
            i32 steps = std::max(pieces, (i32)ticks) * keys * (in & IN_RUN ? 2 : 1);
            EXPECT_LT(std::abs(frames.x - whole.x), steps) << "input " << +in << " from " << angle;
            EXPECT_LT(std::abs(frames.y - whole.y), steps) << "input " << +in << " from " << angle;
            EXPECT_GT(std::abs(whole.x - (2048 << 16)) + std::abs(whole.y - (2048 << 16)), 100 << 16) << "it moved";
        }
}

// Turning at 5 degrees a tick whatever the frames: a turn held for t ticks24_8
// from any time turns within one engine unit of 20 t / 256, never short or
// over by more however many frames.
TEST(Move, TurningKeepsItsRateInShortFrames)
{
    Open w;
    std::mt19937 rng(11);
    Pov p{2048 << 16, 2048 << 16, 0};
    ticks24_8 at = 0;
    i64 turned = 0;
    for (int f = 0; f < 20000; ++f) {
        ticks24_8 dt = 1 + rng() % 40; // 450 to 18000 f/s: fractions of a unit each
        i32 before = p.angle;
        move_for(&p, IN_RIGHT, at, dt, w.walls.get(), w.scene->cells, w.trig.get());
        turned += (p.angle - before + ANGLES) % ANGLES;
        at += dt;
        ASSERT_LE(std::abs(turned - (i64)TURN_PER_TICK * at / TICK), 1) << "frame " << f;
    }
}
