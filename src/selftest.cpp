// selftest.cpp -- see selftest.h.
#include "selftest.h"
#include "draw.h"
#include "platform.h"
#include "present.h"

namespace {

constexpr int LOGGED = 3;                 // mismatches described in full
constexpr int ANGLE_SWEEP = 37;           // sweep step, engine units (prime: all residues)
constexpr int POV_STRIDE = 8;             // cells between ray-case POVs
constexpr int CELL_STRIDE = 67;           // cells between frame POVs (coprime to 4096)

Text &log_hit(Text &t, const char *name, const AxisHit &h)
{
    return t.str(name).str(" {").num(h.face).chr(' ').num(h.along).chr(' ').num(h.cross).chr('}');
}

void mismatch(SelftestResult *r, Text &line)
{
    if (r->mismatches++ < LOGGED) r->first.str(line.c_str()).nl();
}

bool same(const AxisHit &a, const AxisHit &b)
{
    return a.face == b.face && a.along == b.along && a.cross == b.cross;
}

void ray_case_reach(const Engine *e, const Routines &ref, const Routines &test, i32 x, i32 y, i32 a, i32 reach,
                    SelftestResult *r)
{
    const TrigTables AUX *t = aux_ptr<TrigTables>(e->trig);
    AxisHit rx = ref.ray_xz(&e->walls, t, x, y, a, reach), tx = test.ray_xz(&e->walls, t, x, y, a, reach);
    AxisHit ry = ref.ray_yz(&e->walls, t, x, y, a, reach), ty = test.ray_yz(&e->walls, t, x, y, a, reach);
    ++r->rays;
    if (same(rx, tx) && same(ry, ty)) return;
    Text line;
    line.str("ray ").num(x).chr(' ').num(y).chr(' ').num(a).str(" reach ").num(reach).chr(':');
    if (!same(rx, tx)) log_hit(log_hit(line.str(" xz"), " ref", rx), " test", tx);
    if (!same(ry, ty)) log_hit(log_hit(line.str(" yz"), " ref", ry), " test", ty);
    mismatch(r, line);
}

// Each case runs unlimited and with a reach that varies from case to case
// (0..699 units), as cast_ray's second ray is.
void ray_case(const Engine *e, const Routines &ref, const Routines &test, i32 x, i32 y, i32 a, SelftestResult *r)
{
    ray_case_reach(e, ref, test, x, y, a, NO_REACH, r);
    ray_case_reach(e, ref, test, x, y, a, (x + y + a) % 700, r);
}

void ray_angles(const Engine *e, const Routines &ref, const Routines &test, i32 x, i32 y, SelftestResult *r)
{
    for (i32 c = 0; c < ANGLES; c += 45 * DEG)
        for (i32 d = -1; d <= 1; ++d) ray_case(e, ref, test, x, y, (c + d + ANGLES) % ANGLES, r);
    for (i32 a = 1; a < ANGLES; a += ANGLE_SWEEP) ray_case(e, ref, test, x, y, a, r);
}

// Bytes of rows x width at a (stride sa) and b (stride sb) that differ.
u32 differ(const u8 FRAME *a, i32 sa, const u8 AUX *b, i32 sb, i32 width, i32 rows)
{
    u32 n = 0;
    for (i32 y = 0; y < rows; ++y)
        for (i32 x = 0; x < width; ++x) n += a[y * sa + x] != b[y * sb + x];
    return n;
}

// Sets every byte of b to differ from a's, so a blit that skips one shows.
void spoil(const u8 FRAME *a, i32 sa, u8 AUX *b, i32 sb, i32 width, i32 rows)
{
    for (i32 y = 0; y < rows; ++y)
        for (i32 x = 0; x < width; ++x) b[y * sb + x] = (u8)~a[y * sa + x];
}

bool same_view(const View &a, const View &b)
{
    if (a.farthest != b.farthest) return false;
    for (int i = 0; i < VIEW_W; ++i) {
        const Column &p = a.col[i], &q = b.col[i];
        if (p.style != q.style || p.texcol != q.texcol || p.distance != q.distance || p.angle != q.angle) return false;
    }
    return true;
}

void frame_check(SelftestResult *r, const Pov &p, const char *what, u32 bytes)
{
    if (!bytes) return;
    Text line;
    line.str("frame ").num(r->frames).str(" at ").num(p.x >> 16).chr(' ').num(p.y >> 16).chr(' ').num(p.angle);
    mismatch(r, line.str(": ").str(what).str(", ").num(bytes).str(" bytes differ"));
}

View ref_view;                            // ~1.5 KB: static, not on the stack

// One frame at e->pov: ref draws and presents it (video memory then holds
// ref's frame), test draws it (compared with that) and, over spoilt video
// memory, presents it (compared with test's ScreenBuffer and face).
void frame_case(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    Far video = plat::video_mem();
    const u8 FRAME *screen = frame_ptr<u8>(e->frame);
    const u8 FRAME *face = screen + FACE_OFFSET + e->face * FACE_BYTES;
    u8 AUX *view = aux_ptr<u8>(video) + VIEW_Y * SCREEN_W + VIEW_X;
    u8 AUX *face_view = aux_ptr<u8>(video) + FACE_Y * SCREEN_W + FACE_X;
    bool has_face = e->scene.effects & FX_FACE;
    active_routines = &ref;
    render_frame(e);
    present_frame(e);
    ref_view = e->view;
    active_routines = &test;
    render_frame(e);
    plat::bind_aux(video);
    frame_check(r, e->pov, "view", same_view(ref_view, e->view) ? 0 : sizeof(View));
    frame_check(r, e->pov, "draw", differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H));
    spoil(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H);
    if (has_face) spoil(face, FACE_W, face_view, SCREEN_W, FACE_W, FACE_H);
    present_frame(e);
    frame_check(r, e->pov, "blit", differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H));
    if (has_face) frame_check(r, e->pov, "face blit", differ(face, FACE_W, face_view, SCREEN_W, FACE_W, FACE_H));
    ++r->frames;
}
}  // namespace

void selftest_rays(const Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    plat::bind_aux(e->trig);
    static const i32 offsets[][2] = {{CELL / 2, CELL / 2}, {0, CELL / 2}, {CELL / 2, 0}, {0, 0}};
    for (i32 row = 0; row < MAP_CELLS; row += POV_STRIDE)
        for (i32 col = 0; col < MAP_CELLS; col += POV_STRIDE)
            for (const auto &d : offsets) ray_angles(e, ref, test, col * CELL + d[0], row * CELL + d[1], r);
}

void selftest_frames(Engine *e, const Routines &ref, const Routines &test, int count, SelftestResult *r)
{
    const Routines *was = active_routines;
    Pov start = e->pov;
    i32 cell = 0;
    for (int n = 0; n < count; ++n) {
        do cell = (cell + CELL_STRIDE) % (MAP_CELLS * MAP_CELLS);
        while (e->scene.cells[cell]);
        e->pov = Pov{(cell % MAP_CELLS * CELL + CELL / 2) << 16, (cell / MAP_CELLS * CELL + CELL / 2) << 16,
                     n * 97 % ANGLES};
        e->face = n % FACE_FRAMES;
        frame_case(e, ref, test, r);
    }
    e->pov = start;
    active_routines = was;
}

Text selftest_summary(const SelftestResult &r)
{
    Text t;
    t.str("SELFTEST: ").num(r.rays).str(" rays, ").num(r.frames).str(" frames, ").num(r.mismatches).str(" mismatches");
    return t.nl();
}
