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
        EXPECT_TRUE(engine_load(e.get(), path.c_str(), &err)) << err.c_str();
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

// One wrong pixel at the top of every slice of an odd number of rows.
void bad_draw_slice(u8 *dst, const u8 *texcol, i32 rows, fix16_16 offset, fix16_16 step)
{
    draw_slice(dst, texcol, rows, offset, step);
    if (rows & 1) dst[0] ^= 1;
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
    EXPECT_EQ(r.frames, 50u);
    EXPECT_EQ(r.mismatches, 0u);
    EXPECT_STREQ(selftest_summary(r).c_str(), "SELFTEST: 92160 rays, 50 frames, 0 mismatches\n");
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

TEST(Selftest, CatchesAWrongSliceAlone)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.draw_slice = bad_draw_slice;
    SelftestResult r;
    selftest_frames(l.e.get(), CPP_ROUTINES, bad, 60, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find(": draw, "), std::string::npos) << r.first.c_str();
}
}  // namespace
