// routines.h (DOS) -- RAYCASTR.EXE's routine set: the 386 assembly one,
// which src/dos/main.cpp hands to game_main.
#pragma once
#include "engine/routines.h"

extern const Routines ASM_ROUTINES; // src/dos/routines.cpp
