// overhead.cpp -- see overhead.h.
#include "render/overhead.h"

namespace {
i32 to_pixel(i32 world) { return (world * OVERHEAD_SIDE) >> 12; } // floor, negatives too

void plot(u8 FRAME *screen, i32 px, i32 py, u8 colour)
{
    screen[(OVERHEAD_Y + py) * VIEW_W + OVERHEAD_X + px] = colour;
}

bool inside(i32 px, i32 py) { return (u32)px < (u32)OVERHEAD_SIDE && (u32)py < (u32)OVERHEAD_SIDE; }

// Bresenham from (x0, y0) toward (x1, y1), stopping where it leaves the square.
void line(u8 FRAME *screen, i32 x0, i32 y0, i32 x1, i32 y1, u8 colour)
{
    i32 dx = x1 > x0 ? x1 - x0 : x0 - x1, dy = y1 > y0 ? y0 - y1 : y1 - y0; // dy <= 0
    i32 sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1, err = dx + dy;
    for (;;) {
        if (!inside(x0, y0)) return;
        plot(screen, x0, y0, colour);
        if (x0 == x1 && y0 == y1) return;
        i32 e2 = 2 * err;
        if (e2 >= dy) err += dy, x0 += sx;
        if (e2 <= dx) err += dx, y0 += sy;
    }
}

void grid(u8 FRAME *screen, const u8 *cells, const OverheadColours *c)
{
    for (i32 i = 0; i < VIEW_W * VIEW_H; ++i) screen[i] = c->outside;
    for (i32 py = 0; py < OVERHEAD_SIDE; ++py) {
        const u8 *row = cells + py * MAP_CELLS / OVERHEAD_SIDE * MAP_CELLS;
        for (i32 px = 0; px < OVERHEAD_SIDE; ++px) plot(screen, px, py, c->style[row[px * MAP_CELLS / OVERHEAD_SIDE]]);
    }
}

// Where column i's ray ended: its corrected distance back along the ray
// (distance / cos of the column's offset), from (x, y) at the ray's angle.
// 32-bit products (the cosines to 15 and 14 bits): within a unit, and a
// map pixel is 34.
void ray(u8 FRAME *screen, const Slice &s, int i, const TrigTables AUX *t, i32 x, i32 y, const OverheadColours *c)
{
    i32 length = ((i32)s.distance << 15) / (t->view_cos[i] >> 15); // cos >= cos 30 degrees: 15 bits
    i32 hx = x + ((length * (t->cosine[s.angle] >> 16)) >> 14), hy = y + ((length * (t->sine[s.angle] >> 16)) >> 14);
    u8 colour = !s.style ? c->no_hit : s.side ? c->y_ray : c->x_ray;
    line(screen, to_pixel(x), to_pixel(y), to_pixel(hx), to_pixel(hy), colour);
}
} // namespace

u8 nearest_colour(const u8 *palette, int r, int g, int b)
{
    u8 best = 0;
    i32 best_d = 0x7FFFFFFF;
    for (int i = 0; i < 256; ++i) {
        i32 dr = palette[3 * i] - r, dg = palette[3 * i + 1] - g, db = palette[3 * i + 2] - b;
        i32 d = dr * dr + dg * dg + db * db;
        if (d < best_d) best_d = d, best = (u8)i;
    }
    return best;
}

void overhead_colours(const u8 *palette, const u8 *flat, OverheadColours *c)
{
    // open floor dark grey, outside black, X rays yellow, Y rays cyan,
    // rays that hit nothing magenta, the POV red
    static const u8 RGB[6][3] = {{48, 48, 48}, {0, 0, 0}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}, {255, 0, 0}};
    u8 *out[6] = {&c->style[0], &c->outside, &c->x_ray, &c->y_ray, &c->no_hit, &c->pov};
    for (int k = 0; k < 6; ++k) *out[k] = nearest_colour(palette, RGB[k][0], RGB[k][1], RGB[k][2]);
    for (int s = 1; s <= STYLES; ++s) c->style[s] = flat[s];
}

void draw_overhead(u8 FRAME *screen, const u8 *cells, const View *v, const TrigTables AUX *t, i32 x, i32 y,
                   const OverheadColours *c)
{
    grid(screen, cells, c);
    for (int i = 0; i < VIEW_W; ++i) ray(screen, v->slice[i], i, t, x, y, c);
    i32 px = to_pixel(x), py = to_pixel(y);
    for (i32 dy = -1; dy <= 1; ++dy)
        for (i32 dx = -1; dx <= 1; ++dx)
            if (inside(px + dx, py + dy)) plot(screen, px + dx, py + dy, c->pov);
}
