// game.h -- RAYCASTR's program: command line, set-up, the frame loop, report.
#pragma once
#include "engine/routines.h"

// fast: the platform's routine set, which the program runs unless /C asks
// for CPP_ROUTINES and which /SELFTEST checks against them (routines.h).
int game_main(int argc, const char **argv, const Routines &fast);
