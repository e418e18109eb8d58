// engine.h -- one loaded scene with everything needed to render it, and the
// frame pipeline: cast (GenView) -> draw (DrawFrame) -> present.
#pragma once
#include "render/cast.h"
#include "render/effects.h"
#include "render/overhead.h"
#include "render/present.h"
#include "base/exitcode.h"
#include "render/pov.h"
#include "base/scene.h"
#include "base/text.h"
#include "engine/routines.h"
#include "variants/variants.h"

// Time spent in each stage, in plat::clock() units (1193182 Hz; 0 on the host).
struct StageTimes {
    u32 cast, fill, walls, present;
};

enum class Colormap : u8 { NONE, DARKNESS, FOG };

struct Engine {
    Scene scene;
    WallMaps walls;
    HeightTables heights;
    View view;
    Pov pov;
    u8 palette[768];                       // 8-bit RGB as in the PCX files
    Far trig, textures, frame;             // far segments (see seg.h)
    int face = 0;                          // face frame shown, 0..4
    int face_drawn = 0;                    // 1 + the face frame on the screen now, -1 no face (0: screen unknown)
    bool view_known = false;               // the view on the screen is the last ScreenBuffer presented
    u8 strip_rows[PRESENT_STRIPS] = {};    // its tallest slice per strip, rows (present_view)
    i16 fill_rows[VIEW_W] = {};            // each column's slice height in the ScreenBuffer, VIEW_H: not known
                                           // (fill_floor_ceiling; engine_plan and forget_fill set VIEW_H)
    StageTimes times = {};                 // accumulated by render_frame / present_frame
    Precision precision = Precision::SEED; // /P: which GenView (variants.h)
    Far fine = {0, 0};                     // /P:fine's tables (variants.h), else unallocated
    DrawPlan plan = {};                    // the routines for the scene's effects (effects.h), set by engine_load
    WallPaint paint = {};                  // what the plan's wall drawer reads
    u32 room_for = 0;                      // effects engine_load makes room for besides the scene's (/SELFTEST: all)
    bool has_light = false;                // the frame segment holds the colormap (LIGHT_OFFSET)
    Colormap cmap = Colormap::NONE;        // what the colormap holds
    bool flat_ready = false;               // paint.flat holds the styles' flat colours (made for the first flat plan)
    bool overhead = false;                 // the overhead map in place of the 3-D view (engine_overhead)
    // The set the stages run (routines.h): the entry's, or CPP_ROUTINES (/C).
    const Routines *routines = &CPP_ROUTINES;
};

// Chooses the plan for an effect set (once per scene; /SELFTEST goes
// through several).  false if it needs the colormap and there is none.
bool engine_plan(Engine *e, u32 effects);

// Loads the scene and its textures and faces, builds the tables.  On error
// returns EXIT_DATA or EXIT_MEMORY with a one-line message naming the file
// in *err.
ExitCode engine_load(Engine *e, const char *scene_path, Text *err);
void engine_free(Engine *e);

// /P: the precision variant's GenView, with the tables it needs (false:
// no memory for them).
bool engine_precision(Engine *e, Precision p, Text *err);

// The overhead map (Tab, /MAP) on or off: render_frame draws it instead of
// the walls while it is on; off, the next frame is drawn and presented whole.
void engine_overhead(Engine *e, bool on);

void render_frame(Engine *e); // GenView + DrawFrame (or the overhead map) into ScreenBuffer
void forget_fill(Engine *e);  // the ScreenBuffer is not known: fill every column, present it whole
void present_frame(Engine *e, Beam *beam = nullptr); // ScreenBuffer + face onto the screen, racing `beam`
void beam_time(Engine *e, Beam *b); // what a present takes (Beam): the screen must be the ScreenBuffer's
void present_screen(Engine *e);     // layout, then present_frame

// Output of the batch switches.
const char *save_screen_pcx(Engine *e, const char *name);       // the 320x200 screen
const char *write_view_text(const Engine *e, const char *name); // /VIEW format; nullptr or why not
