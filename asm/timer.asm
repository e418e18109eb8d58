; timer.asm -- int 8 tick counter (18.2 Hz, PIT left as the BIOS set it)
; and the PIT channel 0 latch used for per-stage timing.
BITS 16
CPU 386

extern dgroup_seg
global timer_ticks, asm_timer_install, asm_timer_restore, asm_pit_count

section .text
; int 8: count the tick, then run the BIOS handler so its clock stays right.
; The BIOS code is 16-bit and may change the upper halves of the 32-bit
; registers the interrupted C++ code lives in (DOSBox-X's does), so all of
; them are saved around it; it sends the EOI itself.
timer_isr:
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

; extern "C" void asm_timer_install(void)
asm_timer_install:
        push    ebx
        push    es
        mov     ax,3508h                ; es:bx = old int 8
        int     21h
        mov     [word cs:old08],bx
        mov     [word cs:old08+2],es
        push    ds
        push    cs
        pop     ds
        mov     dx,timer_isr            ; ds:dx = our handler
        mov     ax,2508h
        int     21h
        pop     ds
        pop     es
        pop     ebx
        o32 ret

; extern "C" void asm_timer_restore(void)  -- idempotent
asm_timer_restore:
        cmp     [dword cs:old08],0      ; hooked?
        je      short @@done
        push    ds
        lds     dx,[cs:old08]     ; ds:dx = BIOS handler
        mov     ax,2508h
        int     21h
        pop     ds
        mov     [dword cs:old08],0      ; restore only once
@@done: o32 ret

; extern "C" u16 asm_pit_count(void)  -- PIT channel 0 count (counts down)
asm_pit_count:
        pushf
        cli                             ; latch and both reads together
        xor     al,al                   ; counter 0, latch command
        out     43h,al
        in      al,40h                  ; low byte
        mov     ah,al
        in      al,40h                  ; high byte
        xchg    al,ah                   ; ax = count
        popf
        movzx   eax,ax
        o32 ret

old08:  dd 0                            ; BIOS int 8 handler

section .bss
timer_ticks: resd 1                     ; ticks since install

section .note.GNU-stack noalloc noexec nowrite progbits
