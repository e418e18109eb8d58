// arith.h -- the integer arithmetic the seed, fine and dda variants share
// (variants.cpp, fine.cpp, dda.cpp): wide products and quotients that one
// 386 instruction gives in RAYCASTR.EXE.
#pragma once
#include "base/checked.h"
#include "render/cast.h"

constexpr i32 NOTHING = 0x7FFFFFFF;

inline i32 abs32(i32 v) { return v < 0 ? -v : v; }

// n / d and n % d for a quotient below 2^32: one 386 DIV in RAYCASTR.EXE (a
// u64 division would be a software long division, ~20 times slower).
struct DivMod {
    u32 q, r;
};
inline DivMod divmod_64_32(u64 n, u32 d)
{
#if defined(RC_DOS)
    u32 q, r;
    __asm__("divl %4" : "=a"(q), "=d"(r) : "a"((u32)n), "d"((u32)(n >> 32)), "rm"(d));
    return DivMod{q, r};
#else
    return DivMod{fitsu32(n / d), (u32)(n % d)};
#endif
}
inline u32 div_64_32(u64 n, u32 d) { return divmod_64_32(n, d).q; }

// Rounded perpendicular distance in units: length (16.16) x cos (2.30).
inline i32 perp_units(u32 length, fix2_30 cosine)
{
    i64 perp = (i64)length * cosine;
    return fits32((perp + DISTANCE_HALF) >> DISTANCE_SHIFT);
}
