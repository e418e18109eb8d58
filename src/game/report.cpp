// report.cpp -- the report on ESC (the seed's main() after EventLoop).
#include "game/report.h"
#include "platform.h"

namespace {

void say(const Text &t) { plat::con_write(t.c_str(), t.size()); }

// ms per frame with two decimals, and the share of the whole.
void stage_line(const char *name, u32 t, u32 total, u32 frames)
{
    Text line;
    line.str(name).fixed(frames ? (i64)t * 100000 / 1193182 / frames : 0, 2, 7).str(" ms/frame");
    say(line.fixed(total ? (i64)t * 100 / total : 0, 0, 5).str("%\n"));
}

} // namespace

void report(const Stats &s, const Pov &pov, const StageTimes *stages)
{
    Text t;
    say(t.str("Raycasting Performance\n----------------------\n"));
    t.clear();
    say(t.str("Memory: ").num(s.memory_kb).str("k\n"));
    t.clear();
    say(t.str("Frames: ").num(s.frames).nl());
    t.clear();
    say(t.str(" Ticks: ").num(s.ticks).nl());
    i64 fps100 = s.ticks ? (i64)s.frames * 1193182 * 100 / ((i64)s.ticks * 65536) : 0; // 18.2065 Hz
    t.clear();
    say(t.str("Frame rate: ").fixed(fps100, 2, 6).str(" f/s\n"));
    i64 shown100 = s.ticks ? (i64)s.shown * 1193182 * 100 / ((i64)s.ticks * 65536) : 0;
    t.clear();
    say(t.str("Shown: ").fixed(shown100, 2, 6).str(" f/s\n"));
    t.clear();
    t.str("Position: ").num(pov.x >> 16).chr(' ').num(pov.y >> 16).chr(' ');
    say(t.fixed((i64)pov.angle * 100 / DEG, 2).nl());
    t.clear();
    say(t.str("Memory at end: ").num(s.memory_end_kb).str("k\n"));
    t.clear();
    say(t.str("Start-up: ").fixed(s.startup * 50u / 596591u, 2).str(" s\n")); // 100 / 1193182
    t.clear();
    say(t.str(s.vsync ? "Retrace: waited\n" : "Retrace: not waited\n"));
    t.clear();
    if (s.paused) say(t.str("Paused: ").num(s.paused).str(" ticks, not in Ticks\n"));
    if (!stages) return;
    u32 total = stages->cast + stages->fill + stages->walls + stages->present;
    stage_line("   Cast:", stages->cast, total, s.frames);
    stage_line("   Fill:", stages->fill, total, s.frames);
    stage_line("  Walls:", stages->walls, total, s.frames);
    stage_line("Present:", stages->present, total, s.frames);
}
