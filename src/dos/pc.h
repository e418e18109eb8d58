// pc.h -- the PC's numbers that the DOS C++ (platform.cpp) and the asm both
// use: DOS services and the interrupt vectors RAYCASTR takes.  tools/layout
// gives them to asm/*.asm in layout.inc; the numbers only the asm uses are
// asm/pc.inc's (docs/asm.md).
#pragma once
#include "types.h"

// int 21h services (AH), and the error a call failed through int 24h gives
constexpr u8 DOS_SET_VECTOR = 0x25, DOS_GET_VECTOR = 0x35, DOS_CREATE = 0x3C, DOS_CLOSE = 0x3E, DOS_CREATE_NEW = 0x5B;
constexpr u16 DOS_ERR_CRITICAL = 83;
// int 10h: the current video mode (AH)
constexpr u8 VIDEO_GET_MODE = 0x0F;
// The BIOS data area at segment 40h: the keyboard's flags and buffer
enum : u16 {
    KB_FLAGS = 0x17,
    KB_FLAGS2 = 0x18,
    KB_HEAD = 0x1A,
    KB_TAIL = 0x1C,
    BREAK_FLAG = 0x71,
    KB_START = 0x80,
    KB_END = 0x82,
    KB_FLAGS3 = 0x96
};
constexpr u16 BIOS_DATA = 0x40;
// The PSP's command tail: its length byte, then its text
constexpr u16 PSP_TAIL_LEN = 0x80, PSP_TAIL = 0x81;
// interrupt vectors: the BIOS's Ctrl-Break, DOS's Ctrl-C and critical error
constexpr u8 VEC_CTRL_BREAK = 0x1B, VEC_CTRL_C = 0x23, VEC_CRITICAL = 0x24;
// asm_crit_code before any int 24h (asm/start.asm), and after it is read
constexpr u8 CRIT_NONE = 0xFF;
