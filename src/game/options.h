// options.h -- RAYCASTR's command line (DOS style, case-insensitive).
#pragma once

#define RAYCASTR_VERSION "1.0"
#include "base/text.h"
#include "variants/variants.h"

struct Options {
    const char *scene = nullptr; // default: the demo maze
    bool has_pov = false;
    i32 pov_x = 0, pov_y = 0;              // world units
    i32 pov_angle = 0;                     // engine units
    const char *shot = nullptr;            // /SHOT:file.pcx
    const char *view = nullptr;            // /VIEW:file.txt
    const char *map = nullptr;             // /MAP:file.pcx: the overhead map (Tab) of that frame
    i32 frames = -1;                       // /FRAMES:n (-1: until ESC)
    bool help = false;                     // /?
    bool cpp = false;                      // /C: the C++ routines, not the asm ones
    bool selftest = false;                 // /SELFTEST: asm against C++, then exit
    bool bench = false;                    // /BENCH: the fixed path, then the report
    bool vsync = false;                    // /VSYNC: /BENCH waits for the retrace too
    const char *record = nullptr;          // /RECORD:file: input per frame
    const char *play = nullptr;            // /PLAY:file: play a recording back
    i32 dump = 0;                          // /DUMP:n: every n-th frame as Dnnnnn.PCX
    const char *log = nullptr;             // /LOG:file: the POV of every frame
    i32 reserve_kb = 0;                    // /RESERVE:kb: hold DOS memory first (tests)
    Precision precision = Precision::SEED; // /P:name: the GenView variant (variants.h)
};

// Parses argv[1..]; on a bad switch returns false with the message in *err.
bool parse_options(int argc, const char **argv, Options *o, Text *err);

extern const char HELP_TEXT[];
