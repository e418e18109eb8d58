// /SELFTEST's comparison code on the host: deliberately wrong routines are
// caught and described, and nothing but them is reported.
#include <gtest/gtest.h>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>
#include "game/replay.h"
#include "render/draw.h"
#include "render/present.h"
#include "engine/selftest.h"

namespace {

struct Loaded {
    std::unique_ptr<Engine> e = std::make_unique<Engine>();
    explicit Loaded(u32 room_for = 0)
    {
        Text err;
        e->room_for = room_for;
        std::string path = std::string(RC_SOURCE_DIR) + "/data/DEMO.SCN";
        EXPECT_EQ(engine_load(e.get(), path.c_str(), &err), EXIT_OK) << err.c_str();
    }
    ~Loaded() { engine_free(e.get()); }
};

// Wrong only from x = 575 looking at 600: one field of one column.
void bad_gen_view(const WallMaps *w, const TrigTables *t, i32 x, i32 y, i32 a, View *v)
{
    gen_view(w, t, x, y, a, v);
    if (a == 600 && x == 575) v->slice[77].texcol ^= 1;
}

// The variants wrong only from x = 575 looking at 600: one column's distance.
void bad_fine(const WallMaps *w, const FineTables *f, i32 x, i32 y, i32 a, View *v)
{
    view_fine(w, f, x, y, a, v);
    if (a == 600 && x == 575) v->slice[3].distance ^= 1;
}
void bad_dda(const WallMaps *w, const TrigTables *t, i32 x, i32 y, i32 a, View *v)
{
    view_dda(w, t, x, y, a, v);
    if (a == 600 && x == 575) v->slice[4].distance ^= 1;
}
void bad_float(const WallMaps *w, i32 x, i32 y, i32 a, View *v)
{
    view_float(w, x, y, a, v);
    if (a == 600 && x == 575) v->slice[5].distance ^= 1;
}

// One wrong pixel at the top of column 100's slice when it has an odd
// number of rows.
void spoil_column_100(const View *v, const HeightTables *h, u8 *screen)
{
    i32 rows = h->height[v->slice[100].distance];
    if (rows & 1 && rows < VIEW_H) screen[(VIEW_H - rows) / 2 * VIEW_W + 100] ^= 1;
}

void bad_draw_walls(const View *v, const HeightTables *h, const WallPaint *p)
{
    walls_textured(v, h, p);
    spoil_column_100(v, h, p->screen);
}

void bad_lit_walls(const View *v, const HeightTables *h, const WallPaint *p)
{
    walls_textured_lit(v, h, p);
    spoil_column_100(v, h, p->screen);
}

// The flat drawer that forgets the light: right only where the row is 0.
void unlit_flat(const View *v, const HeightTables *h, const WallPaint *p) { walls_flat(v, h, p); }

constexpr u32 ALL_LIGHT = FX_SHADING | FX_SIDELIGHT | FX_FOG;

// Drops the last byte of each row of the face.
void bad_blit(const u8 *src, u32 stride, u8 *dst, i32 width, i32 rows)
{
    blit(src, stride, dst, width == FACE_W ? width - 1 : width, rows);
}

// The whole /SELFTEST run (rays, then frames) against a set with one
// planted error, a wrong texture column in one View: it is found, and
// nothing else in all the rays and frames is reported.
TEST(Selftest, FullRunFindsOnlyThePlantedError)
{
    Loaded l(ALL_LIGHT);
    Routines bad = CPP_ROUTINES;
    bad.gen_view = bad_gen_view;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 50, &r);
    EXPECT_GE(r.rays, 10000u);
    // the scene's set: 50 + 3 x 10 draw_walls frames; six more sets of 8
    // frames, three of them with a new wall drawer (30 each)
    EXPECT_EQ(r.frames, 80u + 6 * 8 + 3 * 30);
    EXPECT_EQ(r.mismatches, 2u); // y = 128 + 1 and 320 + 1, as in CatchesAWrongGenView
    EXPECT_NE(std::string(r.first.c_str()).find("column 77 "), std::string::npos) << r.first.c_str();
    // 64 POVs x 6 fans and 16 face-end POVs x 4 fans, 4 precisions, 240 rays
    EXPECT_STREQ(selftest_summary(r).c_str(), "SELFTEST: 430080 rays, 218 frames, 2 mismatches\n");
    EXPECT_EQ(l.e->plan.walls, WallKind::TEXTURED); // the scene's plan again
}

TEST(Selftest, WithoutTheColormapOnlyUnlitSets)
{
    Loaded l;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, CPP_ROUTINES, 12, &r);
    EXPECT_EQ(r.frames, 12u + 30 + 2 + 30); // the default, then flat
    EXPECT_EQ(r.mismatches, 0u);
}

TEST(Selftest, CatchesAWrongLitDrawer)
{
    Loaded l(ALL_LIGHT);
    Routines bad = CPP_ROUTINES;
    bad.wall(WallKind::TEXTURED_LIT) = bad_lit_walls;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 0, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": walls 1 kind 1 scale 10000, 1 bytes differ"), std::string::npos)
        << r.first.c_str();
}

TEST(Selftest, CatchesAFlatDrawerWithoutLight)
{
    Loaded l(ALL_LIGHT);
    Routines bad = CPP_ROUTINES;
    bad.wall(WallKind::FLAT_LIT) = unlit_flat;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 60, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": draw, "), std::string::npos) << r.first.c_str();
}

TEST(Selftest, CatchesAWrongGenView)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.gen_view = bad_gen_view;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    EXPECT_EQ(r.mismatches, 2u); // y = 128 + 1 and 320 + 1
    EXPECT_NE(std::string(r.first.c_str()).find("view 575 "), std::string::npos) << r.first.c_str();
    EXPECT_NE(std::string(r.first.c_str()).find("column 77 "), std::string::npos) << r.first.c_str();
}

// Each precision variant's GenView is compared too, and named.
TEST(Selftest, CatchesAWrongVariant)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.gen_fine = bad_fine;
    bad.gen_dda = bad_dda;
    bad.gen_float = bad_float;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    EXPECT_EQ(r.mismatches, 6u); // y = 128 + 1 and 320 + 1, each variant
    std::string first = r.first.c_str();
    EXPECT_NE(first.find("fine view 575 "), std::string::npos) << first;
    EXPECT_NE(first.find("dda view 575 "), std::string::npos) << first;
    EXPECT_NE(first.find("float view 575 "), std::string::npos) << first;
    EXPECT_NE(first.find("column 3 "), std::string::npos) << first;
}

TEST(Selftest, CatchesAWrongBlit)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.blit = bad_blit;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 60, &r);
    std::string log = r.first.c_str();
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(log.find("face blit"), std::string::npos) << log;
    EXPECT_EQ(l.e->routines, &CPP_ROUTINES); // left as it was (the last frame ran bad)
}

TEST(Selftest, CatchesWrongWallsAlone)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.wall(WallKind::TEXTURED) = bad_draw_walls;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 60, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": draw, "), std::string::npos) << r.first.c_str();
    EXPECT_EQ(std::string(r.first.c_str()).find(": view, "), std::string::npos) << r.first.c_str();
}

// A fill that forgets what the ScreenBuffer holds: right only from an
// unknown one, which is how every frame_case draws, so only the fill's own
// case can see it.
void forgetful_fill(u8 *screen, const View *v, const i16 *height, i16 *rows, u8 ceiling, u8 floor)
{
    for (int i = 0; i < VIEW_W; ++i) rows[i] = VIEW_H;
    fill_floor_ceiling(screen, v, height, rows, ceiling, floor);
}

TEST(Selftest, CatchesAFillThatForgetsTheBuffer)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.fill_floor_ceiling = forgetful_fill;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 6, &r);
    std::string log = r.first.c_str();
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(log.find(": fill, "), std::string::npos) << log;
    EXPECT_EQ(log.find(": draw, "), std::string::npos) << log;
}

TEST(Selftest, WallsFramesCatchAWrongSlice)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.wall(WallKind::TEXTURED) = bad_draw_walls;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 0, &r);
    EXPECT_EQ(r.frames, 30u + 30); // the scene's drawer, then flat's
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": walls 1 kind 0 scale 10000, 1 bytes differ"), std::string::npos)
        << r.first.c_str();
    EXPECT_EQ(l.e->heights.height_scale, 10000); // restored
}
} // namespace

namespace {
// The fill's rule (draw.h): over the /BENCH walk and a walk backwards away
// from the walls, each frame drawn with the fill knowing the ScreenBuffer
// equals the same frame drawn from an unknown one (every column filled),
// byte for byte; and the walk does shrink slices, so the rule is used.
TEST(Fill, KnowingTheBufferChangesNoByte)
{
    Loaded l;
    Engine *e = l.e.get();
    const u8 *screen = frame_ptr<u8>(e->frame);
    std::vector<u8> known(VIEW_W * VIEW_H);
    u32 shrunk = 0, frames = 0;
    FrameInput in;
    for (u32 f = 0; bench_input(f, &in) || f < 800; ++f, ++frames) {
        u8 held = f < 678 ? in.held : (f & 16 ? IN_DOWN : IN_DOWN | IN_LEFT);
        move_for(&e->pov, held, 0, f < 678 ? in.dt : TICK, &e->walls, e->scene.cells, aux_ptr<TrigTables>(e->trig));
        i16 was[VIEW_W];
        std::copy(e->fill_rows, e->fill_rows + VIEW_W, was);
        render_frame(e);
        for (int i = 0; i < VIEW_W; ++i) shrunk += e->fill_rows[i] < was[i] && e->fill_rows[i] < VIEW_H;
        std::copy(screen, screen + VIEW_W * VIEW_H, known.begin());
        forget_fill(e);
        render_frame(e);
        ASSERT_TRUE(std::equal(known.begin(), known.end(), screen)) << "frame " << f;
    }
    EXPECT_EQ(frames, 800u);
    EXPECT_GT(shrunk, 1000u) << "columns whose slice shrank";
}
} // namespace
