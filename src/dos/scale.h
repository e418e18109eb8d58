// scale.h (DOS) -- the compiled wall scalers (after Wolfenstein 3-D's
// BuildCompScale in WL_SCALE.C) that asm/draw.asm calls.
#pragma once
#include "render/tables.h"

// The scalers (the plain set, or with `lit` the lit set asm_walls_lit_* call)
// can serve h's heights: built at the set's first frame, the clipped ones
// again for each new height scale.  false: draw with C++.
bool scalers_usable(const HeightTables *h, bool lit);
