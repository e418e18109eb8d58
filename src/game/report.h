// report.h -- the seed's performance report, printed after the frame loop.
#pragma once
#include "game/move.h"
#include "engine/engine.h"

// What the frame loop measured.  Memory is the largest free DOS block when
// the walk starts and when it ends, in KB; ticks are 18.2 Hz BIOS ticks.
// startup: plat::clock() (1193182 Hz since game_main opened the timer) when
// the first frame was on the screen; vsync: whether each present raced the
// beam (its cost: /BENCH against /BENCH /VSYNC); shown: the frames that
// reached the screen (at most one a refresh: Beam).
// paused: ticks spent in Pause, which `ticks` (and so the frame rate) leaves out.
struct Stats {
    u32 memory_kb, frames, ticks, memory_end_kb;
    u32 shown = 0;
    u32 paused = 0;
    u32 startup = 0;
    bool vsync = false;
};

// "Raycasting Performance" ... "Memory at end", "Start-up", "Retrace",
// "Paused" (only after a pause), then,
// with `stages`, the milliseconds per frame of each stage (cast, fill,
// walls, present).
void report(const Stats &s, const Pov &pov, const StageTimes *stages);
