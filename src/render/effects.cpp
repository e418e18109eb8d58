// effects.cpp -- see effects.h.
#include "render/effects.h"
#include "base/scene.h"

void plan_light(u32 effects, WallPaint *p)
{
    p->shift = effects & (FX_SHADING | FX_FOG) ? LIGHT_SHIFT : NO_LIGHT_SHIFT;
    p->side_mask = effects & FX_SIDELIGHT ? 1 : 0;
}

namespace {
// The fog colour: ramp 0 (grey) at shade 11, RGB 162 162 162 (docs/textures.md).
constexpr u8 FOG_COLOR = 16 + 11;

// Each level takes FALLOFF/16 of the light, so that the first level (two
// cells away, or a Y wall with sidelight) is plainly darker and level 8
// (16 cells) is black, or all fog.
constexpr int FALLOFF = 2;

// What is left of the light at level k, in 16ths: 16 at level 0.
int light_left(int k)
{
    int left = LIGHT_LEVELS - FALLOFF * k;
    return left < 0 ? 0 : left;
}

u8 darker(int c, int k)
{
    if (k > LIGHT_LEVELS) k = LIGHT_LEVELS;
    if (c < 16) return light_left(k) > LIGHT_LEVELS / 2 ? (u8)c : 0;
    int ramp = (c - 16) >> 4, shade = (c - 16) & 15;
    return (u8)(16 + 16 * ramp + shade * light_left(k) / LIGHT_LEVELS);
}

// Fog: the colour c moved as far toward the fog colour in RGB as level k
// takes the light away in darker() (FALLOFF k/16), then the nearest
// (squared RGB distance, lowest index on ties) of c's own ramp and the grey
// ramp -- 32 candidates, not 256, so that the DOS load stays short.  From
// level 8 (16 cells) on it is all fog.
u8 fogged(const u8 *pal, int c, int k)
{
    if (!k) return (u8)c;
    i32 t[3];
    int fog = LIGHT_LEVELS - light_left(k); // 16ths of the way to the fog colour
    for (int j = 0; j < 3; ++j) t[j] = pal[c * 3 + j] + (pal[FOG_COLOR * 3 + j] - pal[c * 3 + j]) * fog / LIGHT_LEVELS;
    int own = c < 16 ? 16 : 16 + ((c - 16) & ~15);
    int best = FOG_COLOR;
    i32 best_d = 0x7FFFFFFF;
    for (int n = 0; n < 32; ++n) {
        int cand = n < 16 ? 16 + n : own + n - 16;
        i32 d = 0;
        for (int j = 0; j < 3; ++j) {
            i32 e = pal[cand * 3 + j] - t[j];
            d += e * e;
        }
        if (d < best_d || (d == best_d && cand < best)) best_d = d, best = cand;
    }
    return (u8)best;
}
} // namespace

#if LIGHT_IN_DGROUP
alignas(256) u8 light_dgroup[LIGHT_BYTES];
#endif

void build_colormap(light_u8 *cmap, const u8 *palette, bool fog)
{
    for (int k = 0; k < LIGHT_ROWS; ++k)
        for (int c = 0; c < 256; ++c) cmap[k * 256 + c] = fog ? fogged(palette, c, k) : darker(c, k);
}

u8 flat_color(const u8 AUX *texture)
{
    u16 count[15] = {};
    for (u32 i = 0; i < TEX * TEX; ++i)
        if (texture[i] >= 16) ++count[(texture[i] - 16) >> 4];
    int best = 0;
    for (int r = 1; r < 15; ++r)
        if (count[r] > count[best]) best = r;
    return (u8)(16 + 16 * best + 11);
}
