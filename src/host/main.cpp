// main.cpp (host) -- raycastr-host: the same program as RAYCASTR.EXE built
// natively.  It has no keyboard, screen or timer, so it runs only what ends
// by itself: the batch modes (/SHOT, /MAP, /VIEW, /SELFTEST), /PLAY and /FRAMES:n,
// which make the reference frames the DOS build must equal, and /BENCH with
// /DUMP (the benchmark's frames).  Playing and timing are RAYCASTR.EXE's.
#include <cstdio>
#include "game/game.h"
#include "game/options.h"

int main(int argc, char **argv)
{
    Options o;
    Text err;
    if (parse_options(argc, (const char **)argv, &o, &err) && !o.help) {
        const char *refused = nullptr;
        if (o.bench && !o.dump)
            refused = "raycastr-host: /BENCH times frames only in RAYCASTR.EXE (the host has no timer); "
                      "/BENCH /DUMP:n saves its frames";
        else if (!o.shot && !o.map && !o.view && !o.selftest && !o.play && !o.bench && o.frames < 0)
            refused = "raycastr-host renders frames for the tests and has no keyboard or screen: give /SHOT:, /MAP:, "
                      "/VIEW:, /SELFTEST, /PLAY: or /FRAMES:n (raycastr-host /? lists them); "
                      "to play, run RAYCASTR.EXE in DOSBox (tools/dev.sh run)";
        if (refused) {
            fprintf(stderr, "%s\n", refused);
            return 1;
        }
    }
    return game_main(argc, (const char **)argv, CPP_ROUTINES); // no asm: the C++ set is the fast one
}
