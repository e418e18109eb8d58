// variants.h -- precision variants of GenView, chosen with /P:name.
//
// Each fills View[240] exactly as gen_view (cast.cpp) does:
// Slice.angle in 1/4 degrees (the nearest one when the variant's ray is
// finer), the same texture-column orientation, the MIN/MAX distance clamps
// and style 0 for nothing hit.  docs/accuracy.md measures them.
//   seed   gen_view as built: 1/4 degree tables, rays 1/4 degree apart
//   fine   1/16 degree tables with a half-step offset (no 0 or infinite
//          entry), rays atan-spaced (even on the projection plane)
//   dda    grid DDA with a direction vector and a camera plane, 16.16
//   float  IEEE double, + - * / only (src/variants/float.cpp)
#pragma once
#include "render/cast.h"
#include "base/text.h"

enum class Precision : u8 { SEED, FINE, DDA, FLOAT };

// fine's and dda's cap of a 16.16 distance along a ray: 8192 units, beyond
// any ray inside the map.
constexpr i32 FAR_LIMIT = 1 << 29;
constexpr int PRECISIONS = 4;
extern const char *const PRECISION_NAMES[PRECISIONS];     // "seed", "fine", "dda", "float"
bool precision_by_name(const char *name, Precision *out); // case-insensitive

// ---- fine: 1/16 degree, 5760 a turn; entry k stands for (k + 1/2) / 16 degrees.
constexpr int FINE_BITS = 2; // fine units a quarter degree: 1 << FINE_BITS
constexpr i32 FINE_ANGLES = ANGLES << FINE_BITS, FINE_Q = FINE_ANGLES / 4;
struct FineTables {
    fix12_20 tan_q[FINE_Q];   // tan((k + 1/2) / 16 deg), k = 0..1439 (first quadrant)
    fix12_20 sec_q[FINE_Q];   // 1 / cos((k + 1/2) / 16 deg)
    i16 offset[VIEW_W];       // column i's ray: 4 * pov + offset[i] (then + 1/2)
    fix2_30 view_cos[VIEW_W]; // cos((offset[i] + 1/2) / 16 deg): fish-eye correction
};
static_assert(sizeof(FineTables) <= 0x10000, "fine tables must fit one segment");
void build_fine(FineTables AUX *f);

// floor(atan((i - 119.5) / focal) in units of 1/per_turn of a turn), focal
// = 120 / tan 30 deg (the 60 degree view), integer arithmetic only.
i32 atan_column(int i, i32 per_turn);

// Every variant; raw (optional, VIEW_W entries) gets each column's
// perpendicular distance before the MIN/MAX clamps (0x7FFFFFFF: nothing).
// t: the trig tables (seed, dda); f: the fine tables (fine only).
void gen_view_seed(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v, i32 *raw);
void gen_view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v, i32 *raw);
void gen_view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v, i32 *raw);
void gen_view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v, i32 *raw); // float.cpp

// float's frame constants as the bits of doubles, which the files built
// without the 387 only hand on (to asm_view_float): the view angle's cos and
// sin (sin_cos_q62 rounded to 2^-52) and the focal length 120 / tan 30.
struct FloatFrame {
    u64 cos_bits, sin_bits, focal_bits;
};
FloatFrame float_frame(i32 angle); // float.cpp

// dda's and float's Slice.angle: pov + this, the nearest 1/4 degree of
// atan((i - 119.5) / focal).
i32 variant_quarter_offset(int i);

// The pinhole columns (built on first use, in DGROUP; asm/dda.asm and
// asm/float.asm read them): dda's camera factor and dda's and float's angle
// offset.
struct CameraTables {
    fix16_16 camera[VIEW_W]; // tan 30 * (i - 119.5) / 120, 16.16
    i16 quarter[VIEW_W];     // the nearest 1/4 degree of atan((i - 119.5) / focal)
};
const CameraTables *camera_tables();

// The variants as routines.h slots (no raw distances): the C++ reference.
void view_fine(const WallMaps *w, const FineTables AUX *f, i32 x, i32 y, i32 angle, View *v);
void view_dda(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
void view_float(const WallMaps *w, i32 x, i32 y, i32 angle, View *v);

// The shared ending of a column: clamps, Slice.  y_wall: the hit is on a
// wall of constant y (sidelight darkens those).
inline void finish_column(View *v, int i, u8 style, u8 texcol, bool y_wall, i32 raw_distance, i32 angle_q, i32 *raw)
{
    i32 d = !style                     ? MAX_DISTANCE - 1
        : raw_distance < MIN_DISTANCE  ? MIN_DISTANCE
        : raw_distance >= MAX_DISTANCE ? MAX_DISTANCE - 1
                                       : raw_distance;
    v->slice[i] = Slice{style, texcol, (u16)d, (i16)angle_q, (u8)(style && y_wall), 0};
    if (raw) raw[i] = style ? raw_distance : 0x7FFFFFFF;
}
