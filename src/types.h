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
