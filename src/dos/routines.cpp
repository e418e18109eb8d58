// routines.cpp (DOS) -- the 386 assembly set of engine/routines.h.
#include "dos/routines.h"
#include "base/exitcode.h"
#include "dos/asm.h"
#include "dos/fault.h"
#include "dos/pc.h"
#include "dos/scale.h"
#include "game/keys.h"
#include "platform.h"
#include "render/present.h"

// Every number layout.inc gave the asm (tools/layout, built for the host
// with this EXE's view size), checked against clang -m16's own layout.
#include "layout_check.h"
// The layouts asm/cast.asm and asm/draw.asm assume.
static_assert(sizeof(Slice) == 8 && __builtin_offsetof(Slice, distance) == 2 && __builtin_offsetof(Slice, angle) == 4 &&
                  __builtin_offsetof(Slice, side) == 6,
              "Slice layout");
static_assert(sizeof(View) == VIEW_W * 8, "View layout");
static_assert(__builtin_offsetof(PresentPlan, h) == 0, "asm_present_view: &plan->h[g] - plan is g");
static_assert(!GAME_VIEW || (LIGHT_BUFFER == 40562 && LIGHT_BUFFER + TEX <= LIGHT_OFFSET),
              "asm/draw.asm: LIGHT_BUFFER");
static_assert(LIGHT_OFFSET % 256 == 0 && LIGHT_SHIFT == 7, "asm_walls_lit_*: the row is (d * 2) >> 8 in BH");
static_assert(__builtin_offsetof(WallMaps, ywall) == WALLMAP_SIZE, "WallMaps layout");
static_assert(__builtin_offsetof(TrigTables, xstep_y) == 2 * ANGLES * 4 &&
                  __builtin_offsetof(TrigTables, view_cos) == 6 * ANGLES * 4,
              "TrigTables layout");
static_assert(STYLES * TEXTURE_BYTES == 0x10000 && TEX == 64, "asm_draw_walls: texture offsets");
static_assert(MAP_CELLS == CELL, "asm_view_float: line * MAP_CELLS is n & -CELL");

namespace {
// The render plan's drawers (effects.h); the textured ones fall back to C++
// when the compiled scalers cannot serve the height table.
void textured_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    if (scalers_usable(h, false)) asm_draw_walls(v, h->height, p->textures, p->screen);
    else walls_textured(v, h, p);
}

void dda_asm(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v)
{
    asm_view_dda(w, t, camera_tables(), x, y, angle, v);
}

void float_asm(const WallMaps *w, i32 x, i32 y, i32 angle, View *v)
{
    FloatFrame f = float_frame(angle);
    u16 control = plat::fpu_double();
    asm_view_float(w, x, y, angle, v, camera_tables()->quarter, f.cos_bits, f.sin_bits, f.focal_bits);
    plat::fpu_restore(control);
}

#ifndef RC_NO_EFFECTS
// One asm loop per light choice of plan_light (without shading a lit plan
// has sidelight), so that no column tests it; p->cmap is light_map().
void textured_lit_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    if (!scalers_usable(h, true)) walls_textured_lit(v, h, p);
    else if (p->shift == NO_LIGHT_SHIFT) asm_walls_lit_side(v, h->height, p->textures, p->screen);
    else if (p->side_mask) asm_walls_lit_both(v, h->height, p->textures, p->screen);
    else asm_walls_lit_dist(v, h->height, p->textures, p->screen);
}

void flat_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    asm_walls_flat(v, h->height, p->flat, p->screen);
}

void flat_lit_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    asm_walls_flat_lit(v, h->height, p->flat, p->screen, p->cmap, p->shift, p->side_mask);
}
#endif
} // namespace

const Routines ASM_ROUTINES = {asm_gen_view,
                               asm_view_fine,
                               dda_asm,
                               float_asm,
                               asm_fill_floor_ceiling,
                               asm_blit,
                               asm_present_plan,
                               asm_present_view,
#ifdef RC_NO_EFFECTS // effects.h: plan_for
                               {textured_asm, textured_asm, textured_asm, textured_asm}};
#else
                               {textured_asm, textured_lit_asm, flat_asm, flat_lit_asm}};
#endif
