; present.asm -- the 386 version of blit (src/present.cpp), bit-exact to
; the C++: source rows in GS (FRAME), destination in FS (AUX, video memory).
BITS 16
CPU 386

global asm_blit

SCREEN_W equ 320                        ; video memory stride

section .text
; extern "C" void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst,
;                          i32 width, i32 rows)
; One REP MOVSD per row, then a MOVSW and a MOVSB for widths that are not a
; multiple of 4 (the face is 50 wide).  DS:SI = GS:src, ES:DI = FS:dst.
asm_blit:
        push    ebp
        push    ebx
        push    esi
        push    edi
        push    ds
        push    es
        mov     bp,sp                   ; the arguments, past 20 bytes saved
        mov     si,[bp+20+4]            ; si = src
        mov     dx,[bp+20+8]            ; dx = src_stride - width
        mov     di,[bp+20+12]           ; di = dst
        mov     bx,[bp+20+16]           ; bx = width
        sub     dx,bx
        mov     ax,SCREEN_W             ; ax = SCREEN_W - width
        sub     ax,bx
        mov     cx,[bp+20+20]           ; bp = rows
        mov     bp,cx
        test    bp,bp                   ; for (r = 0; r < rows; ...)
        jle     short @@done
        mov     cx,fs                   ; es = AUX
        mov     es,cx
        mov     cx,gs                   ; ds = FRAME (the stack is SS)
        mov     ds,cx
        cld
; register map of the row loop:
;   ds:si = src row    es:di = dst row    bx = width
;   dx = src_stride - width    ax = SCREEN_W - width    bp = rows left
@@row:  mov     cx,bx                   ; cx = width / 4 dwords
        shr     cx,2
        rep movsd                       ; dst[x] = src[x], 4 at a time
        test    bl,2                    ; width & 2: one word more
        jz      short @@odd
        movsw
@@odd:  test    bl,1                    ; width & 1: one byte more
        jz      short @@next
        movsb
@@next: add     si,dx                   ; src += src_stride
        add     di,ax                   ; dst += SCREEN_W
        dec     bp                      ; ++r
        jnz     short @@row
@@done: pop     es
        pop     ds
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret

section .note.GNU-stack noalloc noexec nowrite progbits
