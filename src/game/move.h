// move.h -- how the keys move the POV (render/pov.h): the seed's HitTest
// and wall sliding, by the time a frame took, so that the view moves at the
// frame rate and its speed does not depend on it; the mouse's turn once per
// frame.
#pragma once
#include "render/cast.h"
#include "render/pov.h"

// Keys held during a frame: walk, turn, strafe (sideways, the view's angle
// kept), run (every step and turn twice).
enum : u8 { IN_UP = 1, IN_DOWN = 2, IN_LEFT = 4, IN_RIGHT = 8, IN_STRAFE_L = 16, IN_STRAFE_R = 32, IN_RUN = 64 };
constexpr u8 IN_ALL = 127;

// Time in play: timer ticks (18.2 Hz) in 24.8 fixed point, 1/256 tick =
// 256 counts of the PIT's 1193182 Hz (about 215 us).
typedef u32 ticks24_8;
constexpr ticks24_8 TICK = 256;
constexpr u32 PIT_PER_TIME = 65536 / TICK; // PIT counts a unit of ticks24_8

constexpr i32 MOVE_PER_TICK = 10;      // world units (about 2.8 cells/s)
constexpr i32 TURN_PER_TICK = 5 * DEG; // 5 degrees (91 degrees/s)
constexpr i32 CHECK_DIST = 48;         // closest approach to a wall (seed)

enum WallHit { NO_WALL, X_WALL, Y_WALL };

// The seed's HitTest: the nearer wall along `angle` from (x, y), if it is
// closer than CHECK_DIST.
WallHit hit_test(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle);

// `input` held for `dt`, from the time `at` of play (the sum of the frames'
// dt before).  A step is MOVE_PER_TICK * dt / TICK along each walking key's
// direction, rounded toward minus infinity to 1/65536 unit; the turn is the
// whole engine units TURN_PER_TICK * time / TICK reaches at at + dt less
// those at at, so its fractions are never lost or gained.  Time is taken a
// tick at most a step, each step tested against the walls: whole ticks
// move exactly as the seed's once-a-tick rule.  The POV never ends inside a
// solid cell or off the map.
void move_for(Pov *p, u8 input, ticks24_8 at, ticks24_8 dt, const WallMaps *w, const u8 *cells,
              const TrigTables AUX *t);

// The mouse's turn: `by` engine units (negative: left), once per frame.
void turn_by(Pov *p, i32 by);
