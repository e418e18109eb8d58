// routines.cpp -- see routines.h.
#include "engine/routines.h"
#include "render/draw.h"
#include "render/present.h"

#ifdef RC_NO_EFFECTS
const Routines CPP_ROUTINES = {
    gen_view,     view_fine,          view_dda,
    view_float,   fill_floor_ceiling, blit,
    present_plan, present_view,       {walls_textured, walls_textured, walls_textured, walls_textured}};
#else
const Routines CPP_ROUTINES = {
    gen_view,     view_fine,          view_dda,
    view_float,   fill_floor_ceiling, blit,
    present_plan, present_view,       {walls_textured, walls_textured_lit, walls_flat, walls_flat_lit}};
#endif
