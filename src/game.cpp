// game.cpp -- RAYCASTR's program: options, loading, the batch switches, the
// interactive frame loop (the seed's EventLoop) and the report.
#include "game.h"
#include "engine.h"
#include "keys.h"
#include "options.h"
#include "platform.h"
#include "selftest.h"

namespace {

constexpr i32 MAX_TICKS_PER_FRAME = 8;   // a stalled frame does not teleport
constexpr int SELFTEST_FRAMES = 60;
constexpr i32 FACE_TICKS = 9;            // face frame changes about twice a second
constexpr const char *DEFAULT_SCENE = "data/DEMO.SCN";

Engine engine;                           // ~22 KB: static, not on the stack

void say(const Text &t) { plat::con_write(t.c_str(), t.size()); }

[[noreturn]] void quit(const Text &msg, int code)
{
    engine_free(&engine);
    plat::die(msg.c_str(), code);
}

void start_video(Engine *e)
{
    Text t;
    if (!plat::video_open()) quit(t.str("RAYCASTR needs a VGA (mode 13h)."), 3);
    u8 dac[768];
    for (int i = 0; i < 768; ++i) dac[i] = e->palette[i] >> 2;   // 8-bit -> 6-bit DAC
    plat::set_palette(dac);
}

// /SHOT and /VIEW: one frame at the POV, written out, then exit.
int batch(Engine *e, const Options &o)
{
    start_video(e);
    render_frame(e);
    present_screen(e);
    Text t;
    const char *why = o.shot ? save_screen_pcx(e, o.shot) : nullptr;
    if (why) quit(t.str("RAYCASTR: ").str(o.shot).str(": ").str(why), 4);
    if (o.view && !write_view_text(e, o.view)) quit(t.str("RAYCASTR: ").str(o.view).str(": cannot be written"), 4);
    plat::video_close();
    return 0;
}

// /SELFTEST: the asm routines against the C++ ones in mode 13h, then the
// summary (and the first mismatches) in text mode; errorlevel 1 on any.
int selftest(Engine *e)
{
    start_video(e);
    SelftestResult r;
    selftest_rays(e, CPP_ROUTINES, FAST_ROUTINES, &r);
    selftest_frames(e, CPP_ROUTINES, FAST_ROUTINES, SELFTEST_FRAMES, &r);
    plat::video_close();
    say(r.first);
    say(selftest_summary(r));
    return r.mismatches ? 1 : 0;
}

u8 held_input()
{
    auto held = [](u8 k) { return plat::key_down(k) || plat::key_down(k | key::E0); };
    return (u8)((held(key::UP) ? IN_UP : 0) | (held(key::DOWN) ? IN_DOWN : 0) |
                (held(key::LEFT) ? IN_LEFT : 0) | (held(key::RIGHT) ? IN_RIGHT : 0));
}

// + and - change the wall height as in the seed, rebuilding the tables.
void aspect_keys(Engine *e)
{
    i32 s = e->heights.height_scale;
    if (plat::key_hit(key::PLUS) || plat::key_hit(key::KP_PLUS)) s += HEIGHT_SCALE_STEP;
    if (plat::key_hit(key::MINUS) || plat::key_hit(key::KP_MINUS)) s -= HEIGHT_SCALE_STEP;
    s = s < HEIGHT_SCALE_MIN ? HEIGHT_SCALE_MIN : (s > HEIGHT_SCALE_MAX ? HEIGHT_SCALE_MAX : s);
    if (s != e->heights.height_scale) build_heights(&e->heights, s);
}

void move(Engine *e, u8 input, u32 ticks)
{
    plat::bind_aux(e->trig);
    for (u32 i = 0; i < ticks; ++i)
        move_tick(&e->pov, input, &e->walls, e->scene.cells, aux_ptr<TrigTables>(e->trig));
}

struct Stats { u32 memory_kb, frames, ticks; };

Stats event_loop(Engine *e, i32 max_frames)
{
    plat::input_open();
    plat::timer_open();
    render_frame(e);
    present_screen(e);
    Stats s{plat::free_kb(), 0, 0};
    u32 start = plat::ticks(), last = start;
    while (!plat::key_hit(key::ESC) && (i32)s.frames != max_frames) {
        if (plat::break_requested()) quit(Text().str("RAYCASTR: stopped by Ctrl-Break"), 2);
        u32 now = plat::ticks(), dt = now - last;
        last = now;
        move(e, held_input(), dt > MAX_TICKS_PER_FRAME ? MAX_TICKS_PER_FRAME : dt);
        aspect_keys(e);
        e->face = (int)(now / FACE_TICKS % FACE_FRAMES);
        render_frame(e);
        present_frame(e);
        ++s.frames;
    }
    s.ticks = plat::ticks() - start;
    return s;
}

void report(const Stats &s, const Pov &p)
{
    Text t;
    say(t.str("Raycasting Performance\n----------------------\n"));
    t.clear(); say(t.str("Memory: ").num(s.memory_kb).str("k\n"));
    t.clear(); say(t.str("Frames: ").num(s.frames).nl());
    t.clear(); say(t.str(" Ticks: ").num(s.ticks).nl());
    i64 fps100 = s.ticks ? (i64)s.frames * 1193182 * 100 / ((i64)s.ticks * 65536) : 0;  // 18.2065 Hz
    t.clear(); say(t.str("Frame rate: ").fixed(fps100, 2, 6).str(" f/s\n"));
    t.clear(); t.str("Position: ").num(p.x >> 16).chr(' ').num(p.y >> 16).chr(' ');
    say(t.fixed((i64)p.angle * 100 / DEG, 2).nl());
}
}  // namespace

int game_main(int argc, const char **argv)
{
    Options o;
    Text err;
    if (!parse_options(argc, argv, &o, &err)) quit(err, 1);
    if (o.cpp) active_routines = &CPP_ROUTINES;
    if (o.help) {
        plat::con_write(HELP_TEXT, str_len(HELP_TEXT));
        return 0;
    }
    if (!engine_load(&engine, o.scene ? o.scene : DEFAULT_SCENE, &err)) quit(err, 2);
    if (o.has_pov) {
        if (cell_at(engine.scene.cells, o.pov_x, o.pov_y))
            quit(err.str("RAYCASTR: /POV is inside a wall"), 1);
        engine.pov = Pov{o.pov_x << 16, o.pov_y << 16, o.pov_angle};
    }
    if (o.selftest) return selftest(&engine);
    if (o.shot || o.view) return batch(&engine, o);
    start_video(&engine);
    Stats s = event_loop(&engine, o.frames);
    plat::input_close();
    plat::timer_close();
    plat::video_close();
    engine_free(&engine);
    report(s, engine.pov);
    return 0;
}
