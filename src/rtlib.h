// rtlib.h -- the parts of the freestanding runtime that are plain C++, so
// the host tests can check them: 64-bit division (what libgcc's __udivdi3
// family does for the DOS build) and the near heap behind operator new.
#pragma once
#include "types.h"

namespace rt {

// n / d and n % d for d != 0, using only 32-bit divides and shifts.
u64 udivmod64(u64 n, u64 d, u64 *rem);
i64 sdiv64(i64 a, i64 b);   // truncates toward zero, like C
i64 smod64(i64 a, i64 b);   // sign follows the dividend, like C

// First-fit heap over one region with coalescing free.  Blocks are 4-byte
// aligned and carry a 4-byte header (size | used bit).
class Heap {
public:
    void init(void *base, u32 bytes);
    void *alloc(u32 bytes);            // nullptr when no block fits
    void free(void *p);                // nullptr is ignored
    u32 largest_free() const;          // biggest allocation that would fit
private:
    u32 *begin_ = nullptr, *end_ = nullptr;
};

}  // namespace rt
