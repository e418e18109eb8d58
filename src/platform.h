// platform.h -- the one seam between the portable core and the machine.
//
// Everything that needs DOS, the BIOS, an interrupt vector or a port goes
// through these functions.  src/dos/platform.cpp implements them for
// RAYCASTR.EXE (int 21h, int 10h, the NASM interrupt handlers), and
// src/host/platform.cpp for the native build (stdio, malloc, no keyboard).
#pragma once
#include "seg.h"
#include "types.h"

namespace plat {

// ---- console -------------------------------------------------------------
void con_write(const char *s, usize n);

// ---- files: handles >= 0, errors are negative DOS error codes -------------
enum : i32 {
    ERR_NOT_FOUND = -2,
    ERR_PATH = -3,
    ERR_DENIED = -5,
    ERR_WRITE_PROTECT = -19,
    ERR_NOT_READY = -21,
    ERR_WRITE = -29,
    ERR_IO = -31,
    ERR_FULL = -39,
    ERR_EXISTS = -80,
    ERR_CRITICAL = -83, // failed by the int 24h handler: no disk, write-protected ...
    ERR_DEVICE = -200,  // a character device (CON, NUL ...), not a file
    ERR_IS_DIR = -201,
    ERR_WILDCARD = -202,  // '*' or '?' in a name
    ERR_DOTS = -203,      // DOS: more than one '.' in a name
    ERR_END_DOT = -204,   // DOS: a name ending in '.'
    ERR_LONG_NAME = -205, // longer than MAX_NAME
    ERR_CLOSE = -206,     // the close of a file written failed
    ERR_NO_TEMP = -207,   // RCTMP00.$$$ .. RCTMP99.$$$ all exist
    ERR_DIR_FULL = -208,  // a new file cannot be made in the directory
    ERR_READ_ONLY = -209, // the target has the read-only attribute
    ERR_RENAME = -210,    // the rename of the new file into place failed
    ERR_OLD_LEFT = -211,  // the new file is in place, the old one could not be deleted
};
enum : int { KIND_NONE, KIND_FILE, KIND_DIR, KIND_DEVICE, KIND_READ_ONLY };
i32 file_open(const char *name);                   // read only; a device or directory is refused
i32 file_create(const char *name);                 // truncate or create
i32 file_create_new(const char *name);             // create; ERR_EXISTS if it exists, ERR_DIR_FULL
i32 file_read(i32 h, void *buf, u16 n);            // bytes read (0 = end)
i32 file_write(i32 h, const void *buf, u16 n);     // bytes written (fewer: disk full), or an error
i32 file_close(i32 h);                             // 0, or the error that the close reported
i32 file_delete(const char *name);                 // 0 or an error
i32 file_rename(const char *from, const char *to); // 0 or an error; `to` must not exist
int file_kind(const char *name);                   // KIND_* (KIND_READ_ONLY: a file not to be replaced)
bool devices_writable();                           // host: /dev/full etc. may be written directly
bool short_names();                                // DOS: one '.' at most in a name, not at its end

// ---- memory outside DGROUP ------------------------------------------------
bool far_alloc(u32 bytes, Far *out); // bytes <= 65536
void far_free(Far *f);               // idempotent
u32 free_kb();                       // largest free block, KB

// ---- video ----------------------------------------------------------------
bool video_open();               // false: no VGA
void video_close();              // previous mode back
Far video_mem();                 // the 320x200 mode 13h page
void set_palette(const u8 *rgb); // 256 x RGB, 6 bits each
void bind_aux(Far f);            // FS = f.seg (DOS)
void bind_frame(Far f);          // GS = f.seg (DOS)
void wait_retrace();             // until a vertical retrace begins (port 3DAh)
bool in_retrace();               // a vertical retrace now (port 3DAh)

// ---- input and time -------------------------------------------------------
void input_open(); // int 9, int 1Bh, int 23h
void input_close();
bool key_down(u8 key);  // held now (keys.h)
bool key_hit(u8 key);   // pressed since last asked
bool break_requested(); // Ctrl-Break or Ctrl-C seen
void timer_open();      // int 8 tick counter
void timer_close();
u32 ticks(); // 18.2 Hz since timer_open
// The mouse through its driver (int 33h); no vector is hooked.
bool mouse_open();  // a driver answered the reset; false: none (host: none)
i32 mouse_motion(); // horizontal mickeys since the last call, right > 0; 0 without a driver
u32 clock();        // 1193182 Hz (PIT) since timer_open: stage timing, play's movement

// ---- the machine ------------------------------------------------------------
bool has_fpu(); // a 387 (or 287) answers FNINIT/FNSTSW
// x87 precision control to 53 bits (double) and rounding to nearest, so that
// every x87 + - * / rounds as the host's SSE2 double does (the float
// variant); returns the control word fpu_restore gives back.  Host: no-op.
u16 fpu_double();
void fpu_restore(u16 control);

// ---- leaving ----------------------------------------------------------------
void begin();                                     // first thing: note the machine state to give back
void end();                                       // last thing before a normal exit
[[noreturn]] void die(const char *msg, int code); // every service closed, text mode, message

} // namespace plat
