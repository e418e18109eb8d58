// Recordings: the current format ("RCR3") keeps every control of a frame
// and its time to 1/256 tick, and a walk of varying frame times plays back
// to the same POV; the earlier ones ("RCR2", "RCRD") still play, in whole
// ticks.
#include <gtest/gtest.h>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include "game/replay.h"
#include "world.h"

namespace {
std::string scratch(const char *name) { return std::string(::testing::TempDir()) + name; }

void write_bytes(const std::string &path, const std::string &bytes)
{
    FILE *f = fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    fwrite(bytes.data(), 1, bytes.size(), f);
    fclose(f);
}
} // namespace

TEST(Replay, RecordsAndPlaysEveryControl)
{
    std::string path = scratch("rc2.rcr");
    Recorder r;
    ASSERT_EQ(r.create(path.c_str(), Pov{100 << 16, 200 << 16, 40}, 9000), 0);
    const FrameInput frames[] = {{IN_UP | IN_RUN, 2 * TICK + 77, PRESS_MAP, -300},
                                 {IN_STRAFE_L | IN_STRAFE_R, 1, 0, 700}};
    for (const FrameInput &f : frames) r.put(f);
    ASSERT_TRUE(r.close());
    Player p;
    Pov start;
    i32 hs;
    ASSERT_EQ(p.open(path.c_str(), &start, &hs), nullptr);
    EXPECT_EQ(start.x, 100 << 16);
    EXPECT_EQ(start.angle, 40);
    EXPECT_EQ(hs, 9000);
    for (const FrameInput &f : frames) {
        FrameInput got;
        ASSERT_TRUE(p.next(&got));
        EXPECT_EQ(got.held, f.held);
        EXPECT_EQ(got.dt, f.dt);
        EXPECT_EQ(got.presses, f.presses);
        EXPECT_EQ(got.turn, f.turn);
    }
    FrameInput end;
    EXPECT_FALSE(p.next(&end));
}

TEST(Replay, PlaysTheFirstFormatWithoutTurns)
{
    std::string path = scratch("rc1.rcr");
    std::string header("RCRD\0\0\x64\0\0\0\xC8\0\x28\0\0\0\x10\x27\0\0", 20);
    write_bytes(path, header + std::string("\x01\x02\x04\xFF\x01\x00", 6)); // held 0xFF: only the arrows' bits
    Player p;
    Pov start;
    i32 hs;
    ASSERT_EQ(p.open(path.c_str(), &start, &hs), nullptr);
    EXPECT_EQ(start.x, 100 << 16);
    EXPECT_EQ(hs, 10000);
    FrameInput a, b, c;
    ASSERT_TRUE(p.next(&a));
    EXPECT_TRUE(a.held == IN_UP && a.dt == 2 * TICK && a.presses == PRESS_SHOT && a.turn == 0);
    ASSERT_TRUE(p.next(&b));
    EXPECT_EQ(b.held, IN_UP | IN_DOWN | IN_LEFT | IN_RIGHT);
    EXPECT_FALSE(p.next(&c));
}

TEST(Replay, RefusesOtherFilesAndCutFrames)
{
    std::string bad = scratch("bad.rcr"), cut = scratch("cut.rcr");
    write_bytes(bad, "RCR4");
    Player p;
    Pov start;
    i32 hs;
    EXPECT_STREQ(p.open(bad.c_str(), &start, &hs), "not a RAYCASTR recording");
    write_bytes(cut, std::string("RCR2\0\0\x64\0\0\0\xC8\0\x28\0\0\0\x10\x27\0\0", 20) + "\x01\x01\x00\x05");
    Player q;
    ASSERT_EQ(q.open(cut.c_str(), &start, &hs), nullptr);
    FrameInput f;
    EXPECT_FALSE(q.next(&f)) << "a frame without its turn's high byte";
}

namespace {
// The frame loop's movement (game.cpp move): the mouse's turn, then the
// keys for the frame's time from the time of play so far.
struct Walker {
    World w{"DEMO.SCN"};
    Pov pov{w.scene->start_x << 16, w.scene->start_y << 16, w.scene->start_angle};
    ticks24_8 at = 0;
    void frame(const FrameInput &in)
    {
        turn_by(&pov, in.turn);
        move_for(&pov, in.held, at, in.dt, w.walls.get(), w.scene->cells, w.trig.get());
        at += in.dt;
    }
};

bool same(const Pov &a, const Pov &b) { return a.x == b.x && a.y == b.y && a.angle == b.angle; }
} // namespace

// 3000 frames of 1/256 tick to 8 ticks (2 to 4660 f/s), random keys and
// mouse turns through the demo maze's walls: every frame's time comes back
// to the unit, and the POV after each played frame is the one walked.
TEST(Replay, VaryingFrameTimesPlayBackToTheSamePov)
{
    std::string path = scratch("rc3.rcr");
    Walker live, played;
    Recorder r;
    ASSERT_EQ(r.create(path.c_str(), live.pov, 10000), 0);
    std::mt19937 rng(5);
    std::vector<Pov> walked;
    for (int f = 0; f < 3000; ++f) {
        u16 dt = (u16)(rng() % 4 ? 1 + rng() % 300 : 1 + rng() % (8 * TICK));
        FrameInput in{(u8)((rng() % 3 ? IN_UP : 0) | (rng() & (IN_ALL & ~IN_UP))), dt, 0, (i16)(rng() % 9 - 4)};
        r.put(in);
        live.frame(in);
        walked.push_back(live.pov);
    }
    ASSERT_TRUE(r.close());
    Player p;
    Pov start;
    i32 hs;
    ASSERT_EQ(p.open(path.c_str(), &start, &hs), nullptr);
    ASSERT_TRUE(same(start, played.pov));
    FrameInput in;
    size_t f = 0;
    for (; p.next(&in); ++f) {
        ASSERT_LT(f, walked.size());
        played.frame(in);
        ASSERT_TRUE(same(played.pov, walked[f])) << "frame " << f;
    }
    EXPECT_EQ(f, walked.size());
    EXPECT_EQ(played.at, live.at);
    EXPECT_GT(std::abs(played.pov.x - walked[0].x) + std::abs(played.pov.y - walked[0].y), 500 << 16)
        << "it went somewhere";
}

// An "RCR2" frame of n ticks moves as n whole ticks, each a step tested
// against the walls, as the program that recorded it did.
TEST(Replay, WholeTickFormatPlaysTickByTick)
{
    std::string path = scratch("rc2w.rcr");
    std::string header("RCR2\0\0\xE0\0\0\0\x20\x01\0\0\0\0\x10\x27\0\0", 20); // (224, 288), east
    std::string frames;
    for (int f = 0; f < 60; ++f)
        frames += std::string{(char)(f % 5 ? IN_UP : IN_UP | IN_RIGHT), (char)(1 + f % 4), 0, 0, 0};
    write_bytes(path, header + frames);
    Player p;
    Pov start;
    i32 hs;
    ASSERT_EQ(p.open(path.c_str(), &start, &hs), nullptr);
    Walker played, ticks;
    played.pov = ticks.pov = start;
    FrameInput in;
    int n = 0;
    for (; p.next(&in); ++n) {
        EXPECT_EQ(in.dt % TICK, 0u);
        played.frame(in);
        for (u32 t = 0; t < in.dt / TICK; ++t, ticks.at += TICK)
            move_for(&ticks.pov, in.held, ticks.at, TICK, ticks.w.walls.get(), ticks.w.scene->cells,
                     ticks.w.trig.get());
        ASSERT_TRUE(same(played.pov, ticks.pov)) << "frame " << n;
    }
    EXPECT_EQ(n, 60);
    EXPECT_GT(ticks.pov.x, 224 << 16);
}
