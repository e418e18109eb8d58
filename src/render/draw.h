// draw.h -- DrawFrame: floor, ceiling and texture-mapped wall slices into
// the 240x120 ScreenBuffer (FRAME segment).
#pragma once
#include "render/cast.h"
#include "render/effects.h"

// Textures: style s (1..16) at (s-1) * 4096 in the AUX segment, stored
// column-major (texel (col, row) at col * 64 + row) so a slice reads one
// contiguous 64-byte column.
constexpr u32 TEXTURE_BYTES = TEX * TEX;

// One wall slice: `rows` screen rows from dst (stride VIEW_W), texel
// offset 16.16 starting at `offset` and advancing by `step` per row.
void draw_slice(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step);

// Ceiling and floor around this frame's slices, column by column, only
// where they can have changed.  rows[i] is the height of column i's slice
// in the ScreenBuffer (taller than the view when clipped; VIEW_H: not
// known); above and below it the buffer holds ceiling and floor already.
// Slices are centred, so a taller slice covers a shorter one's rows: only
// a column whose slice shrank below the view's height gets ceiling from the
// old top to the new one and floor from the new bottom to the old.  Walking
// forward, nothing; rows[i] becomes this frame's.
void fill_floor_ceiling(u8 FRAME *screen, const View *v, const i16 *height, i16 *rows, u8 ceiling, u8 floor);

// DrawFrame in two parts: the floor/ceiling fill, then every column's slice.
void draw_walls(const View *v, const HeightTables *h, const u8 AUX *textures, u8 FRAME *screen);

// The wall drawers of the render plan (effects.h), all over the same slice
// geometry as draw_walls:
//   walls_textured      draw_walls (the texels as loaded)
//   walls_textured_lit  each texel through the slice's colormap row
//   walls_flat          the style's flat colour, void 0
//   walls_flat_lit      the flat colour through the slice's colormap row
// A lit slice uses row min(distance >> p->shift, LIGHT_LEVELS) + (side &
// p->side_mask).
void walls_textured(const View *v, const HeightTables *h, const WallPaint *p);
void walls_textured_lit(const View *v, const HeightTables *h, const WallPaint *p);
void walls_flat(const View *v, const HeightTables *h, const WallPaint *p);
void walls_flat_lit(const View *v, const HeightTables *h, const WallPaint *p);
void draw_slice_lit(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step, const light_u8 *row);
