// Movement: the seed's HitTest and sliding keep the POV out of every wall,
// whatever keys are held, and it slides along walls it meets at an angle.
#include <gtest/gtest.h>
#include <random>
#include "game/move.h"
#include "world.h"

namespace {
Pov start(const World &w) { return Pov{w.scene->start_x << 16, w.scene->start_y << 16, w.scene->start_angle}; }
void tick(const World &w, Pov *p, u8 in) { move_tick(p, in, w.walls.get(), w.scene->cells, w.trig.get()); }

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
