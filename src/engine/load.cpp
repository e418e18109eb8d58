// load.cpp -- engine.h's functions off the frame's and the start-up's path:
// the batch outputs (/SHOT, /VIEW), /P:fine's tables and the exit, built for
// size (cmake/dos.cmake COLD).
#include "engine/engine.h"
#include "base/pcx.h"
#include "base/reader.h"
#include "platform.h"
#include "variants/variants.h"

void engine_free(Engine *e)
{
    plat::far_free(&e->frame);
    plat::far_free(&e->textures);
    plat::far_free(&e->trig);
    plat::far_free(&e->fine);
}

bool engine_precision(Engine *e, Precision p, Text *err)
{
    e->precision = p;
    if (p != Precision::FINE) return true;
    if (!plat::far_alloc(sizeof(FineTables), &e->fine)) {
        err->str("RAYCASTR: memory: not enough free memory for the /P:fine tables");
        return false;
    }
    plat::bind_aux(e->fine);
    build_fine(aux_ptr<FineTables>(e->fine));
    return true;
}

const char *save_screen_pcx(Engine *e, const char *name)
{
    PcxWriter pcx;
    const char *why = pcx.create(name, SCREEN_W, SCREEN_H);
    if (why) return why;
    Far video = plat::video_mem();
    plat::bind_aux(video);
    const u8 AUX *v = aux_ptr<u8>(video);
    u8 row[SCREEN_W];
    for (int y = 0; y < SCREEN_H; ++y) {
        for (int x = 0; x < SCREEN_W; ++x) row[x] = v[y * SCREEN_W + x];
        pcx.row(row);
    }
    return pcx.finish(e->palette);
}

static void degrees(Text &t, i32 angle) { t.fixed((i64)angle * 100 / DEG, 2); }

const char *write_view_text(const Engine *e, const char *name)
{
    Writer w;
    if (w.create(name) < 0) return w.error_text();
    Text t;
    auto put = [&w](const Text &line) {
        for (usize i = 0; i < line.size(); ++i) w.put((u8)line.c_str()[i]);
    };
    t.str("# pov ").num(e->pov.x >> 16).chr(' ').num(e->pov.y >> 16).chr(' ');
    degrees(t, e->pov.angle);
    put(t.nl());
    for (int i = 0; i < VIEW_W; ++i) {
        const Slice &c = e->view.slice[i];
        t.clear();
        t.num(i).chr(' ');
        degrees(t, c.angle);
        t.chr(' ').num(c.style).chr(' ').num(c.texcol).chr(' ').num(c.distance);
        put(t.nl());
    }
    return w.close() ? nullptr : w.error_text();
}
