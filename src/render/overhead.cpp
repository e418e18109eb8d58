// overhead.cpp -- see overhead.h.
#include "render/overhead.h"
#include "seg.h"

// RAYCASTR.EXE: every function here in the variants segment (overhead.h),
// where calls among them are near; they call nothing outside it.

namespace {
// Palette indices of the map's colours.
struct OverheadColours {
    u8 style[STYLES + 1]; // 0: open floor
    u8 outside, x_ray, y_ray, no_hit, pov;
};

// Pixel coordinates are 16-bit: 16-bit arithmetic is the short code in
// RAYCASTR.EXE's one code segment.
FAR_CODE i16 to_pixel(i32 world) { return (i16)((world * OVERHEAD_SIDE) >> 12); } // floor, negatives too

FAR_CODE bool inside(i16 px, i16 py) { return (u16)px < (u16)OVERHEAD_SIDE && (u16)py < (u16)OVERHEAD_SIDE; }

FAR_CODE void plot(u8 FRAME *screen, i16 px, i16 py, u8 colour)
{
    screen[(u16)((OVERHEAD_Y + py) * VIEW_W + OVERHEAD_X + px)] = colour;
}

// Bresenham from (x0, y0) toward (x1, y1), stopping where it leaves the square.
FAR_CODE void line(u8 FRAME *screen, i16 x0, i16 y0, i16 x1, i16 y1, u8 colour)
{
    i16 dx = x1 > x0 ? x1 - x0 : x0 - x1, dy = y1 > y0 ? y0 - y1 : y1 - y0; // dy <= 0
    i16 sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1, err = dx + dy;
    while (inside(x0, y0)) {
        plot(screen, x0, y0, colour);
        if (x0 == x1 && y0 == y1) return;
        i16 e2 = (i16)(2 * err);
        if (e2 >= dy) err += dy, x0 += sx;
        if (e2 <= dx) err += dx, y0 += sy;
    }
}

FAR_CODE void grid(u8 FRAME *screen, const u8 *cells, const OverheadColours *c)
{
    for (u16 i = 0; i < VIEW_W * VIEW_H; ++i) screen[i] = c->outside;
    for (i16 py = 0; py < OVERHEAD_SIDE; ++py) {
        const u8 *row = cells + (u16)(py * MAP_CELLS / OVERHEAD_SIDE) * MAP_CELLS;
        for (i16 px = 0; px < OVERHEAD_SIDE; ++px)
            plot(screen, px, py, c->style[row[(u16)(px * MAP_CELLS / OVERHEAD_SIDE)]]);
    }
}

// Where column i's ray ended: its corrected distance back along the ray
// (distance / cos of the column's offset), from (x, y) at the ray's angle.
// 32-bit products (the cosines to 15 and 14 bits): within a unit, and a
// map pixel is 34.
FAR_CODE void ray(u8 FRAME *screen, const Slice &s, int i, const TrigTables AUX *t, i32 x, i32 y,
                  const OverheadColours *c)
{
    i32 length = ((i32)s.distance << 15) / (t->view_cos[i] >> 15); // cos >= cos 30 degrees: 15 bits
    i32 hx = x + ((length * (t->cosine[s.angle] >> 16)) >> 14), hy = y + ((length * (t->sine[s.angle] >> 16)) >> 14);
    u8 colour = !s.style ? c->no_hit : s.side ? c->y_ray : c->x_ray;
    line(screen, to_pixel(x), to_pixel(y), to_pixel(hx), to_pixel(hy), colour);
}

FAR_CODE u8 nearest_colour(const u8 *palette, int r, int g, int b)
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

FAR_CODE void colours(const u8 *palette, const u8 *flat, OverheadColours *c)
{
    // open floor dark grey, outside black, X rays yellow, Y rays cyan,
    // rays that hit nothing magenta, the POV red
    static const u8 RGB[6][3] = {{48, 48, 48}, {0, 0, 0}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}, {255, 0, 0}};
    u8 *out[6] = {&c->style[0], &c->outside, &c->x_ray, &c->y_ray, &c->no_hit, &c->pov};
    for (int k = 0; k < 6; ++k) *out[k] = nearest_colour(palette, RGB[k][0], RGB[k][1], RGB[k][2]);
    for (int s = 1; s <= STYLES; ++s) c->style[s] = flat[s];
}

} // namespace

extern "C" FAR_CODE void overhead_map(u8 FRAME *screen, const u8 *cells, const View *v, const TrigTables AUX *t, i32 x,
                                      i32 y, const u8 *palette, const u8 *flat)
{
    OverheadColours colour;
    const OverheadColours *c = &colour;
    colours(palette, flat, &colour);
    grid(screen, cells, c);
    for (int i = 0; i < VIEW_W; ++i) ray(screen, v->slice[i], i, t, x, y, c);
    i16 px = to_pixel(x), py = to_pixel(y);
    for (i16 dy = -1; dy <= 1; ++dy) line(screen, px - 1, py + dy, px + 1, py + dy, c->pov); // 3x3
}
