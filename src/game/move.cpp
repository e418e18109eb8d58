// move.cpp -- see move.h.
#include "game/move.h"

static i32 wrap(i32 a) { return a < 0 ? a + ANGLES : (a >= ANGLES ? a - ANGLES : a); }

WallHit hit_test(const WallMaps *w, const TrigTables AUX *t, i32 x, i32 y, i32 angle)
{
    // At 45-degree angles both rays meet grid corners at equal lengths and
    // the tie can report the wrong wall kind: nudge one step, as the seed.
    if (angle % ANGLE_90 == ANGLE_90 / 2) angle = wrap(angle + 1);
    RayHit h = cast_ray(w, t, x, y, angle);
    if (!h.style || corrected_distance(t, h.length, VIEW_W / 2) > CHECK_DIST) return NO_WALL;
    return h.x_wall ? X_WALL : Y_WALL;
}

// Moves along `angle` by `dt` (a tick at most), sliding along the wall in the way as the
// seed's EventLoop does: an X wall drops the x component if the y direction
// is free, a Y wall drops the y component if the x direction is free.  The
// map's open edge is a wall too: a component that would leave the map is
// dropped and the other kept.
static void step(Pov *p, i32 angle, ticks24_8 dt, const WallMaps *w, const u8 *cells, const TrigTables AUX *t)
{
    i32 x = p->x >> 16, y = p->y >> 16;
    i32 run = MOVE_PER_TICK * (i32)dt;                             // world units in 24.8
    fix16_16 dx = (fix16_16)(((i64)t->cosine[angle] * run) >> 22); // 2.30 * 24.8 -> 16.16
    fix16_16 dy = (fix16_16)(((i64)t->sine[angle] * run) >> 22);
    WallHit hit = hit_test(w, t, x, y, angle);
    if (hit == X_WALL) { // slide along y?
        dx = 0;
        hit = hit_test(w, t, x, y, angle < ANGLE_180 ? ANGLE_90 : ANGLE_270);
    }
    if (hit == Y_WALL) { // slide along x?
        dy = 0;
        hit = hit_test(w, t, x, y, (angle > ANGLE_270 || angle < ANGLE_90) ? 0 : ANGLE_180);
    }
    if (hit != NO_WALL) return;
    fix16_16 nx = p->x + dx, ny = p->y + dy;
    if ((u32)(nx >> 16) >= (u32)WORLD) nx = p->x; // slide along the edge
    if ((u32)(ny >> 16) >= (u32)WORLD) ny = p->y;
    if (cell_at(cells, nx >> 16, ny >> 16)) return; // never into a wall
    p->x = nx;
    p->y = ny;
}

// Each walking key and its direction from the view's angle.
struct Walk {
    u8 key;
    i16 turn;
};
constexpr Walk WALKS[] = {{IN_UP, 0}, {IN_DOWN, ANGLE_180}, {IN_STRAFE_L, ANGLE_270}, {IN_STRAFE_R, ANGLE_90}};

// The whole engine units turned from `at` to at + dt: they depend on the
// time's fraction of a tick only.
static i32 turned(ticks24_8 at, ticks24_8 dt)
{
    ticks24_8 f = at % TICK;
    return (i32)((TURN_PER_TICK * (f + dt)) / TICK - (TURN_PER_TICK * f) / TICK);
}

static void move_once(Pov *p, u8 input, ticks24_8 at, ticks24_8 dt, const WallMaps *w, const u8 *cells,
                      const TrigTables AUX *t)
{
    i32 turn = turned(at, dt);
    p->angle = wrap(p->angle + (input & IN_RIGHT ? turn : 0) - (input & IN_LEFT ? turn : 0));
    for (const Walk &k : WALKS)
        if (input & k.key) step(p, wrap(p->angle + k.turn), dt, w, cells, t);
}

void move_for(Pov *p, u8 input, ticks24_8 at, ticks24_8 dt, const WallMaps *w, const u8 *cells, const TrigTables AUX *t)
{
    while (dt) {
        ticks24_8 d = dt < TICK ? dt : TICK;
        move_once(p, input, at, d, w, cells, t);
        if (input & IN_RUN) move_once(p, input, at, d, w, cells, t); // two steps, each tested against the walls
        at += d;
        dt -= d;
    }
}

void turn_by(Pov *p, i32 by)
{
    i32 a = (p->angle + by) % ANGLES;
    p->angle = a < 0 ? a + ANGLES : a;
}
