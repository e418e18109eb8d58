// selftest.cpp -- see selftest.h.
#include "engine/selftest.h"
#include "render/draw.h"
#include "platform.h"
#include "render/present.h"

namespace {

constexpr int LOGGED = 3;       // mismatches described in full
constexpr int POV_STRIDE = 8;   // cells between ray-case POVs
constexpr int CELL_STRIDE = 67; // cells between frame POVs (coprime to 4096)

void mismatch(SelftestResult *r, Text &line)
{
    if (r->mismatches++ < LOGGED) r->first.str(line.c_str()).nl();
}

Text &log_column(Text &t, const char *name, const Slice &c)
{
    return t.str(name)
        .str(" {")
        .num(c.style)
        .chr(' ')
        .num(c.texcol)
        .chr(' ')
        .num(c.distance)
        .chr(' ')
        .num(c.angle)
        .chr(' ')
        .num(c.side)
        .chr('}');
}

View ref_view; // ~1.9 KB: static, not on the stack (test's View is e->view)

// One View of GenView p (seed: gen_view) by the set r.
void gen(const Routines &set, Precision p, Engine *e, i32 x, i32 y, i32 a, View *v)
{
    const TrigTables AUX *t = aux_ptr<TrigTables>(e->trig);
    switch (p) {
    case Precision::FINE:
        plat::bind_aux(e->fine);
        set.gen_fine(&e->walls, aux_ptr<FineTables>(e->fine), x, y, a, v);
        break;
    case Precision::DDA: set.gen_dda(&e->walls, t, x, y, a, v); break;
    case Precision::FLOAT: set.gen_float(&e->walls, x, y, a, v); break;
    default: set.gen_view(&e->walls, t, x, y, a, v); break;
    }
    plat::bind_aux(e->trig);
}

// One whole View (VIEW_W rays, each both axis rays and the corrected
// distance) of GenView p from (x, y) looking at `a`, by ref and by test; a
// View that differs is one mismatch, described by its first differing column.
void view_case(Engine *e, const Routines &ref, const Routines &test, Precision which, i32 x, i32 y, i32 a,
               SelftestResult *r)
{
    View &test_view = e->view;
    gen(ref, which, e, x, y, a, &ref_view);
    gen(test, which, e, x, y, a, &test_view);
    r->rays += VIEW_W;
    Text line;
    if (which != Precision::SEED) line.str(PRECISION_NAMES[(int)which]).chr(' ');
    line.str("view ").num(x).chr(' ').num(y).chr(' ').num(a).chr(':');
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &p = ref_view.slice[i], &q = test_view.slice[i];
        if (p.style == q.style && p.texcol == q.texcol && p.distance == q.distance && p.angle == q.angle &&
            p.side == q.side && p.pad == q.pad)
            continue;
        log_column(log_column(line.str(" column ").num(i), " ref", p), " test", q);
        return mismatch(r, line);
    }
}

// In the benchmark builds the face's rectangle lies over the view (320x160)
// and present_frame blits it after the view: (x, y) of the view under it.
constexpr bool FACE_OVER_VIEW = FACE_X < VIEW_X + VIEW_W && FACE_Y < VIEW_Y + VIEW_H;
bool under_face(i32 x, i32 y)
{
    return FACE_OVER_VIEW && x >= FACE_X - VIEW_X && x < FACE_X - VIEW_X + FACE_W && y >= FACE_Y - VIEW_Y &&
        y < FACE_Y - VIEW_Y + FACE_H;
}

// Bytes of rows x width at a (stride sa) and b (stride sb) that differ;
// with `face`, not those under_face.
u32 differ(const u8 FRAME *a, i32 sa, const u8 AUX *b, i32 sb, i32 width, i32 rows, bool face = false)
{
    u32 n = 0;
    for (i32 y = 0; y < rows; ++y)
        for (i32 x = 0; x < width; ++x) n += a[y * sa + x] != b[y * sb + x] && !(face && under_face(x, y));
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
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &p = a.slice[i], &q = b.slice[i];
        if (p.style != q.style || p.texcol != q.texcol || p.distance != q.distance || p.angle != q.angle ||
            p.side != q.side || p.pad != q.pad)
            return false;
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

// A test pattern under the slices, so that both sets draw over the same bytes.
void pattern(u8 FRAME *screen)
{
    for (u32 i = 0; i < SCREEN_BYTES; ++i) screen[i] = (u8)(i * 7 + (i >> 8));
}

// set's fill_floor_ceiling of e->view over the pattern, as if the last
// frame's slices had had made-up heights: shrunk, grown and equal columns,
// 0, VIEW_H and clipped ones among them.  Leaves this frame's in e->fill_rows.
void fill_over_pattern(Engine *e, const Routines &set, u32 seed)
{
    for (int i = 0; i < VIEW_W; ++i) e->fill_rows[i] = (i16)((i * 37 + seed * 11) % (2 * VIEW_H + 1));
    pattern(frame_ptr<u8>(e->frame));
    set.fill_floor_ceiling(frame_ptr<u8>(e->frame), &e->view, e->heights.height, e->fill_rows, e->scene.ceiling_color,
                           e->scene.floor_color);
}

// The fill alone from a known ScreenBuffer (a frame_case draws from an
// unknown one): ref's bytes kept in video memory, then test's, and the
// rows both leave.
void fill_case(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    Far video = plat::video_mem();
    const u8 FRAME *screen = frame_ptr<u8>(e->frame);
    u8 AUX *view = aux_ptr<u8>(video) + VIEW_Y * SCREEN_W + VIEW_X;
    i16 ref_rows[VIEW_W];
    fill_over_pattern(e, ref, r->frames);
    for (int i = 0; i < VIEW_W; ++i) ref_rows[i] = e->fill_rows[i];
    plat::bind_aux(video);
    ref.blit(screen, VIEW_W, view, VIEW_W, VIEW_H);
    fill_over_pattern(e, test, r->frames);
    u32 bytes = differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H);
    for (int i = 0; i < VIEW_W; ++i) bytes += ref_rows[i] != e->fill_rows[i];
    frame_check(r, e->pov, "fill", bytes);
    forget_fill(e);
}

// One frame at e->pov: ref draws and presents it (video memory then holds
// ref's frame), test draws it (compared with that) and, over spoilt video
// memory, presents it (compared with test's ScreenBuffer and face).  Both
// draw from a ScreenBuffer the fill does not know; fill_case then checks
// the fill from a known one.
void frame_case(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    if (r->poll) r->poll();
    Far video = plat::video_mem();
    const u8 FRAME *screen = frame_ptr<u8>(e->frame);
    const u8 FRAME *face = screen + FACE_OFFSET + e->face * FACE_BYTES;
    u8 AUX *view = aux_ptr<u8>(video) + VIEW_Y * SCREEN_W + VIEW_X;
    u8 AUX *face_view = aux_ptr<u8>(video) + FACE_Y * SCREEN_W + FACE_X;
    bool has_face = e->plan.face;
    e->routines = &ref;
    forget_fill(e);
    render_frame(e);
    e->face_drawn = 0; // present the face whether or not it changed
    present_frame(e);
    ref_view = e->view;
    e->routines = &test;
    forget_fill(e);
    render_frame(e);
    plat::bind_aux(video);
    frame_check(r, e->pov, "view", same_view(ref_view, e->view) ? 0 : sizeof(View));
    frame_check(r, e->pov, "draw", differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H, has_face));
    spoil(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H);
    if (has_face) spoil(face, FACE_W, face_view, SCREEN_W, FACE_W, FACE_H);
    e->face_drawn = 0;
    present_frame(e);
    frame_check(r, e->pov, "blit", differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H, has_face));
    if (has_face) frame_check(r, e->pov, "face blit", differ(face, FACE_W, face_view, SCREEN_W, FACE_W, FACE_H));
    if (e->plan.fill) fill_case(e, ref, test, r);
    ++r->frames;
}

// The near walls cases run through every distance below the light's
// farthest level (2048: every slice height from 4 rows up at the default
// scale, clipped ones included); one more spreads its columns over the rest
// of the range, up to MAX_DISTANCE (the far heights, the darkest level).
constexpr int NEAR_WALLS = ((LIGHT_LEVELS << LIGHT_SHIFT) + VIEW_W - 1) / VIEW_W;

// draw_walls alone over a synthetic View whose columns run through
// distances k * VIEW_W .. k * VIEW_W + VIEW_W - 1 (k < NEAR_WALLS) or the
// far ones (k = NEAR_WALLS), every style (0: void) and many texture
// columns; ref's ScreenBuffer is kept in video memory.
void walls_case(Engine *e, const Routines &ref, const Routines &test, int k, SelftestResult *r)
{
    if (r->poll) r->poll();
    constexpr i32 FAR = NEAR_WALLS * VIEW_W;
    for (int i = 0; i < VIEW_W; ++i) {
        i32 d = k < NEAR_WALLS ? k * VIEW_W + i : FAR + i * (MAX_DISTANCE - FAR) / (VIEW_W - 1);
        e->view.slice[i] =
            Slice{(u8)((i + k) % (STYLES + 1)), (u8)((i * 7 + k) % TEX), (u16)d, (i16)i, (u8)(i / 3 % 2), 0};
    }
    Far video = plat::video_mem();
    u8 FRAME *screen = frame_ptr<u8>(e->frame);
    u8 AUX *view = aux_ptr<u8>(video) + VIEW_Y * SCREEN_W + VIEW_X;
    plat::bind_frame(e->frame);
    plat::bind_aux(e->textures);
    pattern(screen);
    ref.wall(e->plan.walls)(&e->view, &e->heights, &e->paint);
    plat::bind_aux(video);
    ref.blit(screen, VIEW_W, view, VIEW_W, VIEW_H);
    plat::bind_aux(e->textures);
    pattern(screen);
    test.wall(e->plan.walls)(&e->view, &e->heights, &e->paint);
    plat::bind_aux(video);
    Text what;
    what.str("walls ").num(k).str(" kind ").num((int)e->plan.walls).str(" scale ").num(e->heights.height_scale);
    frame_check(r, e->pov, what.c_str(), differ(screen, VIEW_W, view, SCREEN_W, VIEW_W, VIEW_H));
    ++r->frames;
}

// The fans centred on `count` angles from `first`, `step` apart, from (x,
// y) in every precision this machine has (fine: its tables; float: a 387).
void fans(Engine *e, const Routines &ref, const Routines &test, bool fine, i32 x, i32 y, i32 first, i32 step, int count,
          SelftestResult *r)
{
    if (r->poll) r->poll();
    for (int p = 0; p < PRECISIONS; ++p) {
        if ((p == (int)Precision::FINE && !fine) || (p == (int)Precision::FLOAT && !plat::has_fpu())) continue;
        for (int n = 0; n < count; ++n) view_case(e, ref, test, (Precision)p, x, y, first + n * step, r);
    }
}

bool solid(const u8 *cells, i32 row, i32 col)
{
    return row < 0 || col < 0 || row >= MAP_CELLS || col >= MAP_CELLS || cells[row * MAP_CELLS + col];
}

// POVs whose rays meet faces exactly at their ends (cast.h: face_column),
// FACE_END_POVS of each kind spread over the map: grid corners of open
// cells touching a wall (the rays back across the corner's two lines hit
// those faces at distance 0, in every precision) and points DIAGONAL units
// from an open cell's corner on one of its diagonals, both diagonals in
// turn (the seed's 45 degree rays meet every wall at a grid corner).  Each
// casts the four fans centred on the diagonals: every quadrant, X and Y
// walls, both texture orientations, far ends and starts.
constexpr int FACE_END_POVS = 8;
constexpr i32 DIAGONAL = 13;
void face_end_cases(Engine *e, const Routines &ref, const Routines &test, bool fine, SelftestResult *r)
{
    const u8 *cells = e->scene.cells;
    int corners = 0, diagonals = 0;
    for (i32 n = 0; n < MAP_CELLS * MAP_CELLS; ++n) {
        i32 cell = n * CELL_STRIDE % (MAP_CELLS * MAP_CELLS), row = cell / MAP_CELLS, col = cell % MAP_CELLS;
        if (solid(cells, row, col) || !row || !col) continue;
        i32 x = col * CELL, y = row * CELL;
        if (solid(cells, row - 1, col - 1) || solid(cells, row - 1, col) || solid(cells, row, col - 1)) {
            if (corners++ < FACE_END_POVS) fans(e, ref, test, fine, x, y, ANGLE_90 / 2, ANGLE_90, 4, r);
        } else if (diagonals < FACE_END_POVS) {
            i32 dy = diagonals++ % 2 ? CELL - DIAGONAL : DIAGONAL; // the diagonal through (x, y) or (x, y + 64)
            fans(e, ref, test, fine, x + DIAGONAL, y + dy, ANGLE_90 / 2, ANGLE_90, 4, r);
        }
    }
}
} // namespace

void selftest_rays(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    Precision was = e->precision;
    Text err;
    bool fine = e->fine.seg || engine_precision(e, Precision::FINE, &err); // its tables, if memory allows
    e->precision = was;
    plat::bind_aux(e->trig);
    static const i32 offsets[][2] = {{CELL / 2, CELL / 2}, {0, CELL / 2}, {CELL / 2, 0}, {0, 0}, {17, 45}, {63, 1}};
    int n = 0;
    for (i32 row = 0; row < MAP_CELLS; row += POV_STRIDE)
        for (i32 col = 0; col < MAP_CELLS; col += POV_STRIDE, ++n) {
            const i32 *d = offsets[n % 6];
            // the fans cover every angle once
            fans(e, ref, test, fine, col * CELL + d[0], row * CELL + d[1], HALF_FOV, VIEW_W,
                 (ANGLES - HALF_FOV + VIEW_W - 1) / VIEW_W, r);
        }
    face_end_cases(e, ref, test, fine, r);
}

namespace {
// The effect sets /SELFTEST goes through after the scene's own: each of the
// plan's wall drawers, with and without floorceil and face.
const u32 SETS[] = {
    FX_TEXTURES | FX_FLOORCEIL | FX_FACE, // the default
    FX_FLOORCEIL | FX_FACE,               // flat
    FX_TEXTURES | FX_FLOORCEIL | FX_SHADING | FX_SIDELIGHT | FX_FACE,
    FX_TEXTURES | FX_FLOORCEIL | FX_SHADING,
    FX_TEXTURES | FX_SIDELIGHT,
    FX_FLOORCEIL | FX_SHADING | FX_SIDELIGHT, // flat lit
    FX_TEXTURES | FX_FLOORCEIL | FX_FOG | FX_FACE,
};

void frames_under(Engine *e, const Routines &ref, const Routines &test, int count, SelftestResult *r)
{
    i32 cell = 0;
    for (int n = 0; n < count; ++n) {
        do cell = (cell + CELL_STRIDE) % (MAP_CELLS * MAP_CELLS);
        while (e->scene.cells[cell]);
        e->pov = Pov{(cell % MAP_CELLS * CELL + CELL / 2) << 16, (cell / MAP_CELLS * CELL + CELL / 2) << 16,
                     n * 97 % ANGLES};
        e->face = n % FACE_FRAMES;
        frame_case(e, ref, test, r);
    }
}

// The 3 x (NEAR_WALLS + 1) draw_walls frames under the current plan's wall
// drawer (30 at 240x120).
void walls_under(Engine *e, const Routines &ref, const Routines &test, SelftestResult *r)
{
    i32 scale = e->heights.height_scale;
    const i32 scales[] = {scale, HEIGHT_SCALE_MAX, HEIGHT_SCALE_MIN};
    for (i32 s : scales) {
        build_heights(&e->heights, s);
        for (int k = 0; k <= NEAR_WALLS; ++k) walls_case(e, ref, test, k, r);
    }
    build_heights(&e->heights, scale);
}
} // namespace

void selftest_frames(Engine *e, const Routines &ref, const Routines &test, int count, SelftestResult *r)
{
    const Routines *was = e->routines;
    Pov start = e->pov;
    u32 own = e->scene.effects;
    bool walled[WALL_KINDS] = {};
    engine_plan(e, own);
    frames_under(e, ref, test, count, r);
    walls_under(e, ref, test, r);
    walled[(int)e->plan.walls] = true;
    for (u32 set : SETS) {
        if (set == own || !engine_plan(e, set)) continue; // lit sets need the colormap (Engine::room_for)
        frames_under(e, ref, test, count / 6, r);
        if (!walled[(int)e->plan.walls]) walls_under(e, ref, test, r);
        walled[(int)e->plan.walls] = true;
    }
    engine_plan(e, own);
    e->pov = start;
    e->routines = was;
}

Text selftest_summary(const SelftestResult &r)
{
    Text t;
    t.str("SELFTEST: ").num(r.rays).str(" rays, ").num(r.frames).str(" frames, ").num(r.mismatches).str(" mismatches");
    return t.nl();
}
