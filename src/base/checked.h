// checked.h -- range-checked narrowing for the precision variants.
//
// fits32(v): v (a 64-bit intermediate) as i32.  In RAYCASTR.EXE it is the
// plain truncation; on the host every value outside the i32 range is
// counted in range_violations (the tests require it to stay 0), so the
// hard-case tests prove that no intermediate needs more than 32 bits.
#pragma once
#include "types.h"

#if defined(RC_DOS)
inline i32 fits32(i64 v) { return (i32)v; }
inline u32 fitsu32(u64 v) { return (u32)v; }
#else
inline u32 range_violations = 0; // one counter for every file (C++17 inline)
inline i32 fits32(i64 v)
{
    if (v < -(i64)0x80000000ll || v > (i64)0x7FFFFFFF) ++range_violations;
    return (i32)v;
}
inline u32 fitsu32(u64 v)
{
    if (v > 0xFFFFFFFFull) ++range_violations;
    return (u32)v;
}
#endif
