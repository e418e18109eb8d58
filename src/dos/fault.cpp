// fault.cpp -- see fault.h.
#include "dos/fault.h"
#include "seg.h"

// RAYCASTR.EXE: fault_action and is_bound in the variants segment, with
// asm/start.asm's dispatch that calls it near; they call nothing outside it.

namespace {
// BOUND (62h /r) after any prefixes: segment overrides, operand and
// address size, LOCK, REP.  A BOUND faults with CS:IP at its first prefix.
FAR_CODE bool is_bound(const u8 *code)
{
    int i = 0;
    while (i < FAULT_CODE_LEN) {
        u8 b = code[i];
        bool prefix = b == 0x26 || b == 0x2E || b == 0x36 || b == 0x3E || b == 0x64 || b == 0x65 || b == 0x66 ||
            b == 0x67 || b == 0xF0 || b == 0xF2 || b == 0xF3;
        if (!prefix) return b == 0x62;
        ++i;
    }
    return false;
}
} // namespace

// Int 0Ch and 0Dh are IRQ 4 and IRQ 5 too: a hardware interrupt is in
// service at the master PIC when its handler runs, a fault is not.  Int 5
// is also Print Screen, raised by an INT 5 (the BIOS keyboard handler's),
// whose CS:IP is the instruction after it, never a BOUND.
extern "C" FAR_CODE bool fault_action(u32 vector, u32 in_service, const u8 *code)
{
    switch (vector) {
    case VEC_BOUND: return is_bound(code);
    case VEC_STACK: return !(in_service & 1u << (VEC_STACK - IRQ_VECTOR));
    case VEC_SEGMENT: return !(in_service & 1u << (VEC_SEGMENT - IRQ_VECTOR));
    default: return true; // 0, 1, 3, 6, 7: nothing else uses them
    }
}

const char *fault_name(u32 vector)
{
    switch (vector) {
    case VEC_DIVIDE: return "divide error";
    case VEC_STEP: return "single-step trap (int 1)";
    case VEC_BREAKPOINT: return "breakpoint (int 3)";
    case VEC_BOUND: return "BOUND range exceeded";
    case VEC_OPCODE: return "invalid opcode";
    case VEC_NO_FPU: return "coprocessor not available (int 7)";
    case VEC_STACK: return "stack fault (int 0Ch)";
    case VEC_SEGMENT: return "segment overrun (int 0Dh)";
    default: return "exception";
    }
}
