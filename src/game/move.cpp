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

// Moves along `angle` by one step, sliding along the wall in the way as the
// seed's EventLoop does: an X wall drops the x component if the y direction
// is free, a Y wall drops the y component if the x direction is free.  The
// map's open edge is a wall too: a component that would leave the map is
// dropped and the other kept.
static void step(Pov *p, i32 angle, const WallMaps *w, const u8 *cells, const TrigTables AUX *t)
{
    i32 x = p->x >> 16, y = p->y >> 16;
    fix16_16 dx = (fix16_16)(((i64)t->cosine[angle] * MOVE_PER_TICK) >> 14); // 2.30 -> 16.16
    fix16_16 dy = (fix16_16)(((i64)t->sine[angle] * MOVE_PER_TICK) >> 14);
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

static void move_once(Pov *p, u8 input, const WallMaps *w, const u8 *cells, const TrigTables AUX *t)
{
    if (input & IN_LEFT) p->angle = wrap(p->angle - TURN_PER_TICK);
    if (input & IN_RIGHT) p->angle = wrap(p->angle + TURN_PER_TICK);
    for (const Walk &k : WALKS)
        if (input & k.key) step(p, wrap(p->angle + k.turn), w, cells, t);
}

void move_tick(Pov *p, u8 input, const WallMaps *w, const u8 *cells, const TrigTables AUX *t)
{
    move_once(p, input, w, cells, t);
    if (input & IN_RUN) move_once(p, input, w, cells, t); // two steps, each tested against the walls
}

void turn_by(Pov *p, i32 by)
{
    i32 a = (p->angle + by) % ANGLES;
    p->angle = a < 0 ? a + ANGLES : a;
}
