// asm_routines.cpp (DOS) -- the 386 assembly set, and the compiled wall
// scalers asm_draw_walls calls.
#include "../routines.h"
#include "../draw.h"
#include "../platform.h"
#include "../present.h"

extern "C" {
void asm_gen_view(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
void asm_draw_walls(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen);
void asm_fill_floor_ceiling(u8 FRAME *screen, i32 top, i32 bottom, u8 ceiling, u8 floor);
void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
void asm_copy_far(u16 seg, u16 off, const u8 *src, u16 n);
void asm_walls_lit(const View *v, const i16 *height, const u8 AUX *textures, u8 FRAME *screen, const u8 FRAME *cmap,
                   u32 shift, u32 side_mask);
void asm_walls_flat(const View *v, const i16 *height, const u8 *flat, u8 FRAME *screen);
void asm_walls_flat_lit(const View *v, const i16 *height, const u8 *flat, u8 FRAME *screen, const u8 FRAME *cmap,
                        u32 shift, u32 side_mask);
extern u32 asm_scalers[VIEW_H + 1];   // far (segment << 16 | offset) of the scaler per height
}

// The layouts asm/cast.asm and asm/draw.asm assume.
static_assert(sizeof(Column) == 8 && __builtin_offsetof(Column, distance) == 2 && __builtin_offsetof(Column, angle) == 4 &&
                  __builtin_offsetof(Column, side) == 6,
              "Column layout");
static_assert(__builtin_offsetof(View, farthest) == VIEW_W * 8, "View layout");
static_assert(LIGHT_BUFFER == 44658 && LIGHT_BUFFER + TEX <= 0x10000, "asm/draw.asm: LIGHT_BUFFER");
static_assert(__builtin_offsetof(WallMaps, ywall) == WALLMAP_SIZE, "WallMaps layout");
static_assert(__builtin_offsetof(TrigTables, xstep_y) == 2 * ANGLES * 4 &&
                  __builtin_offsetof(TrigTables, view_cos) == 6 * ANGLES * 4,
              "TrigTables layout");
static_assert(STYLES * TEXTURE_BYTES == 0x10000 && TEX == 64, "asm_draw_walls: texture offsets");

namespace {
// Compiled scalers (after Wolfenstein 3-D): one routine per slice height
// 0..VIEW_H, generated here once into a DOS-allocated code segment (59 KB).
// Called far with fs:si = the texture column and gs:di = screen + column,
// the scaler for height H does draw_column + draw_slice for that height
// with everything known in advance: top = (VIEW_H - H) >> 1, step = scale
// = (TEX << 16) / H, and row r's texel (r * step) >> 16.  For each row it is
//     64 8A 44 tt        mov al,[fs:si+tt]         only when tt changes
//     65 88 85 dd dd     mov [gs:di+(top+r)*240],al
// and then CB (retf).  Taller (clipped) slices are drawn by asm/draw.asm's
// `clipped`.
Far segment;
u32 used;
i32 checked_scale = -1;                   // the height scale last checked
bool usable = false;                      // false: draw with the C++ draw_walls
u8 code[VIEW_H * 5 + TEX * 4 + 1];        // one scaler being made

u16 emit(i32 height)
{
    fix16_16 step = height ? (TEX << 16) / height : 0, offset = 0;
    i32 top = (VIEW_H - height) >> 1;
    u16 n = 0;
    i32 last = -1;
    for (i32 r = 0; r < height; ++r, offset += step) {
        i32 t = offset >> 16;
        if (t != last) {
            code[n++] = 0x64, code[n++] = 0x8A, code[n++] = 0x44, code[n++] = (u8)t;
            last = t;
        }
        u16 d = (u16)((top + r) * VIEW_W);
        code[n++] = 0x65, code[n++] = 0x88, code[n++] = 0x85, code[n++] = (u8)d, code[n++] = (u8)(d >> 8);
    }
    code[n++] = 0xCB;
    return n;
}

bool build()
{
    u32 total = 0;
    for (i32 rows = 0; rows <= VIEW_H; ++rows) total += emit(rows);
    if (!plat::far_alloc(total, &segment)) return false;
    for (i32 rows = 0; rows <= VIEW_H; ++rows) {
        u16 n = emit(rows);
        asm_copy_far(segment.seg, (u16)used, code, n);
        asm_scalers[rows] = (u32)segment.seg << 16 | used;
        used += n;
    }
    return true;
}

// The scalers and `clipped` assume scale[d] = (TEX << 16) / height[d].
bool steps_as_assumed(const HeightTables *h)
{
    for (i32 d = 0; d <= MAX_DISTANCE; ++d) {
        i32 rows = h->height[d];
        if (rows < 0 || rows > MAX_HEIGHT || h->scale[d] != (rows ? (TEX << 16) / rows : 0)) return false;
    }
    return true;
}

// The scalers can serve these heights (built at the first textured frame).
bool scalers_usable(const HeightTables *h)
{
    if (h->height_scale != checked_scale) {
        usable = steps_as_assumed(h) && (segment.seg || build());
        checked_scale = h->height_scale;
    }
    return usable;
}

void walls_asm(const View *v, const HeightTables *h, const u8 AUX *textures, u8 FRAME *screen)
{
    if (scalers_usable(h)) asm_draw_walls(v, h->height, textures, screen);
    else draw_walls(v, h, textures, screen);
}

// The render plan's drawers (effects.h).
void textured_asm(const View *v, const HeightTables *h, const WallPaint *p) { walls_asm(v, h, p->textures, p->screen); }

void textured_lit_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    if (scalers_usable(h)) asm_walls_lit(v, h->height, p->textures, p->screen, p->cmap, p->shift, p->side_mask);
    else walls_textured_lit(v, h, p);
}

void flat_asm(const View *v, const HeightTables *h, const WallPaint *p) { asm_walls_flat(v, h->height, p->flat, p->screen); }

void flat_lit_asm(const View *v, const HeightTables *h, const WallPaint *p)
{
    asm_walls_flat_lit(v, h->height, p->flat, p->screen, p->cmap, p->shift, p->side_mask);
}
}  // namespace

const Routines FAST_ROUTINES = {asm_gen_view, walls_asm, asm_fill_floor_ceiling, asm_blit,
                                {textured_asm, textured_lit_asm, flat_asm, flat_lit_asm}};
