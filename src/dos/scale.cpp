// scale.cpp (DOS) -- builds the compiled wall scalers into DOS segments.
#include "dos/scale.h"
#include "dos/asm.h"
#include "platform.h"

namespace {
// Compiled scalers (after Wolfenstein 3-D): one routine per slice height,
// generated into two DOS-allocated code segments, both allocated at the
// first textured frame (before the report measures Memory) and never again.
// Called far with the texture column at si and screen + column at bp (the
// plain set; di for the lit one, see below), the scaler for height H does draw_column + draw_slice for that height
// with everything known in advance: step = scale = (TEX << 16) / H, top =
// (VIEW_H - H) >> 1 and, if top < 0 (a clipped slice), offset = -top * step,
// VIEW_H rows from row 0; row r's texel is (offset + r * step) >> 16.  Each
// row is a store, preceded by a load where the texel changes (see emit),
// and then CB (retf).  The lit set does the same with the colormap look-up
// after each load.
//   `segment`: heights 0..VIEW_H, made once, in as few segments as hold
//     them (one of 41 KB at 240x120, the lit set 57; two for the 320x160
//     benchmark build),
//     each allocated to its exact size; asm_scalers[rows] is each one's far
//     address.
//   `clipped_segment` (64 KB): CB at offset 0, then the clipped heights
//     (> VIEW_H) the current height table holds, smallest first (each
//     covers more distances than a taller one), made again into the same
//     bytes whenever the height scale changes; asm_clipped[rows -
//     VIEW_H - 1] is each one's offset, 0 for a height that did not fit
//     (asm/draw.asm draws those with `clipped`).  At most 664 bytes a
//     height: every clipped height fits up to height scale 14000 (10000:
//     73 heights, 42 KB); at 20000 108 of the 143 do.
// One set of scalers: the plain ones (asm_draw_walls) or the lit ones
// (asm_walls_lit_*), each in its own segments, built the first time a frame
// of its kind is drawn: a scene builds the one set its plan uses
// (/SELFTEST both).
struct Set {
    bool lit;
    u32 *far_table;     // asm_scalers / asm_lit_scalers
    u16 *clipped_table; // asm_clipped / asm_lit_clipped
    u16 *clipped_seg;   // asm_clipped_seg / asm_lit_clipped_seg
    Far segment[2], clipped_segment;
    bool tried;        // the segments were asked for
    i32 checked_scale; // the height scale last checked
    bool usable;       // false: draw with the C++ drawer
};
#ifdef RC_NO_EFFECTS // effects.h: plan_for; no lit set
Set sets[1] = {{false, asm_scalers, asm_clipped, &asm_clipped_seg, {}, {}, false, -1, false}};
#else
Set sets[2] = {{false, asm_scalers, asm_clipped, &asm_clipped_seg, {}, {}, false, -1, false},
               {true, asm_lit_scalers, asm_lit_clipped, &asm_lit_clipped_seg, {}, {}, false, -1, false}};
#endif
constexpr u32 CLIPPED_BYTES = 0x10000;

// Row 0's texel offset, the step, the first row and the rows drawn.
struct Shape {
    fix16_16 step, offset;
    i32 top, rows;
    explicit Shape(i32 height)
        : step(height ? (TEX << 16) / height : 0), offset(0), top((VIEW_H - height) >> 1), rows(height)
    {
        if (top < 0) { // clipped, as draw_column
            offset = -top * step;
            rows = VIEW_H;
            top = 0;
        }
    }
};

// A plain scaler is called with SS = FRAME and DS = AUX (asm_draw_walls
// runs on a stack in the frame segment), so neither its stores nor its
// loads need a segment override: on a 386SX every instruction byte is bus
// time.  Its row r is
//     8A 44 tt           mov al,[si+tt]            only when tt changes
//     88 86 dd dd        mov [bp+(top+r)*VIEW_W],al
// except that an even texel tt whose next one is tt + 1 loads both at once
// (the pair is one aligned word: one bus cycle on the SX's 16-bit bus) and
// tt + 1's rows store AH:
//     8B 44 tt           mov ax,[si+tt]
//     88 A6 dd dd        mov [bp+(top+r)*VIEW_W],ah
// A lit one is called with DS = FRAME and ds:bx the colormap row, looked up
// once per texel load (XLATB translates AL alone, so the lit set loads a
// texel at a time):
//     64 8A 44 tt D7     mov al,[fs:si+tt] / xlatb  only when tt changes
//     88 85 dd dd        mov [di+(top+r)*VIEW_W],al
// With the colormap in DGROUP (effects.h: 320x160) the look-up is 36 D7,
// ss xlatb.
constexpr u16 load_bytes(bool lit) { return lit ? 5 + LIGHT_IN_DGROUP : 3; }
constexpr u16 store_bytes(bool) { return 4; }
constexpr u32 LOAD_AL[2] = {0x00448Au, 0x00448A64u}, LOAD_AX = 0x00448Bu;       // [si+t]: t in the next byte
constexpr u32 STORE_AL[2] = {0x00008688u, 0x00008588u}, STORE_AH = 0x0000A688u; // [bp+d] / [di+d]: d above

// Row r's texel.
i32 texel(const Shape &s, i32 r) { return (s.offset + r * s.step) >> 16; }

// Texel t is loaded with the next texel drawn as one word: t is even, not
// the slice's last, and the next is t + 1.  Under a texel a row the texels
// rise one at a time; from one a row on the next row has the next.
bool pairs(i32 t, i32 next, i32 last, bool lit) { return !lit && !(t & 1) && next == t + 1 && t < last; }

// The loads emit makes at most: one for each texel drawn, less the pairs
// where every texel of a range is drawn (under a texel a row); from one a
// row on, one a row (exact from two a row on, or lit).
i32 loads(const Shape &s, bool lit)
{
    if (!s.rows) return 0;
    if (s.step >= 0x10000) return s.rows;
    i32 a = texel(s, 0), b = texel(s, s.rows - 1), n = b - a + 1; // every texel a..b, a word for each even t < b
    return lit || b == a ? n : n - ((b - 1) / 2 - (a + 1) / 2 + 1);
}

// The bytes emit(height, lit) makes at most, counted without making them:
// a store a row, the loads, 1 for the RETF.  A set's segments are sized and
// split by these counts (a scaler's own bytes are never more).
u16 size_of(i32 height, bool lit)
{
    Shape s(height);
    return (u16)(1 + store_bytes(lit) * s.rows + load_bytes(lit) * loads(s, lit));
}

// Writes height's scaler at `out` in the segment FS is bound to; returns
// its size.  Each instruction goes in as one dword (and a last byte)
// rather than byte by byte.
u16 emit(i32 height, bool lit, u8 AUX *out)
{
    Shape s(height);
    u8 AUX *o = out;
    i32 last = s.rows ? texel(s, s.rows - 1) : 0, now = -1, in_ah = -1; // in_ah: the texel AH holds
    u32 store = 0, d = (u32)(s.top * VIEW_W) << 16;
    fix16_16 offset = s.offset;
    for (i32 r = 0; r < s.rows; ++r, offset += s.step, d += (u32)VIEW_W << 16) {
        i32 t = offset >> 16;
        if (t != now) {
            now = t;
            store = STORE_AH; // t came with t - 1: mov [bp+d],ah
            if (t != in_ah) {
                bool word = pairs(t, s.step < 0x10000 ? t + 1 : (offset + s.step) >> 16, last, lit);
                *(u32 AUX *)o =
                    (word ? LOAD_AX : LOAD_AL[lit]) | (u32)t << (lit ? 24 : 16); // mov ax/al,[si+t] ([fs:si+t] lit)
                if (lit && LIGHT_IN_DGROUP) o[4] = 0x36;                         // ss
                if (lit) o[load_bytes(lit) - 1] = 0xD7;                          // xlatb
                o += load_bytes(lit); // (a plain load's 4th byte: the next store's)
                in_ah = word ? t + 1 : -1;
                store = STORE_AL[lit]; // mov [bp+d],al ([di+d] lit)
            }
        }
        *(u32 AUX *)o = store | d;
        o += store_bytes(lit);
    }
    *o++ = 0xCB; // retf
    return (u16)(o - out);
}

// FS while a scaler is written into its segment: the caller's is put back.
u16 fs_now()
{
    u16 seg;
    __asm__ volatile("movw %%fs, %0" : "=r"(seg));
    return seg;
}

bool build(Set *k)
{
    u32 size[2] = {0, 0};
    u16 bytes[VIEW_H + 1];
    int s = 0;
    for (i32 rows = 0; rows <= VIEW_H; ++rows) { // split as they come
        bytes[rows] = size_of(rows, k->lit);
        if (size[s] + bytes[rows] > 0x10000 && ++s == 2) return false;
        size[s] += bytes[rows];
    }
    for (int j = 0; j <= s; ++j)
        if (!plat::far_alloc(size[j], &k->segment[j])) { // all or none: the C++ drawer then
            plat::far_free(&k->segment[0]);
            return false;
        }
    Far caller{fs_now(), 0};
    u32 used = 0;
    s = 0;
    plat::bind_aux(k->segment[0]);
    for (i32 rows = 0; rows <= VIEW_H; ++rows) {
        if (used + bytes[rows] > size[s]) plat::bind_aux(k->segment[++s]), used = 0; // never later than the sizes split
        k->far_table[rows] = (u32)k->segment[s].seg << 16 | used;
        used += emit(rows, k->lit, aux_ptr<u8>(k->segment[s]) + used);
    }
    if (plat::far_alloc(CLIPPED_BYTES, &k->clipped_segment)) { // else `clipped` draws them all
        plat::bind_aux(k->clipped_segment);
        *aux_ptr<u8>(k->clipped_segment) = 0xCB;
        *k->clipped_seg = k->clipped_segment.seg;
    }
    plat::bind_aux(caller);
    return true;
}

// The clipped scalers for h's heights, smallest first, as many as fit.
void build_clipped(Set *k, const HeightTables *h)
{
    for (i32 i = 0; i < MAX_HEIGHT - VIEW_H; ++i) k->clipped_table[i] = 0;
    if (!k->clipped_segment.seg) return;
    Far caller{fs_now(), 0};
    plat::bind_aux(k->clipped_segment);
    u32 at = 1; // offset 0: the CB
    i32 last = -1, fits = 0;
    while (fits < MAX_DISTANCE && h->height[fits] > VIEW_H) ++fits; // the clipped ones are nearer
    for (i32 d = fits; d >= 0; --d) {                               // height[] falls with d: heights rise
        i32 rows = h->height[d];
        if (rows <= VIEW_H || rows == last) continue;
        last = rows;
        if (at + size_of(rows, k->lit) > CLIPPED_BYTES) continue; // a taller one may still fit
        k->clipped_table[rows - VIEW_H - 1] = (u16)at;
        at += emit(rows, k->lit, aux_ptr<u8>(k->clipped_segment) + (u16)at);
    }
    plat::bind_aux(caller);
}

// The scalers and `clipped` assume heights 0..MAX_HEIGHT and scale[rows] =
// (TEX << 16) / rows.
bool steps_as_assumed(const HeightTables *h)
{
    for (i32 d = 0; d <= MAX_DISTANCE; ++d)
        if (h->height[d] < 0 || h->height[d] > MAX_HEIGHT) return false;
    for (i32 rows = 0; rows <= MAX_HEIGHT; ++rows)
        if (h->scale[rows] != (rows ? (TEX << 16) / rows : 0)) return false;
    return true;
}

} // namespace

bool scalers_usable(const HeightTables *h, bool lit)
{
    Set *k = &sets[lit];
    if (h->height_scale != k->checked_scale) {
        if (!k->tried) {
            k->tried = true;
            build(k);
        }
        k->usable = k->segment[0].seg && steps_as_assumed(h);
        if (k->usable) build_clipped(k, h);
        k->checked_scale = h->height_scale;
    }
    return k->usable;
}
