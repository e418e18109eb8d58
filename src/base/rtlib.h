// rtlib.h -- the parts of the freestanding runtime that are plain C++, so
// the host tests can check them: 64-bit division (what libgcc's __udivdi3
// family does for the DOS build).
#pragma once
#include "types.h"

namespace rt {

// n / d and n % d for d != 0, using only 32-bit divides and shifts.
u64 udivmod64(u64 n, u64 d, u64 *rem);
i64 sdiv64(i64 a, i64 b); // truncates toward zero, like C
i64 smod64(i64 a, i64 b); // sign follows the dividend, like C

} // namespace rt
