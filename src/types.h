// types.h -- fixed-width integers and fixed-point formats shared by the DOS
// build (clang++ -m16, ILP32, freestanding) and the host build (LP64).
// Only compiler-builtin macros are used, so no host header is pulled in.
#pragma once

typedef __INT8_TYPE__ i8;
typedef __UINT8_TYPE__ u8;
typedef __INT16_TYPE__ i16;
typedef __UINT16_TYPE__ u16;
typedef __INT32_TYPE__ i32;
typedef __UINT32_TYPE__ u32;
typedef __INT64_TYPE__ i64;
typedef __UINT64_TYPE__ u64;
typedef __SIZE_TYPE__ usize;
typedef __UINTPTR_TYPE__ uptr;

// Fixed-point formats are named by integer.fraction bits.  The value is a
// plain integer; the name documents where the binary point is.
typedef i32 fix16_16; // world positions and steps: 1.0 = 65536
typedef i32 fix2_30;  // |value| <= 1 with 30 fraction bits (sin, cos)
typedef i32 fix12_20; // reciprocal trig up to 2047 with 20 fraction bits

// Their fraction bits, ones and rounding halves (as Doom's tables.h names
// FRACBITS and FRACUNIT), and the shifts from one format to another with
// the half they round with.  tools/layout gives them to the asm.
constexpr int FIX16_BITS = 16, FIX30_BITS = 30, FIX20_BITS = 20;
constexpr fix16_16 FIX16_ONE = (fix16_16)1 << FIX16_BITS;
constexpr fix16_16 FIX16_HALF = FIX16_ONE >> 1;
constexpr int FIX30_TO_16 = FIX30_BITS - FIX16_BITS;          // fix2_30 >> 14: fix16_16
constexpr i32 FIX30_TO_16_HALF = (i32)1 << (FIX30_TO_16 - 1); // its rounding half
constexpr int FIX20_TO_16 = FIX20_BITS - FIX16_BITS;          // fix12_20 >> 4: fix16_16
constexpr i32 FIX20_TO_16_HALF = (i32)1 << (FIX20_TO_16 - 1); // its rounding half
