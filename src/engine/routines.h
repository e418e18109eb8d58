// routines.h -- the engine's hot routines, chosen at run time.
//
// RAYCASTR.EXE carries two sets: the portable C++ ones (the reference) and
// the 386 assembly ones (asm/cast.asm: all of GenView; asm/dda.asm,
// asm/fine.asm, asm/float.asm: the precision variants'; asm/draw.asm;
// asm/present.asm), which must give the same bits.  The program's entry
// chooses its platform's set (src/dos/main.cpp: ASM_ROUTINES, the host's
// main: CPP_ROUTINES) and hands it to game_main; the engine calls through
// Engine::routines, /C points it at the C++ set and /SELFTEST runs both side
// by side.
#pragma once
#include "render/cast.h"
#include "render/effects.h"
#include "render/present.h"
#include "render/tables.h"
#include "variants/variants.h"

using WallDrawer = void (*)(const View *v, const HeightTables *h, const WallPaint *p);

struct Routines {
    void (*gen_view)(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
    // The precision variants' GenViews (/P:fine, dda, float; variants.h).
    void (*gen_fine)(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v);
    void (*gen_dda)(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
    void (*gen_float)(const WallMaps *w, i32 x, i32 y, i32 angle, View *v);
    void (*fill_floor_ceiling)(u8 FRAME *screen, const View *v, const i16 *height, i16 *rows, u8 ceiling, u8 floor);
    void (*blit)(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
    void (*present_plan)(const View *v, const i16 *height, u8 *rows, i32 known, PresentPlan *p);
    void (*present_view)(const u8 FRAME *src, u8 AUX *dst, const PresentPlan *p);
    // The render plan's wall drawers, by WallKind (effects.h, draw.h).
    WallDrawer walls[WALL_KINDS];
    WallDrawer wall(WallKind k) const { return walls[(int)k]; }
    WallDrawer &wall(WallKind k) { return walls[(int)k]; }
};

extern const Routines CPP_ROUTINES; // the C++ reference (src/engine/routines.cpp)
