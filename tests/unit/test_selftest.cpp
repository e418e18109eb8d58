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

// Wrong only at 45 degrees from x = 544: one field of the xz ray.
AxisHit bad_ray_xz(const WallMaps *w, const TrigTables *t, i32 x, i32 y, i32 a, i32 reach)
{
    AxisHit h = ray_xz(w, t, x, y, a, reach);
    if (a == 180 && x == 544) h.cross += 1;
    return h;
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
    EXPECT_STREQ(selftest_summary(r).c_str(), "SELFTEST: 32256 rays, 50 frames, 0 mismatches\n");
}

TEST(Selftest, CatchesAWrongRay)
{
    Loaded l;
    Routines bad = CPP_ROUTINES;
    bad.ray_xz = bad_ray_xz;
    SelftestResult r;
    selftest_rays(l.e.get(), CPP_ROUTINES, bad, &r);
    EXPECT_GT(r.mismatches, 0u);
    EXPECT_NE(std::string(r.first.c_str()).find("ray 544 "), std::string::npos) << r.first.c_str();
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
