// keys.h -- key indices of the key-state table filled by the int 9 handler.
// Index = scancode & 7Fh, plus 80h when the code came after an E0 prefix,
// so the grey arrows (E0 48h ...) and the keypad arrows (48h ...) differ.
// Pause has no make code of its own (E1 1D 45 E1 9D C5): the handler marks
// it pressed under PAUSE, E0 45, a code no key sends.
#pragma once
#include "types.h"

namespace key {
// kb_state and kb_hit have an entry per index; a scan code's release bit
// and the prefix bytes.
constexpr int CODES = 256;
constexpr u8 RELEASE = 0x80, PREFIX_E0 = 0xE0, PREFIX_E1 = 0xE1;
constexpr u8 ESC = 0x01, MINUS = 0x0C, PLUS = 0x0D, TAB = 0x0F, CTRL = 0x1D, LSHIFT = 0x2A, COMMA = 0x33, PERIOD = 0x34,
             RSHIFT = 0x36, ALT = 0x38, KP_MINUS = 0x4A, KP_PLUS = 0x4E, F12 = 0x58, UP = 0x48, LEFT = 0x4B,
             RIGHT = 0x4D, DOWN = 0x50, E0 = 0x80, PAUSE = 0xC5, C = 0x2E, CAPS = 0x3A, NUM = 0x45, SCROLL = 0x46,
             INSERT = 0x52;
// Break is E0 46, Scroll Lock's code after an E0 prefix, sent while Ctrl is held.
constexpr u8 BREAK = E0 | SCROLL;
} // namespace key
