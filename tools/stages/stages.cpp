// stages -- renders one POV stage by stage for docs/pipeline.md:
//   <out>/map.pcx     the scene from above (4 px a cell) with the 240 rays
//   <out>/fill.pcx    ScreenBuffer after the floor/ceiling fill only
//   <out>/walls.pcx   ScreenBuffer after DrawFrame
//   <out>/screen.pcx  the 320x200 screen after present
// usage: stages SCENE X Y DEG OUTDIR   (run from the source tree)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>
#include "render/draw.h"
#include "engine/engine.h"
#include "base/pcx.h"
#include "render/present.h"

static void write_pcx(const std::string &name, const u8 *pixels, int w, int h, const u8 *palette)
{
    PcxWriter pcx;
    const char *why = pcx.create(name.c_str(), (u16)w, (u16)h);
    for (int y = 0; !why && y < h; ++y) pcx.row(pixels + y * w);
    if (!why) why = pcx.finish(palette);
    if (why) {
        fprintf(stderr, "%s: %s\n", name.c_str(), why);
        exit(1);
    }
}

// Style s drawn as the middle shade of ramp s (docs/textures.md), rays white.
static std::vector<u8> overhead(const Engine &e)
{
    const int S = 4;
    std::vector<u8> img(256 * 256);
    for (int i = 0; i < 64 * 64; ++i)
        for (int p = 0; p < S * S; ++p) {
            u8 c = e.scene.cells[i];
            img[((i / 64) * S + p / S) * 256 + (i % 64) * S + p % S] = c ? (u8)(16 + 16 * ((c - 1) % 15) + 10) : 0;
        }
    double x0 = (e.pov.x >> 16) / 16.0, y0 = (e.pov.y >> 16) / 16.0;
    for (int i = 0; i < VIEW_W; i += 3) {
        const Slice &c = e.view.slice[i];
        double rel = (i - VIEW_W / 2) * M_PI / 720, a = c.angle * M_PI / 720;
        double len = c.distance / std::cos(rel) / 16.0;
        for (double t = 0; t < len; t += 0.5) {
            int x = (int)(x0 + t * std::cos(a)), y = (int)(y0 + t * std::sin(a));
            if (x >= 0 && x < 256 && y >= 0 && y < 256) img[y * 256 + x] = 4;
        }
    }
    return img;
}

int main(int argc, char **argv)
{
    if (argc != 6) {
        fprintf(stderr, "usage: stages SCENE X Y DEG OUTDIR\n");
        return 2;
    }
    static Engine e;
    Text err;
    if (engine_load(&e, argv[1], &err) != EXIT_OK) {
        fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    e.pov = Pov{atoi(argv[2]) << 16, atoi(argv[3]) << 16, (i32)std::lround(atof(argv[4]) * DEG) % ANGLES};
    if (cell_at(e.scene.cells, e.pov.x >> 16, e.pov.y >> 16)) {
        fprintf(stderr, "POV inside a wall\n");
        return 1;
    }
    std::string out = argv[5];
    u8 *screen = (u8 *)e.frame.base;
    render_frame(&e); // cast + draw
    write_pcx(out + "/map.pcx", overhead(e).data(), 256, 256, e.palette);
    write_pcx(out + "/walls.pcx", screen, VIEW_W, VIEW_H, e.palette);
    for (u32 i = 0; i < SCREEN_BYTES; ++i) screen[i] = 3; // panel grey: "not drawn"
    forget_fill(&e);                                      // a first frame: every column
    fill_floor_ceiling(screen, &e.view, e.heights.height, e.fill_rows, e.scene.ceiling_color, e.scene.floor_color);
    write_pcx(out + "/fill.pcx", screen, VIEW_W, VIEW_H, e.palette);
    render_frame(&e);
    present_screen(&e);
    const char *why = save_screen_pcx(&e, (out + "/screen.pcx").c_str());
    if (why) {
        fprintf(stderr, "%s\n", why);
        return 1;
    }
    return 0;
}
