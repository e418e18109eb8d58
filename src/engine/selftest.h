// selftest.h -- /SELFTEST: one routine set (the 386 assembly) checked
// against another (the C++ reference) inside the program, on the loaded
// scene: whole Views (every Slice of >= 10,000 rays), and
// whole frames -- the View, all ScreenBuffer bytes and the present blit into
// video memory.
#pragma once
#include "engine/engine.h"
#include "engine/routines.h"

struct SelftestResult {
    u32 rays = 0; // rays (View columns) compared, VIEW_W a View
    u32 frames = 0;
    u32 mismatches = 0;       // Views and frame checks that differ
    Text first;               // the first few mismatches, one a line
    void (*poll)() = nullptr; // called before every View and frame (the program's Ctrl-Break check)
};

// Views from POVs every 8 cells over the whole map (cell centres, x and y
// boundaries, grid corners and off-grid points), six per POV so that their
// fans cover all 1440 angles (the axes and diagonals, and either side of
// them, included), for the seed's GenView and each precision variant's
// (fine: if its tables fit in memory; float: with an FPU).  Overwrites
// e->view (test's Views); allocates e->fine if it was not.
void selftest_rays(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r);

// `count` frames from POVs spread over the scene's open cells; each is
// drawn and presented by ref, then by test.  Then 27 draw_walls frames over
// synthetic Views with every slice height, at the scene's, the largest and
// the smallest height scale (it is restored).  All this under the scene's
// render plan (effects.h), then count / 6 frames under each other effect set
// of selftest.cpp's SETS that the engine can plan (the lit ones need the
// colormap: Engine::room_for), with the 27 wall frames for each wall drawer
// not yet covered.  The scene's plan is restored.  Needs video memory (mode 13h in
// DOS); leaves e->routines as it found it.
void selftest_frames(Engine *e, const Routines &ref, const Routines &test, int count, SelftestResult *r);

// "SELFTEST: 16128 rays, 60 frames, 0 mismatches"
Text selftest_summary(const SelftestResult &r);
