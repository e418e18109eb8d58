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

// What present_view sends: per strip, h = the rows of the tallest slice of
// this frame or the last (<= VIEW_H); m = the smallest h, the band of
// whole rows every strip needs; tallest, the largest h; sum, all the h
// (so the strips send PRESENT_STRIP * (sum - PRESENT_STRIPS * m) bytes).
struct PresentPlan {
    u8 h[PRESENT_STRIPS];
    u8 m, tallest;
    u16 sum;
};

// The plan for a frame whose View is `v`: `rows` holds each strip's tallest
// slice of the last ScreenBuffer presented (rows, <= VIEW_H; replaced by
// this frame's).  !known: all of it (the screen is not the last
// ScreenBuffer).  See present_frame (engine.cpp).
void present_plan(const View *v, const i16 *height, u8 *rows, i32 known, PresentPlan *p);

// The ScreenBuffer `src` into the view at `dst` (stride SCREEN_W) as `p`
// says, top to bottom: each strip's rows above the band, the band, each
// strip's rows below it.
void present_view(const u8 FRAME *src, u8 AUX *dst, const PresentPlan *p);

// Copies `rows` rows of `width` bytes from src (stride src_stride) to video
// (stride SCREEN_W): the blit both of the above use.
void blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows);

// The beam (racing it: the present starts when its writes and the beam
// stay on one side of each other for every row, so no refresh shows two
// frames and none waits for a whole refresh).  Mode 13h scans 449 lines a
// refresh, 400 of them shown (200 rows, each twice), the first shown line
// BEAM_FIRST_LINE lines after the vertical retrace begins (the BIOS's CRTC
// values: retrace start 412, total 449).
constexpr i32 BEAM_LINES = 449, BEAM_FIRST_LINE = 449 - 412, BEAM_ROW_LINES = 2;

// From the PIT (plat::clock()): a vertical retrace began at `anchor`, one
// refresh is `period` clocks (0: no retrace seen, as on the host: frames
// go at once); `row16`, the clocks the beam takes for a screen row, 16.16.
// What a present takes, timed once (beam_time, engine.cpp): `row_kb` PIT
// clocks per 1024 bytes sent as whole rows (the band, the face),
// `strip_kb` per 1024 bytes of strips (8 bytes a row, so more a byte).
// `refresh`: the refresh the last present ended in; `shown` counts the
// presents that ended in a refresh of their own (the frames that reached
// the screen).  present_frame (engine.cpp) keeps it.
struct Beam {
    u32 anchor = 0, period = 0, row16 = 0, refresh = ~0u, shown = 0;
    i32 row_kb = 0, strip_kb = 0;
    bool race = false; // wait for the beam (else present at once, and only count)
};

void beam_sync(Beam *b);
// The PIT clocks to wait from `now` before the present of `p` (and, when
// face_bytes, the face) may start.
u32 beam_wait(const Beam *b, u32 now, const PresentPlan *p, i32 face_bytes);
// After a present that ended at `end` (PIT clocks).
void beam_presented(Beam *b, u32 end);
