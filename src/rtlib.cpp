// rtlib.cpp -- see rtlib.h.
#include "rtlib.h"

namespace rt {

u64 udivmod64(u64 n, u64 d, u64 *rem)
{
    if ((n >> 32) == 0 && (d >> 32) == 0) {       // the common case: one divide
        if (rem) *rem = (u32)n % (u32)d;
        return (u32)n / (u32)d;
    }
    u64 q = 0, r = 0;                             // restoring long division
    for (int i = 63; i >= 0; --i) {
        r = (r << 1) | ((n >> i) & 1);
        if (r >= d) { r -= d; q |= (u64)1 << i; }
    }
    if (rem) *rem = r;
    return q;
}

static u64 magnitude(i64 v) { return v < 0 ? -(u64)v : (u64)v; }

i64 sdiv64(i64 a, i64 b)
{
    u64 q = udivmod64(magnitude(a), magnitude(b), nullptr);
    return ((a < 0) != (b < 0)) ? -(i64)q : (i64)q;
}

i64 smod64(i64 a, i64 b)
{
    u64 r;
    udivmod64(magnitude(a), magnitude(b), &r);
    return a < 0 ? -(i64)r : (i64)r;
}

// ---- heap: each block is [header word][payload]; header = bytes | used ----
static constexpr u32 USED = 1;

void Heap::init(void *base, u32 bytes)
{
    uptr b = ((uptr)base + 3) & ~(uptr)3;
    bytes -= (u32)(b - (uptr)base);
    begin_ = (u32 *)b;
    end_ = begin_ + bytes / 4;
    *begin_ = (u32)((end_ - begin_) * 4);         // one free block
}

void *Heap::alloc(u32 bytes)
{
    u32 need = ((bytes + 3) & ~3u) + 4;
    for (u32 *h = begin_; h < end_; h += (*h & ~USED) / 4) {
        u32 size = *h & ~USED;
        if (*h & USED) continue;
        // merge the free blocks that follow, then take what is needed
        for (u32 *n = h + size / 4; n < end_ && !(*n & USED); n = h + size / 4)
            size += *n;
        *h = size;
        if (size < need) continue;
        if (size - need >= 8) {                   // split off the rest
            h[need / 4] = size - need;
            size = need;
        }
        *h = size | USED;
        return h + 1;
    }
    return nullptr;
}

void Heap::free(void *p)
{
    if (p) ((u32 *)p)[-1] &= ~USED;
}

u32 Heap::largest_free() const
{
    u32 best = 0, run = 0;
    for (u32 *h = begin_; h < end_; h += (*h & ~USED) / 4) {
        run = (*h & USED) ? 0 : run + *h;
        if (run > best) best = run;
    }
    return best >= 4 ? best - 4 : 0;
}

}  // namespace rt
