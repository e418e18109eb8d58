// replay.cpp -- see replay.h.
#include "game/replay.h"

namespace {
struct Leg {
    u8 held;
    u16 frames;
};

// Traced on the demo maze from its start (224, 288) facing east.
constexpr Leg BENCH_PATH[] = {
    {IN_UP, 186},                          // down the north corridor, 60 cells of it ahead
    {IN_RIGHT, 18},                        // face south, into the side corridor
    {IN_UP, 52},    {IN_LEFT, 18},         // face east, into the pillared hall
    {IN_UP, 70},    {IN_RIGHT, 9},         // diagonal run into a corner: slides along it
    {IN_UP, 40},    {IN_LEFT, 27},         // face north, close to the wall
    {IN_UP, 30},    {IN_RIGHT, 36},        // about turn
    {IN_UP, 60},    {IN_LEFT | IN_UP, 40}, // curve while walking
    {IN_DOWN, 20},                         // back off
    {IN_RIGHT, 72},                        // a full turn on the spot
};
constexpr u8 MAGIC[4] = {'R', 'C', 'R', '2'};
constexpr u8 MAGIC_V1[4] = {'R', 'C', 'R', 'D'};
constexpr u8 V1_HELD = IN_UP | IN_DOWN | IN_LEFT | IN_RIGHT;
} // namespace

bool bench_input(u32 frame, FrameInput *in)
{
    for (const Leg &leg : BENCH_PATH) {
        if (frame < leg.frames) {
            *in = FrameInput{leg.held, 1, 0, 0};
            return true;
        }
        frame -= leg.frames;
    }
    return false;
}

i32 Recorder::create(const char *name, const Pov &start, i32 height_scale)
{
    i32 err = out_.create(name);
    if (err) return err;
    for (u8 b : MAGIC) out_.put(b);
    put32((u32)start.x);
    put32((u32)start.y);
    put32((u32)start.angle);
    put32((u32)height_scale);
    return 0;
}

void Recorder::put32(u32 v)
{
    out_.put16((u16)v);
    out_.put16((u16)(v >> 16));
}

void Recorder::put(const FrameInput &in)
{
    out_.put(in.held);
    out_.put(in.ticks);
    out_.put(in.presses);
    out_.put16((u16)in.turn);
}

bool Player::get32(u32 *v)
{
    *v = 0;
    for (int i = 0; i < 4; ++i) {
        int b = in_.get();
        if (b < 0) return false;
        *v |= (u32)b << (8 * i);
    }
    return true;
}

const char *Player::open(const char *name, Pov *start, i32 *height_scale)
{
    i32 err = in_.open(name);
    if (err) return file_error_text(err);
    u8 magic[4];
    for (u8 &b : magic) b = (u8)in_.get();
    bool v2 = true, v1 = true;
    for (int i = 0; i < 4; ++i) v2 = v2 && magic[i] == MAGIC[i], v1 = v1 && magic[i] == MAGIC_V1[i];
    if (!v1 && !v2) return "not a RAYCASTR recording";
    v1_ = v1;
    u32 x, y, a, hs;
    if (!get32(&x) || !get32(&y) || !get32(&a) || !get32(&hs)) return "truncated recording";
    if ((x >> 16) >= (u32)WORLD || (y >> 16) >= (u32)WORLD || a >= (u32)ANGLES) return "start outside the map";
    if ((i32)hs < HEIGHT_SCALE_MIN || (i32)hs > HEIGHT_SCALE_MAX) return "bad height scale";
    *start = Pov{(fix16_16)x, (fix16_16)y, (i32)a};
    *height_scale = (i32)hs;
    return nullptr;
}

bool Player::next(FrameInput *in)
{
    int held = in_.get(), ticks = in_.get(), presses = in_.get();
    if (presses < 0) return false;
    int lo = v1_ ? 0 : in_.get(), hi = v1_ ? 0 : in_.get();
    if (hi < 0) return false; // a frame cut short
    *in = FrameInput{(u8)(held & (v1_ ? V1_HELD : IN_ALL)), (u8)ticks, (u8)presses, (i16)(u16)(lo | hi << 8)};
    return true;
}
