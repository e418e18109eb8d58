// move.h -- how the keys move the POV (render/pov.h): the seed's HitTest
// and wall sliding, applied once per timer tick so speed does not depend on
// the frame rate; the mouse's turn once per frame.
#pragma once
#include "render/cast.h"
#include "render/pov.h"

// Keys held during a tick: walk, turn, strafe (sideways, the view's angle
// kept), run (every step and turn twice).
enum : u8 { IN_UP = 1, IN_DOWN = 2, IN_LEFT = 4, IN_RIGHT = 8, IN_STRAFE_L = 16, IN_STRAFE_R = 32, IN_RUN = 64 };
constexpr u8 IN_ALL = 127;

constexpr i32 MOVE_PER_TICK = 10;      // world units (about 2.8 cells/s)
constexpr i32 TURN_PER_TICK = 5 * DEG; // 5 degrees (91 degrees/s)
constexpr i32 CHECK_DIST = 48;         // closest approach to a wall (seed)

enum WallHit { NO_WALL, X_WALL, Y_WALL };

// The seed's HitTest: the nearer wall along `angle` from (x, y), if it is
// closer than CHECK_DIST.
WallHit hit_test(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle);

// One tick of input.  The POV never ends inside a solid cell or off the map.
void move_tick(Pov *p, u8 input, const WallMaps *w, const u8 *cells, const TrigTables AUX *t);

// The mouse's turn: `by` engine units (negative: left), once per frame.
void turn_by(Pov *p, i32 by);
