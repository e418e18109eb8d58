// accuracy.h -- host-only: the precision variants (src/variants/variants.h) against
// the exact float64 grid intersection of the ray each variant means to
// cast.  Shared by tools/accuracy/accuracy.cpp (the measurement) and
// tests/unit/test_variants.cpp (the hard cases).
#pragma once
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>
#include "base/checked.h"
#include "base/scene.h"
#include "exact_cast.h"
#include "variants/variants.h"

namespace acc {

constexpr double FOCAL = 207.84609690826528; // 120 / tan 30 degrees

struct World {
    std::string name;
    std::vector<u8> cells = std::vector<u8>(MAP_CELLS * MAP_CELLS);
    std::unique_ptr<WallMaps> walls = std::make_unique<WallMaps>();
    std::unique_ptr<TrigTables> trig = std::make_unique<TrigTables>();
    std::unique_ptr<FineTables> fine = std::make_unique<FineTables>();
    void build()
    {
        build_walls(cells.data(), walls.get());
        build_trig(trig.get());
        build_fine(fine.get());
    }
    bool load(const std::string &path)
    {
        auto s = std::make_unique<Scene>();
        Text err;
        if (!scene_load(path.c_str(), s.get(), &err)) return false;
        std::memcpy(cells.data(), s->cells, cells.size());
        name = path.substr(path.find_last_of('/') + 1);
        build();
        return true;
    }
    bool open(int x, int y) const { return x >= 0 && y >= 0 && x < WORLD && y < WORLD && !cell_at(cells.data(), x, y); }
};

inline void run(Precision p, const World &w, int x, int y, int a, View *v, i32 *raw)
{
    switch (p) {
    case Precision::SEED: gen_view_seed(w.walls.get(), w.trig.get(), x, y, a, v, raw); break;
    case Precision::FINE: gen_view_fine(w.walls.get(), w.fine.get(), x, y, a, v, raw); break;
    case Precision::DDA: gen_view_dda(w.walls.get(), w.trig.get(), x, y, a, v, raw); break;
    default: gen_view_float(w.walls.get(), x, y, a, v, raw); break;
    }
}

// The angle (radians) of the ray variant p means to cast for column i.
inline double intended(Precision p, const World &w, int pov, int i)
{
    switch (p) {
    case Precision::SEED: return (pov - HALF_FOV + i) * M_PI / 720.0;
    case Precision::FINE: return (4.0 * pov + w.fine->offset[i] + 0.5) * M_PI / 2880.0;
    default: return pov * M_PI / 720.0 + std::atan((i - 119.5) / FOCAL);
    }
}
// The ideal pinhole camera's ray for column i (evenly spaced on the plane).
inline double ideal(int pov, int i) { return pov * M_PI / 720.0 + std::atan((i - 119.5) / FOCAL); }

// The exact hit of the ray at th (exact_cast.h: one reference, one set of
// grid-line rules for every test and tool).
using Exact = ExactHit;
inline Exact exact(const World &w, double x, double y, double th) { return exact_cast(w.cells.data(), x, y, th); }

// One column compared with the exact hit of the ray it means to cast.
struct ColumnCheck {
    bool exact_hit = false, variant_hit = false;
    bool style_ok = true;                         // same style, or the other of a tie at a grid corner
    bool strict_style = true;                     // same style, no tie allowance
    bool same_wall = false;                       // same style and axis: tex_err compares its columns
    bool see_through = false;                     // exact hits, the variant hits nothing or a farther wall
    double exact_perp = 0, raw = 0, dist_err = 0; // before the clamps
    double clamped_err = 0;                       // |clamped distance - clamped exact|
    int tex_err = 0, height_err = 0;
};

inline ColumnCheck check_column(Precision p, const World &w, int x, int y, int pov, int i, const View &v,
                                const i32 *raw, const HeightTables &ht)
{
    ColumnCheck c;
    double th = intended(p, w, pov, i);
    Exact e = exact(w, x, y, th);
    const Slice &col = v.slice[i];
    c.exact_hit = e.style != 0;
    c.variant_hit = col.style != 0;
    double cosoff = std::cos(th - pov * M_PI / 720.0);
    c.exact_perp = e.length * cosoff;
    c.raw = raw[i];
    if (!c.exact_hit) {
        c.style_ok = c.strict_style = !c.variant_hit;
        return c;
    }
    bool tie = e.other_length >= 0 && std::fabs(e.other_length - e.length) < 1e-3 * e.length + 0.5;
    c.strict_style = col.style == e.style;
    c.style_ok = c.strict_style || (tie && col.style == e.other_style);
    c.see_through = !c.variant_hit || (!c.style_ok && raw[i] > c.exact_perp + 0.01 * c.exact_perp + 1.5);
    if (!c.variant_hit) return c;
    c.dist_err = std::fabs(raw[i] - c.exact_perp);
    int ex = (int)std::lround(c.exact_perp);
    ex = ex < MIN_DISTANCE ? MIN_DISTANCE : ex >= MAX_DISTANCE ? MAX_DISTANCE - 1 : ex;
    c.clamped_err = std::fabs((double)col.distance - ex);
    c.height_err = std::abs(ht.height[col.distance] - ht.height[ex]);
    c.same_wall = c.strict_style && (col.side == 1) == !e.x_wall;
    if (c.same_wall) c.tex_err = std::abs(col.texcol - exact_texcol(e, th));
    return c;
}

// What each variant keeps, column by column (variants.h): a hit wherever
// the exact ray hits and nothing where it hits nothing, the same wall (style
// and axis) or the other one of a tie (the other axis's hit as long, within
// tie_rel * length + tie_units), the distance before the clamps within
// max(units, rel * exact) and the exact texture column (column_ok: not
// modulo 64, so 0 for 63 at a face's end is wrong; only where the exact hit
// lies within `edge` units of a texel edge inside its face, as far as the
// variant's cross coordinate is known, the texel across it counts too),
// against the exact hit of the ray it means to cast -- or, for a variant
// whose ray direction is only known to `slack` (its arithmetic's angular
// error, radians, plus slack_units sideways at the hit), of a ray within
// that slack either side: near a grid corner or along a grazed face the hit
// changes faster than the variant can aim.  The seed has no slack and only
// true ties: its rays are the table angles and its 16.16 walk is exact to
// 1e-3 units (64 * tan rounded to 2^-16, up to 64 steps).
struct Tolerance {
    double rel, units;
    double edge;
    double tie_rel, tie_units;
    double slack, slack_units;
};
inline Tolerance tolerance(Precision p)
{
    switch (p) {
    case Precision::SEED: return {0.01, 1.5, 1e-3, 2e-5, 0.02, 0, 0};
    case Precision::FINE: return {0.01, 1.5, 0.002, 1e-3, 0.5, 1e-6, 0.002}; // 12.20 tan: 2^-21
    case Precision::DDA: return {0.01, 1.5, 0.01, 1e-3, 0.5, 4e-5, 0.01};    // 16.16 direction: 2^-16
    default: return {0.01, 1.5, 1e-6, 1e-3, 0.5, 1e-9, 1e-6};                // double
    }
}

struct Tally {
    long povs = 0, columns = 0, hits = 0, ties = 0, slack = 0, failures = 0;
    void add(const Tally &o)
    {
        povs += o.povs, columns += o.columns, hits += o.hits, ties += o.ties, slack += o.slack, failures += o.failures;
    }
};

// Column i (slice s, raw distance) against the exact hit e of ray th: "" or
// what is wrong.  *tie: it is the other wall of a tie.  edge: how near a
// texel edge (units) the next texel on the face counts (exact_column_ok).
inline std::string column_error(const Tolerance &tol, const World &w, const Slice &s, i32 raw, const Exact &e,
                                double th, double pov_rad, double edge, bool *tie_used)
{
    std::ostringstream out;
    if (!e.style) {
        if (s.style) out << "style " << (int)s.style << " where the exact ray hits nothing";
        return out.str();
    }
    double perp = e.length * std::cos(th - pov_rad);
    if (!s.style) {
        out << "nothing where the exact ray hits " << e.style << " at " << perp;
        return out.str();
    }
    bool tie = e.other_length >= 0 && std::fabs(e.other_length - e.length) <= tol.tie_rel * e.length + tol.tie_units;
    bool same = s.style == e.style && (s.side == 1) == !e.x_wall;
    bool other = tie && s.style == e.other_style && (s.side == 1) == e.x_wall;
    *tie_used = !same && other;
    if (!same && !other)
        out << "style " << (int)s.style << (s.side ? " Y" : " X") << " at " << raw << " vs exact " << e.style
            << (e.x_wall ? " X" : " Y") << " at " << perp;
    else if (std::fabs(raw - perp) > std::max(tol.units, tol.rel * perp))
        out << "distance " << raw << " vs exact " << perp;
    else if (same && !exact_column_ok(s.texcol, e, th, edge))
        out << "texcol " << (int)s.texcol << " vs exact " << exact_texcol(e, th);
    (void)w;
    return out.str();
}

// Whether the column is the exact hit of some ray within the variant's slack
// of th: 16 rays across it, the column equal to one of them (its texture
// column that ray's or the next one on the same face, never wrapped: a ray
// it cannot aim better than that may have passed a corner between two of
// them), or on the wall two neighbours hit with its distance and texture
// column between theirs.
inline bool within_slack(const Tolerance &tol, const World &w, int x, int y, const Slice &s, i32 raw, double th,
                         const Exact &e, double pov_rad)
{
    constexpr int N = 16;
    double d = tol.slack + tol.slack_units / std::max(1.0, e.style ? e.length : 4096.0);
    Exact prev;
    double prev_th = 0;
    for (int n = 0; n <= N; ++n) {
        double t = th - d + 2 * d * n / N;
        Exact r = exact(w, x, y, t);
        bool tie;
        if (column_error(tol, w, s, raw, r, t, pov_rad, 1 + tol.edge, &tie).empty()) return true;
        if (n && r.style && r.style == prev.style && r.x_wall == prev.x_wall && s.style == r.style &&
            (s.side == 1) == !r.x_wall) {
            double p0 = prev.length * std::cos(prev_th - pov_rad), p1 = r.length * std::cos(t - pov_rad);
            bool dist = raw >= std::min(p0, p1) - tol.units && raw <= std::max(p0, p1) + tol.units;
            int want = exact_reversed(r.x_wall, t) ? TEX - 1 - s.texcol : s.texcol;
            bool col = false;
            for (int c = std::min(prev.unit, r.unit); !col && c <= std::max(prev.unit, r.unit); ++c)
                col = (c & (TEX - 1)) == want;
            if (dist && col) return true;
        }
        prev = r, prev_th = t;
    }
    return false;
}

// One POV: every column against its exact ray; the failures as text (empty:
// all within the variant's tolerance), counted into t.
inline std::string check_view(Precision p, const World &w, int x, int y, int a, Tally *t)
{
    Tolerance tol = tolerance(p);
    View v;
    i32 raw[VIEW_W];
    run(p, w, x, y, a, &v, raw);
    std::ostringstream out;
    ++t->povs;
    double pov_rad = a * M_PI / 720.0;
    for (int i = 0; i < VIEW_W; ++i) {
        ++t->columns;
        double th = intended(p, w, a, i);
        Exact e = exact(w, x, y, th);
        const Slice &s = v.slice[i];
        t->hits += e.style && s.style;
        bool tie = false;
        std::string err = column_error(tol, w, s, raw[i], e, th, pov_rad, tol.edge, &tie);
        if (!err.empty() && tol.slack > 0 && within_slack(tol, w, x, y, s, raw[i], th, e, pov_rad))
            err.clear(), ++t->slack;
        t->ties += tie;
        if (!err.empty()) {
            ++t->failures;
            out << " col " << i << ": " << err;
        }
    }
    return out.str();
}

} // namespace acc
