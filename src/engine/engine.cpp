// engine.cpp -- see engine.h.
#include "engine/engine.h"
#include "render/draw.h"
#include "base/pcx.h"
#include "platform.h"
#include "render/present.h"
#include "base/reader.h"
#include "variants/variants.h"

namespace {

bool fail(Text *err, const char *file, const char *why)
{
    err->str("RAYCASTR: ").str(file).str(": ").str(why);
    return false;
}

// Reads a w x h PCX into the segment FS is bound to: pixel (x, y) to
// dst[x * xstep + y * ystep], straight from the decoder.  The first image
// loaded supplies the palette (all share one); the others' are checked.
bool load_pcx(Engine *e, const char *scene_file, const char *name, u16 w, u16 h, u8 AUX *dst, u16 xstep, u16 ystep,
              bool *have_palette, Text *err)
{
    char path[80];
    scene_path(scene_file, name, path, sizeof path);
    PcxReader pcx;
    u16 fw, fh;
    const char *why = pcx.open(path, &fw, &fh);
    if (!why && (fw != w || fh != h)) why = w == TEX ? "not 64x64" : "not 50x45";
    for (u16 y = 0; !why && y < h; ++y, dst += ystep) why = pcx.read_row(dst, xstep);
    if (!why) why = pcx.read_palette(*have_palette ? nullptr : e->palette);
    if (why) return fail(err, path, why);
    *have_palette = true;
    return true;
}

bool load_textures(Engine *e, const char *scene_file, bool *have_palette, Text *err)
{
    plat::bind_aux(e->textures);
    for (int s = 1; s <= STYLES; ++s) {
        if (!e->scene.texture[s][0]) continue;
        u8 AUX *dst = aux_ptr<u8>(e->textures) + (u32)(s - 1) * TEXTURE_BYTES; // stored column-major
        if (!load_pcx(e, scene_file, e->scene.texture[s], TEX, TEX, dst, TEX, 1, have_palette, err)) return false;
    }
    return true;
}

// The faces go to the frame segment, written through FS like the textures.
bool load_faces(Engine *e, const char *scene_file, bool *have_palette, Text *err)
{
    plat::bind_aux(e->frame);
    for (int f = 0; f < FACE_FRAMES; ++f) {
        char name[] = "FACE1.PCX";
        name[4] = (char)('1' + f);
        u8 AUX *dst = aux_ptr<u8>(e->frame) + FACE_OFFSET + f * FACE_BYTES;
        if (!load_pcx(e, scene_file, name, FACE_W, FACE_H, dst, 1, FACE_W, have_palette, err)) return false;
    }
    return true;
}

// A plan without the fill (no floorceil) leaves black, not old memory,
// around the slices.
void clear_screen_buffer(Engine *e)
{
    plat::bind_frame(e->frame);
    u32 FRAME *frame = frame_ptr<u32>(e->frame);
    for (u16 i = 0; i < SCREEN_BYTES / 4; ++i) frame[i] = 0;
}

// A scene with light (effects.h) gets the colormap after the faces.
bool alloc_segments(Engine *e, Text *err)
{
    e->has_light = plan_for(e->scene.effects | e->room_for).light;
    if (plat::far_alloc(sizeof(TrigTables), &e->trig) && plat::far_alloc(STYLES * TEXTURE_BYTES, &e->textures) &&
        plat::far_alloc(e->has_light ? LIT_FRAME_SEGMENT_BYTES : FRAME_SEGMENT_BYTES, &e->frame))
        return true;
    return fail(err, "memory", "not enough free memory for the tables, textures and frame");
}
} // namespace

ExitCode engine_load(Engine *e, const char *scene_file, Text *err)
{
    Text why;
    if (!scene_load(scene_file, &e->scene, &why)) {
        err->str("RAYCASTR: ").str(why.c_str());
        return EXIT_DATA;
    }
    if (!alloc_segments(e, err)) return EXIT_MEMORY;
    bool have_palette = false;
    if (!load_textures(e, scene_file, &have_palette, err)) return EXIT_DATA;
    if (plan_for(e->scene.effects).face && !load_faces(e, scene_file, &have_palette, err)) return EXIT_DATA;
    if (!have_palette) {
        fail(err, scene_file, "no texture gives a palette");
        return EXIT_DATA;
    }
    e->flat_ready = false;
    clear_screen_buffer(e);
    engine_plan(e, e->scene.effects);
    build_walls(e->scene.cells, &e->walls);
    build_heights(&e->heights, HEIGHT_SCALE_DEFAULT);
    plat::bind_aux(e->trig);
    build_trig(aux_ptr<TrigTables>(e->trig));
    e->pov = Pov{e->scene.start_x << 16, e->scene.start_y << 16, e->scene.start_angle};
    return EXIT_OK;
}

// Each style's flat colour, counted over its texels: only a flat plan's
// drawers use them, so a textured scene's start-up does not wait for them.
static void make_flat_colours(Engine *e)
{
    plat::bind_aux(e->textures);
    e->paint.flat[0] = 0; // void
    for (int st = 1; st <= STYLES; ++st)
        e->paint.flat[st] =
            e->scene.texture[st][0] ? flat_color(aux_ptr<u8>(e->textures) + (u32)(st - 1) * TEXTURE_BYTES) : 0;
    e->flat_ready = true;
}

bool engine_plan(Engine *e, u32 effects)
{
    DrawPlan plan = plan_for(effects);
    if (plan.light && !e->has_light) return false;
    if ((plan.walls == WallKind::FLAT || plan.walls == WallKind::FLAT_LIT) && !e->flat_ready) make_flat_colours(e);
    Colormap kind = effects & FX_FOG ? Colormap::FOG : Colormap::DARKNESS;
    if (plan.light && e->cmap != kind) {
        plat::bind_frame(e->frame);
        build_colormap(light_map(e->frame), e->palette, kind == Colormap::FOG);
        e->cmap = kind;
    }
    e->plan = plan;
    forget_fill(e); // the last plan may not have filled, or filled other rows
    e->paint.textures = aux_ptr<u8>(e->textures);
    e->paint.screen = frame_ptr<u8>(e->frame);
    e->paint.cmap = light_map(e->frame);
    plan_light(effects, &e->paint);
    return true;
}

// t = now - *since, *since = now: one stage's share of the clock.
static u32 lap(u32 *since)
{
    u32 now = plat::clock(), t = now - *since;
    *since = now;
    return t;
}

// The seed's GenView: the precision variant's rays for every column.
static void cast_view(Engine *e)
{
    i32 x = e->pov.x >> 16, y = e->pov.y >> 16, a = e->pov.angle;
    const TrigTables AUX *t = aux_ptr<TrigTables>(e->trig);
    plat::bind_aux(e->trig);
    switch (e->precision) {
    case Precision::FINE:
        plat::bind_aux(e->fine);
        e->routines->gen_fine(&e->walls, aux_ptr<FineTables>(e->fine), x, y, a, &e->view);
        break;
    case Precision::DDA: e->routines->gen_dda(&e->walls, t, x, y, a, &e->view); break;
    case Precision::FLOAT: e->routines->gen_float(&e->walls, x, y, a, &e->view); break;
    default: e->routines->gen_view(&e->walls, t, x, y, a, &e->view); break;
    }
}

void forget_fill(Engine *e)
{
    for (i16 &r : e->fill_rows) r = VIEW_H;
    e->view_known = false; // and present it whole
}

// The seed's DrawFrame, into the ScreenBuffer: ceiling and floor where this
// frame's slices left them uncovered and the last frame's did not (the seed
// filled whole rows down to FarthestWall's slice every frame), then the
// plan's wall drawer.
static void draw_frame(Engine *e, u32 *t)
{
    plat::bind_aux(e->textures);
    plat::bind_frame(e->frame);
    if (e->plan.fill)
        e->routines->fill_floor_ceiling(frame_ptr<u8>(e->frame), &e->view, e->heights.height, e->fill_rows,
                                        e->scene.ceiling_color, e->scene.floor_color);
    e->times.fill += lap(t);
    e->routines->wall(e->plan.walls)(&e->view, &e->heights, &e->paint);
    e->times.walls += lap(t);
}

void engine_overhead(Engine *e, bool on)
{
    if (on && !e->flat_ready) make_flat_colours(e);
    if (!on && e->overhead) {
        clear_screen_buffer(e); // the map covered the ScreenBuffer
        forget_fill(e);
    }
    e->overhead = on;
}

// The map over the whole ScreenBuffer, presented whole; its time counts as
// the walls'.
static void draw_map(Engine *e, u32 *t)
{
    plat::bind_aux(e->trig);
    plat::bind_frame(e->frame);
    RC_OVERHEAD_MAP(frame_ptr<u8>(e->frame), e->scene.cells, &e->view, aux_ptr<TrigTables>(e->trig), e->pov.x >> 16,
                    e->pov.y >> 16, e->palette, e->paint.flat);
    e->view_known = false;
    e->times.walls += lap(t);
}

void render_frame(Engine *e)
{
    u32 t = plat::clock();
    cast_view(e);
    e->times.cast += lap(&t);
    if (e->overhead) return draw_map(e, &t);
    draw_frame(e, &t);
}

// The ScreenBuffer into the view's rectangle, and the face when it changed.
//
// Only what can have changed goes to video memory (each byte written there
// waits for the ISA bus; reading system memory does not).  The screen holds
// the last ScreenBuffer; since then render_frame wrote its slices and, with
// the fill, ceiling and floor only where the last frame had a slice (or,
// after forget_fill, everywhere outside this frame's: then it goes whole).
// Slices are centred, so a taller
// one's rows include a shorter one's: a column can differ only within the
// taller of its two slices (present_view).  The first frame, and a frame
// after present_screen or /SELFTEST's spoiling (face_drawn == 0), go whole.
// With a racing beam, the copy waits until it can race it (beam_wait); the
// wait is not the present's time.  Any beam counts the frames shown.
void present_frame(Engine *e, Beam *beam)
{
    u32 t = plat::clock();
    Far video = plat::video_mem();
    plat::bind_aux(video);
    plat::bind_frame(e->frame);
    const u8 FRAME *frame = frame_ptr<u8>(e->frame);
    u8 AUX *screen = aux_ptr<u8>(video);
    PresentPlan plan;
    e->routines->present_plan(&e->view, e->heights.height, e->strip_rows, e->view_known && e->face_drawn != 0, &plan);
    bool face = e->plan.face && e->face + 1 != e->face_drawn;
    u32 start = plat::clock();
    if (beam && beam->race) {
        for (u32 wait = beam_wait(beam, start, &plan, face ? FACE_BYTES : 0); plat::clock() - start < wait;) {}
        u32 now = plat::clock();
        t += now - start; // the wait is not the present's
        start = now;
    }
    e->routines->present_view(frame, screen + VIEW_Y * SCREEN_W + VIEW_X, &plan);
    e->view_known = true;
    if (face) {
        e->routines->blit(frame + FACE_OFFSET + e->face * FACE_BYTES, FACE_W, screen + FACE_Y * SCREEN_W + FACE_X,
                          FACE_W, FACE_H);
        e->face_drawn = e->face + 1;
    }
    if (!e->plan.face) e->face_drawn = -1;
    if (beam) beam_presented(beam, plat::clock());
    e->times.present += lap(&t);
}

// The frame on the screen sent again (nothing changes there): once as whole
// rows, once as strips, each timed.
void beam_time(Engine *e, Beam *b)
{
    Far video = plat::video_mem();
    plat::bind_aux(video);
    plat::bind_frame(e->frame);
    PresentPlan rows, strips;
    for (int g = 0; g < PRESENT_STRIPS; ++g) rows.h[g] = strips.h[g] = VIEW_H;
    rows.m = rows.tallest = strips.tallest = VIEW_H;
    strips.m = 0;
    rows.sum = strips.sum = PRESENT_STRIPS * VIEW_H;
    u8 AUX *view = aux_ptr<u8>(video) + VIEW_Y * SCREEN_W + VIEW_X;
    u32 t0 = plat::clock();
    e->routines->present_view(frame_ptr<u8>(e->frame), view, &rows);
    u32 t1 = plat::clock();
    e->routines->present_view(frame_ptr<u8>(e->frame), view, &strips);
    u32 t2 = plat::clock();
    b->row_kb = (i32)(((t1 - t0) << 10) / SCREEN_BYTES) + 1;
    b->strip_kb = (i32)(((t2 - t1) << 10) / SCREEN_BYTES) + 1;
}

void present_screen(Engine *e)
{
    Far video = plat::video_mem();
    plat::bind_aux(video);
    present_layout(aux_ptr<u8>(video));
    e->face_drawn = 0; // the layout covered it
    present_frame(e);
}
