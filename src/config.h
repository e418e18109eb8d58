// config.h -- the engine's fixed dimensions (see docs/design.md).
#pragma once
#include "types.h"

constexpr int SCREEN_W = 320, SCREEN_H = 200;
constexpr int VIEW_W = 240, VIEW_H = 120;            // the 3-D viewport ...
constexpr int VIEW_X = 20, VIEW_Y = 40;              // ... and where it sits
constexpr int FACE_W = 50, FACE_H = 45, FACE_FRAMES = 5;
constexpr int FACE_X = 266, FACE_Y = 133;

constexpr int MAP_CELLS = 64;                        // map is 64 x 64 cells
constexpr int CELL = 64;                             // a cell is 64 units
constexpr int WORLD = MAP_CELLS * CELL;              // 4096 units a side
constexpr int STYLES = 16;                           // wall styles 1..16
constexpr int TEX = 64;                              // textures are 64 x 64

// Angles: 1/4 degree units, 1440 a turn; 0 faces east, angles grow south.
constexpr int ANGLES = 1440;
constexpr int DEG = ANGLES / 360;                    // 4 units a degree
constexpr int ANGLE_90 = ANGLES / 4, ANGLE_180 = ANGLES / 2, ANGLE_270 = 3 * ANGLES / 4;
constexpr int HALF_FOV = 30 * DEG;                   // column i: pov - 30 deg + i/4

constexpr int MIN_DISTANCE = 10, MAX_DISTANCE = 2048;
constexpr int MAX_HEIGHT = 1024;
