; timer.asm -- int 8 tick counter and a fine clock for per-stage timing.
;
; The PIT's channel 0 keeps the BIOS rate (divisor 65536, 18.2 Hz) but is
; switched from mode 3 (square wave, counts down by two, twice a period) to
; mode 2 (rate generator, counts 65536..1 once a period), so that
; ticks * 65536 + (65536 - count) is a clock of 1193182 Hz.  Mode 3 is put
; back on restore.
        INCLUDE "tasm.inc"
        INCLUDE "pc.inc"                ; DOS_INT VEC_TIMER PIT_* ...
        INCLUDE "layout.inc"            ; DOS_GET_VECTOR DOS_SET_VECTOR
        IDEAL
        P386

        EXTRN   dgroup_seg:WORD                 ; start.asm: DGROUP, for ISRs
        PUBLIC  timer_ticks, asm_timer_install, asm_timer_restore, asm_pit_clock, timer_isr

        CODESEG
; int 8: count the tick, then run the BIOS handler so its clock stays right.
; The BIOS code is 16-bit and may change the upper halves of the 32-bit
; registers the interrupted C++ code lives in (DOSBox-X's does), so all of
; them are saved around it; it sends the EOI itself.
PROC    timer_isr NEAR
        pushad                          ; eax..edi, all 32 bits
        push    ds
        push    es
        push    fs
        push    gs
        mov     ds,[word cs:dgroup_seg] ; ds = DGROUP
        inc     [dword timer_ticks]     ; ++timer_ticks
        pushf                           ; call the BIOS as an interrupt
        call    far [cs:old08]          ; (a 16:16 pointer)
        pop     gs
        pop     fs
        pop     es
        pop     ds
        popad
        iret
ENDP    timer_isr

; extern "C" void asm_timer_install(void)
PROC    asm_timer_install
        USES    ebx, es
        mov     ax,DOS_GET_VECTOR*AH_UNIT+VEC_TIMER ; es:bx = old int 8
        int     DOS_INT
        mov     [word cs:old08],bx      ; old08 = es:bx
        mov     [word cs:old08+WORD_BYTES],es
        push    ds
        push    cs
        pop     ds
        mov     dx,timer_isr            ; ds:dx = our handler
        mov     ax,DOS_SET_VECTOR*AH_UNIT+VEC_TIMER
        int     DOS_INT                 ; set int 8
        pop     ds
        mov     al,PIT_MODE2            ; counter 0, mode 2 (rate generator)
        call    set_pit
        RET
ENDP    asm_timer_install

; extern "C" void asm_timer_restore(void)  -- idempotent
PROC    asm_timer_restore
        cmp     [dword cs:old08],0      ; hooked?
        je      short @@done
        push    ds
        lds     dx,[cs:old08]           ; ds:dx = BIOS handler
        mov     ax,DOS_SET_VECTOR*AH_UNIT+VEC_TIMER
        int     DOS_INT                 ; set int 8
        pop     ds
        mov     [dword cs:old08],0      ; restore only once
        mov     al,PIT_MODE3            ; counter 0, mode 3 (square wave)
        call    set_pit
@@done: RET
ENDP    asm_timer_restore

; extern "C" u32 asm_pit_clock(void)  -- 1193182 Hz since install
; register map: ecx = ticks before the latch, ax = count, edx = ticks after
PROC    asm_pit_clock
@@again:
        mov     ecx,[dword timer_ticks] ; t0 = timer_ticks
        xor     al,al                   ; latch counter 0
        out     PIT_COMMAND,al
        in      al,PIT_COUNTER0         ; count low byte
        mov     ah,al
        in      al,PIT_COUNTER0         ; count high byte
        xchg    al,ah                   ; ax = count (0 means 65536)
        mov     edx,[dword timer_ticks] ; a tick between the reads?
        cmp     edx,ecx
        jne     short @@again           ; then read again
        neg     ax                      ; ax = 65536 - count (mod 65536)
        movzx   eax,ax
        shl     ecx,WORD_BITS           ; eax = t0 * 65536 + (65536 - count)
        add     eax,ecx
        RET                             ; return eax
ENDP    asm_pit_clock

; set_pit(al = mode command): divisor 65536, the BIOS rate
PROC    set_pit NEAR
        pushf
        cli
        out     PIT_COMMAND,al          ; counter 0, low+high byte, mode
        xor     al,al
        out     PIT_COUNTER0,al         ; divisor low  = 0
        out     PIT_COUNTER0,al         ; divisor high = 0 (65536)
        popf
        RET
ENDP    set_pit

old08   dd      0                       ; BIOS int 8 handler

        UDATASEG
timer_ticks dd  ?                       ; ticks since install

        END
