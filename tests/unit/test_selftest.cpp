// /SELFTEST's comparison code on the host: the C++ set against itself finds
// nothing; deliberately wrong routines are caught and described.
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include "draw.h"
#include "present.h"
#include "selftest.h"

namespace {

struct Loaded {
    std::unique_ptr<Engine> e = std::make_unique<Engine>();
    Loaded()
    {
        Text err;
        std::string path = std::string(RC_SOURCE_DIR) + "/data/DEMO.SCN";
        EXPECT_EQ(engine_load(e.get(), path.c_str(), &err), EXIT_OK) << err.c_str();
    }
    ~Loaded() { engine_free(e.get()); }
};

// Wrong only from x = 575 looking at 600: one field of one column.
void bad_gen_view(const WallMaps *w, const TrigTables *t, i32 x, i32 y, i32 a, View *v)
{
    gen_view(w, t, x, y, a, v);
    if (a == 600 && x == 575) v->col[77].texcol ^= 1;
}

// Right columns, wrong farthest everywhere.
void bad_farthest(const WallMaps *w, const TrigTables *t, i32 x, i32 y, i32 a, View *v)
{
    gen_view(w, t, x, y, a, v);
    v->farthest += 1;
}

// One wrong pixel at the top of column 100's slice when it has an odd
// number of rows.
void bad_draw_walls(const View *v, const HeightTables *h, const u8 *textures, u8 *screen)
{
    draw_walls(v, h, textures, screen);
    i32 rows = h->height[v->col[100].distance];
    if (rows & 1 && rows < VIEW_H) screen[(VIEW_H - rows) / 2 * VIEW_W + 100] ^= 1;
}

// Drops the last byte of each row of the face.
void bad_blit(const u8 *src, u32 stride, u8 *dst, i32 width, i32 rows)
{
    blit(src, stride, dst, width == FACE_W ? width - 1 : width, rows);
}

TEST(Selftest, ReferenceAgainstItselfFindsNothing)
{
    Loaded l;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, CPP_ROUTINES, &r);
    selftest_frames(l.e.get(), CPP_ROUTINES, CPP_ROUTINES, 50, &r);
    EXPECT_GE(r.rays, 10000u);
    EXPECT_EQ(r.frames, 77u);                       // 50 + 3 x 9 draw_walls frames
    EXPECT_EQ(r.mismatches, 0u);
    EXPECT_STREQ(selftest_summary(r).c_str(), "SELFTEST: 92160 rays, 77 frames, 0 mismatches\n");
}

TEST(Selftest, CatchesAWrongGenView)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.gen_view = bad_gen_view;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    EXPECT_EQ(r.mismatches, 2u);               // y = 128 + 1 and 320 + 1
    EXPECT_NE(std::string(r.first.c_str()).find("view 575 "), std::string::npos) << r.first.c_str();
    EXPECT_NE(std::string(r.first.c_str()).find("column 77 "), std::string::npos) << r.first.c_str();
}

TEST(Selftest, CatchesAWrongFarthest)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.gen_view = bad_farthest;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    EXPECT_EQ(r.mismatches, 384u);
    EXPECT_NE(std::string(r.first.c_str()).find("farthest ref "), std::string::npos) << r.first.c_str();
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
    EXPECT_EQ(active_routines, &FAST_ROUTINES);       // left as it was
}

TEST(Selftest, CatchesWrongWallsAlone)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.draw_walls = bad_draw_walls;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 60, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": draw, "), std::string::npos) << r.first.c_str();
    EXPECT_EQ(std::string(r.first.c_str()).find(": view, "), std::string::npos) << r.first.c_str();
}

TEST(Selftest, WallsFramesCatchAWrongSlice)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.draw_walls = bad_draw_walls;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 0, &r);
    EXPECT_EQ(r.frames, 27u);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": walls 1 scale 10000, 1 bytes differ"), std::string::npos)
        << r.first.c_str();
    EXPECT_EQ(l.e->heights.height_scale, 10000);    // restored
}
}  // namespace
