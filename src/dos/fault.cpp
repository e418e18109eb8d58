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
    case 0x05: return is_bound(code);
    case 0x0C: return !(in_service & 0x10);
    case 0x0D: return !(in_service & 0x20);
    default: return true; // 0, 1, 3, 6, 7: nothing else uses them
    }
}

const char *fault_name(u32 vector)
{
    switch (vector) {
    case 0x00: return "divide error";
    case 0x01: return "single-step trap (int 1)";
    case 0x03: return "breakpoint (int 3)";
    case 0x05: return "BOUND range exceeded";
    case 0x06: return "invalid opcode";
    case 0x07: return "coprocessor not available (int 7)";
    case 0x0C: return "stack fault (int 0Ch)";
    case 0x0D: return "segment overrun (int 0Dh)";
    default: return "exception";
    }
}
