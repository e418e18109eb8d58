// effects.h -- the render plan: which routines serve a scene's effect set
// (docs/effects.md).  Chosen once, when the scene is loaded; the frame
// loop then calls what the plan names and never tests an effect flag.
#pragma once
#include "base/config.h"
#include "base/scene.h"
#include "seg.h"

// The wall drawers (Routines::wall(kind)).  "lit" ones look every pixel up
// in a colormap row chosen once per slice.
enum class WallKind : u8 { TEXTURED, TEXTURED_LIT, FLAT, FLAT_LIT };
constexpr int WALL_KINDS = 4;

// Light: LIGHT_ROWS colormap rows of 256 entries (row 0 = as loaded, each
// next row one level darker), in the frame segment after the face frames
// and a TEX-byte buffer the asm lit drawer translates one texture column
// into for a clipped height that has no lit compiled scaler (present.h:
// LIGHT_BUFFER, LIGHT_OFFSET; asm/draw.asm lit_clip_slice; docs/effects.md).
// A slice of distance d on side s (Slice::side) uses row
// min(d >> shift, LIGHT_LEVELS) + (s & side_mask):
//   shading:   shift = LIGHT_SHIFT (one level every 128 units, 0..15; 16 from
//              2048 units on)
//   no shading: shift = 13 (d < MAX_DISTANCE: always 0)
//   sidelight: side_mask = 1 (Y walls one level darker), otherwise 0.
// Rows 16 and 17 (as dark as 16: black, or all fog) serve a Y wall at level
// 15 and the distances from 2048 on (/SELFTEST draws them).
constexpr int LIGHT_LEVELS = 16; // levels 0..15 from distances 0..2047; farther: 16
constexpr u8 LIGHT_SHIFT = 7;
constexpr int LIGHT_STEP = 1 << LIGHT_SHIFT; // units of distance a level
constexpr u8 NO_LIGHT_SHIFT = 13;
constexpr int LIGHT_ROWS = LIGHT_LEVELS + 2;
constexpr u32 LIGHT_BYTES = LIGHT_ROWS * 256;
static_assert((MAX_DISTANCE - 1) >> NO_LIGHT_SHIFT == 0 && LIGHT_ROWS == 18, "light levels");

// Where the colormap lives: in the frame segment after the ScreenBuffer, the
// face frames and the column buffer (present.h) when they leave room for it;
// otherwise, in the 320x160 benchmark build (51,200 + 11,250 + 64 + 4,608
// bytes), in DGROUP (light_dgroup, 256-aligned; present.h checks the choice).
// light_u8 is a colormap byte in that space.
#if RC_VIEW_W * RC_VIEW_H > 240 * 120
#define LIGHT_IN_DGROUP 1
typedef u8 light_u8;
extern "C" alignas(256) u8 light_dgroup[LIGHT_BYTES];
#else
#define LIGHT_IN_DGROUP 0
typedef u8 FRAME light_u8;
#endif

// What the wall drawers need besides the View and the height tables.
struct WallPaint {
    const u8 AUX *textures; // style s at (s-1) * 4096, column-major (draw.h)
    u8 FRAME *screen;       // the ScreenBuffer
    const light_u8 *cmap;   // LIGHT_ROWS x 256 (lit drawers only)
    u8 shift, side_mask;    // the row of a slice, see above
    u8 flat[STYLES + 1];    // flat colour of each style (flat drawers); flat[0] = 0 (void)
};

struct DrawPlan {
    u32 effects; // the Effect bits (scene.h) it serves
    WallKind walls;
    bool fill;  // floorceil: ceiling and floor before the walls (draw_frame)
    bool face;  // face: blit the status face when it changes
    bool light; // needs the colormap (shading, sidelight or fog)
};

// Inline, so that with RC_NO_EFFECTS (RCNOFX.EXE, cmake -DRC_NOFX=ON: the
// program without the effects code, built only to measure what that code
// costs, docs/effects.md) the compiler sees every plan textured, filled and
// with the face, as the engine before effects drew, and the colormap, the
// flat colours and the other drawers go unlinked.
inline DrawPlan plan_for(u32 effects)
{
#ifdef RC_NO_EFFECTS
    return DrawPlan{effects, WallKind::TEXTURED, true, true, false};
#else
    bool light = effects & (FX_SHADING | FX_SIDELIGHT | FX_FOG);
    WallKind walls = effects & FX_TEXTURES ? (light ? WallKind::TEXTURED_LIT : WallKind::TEXTURED)
                                           : (light ? WallKind::FLAT_LIT : WallKind::FLAT);
    return DrawPlan{effects, walls, (effects & FX_FLOORCEIL) != 0, (effects & FX_FACE) != 0, light};
#endif
}
// The shift and side_mask of WallPaint for an effect set.
void plan_light(u32 effects, WallPaint *p);

// The colormap, built from the palette's ramps (docs/textures.md): colour
// 16 + 16r + s at level k is 16 + 16r + s * max(0, 16 - 2k) / 16; the flat
// colours 0..15 keep their colour to level 3 and are black (0) beyond.  With fog,
// each level also moves the colour toward the fog (see effects.cpp).
void build_colormap(light_u8 *cmap, const u8 *palette, bool fog);

// A style's flat colour: shade 11 (the base colour) of the ramp most of its
// texels use.
u8 flat_color(const u8 AUX *texture);
