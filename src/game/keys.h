// keys.h -- key indices of the key-state table filled by the int 9 handler.
// Index = scancode & 7Fh, plus 80h when the code came after an E0 prefix,
// so the grey arrows (E0 48h ...) and the keypad arrows (48h ...) differ.
#pragma once
#include "types.h"

namespace key {
constexpr u8 ESC = 0x01, MINUS = 0x0C, PLUS = 0x0D, CTRL = 0x1D, KP_MINUS = 0x4A, KP_PLUS = 0x4E, F12 = 0x58, UP = 0x48,
             LEFT = 0x4B, RIGHT = 0x4D, DOWN = 0x50, E0 = 0x80;
} // namespace key
