// overhead.h -- the overhead map (Tab in play, /MAP:file.pcx): the 64x64
// grid of styles, the POV, and the View's rays from the POV to their hits,
// drawn into the ScreenBuffer in place of the 3-D view, as the seed's
// figures show RayXZ and RayYZ over the grid.
#pragma once
#include "render/cast.h"

// The map is a square of OVERHEAD_SIDE pixels centred in the view: world
// unit w is pixel (w * OVERHEAD_SIDE) >> 12 (120 pixels: 1.875 a cell).
constexpr int OVERHEAD_SIDE = VIEW_W < VIEW_H ? VIEW_W : VIEW_H;
constexpr int OVERHEAD_X = (VIEW_W - OVERHEAD_SIDE) / 2, OVERHEAD_Y = (VIEW_H - OVERHEAD_SIDE) / 2;

// The map of `cells` with view `v` cast from (x, y) into the ScreenBuffer
// `screen` (VIEW_W x VIEW_H); t is bound to AUX.  Its colours are the
// nearest of `palette` (8-bit RGB) to the map's: open floor dark grey,
// outside the square black, X-wall rays (RayXZ won) yellow, Y-wall rays
// cyan, rays that left the map magenta, the POV red; a solid cell is its
// style's flat colour, flat[style] (flat_color).
extern "C" void overhead_map(u8 FRAME *screen, const u8 *cells, const View *v, const TrigTables AUX *t, i32 x, i32 y,
                             const u8 *palette, const u8 *flat);

// RAYCASTR.EXE's .text has no room for overhead_map: it is compiled into
// the variants segment and called far through asm/overhead.asm's near entry.
#if defined(RC_DOS)
extern "C" void asm_overhead_map(u8 FRAME *screen, const u8 *cells, const View *v, const TrigTables AUX *t, i32 x,
                                 i32 y, const u8 *palette, const u8 *flat);
#define RC_OVERHEAD_MAP asm_overhead_map
#else
#define RC_OVERHEAD_MAP overhead_map
#endif
