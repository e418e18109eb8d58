// asm_routines.cpp (DOS) -- the 386 assembly set.  The ray routines return
// their AxisHit through a pointer (a struct return from NASM would need the
// i386 sret convention); these wrappers give them the C++ signature.
#include "../routines.h"

extern "C" {
void asm_ray_xz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach, AxisHit *out);
void asm_ray_yz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach, AxisHit *out);
void asm_draw_slice(u8 FRAME *dst, const u8 AUX *texcol, i32 rows, fix16_16 offset, fix16_16 step);
void asm_fill_floor_ceiling(u8 FRAME *screen, i32 top, i32 bottom, u8 ceiling, u8 floor);
void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
}

namespace {
AxisHit ray_xz_asm(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach)
{
    AxisHit h;
    asm_ray_xz(w, t, x, y, angle, reach, &h);
    return h;
}

AxisHit ray_yz_asm(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach)
{
    AxisHit h;
    asm_ray_yz(w, t, x, y, angle, reach, &h);
    return h;
}
}  // namespace

const Routines FAST_ROUTINES = {ray_xz_asm, ray_yz_asm, asm_draw_slice, asm_fill_floor_ceiling, asm_blit};
