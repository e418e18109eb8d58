// fast_routines.cpp (host) -- the host build has no assembly: its "fast"
// set is the C++ one.
#include "render/routines.h"
#include "render/draw.h"
#include "render/present.h"

const Routines FAST_ROUTINES = {
    gen_view,           view_fine, view_dda,     view_float,
    fill_floor_ceiling, blit,      present_plan, present_view, {walls_textured, walls_textured_lit, walls_flat, walls_flat_lit}};
