// cast.h -- the seed's two rays per column (RayXZ / RayYZ) and GenView.
#pragma once
#include "render/map.h"
#include "render/tables.h"

// What one axis ray found.  face: the boundary map value (0 = nothing: the
// ray left the map or was not cast).  along: the boundary's coordinate on
// the ray's stepping axis (world units, a multiple of 64); column: the
// hit's unit along its face, 0..63, before the orientation (face_column).
struct AxisHit {
    u8 face;
    i32 along;
    u8 column;
};

// The texture column, before the orientation of docs/design.md, of a walk's
// hit: `walked` is the 16.16 cross that chose the cell, the hit's own cross
// plus bias (-1 toward smaller cross: on a line the ray enters the cell
// below it).  It is the own cross's unit along the face, except at the far
// end of that face below -- the own cross exactly on the line -- where it
// is the face's last unit, TEX - 1, never the next face's 0.
// A walk's 16.16 cross coordinate at or beyond it (unsigned) has left the map.
constexpr u32 CROSS_LIMIT = (u32)WORLD << FIX16_BITS;
// CROSS_LIMIT's top byte, its only non-zero one: (u32)cross >= CROSS_LIMIT
// exactly when cross >> 24 >= CROSS_LIMIT_TOP (the asm walks test one byte).
constexpr u32 CROSS_LIMIT_TOP = CROSS_LIMIT >> 24;
static_assert((CROSS_LIMIT & 0xFFFFFF) == 0 && CROSS_LIMIT_TOP < 256, "CROSS_LIMIT is one byte at the top");
constexpr fix16_16 CELL_FRACTION = ((fix16_16)CELL << FIX16_BITS) - 1; // the 16.16 bits below a grid line
constexpr int CROSS_CELL_SHIFT = FIX16_BITS + CELL_BITS;               // a 16.16 cross >> 22: its cell
inline u8 face_column(fix16_16 walked, fix16_16 bias)
{
    fix16_16 own = walked - bias;
    return (u8)((((own & CELL_FRACTION) ? own : walked) >> 16) & (TEX - 1));
}

// The XZ ray steps from x boundary to x boundary (walls of constant x), the
// YZ ray from y boundary to y boundary.  (x, y) in world units.  Only the
// boundaries within `reach` units of the POV along the stepping axis are
// looked at (NO_REACH: all).  Finding nothing gives {0, 0, 0}.
constexpr i32 NO_REACH = 0x7FFFFFFF;
AxisHit ray_xz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach);
AxisHit ray_yz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach);

// The nearer of the two rays, as the seed's GenView and HitTest use it.
struct RayHit {
    u8 style;        // 0: nothing hit
    bool x_wall;     // the XZ ray won (ties go to it)
    u8 texcol;       // 0..63, orientation as in docs/design.md
    fix16_16 length; // along the ray, not yet cosine-corrected
};
RayHit cast_ray(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle);

// Perpendicular distance of a ray for view column i, rounded and clamped to
// MIN_DISTANCE..MAX_DISTANCE-1 as the height tables need: a 16.16 length
// times a 2.30 cosine is a 64-bit product with DISTANCE_SHIFT fraction bits.
constexpr int DISTANCE_SHIFT = FIX16_BITS + FIX30_BITS;
constexpr i64 DISTANCE_HALF = (i64)1 << (DISTANCE_SHIFT - 1);
i32 corrected_distance(const TrigTables AUX *t, fix16_16 length, int column);

struct Slice {
    u8 style; // 0: the ray left the map; drawn as void
    u8 texcol;
    u16 distance; // world units, MIN_DISTANCE..MAX_DISTANCE-1
    i16 angle;    // the ray's angle, engine units
    u8 side;      // 0: an X wall (the XZ ray won) or nothing, 1: a Y wall (sidelight)
    u8 pad;       // 0; keeps Slice 8 bytes (asm/cast.asm, asm/draw.asm: Slice_size)
};
struct View {
    Slice slice[VIEW_W];
};

// GenView: one ray pair per column from (x, y) looking at `angle`.
void gen_view(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v);
