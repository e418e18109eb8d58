// routines.cpp -- see routines.h.
#include "render/routines.h"
#include "render/draw.h"
#include "render/present.h"

const Routines CPP_ROUTINES = {
    gen_view,           view_fine, view_dda,     view_float,
    fill_floor_ceiling, blit,      present_view, {walls_textured, walls_textured_lit, walls_flat, walls_flat_lit}};
const Routines *active_routines = &FAST_ROUTINES;
