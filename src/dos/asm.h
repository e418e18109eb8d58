// asm.h (DOS) -- every routine and variable of asm/*.asm that C++ uses, in
// one place.  The constants and structure offsets they use come from
// layout.inc, which tools/layout prints from the C++ headers for each EXE
// (cmake/dos.cmake, docs/asm.md); src/dos/routines.cpp asserts the layout.
#pragma once
#include "game/keys.h"
#include "render/draw.h"
#include "render/present.h"
#include "variants/variants.h"

extern "C" {
// asm/start.asm
extern u16 psp_seg;                   // the program's PSP
[[noreturn]] void asm_exit(int code); // int 21h/4Ch
void asm_crit_isr();                  // int 24h handler: fail the call
extern volatile u8 asm_crit_code;     // the error code int 24h was given (FFh: none)
void asm_fault_install();             // int 0, 1, 3, 5, 6, 7, 0Ch, 0Dh: dispatch (fault.h)
void asm_fault_restore();             // their old handlers back
// asm/keyboard.asm, asm/timer.asm: the interrupt handlers
void asm_break_isr(); // int 1Bh/23h handler: kb_break = 1
void asm_input_install();
void asm_input_restore();
void asm_timer_install();
void asm_timer_restore();
u32 asm_pit_clock();
extern volatile u8 kb_state[key::CODES];
extern volatile u8 kb_hit[key::CODES];
extern volatile u8 kb_break;
extern volatile u32 timer_ticks;
// asm/cast.asm, asm/draw.asm, asm/present.asm: the inner loops
void asm_gen_view(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
// asm/dda.asm, asm/fine.asm, asm/float.asm: the precision variants' GenViews
void asm_view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v);
void asm_view_dda(const WallMaps *w, const TrigTables AUX *t, const CameraTables *c, i32 x, i32 y, i32 angle, View *v);
// the 387 at 53-bit precision, rounding to nearest (plat::fpu_double); the
// u64s are float_frame's doubles, quarter camera_tables()->quarter
void asm_view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v, const i16 *quarter, u64 cos_bits, u64 sin_bits,
                    u64 focal_bits);
void asm_draw_walls(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen);
void asm_fill_floor_ceiling(u8 FRAME *screen, const View *v, const i16 *height, i16 *rows, u8 ceiling, u8 floor);
void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
void asm_present_plan(const View *v, const i16 *height, u8 *rows, i32 known, PresentPlan *p);
void asm_present_view(const u8 FRAME *src, u8 AUX *dst, const PresentPlan *p);
// walls_textured_lit with the colormap at light_map(), for side_mask 1 and
// shift LIGHT_SHIFT (both), side_mask 0 (dist) or shift NO_LIGHT_SHIFT (side)
void asm_walls_lit_both(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen);
void asm_walls_lit_dist(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen);
void asm_walls_lit_side(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen);
void asm_walls_flat(const View *v, const i16 *height, const u8 *flat, u8 FRAME *screen);
void asm_walls_flat_lit(const View *v, const i16 *height, const u8 *flat, u8 FRAME *screen, const light_u8 *cmap,
                        u32 shift, u32 side_mask);
extern u32 asm_scalers[VIEW_H + 1];          // far (segment << 16 | offset) of the scaler per height
extern u16 asm_clipped[MAX_HEIGHT - VIEW_H]; // offset of the scaler per height VIEW_H+1.. (0: none)
extern u16 asm_clipped_seg;                  // their segment
extern u32 asm_lit_scalers[VIEW_H + 1];      // the same for the lit scalers (asm_walls_lit_*)
extern u16 asm_lit_clipped[MAX_HEIGHT - VIEW_H];
extern u16 asm_lit_clipped_seg;
}
