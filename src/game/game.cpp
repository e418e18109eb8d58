// game.cpp -- RAYCASTR's program: options, loading, the batch switches, the
// interactive frame loop (the seed's EventLoop).
#include "game/game.h"
#include "engine/engine.h"
#include "base/exitcode.h"
#include "game/keys.h"
#include "game/options.h"
#include "platform.h"
#include "game/replay.h"
#include "game/report.h"
#include "engine/selftest.h"
#include "variants/variants.h"

namespace {

constexpr u32 MAX_FRAME_TIME = 8 * TICK; // a stalled frame does not teleport
constexpr int SELFTEST_FRAMES = 60;
constexpr i32 FACE_TICKS = 9; // face frame changes about twice a second
#if defined(RC_DOS)
constexpr const char *DEFAULT_SCENE = "DATA\\DEMO.SCN";
#else
constexpr const char *DEFAULT_SCENE = "data/DEMO.SCN";
#endif

Engine engine; // ~22 KB: static, not on the stack

void say(const Text &t) { plat::con_write(t.c_str(), t.size()); }
void say(const char *s) { plat::con_write(s, str_len(s)); }

bool title_open = false; // the title line awaits the scene's name

// Every error ends here: files being written are dropped (their temporaries
// deleted, the old files left as they were), and the message is printed
// with control bytes as \xNN (an ESC sequence from a file name or a scene
// would otherwise reach the console).
[[noreturn]] void quit(const Text &msg, int code)
{
    if (title_open) plat::con_write("\n", 1);
    abandon_writes();
    engine_free(&engine);
    Text out;
    out.printable(msg.c_str());
    plat::die(out.c_str(), code);
}

[[noreturn]] void stopped() { quit(Text().str("RAYCASTR: stopped by Ctrl-Break"), EXIT_BREAK); }

void poll_break()
{
    if (plat::break_requested()) stopped();
}

// The scene's palette into the DAC (8-bit -> 6-bit), in a vertical retrace,
// or (e null) black: the screen drawn under the black DAC of start_video
// appears in one step.
void show_palette(const Engine *e)
{
    u8 dac[768];
    for (int i = 0; i < 768; ++i) dac[i] = e ? e->palette[i] >> 2 : 0;
    plat::wait_retrace();
    plat::set_palette(dac);
}

void start_video()
{
    Text t;
    if (!plat::video_open()) quit(t.str("RAYCASTR needs a VGA (mode 13h)."), EXIT_NO_VGA);
    show_palette(nullptr); // black while the first screen is drawn
}

// /SHOT, /MAP and /VIEW: one frame at the POV, written out, then exit.
int batch(Engine *e, const Options &o)
{
    start_video();
    render_frame(e);
    present_screen(e);
    show_palette(e);
    Text t;
    const char *why = o.shot ? save_screen_pcx(e, o.shot) : nullptr;
    if (why) quit(t.str("RAYCASTR: ").str(o.shot).str(": ").str(why), EXIT_WRITE);
    if (o.map) {
        engine_overhead(e, true);
        render_frame(e);
        present_frame(e);
        if ((why = save_screen_pcx(e, o.map)) != nullptr)
            quit(t.str("RAYCASTR: ").str(o.map).str(": ").str(why), EXIT_WRITE);
    }
    if (!why && o.view) why = write_view_text(e, o.view);
    if (why) quit(t.str("RAYCASTR: ").str(o.view).str(": ").str(why), EXIT_WRITE);
    plat::video_close();
    return 0;
}

// /SELFTEST: the entry's routines (the asm in DOS) against the C++ ones in
// mode 13h, then the summary (and the first mismatches) in text mode;
// errorlevel 1 on any.
int selftest(Engine *e, const Routines &fast)
{
    start_video();
    plat::input_open(); // Ctrl-Break and Ctrl-C stop it
    SelftestResult r;
    r.poll = poll_break;
    selftest_rays(e, CPP_ROUTINES, fast, &r);
    selftest_frames(e, CPP_ROUTINES, fast, SELFTEST_FRAMES, &r);
    poll_break();
    plat::input_close();
    plat::video_close();
    say(r.first);
    say(selftest_summary(r));
    return r.mismatches ? 1 : 0;
}

// Arrows walk and turn (Alt+LEFT/RIGHT strafe instead, as Wolfenstein 3-D),
// `,` and `.` strafe, Shift runs.  Shift is the real Shift keys' codes: the
// grey arrows' fake shifts come after E0.
u8 held_input()
{
    auto held = [](u8 k) { return plat::key_down(k) || plat::key_down(k | key::E0); };
    bool alt = held(key::ALT);
    u8 in = 0;
    if (held(key::UP)) in |= IN_UP;
    if (held(key::DOWN)) in |= IN_DOWN;
    if (held(key::LEFT)) in |= alt ? IN_STRAFE_L : IN_LEFT;
    if (held(key::RIGHT)) in |= alt ? IN_STRAFE_R : IN_RIGHT;
    if (plat::key_down(key::COMMA)) in |= IN_STRAFE_L;
    if (plat::key_down(key::PERIOD)) in |= IN_STRAFE_R;
    if (plat::key_down(key::LSHIFT) || plat::key_down(key::RSHIFT)) in |= IN_RUN;
    return in;
}

// The mouse's turn: one engine unit (1/4 degree) a mickey, at most half a
// turn a frame.
i16 mouse_turn()
{
    i32 m = plat::mouse_motion();
    return (i16)(m > ANGLE_180 ? ANGLE_180 : m < -ANGLE_180 ? -ANGLE_180 : m);
}

// This frame's input from the keyboard, the mouse and the clock: the time
// since the last frame in whole ticks24_8, the PIT counts short of one
// carried to the next (a clock read a little behind the last, as a tick's
// interrupt waiting can make it, is no time).
FrameInput live_input(u32 *last_clock)
{
    i32 pit = (i32)(plat::clock() - *last_clock);
    u32 dt = pit < 0 ? 0 : (u32)pit / PIT_PER_TIME;
    *last_clock += dt * PIT_PER_TIME;
    u8 presses = (u8)((plat::key_hit(key::PLUS) || plat::key_hit(key::KP_PLUS) ? PRESS_PLUS : 0) |
                      (plat::key_hit(key::MINUS) || plat::key_hit(key::KP_MINUS) ? PRESS_MINUS : 0) |
                      (plat::key_hit(key::F12) ? PRESS_SHOT : 0) | (plat::key_hit(key::TAB) ? PRESS_MAP : 0));
    return FrameInput{held_input(), (u16)(dt > MAX_FRAME_TIME ? MAX_FRAME_TIME : dt), presses, mouse_turn()};
}

// + and - change the wall height as in the seed, rebuilding the tables.
void change_height(Engine *e, u8 presses)
{
    i32 s = e->heights.height_scale;
    if (presses & PRESS_PLUS) s += HEIGHT_SCALE_STEP;
    if (presses & PRESS_MINUS) s -= HEIGHT_SCALE_STEP;
    s = s < HEIGHT_SCALE_MIN ? HEIGHT_SCALE_MIN : (s > HEIGHT_SCALE_MAX ? HEIGHT_SCALE_MAX : s);
    if (s != e->heights.height_scale) build_heights(&e->heights, s);
}

// The frame's movement from the time `at` of play (move_for).
void move(Engine *e, const FrameInput &in, ticks24_8 at)
{
    plat::bind_aux(e->trig);
    turn_by(&e->pov, in.turn);
    ticks24_8 dt = in.dt > MAX_FRAME_TIME ? MAX_FRAME_TIME : in.dt;
    move_for(&e->pov, in.held, at, dt, &e->walls, e->scene.cells, aux_ptr<TrigTables>(e->trig));
}

// name = prefix + n in `digits` digits + ".PCX"
void numbered(char *name, const char *prefix, u32 n, int digits)
{
    usize p = str_len(prefix);
    for (usize i = 0; i < p; ++i) name[i] = prefix[i];
    for (int d = digits - 1; d >= 0; --d, n /= 10) name[p + d] = (char)('0' + n % 10);
    const char ext[] = ".PCX";
    for (usize i = 0; i <= 4; ++i) name[p + digits + i] = ext[i];
}

void save_or_quit(Engine *e, const char *name)
{
    const char *why = save_screen_pcx(e, name);
    if (why) quit(Text().str("RAYCASTR: ").str(name).str(": ").str(why), EXIT_WRITE);
}

// F12: the screen as the next free RAYSHnnn.PCX, as DOS games did.
void screenshot(Engine *e)
{
    char name[16];
    for (u32 n = 0; n < 1000; ++n) {
        numbered(name, "RAYSH", n, 3);
        i32 h = plat::file_open(name);
        if (h < 0) return save_or_quit(e, name);
        plat::file_close(h);
    }
}

// Where the frames' input comes from, and where it is written.
struct Session {
    explicit Session(const Options &opts) : o(opts) {}
    const Options &o;
    Player player;
    Recorder recorder;
    Writer log;
    u32 last_clock = 0;      // plat::clock() of the last frame's time
    ticks24_8 game_time = 0; // the frames' dt so far

    void open(Engine *e)
    {
        Text t;
        if (o.play) {
            i32 hs;
            const char *why = player.open(o.play, &e->pov, &hs);
            if (!why && cell_at(e->scene.cells, e->pov.x >> 16, e->pov.y >> 16)) why = "starts inside a wall";
            if (why) quit(t.str("RAYCASTR: ").str(o.play).str(": ").str(why), EXIT_DATA);
            build_heights(&e->heights, hs);
        }
        i32 err;
        if (o.record && (err = recorder.create(o.record, e->pov, e->heights.height_scale)) < 0)
            quit(t.str("RAYCASTR: ").str(o.record).str(": ").str(file_error_text(err)), EXIT_WRITE);
        if (o.log && (err = log.create(o.log)) < 0)
            quit(t.str("RAYCASTR: ").str(o.log).str(": ").str(file_error_text(err)), EXIT_WRITE);
    }

    bool next(u32 frame, FrameInput *in)
    {
        if (o.bench) return bench_input(frame, in);
        if (o.play) return player.next(in);
        *in = live_input(&last_clock);
        if (o.record) recorder.put(*in);
        return true;
    }

    void logged(u32 frame, const Pov &p)
    {
        if (!o.log) return;
        Text t;
        t.num(frame).chr(' ').num(p.x >> 16).chr(' ').num(p.y >> 16).chr(' ').fixed((i64)p.angle * 100 / DEG, 2).nl();
        for (usize i = 0; i < t.size(); ++i) log.put((u8)t.c_str()[i]);
    }

    void close()
    {
        Text t;
        if (o.record && !recorder.close())
            quit(t.str("RAYCASTR: ").str(o.record).str(": ").str(recorder.error_text()), EXIT_WRITE);
        if (o.log && !log.close()) quit(t.str("RAYCASTR: ").str(o.log).str(": ").str(log.error_text()), EXIT_WRITE);
    }
};

// Whether a key but ESC was pressed since last asked (ESC's hit is left to
// the frame loop).
bool any_key_hit()
{
    bool hit = false;
    for (u32 k = 0; k < 256; ++k) hit = (k != key::ESC && plat::key_hit((u8)k)) || hit;
    return hit;
}

// Pause: nothing moves, is drawn or is timed until a key is pressed (Pause
// again or any other).  ESC pressed, even let go at once, ends the walk as
// always: false.  The ticks it lasted go to *paused; the mouse's motion
// meanwhile is dropped.
bool pause(Session *s, u32 *paused)
{
    u32 from = plat::ticks(), clock = plat::clock();
    any_key_hit(); // old hits (the arrows are read as held, their hits never)
    bool esc = false;
    while (!any_key_hit() && !(esc = plat::key_hit(key::ESC))) poll_break();
    plat::mouse_motion();
    s->last_clock += plat::clock() - clock; // the pause is no movement
    *paused += plat::ticks() - from;
    return !esc;
}

// The seed's EventLoop: input, movement, one frame, until ESC (or the end
// of the recording, the benchmark path, or /FRAMES).  Every present but
// /BENCH's (without /VSYNC) races the beam (Beam, present.h), so no frame on
// the screen holds two and none waits for a whole refresh; the wait is
// timed apart from the four stages.
Stats event_loop(Engine *e, Session *s)
{
    plat::input_open();
    plat::mouse_open();
    render_frame(e);
    present_screen(e);
    show_palette(e);
    Stats st{plat::free_kb(), 0, 0, 0};
    st.startup = plat::clock(); // timer_open in game_main: ~ the program's start
    st.vsync = !s->o.bench || s->o.vsync;
    Beam beam;
    beam.race = st.vsync;
    beam_sync(&beam);
    beam_time(e, &beam);
    e->times = StageTimes{};
    u32 start = plat::ticks();
    s->last_clock = plat::clock(); // movement times from here, as Ticks
    FrameInput in;
    while (!plat::key_hit(key::ESC) && (i32)st.frames != s->o.frames && s->next(st.frames, &in)) {
        poll_break();
        move(e, in, s->game_time);
        change_height(e, in.presses);
        if (in.presses & PRESS_MAP) engine_overhead(e, !e->overhead);
        s->game_time += in.dt;
        e->face = (int)(s->game_time / (FACE_TICKS * TICK) % FACE_FRAMES);
        render_frame(e);
        present_frame(e, &beam);
        ++st.frames;
        if (in.presses & PRESS_SHOT) screenshot(e);
        if (s->o.dump && st.frames % s->o.dump == 0) {
            char name[16];
            numbered(name, "D", st.frames, 7);
            save_or_quit(e, name);
        }
        s->logged(st.frames, e->pov);
        if (plat::key_hit(key::PAUSE) && !pause(s, &st.paused)) break;
    }
    st.ticks = plat::ticks() - start - st.paused;
    st.shown = beam.shown;
    st.memory_end_kb = plat::free_kb();
    s->close();
    return st;
}

// /RESERVE:kb (for tests): take that much DOS memory first, in 64 KB blocks
// held to the end, so that the out-of-memory paths can be seen.
void reserve_memory(i32 kb)
{
    for (Far f; kb > 0; kb -= 64)
        if (!plat::far_alloc(kb >= 64 ? 0x10000 : (u32)kb * 1024, &f)) return;
}
} // namespace

static int run(int argc, const char **argv, const Routines &fast)
{
    Options o;
    Text err;
    if (!parse_options(argc, argv, &o, &err)) quit(err, EXIT_USAGE);
    engine.routines = o.cpp ? &CPP_ROUTINES : &fast;
    if (o.precision == Precision::FLOAT && !plat::has_fpu())
        quit(err.str("RAYCASTR: /P:float needs a 387"), EXIT_USAGE);
    if (o.help) {
        plat::con_write(HELP_TEXT, str_len(HELP_TEXT));
        return 0;
    }
    const char *scene = o.scene ? o.scene : DEFAULT_SCENE;
    bool batch_mode = o.shot || o.map || o.view || o.selftest;
    if (!batch_mode) { // at once: the rest takes a second
        say("RAYCASTR " RAYCASTR_VERSION ": ");
        say(scene);
        title_open = true;
        plat::timer_open(); // from here plat::clock() times the start-up
    }
    reserve_memory(o.reserve_kb);
    if (o.selftest) engine.room_for = FX_SHADING | FX_SIDELIGHT | FX_FOG; // every plan's drawer (effects.h)
    ExitCode loaded = engine_load(&engine, scene, &err);
    if (loaded != EXIT_OK) quit(err, loaded);
    if (!engine_precision(&engine, o.precision, &err)) quit(err, EXIT_MEMORY); // its only failure
    if (o.has_pov) {
        if (cell_at(engine.scene.cells, o.pov_x, o.pov_y)) quit(err.str("RAYCASTR: /POV is inside a wall"), EXIT_USAGE);
        engine.pov = Pov{o.pov_x << 16, o.pov_y << 16, o.pov_angle};
    }
    poll_break(); // a Ctrl-C or Ctrl-Break while loading
    if (o.selftest) return selftest(&engine, fast);
    if (batch_mode) return batch(&engine, o);
    say(", \""); // the title ends with the scene's name
    say(engine.scene.name);
    say("\"\n");
    title_open = false;
    // Every input is read (the recording's header too) and every output
    // created before int 9 is hooked and mode 13h set.
    Session session(o);
    session.open(&engine);
    poll_break();
    start_video();
    Stats s = event_loop(&engine, &session);
    plat::input_close();
    plat::timer_close();
    plat::video_close();
    engine_free(&engine);
    report(s, engine.pov, o.bench ? &engine.times : nullptr);
    return 0;
}

int game_main(int argc, const char **argv, const Routines &fast)
{
    plat::begin();
    int code = run(argc, argv, fast);
    plat::end();
    return code;
}
