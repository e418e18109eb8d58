// selftest.h -- /SELFTEST: one routine set (the 386 assembly) checked
// against another (the C++ reference) inside the program, on the loaded
// scene: every AxisHit field of >= 10,000 ray cases, and whole frames --
// the View, all ScreenBuffer bytes and the present blit into video memory.
#pragma once
#include "engine.h"
#include "routines.h"

struct SelftestResult {
    u32 rays = 0;          // (POV, angle) cases, each casting ray_xz and ray_yz
    u32 frames = 0;
    u32 mismatches = 0;    // ray cases and frame checks that differ
    Text first;            // the first few mismatches, one a line
};

// Ray cases: grid positions, x and y boundaries and grid corners over the
// whole map, at every 45-degree class, one engine step either side of it,
// and a sweep of all angles.
void selftest_rays(const Engine *e, const Routines &ref, const Routines &test, SelftestResult *r);

// `count` frames from POVs spread over the scene's open cells; each is
// drawn and presented by ref, then by test.  Needs video memory (mode 13h in
// DOS); leaves active_routines as it found it.
void selftest_frames(Engine *e, const Routines &ref, const Routines &test, int count, SelftestResult *r);

// "SELFTEST: 16128 rays, 60 frames, 0 mismatches"
Text selftest_summary(const SelftestResult &r);
