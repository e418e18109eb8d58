// seg.h -- the two far address spaces the core draws through.
//
// In the DOS build, data too big for DGROUP lives in DOS-allocated segments.
// The core reaches them through two named address spaces:
//   FRAME (GS): always the frame segment -- ScreenBuffer and face frames.
//   AUX   (FS): bound per stage -- trig tables (cast), textures (draw),
//               video memory A000h (present).
// A pointer in these spaces is a 16-bit offset inside its segment; the
// platform seam binds the segment register before a stage runs.  On the host
// both spaces are ordinary memory and the qualifiers vanish.
#pragma once
#include "types.h"

#if defined(RC_DOS)
#define AUX __seg_fs
#define FRAME __seg_gs
#else
#define AUX
#define FRAME
#endif

// A far block: `seg` is the DOS paragraph (0 on the host); `base` is the
// address of its first byte in its space (offset 0 in DOS, a heap pointer on
// the host).  Core code only ever forms `base + offset`.
struct Far {
    u16 seg;
    uptr base;
};

template <class T>
inline T AUX *aux_ptr(Far f)
{
    return (T AUX *)f.base;
}
template <class T>
inline T FRAME *frame_ptr(Far f)
{
    return (T FRAME *)f.base;
}

// FAR_CODE puts a function in the far code segment (RAYCASTR.EXE's
// .variants, src/dos/raycastr.ld), where calls among such functions are
// near and nothing outside it may be called; on the host it does nothing.
#if defined(RC_DOS)
#define FAR_CODE __attribute__((section(".variants")))
#else
#define FAR_CODE
#endif
