// config.h -- the engine's fixed dimensions and world conventions (docs/design.md).
#pragma once
#include "types.h"

constexpr int SCREEN_W = 320, SCREEN_H = 200;
// The 3-D viewport and where it sits.  RAYCASTR is 240x120 at (20, 40);
// the benchmark-only builds RC16080.EXE and RC320160.EXE (cmake) set
// RC_VIEW_W / RC_VIEW_H and centre their view, one table step per column.
#ifndef RC_VIEW_W
#define RC_VIEW_W 240
#define RC_VIEW_H 120
#endif
constexpr int VIEW_W = RC_VIEW_W, VIEW_H = RC_VIEW_H;
constexpr bool GAME_VIEW = VIEW_W == 240 && VIEW_H == 120;
constexpr int VIEW_X = GAME_VIEW ? 20 : (SCREEN_W - VIEW_W) / 2;
constexpr int VIEW_Y = GAME_VIEW ? 40 : (SCREEN_H - VIEW_H) / 2;
constexpr int FACE_W = 50, FACE_H = 45, FACE_FRAMES = 5;
constexpr int FACE_X = 266, FACE_Y = 133;

constexpr int MAP_BITS = 6, CELL_BITS = 6, TEX_BITS = 6; // log2 of the three below
constexpr int MAP_CELLS = 1 << MAP_BITS;                 // map is 64 x 64 cells
constexpr int CELL = 1 << CELL_BITS;                     // a cell is 64 units
constexpr int WORLD = MAP_CELLS * CELL;                  // 4096 units a side
constexpr int STYLES = 16;                               // wall styles 1..16
constexpr int TEX = 1 << TEX_BITS;                       // textures are 64 x 64

// Angles: 1/4 degree units, 1440 a turn; 0 faces east, angles grow south.
constexpr int ANGLES = 1440;
constexpr int DEG = ANGLES / 360; // 4 units a degree
constexpr int ANGLE_90 = ANGLES / 4, ANGLE_180 = ANGLES / 2, ANGLE_270 = 3 * ANGLES / 4;
constexpr int HALF_FOV = VIEW_W / 2; // column i: pov - 30 deg + i/4 (240 columns)

// Corrected distances are MIN_DISTANCE..MAX_DISTANCE-1: the map's diagonal
// (5793) is below the top, so no wall inside the map is clamped far away.
constexpr int MIN_DISTANCE = 10, MAX_DISTANCE = 6144;
static_assert(2LL * WORLD * WORLD < (MAX_DISTANCE - 1LL) * (MAX_DISTANCE - 1), "the map's diagonal is in range");
constexpr int MAX_HEIGHT = 1024;
