// test_fault.cpp -- fault_action (src/dos/fault.cpp), the decision of
// asm/start.asm's dispatch, on the cases the emulators cannot show: int 0Dh
// and 0Ch as the faults a 386 raises and as IRQ 5 and 4, int 7, and int 5
// as BOUND (with prefixes) and as the BIOS Print Screen.
#include "dos/fault.h"

#include <gtest/gtest.h>

namespace {
struct Code {
    u8 b[FAULT_CODE_LEN] = {};
};

Code bytes(std::initializer_list<u8> l)
{
    Code c;
    int i = 0;
    for (u8 v : l) c.b[i++] = v;
    return c;
}

const u32 NONE = 0, IRQ0 = 0x01, IRQ1 = 0x02, IRQ4 = 0x10, IRQ5 = 0x20;
} // namespace

TEST(FaultAction, BoundIsAFault)
{
    EXPECT_TRUE(fault_action(5, NONE, bytes({0x62, 0x06, 0x00, 0x10}).b));       // bound ax,[1000h]
    EXPECT_TRUE(fault_action(5, NONE, bytes({0x2E, 0x62, 0x06, 0x00, 0x10}).b)); // cs: prefix
    EXPECT_TRUE(fault_action(5, IRQ1, bytes({0x66, 0x67, 0x62, 0x03}).b));       // inside int 9
    EXPECT_TRUE(fault_action(5, NONE, bytes({0xF0, 0x26, 0x66, 0x62, 0x07}).b)); // lock es: o32
}

TEST(FaultAction, PrintScreenIsChained)
{
    // The BIOS int 9 handler's INT 5 returns to the instruction after it.
    EXPECT_FALSE(fault_action(5, IRQ1, bytes({0xFA, 0xB0, 0x20, 0xE6, 0x20}).b)); // cli / mov al,20h ...
    EXPECT_FALSE(fault_action(5, NONE, bytes({0xCD, 0x05}).b));                   // an INT 5 next
    EXPECT_FALSE(fault_action(5, NONE, bytes({0x2E, 0x8B, 0x62}).b));             // 62h as an operand
    Code prefixes;                                                                // prefixes only
    for (u8 &b : prefixes.b) b = 0x2E;
    EXPECT_FALSE(fault_action(5, NONE, prefixes.b));
}

TEST(FaultAction, SegmentOverrunOrIrq5)
{
    EXPECT_TRUE(fault_action(0x0D, NONE, bytes({0x8B, 0x06, 0xFF, 0xFF}).b));  // mov ax,[0FFFFh]
    EXPECT_TRUE(fault_action(0x0D, IRQ0 | IRQ1 | IRQ4, bytes({}).b));          // inside int 8 / 9
    EXPECT_FALSE(fault_action(0x0D, IRQ5, bytes({0x8B, 0x06, 0xFF, 0xFF}).b)); // a sound card's IRQ 5
    EXPECT_FALSE(fault_action(0x0D, IRQ5 | IRQ1, bytes({}).b));
}

TEST(FaultAction, StackFaultOrIrq4)
{
    EXPECT_TRUE(fault_action(0x0C, NONE, bytes({0x8B, 0x46, 0xFF}).b)); // mov ax,[bp-1] at FFFFh
    EXPECT_TRUE(fault_action(0x0C, IRQ5 | IRQ0, bytes({}).b));
    EXPECT_FALSE(fault_action(0x0C, IRQ4, bytes({}).b)); // COM1
}

TEST(FaultAction, OthersAlwaysFault)
{
    for (u32 v : {0u, 1u, 3u, 6u, 7u}) {
        EXPECT_TRUE(fault_action(v, NONE, bytes({0xD9, 0xE8}).b)) << v; // fld1 (int 7 without a 387)
        EXPECT_TRUE(fault_action(v, 0xFF, bytes({}).b)) << v;
    }
}

TEST(FaultAction, Names)
{
    EXPECT_STREQ(fault_name(5), "BOUND range exceeded");
    EXPECT_STREQ(fault_name(7), "coprocessor not available (int 7)");
    EXPECT_STREQ(fault_name(0x0D), "segment overrun (int 0Dh)");
    EXPECT_STREQ(fault_name(0), "divide error");
    EXPECT_STREQ(fault_name(6), "invalid opcode");
}
