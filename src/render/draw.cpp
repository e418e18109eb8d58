// draw.cpp -- see draw.h.
#include "render/draw.h"

// Four rows a turn: the seed unrolls this loop too (its Figure 4).
void draw_slice(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step)
{
    for (; rows >= 4; rows -= 4, dst += 4 * VIEW_W) {
        dst[0] = texcol[offset >> 16];
        offset += step;
        dst[VIEW_W] = texcol[offset >> 16];
        offset += step;
        dst[2 * VIEW_W] = texcol[offset >> 16];
        offset += step;
        dst[3 * VIEW_W] = texcol[offset >> 16];
        offset += step;
    }
    for (; rows > 0; --rows, dst += VIEW_W, offset += step) *dst = texcol[offset >> 16];
}

// draw_slice with every texel looked up in the colormap row `row`.
void draw_slice_lit(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step, const light_u8 *row)
{
    for (; rows >= 4; rows -= 4, dst += 4 * VIEW_W) {
        dst[0] = row[texcol[offset >> 16]];
        offset += step;
        dst[VIEW_W] = row[texcol[offset >> 16]];
        offset += step;
        dst[2 * VIEW_W] = row[texcol[offset >> 16]];
        offset += step;
        dst[3 * VIEW_W] = row[texcol[offset >> 16]];
        offset += step;
    }
    for (; rows > 0; --rows, dst += VIEW_W, offset += step) *dst = row[texcol[offset >> 16]];
}

static void flat_column(u8 FRAME *dst, i32 rows, u8 color)
{
    for (i32 r = 0; r < rows; ++r) dst[r * VIEW_W] = color;
}

void fill_floor_ceiling(u8 FRAME *screen, const View *v, const i16 *height, i16 *rows, u8 ceiling, u8 floor)
{
    for (int i = 0; i < VIEW_W; ++i) {
        i32 r = height[v->slice[i].distance], was = rows[i];
        rows[i] = (i16)r;
        if (r >= was || r >= VIEW_H) continue;
        if (was > VIEW_H) was = VIEW_H;
        i32 was_top = (VIEW_H - was) >> 1, top = (VIEW_H - r) >> 1;
        flat_column(screen + was_top * VIEW_W + i, top - was_top, ceiling);
        flat_column(screen + (top + r) * VIEW_W + i, was_top + was - top - r, floor);
    }
}

// A slice of height h is centred on the view; one taller than the view is
// clipped by starting its texture at the first visible row's texel
// (skip * step: computed, not accumulated, so nothing drifts).
static void draw_column(const Slice &c, int i, const HeightTables *h, const u8 AUX *textures, u8 FRAME *screen)
{
    i32 rows = h->height[c.distance];
    fix16_16 step = h->scale[rows];
    i32 top = (VIEW_H - rows) >> 1; // < 0: clipped
    fix16_16 offset = 0;
    if (top < 0) {
        offset = -top * step;
        rows = VIEW_H;
        top = 0;
    }
    if (!c.style) { // nothing hit: void
        for (i32 r = top; r < top + rows; ++r) screen[r * VIEW_W + i] = 0;
        return;
    }
    const u8 AUX *tex = textures + (u32)(c.style - 1) * TEXTURE_BYTES + c.texcol * TEX;
    draw_slice(screen + top * VIEW_W + i, tex, rows, offset, step);
}

void draw_walls(const View *v, const HeightTables *h, const u8 AUX *textures, u8 FRAME *screen)
{
    for (int i = 0; i < VIEW_W; ++i) draw_column(v->slice[i], i, h, textures, screen);
}

void walls_textured(const View *v, const HeightTables *h, const WallPaint *p)
{
    draw_walls(v, h, p->textures, p->screen);
}

// The visible rows of column c's slice: *top and the count.
static i32 visible(const Slice &c, const HeightTables *h, i32 *top)
{
    i32 rows = h->height[c.distance];
    *top = (VIEW_H - rows) >> 1;
    if (*top >= 0) return rows;
    *top = 0;
    return VIEW_H;
}

// Distances from LIGHT_LEVELS * 128 on (shading) share the darkest level.
static const light_u8 *light_row(const Slice &c, const WallPaint *p)
{
    u32 level = (u32)c.distance >> p->shift;
    return p->cmap + ((level < LIGHT_LEVELS ? level : LIGHT_LEVELS) + (c.side & p->side_mask)) * 256;
}

void walls_textured_lit(const View *v, const HeightTables *h, const WallPaint *p)
{
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &c = v->slice[i];
        fix16_16 step = h->scale[h->height[c.distance]];
        i32 top = (VIEW_H - h->height[c.distance]) >> 1;
        fix16_16 offset = top < 0 ? -top * step : 0;
        i32 rows = visible(c, h, &top);
        u8 FRAME *dst = p->screen + top * VIEW_W + i;
        if (!c.style) { // void, as draw_column
            for (i32 r = 0; r < rows; ++r) dst[r * VIEW_W] = 0;
            continue;
        }
        const u8 AUX *tex = p->textures + (u32)(c.style - 1) * TEXTURE_BYTES + c.texcol * TEX;
        draw_slice_lit(dst, tex, rows, offset, step, light_row(c, p));
    }
}

void walls_flat(const View *v, const HeightTables *h, const WallPaint *p)
{
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &c = v->slice[i];
        i32 top, rows = visible(c, h, &top);
        flat_column(p->screen + top * VIEW_W + i, rows, p->flat[c.style]);
    }
}

void walls_flat_lit(const View *v, const HeightTables *h, const WallPaint *p)
{
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &c = v->slice[i];
        i32 top, rows = visible(c, h, &top);
        flat_column(p->screen + top * VIEW_W + i, rows, light_row(c, p)[p->flat[c.style]]);
    }
}
