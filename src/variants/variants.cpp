// variants.cpp -- the variants' names, the camera tables the pinhole
// variants share, the seed variant (gen_view with raw distances) and the
// routines.h slots; fine, dda and float each have their own file.
#include "variants/variants.h"
#include "variants/arith.h"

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

// The float variant's Slice.angle (float.cpp has no tables).
i32 variant_quarter_offset(int i) { return camera_tables()->quarter[i]; }

// The routines.h slots: each variant without raw distances.
void view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v)
{
    gen_view_fine(w, f, x, y, angle, v, nullptr);
}
void view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v)
{
    gen_view_dda(w, t, x, y, angle, v, nullptr);
}
void view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v) { gen_view_float(w, x, y, angle, v, nullptr); }
