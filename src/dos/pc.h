// pc.h -- the PC's numbers that the DOS C++ (platform.cpp) and the asm both
// use: DOS services and the interrupt vectors RAYCASTR takes.  tools/layout
// gives them to asm/*.asm in layout.inc; the numbers only the asm uses are
// asm/pc.inc's (docs/asm.md).
#pragma once
#include "types.h"

// int 21h services (AH)
constexpr u8 DOS_SET_VECTOR = 0x25, DOS_GET_VECTOR = 0x35;
// interrupt vectors: the BIOS's Ctrl-Break, DOS's Ctrl-C and critical error
constexpr u8 VEC_CTRL_BREAK = 0x1B, VEC_CTRL_C = 0x23, VEC_CRITICAL = 0x24;
// asm_crit_code before any int 24h (asm/start.asm), and after it is read
constexpr u8 CRIT_NONE = 0xFF;
