// present.cpp -- see present.h.
#include "render/present.h"
#include "render/palette.h"

// A dword at any address: the face (x = 266) is not 4-aligned.  The 386
// moves it as it would an aligned one; the type says so to the compiler
// (and UBSan), and the code is the same.
typedef u32 u32_any __attribute__((aligned(1)));

// Whole dwords, four a turn, then the 0..3 bytes left over (the face is 50
// wide).
static void copy_row(const u8 FRAME *src, u8 AUX *dst, i32 width)
{
    const u32_any FRAME *s = (const u32_any FRAME *)src;
    u32_any AUX *d = (u32_any AUX *)dst;
    i32 n = width >> 2;
    for (; n >= 4; n -= 4, s += 4, d += 4) {
        d[0] = s[0];
        d[1] = s[1];
        d[2] = s[2];
        d[3] = s[3];
    }
    for (; n > 0; --n) *d++ = *s++;
    for (i32 x = width & ~3; x < width; ++x) dst[x] = src[x];
}

void blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst, i32 width, i32 rows)
{
    for (i32 r = 0; r < rows; ++r, src += src_stride, dst += SCREEN_W) copy_row(src, dst, width);
}

// Rows [top, top + h) of a slice h rows high (<= VIEW_H), centred as
// draw.cpp centres it.
static i32 slice_top(i32 h) { return (VIEW_H - h) >> 1; }

// Per strip, h = the tallest slice of this frame or the last (the tallest is
// the nearest: height falls with distance); m = the smallest h.  The rows
// every strip needs (m's) go as whole rows, then each strip's rows above
// and below them.
void present_view(const u8 FRAME *src, u8 AUX *dst, const View *v, const i16 *height, u8 *rows, i32 known)
{
    u8 h[PRESENT_STRIPS];
    i32 m = VIEW_H;
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        u16 d = v->slice[g * PRESENT_STRIP].distance;
        for (int i = 1; i < PRESENT_STRIP; ++i)
            if (v->slice[g * PRESENT_STRIP + i].distance < d) d = v->slice[g * PRESENT_STRIP + i].distance;
        i32 r = height[d];
        if (r > VIEW_H) r = VIEW_H;
        h[g] = (u8)(rows[g] > r ? rows[g] : r);
        rows[g] = (u8)r;
        if (h[g] < m) m = h[g];
    }
    if (!known) m = VIEW_H;
    // Top to bottom, so that after the retrace the writes stay ahead of the
    // beam: the strips' rows above the band, the band, the rows below it.
    i32 mtop = slice_top(m), below = mtop + m;
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        if (h[g] <= m) continue;
        i32 top = slice_top(h[g]), x = g * PRESENT_STRIP;
        blit(src + top * VIEW_W + x, VIEW_W, dst + top * SCREEN_W + x, PRESENT_STRIP, mtop - top);
    }
    blit(src + mtop * VIEW_W, VIEW_W, dst + mtop * SCREEN_W, VIEW_W, m);
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        if (h[g] <= m) continue;
        i32 top = slice_top(h[g]), x = g * PRESENT_STRIP;
        blit(src + below * VIEW_W + x, VIEW_W, dst + below * SCREEN_W + x, PRESENT_STRIP, top + h[g] - below);
    }
}

// Clipped to the screen: a benchmark build's view may touch its edges.
// Row by row, four pixels an aligned store, four stores a turn.
static void rect(u8 AUX *video, i32 x, i32 y, i32 w, i32 h, u8 color)
{
    i32 c0 = x < 0 ? 0 : x, c1 = x + w < SCREEN_W ? x + w : SCREEN_W, r1 = y + h < SCREEN_H ? y + h : SCREEN_H;
    if (c1 <= c0) return;
    u16 n = (u16)(c1 - c0);
    u32 quad = color * 0x01010101u;
    for (i32 r = y < 0 ? 0 : y; r < r1; ++r) {
        u8 AUX *p = video + (u16)(r * SCREEN_W + c0), *end = p + n;
        for (; p != end && ((uptr)p & 3); ++p) *p = color;
        for (; end - p >= 16; p += 16) {
            u32 AUX *q = (u32 AUX *)p;
            q[0] = q[1] = q[2] = q[3] = quad;
        }
        for (; end - p >= 4; p += 4) *(u32 AUX *)p = quad;
        for (; p != end; ++p) *p = color;
    }
}

// A sunken frame `b` pixels wide around the w x h area at (x, y).
static void bevel(u8 AUX *video, i32 x, i32 y, i32 w, i32 h, i32 b)
{
    rect(video, x - b, y - b, w + 2 * b, h + 2 * b, pal::BEVEL_DARK);
    rect(video, x, y + h, w + b, b, pal::BEVEL_LIGHT); // lit bottom edge
    rect(video, x + w, y, b, h + b, pal::BEVEL_LIGHT); // lit right edge
    rect(video, x, y, w, h, 0);
}

void present_layout(u8 AUX *video)
{
    rect(video, 0, 0, SCREEN_W, SCREEN_H, pal::BACKGROUND);
    bevel(video, VIEW_X, VIEW_Y, VIEW_W, VIEW_H, 3);
    bevel(video, FACE_X, FACE_Y, FACE_W, FACE_H, 2);
}
