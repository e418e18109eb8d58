// Recordings: the current format ("RCR2") keeps every control of a frame,
// and the first one ("RCRD", 3 bytes a frame) still plays.
#include <gtest/gtest.h>
#include <cstdio>
#include <string>
#include "game/replay.h"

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
    const FrameInput frames[] = {{IN_UP | IN_RUN, 2, PRESS_MAP, -300}, {IN_STRAFE_L | IN_STRAFE_R, 1, 0, 700}};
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
        EXPECT_EQ(got.ticks, f.ticks);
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
    EXPECT_TRUE(a.held == IN_UP && a.ticks == 2 && a.presses == PRESS_SHOT && a.turn == 0);
    ASSERT_TRUE(p.next(&b));
    EXPECT_EQ(b.held, IN_UP | IN_DOWN | IN_LEFT | IN_RIGHT);
    EXPECT_FALSE(p.next(&c));
}

TEST(Replay, RefusesOtherFilesAndCutFrames)
{
    std::string bad = scratch("bad.rcr"), cut = scratch("cut.rcr");
    write_bytes(bad, "RCR3");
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
