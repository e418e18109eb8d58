// present.cpp -- see present.h.
#include "render/present.h"
#include "render/palette.h"
#include "platform.h"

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
// the nearest: height falls with distance); m = the smallest h.
void present_plan(const View *v, const i16 *height, u8 *rows, i32 known, PresentPlan *p)
{
    i32 m = VIEW_H, tallest = 0, sum = 0;
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        u16 d = v->slice[g * PRESENT_STRIP].distance;
        for (int i = 1; i < PRESENT_STRIP; ++i)
            if (v->slice[g * PRESENT_STRIP + i].distance < d) d = v->slice[g * PRESENT_STRIP + i].distance;
        i32 r = height[d];
        if (r > VIEW_H) r = VIEW_H;
        p->h[g] = (u8)(rows[g] > r ? rows[g] : r);
        rows[g] = (u8)r;
        if (p->h[g] < m) m = p->h[g];
        if (p->h[g] > tallest) tallest = p->h[g];
        sum += p->h[g];
    }
    p->m = (u8)(known ? m : VIEW_H);
    p->tallest = (u8)tallest;
    p->sum = (u16)sum;
}

// The rows every strip needs (m's) go as whole rows, then each strip's rows
// above and below them.
void present_view(const u8 FRAME *src, u8 AUX *dst, const PresentPlan *p)
{
    i32 m = p->m;
    // Top to bottom, so that the writes keep to one side of the beam: the
    // strips' rows above the band, the band, the rows below it.
    i32 mtop = slice_top(m), below = mtop + m;
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        if (p->h[g] <= m) continue;
        i32 top = slice_top(p->h[g]), x = g * PRESENT_STRIP;
        blit(src + top * VIEW_W + x, VIEW_W, dst + top * SCREEN_W + x, PRESENT_STRIP, mtop - top);
    }
    blit(src + mtop * VIEW_W, VIEW_W, dst + mtop * SCREEN_W, VIEW_W, m);
    for (int g = 0; g < PRESENT_STRIPS; ++g) {
        if (p->h[g] <= m) continue;
        i32 top = slice_top(p->h[g]), x = g * PRESENT_STRIP;
        blit(src + below * VIEW_W + x, VIEW_W, dst + below * SCREEN_W + x, PRESENT_STRIP, top + p->h[g] - below);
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

// A sunken frame `b` pixels wide around the w x h area at (x, y): dark
// above and to the left, lit below and to the right; the area itself black
// when `inside` (the view's is left: present_screen sends all of it next).
static void bevel(u8 AUX *video, i32 x, i32 y, i32 w, i32 h, i32 b, bool inside)
{
    rect(video, x - b, y - b, w + 2 * b, b, pal::BEVEL_DARK); // top, over both corners
    rect(video, x - b, y, b, h + b, pal::BEVEL_DARK);         // left, to the bottom corner
    rect(video, x, y + h, w + b, b, pal::BEVEL_LIGHT);        // lit bottom edge
    rect(video, x + w, y, b, h + b, pal::BEVEL_LIGHT);        // lit right edge
    if (inside) rect(video, x, y, w, h, 0);
}

// The background everywhere but the view's bevelled rectangle, which the
// bevel and the first present cover.
void present_layout(u8 AUX *video)
{
    constexpr i32 B = 3, x0 = VIEW_X - B, y0 = VIEW_Y - B, x1 = VIEW_X + VIEW_W + B, y1 = VIEW_Y + VIEW_H + B;
    rect(video, 0, 0, SCREEN_W, y0, pal::BACKGROUND);
    rect(video, 0, y0, x0, y1 - y0, pal::BACKGROUND);
    rect(video, x1, y0, SCREEN_W - x1, y1 - y0, pal::BACKGROUND);
    rect(video, 0, y1, SCREEN_W, SCREEN_H - y1, pal::BACKGROUND);
    bevel(video, VIEW_X, VIEW_Y, VIEW_W, VIEW_H, B, false);
    bevel(video, FACE_X, FACE_Y, FACE_W, FACE_H, 2, true);
}

// ---- the beam ---------------------------------------------------------------

constexpr u32 BEAM_REMEASURE = 64;

// One refresh is `clocks` PIT clocks (under 1000: no retrace was seen).
static void set_period(Beam *b, u32 clocks)
{
    b->period = clocks < 1000 ? 0 : clocks;
    b->row16 = (b->period << 8) / BEAM_LINES * BEAM_ROW_LINES << 8;
}

// One refresh measured (the program does not wait longer to start); each
// retrace seen after a present measures it again over all the refreshes
// since the last (beam_presented).
void beam_sync(Beam *b)
{
    plat::wait_retrace();
    u32 first = plat::clock();
    plat::wait_retrace();
    b->anchor = plat::clock();
    set_period(b, b->anchor - first);
}

// PIT clocks from a retrace's start until the beam starts screen row `row`.
static i32 beam_at(const Beam *b, i32 row)
{
    return (i32)(((u32)(BEAM_FIRST_LINE + row * BEAM_ROW_LINES) * (b->row16 / BEAM_ROW_LINES)) >> 16);
}

namespace {
// The span of (write time - beam time) over the rows a present writes, in
// PIT clocks from its start; the present shows whole in every refresh iff no
// refresh's start falls inside it.
struct Spread {
    i32 lo = 0x7fffffff, hi = -0x7fffffff;
    // Rows [r0, r1) of the screen, each written some time in [t0, t1]
    // (linear: row r0 at t0, the last at t1).
    void rows(const Beam *b, i32 r0, i32 r1, i32 t0, i32 t1, bool linear)
    {
        if (r1 <= r0) return;
        i32 first = beam_at(b, r0), last = beam_at(b, r1);
        i32 a = t0 - first, z = t1 - last; // linear: the two ends
        if (!linear) a = t0 - last, z = t1 - first;
        add(a);
        add(z);
    }
    void add(i32 x)
    {
        if (x < lo) lo = x;
        if (x > hi) hi = x;
    }
};

} // namespace

// The strips' bytes: every strip sends its h - m rows outside the band
// (none when m is VIEW_H: the view goes whole).
static i32 strip_bytes(const PresentPlan *p)
{
    i32 rows = p->sum - PRESENT_STRIPS * p->m;
    return rows > 0 ? PRESENT_STRIP * rows : 0;
}

u32 beam_wait(const Beam *b, u32 now, const PresentPlan *p, i32 face_bytes)
{
    if (!b->period || !b->row_kb) return 0;
    auto took = [](i32 bytes, i32 per_kb) { return (i32)(((u32)bytes * (u32)per_kb) >> 10); };
    // Half the strips' rows are above the band (to a row a strip).
    i32 above = took(strip_bytes(p) / 2, b->strip_kb), band = took(VIEW_W * p->m, b->row_kb), below = above;
    i32 face = took(face_bytes, b->row_kb), t = p->tallest, mtop = slice_top(p->m);
    Spread s;
    // The strips go strip by strip (any row of theirs at any time of theirs),
    // the band and the face row by row.
    s.rows(b, VIEW_Y + slice_top(t), VIEW_Y + mtop, 0, above, false);
    s.rows(b, VIEW_Y + mtop, VIEW_Y + mtop + p->m, above, above + band, true);
    s.rows(b, VIEW_Y + mtop + p->m, VIEW_Y + slice_top(t) + t, above + band, above + band + below, false);
    if (face_bytes) s.rows(b, FACE_Y, FACE_Y + FACE_H, above + band + below, above + band + below + face, true);
    // A margin for the estimate (interrupts, the rows' own scan time).
    i32 margin = (i32)(b->period / 128) + (above + band + below + face) / 16;
    i32 width = s.hi - s.lo + 2 * margin, period = (i32)b->period;
    if (s.hi < s.lo) return 0; // nothing to send
    if (width >= period) {     // no start fits: the start of the next retrace
        u32 into = (now - b->anchor) % b->period;
        return b->period - into;
    }
    i32 x = ((i32)((now - b->anchor) % b->period) + (s.lo - margin) % period + period) % period;
    return x < period - width ? 0 : (u32)(period - x);
}

void beam_presented(Beam *b, u32 end)
{
    if (!b->period) {
        ++b->shown;
        return;
    }
    // Kept in step: in a retrace now (its 2 lines), the anchor is put here,
    // and over BEAM_REMEASURE refreshes or more since the last, the refresh
    // is measured again (the anchor's 2 lines of doubt then weigh little).
    if (plat::in_retrace()) {
        u32 n = (end - b->anchor + b->period / 2) / b->period;
        if (n >= BEAM_REMEASURE) set_period(b, (end - b->anchor) / n);
        b->anchor = end;
    }
    u32 refresh = (end - b->anchor) / b->period;
    if (refresh != b->refresh) ++b->shown;
    b->refresh = refresh;
}
