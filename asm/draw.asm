; draw.asm -- the 386 versions of draw_slice and fill_floor_ceiling
; (src/draw.cpp), bit-exact to the C++.  The frame is in GS (FRAME), the
; texture column in FS (AUX), as src/seg.h binds them.
BITS 16
CPU 386

global asm_draw_slice, asm_fill_floor_ceiling

VIEW_W  equ 240                         ; ScreenBuffer stride
VIEW_H  equ 120                         ; the most rows a slice can have
BLOCK   equ 11                          ; bytes of one unrolled pixel block

section .text
; extern "C" void asm_draw_slice(u8 FRAME *dst, const u8 AUX *texcol,
;                                i32 rows, fix16_16 offset, fix16_16 step)
; rows <= VIEW_H (draw_column clips taller slices).
;
; The 16.16 offset is kept rotated, EBX = fraction:integer, so BX is the
; texel index with no shift.  The fraction half runs one step ahead: its
; carry out of bit 31 (CF) is the integer carry of the *next* pixel, which
; ADC adds in together with the integer step.  Each pixel is then one
; load, one store and one ADC: a jump into a run of VIEW_H such blocks.
asm_draw_slice:
        push    ebx
        push    esi
        push    edi
        mov     ecx,[esp+12+12]         ; ecx = rows
        test    ecx,ecx                 ; for (; rows > 0; ...)
        jle     @@done
        mov     di,[esp+12+4]           ; di = dst
        mov     si,[esp+12+8]           ; si = texcol
        mov     ebx,[esp+12+16]         ; ebx = offset
        rol     ebx,16                  ; ebx = frac:int (bx = offset >> 16)
        mov     edx,[esp+12+20]         ; edx = step
        rol     edx,16                  ; edx = step frac:int
        imul    ax,cx,VIEW_W            ; ax = rows * VIEW_W
        add     di,ax                   ; di = dst - (VIEW_H + 1 - rows) * VIEW_W:
        sub     di,(VIEW_H+1)*VIEW_W    ;   block j stores at di + (j+1) * VIEW_W
        imul    cx,cx,BLOCK             ; cx = entry = run_end - rows * BLOCK
        neg     cx
        add     cx,@@run_end
        mov     eax,edx                 ; eax = step fraction << 16
        xor     ax,ax
        add     ebx,eax                 ; fraction one step ahead, CF = its carry
        jmp     cx                      ; draw the last `rows` blocks
; register map of the run:
;   ebx = (frac of offset + step) : (offset >> 16)   bx = texel index
;   edx = step frac : step int    CF = carry into the next index
;   fs:si = texcol                gs:di = dst biased by the entry block
;   al = texel
@@run:
%assign j 0
%rep VIEW_H
        mov     al,[fs:si+bx]           ; al = texcol[offset >> 16]
        mov     [gs:di+(j+1)*VIEW_W],al ; *dst = al (disp16 in every block)
        adc     ebx,edx                 ; offset += step (carry from the fraction)
%assign j j+1
%endrep
@@run_end:
@@done: pop     edi
        pop     esi
        pop     ebx
        o32 ret

; extern "C" void asm_fill_floor_ceiling(u8 FRAME *screen, i32 top,
;                                        i32 bottom, u8 ceiling, u8 floor)
; Rows are VIEW_W = 60 dwords, so each area is one REP STOSD into GS.
asm_fill_floor_ceiling:
        push    edi
        push    es
        mov     ax,gs                   ; es = FRAME
        mov     es,ax
        cld
        mov     di,[esp+6+4]            ; di = screen
        imul    cx,[esp+6+8],VIEW_W/4   ; cx = top * VIEW_W / 4 dwords
        mov     al,[esp+6+16]           ; eax = ceiling in every byte
        call    fill
        mov     di,[esp+6+4]            ; di = screen + bottom * VIEW_W
        imul    ax,[esp+6+12],VIEW_W
        add     di,ax
        mov     cx,VIEW_H               ; cx = (VIEW_H - bottom) * VIEW_W / 4
        sub     cx,[esp+6+12]
        imul    cx,cx,VIEW_W/4
        mov     al,[esp+6+20]           ; eax = floor in every byte
        call    fill
        pop     es
        pop     edi
        o32 ret

; es:di = start, cx = dwords (<= 0: none), al = colour.  Clobbers eax, cx, di.
fill:   test    cx,cx                   ; for (i < n) ...
        jle     short @@none
        mov     ah,al                   ; eax = colour x 4
        push    ax
        shl     eax,16
        pop     ax
        rep stosd                       ;   screen[i] = colour, 4 at a time
@@none: ret

section .note.GNU-stack noalloc noexec nowrite progbits
