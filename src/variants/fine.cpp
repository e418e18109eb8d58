// fine.cpp -- the fine variant (variants.h): 1/16 degree tables, one line
// for both walks.  Its 386 twin is asm/fine.asm.
#include "variants/variants.h"
#include "variants/arith.h"

namespace {

// round(num / den * 2^frac) by binary long division (num, den < 2^63, the
// quotient below 2^31): no FPU, no 64-bit divisor beyond what rt.cpp has.
u32 div_round(u64 num, u64 den, int frac)
{
    u64 q = num / den, r = num % den;
    for (int b = 0; b <= frac; ++b) { // one bit more, for rounding
        r <<= 1;
        q <<= 1;
        if (r >= den) r -= den, q |= 1;
    }
    return fitsu32((q + 1) >> 1);
}

// The nearest quarter degree of 4 * pov + offset (+ 1/2) in fine units.
i32 fine_to_quarter(i32 a) { return ((a + (1 << (FINE_BITS - 1))) >> FINE_BITS) % ANGLES; }
} // namespace

void build_fine(FineTables AUX *f)
{
    constexpr i32 PER_TURN = 2 * FINE_ANGLES; // 1/32 degree: the half steps
    for (i32 k = 0; k < FINE_Q; ++k) {
        i64 s, c;
        sin_cos_q62_n(2 * k + 1, PER_TURN, &s, &c);
        f->tan_q[k] = (fix12_20)div_round((u64)s, (u64)c, 20);
        f->sec_q[k] = (fix12_20)div_round((u64)1 << 62, (u64)c, 20);
    }
    for (int i = 0; i < VIEW_W; ++i) {
        i32 o = atan_column(i, FINE_ANGLES);
        f->offset[i] = (i16)o;
        i64 s, c;
        sin_cos_q62_n(2 * o + 1, PER_TURN, &s, &c);
        f->view_cos[i] = (fix2_30)((c + ((i64)1 << 31)) >> 32);
    }
}

// Entry k of a quadrant is (k + 1/2) / 16 degrees, so no ray is exactly
// axial and no angle needs a special case.  The ray is one line for both
// walks: the line through the POV whose cross moves t = tan_q[k] / 2^20
// units a unit along, on the axis where that tangent is >= 1 (the major
// walk; 12.20 holds it to 2^-21, an angle within 2^-22 rad).  At a units
// along the major walk's cross offset is floor(a t / 16) (16.16); the minor
// walk meets the same line b units along at floor(b 2^36 / t), kept as
// quotient and remainder from boundary to boundary.  So at every grid
// corner both walks agree on which side of it the ray passes (a t against
// b 2^20; equal: through it, into the cell beyond both lines).  With two
// separately rounded tangents a ray beside a corner could slip between them.

namespace {
struct FineAxis {
    u8 face;
    i32 along;
    u8 column; // the hit's unit along its face (face_column)
};

// A walk's cross: base (the POV's cross coordinate << 16) plus or minus
// the offset, with bias -1 toward negative cross (as cast.cpp: a cross
// exactly on a line names the cell the ray enters, and its texture column
// is that face's last, face_column).
struct Cross {
    fix16_16 base, bias;
    bool forward;
    fix16_16 at(i32 offset) const { return base + (forward ? offset : -offset) + bias; }
    fix16_16 step(fix16_16 cross, i32 by) const { return forward ? cross + by : cross - by; }
};

// One boundary map: xwall (line stride MAP_CELLS, boundary stride 1) or
// ywall (1, MAP_CELLS); strides at run time keep RAYCASTR.EXE's code small.
struct BoundaryMap {
    const u8 *map;
    i32 line_stride, boundary_stride;
    u8 at(i32 k, fix16_16 cross) const { return map[(cross >> 22) * line_stride + k * boundary_stride]; }
};

// The major walk: cross offset floor(a * t / 16) at a units along, 4 t
// more per boundary, both capped at FAR_LIMIT (already out of the map).
[[gnu::noinline]] FineAxis major_walk(const BoundaryMap &m, i32 p, const Cross &c, bool forward, fix12_20 t)
{
    i32 along = (p & ~(CELL - 1)) + (forward ? CELL : 0);
    i64 partial = ((i64)abs32(along - p) * t) >> 4;
    i64 step64 = (i64)t << 2;
    fix16_16 step = (fix16_16)(step64 > FAR_LIMIT ? FAR_LIMIT : step64);
    fix16_16 cross = c.at((i32)(partial > FAR_LIMIT ? FAR_LIMIT : partial));
    for (i32 k = along >> 6, n = MAP_CELLS + 1; n > 0; --n, k += forward ? 1 : -1) {
        if ((u32)cross >= CROSS_LIMIT) break;
        u8 f = m.at(k, cross);
        if (f) return f == EDGE ? FineAxis{0, 0, 0} : FineAxis{f, k << 6, face_column(cross, c.bias)};
        cross = c.step(cross, step);
    }
    return FineAxis{0, 0, 0};
}

// The minor walk: cross offset floor(b * 2^36 / t) at b units along (t >=
// 2^20: at most 2^22), 2^42 / t more per boundary, quotient and remainder
// carried exactly.
[[gnu::noinline]] FineAxis minor_walk(const BoundaryMap &m, i32 p, const Cross &c, bool forward, fix12_20 t)
{
    i32 along = (p & ~(CELL - 1)) + (forward ? CELL : 0);
    DivMod first = divmod_64_32((u64)abs32(along - p) << 36, (u32)t);
    DivMod per = divmod_64_32((u64)1 << 42, (u32)t);
    fix16_16 cross = c.at((i32)first.q);
    u32 rest = first.r;
    for (i32 k = along >> 6, n = MAP_CELLS + 1; n > 0; --n, k += forward ? 1 : -1) {
        if ((u32)cross >= CROSS_LIMIT) break;
        u8 f = m.at(k, cross);
        if (f) return f == EDGE ? FineAxis{0, 0, 0} : FineAxis{f, k << 6, face_column(cross, c.bias)};
        rest += per.r;
        bool carry = rest >= (u32)t;
        if (carry) rest -= (u32)t;
        cross = c.step(cross, (i32)per.q + carry);
    }
    return FineAxis{0, 0, 0};
}

u32 fine_length(i32 along, i32 p, fix12_20 sec)
{
    i64 l = ((i64)abs32(along - p) * sec + 8) >> 4;
    return (u32)(l > 0x7FFFFFFF ? 0x7FFFFFFF : l);
}
} // namespace

void gen_view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v, i32 *raw)
{
    for (int i = 0; i < VIEW_W; ++i) {
        i32 a = 4 * angle + f->offset[i];
        if (a < 0) a += FINE_ANGLES;
        if (a >= FINE_ANGLES) a -= FINE_ANGLES;
        i32 quadrant = a / FINE_Q, k = a % FINE_Q;
        bool east = quadrant == 0 || quadrant == 3, south = quadrant <= 1;
        i32 kx = (quadrant & 1) ? FINE_Q - 1 - k : k, ky = FINE_Q - 1 - kx;
        Cross cy{y << 16, south ? 0 : -1, south}, cx{x << 16, east ? 0 : -1, east};
        FineAxis hx, hy;
        BoundaryMap xm{w->xwall, MAP_CELLS, 1}, ym{w->ywall, 1, MAP_CELLS};
        if (kx >= FINE_Q / 2) { // steep: XZ is the major walk, tan_q[kx] >= 1
            hx = major_walk(xm, x, cy, east, f->tan_q[kx]);
            hy = minor_walk(ym, y, cx, south, f->tan_q[kx]);
        } else {
            hy = major_walk(ym, y, cx, south, f->tan_q[ky]);
            hx = minor_walk(xm, x, cy, east, f->tan_q[ky]);
        }
        u32 lx = hx.face ? fine_length(hx.along, x, f->sec_q[kx]) : 0xFFFFFFFF;
        u32 ly = hy.face ? fine_length(hy.along, y, f->sec_q[ky]) : 0xFFFFFFFF;
        u8 style = 0, col = 0;
        u32 len = 0;
        if (hx.face && lx <= ly) {
            style = hx.face, len = lx, col = east ? hx.column : (u8)(TEX - 1 - hx.column);
        } else if (hy.face) {
            style = hy.face, len = ly, col = south ? (u8)(TEX - 1 - hy.column) : hy.column;
        }
        bool y_wall = style && !(hx.face && lx <= ly);
        finish_column(v, i, style, col, y_wall, style ? perp_units(len, f->view_cos[i]) : 0, fine_to_quarter(a), raw);
    }
}
