; draw.asm -- the 386 versions of draw_walls and fill_floor_ceiling
; (src/draw.cpp), bit-exact to the C++.  The frame is in GS (FRAME), the
; texture column in FS (AUX), as src/seg.h binds them.
BITS 16
CPU 386

global asm_draw_walls, asm_fill_floor_ceiling, asm_copy_far, asm_scalers

VIEW_W  equ 240                         ; ScreenBuffer stride
VIEW_H  equ 120                         ; the most rows a slice can have
COL_SIZE equ 6                          ; sizeof(Column) {u8 style, u8 texcol, u16 distance, i16 angle}
TEX_BYTES equ 4096                      ; one 64 x 64 texture

MAX_HEIGHT equ 1024

section .bss
asm_scalers: resd MAX_HEIGHT+1          ; u32 asm_scalers[rows]: far (offset, segment) of each scaler
wend:   resw 1                          ; &v->col[VIEW_W]

section .text
; extern "C" void asm_draw_walls(const View *v, const i16 *height,
;                                const u8 AUX *textures, u8 FRAME *screen)
; draw_walls (src/draw.cpp): every column's slice.  asm_scalers[rows] is the
; far address of the compiled scaler for a slice of that height (see
; src/dos/asm_routines.cpp, which generates them into DOS-allocated code
; segments): with fs:si = the texture column and gs:di = screen + i it
; stores the slice's rows, clipped and centred, texel (offset + r * step)
; >> 16 loaded only when it changes -- about one instruction a pixel --
; and returns with RETF; it changes al only.
asm_draw_walls:
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     bx,[esp+16+4]           ; bx = &v->col[0]
        mov     cx,[esp+16+8]           ; cx = height (the table)
        mov     dx,[esp+16+12]          ; dx = textures - TEX_BYTES (style 1 at 0)
        sub     dx,TEX_BYTES
        mov     di,[esp+16+16]          ; di = screen + i, i = 0
        lea     ax,[bx+VIEW_W*COL_SIZE] ; wend = &v->col[VIEW_W]
        mov     [wend],ax
; register map of the column loop:
;   ds:bx = &v->col[i]    cx = height    dx = textures - 4096
;   gs:di = screen + i    fs:si = texture column    bp = rows * 4
@@col:  mov     bp,[bx+2]               ; bp = &height[c.distance]
        add     bp,bp
        add     bp,cx
        mov     bp,[bp]                 ; bp = rows = height[c.distance]
        shl     bp,2                    ; bp = rows * 4 (index into scalers)
        mov     ah,[bx]                 ; ah = c.style
        test    ah,ah                   ; !c.style: nothing hit, drawn as void
        jz      short @@void
        shl     ah,4                    ; ax = style * 4096 (al: any, cleared below)
        movzx   si,byte [bx+1]          ; si = c.texcol * 64
        shl     si,6
        mov     al,0                    ; si = textures + (style-1) * 4096 + texcol * 64
        add     si,ax
        add     si,dx
        call    far [bp+asm_scalers]    ; asm_scalers[rows](): the slice (ss = ds)
@@next: inc     di                      ; ++i
        add     bx,COL_SIZE
        cmp     bx,[wend]               ; i < VIEW_W
        jne     @@col
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret
; void: rows = height[d], clipped to VIEW_H, centred, all 0
@@void: shr     bp,2                    ; bp = rows
        mov     ax,VIEW_H               ; top = (VIEW_H - rows) >> 1
        sub     ax,bp
        sar     ax,1
        jns     short @@vtop            ; top < 0: rows = VIEW_H, top = 0
        xor     ax,ax
        mov     bp,VIEW_H
@@vtop: imul    si,ax,VIEW_W            ; si = screen + top * VIEW_W + i
        add     si,di
        test    bp,bp                   ; for (r = top; r < top + rows; ++r)
        jz      short @@next
@@vrow: mov     byte [gs:si],0          ;   screen[r * VIEW_W + i] = 0
        add     si,VIEW_W
        dec     bp
        jnz     short @@vrow
        jmp     short @@next

; extern "C" void asm_copy_far(u16 seg, u16 off, const u8 *src, u16 n)
; seg:off[0..n) = src[0..n): puts generated code into its segment.
asm_copy_far:
        push    esi
        push    edi
        push    es
        mov     es,[esp+10+4]           ; es:di = seg:off
        mov     di,[esp+10+8]
        mov     si,[esp+10+12]          ; ds:si = src
        mov     cx,[esp+10+16]          ; cx = n
        cld
        rep movsb                       ; *di++ = *si++
        pop     es
        pop     edi
        pop     esi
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
