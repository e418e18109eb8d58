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
// "RCR" and the version's letter, as get32 reads them: "RCRD" (1), "RCR2",
// "RCR3" (Recorder's).
constexpr u32 magic(char v) { return 'R' | 'C' << 8 | 'R' << 16 | (u32)v << 24; }
static_assert(TICK == 256, "a whole-tick format's ticks byte is dt's high byte");
constexpr u8 V1_HELD = IN_UP | IN_DOWN | IN_LEFT | IN_RIGHT;
} // namespace

bool bench_input(u32 frame, FrameInput *in)
{
    for (const Leg &leg : BENCH_PATH) {
        if (frame < leg.frames) {
            *in = FrameInput{leg.held, TICK, 0, 0};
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
    put32(magic('3'));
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
    out_.put16(in.dt);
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
    u32 m = 0;
    get32(&m);
    version_ = m == magic('D') ? 1 : m == magic('2') ? 2 : m == magic('3') ? 3 : 0;
    if (!version_) return "not a RAYCASTR recording";
    u32 x, y, a, hs;
    if (!get32(&x) || !get32(&y) || !get32(&a) || !get32(&hs)) return "truncated recording";
    if ((x >> 16) >= (u32)WORLD || (y >> 16) >= (u32)WORLD || a >= (u32)ANGLES) return "start outside the map";
    if ((i32)hs < HEIGHT_SCALE_MIN || (i32)hs > HEIGHT_SCALE_MAX) return "bad height scale";
    *start = Pov{(fix16_16)x, (fix16_16)y, (i32)a};
    *height_scale = (i32)hs;
    return nullptr;
}

// In field order; every byte read is checked at the end (get: -1 at the
// end of the file, which a frame cut short reaches).  A whole-tick format's
// ticks byte is dt's high byte (dt = ticks * TICK).
bool Player::next(FrameInput *in)
{
    int held = in_.get(), dt_lo = version_ == 3 ? in_.get() : 0, dt_hi = in_.get(), presses = in_.get();
    int lo = version_ > 1 ? in_.get() : 0, hi = version_ > 1 ? in_.get() : 0;
    if ((held | dt_lo | dt_hi | presses | lo | hi) < 0) return false;
    *in = FrameInput{(u8)(held & (version_ == 1 ? V1_HELD : IN_ALL)), (u16)(dt_lo | dt_hi << 8), (u8)presses,
                     (i16)(u16)(lo | hi << 8)};
    return true;
}
