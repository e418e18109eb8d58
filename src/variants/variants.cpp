// variants.cpp -- the seed, fine and dda variants of variants.h (float:
// float.cpp) and their wiring into the engine.
#include "variants/variants.h"
#include "base/checked.h"

#if !defined(RC_DOS)
u32 range_violations = 0;
#endif

const char *const PRECISION_NAMES[PRECISIONS] = {"seed", "fine", "dda", "float"};

bool precision_by_name(const char *name, Precision *out)
{
    for (int p = 0; p < PRECISIONS; ++p)
        if (equal_nocase(name, PRECISION_NAMES[p])) {
            *out = (Precision)p;
            return true;
        }
    return false;
}

namespace {

constexpr i32 NOTHING = 0x7FFFFFFF;
constexpr i32 FAR_LIMIT = 1 << 29; // 8192 units in 16.16: beyond any ray inside the map
constexpr u32 CROSS_LIMIT = (u32)WORLD << 16;

i32 abs32(i32 v) { return v < 0 ? -v : v; }

// n / d and n % d for a quotient below 2^32: one 386 DIV in RAYCASTR.EXE (a
// u64 division would be a software long division, ~20 times slower).
struct DivMod {
    u32 q, r;
};
DivMod divmod_64_32(u64 n, u32 d)
{
#if defined(RC_DOS)
    u32 q, r;
    __asm__("divl %4" : "=a"(q), "=d"(r) : "a"((u32)n), "d"((u32)(n >> 32)), "rm"(d));
    return DivMod{q, r};
#else
    return DivMod{fitsu32(n / d), (u32)(n % d)};
#endif
}
u32 div_64_32(u64 n, u32 d) { return divmod_64_32(n, d).q; }

// 64 units / |r| in 16.16 (r a 16.16 direction component), capped at
// FAR_LIMIT: |r| <= 2^9 gives at least 2^29 already.
i32 per_cell(i32 r)
{
    u32 m = (u32)abs32(r);
    return m <= (1u << 9) ? FAR_LIMIT : (i32)div_64_32((u64)1 << 38, m);
}

// units / |r| in 16.16 (units 0..64 to the first boundary), capped at
// FAR_LIMIT; units < |r| keeps the quotient below 2^32.
i32 first_boundary(i32 units, i32 r)
{
    u32 m = (u32)abs32(r);
    if ((u32)units >= m) return FAR_LIMIT;
    u32 q = div_64_32((u64)(u32)units << 32, m);
    return q > (u32)FAR_LIMIT ? FAR_LIMIT : (i32)q;
}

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

// Rounded perpendicular distance in units: length (16.16) x cos (2.30).
i32 perp_units(u32 length, fix2_30 cosine)
{
    i64 perp = (i64)length * cosine;
    return fits32((perp + ((i64)1 << 45)) >> 46);
}

// The nearest quarter degree of 4 * pov + offset (+ 1/2) in fine units.
i32 fine_to_quarter(i32 a) { return ((a + 2) >> 2) % ANGLES; }

CameraTables cameras;
bool cameras_ready = false;
} // namespace

const CameraTables *camera_tables()
{
    if (cameras_ready) return &cameras;
    constexpr i64 TAN30_Q30 = 619925131; // tan 30 degrees * 2^30
    for (int i = 0; i < VIEW_W; ++i) {
        i64 cam = TAN30_Q30 * (2 * i - (VIEW_W - 1)) / VIEW_W;
        cameras.camera[i] = (fix16_16)((cam + (1 << 13)) >> 14);
    }
    for (int i = VIEW_W / 2; i < VIEW_W; ++i) {
        i32 q = (atan_column(i, 8 * 360) + 1) >> 1; // floor in 1/8 degrees -> nearest 1/4
        cameras.quarter[i] = (i16)q;
        cameras.quarter[VIEW_W - 1 - i] = (i16)-q;
    }
    cameras_ready = true;
    return &cameras;
}

i32 atan_column(int i, i32 per_turn)
{
    if (i < VIEW_W / 2) return -atan_column(VIEW_W - 1 - i, per_turn) - 1;
    // tan(o) <= (i - 119.5) / (120 sqrt 3)  <=>  240 sqrt3 sin o <= (2i - 239) cos o
    constexpr u64 K240_SQRT3_Q20 = 435884858; // 240 sqrt 3 * 2^20
    i64 v = 2 * i - (VIEW_W - 1);
    i32 lo = 0, hi = per_turn / 8; // atan < 45 degrees here
    while (lo < hi) {              // largest o with the inequality
        i32 mid = (lo + hi + 1) / 2;
        i64 s, c;
        sin_cos_q62_n(mid, per_turn, &s, &c);
        u64 lhs = K240_SQRT3_Q20 * (u64)(s >> 32), rhs = ((u64)v * (u64)(c >> 32)) << 20;
        if (lhs <= rhs) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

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

// ---- seed -----------------------------------------------------------------

void gen_view_seed(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v, i32 *raw)
{
    gen_view(w, t, x, y, angle, v);
    if (!raw) return;
    for (int i = 0; i < VIEW_W; ++i) {
        RayHit h = cast_ray(w, t, x, y, v->slice[i].angle);
        raw[i] = h.style ? perp_units((u32)h.length, t->view_cos[i]) : NOTHING;
    }
}

// ---- fine -----------------------------------------------------------------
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

// ---- dda ------------------------------------------------------------------
// lodev's DDA in 16.16: ray direction = dir + plane * cameraX with |dir| = 1
// and |plane| = tan 30 degrees, cameraX = (i - 119.5) / 120.  sideDist and
// deltaDist are perpendicular distances (world units, 16.16), so the wall
// distance needs no fish-eye correction.  Both are capped at FAR_LIMIT
// (out of the map), so every sum stays below 2^30.

namespace {
// The texture column (before the orientation) of a hit at 16.16 cross on
// the face of cell `cell` along the wall (map_y for an X wall, map_x for a
// Y wall): the cross's unit on that face, held to it.  The cross comes
// from the rounded perp * r, so a hit at a face's end may land a hair past
// it; it shows that end's column (the far end's 63, not the next face's 0),
// as the walk found this cell's face.  (The rounding moves it well under a
// unit: asm/variants.asm takes the difference modulo 256.)
u8 dda_column(fix16_16 cross, i32 cell)
{
    i32 u = (cross >> 16) - cell * CELL;
    return (u8)(u < 0 ? 0 : u >= TEX ? TEX - 1 : u);
}
} // namespace

void gen_view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v, i32 *raw)
{
    const CameraTables *c = camera_tables();
    fix16_16 dir_x = (t->cosine[angle] + (1 << 13)) >> 14, dir_y = (t->sine[angle] + (1 << 13)) >> 14;
    for (int i = 0; i < VIEW_W; ++i) {
        fix16_16 cam16 = c->camera[i]; // tan30 * cameraX
        fix16_16 rdx = fits32(dir_x - (((i64)dir_y * cam16 + 0x8000) >> 16));
        fix16_16 rdy = fits32(dir_y + (((i64)dir_x * cam16 + 0x8000) >> 16));
        i32 map_x = x >> 6, map_y = y >> 6;
        bool east = rdx > 0, south = rdy > 0;
        // per-cell and first-boundary distances; 0 direction: never crosses
        i32 delta_x = FAR_LIMIT, delta_y = FAR_LIMIT, side_x = FAR_LIMIT, side_y = FAR_LIMIT;
        if (rdx) {
            delta_x = per_cell(rdx); // 64 units / |rdx|
            side_x = first_boundary(east ? (map_x + 1) * CELL - x : x - map_x * CELL, rdx);
        }
        if (rdy) {
            delta_y = per_cell(rdy);
            side_y = first_boundary(south ? (map_y + 1) * CELL - y : y - map_y * CELL, rdy);
        }
        u8 style = 0, col = 0;
        i32 perp = 0;
        bool y_wall = false;
        for (;;) {
            if (side_x < side_y) {
                if (side_x >= FAR_LIMIT) break;
                u8 f = w->xwall[map_y * MAP_CELLS + map_x + (east ? 1 : 0)];
                if (f) {
                    if (f == EDGE) break;
                    perp = side_x;
                    fix16_16 cross = fits32(((i64)y << 16) + (((i64)perp * rdy) >> 16));
                    col = dda_column(cross, map_y);
                    style = f, col = east ? col : (u8)(TEX - 1 - col);
                    break;
                }
                map_x += east ? 1 : -1;
                side_x += delta_x;
            } else {
                if (side_y >= FAR_LIMIT) break;
                u8 f = w->ywall[(map_y + (south ? 1 : 0)) * MAP_CELLS + map_x];
                if (f) {
                    if (f == EDGE) break;
                    perp = side_y;
                    y_wall = true;
                    fix16_16 cross = fits32(((i64)x << 16) + (((i64)perp * rdx) >> 16));
                    col = dda_column(cross, map_x);
                    style = f, col = south ? (u8)(TEX - 1 - col) : col;
                    break;
                }
                map_y += south ? 1 : -1;
                side_y += delta_y;
            }
        }
        i32 qa = angle + c->quarter[i];
        qa = qa < 0 ? qa + ANGLES : qa >= ANGLES ? qa - ANGLES : qa;
        finish_column(v, i, style, col, y_wall, (perp + 0x8000) >> 16, qa, raw);
    }
}

// The float variant's Slice.angle (float.cpp has no tables).
i32 variant_quarter_offset(int i) { return camera_tables()->quarter[i]; }

void view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v)
{
    gen_view_fine(w, f, x, y, angle, v, nullptr);
}
void view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v)
{
    gen_view_dda(w, t, x, y, angle, v, nullptr);
}
void view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v) { gen_view_float(w, x, y, angle, v, nullptr); }
