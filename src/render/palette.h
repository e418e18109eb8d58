// palette.h -- the fixed UI colours of the shared palette (docs/textures.md).
#pragma once
#include "types.h"

namespace pal {
constexpr u8 BACKGROUND = 1, BEVEL_LIGHT = 15, BEVEL_DARK = 2;
}
