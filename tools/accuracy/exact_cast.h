// exact_cast.h -- host-only: the one float64 reference every cast is
// measured against (tests/unit/test_cast.cpp, test_variants.cpp,
// test_scenes.cpp, tools/accuracy): the exact grid intersection of a ray,
// from the cells alone (no boundary maps, no tables, no fixed point).
//
// The rules are the engine's (docs/design.md, "Grid lines and corners"):
//  * a wall of constant x lies on x = 64k between cells (row, k - 1) and
//    (row, k), with the style of the first solid one of the two (y alike);
//  * the first boundary ahead is the next multiple of 64 beyond the POV,
//    or, moving toward smaller coordinates, the one at or below it (a POV on
//    a boundary looking back sees it at distance 0);
//  * the map's border (k = 0 or 64) and a cross coordinate outside
//    [0, 4096) end the ray: nothing hit;
//  * a hit exactly on a grid line (through a corner, or running along a
//    line) is in the cell the ray moves into: toward smaller cross the one
//    below the line (none below line 0), otherwise the one above;
//  * a cross within 1e-7 of an integer is that integer (the engine's exact
//    rays: axial, 45 degrees);
//  * the nearer axis hit wins, the X wall on equal length;
//  * the texture column is the hit's unit along its face, floor(cross) -
//    64 * line: a hit exactly at the face's far end (reached toward smaller
//    cross) is the face's last column, 63, never the next face's 0; then
//    reversed looking west (X wall) or south (Y wall).
#pragma once
#include <cmath>
#include "base/config.h"

struct ExactHit {
    int style = 0; // 0: the ray left the map
    bool x_wall = false;
    double length = 0; // along the ray
    double cross = 0;  // the hit's coordinate along the wall
    int unit = 0;      // the world unit along the wall whose texel it shows: floor(cross), or one less at a face's end
    bool far_end = false;     // exactly at its face's far end (on the line, reached toward smaller cross)
    double other_length = -1; // the other axis's hit, if any (ties at grid corners)
    int other_style = 0;
};

// The face on boundary k of `line` (x_axis: x = 64k in row `line`; else y
// = 64k in column `line`), 0 < k < MAP_CELLS.
inline int exact_face(const u8 *cells, bool x_axis, int k, int line)
{
    int a = x_axis ? cells[line * MAP_CELLS + k - 1] : cells[(k - 1) * MAP_CELLS + line];
    int b = x_axis ? cells[line * MAP_CELLS + k] : cells[k * MAP_CELLS + line];
    return a ? a : b;
}

// One axis ray at th radians (0 east, growing south): walls of constant x
// (x_axis) or of constant y.
inline ExactHit exact_axis(const u8 *cells, double x, double y, double th, bool x_axis)
{
    double dx = std::cos(th), dy = std::sin(th);
    double p = x_axis ? x : y, q = x_axis ? y : x, dp = x_axis ? dx : dy, dq = x_axis ? dy : dx;
    ExactHit h;
    if (std::fabs(dp) < 1e-12) return h;
    int dk = dp > 0 ? 1 : -1;
    for (int k = (int)std::floor(p / CELL) + (dp > 0);; k += dk) {
        if (k <= 0 || k >= MAP_CELLS) return h; // the map's border
        double t = (CELL * k - p) / dp, Q = q + t * dq;
        if (std::fabs(Q - std::round(Q)) < 1e-7) Q = std::round(Q);
        if (Q < 0 || Q >= WORLD) return h;
        int line = (int)std::floor(Q / CELL);
        bool far_end = Q == CELL * line && dq < -1e-12; // on a line, moving below it
        if (far_end && --line < 0) return h;
        int f = exact_face(cells, x_axis, k, line);
        if (!f) continue;
        h.style = f;
        h.x_wall = x_axis;
        h.length = std::fabs(t);
        h.cross = Q;
        h.unit = far_end ? (int)Q - 1 : (int)std::floor(Q);
        h.far_end = far_end;
        return h;
    }
}

// Both axis rays; the nearer wins, the X wall on equal length.
inline ExactHit exact_cast(const u8 *cells, double x, double y, double th)
{
    ExactHit hx = exact_axis(cells, x, y, th, true), hy = exact_axis(cells, x, y, th, false);
    bool on_x = hx.style && (!hy.style || !(hy.length < hx.length));
    ExactHit r = on_x ? hx : hy;
    const ExactHit &o = on_x ? hy : hx;
    if (r.style && o.style) r.other_length = o.length, r.other_style = o.style;
    return r;
}

// The texture column a hit shows to a ray at th: its unit along the face,
// reversed looking west on an X wall or south on a Y wall.
inline bool exact_reversed(bool x_wall, double th) { return x_wall ? !(std::cos(th) > 0) : std::sin(th) > 0; }
inline int exact_texcol(const ExactHit &h, double th)
{
    int col = h.unit & (TEX - 1);
    return exact_reversed(h.x_wall, th) ? TEX - 1 - col : col;
}

// Whether texcol is the column of the exact hit h of the ray at th: equal,
// or, where h lies within `edge` units of a texel edge inside its face (a
// cast that knows its cross coordinate only that well), the texel across
// that edge.  Never past the face's ends: at the far end (h on the line,
// the face's last column) the next face's column 0 is wrong.
inline bool exact_column_ok(int texcol, const ExactHit &h, double th, double edge)
{
    if (texcol == exact_texcol(h, th)) return true;
    int unit = exact_reversed(h.x_wall, th) ? TEX - 1 - texcol : texcol; // along this face
    double along = h.cross - (h.unit & ~(TEX - 1));                      // 0..64 on it
    return along >= unit - edge && along <= unit + 1 + edge;
}

// The engine's angle units (1/4 degree) in radians.
inline double exact_angle(int a) { return a * M_PI / 720.0; }
