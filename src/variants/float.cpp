// float.cpp -- the float variant: the grid intersection in IEEE double.
// The only file of RAYCASTR.EXE compiled without -mno-80387 (cmake/dos.cmake,
// FLOAT).  Every value is a double made by + - * / alone, no transcendental:
// the view's cos and sin are sin_cos_q62's (integer) rounded to 2^-52, the
// column's ray the unnormalised pinhole vector D = FOCAL (c, s) + o (-s, c),
// o = i - (VIEW_W - 1) / 2, so its perpendicular distance is t * FOCAL for the hit at
// P + t D.  While it runs the x87 rounds to 53 bits, to nearest
// (plat::fpu_double), and neither build contracts to FMA (-ffp-contract=off),
// so every operation rounds once as IEEE double: RAYCASTR.EXE's C++, its asm
// (asm/float.asm: asm_view_float) and the host's SSE2 give the same bits
// however the compiler keeps or spills them.  The interface is integers
// only: the other files cannot pass or return doubles.
#include "variants/variants.h"
#include "platform.h"
#include "render/tables.h"

namespace {

constexpr double FOCAL = 207.84609690826528; // 120 / tan 30 degrees

double from_bits(u64 b)
{
    double d;
    __builtin_memcpy(&d, &b, sizeof d);
    return d;
}
u64 to_bits(double d)
{
    u64 b;
    __builtin_memcpy(&b, &d, sizeof b);
    return b;
}

// A Q62 sine or cosine rounded to a multiple of 2^-52: |q| <= 2^52, exact.
double q62_to_double(i64 v) { return (double)((v + 512) >> 10) * 0x1p-52; }

struct Hit {
    u8 face;
    i32 cross; // the unit along the wall whose texel the hit shows, 0..WORLD-1
    double t;  // along D
};

// Walls of constant p (x for the XZ ray): boundaries k * 64 ahead, the
// cross coordinate q + t dq on each, looked up in the boundary map (xwall:
// line stride MAP_CELLS, boundary stride 1; ywall: 1, MAP_CELLS).  One
// out-of-line copy with the strides at run time keeps RAYCASTR.EXE's code small.
[[gnu::noinline]] Hit axis(const u8 *map, i32 line_stride, i32 boundary_stride, i32 p, i32 q, double dp, double dq)
{
    if (dp == 0) return Hit{0, 0, 0};
    i32 dk = dp > 0 ? 1 : -1, k = (p >> 6) + (dp > 0);
    double inv = 1.0 / dp;
    for (int n = 0; n <= MAP_CELLS; ++n, k += dk) {
        double t = (k * CELL - p) * inv, c = q + t * dq;
        if (!(c >= 0 && c < WORLD)) return Hit{0, 0, 0};
        i32 cross = (i32)c, line = cross >> 6;
        if (dq < 0 && c == line * CELL) { // on a line: the cell it enters, at its face's far end
            if (--line < 0) return Hit{0, 0, 0};
            --cross; // the face's last unit, not the next face's first
        }
        u8 f = map[line * line_stride + k * boundary_stride];
        if (f) return f == EDGE ? Hit{0, 0, 0} : Hit{f, cross, t};
    }
    return Hit{0, 0, 0};
}
} // namespace

FloatFrame float_frame(i32 angle)
{
    i64 s, c;
    sin_cos_q62(angle, &s, &c);
    return FloatFrame{to_bits(q62_to_double(c)), to_bits(q62_to_double(s)), to_bits(FOCAL)};
}

void gen_view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v, i32 *raw)
{
    u16 control = plat::fpu_double();
    FloatFrame fr = float_frame(angle);
    double c = from_bits(fr.cos_bits), s = from_bits(fr.sin_bits), focal = from_bits(fr.focal_bits);
    double fc = focal * c, fs = focal * s;
    for (int i = 0; i < VIEW_W; ++i) {
        double o = (2 * i - (VIEW_W - 1)) * 0.5;
        double dx = fc - o * s, dy = fs + o * c;
        Hit hx = axis(w->xwall, MAP_CELLS, 1, x, y, dx, dy);
        Hit hy = axis(w->ywall, 1, MAP_CELLS, y, x, dy, dx);
        bool on_x = hx.face && (!hy.face || hx.t <= hy.t);
        const Hit &h = on_x ? hx : hy;
        u8 col = (u8)(h.cross & (TEX - 1));
        if (on_x ? !(dx > 0) : dy > 0) col = (u8)(TEX - 1 - col);
        i32 d = h.face ? (i32)(h.t * focal + 0.5) : 0; // t * focal <= the map's diagonal
        i32 qa = angle + variant_quarter_offset(i);
        qa = qa < 0 ? qa + ANGLES : qa >= ANGLES ? qa - ANGLES : qa;
        finish_column(v, i, h.face, h.face ? col : 0, h.face && !on_x, d, qa, raw);
    }
    plat::fpu_restore(control);
}
