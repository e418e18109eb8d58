// dda.cpp -- the dda variant (variants.h): lodev's grid DDA in 16.16.  Its
// 386 twin is asm/dda.asm.
#include "variants/variants.h"
#include "variants/arith.h"

namespace {

// 64 units / |r| in 16.16 (r a 16.16 direction component), capped at
// FAR_LIMIT: |r| <= 2^9 gives at least 2^29 already.
i32 per_cell(i32 r)
{
    u32 m = (u32)abs32(r);
    return m <= (1u << 9) ? FAR_LIMIT : (i32)div_64_32((u64)1 << 38, m);
}

// units / |r| in 16.16 (units 0..64 to the first boundary), capped at
// FAR_LIMIT; units < |r| keeps the quotient below 2^32.
i32 first_boundary(i32 units, i32 r)
{
    u32 m = (u32)abs32(r);
    if ((u32)units >= m) return FAR_LIMIT;
    u32 q = div_64_32((u64)(u32)units << 32, m);
    return q > (u32)FAR_LIMIT ? FAR_LIMIT : (i32)q;
}

// The texture column (before the orientation) of a hit at 16.16 cross on
// the face of cell `cell` along the wall (map_y for an X wall, map_x for a
// Y wall): the cross's unit on that face, held to it.  The cross comes
// from the rounded perp * r, so a hit at a face's end may land a hair past
// it; it shows that end's column (the far end's 63, not the next face's 0),
// as the walk found this cell's face.  (The rounding moves it well under a
// unit: asm/dda.asm takes the difference modulo 256.)
u8 dda_column(fix16_16 cross, i32 cell)
{
    i32 u = (cross >> 16) - cell * CELL;
    return (u8)(u < 0 ? 0 : u >= TEX ? TEX - 1 : u);
}
} // namespace

// lodev's DDA in 16.16: ray direction = dir + plane * cameraX with |dir| = 1
// and |plane| = tan 30 degrees, cameraX = (i - 119.5) / 120.  sideDist and
// deltaDist are perpendicular distances (world units, 16.16), so the wall
// distance needs no fish-eye correction.  Both are capped at FAR_LIMIT
// (out of the map), so every sum stays below 2^30.

void gen_view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v, i32 *raw)
{
    const CameraTables *c = camera_tables();
    fix16_16 dir_x = (t->cosine[angle] + (1 << 13)) >> 14, dir_y = (t->sine[angle] + (1 << 13)) >> 14;
    for (int i = 0; i < VIEW_W; ++i) {
        fix16_16 cam16 = c->camera[i]; // tan30 * cameraX
        fix16_16 rdx = fits32(dir_x - (((i64)dir_y * cam16 + 0x8000) >> 16));
        fix16_16 rdy = fits32(dir_y + (((i64)dir_x * cam16 + 0x8000) >> 16));
        i32 map_x = x >> 6, map_y = y >> 6;
        bool east = rdx > 0, south = rdy > 0;
        // per-cell and first-boundary distances; 0 direction: never crosses
        i32 delta_x = FAR_LIMIT, delta_y = FAR_LIMIT, side_x = FAR_LIMIT, side_y = FAR_LIMIT;
        if (rdx) {
            delta_x = per_cell(rdx); // 64 units / |rdx|
            side_x = first_boundary(east ? (map_x + 1) * CELL - x : x - map_x * CELL, rdx);
        }
        if (rdy) {
            delta_y = per_cell(rdy);
            side_y = first_boundary(south ? (map_y + 1) * CELL - y : y - map_y * CELL, rdy);
        }
        u8 style = 0, col = 0;
        i32 perp = 0;
        bool y_wall = false;
        for (;;) {
            if (side_x < side_y) {
                if (side_x >= FAR_LIMIT) break;
                u8 f = w->xwall[map_y * MAP_CELLS + map_x + (east ? 1 : 0)];
                if (f) {
                    if (f == EDGE) break;
                    perp = side_x;
                    fix16_16 cross = fits32(((i64)y << 16) + (((i64)perp * rdy) >> 16));
                    col = dda_column(cross, map_y);
                    style = f, col = east ? col : (u8)(TEX - 1 - col);
                    break;
                }
                map_x += east ? 1 : -1;
                side_x += delta_x;
            } else {
                if (side_y >= FAR_LIMIT) break;
                u8 f = w->ywall[(map_y + (south ? 1 : 0)) * MAP_CELLS + map_x];
                if (f) {
                    if (f == EDGE) break;
                    perp = side_y;
                    y_wall = true;
                    fix16_16 cross = fits32(((i64)x << 16) + (((i64)perp * rdx) >> 16));
                    col = dda_column(cross, map_x);
                    style = f, col = south ? (u8)(TEX - 1 - col) : col;
                    break;
                }
                map_y += south ? 1 : -1;
                side_y += delta_y;
            }
        }
        i32 qa = angle + c->quarter[i];
        qa = qa < 0 ? qa + ANGLES : qa >= ANGLES ? qa - ANGLES : qa;
        finish_column(v, i, style, col, y_wall, (perp + 0x8000) >> 16, qa, raw);
    }
}
