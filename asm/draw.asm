; draw.asm -- the 386 versions of draw_walls and fill_floor_ceiling
; (src/draw.cpp), bit-exact to the C++.  The frame is in GS (FRAME), the
; texture column in FS (AUX), as src/seg.h binds them.
BITS 16
CPU 386

global asm_draw_walls, asm_fill_floor_ceiling, asm_copy_far, asm_scalers
global asm_clipped, asm_clipped_seg
global asm_walls_lit, asm_walls_flat, asm_walls_flat_lit

%ifdef RC_VIEW_W                        ; config.h: a benchmark build's view
VIEW_W  equ RC_VIEW_W
VIEW_H  equ RC_VIEW_H
%else
VIEW_W  equ 240                         ; ScreenBuffer stride
VIEW_H  equ 120                         ; the most rows a slice can have
%endif
COL_SIZE equ 8                          ; sizeof(Column) {u8 style, u8 texcol, u16 distance, i16 angle, u8 side, u8 pad}
COL_SIDE equ 6                          ; offsetof(Column, side)
; present.h: the lit drawer's column buffer in FRAME, after the screen, the
; faces and the colormap; a view too big to leave room for them (320x160)
; refuses lit scenes at load, so the offset is only kept in 16 bits there.
LIGHT_BUFFER equ (VIEW_W*VIEW_H+5*50*45+18*256) & 0FFFFh
TEX_BYTES equ 4096                      ; one 64 x 64 texture
TEX     equ 64                          ; texels a column
MAX_HEIGHT equ 1024                     ; config.h: the tallest slice

section .bss
asm_scalers: resd VIEW_H+1              ; u32 asm_scalers[rows]: far (offset, segment) of each scaler
asm_clipped: resw MAX_HEIGHT-VIEW_H     ; u16 asm_clipped[rows-VIEW_H-1]: offset of a clipped scaler, 0: none
cfar:   resw 1                          ; far pointer being called: offset (asm_clipped[...])
asm_clipped_seg: resw 1                 ;   and segment (u16 asm_clipped_seg: the clipped scalers')
wend:   resw 1                          ; &v->col[VIEW_W]
htab:   resw 1                          ; the height table (lit and flat drawers)
tbase:  resw 1                          ; textures - TEX_BYTES (asm_walls_lit)
cmapo:  resw 1                          ; the colormap's offset in FRAME (lit drawers)
flatp:  resw 1                          ; the flat colours (flat drawers)
colp:   resw 1                          ; &v->col[i] while bx is the colormap row

section .text
; extern "C" void asm_draw_walls(const View *v, const i16 *height,
;                                const u8 AUX *textures, u8 FRAME *screen)
; draw_walls (src/draw.cpp): every column's slice.  asm_scalers[rows] is the
; far address of the compiled scaler for a slice of that height (see
; src/dos/asm_routines.cpp, which generates them into DOS-allocated code
; segments): with fs:si = the texture column and gs:di = screen + i it
; stores the slice's rows, clipped and centred, texel (offset + r * step)
; >> 16 loaded only when it changes -- about one instruction a pixel --
; and returns with RETF; it changes al only.  Slices taller than the view
; (close walls) go through `clip_slice`: their own compiled scaler from the
; one 64 KB segment of clipped scalers, or `clipped` for a height that did
; not fit there.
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
        cmp     bp,VIEW_H*4             ; rows > VIEW_H: clipped
        ja      short @@clip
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
@@void: call    void_slice              ; nothing hit: the slice is void
        jmp     short @@next

@@clip: call    clip_slice              ; the slice, clipped to the view
        jmp     short @@next

; A slice taller than the view (rows = bp / 4 > VIEW_H): its compiled
; scaler asm_clipped[rows - VIEW_H - 1] in segment asm_clipped_seg, or if
; that is 0 (no room for it at this height scale) `clipped`.  fs:si =
; texture column, gs:di = screen + i.  Changes eax only.
clip_slice:
        shr     bp,1                    ; bp = rows * 2
        mov     ax,[bp+asm_clipped-(VIEW_H+1)*2] ; ax = asm_clipped[rows - VIEW_H - 1] (ss = ds)
        add     bp,bp                   ; bp = rows * 4 again
        test    ax,ax                   ; 0: not compiled, `clipped` draws it
        jz      short clipped           ;   (and returns to our caller)
        mov     [cfar],ax               ; cfar = asm_clipped_seg:ax
        call    far [cfar]              ; the clipped scaler: the slice
        ret

; A slice taller than the view (rows = bp / 4 > VIEW_H) whose height has
; no compiled scaler, as draw_column + draw_slice draw it: step = (TEX <<
; 16) / rows (= scale[d], which src/dos/asm_routines.cpp checks), top =
; (VIEW_H - rows) >> 1 < 0, texel offset -top * step, VIEW_H rows.
; fs:si = texture column, gs:di = screen + i.  Changes eax only.
;
; The 16.16 offset is kept rotated, EBX = fraction:integer, so BX is the
; texel index with no shift.  The fraction half runs one step ahead: its
; carry out of bit 31 (CF) is the integer carry of the *next* pixel, which
; ADC adds in together with the integer step: one load, one store and one
; ADC a pixel.
clipped:
        push    ebx
        push    edx
        movzx   ebx,bp                  ; ebx = rows
        shr     bx,2
        mov     eax,TEX << 16           ; edx = step = (TEX << 16) / rows
        xor     edx,edx
        div     ebx
        mov     edx,eax
        mov     eax,ebx                 ; eax = -top = -((VIEW_H - rows) >> 1)
        neg     eax
        add     eax,VIEW_H
        sar     eax,1
        neg     eax
        imul    eax,edx                 ; ebx = offset = -top * step
        mov     ebx,eax
        rol     ebx,16                  ; ebx = frac:int (bx = offset >> 16)
        rol     edx,16                  ; edx = step frac:int
        mov     eax,edx                 ; eax = step fraction << 16
        xor     ax,ax
        add     ebx,eax                 ; fraction one step ahead, CF = its carry
; register map of the run:
;   ebx = (frac of offset + step) : (offset >> 16)   bx = texel index
;   edx = step frac : step int    CF = carry into the next index
;   fs:si = texcol                gs:di = screen + i    al = texel
%assign j 0
%rep VIEW_H
        mov     al,[fs:si+bx]           ; al = texcol[offset >> 16]
        mov     [gs:di+j*VIEW_W],al     ; screen[j * VIEW_W + i] = al
        adc     ebx,edx                 ; offset += step (carry from the fraction)
%assign j j+1
%endrep
        pop     edx
        pop     ebx
        ret

; extern "C" void asm_walls_lit(const View *v, const i16 *height,
;     const u8 AUX *textures, u8 FRAME *screen, const u8 FRAME *cmap,
;     u32 shift, u32 side_mask)
; walls_textured_lit (src/draw.cpp): each slice through its colormap row
; (distance >> shift) + (side & side_mask).  Per column the 64 texels of
; the texture column are translated through the row into LIGHT_BUFFER (in
; FRAME) and the same compiled scaler (or `clip_slice`) then draws from there
; with FS = FRAME: the scaled pixels equal row[texcol[t]].
asm_walls_lit:
        push    ebp
        push    ebx
        push    esi
        push    edi
        push    fs
        mov     bx,[esp+18+4]           ; bx = &v->col[0]
        mov     ax,[esp+18+8]           ; htab = height
        mov     [htab],ax
        mov     ax,[esp+18+12]          ; tbase = textures - TEX_BYTES
        sub     ax,TEX_BYTES
        mov     [tbase],ax
        mov     di,[esp+18+16]          ; di = screen + i, i = 0
        mov     ax,[esp+18+20]          ; cmapo = cmap
        mov     [cmapo],ax
        mov     cl,[esp+18+24]          ; cl = shift
        mov     ch,[esp+18+28]          ; ch = side_mask
        lea     ax,[bx+VIEW_W*COL_SIZE] ; wend = &v->col[VIEW_W]
        mov     [wend],ax
; register map of the column loop:
;   ds:bx = &v->col[i] (the colormap row while translating)
;   cl = shift    ch = side_mask    gs:di = screen + i
;   fs:si = texture column (then FRAME:LIGHT_BUFFER)    bp = rows * 4
@@col:  mov     bp,[bx+2]               ; bp = &height[c.distance]
        add     bp,bp
        add     bp,[htab]
        mov     bp,[bp]                 ; bp = rows = height[c.distance]
        shl     bp,2                    ; bp = rows * 4 (index into scalers)
        mov     ah,[bx]                 ; ah = c.style
        test    ah,ah                   ; !c.style: nothing hit, drawn as void
        jz      @@void
        shl     ah,4                    ; ax = style * 4096
        movzx   si,byte [bx+1]          ; si = c.texcol * 64
        shl     si,6
        mov     al,0                    ; si = textures + (style-1) * 4096 + texcol * 64
        add     si,ax
        add     si,[tbase]
        mov     [colp],bx               ; (bx: the row while translating)
        mov     dx,[bx+2]               ; dx = c.distance >> shift
        shr     dx,cl
        mov     al,[bx+COL_SIDE]        ; + (c.side & side_mask)
        and     al,ch
        add     dl,al
        mov     bh,dl                   ; bx = cmap + row * 256
        mov     bl,0
        add     bx,[cmapo]
%assign k 0
%rep TEX
        mov     al,[fs:si+k]            ; al = texcol[k]
        gs xlatb                        ; al = row[al]
        mov     [gs:LIGHT_BUFFER+k],al  ; buffer[k] = row[texcol[k]]
%assign k k+1
%endrep
        push    fs                      ; fs:si = FRAME:LIGHT_BUFFER
        mov     ax,gs
        mov     fs,ax
        mov     si,LIGHT_BUFFER
        cmp     bp,VIEW_H*4             ; rows > VIEW_H: clipped
        ja      short @@clip
        call    far [bp+asm_scalers]    ; asm_scalers[rows](): the slice (ss = ds)
@@back: pop     fs                      ; fs = textures again
        mov     bx,[colp]
@@next: inc     di                      ; ++i
        add     bx,COL_SIZE
        cmp     bx,[wend]               ; i < VIEW_W
        jne     @@col
        pop     fs
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret
@@clip: call    clip_slice              ; the slice, clipped to the view
        jmp     short @@back
@@void: call    void_slice              ; nothing hit: the slice is void
        jmp     short @@next

;---------------------------------------------------------------------------
; void_slice: a column whose ray hit nothing (draw_column's void): rows =
; bp / 4 = height[d] clipped to VIEW_H and centred, all colour 0.
; gs:di = screen + column.  Clobbers ax, bp, si.
void_slice:
        shr     bp,2                    ; bp = rows
        mov     ax,VIEW_H               ; top = (VIEW_H - rows) >> 1
        sub     ax,bp
        sar     ax,1
        jns     short @@top             ; top < 0: rows = VIEW_H, top = 0
        xor     ax,ax
        mov     bp,VIEW_H
@@top:  imul    si,ax,VIEW_W            ; si = screen + top * VIEW_W + i
        add     si,di
        test    bp,bp                   ; for (r = top; r < top + rows; ++r)
        jz      short @@done
@@row:  mov     byte [gs:si],0          ;   screen[r * VIEW_W + i] = 0
        add     si,VIEW_W
        dec     bp
        jnz     short @@row
@@done: ret

; extern "C" void asm_walls_flat(const View *v, const i16 *height,
;     const u8 *flat, u8 FRAME *screen)
; extern "C" void asm_walls_flat_lit(const View *v, const i16 *height,
;     const u8 *flat, u8 FRAME *screen, const u8 FRAME *cmap, u32 shift,
;     u32 side_mask)
; walls_flat and walls_flat_lit (src/draw.cpp): every column one colour,
; flat[style] (then row[flat[style]] for the lit one), stored by jumping
; into `stores` so that exactly the slice's rows are written: one
; instruction a pixel and no texel loads.  One macro makes both: the lit
; translation is assembled in, never tested for.
%macro FLAT_WALLS 1                     ; %1 = 1: lit
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     bx,[esp+16+4]           ; bx = &v->col[0]
        mov     ax,[esp+16+8]           ; htab = height
        mov     [htab],ax
        mov     ax,[esp+16+12]          ; flatp = flat
        mov     [flatp],ax
        mov     di,[esp+16+16]          ; di = screen + i, i = 0
%if %1
        mov     ax,[esp+16+20]          ; cmapo = cmap
        mov     [cmapo],ax
        mov     cl,[esp+16+24]          ; cl = shift
        mov     ch,[esp+16+28]          ; ch = side_mask
%endif
        lea     ax,[bx+VIEW_W*COL_SIZE] ; wend = &v->col[VIEW_W]
        mov     [wend],ax
; register map of the column loop:
;   ds:bx = &v->col[i]    gs:di = screen + i    al = the colour
;   bp = rows, then the entry into `stores`    gs:si = screen + top * VIEW_W + i
;   cl = shift    ch = side_mask (lit)
%%col:  mov     si,[bx+2]               ; bp = rows = height[c.distance]
        add     si,si
        add     si,[htab]
        mov     bp,[si]
        mov     ax,VIEW_H               ; top = (VIEW_H - rows) >> 1
        sub     ax,bp
        sar     ax,1
        jns     short %%top             ; top < 0: rows = VIEW_H, top = 0
        xor     ax,ax
        mov     bp,VIEW_H
%%top:  imul    si,ax,VIEW_W            ; si = screen + top * VIEW_W + i
        add     si,di
        movzx   dx,byte [bx]            ; al = flat[c.style]
        add     dx,[flatp]
        xchg    dx,si
        mov     al,[si]
        xchg    dx,si
%if %1
        mov     dx,[bx+2]               ; dl = (c.distance >> shift)
        shr     dx,cl
        mov     ah,[bx+COL_SIDE]        ;      + (c.side & side_mask): the row
        and     ah,ch
        add     dl,ah
        mov     dh,dl                   ; dx = cmap + row * 256 + colour
        mov     dl,al
        add     dx,[cmapo]
        xchg    dx,si                   ; al = row[flat[c.style]]
        mov     al,[gs:si]
        xchg    dx,si
%endif
        imul    bp,bp,-5                ; bp = stores_end - rows * 5
        add     bp,stores_end
        call    bp                      ; rows r-1 .. 0: screen[top + r][i] = al
        inc     di                      ; ++i
        add     bx,COL_SIZE
        cmp     bx,[wend]               ; i < VIEW_W
        jne     %%col
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret
%endmacro

asm_walls_flat:
        FLAT_WALLS 0
asm_walls_flat_lit:
        FLAT_WALLS 1

; VIEW_H stores, row VIEW_H-1 first: entered rows*5 bytes before its end,
; it writes rows rows-1 .. 0 of the slice at gs:si; then returns.
stores:
%assign j VIEW_H-1
%rep VIEW_H
        db      65h, 88h, 84h           ; mov [gs:si+j*VIEW_W],al (disp16 always: 5 bytes)
        dw      j*VIEW_W
%assign j j-1
%endrep
stores_end:
        ret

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
