// pov.h -- the point of view a frame is cast from.
#pragma once
#include "types.h"

struct Pov {
    fix16_16 x, y; // world units; the view is cast from the integer part
    i32 angle;     // engine units, 0..1439
};
