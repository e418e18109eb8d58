// tables.h -- fixed-point trig, step, height and scale tables.
//
// All of them are computed with integer arithmetic only (a Q62 Taylor
// series, see tables.cpp), so RAYCASTR.EXE and the host build hold the same
// bits without a floating-point unit or a maths library.  build_trig takes
// about 60 ms at 3000 cycles (docs/performance.md, start-up).
#pragma once
#include "base/config.h"
#include "seg.h"

// The trig tables fill one far segment (AUX while casting or moving):
// six tables of 1440 entries (index: angle in 1/4 degrees, 0..1439) and one
// of 240 (index: view column), 4 bytes each: 35,520 bytes.
struct TrigTables {
    fix2_30 sine[ANGLES];     // sin a
    fix2_30 cosine[ANGLES];   // cos a
    fix16_16 xstep_y[ANGLES]; // XZ ray: y advance per 64-unit x step, 64 sin/|cos|; 0 at 90/270
    fix16_16 ystep_x[ANGLES]; // YZ ray: x advance per 64-unit y step, 64 cos/|sin|; 0 at 0/180
    fix16_16 sec_abs[ANGLES]; // XZ ray length per unit of x: 1/|cos|; 0 at 90/270
    fix16_16 csc_abs[ANGLES]; // YZ ray length per unit of y: 1/|sin|; 0 at 0/180
    fix2_30 view_cos[VIEW_W]; // fish-eye correction: cos((i - 120) / 4 degrees)
};
static_assert(sizeof(TrigTables) <= 0x10000, "trig tables must fit one segment");

// Height tables (DGROUP): the slice height of each perpendicular distance
// 0..MAX_DISTANCE in world units (6145 of 2 bytes), and the texture step of
// each height 0..MAX_HEIGHT (1025 of 4 bytes), which depends on the height
// alone: 16 KB.
struct HeightTables {
    i32 height_scale;               // wall height at distance 1 (seed: 10000)
    i16 height[MAX_DISTANCE + 1];   // index distance: slice height in rows, <= MAX_HEIGHT
    fix16_16 scale[MAX_HEIGHT + 1]; // index height: texel rows per screen row, 64/height
};

constexpr i32 HEIGHT_SCALE_DEFAULT = 10000, HEIGHT_SCALE_STEP = 1000;
constexpr i32 HEIGHT_SCALE_MIN = 1000, HEIGHT_SCALE_MAX = 20000;

void build_trig(TrigTables AUX *t);
// The same tables angle by angle, eight times the work: what build_trig
// must equal bit for bit (test_tables); RAYCASTR.EXE does not link it.
void build_trig_reference(TrigTables AUX *t);
void build_heights(HeightTables *h, i32 height_scale);

// sin and cos of an angle in engine units as Q62 magnitudes with signs,
// exposed for the table tests.
void sin_cos_q62(i32 angle, i64 *sin_q62, i64 *cos_q62);

// The same for an angle in units of 1/per_turn of a turn (per_turn a
// multiple of 8), e.g. 11520 for 1/32 degree (the precision variants).
void sin_cos_q62_n(i32 angle, i32 per_turn, i64 *sin_q62, i64 *cos_q62);
