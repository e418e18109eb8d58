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

// Palette indices, the scene palette's nearest to the map's colours.
struct OverheadColours {
    u8 style[STYLES + 1]; // 1..16: the style's flat colour; 0: open floor
    u8 outside;           // the view around the square
    u8 x_ray, y_ray;      // a ray whose hit is an X wall (RayXZ won) / a Y wall (RayYZ)
    u8 no_hit;            // a ray that left the map
    u8 pov;               // the player
};

// flat: each style's flat colour (flat_color), flat[0] unused.
void overhead_colours(const u8 *palette, const u8 *flat, OverheadColours *c);

// Nearest palette index to (r, g, b), 8 bits each as in the PCX files.
u8 nearest_colour(const u8 *palette, int r, int g, int b);

// The map of `cells` with view `v` cast from (x, y) into the ScreenBuffer
// `screen` (VIEW_W x VIEW_H); t is bound to AUX.
void draw_overhead(u8 FRAME *screen, const u8 *cells, const View *v, const TrigTables AUX *t, i32 x, i32 y,
                   const OverheadColours *c);
