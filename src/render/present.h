// present.h -- puts the frame on the 320x200 mode 13h screen: the static
// layout (once), the ScreenBuffer into the viewport at (20, 40), the face.
#pragma once
#include "base/config.h"
#include "render/effects.h"
#include "seg.h"
#include "render/cast.h"

// The frame segment (FRAME): ScreenBuffer, then the face frames (50x45 each,
// row-major), then the plain wall drawer's stack: asm_draw_walls runs with
// SS = FRAME and DS = the textures, so that its compiled scalers' stores
// ([bp+d], SS) and texel loads ([si+t], DS) need no segment override; the
// stack holds the scalers' far returns and any interrupt's frame.
constexpr u32 SCREEN_BYTES = VIEW_W * VIEW_H;
constexpr u32 FACE_BYTES = FACE_W * FACE_H;
constexpr u32 FACE_OFFSET = SCREEN_BYTES;
constexpr u32 WALLS_STACK_BYTES = 512;
constexpr u32 WALLS_STACK = FACE_OFFSET + FACE_FRAMES * FACE_BYTES + WALLS_STACK_BYTES; // its top
constexpr u32 FRAME_SEGMENT_BYTES = WALLS_STACK;
// Only for a plan with light (effects.h): the asm lit drawer's one-column
// buffer and the colormap follow the faces, the colormap on the next 256-byte
// boundary so that a row's offset is (LIGHT_OFFSET / 256 + row) * 256: the
// asm lit drawers form it in the high byte alone (asm/draw.asm).
// With LIGHT_IN_DGROUP (effects.h) only the buffer is in the frame segment.
constexpr u32 LIGHT_BUFFER = FRAME_SEGMENT_BYTES;
constexpr u32 LIGHT_OFFSET = (LIGHT_BUFFER + TEX + 255) & ~255u;
static_assert(LIGHT_IN_DGROUP == (LIGHT_OFFSET + LIGHT_BYTES > 0x10000), "the colormap's place (effects.h)");
constexpr u32 LIT_FRAME_SEGMENT_BYTES = LIGHT_IN_DGROUP ? LIGHT_BUFFER + TEX : LIGHT_OFFSET + LIGHT_BYTES;

// The colormap of a lit plan (the frame segment bound to FRAME).
inline light_u8 *light_map(Far frame)
{
#if LIGHT_IN_DGROUP
    (void)frame;
    return light_dgroup;
#else
    return frame_ptr<u8>(frame) + LIGHT_OFFSET;
#endif
}

void present_layout(u8 AUX *video);

// present_view blits the view in vertical strips this many columns wide
// (whole dwords).
constexpr int PRESENT_STRIP = 8;
constexpr int PRESENT_STRIPS = VIEW_W / PRESENT_STRIP;
static_assert(VIEW_W % PRESENT_STRIP == 0 && PRESENT_STRIP % 4 == 0 && PRESENT_STRIPS % 2 == 0, "present strips");

// The ScreenBuffer `src` into the view at `dst` (stride SCREEN_W), only
// what can differ from the last ScreenBuffer presented: `rows` holds each
// strip's tallest slice of that frame (rows, <= VIEW_H; replaced by this
// frame's).  !known: all of it (the screen is not the last ScreenBuffer).
// See present_frame (engine.cpp).
void present_view(const u8 FRAME *src, u8 AUX *dst, const View *v, const i16 *height, u8 *rows, i32 known);

// Copies `rows` rows of `width` bytes from src (stride src_stride) to video
// (stride SCREEN_W): the blit both of the above use.
void blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);
