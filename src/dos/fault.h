// fault.h -- which interrupts on the CPU exception vectors are faults: the
// decision asm/start.asm's dispatch asks for, a pure function so that the
// host unit tests (tests/unit/test_fault.cpp) can try every case, the ones
// neither emulator raises included.
#pragma once
#include "types.h"

// The CPU exception vectors asm/start.asm takes (tools/layout gives them to
// it).  0Ch and 0Dh are also IRQ 4 and 5: IRQ n is vector IRQ_VECTOR + n.
constexpr u8 VEC_DIVIDE = 0x00, VEC_STEP = 0x01, VEC_BREAKPOINT = 0x03, VEC_BOUND = 0x05, VEC_OPCODE = 0x06,
             VEC_NO_FPU = 0x07, VEC_STACK = 0x0C, VEC_SEGMENT = 0x0D, IRQ_VECTOR = 0x08;

// The bytes at the interrupted CS:IP that dispatch copies for fault_action.
constexpr int FAULT_CODE_LEN = 16;
// The stack fault_action runs on (asm/start.asm's dispatch_stack).
constexpr int FAULT_STACK_BYTES = 512;

// True when interrupt `vector` is a CPU fault to end the program with;
// false when it is the other user of the vector (the BIOS Print Screen on
// int 5, IRQ 4 or 5 on int 0Ch / 0Dh), to be chained to the old handler.
// in_service: the master PIC's in-service register; code: the first
// FAULT_CODE_LEN bytes at the CS:IP the CPU pushed.
extern "C" bool fault_action(u32 vector, u32 in_service, const u8 *code);

// "divide error", "BOUND range exceeded" ..., for the message.
const char *fault_name(u32 vector);
