// tables.cpp -- builds the tables of tables.h with integer arithmetic.
//
// sin and cos are summed as Taylor series in Q62 (62 fraction bits) over
// [0, 45] degrees; the other octants follow by symmetry.  Every derived
// table is one rounded 64-bit division of those, so each entry is within
// one unit in the last place of its format (the host tests check this
// against <cmath>).
//
// build_trig sums each of the 181 octant angles (0..45 degrees) once and
// makes its four ratios once, writes the two first-quadrant angles that
// fold onto it, and turns those by 90, 180 and 270 degrees; its divisions
// have 32-bit divisors (two 386 DIVs each).  That is
// the per-angle build_trig_reference, entry for entry (test_tables), in a
// small part of its time: RAYCASTR.EXE's start-up (docs/performance.md).
#include "render/tables.h"

namespace {

constexpr u64 ONE_Q62 = (u64)1 << 62;
constexpr u64 PI_Q62 = 0xC90FDAA22168C235ull; // pi * 2^62, rounded (> 2^63: u64)

// (a * b) >> 62 for a, b < 2^63, from 32-bit partial products.
u64 mul_q62(u64 a, u64 b)
{
    u64 al = (u32)a, ah = a >> 32, bl = (u32)b, bh = b >> 32;
    u64 ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    u64 mid = (ll >> 32) + (u32)lh + (u32)hl;
    u64 hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
    u64 lo = (mid << 32) | (u32)ll;
    return (hi << 2) | (lo >> 62);
}

// n / d, exactly, for a 32-bit d: on DOS two 32-bit DIVs (the high half
// first, so the second quotient fits), not the runtime's 64-bit long
// division; elsewhere the compiler's own.
u64 div32(u64 n, u32 d)
{
#if defined(RC_DOS)
    u32 hi = (u32)(n >> 32), lo = (u32)n, qh = hi / d, r = hi % d, ql;
    __asm__("divl %[d]" : "=a"(ql), "+d"(r) : "a"(lo), [d] "rm"(d) : "cc");
    return (u64)qh << 32 | ql;
#else
    return n / d;
#endif
}

// sin x and cos x for 0 <= x <= pi/4, x in Q62.
void taylor(u64 x, u64 *s, u64 *c)
{
    u64 x2 = mul_q62(x, x);
    u64 ts = x, tc = ONE_Q62, sum_s = x, sum_c = ONE_Q62;
    for (u32 k = 1; k <= 10; ++k) { // x^21 / 21! < 2^-62 for x <= pi/4
        ts = div32(mul_q62(ts, x2), (2 * k) * (2 * k + 1));
        tc = div32(mul_q62(tc, x2), (2 * k - 1) * (2 * k));
        if (k & 1) sum_s -= ts, sum_c -= tc;
        else sum_s += ts, sum_c += tc;
        if (!(ts | tc)) break; // every later term is 0 too
    }
    *s = sum_s;
    *c = sum_c;
}

// round(num / den * 2^shift) for 2^54 <= den < 2^63 in num's Q format.
// den is cut to its top 32 bits (relative error < 2^-31) so the division
// has a 32-bit divisor: two 386 DIVs in RAYCASTR.EXE, not a long division.
i32 ratio(u64 num, u64 den, int shift)
{
    int cut = 0;
    while ((den >> cut) >> 32) ++cut;      // cut > shift for these dens
    u64 q = div32(num, (u32)(den >> cut)); // = num / den * 2^cut
    int down = cut - shift;
    return (i32)((q + ((u64)1 << (down - 1))) >> down);
}

i32 sign(i64 v) { return v < 0 ? -1 : 1; }
u64 mag(i64 v) { return v < 0 ? (u64)-v : (u64)v; }

} // namespace

void sin_cos_q62_n(i32 angle, i32 per_turn, i64 *sin_q62, i64 *cos_q62)
{
    angle %= per_turn;
    if (angle < 0) angle += per_turn;
    i32 q90 = per_turn / 4, quadrant = angle / q90, in_q = angle % q90;
    bool upper = 2 * in_q > q90; // fold 45..90 onto 0..45
    i32 oct = upper ? q90 - in_q : in_q;
    u64 s, c;
    taylor(PI_Q62 / (u64)(per_turn / 2) * (u64)oct, &s, &c);
    if (upper) {
        u64 t = s;
        s = c;
        c = t;
    }
    i64 sv = (i64)s, cv = (i64)c;
    switch (quadrant) {
    case 0:
        *sin_q62 = sv;
        *cos_q62 = cv;
        break;
    case 1:
        *sin_q62 = cv;
        *cos_q62 = -sv;
        break;
    case 2:
        *sin_q62 = -sv;
        *cos_q62 = -cv;
        break;
    default:
        *sin_q62 = -cv;
        *cos_q62 = sv;
        break;
    }
}

void sin_cos_q62(i32 angle, i64 *sin_q62, i64 *cos_q62) { sin_cos_q62_n(angle, ANGLES, sin_q62, cos_q62); }

namespace {

// One octant angle's sin and cos, v[0] and v[1], and the ratios the tables
// take of them: r22[i] = v[i] / v[1 - i] in 16.16 times 64, inv[i] = 1 /
// v[i] in 16.16 (0 where the divisor is 0).
struct Octant {
    u64 v[2];
    i32 r22[2], inv[2];
};

// Angle a of the first quadrant from its octant's values, v[js] = |sin|.
void put_angle(TrigTables AUX *t, i32 a, const Octant &o, int js)
{
    int jc = 1 - js;
    t->sine[a] = (i32)((o.v[js] + (1ull << 31)) >> 32);
    t->cosine[a] = (i32)((o.v[jc] + (1ull << 31)) >> 32);
    t->xstep_y[a] = o.r22[js];
    t->ystep_x[a] = o.r22[jc];
    t->sec_abs[a] = o.inv[jc];
    t->csc_abs[a] = o.inv[js];
}
} // namespace

// The first quadrant from the octants, then each angle from the one 90
// degrees before it: sin(a + 90) = cos a, cos(a + 90) = -sin a.
void build_trig(TrigTables AUX *t)
{
    for (i32 oct = 0; oct <= ANGLE_90 / 2; ++oct) {
        Octant o;
        taylor(PI_Q62 / ANGLE_180 * (u64)oct, &o.v[0], &o.v[1]);
        for (int i = 0; i < 2; ++i) {
            o.r22[i] = o.v[1 - i] ? ratio(o.v[i], o.v[1 - i], 22) : 0;
            o.inv[i] = o.v[i] ? ratio(ONE_Q62, o.v[i], 16) : 0;
        }
        put_angle(t, oct, o, 0);
        if (oct && oct < ANGLE_90 / 2) put_angle(t, ANGLE_90 - oct, o, 1); // 90 - oct folds onto oct
    }
    // The tables pair up, (sine, cosine), (xstep_y, ystep_x), (sec_abs,
    // csc_abs): the first of a pair takes the second's value 90 degrees
    // back, the second the first's, negated in the first two pairs.
    static_assert(sizeof(fix2_30) == 4 && sizeof(fix16_16) == 4, "the tables are i32 rows");
    for (int pair = 0; pair < 3; ++pair) {
        i32 AUX *p = (i32 AUX *)t->sine + pair * 2 * ANGLES;
        i32 neg = pair < 2 ? -1 : 1;
        for (i32 a = ANGLE_90; a < ANGLES; ++a) {
            p[a] = p[ANGLES + a - ANGLE_90];
            p[ANGLES + a] = neg * p[a - ANGLE_90];
        }
    }
    for (i32 i = 0; i < VIEW_W; ++i) // cos > 0 here: the same rounding
        t->view_cos[i] = t->cosine[(i - VIEW_W / 2 + ANGLES) % ANGLES];
}

// The first build: every angle's own Taylor sums and divisions.
void build_trig_reference(TrigTables AUX *t)
{
    for (i32 a = 0; a < ANGLES; ++a) {
        i64 s, c;
        sin_cos_q62(a, &s, &c);
        t->sine[a] = sign(s) * (i32)((mag(s) + (1ull << 31)) >> 32);
        t->cosine[a] = sign(c) * (i32)((mag(c) + (1ull << 31)) >> 32);
        bool no_x = (c == 0), no_y = (s == 0);
        t->xstep_y[a] = no_x ? 0 : sign(s) * ratio(mag(s), mag(c), 22); // 64 * 2^16
        t->ystep_x[a] = no_y ? 0 : sign(c) * ratio(mag(c), mag(s), 22);
        t->sec_abs[a] = no_x ? 0 : ratio(ONE_Q62, mag(c), 16);
        t->csc_abs[a] = no_y ? 0 : ratio(ONE_Q62, mag(s), 16);
    }
    for (i32 i = 0; i < VIEW_W; ++i) {
        i64 s, c;
        sin_cos_q62(i - VIEW_W / 2, &s, &c);
        t->view_cos[i] = (i32)((c + ((i64)1 << 31)) >> 32);
    }
}

// height[d] = height_scale / max(d, MIN_DISTANCE), at most MAX_HEIGHT, run
// by run: the distances of one height `rows` end at height_scale / rows, so
// two divisions a height (about 200 at 10000) fill all 6145 entries.
void build_heights(HeightTables *h, i32 height_scale)
{
    h->height_scale = height_scale;
    for (i32 d = 0; d <= MAX_DISTANCE;) {
        i32 rows = height_scale / (d < MIN_DISTANCE ? MIN_DISTANCE : d);
        i32 last = rows ? height_scale / rows : MAX_DISTANCE; // >= MIN_DISTANCE and d
        if (last > MAX_DISTANCE) last = MAX_DISTANCE;
        i16 v = (i16)(rows > MAX_HEIGHT ? MAX_HEIGHT : rows);
        while (d <= last) h->height[d++] = v;
    }
    for (i32 rows = 0; rows <= MAX_HEIGHT; ++rows)
        h->scale[rows] = rows ? (TEX << 16) / rows : 0; // floor: texel < 64 always
}
