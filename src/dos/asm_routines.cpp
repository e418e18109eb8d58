// asm_routines.cpp (DOS) -- the 386 assembly set.
#include "../routines.h"

extern "C" {
void asm_gen_view(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
void asm_draw_slice(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step);
void asm_fill_floor_ceiling(u8 FRAME *screen, i32 top, i32 bottom, u8 ceiling, u8 floor);
void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
}

// The layouts asm/cast.asm assumes.
static_assert(sizeof(Column) == 6 && __builtin_offsetof(Column, distance) == 2 && __builtin_offsetof(Column, angle) == 4,
              "Column layout");
static_assert(__builtin_offsetof(View, farthest) == VIEW_W * 6, "View layout");
static_assert(__builtin_offsetof(WallMaps, ywall) == WALLMAP_SIZE, "WallMaps layout");
static_assert(__builtin_offsetof(TrigTables, xstep_y) == 2 * ANGLES * 4 &&
                  __builtin_offsetof(TrigTables, view_cos) == 6 * ANGLES * 4,
              "TrigTables layout");

const Routines FAST_ROUTINES = {asm_gen_view, asm_draw_slice, asm_fill_floor_ceiling, asm_blit};
