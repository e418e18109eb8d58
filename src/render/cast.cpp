// cast.cpp -- see cast.h.
//
// Where the seed's 16-bit arithmetic breaks, this code differs on purpose:
//  * the first partial step (x boundary - x) * 64 tan / 64 and the ray
//    length |dx| / |cos| are 32 x 32 -> 64-bit products (the seed's 32-bit
//    longs overflow for tangents near 90 degrees and for long rays);
//  * the stepping axis needs no bounds test: the boundary maps carry EDGE
//    on the map border (map.h), and the cross axis is tested once, unsigned,
//    for both ends (the seed let x = 4096 index the next row);
//  * a POV exactly on a boundary looking back at it sees that boundary at
//    distance 0 (clamped to MIN_DISTANCE) instead of skipping it;
//  * a ray through a grid corner enters the cell it moves into.  The line
//    index cross >> 22 of a cross exactly on a line names the cell on the
//    line's positive side, which a ray running toward negative cross is
//    leaving: the seed walked past a wall touching the corner (exact 45
//    degree rays through wall joints).  So a ray whose cross step is
//    negative starts its cross 1/65536 unit toward its direction (bias -1)
//    and the hit's cross gets the unit back.  Only a cross exactly on a
//    line changes its cell, and its texture column: the hit is then at the
//    far end of the face below the line, whose last column it shows
//    (face_column), not the next face's first.  The walk is unchanged.
#include "render/cast.h"

namespace {
bool faces_east(i32 a) { return a < ANGLE_90 || a > ANGLE_270; }
bool faces_south(i32 a) { return a > 0 && a < ANGLE_180; }
i32 abs32(i32 v) { return v < 0 ? -v : v; }

// How many boundaries, the first `first` units away and then every 64, lie
// within `reach` units (a line crosses at most 65).
i32 boundaries_within(i32 first, i32 reach)
{
    if (reach < first) return 0;
    i32 n = (reach - first) / CELL + 1;
    return n > MAP_CELLS + 1 ? MAP_CELLS + 1 : n;
}

// Walks one boundary map over n boundaries from boundary k (dk = +-1 per
// step); cross is the 16.16 coordinate on the other axis, advancing by
// step.  The map offset is line * LINE_STRIDE + k * BOUNDARY_STRIDE, line =
// cross / 64 units.  Returns the face found, 0 if none.
template <int LINE_STRIDE, int BOUNDARY_STRIDE>
u8 walk(const u8 *map, i32 &k, fix16_16 &cross, fix16_16 step, i32 dk, i32 n)
{
    for (; n > 0; --n) {
        if ((u32)cross >= CROSS_LIMIT) return 0; // left the map
        u8 f = map[(cross >> 22) * LINE_STRIDE + k * BOUNDARY_STRIDE];
        if (f) return f == EDGE ? 0 : f;
        k += dk;
        cross += step;
    }
    return 0;
}

// |along - pov| / |cos| (or / |sin|) in 16.16; below 2^31 for any hit inside
// the map (the ray is at most the map's diagonal long).
u32 ray_length(i32 along, i32 pov, fix16_16 reciprocal) { return (u32)abs32(along - pov) * (u32)reciprocal; }
} // namespace

AxisHit ray_xz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach)
{
    if (angle == ANGLE_90 || angle == ANGLE_270) return AxisHit{0, 0, 0};
    bool east = faces_east(angle);
    i32 along = (x & ~(CELL - 1)) + (east ? CELL : 0); // first x boundary
    fix16_16 step = t->xstep_y[angle];
    fix16_16 bias = step >> 31; // -1: toward negative y (see above)
    fix16_16 cross = (y << 16) + (fix16_16)(((i64)abs32(along - x) * step) >> 6) + bias;
    i32 k = along >> 6;
    u8 f = walk<MAP_CELLS, 1>(w->xwall, k, cross, step, east ? 1 : -1, boundaries_within(abs32(along - x), reach));
    return f ? AxisHit{f, k << 6, face_column(cross, bias)} : AxisHit{0, 0, 0};
}

AxisHit ray_yz(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, i32 reach)
{
    if (angle == 0 || angle == ANGLE_180) return AxisHit{0, 0, 0};
    bool south = faces_south(angle);
    i32 along = (y & ~(CELL - 1)) + (south ? CELL : 0); // first y boundary
    fix16_16 step = t->ystep_x[angle];
    fix16_16 bias = step >> 31; // -1: toward negative x
    fix16_16 cross = (x << 16) + (fix16_16)(((i64)abs32(along - y) * step) >> 6) + bias;
    i32 k = along >> 6;
    u8 f = walk<1, MAP_CELLS>(w->ywall, k, cross, step, south ? 1 : -1, boundaries_within(abs32(along - y), reach));
    return f ? AxisHit{f, k << 6, face_column(cross, bias)} : AxisHit{0, 0, 0};
}

// Both rays; the nearer wins, ties go to XZ.  The ray across the axis the
// ray moves less along goes first (in a corridor it meets a side wall at
// once); the other is then walked only as far as it could still win, so a
// corridor's far end costs nothing.  The result equals walking both to the
// end: a hit beyond that reach is longer than the first one.
RayHit cast_ray(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle)
{
    fix16_16 sec = t->sec_abs[angle], csc = t->csc_abs[angle];
    AxisHit hx, hy;
    u32 lx = 0xFFFFFFFF, ly = 0xFFFFFFFF;
    if (csc && csc < sec) { // steep: XZ first
        hx = ray_xz(w, t, x, y, angle, NO_REACH);
        if (hx.face) lx = ray_length(hx.along, x, sec);
        hy = ray_yz(w, t, x, y, angle, !hx.face ? NO_REACH : lx ? (i32)((lx - 1) / (u32)csc) : 0);
        if (hy.face) ly = ray_length(hy.along, y, csc);
    } else { // shallow: YZ first
        hy = ray_yz(w, t, x, y, angle, NO_REACH);
        if (hy.face) ly = ray_length(hy.along, y, csc);
        hx = ray_xz(w, t, x, y, angle, hy.face && sec ? (i32)(ly / (u32)sec) : NO_REACH);
        if (hx.face) lx = ray_length(hx.along, x, sec);
    }
    if (hx.face && lx <= ly) {
        u8 col = hx.column;
        return RayHit{hx.face, true, faces_east(angle) ? col : (u8)(TEX - 1 - col), (fix16_16)lx};
    }
    if (hy.face) {
        u8 col = hy.column;
        return RayHit{hy.face, false, faces_south(angle) ? (u8)(TEX - 1 - col) : col, (fix16_16)ly};
    }
    return RayHit{0, false, 0, 0x7FFFFFFF};
}

i32 corrected_distance(const TrigTables AUX *t, fix16_16 length, int column)
{
    i64 perp = (i64)length * t->view_cos[column];            // 16.16 x 2.30
    i32 d = (i32)((perp + DISTANCE_HALF) >> DISTANCE_SHIFT); // rounded units
    if (d < MIN_DISTANCE) return MIN_DISTANCE;
    return d >= MAX_DISTANCE ? MAX_DISTANCE - 1 : d;
}

void gen_view(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle, View *v)
{
    i32 a = angle - HALF_FOV; // column 0: 30 degrees left
    if (a < 0) a += ANGLES;
    for (int i = 0; i < VIEW_W; ++i) {
        RayHit h = cast_ray(w, t, x, y, a);
        i32 d = h.style ? corrected_distance(t, h.length, i) : MAX_DISTANCE - 1;
        v->slice[i] = Slice{h.style, h.texcol, (u16)d, (i16)a, (u8)(h.style && !h.x_wall), 0};
        if (++a == ANGLES) a = 0;
    }
}
