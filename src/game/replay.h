// replay.h -- what the frame loop applies each frame, wherever it comes from:
// the keyboard and timer, a /RECORD file played back with /PLAY, or the
// fixed /BENCH path.  Applying the same FrameInputs from the same POV gives
// the same frames, which makes recorded demos and the benchmark
// deterministic.
#pragma once
#include "game/move.h"
#include "base/reader.h"

enum : u8 { PRESS_PLUS = 1, PRESS_MINUS = 2, PRESS_SHOT = 4, PRESS_MAP = 8 };

struct FrameInput {
    u8 held;    // IN_* (move.h) during this frame's time
    u16 dt;     // the time of movement this frame, ticks24_8 (move.h)
    u8 presses; // PRESS_* keys pressed since the last frame
    i16 turn;   // the mouse's turn this frame, engine units (turn_by)
};

// The /BENCH path through the demo maze: a 60-cell corridor, a turn into a
// side corridor, a hall, diagonal runs into walls (sliding), full turns.
// One tick (TICK) a frame.  Returns false after the last frame.
bool bench_input(u32 frame, FrameInput *in);

// Recording file: "RCR3", start POV (x, y 16.16, angle), height scale
// (4 bytes each, little-endian), then 6 bytes a frame: held, dt (16 bits,
// ticks24_8), presses, turn (16 bits).  Player also plays the earlier
// formats, whose frames moved by whole timer ticks (dt = ticks * TICK):
// "RCR2", the same header, then 5 bytes a frame: held, ticks, presses,
// turn; and the first, "RCRD", 3 bytes a frame (held of the arrows only,
// ticks, presses; no turn).
class Recorder {
public:
    i32 create(const char *name, const Pov &start, i32 height_scale); // 0 or DOS error
    void put(const FrameInput &in);
    bool close() { return out_.close(); }
    const char *error_text() const { return out_.error_text(); }

private:
    void put32(u32 v);
    Writer out_;
};

class Player {
public:
    // nullptr, or why the file cannot be played.
    const char *open(const char *name, Pov *start, i32 *height_scale);
    bool next(FrameInput *in); // false at the end of the recording
private:
    bool get32(u32 *v);
    Reader in_;
    u8 version_ = 3; // 1 "RCRD", 2 "RCR2", 3 "RCR3"
};
