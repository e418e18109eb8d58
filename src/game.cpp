// game.cpp -- foundation: screen layout and a test pattern until ESC.
#include "game.h"
#include "config.h"
#include "keys.h"
#include "platform.h"
#include "text.h"

static void say(const Text &t) { plat::con_write(t.c_str(), t.size()); }

int game_main(int argc, const char **argv)
{
    i32 max_frames = -1;                 // /FRAMES:n: stop after n frames
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i] + 8;
        if (!starts_nocase(argv[i], "/FRAMES:") || !parse_int(a, &max_frames) || *a || max_frames < 0)
            plat::die("RAYCASTR: unknown switch", 1);
    }
    Far frame;
    if (!plat::far_alloc(VIEW_W * VIEW_H, &frame)) plat::die("RAYCASTR: not enough memory", 8);
    u32 mem = plat::free_kb();
    if (!plat::video_open()) plat::die("RAYCASTR needs a VGA.", 3);
    plat::input_open();
    plat::timer_open();
    Far vid = plat::video_mem();
    plat::bind_aux(vid);
    plat::bind_frame(frame);
    u8 AUX *v = aux_ptr<u8>(vid);
    for (int i = 0; i < SCREEN_W * SCREEN_H; ++i) v[i] = 1;
    u32 frames = 0, t0 = plat::ticks();
    while (!plat::key_hit(key::ESC) && !plat::break_requested() && (i32)frames != max_frames) {
        u8 FRAME *f = frame_ptr<u8>(frame);
        for (int y = 0; y < VIEW_H; ++y)
            for (int x = 0; x < VIEW_W; ++x) f[y * VIEW_W + x] = (u8)(x + y + frames);
        for (int y = 0; y < VIEW_H; ++y)
            for (int x = 0; x < VIEW_W; ++x) v[(VIEW_Y + y) * SCREEN_W + VIEW_X + x] = f[y * VIEW_W + x];
        ++frames;
    }
    u32 ticks = plat::ticks() - t0;
    bool broke = plat::break_requested();
    plat::input_close();
    plat::timer_close();
    plat::video_close();
    if (broke) plat::die("RAYCASTR: stopped by Ctrl-Break", 2);
    Text t;
    say(t.str("Raycasting Performance\n----------------------\n"));
    t.clear(); say(t.str("Memory: ").num(mem).str("k\n"));
    t.clear(); say(t.str("Frames: ").num(frames).nl());
    t.clear(); say(t.str(" Ticks: ").num(ticks).nl());
    i64 fps100 = ticks ? (i64)frames * 1193182 * 100 / ((i64)ticks * 65536) : 0;
    t.clear(); say(t.str("Frame rate: ").fixed(fps100, 2, 6).str(" f/s\n"));
    return 0;
}
