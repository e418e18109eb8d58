// options.cpp -- see options.h.
#include "game/options.h"
#include "base/config.h"
#include "platform.h"
#include "base/reader.h"
#include "variants/variants.h"

const char HELP_TEXT[] = "RAYCASTR [scene] [switches]  ray casting after Raycastr (DDJ 7/1995), " RAYCASTR_VERSION "\n"
                         "  scene           scene file (default DATA\\DEMO.SCN)\n"
                         "  /POV:x,y,deg    start at (x, y) world units facing deg degrees\n"
                         "  /SHOT:file.pcx  render one frame, save the screen as PCX, exit\n"
                         "  /VIEW:file.txt  write that frame's per-column cast results, exit\n"
                         "  /MAP:file.pcx   save that frame's overhead map (Tab) as PCX, exit\n"
                         "  /FRAMES:n       stop after n frames (as if ESC was pressed)\n"
                         "  /C              draw with the C++ routines, not the 386 assembly ones\n"
                         "  /SELFTEST       compare the assembly routines with the C++ ones, exit\n"
                         "  /BENCH          walk the benchmark path (no keys), report stage times\n"
                         "  /VSYNC          /BENCH races the beam too, as play does\n"
                         "  /RECORD:file    record the keys of every frame\n"
                         "  /PLAY:file      play a recording back (ESC stops it)\n"
                         "  /DUMP:n         with /PLAY or /BENCH: save every n-th frame as Dnnnnnnn.PCX\n"
                         "  /LOG:file       write the position of every frame\n"
                         "  /RESERVE:kb     (tests) hold kb of DOS memory before loading\n"
                         "  /P:name         cast with variant seed (default), fine, dda or float\n"
                         "  /?              this list\n"
                         "Keys: arrows walk and turn, Alt+arrows or , and . strafe, Shift runs, the\n"
                         "mouse turns (with a driver), Tab shows the map and its rays, Pause pauses\n"
                         "(any key goes on; paused time is not in the frame rate), + and - change the\n"
                         "wall height, F12 saves the screen as RAYSHnnn.PCX, ESC quits.\n";

constexpr i32 MAX_DEGREES = 100000; // as a scene's start: keeps deg * 100 * DEG inside i32
constexpr int MAX_ARGS = 30;

static bool pov(const char *s, Options *o)
{
    i32 deg100, whole;
    const char *w;
    if (!parse_int(s, &o->pov_x) || *s++ != ',' || !parse_int(s, &o->pov_y) || *s++ != ',' ||
        !parse_int(w = s, &whole) || whole < -MAX_DEGREES || whole > MAX_DEGREES || !parse_decimal(s, 2, &deg100) || *s)
        return false;
    if (o->pov_x < 0 || o->pov_x >= WORLD || o->pov_y < 0 || o->pov_y >= WORLD) return false;
    i32 a = (deg100 * DEG + (deg100 < 0 ? -50 : 50)) / 100 % ANGLES; // nearest 1/4 degree
    o->pov_angle = a < 0 ? a + ANGLES : a;
    o->has_pov = true;
    return true;
}

static bool file_arg(const char *s, const char **out)
{
    if (!*s || *out) return false; // a second /SHOT: etc. is refused too
    *out = s;
    return true;
}

static bool count(const char *s, i32 *out, i32 min) { return parse_int(s, out) && !*s && *out >= min; }

static bool option(const char *a, Options *o)
{
    if (equal_nocase(a, "/?")) return o->help = true;
    if (equal_nocase(a, "/C")) return o->cpp = true;
    if (equal_nocase(a, "/SELFTEST")) return o->selftest = true;
    if (starts_nocase(a, "/POV:")) return pov(a + 5, o);
    if (starts_nocase(a, "/SHOT:")) return file_arg(a + 6, &o->shot);
    if (starts_nocase(a, "/VIEW:")) return file_arg(a + 6, &o->view);
    if (starts_nocase(a, "/MAP:")) return file_arg(a + 5, &o->map);
    if (equal_nocase(a, "/BENCH")) return o->bench = true;
    if (equal_nocase(a, "/VSYNC")) return o->vsync = true;
    if (starts_nocase(a, "/RECORD:")) return file_arg(a + 8, &o->record);
    if (starts_nocase(a, "/PLAY:")) return file_arg(a + 6, &o->play);
    if (starts_nocase(a, "/LOG:")) return file_arg(a + 5, &o->log);
    if (starts_nocase(a, "/FRAMES:")) return count(a + 8, &o->frames, 0);
    if (starts_nocase(a, "/DUMP:")) return count(a + 6, &o->dump, 1);
    if (starts_nocase(a, "/RESERVE:")) return count(a + 9, &o->reserve_kb, 1);
    if (starts_nocase(a, "/P:")) {
        Precision p;
        if (!precision_by_name(a + 3, &p)) return false;
        o->precision = p;
        return true;
    }
    return false;
}

static bool known(const char *a)
{
    static const char *const names[] = {
        "/POV:", "/SHOT:", "/VIEW:", "/MAP:", "/FRAMES:", "/RECORD:", "/PLAY:", "/DUMP:", "/LOG:", "/RESERVE:", "/P:"};
    for (const char *n : names)
        if (starts_nocase(a, n)) return true;
    return false;
}

// Off DOS, a "/..." argument that is no switch but names a file that
// opens is the scene as an absolute path (raycastr-host /work/data/DEMO.SCN);
// on DOS "/" starts a switch, always.
static bool is_file(const char *a)
{
#if defined(RC_DOS)
    (void)a;
    return false;
#else
    i32 h = plat::file_open(a);
    if (h < 0) return false;
    plat::file_close(h);
    return true;
#endif
}

// The first pair of switches given together that cannot be: a batch mode
// (/SHOT, /MAP, /VIEW, /SELFTEST) renders no walk, so a walk's switches are no use.
static bool conflict(const Options &o, Text *err)
{
    const char *one = nullptr, *two = nullptr;
    if (o.selftest && (o.shot || o.map || o.view)) {
        one = "/SELFTEST";
        two = o.shot ? "/SHOT" : o.map ? "/MAP" : "/VIEW";
    } else if (o.selftest || o.shot || o.map || o.view) {
        one = o.selftest ? "/SELFTEST" : o.shot ? "/SHOT" : o.map ? "/MAP" : "/VIEW";
        two = o.play        ? "/PLAY"
            : o.record      ? "/RECORD"
            : o.bench       ? "/BENCH"
            : o.frames >= 0 ? "/FRAMES"
            : o.dump        ? "/DUMP"
            : o.log         ? "/LOG"
                            : nullptr;
    }
    if (!two) return false;
    err->str("RAYCASTR: ").str(one).str(" and ").str(two).str(" exclude each other");
    return true;
}

bool parse_options(int argc, const char **argv, Options *o, Text *err)
{
    if (argc - 1 > MAX_ARGS) {
        err->str("RAYCASTR: more than ").num(MAX_ARGS).str(" arguments");
        return false;
    }
    bool switches = true; // until "--"
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (switches && a[0] == '-' && a[1] == '-' && !a[2]) {
            switches = false;
            continue;
        }
        bool is_switch = switches && a[0] == '/';
        bool ok = is_switch ? option(a, o) : (!o->scene && file_arg(a, &o->scene));
        if (!ok && is_switch && !o->scene && !known(a) && is_file(a)) ok = file_arg(a, &o->scene);
        if (!ok) {
            const char *what = !is_switch ? "unexpected argument" : known(a) ? "bad value in" : "unknown switch";
            err->str("RAYCASTR: ").str(what).str(" '").str(a).str("' (RAYCASTR /? lists the switches)");
            return false;
        }
    }
    // A DOS device as any file: reading CON waits for the console, writing
    // a PCX to CON or PRN sprays it over the screen or the printer.  A
    // wildcard would create a file literally named *.PCX.
    const char *const files[] = {o->scene, o->shot, o->map, o->view, o->record, o->play, o->log};
    for (const char *f : files)
        if (i32 bad = f ? file_name_error(f) : 0) {
            err->str("RAYCASTR: ").str(f).str(": ").str(file_error_text(bad));
            return false;
        }
    if (o->help) return true;
    if (o->dump && !o->play && !o->bench) {
        err->str("RAYCASTR: /DUMP needs /PLAY or /BENCH");
        return false;
    }
    if ((o->play != nullptr) + o->bench + (o->record != nullptr) > 1) {
        err->str("RAYCASTR: /PLAY, /BENCH and /RECORD exclude each other");
        return false;
    }
    return !conflict(*o, err);
}
