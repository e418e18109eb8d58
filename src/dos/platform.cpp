// platform.cpp (DOS) -- the seam of src/platform.h on DOS, the BIOS and the
// NASM interrupt handlers in asm/keyboard.asm and asm/timer.asm.
#include "platform.h"
#include "base/exitcode.h"
#include "dos/asm.h"
#include "dos/fault.h"
#include "dos/pc.h"
#include "game/keys.h"

namespace plat {
namespace {

struct Regs {
    u16 ax, bx, cx, dx;
};

// int 21h with DS = DGROUP; returns false when DOS sets the carry flag.
bool dos(Regs &r)
{
    bool cf;
    __asm__ volatile("int $0x21" : "+a"(r.ax), "+b"(r.bx), "+c"(r.cx), "+d"(r.dx), "=@ccc"(cf) : : "memory");
    return !cf;
}

u16 near_off(const void *p) { return (u16)(uptr)p; }

// A failed call's error.  83 ("fail on int 24h") means asm_crit_isr answered
// a critical error with Fail; the error DOS gave it says why (its code + 19
// is the extended error: 0 write-protected, 2 not ready, 0Ah write fault).
i32 failed(u16 ax)
{
    if (ax != DOS_ERR_CRITICAL) return -(i32)ax;
    u8 code = asm_crit_code;
    asm_crit_code = CRIT_NONE;
    return code == 0 || code == 2 || code == 0x0A ? -(i32)(19 + code) : ERR_CRITICAL;
}

bool video_is_open, input_is_open, timer_is_open, mouse_is_open;
u8 saved_mode;

void outb(u16 port, u8 v) { __asm__ volatile("outb %0, %1" : : "a"(v), "Nd"(port)); }
u8 inb(u16 port)
{
    u8 v;
    __asm__ volatile("inb %1, %0" : "=a"(v) : "Nd"(port));
    return v;
}

// The BIOS data area, segment BIOS_DATA (40h).
u16 bios16(u16 off)
{
    u16 v;
    __asm__ volatile("pushw %%es\n\tpushw %2\n\tpopw %%es\n\tmovw %%es:(%1), %0\n\tpopw %%es"
                     : "=r"(v)
                     : "b"(off), "i"(BIOS_DATA)
                     : "memory");
    return v;
}
void set_bios16(u16 off, u16 v)
{
    __asm__ volatile("pushw %%es\n\tpushw %2\n\tpopw %%es\n\tmovw %0, %%es:(%1)\n\tpopw %%es"
                     :
                     : "r"(v), "b"(off), "i"(BIOS_DATA)
                     : "memory");
}
u8 bios8(u16 off) { return (u8)bios16(off); }
void set_bios8(u16 off, u8 v)
{
    __asm__ volatile("pushw %%es\n\tpushw %2\n\tpopw %%es\n\tmovb %0, %%es:(%1)\n\tpopw %%es"
                     :
                     : "q"(v), "b"(off), "i"(BIOS_DATA)
                     : "memory");
}

bool begun;
u8 saved_break_check, saved_break_flag;

// Keys typed while RAYCASTR ran (its int 9 handler keeps them from the BIOS,
// but those typed while it loaded are there) must not reach COMMAND.COM.
void flush_bios_keys()
{
    __asm__ volatile("cli");
    set_bios16(KB_HEAD, bios16(KB_TAIL));
    __asm__ volatile("sti");
}

// A Ctrl-C (ASCII 3) waiting in the BIOS buffer.
bool ctrl_c_typed()
{
    u16 start = bios16(KB_START), end = bios16(KB_END);
    for (u16 p = bios16(KB_HEAD), n = 0; p != bios16(KB_TAIL) && n < 32; ++n) {
        if ((u8)bios16(p) == 3) return true;
        p = (u16)(p + 2);
        if (p >= end) p = start;
    }
    return false;
}

// The BIOS shift and Ctrl/Alt flags as the keys are held now: the int 9
// handler saw the releases the BIOS did not (a Shift held at the start would
// stay "down" for the next program).  Lock states (Caps, Num, Scroll, Insert)
// stay as found.
void sync_bios_shift_flags()
{
    auto held = [](u8 k) { return kb_state[k] != 0; };
    u8 f = (u8)(bios8(KB_FLAGS) & 0xF0);
    if (held(key::RSHIFT)) f |= 0x01;
    if (held(key::LSHIFT)) f |= 0x02;
    if (held(key::CTRL) || held(key::E0 | key::CTRL)) f |= 0x04;
    if (held(key::ALT) || held(key::E0 | key::ALT)) f |= 0x08;
    set_bios8(KB_FLAGS, f);
    u8 f2 = 0;
    if (held(key::CTRL)) f2 |= 0x01;
    if (held(key::ALT)) f2 |= 0x02;
    if (held(key::SCROLL)) f2 |= 0x10;
    if (held(key::NUM)) f2 |= 0x20;
    if (held(key::CAPS)) f2 |= 0x40;
    if (held(key::INSERT) || held(key::E0 | key::INSERT)) f2 |= 0x80;
    set_bios8(KB_FLAGS2, f2);
    u8 f3 = (u8)(bios8(KB_FLAGS3) & 0xF0); // clears the E0 / E1 prefix state
    if (held(key::E0 | key::CTRL)) f3 |= 0x04;
    if (held(key::E0 | key::ALT)) f3 |= 0x08;
    set_bios8(KB_FLAGS3, f3);
}

// DOS's Ctrl-C check (BREAK) on or off; returns the old state.
u8 break_check(u8 on)
{
    u16 ax = 0x3300, dx = 0;
    __asm__ volatile("int $0x21" : "+a"(ax), "+d"(dx) : : "memory", "cc");
    u8 old = (u8)dx;
    ax = 0x3301;
    dx = on;
    __asm__ volatile("int $0x21" : "+a"(ax), "+d"(dx) : : "memory", "cc");
    return old;
}

// ---- int 0, 6, 1Bh, 23h and 24h from the first instruction to the last -------
// asm/keyboard.asm's int 9 handler is hooked only after loading, but DOS and
// the BIOS see a Ctrl-C or Ctrl-Break typed before that (DOSBox-X's int 1Bh
// sets DOS's break flag, which then aborts RAYCASTR at its next int 21h
// with errorlevel 0), and a write-protected or failing disk would ask Abort,
// Retry, Fail.  So begin() points int 1Bh and 23h at asm_break_isr (it sets
// kb_break) and int 24h at asm_crit_isr (it fails the DOS call) until end().
// A CPU fault returns to the faulting instruction through the usual
// handler, which hangs in mode 13h with int 8 and 9 taken (or, int 5, the
// BIOS Print Screen returns to the BOUND): asm_fault_install's handlers
// leave through cpu_fault.
struct Vec {
    u16 off, seg;
};
Vec saved_1b, saved_23, saved_24;

Vec get_vector(u8 n)
{
    u16 ax = (u16)(DOS_GET_VECTOR << 8 | n), bx, seg;
    __asm__ volatile("pushw %%es\n\tint $0x21\n\tmovw %%es, %%cx\n\tpopw %%es"
                     : "+a"(ax), "=b"(bx), "=c"(seg)
                     :
                     : "memory");
    return Vec{bx, seg};
}

void set_vector(u8 n, Vec v)
{
    __asm__ volatile("pushw %%ds\n\tmovw %%cx, %%ds\n\tint $0x21\n\tpopw %%ds"
                     :
                     : "a"((u16)(DOS_SET_VECTOR << 8 | n)), "c"(v.seg), "d"(v.off)
                     : "memory");
}

u16 code_seg()
{
    u16 cs;
    __asm__ volatile("movw %%cs, %0" : "=r"(cs));
    return cs;
}

// What begin() changed, back as found.
void give_back()
{
    flush_bios_keys();
    if (!begun) return;
    // A break DOS noted but has not acted on yet goes to asm_break_isr now, not
    // to COMMAND.COM's int 23h after the vectors are back (which would end
    // RAYCASTR with errorlevel 0): int 21h/0Bh looks for one whatever BREAK is.
    u16 ax = 0x0B00;
    __asm__ volatile("int $0x21" : "+a"(ax) : : "memory", "cc");
    asm_fault_restore();
    set_vector(VEC_CTRL_BREAK, saved_1b);
    set_vector(VEC_CTRL_C, saved_23);
    set_vector(VEC_CRITICAL, saved_24);
    break_check(saved_break_check);
    set_bios8(BREAK_FLAG, (u8)((bios8(BREAK_FLAG) & 0x7F) | saved_break_flag));
    begun = false;
}

} // namespace

// ---- console: stdout handle 1, "\n" becomes CR LF --------------------------
void con_write(const char *s, usize n)
{
    while (n) {
        usize run = 0;
        while (run < n && s[run] != '\n') ++run;
        if (run) file_write(1, s, (u16)run);
        if (run == n) break;
        file_write(1, "\r\n", 2);
        s += run + 1;
        n -= run + 1;
    }
}

// ---- files ----------------------------------------------------------------
// A handle on a character device (IOCTL 4400h, DX bit 7): CON, NUL, or a
// driver's name that is_device_name does not know.
bool is_device(u16 h)
{
    Regs r{0x4400, h, 0, 0};
    return dos(r) && (r.dx & 0x80);
}

i32 file_open(const char *name)
{
    Regs r{0x3D00, 0, 0, near_off(name)};
    if (!dos(r)) return failed(r.ax);
    if (is_device(r.ax)) {
        file_close(r.ax);
        return ERR_DEVICE;
    }
    return r.ax;
}

i32 file_create(const char *name)
{
    Regs r{DOS_CREATE << 8, 0, 0, near_off(name)};
    return dos(r) ? r.ax : failed(r.ax);
}

// Create-new fails "file not found" (DOSBox) or "access denied" (MS-DOS)
// for a name that does not exist in a directory that does only when the
// directory has no free entry; a missing directory is "path not found".
i32 file_create_new(const char *name)
{
    Regs r{DOS_CREATE_NEW << 8, 0, 0, near_off(name)};
    if (dos(r)) return r.ax;
    i32 e = failed(r.ax);
    return e == ERR_NOT_FOUND || e == ERR_DENIED ? ERR_DIR_FULL : e;
}

i32 file_read(i32 h, void *buf, u16 n)
{
    Regs r{0x3F00, (u16)h, n, near_off(buf)};
    return dos(r) ? r.ax : failed(r.ax);
}

i32 file_write(i32 h, const void *buf, u16 n)
{
    Regs r{0x4000, (u16)h, n, near_off(buf)};
    return dos(r) ? r.ax : failed(r.ax);
}

i32 file_close(i32 h)
{
    Regs r{DOS_CLOSE << 8, (u16)h, 0, 0};
    return dos(r) ? 0 : failed(r.ax);
}

i32 file_delete(const char *name)
{
    Regs r{0x4100, 0, 0, near_off(name)};
    return dos(r) ? 0 : failed(r.ax);
}

// int 21h/56h (DS:DX old name, ES:DI new name; ES = DGROUP here too).
i32 file_rename(const char *from, const char *to)
{
    u16 ax = 0x5600;
    bool cf;
    __asm__ volatile("pushw %%es\n\tpushw %%ds\n\tpopw %%es\n\tint $0x21\n\tpopw %%es"
                     : "+a"(ax), "=@ccc"(cf)
                     : "d"(near_off(from)), "D"(near_off(to))
                     : "memory");
    return cf ? failed(ax) : 0;
}

int file_kind(const char *name)
{
    Regs r{0x4300, 0, 0, near_off(name)}; // attributes -> cx
    if (!dos(r)) return KIND_NONE;
    if (r.cx & 0x10) return KIND_DIR;
    u16 attr = r.cx;
    Regs o{0x3D00, 0, 0, near_off(name)};
    if (dos(o)) {
        bool dev = is_device(o.ax);
        file_close(o.ax);
        if (dev) return KIND_DEVICE;
    }
    return attr & 0x01 ? KIND_READ_ONLY : KIND_FILE;
}

bool devices_writable() { return false; }
bool short_names() { return true; }

// ---- memory -----------------------------------------------------------------
bool far_alloc(u32 bytes, Far *out)
{
    Regs r{0x4800, (u16)((bytes + 15) / 16), 0, 0};
    if (bytes > 0x10000 || !dos(r)) return false;
    *out = Far{r.ax, 0};
    return true;
}

void far_free(Far *f)
{
    if (!f->seg) return;
    bool cf;
    u16 ax = 0x4900;
    __asm__ volatile("pushw %%es\n\tmovw %[seg], %%es\n\tint $0x21\n\tpopw %%es"
                     : "+a"(ax), "=@ccc"(cf)
                     : [seg] "r"(f->seg)
                     : "memory");
    f->seg = 0;
}

u32 free_kb()
{
    Regs r{0x4800, 0xFFFF, 0, 0};
    dos(r); // always fails: bx = largest
    return r.bx / 64;
}

// ---- video ------------------------------------------------------------------
bool video_open()
{
    u16 ax = 0x1A00, bx = 0; // read display combination
    __asm__ volatile("pushl %%ebp\n\tint $0x10\n\tpopl %%ebp"
                     : "+a"(ax), "+b"(bx)
                     :
                     : "ecx", "edx", "esi", "edi", "memory", "cc");
    u8 active = (u8)bx;
    if ((u8)ax != 0x1A || (active != 7 && active != 8)) return false;
    ax = VIDEO_GET_MODE << 8; // current mode -> al
    __asm__ volatile("pushl %%ebp\n\tint $0x10\n\tpopl %%ebp"
                     : "+a"(ax)
                     :
                     : "ebx", "ecx", "edx", "esi", "edi", "memory", "cc");
    saved_mode = (u8)ax & 0x7F;
    ax = 0x0013; // mode 13h, 320x200x256
    __asm__ volatile("pushl %%ebp\n\tint $0x10\n\tpopl %%ebp"
                     : "+a"(ax)
                     :
                     : "ebx", "ecx", "edx", "esi", "edi", "memory", "cc");
    video_is_open = true;
    return true;
}

void video_close()
{
    if (!video_is_open) return;
    u16 ax = saved_mode;
    __asm__ volatile("pushl %%ebp\n\tint $0x10\n\tpopl %%ebp"
                     : "+a"(ax)
                     :
                     : "ebx", "ecx", "edx", "esi", "edi", "memory", "cc");
    video_is_open = false;
}

Far video_mem() { return Far{0xA000, 0}; }

void set_palette(const u8 *rgb)
{
    outb(0x3C8, 0);                                    // DAC write index 0 ...
    for (int i = 0; i < 768; ++i) outb(0x3C9, rgb[i]); // ... auto-increments
}

// Input status 1 (3DAh) bit 3 is set while the beam returns to the top.  A
// retrace already under way may be about to end, so wait for its end, then
// for the next one's start: the blit that follows runs ahead of the beam.
constexpr u16 INPUT_STATUS_1 = 0x3DA;
constexpr u8 VRETRACE = 0x08;

void wait_retrace()
{
    while (inb(INPUT_STATUS_1) & VRETRACE) {}
    while (!(inb(INPUT_STATUS_1) & VRETRACE)) {}
}

bool in_retrace() { return inb(INPUT_STATUS_1) & VRETRACE; }

void bind_aux(Far f) { __asm__ volatile("movw %0, %%fs" : : "rm"(f.seg) : "memory"); }
void bind_frame(Far f) { __asm__ volatile("movw %0, %%gs" : : "rm"(f.seg) : "memory"); }

// ---- input and time ---------------------------------------------------------
void input_open()
{
    if (input_is_open) return;
    asm_input_install();
    input_is_open = true;
    flush_bios_keys();
}

void input_close()
{
    if (!input_is_open) return;
    asm_input_restore();
    input_is_open = false;
    sync_bios_shift_flags();
    flush_bios_keys();
}

bool key_down(u8 key) { return kb_state[key] != 0; }

bool key_hit(u8 key)
{
    bool hit = kb_hit[key] != 0;
    kb_hit[key] = 0;
    return hit;
}
// Before int 9 is hooked the BIOS has the keys: Ctrl-Break sets bit 7 of
// 40:71h, Ctrl-C puts ASCII 3 into the buffer.
bool break_requested()
{
    if (kb_break) return true;
    return !input_is_open && ((bios8(BREAK_FLAG) & 0x80) || ctrl_c_typed());
}

// asm_pit_clock at timer_open: the PIT's count then is the time since the
// BIOS's last tick, before the program began (up to 55 ms), not its own.
static u32 clock_base;

void timer_open()
{
    if (timer_is_open) return;
    timer_ticks = 0;
    asm_timer_install();
    clock_base = asm_pit_clock();
    timer_is_open = true;
}

void timer_close()
{
    if (!timer_is_open) return;
    asm_timer_restore();
    timer_is_open = false;
}

u32 ticks() { return timer_ticks; }

namespace {
// int 33h function `ax`; returns ax, *cx the horizontal count.  Drivers keep
// no promise about the other registers: all but DS are taken as clobbered.
u16 mouse_call(u16 ax, u16 *cx)
{
    u16 c;
    __asm__ volatile("pushl %%ebp\n\tint $0x33\n\tpopl %%ebp"
                     : "+a"(ax), "=c"(c)
                     :
                     : "ebx", "edx", "esi", "edi", "memory", "cc");
    *cx = c;
    return ax;
}

// The first byte of the handler a vector points to (an IRET: no driver).
u8 far_byte(Vec v)
{
    u8 b;
    __asm__ volatile("pushw %%es\n\tmovw %1, %%es\n\tmovb %%es:(%2), %0\n\tpopw %%es"
                     : "=q"(b)
                     : "r"(v.seg), "b"(v.off)
                     : "memory");
    return b;
}
} // namespace

// Reset (function 0) answers FFFFh when a driver is there; a null vector or
// one to an IRET (DOS's default) means none, and is never called.
bool mouse_open()
{
    constexpr u8 IRET = 0xCF;
    Vec v = get_vector(0x33);
    u16 cx;
    mouse_is_open = (v.seg || v.off) && far_byte(v) != IRET && mouse_call(0x0000, &cx) == 0xFFFF;
    if (mouse_is_open) mouse_motion(); // the counts start now
    return mouse_is_open;
}

// Function 0Bh: the motion counters since the last call, in mickeys.
i32 mouse_motion()
{
    u16 cx = 0;
    if (mouse_is_open) mouse_call(0x000B, &cx);
    return (i16)cx;
}
u32 clock() { return asm_pit_clock() - clock_base; }

// ---- the machine ------------------------------------------------------------
// The classic probe: FNINIT clears a coprocessor's status word; without one
// nothing writes the word, which keeps the 5A5Ah stored first.
bool has_fpu()
{
    volatile u16 sw = 0x5A5A;
    __asm__ volatile("fninit\n\tfnstsw %0" : "+m"(sw));
    return (sw & 0xFF) == 0;
}

// Precision control (bits 8-9) 10b = 53 bits, rounding control (10-11) 00b
// = to nearest; the exception masks stay as they were.
u16 fpu_double()
{
    u16 old, cw;
    __asm__ volatile("fnstcw %0" : "=m"(old));
    cw = (u16)((old & ~0x0F00) | 0x0200);
    __asm__ volatile("fldcw %0" : : "m"(cw));
    return old;
}

void fpu_restore(u16 control) { __asm__ volatile("fldcw %0" : : "m"(control)); }

// ---- starting and leaving -------------------------------------------------------
// The CPU fault vectors (asm_fault_install), 1Bh, 23h and 24h taken
// (asm_break_isr, asm_crit_isr); DOS's BREAK check off, so
// a Ctrl-C is not looked for in the middle of a file read (break_requested
// sees it afterwards); the BIOS Ctrl-Break flag cleared, so that only a new
// one counts.
void begin()
{
    if (begun) return;
    saved_1b = get_vector(VEC_CTRL_BREAK);
    saved_23 = get_vector(VEC_CTRL_C);
    saved_24 = get_vector(VEC_CRITICAL);
    u16 cs = code_seg();
    asm_fault_install();
    set_vector(VEC_CTRL_BREAK, Vec{(u16)(uptr)&asm_break_isr, cs});
    set_vector(VEC_CTRL_C, Vec{(u16)(uptr)&asm_break_isr, cs});
    set_vector(VEC_CRITICAL, Vec{(u16)(uptr)&asm_crit_isr, cs});
    saved_break_check = break_check(0);
    saved_break_flag = (u8)(bios8(BREAK_FLAG) & 0x80);
    set_bios8(BREAK_FLAG, (u8)(bios8(BREAK_FLAG) & 0x7F));
    begun = true;
}

void end()
{
    input_close();
    timer_close();
    video_close();
    give_back();
}

// The one way out on an error.  The message goes out while int 23h is still
// RAYCASTR's (a Ctrl-C pending in DOS must not turn errorlevel 5 into 0).
void die(const char *msg, int code)
{
    input_close();
    timer_close();
    video_close();
    flush_bios_keys();
    usize n = 0;
    while (msg[n]) ++n;
    con_write(msg, n);
    con_write("\n", 1);
    give_back();
    asm_exit(code);
}

} // namespace plat

// asm/start.asm's fault, on a fresh stack with the interrupted IRQs ended:
// the way out of a CPU exception, "RAYCASTR: CPU fault: divide error at
// 1234:5678" (the CS:IP the CPU pushed: the faulting instruction, or for
// int 1 and 3 the one after), through die like any error.  Files being
// written stay as they were; a temporary of theirs may be left.
extern "C" [[noreturn]] void cpu_fault(u32 vector, u32 cs, u32 ip)
{
    char msg[96];
    usize n = 0;
    for (const char *p = "RAYCASTR: CPU fault: "; *p; ++p) msg[n++] = *p;
    for (const char *p = fault_name(vector); *p; ++p) msg[n++] = *p;
    for (const char *p = " at "; *p; ++p) msg[n++] = *p;
    auto hex4 = [&](u32 v) {
        for (int shift = 12; shift >= 0; shift -= 4) msg[n++] = "0123456789ABCDEF"[(v >> shift) & 15];
    };
    hex4(cs);
    msg[n++] = ':';
    hex4(ip);
    msg[n] = 0;
    plat::die(msg, EXIT_FAULT);
}
