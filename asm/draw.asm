; draw.asm -- the 386 versions of fill_floor_ceiling, draw_walls and the
; effects' wall drawers (src/render/draw.cpp), bit-exact to the C++.  The
; frame is in GS (FRAME), the texture column in FS (AUX), as
; src/seg.h binds them.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; VIEW_W VIEW_H TEX STYLES TEXTURE_BYTES MAX_HEIGHT LIGHT_OFFSET LIGHT_BUFFER LIGHT_LEVELS, Slice View
        INCLUDE "pc.inc"                ; DWORD_SHIFT DWORD_BYTES OP_GS ...

        PUBLIC  asm_draw_walls, asm_fill_floor_ceiling, asm_scalers
        PUBLIC  asm_clipped, asm_clipped_seg
; The colormap (effects.h): at LIGHT_OFFSET in FRAME, or in the 320x160
; build light_dgroup in DGROUP, reached with SS.  Either is 256-aligned.
IF LIGHT_IN_DGROUP
        EXTRN   light_dgroup:BYTE
%define LIGHT_MAP light_dgroup
%define LIGHT_SEG ss
ELSE
%define LIGHT_MAP LIGHT_OFFSET
%define LIGHT_SEG gs
ENDIF

; RC_NO_EFFECTS (effects.h, the measuring build RCNOFX.EXE): only the plain drawer.
IFNDEF RC_NO_EFFECTS
        PUBLIC  asm_lit_scalers, asm_lit_clipped, asm_lit_clipped_seg
        PUBLIC  asm_walls_lit_both, asm_walls_lit_dist, asm_walls_lit_side, asm_walls_flat, asm_walls_flat_lit
ENDIF

        UDATASEG
asm_scalers     dd VIEW_H+1 dup (?)     ; u32 asm_scalers[rows]: far (offset, segment) of each scaler
asm_clipped     dw MAX_HEIGHT-VIEW_H dup (?) ; u16 asm_clipped[rows-VIEW_H-1]: offset of a clipped scaler, 0: none
clipped_far     dw ?                    ; far pointer being called: offset (asm_clipped[...])
asm_clipped_seg dw ?                    ;   and segment (u16 asm_clipped_seg: the clipped scalers')
slices_end      dw ?                    ; &v->slice[VIEW_W]
walls_sp        dw ?                    ; the C++ stack while asm_draw_walls runs on
walls_ss        dw ?                    ;   its own: SP, then SS (LSS reads them so)
fill_colours    dw ?                    ; the fill's ceiling (low byte) and floor colours
fill_end        dw ?                    ; screen + VIEW_W: screen + i = fill_end - (VIEW_W - i)
IFNDEF RC_NO_EFFECTS
height_table    dw ?                    ; h->height (lit and flat drawers)
style_base      dw STYLES+1 dup (?)     ; u16 style_base[s]: textures + (s-1) * TEXTURE_BYTES (lit drawers)
colormap        dw ?                    ; the colormap's offset in FRAME (flat lit drawer)
flat_colours    dw ?                    ; p->flat (flat drawers)
asm_lit_scalers dd VIEW_H+1 dup (?)     ; the same for the lit scalers (asm_walls_lit_*)
asm_lit_clipped dw MAX_HEIGHT-VIEW_H dup (?)
lit_clipped_far dw ?                    ; far pointer being called: offset (asm_lit_clipped[...])
asm_lit_clipped_seg dw ?                ;   and segment (the lit clipped scalers')
ENDIF

        CODESEG
; extern "C" void asm_draw_walls(const View *v, const i16 *height,
;                                const u8 AUX *textures, u8 FRAME *screen)
; draw_walls (src/render/draw.cpp): every column's slice.  asm_scalers[rows]
; is the far address of the compiled scaler for a slice of that height (see
; src/dos/scale.cpp, which generates them into DOS-allocated code
; segments): with ds:si = the texture column and ss:bp = screen + i it
; stores the slice's rows, clipped and centred, texel (offset + r * step)
; >> 16 loaded only when it changes -- about one instruction a pixel --
; and returns with RETF; it changes ax only.  Slices taller than the view
; (close walls) get their own compiled scaler from the one 64 KB segment of
; clipped scalers, or `clipped` for a height that did not fit there.  So
; that neither the stores nor the loads need a segment override (on a
; 386SX every instruction byte is bus time), the loop runs with SS = FRAME
; on the stack at WALLS_STACK (present.h) and DS = AUX, the textures; it
; reaches its own data (the View, the tables) through ES = DGROUP.
PROC    asm_draw_walls v:word, height:word, textures:word, screen:word
        USES    ebp, ebx, esi, edi, ds, es
        mov     di,[v]                  ; di = &v->slice[0]
        mov     cx,[height]             ; cx = height (the table)
        mov     dx,[textures]           ; dx = textures - TEXTURE_BYTES (style 1 at 0)
        sub     dx,TEXTURE_BYTES
        mov     bp,[screen]             ; bp = screen + i, i = 0
        lea     ax,[di+View_size]       ; slices_end = &v->slice[VIEW_W]
        mov     [slices_end],ax
        mov     ax,ds                   ; es = DGROUP (the loop's own data)
        mov     es,ax
        mov     [walls_sp],sp           ; the C++ stack, back at the end
        mov     [walls_ss],ss
        mov     ax,gs                   ; ss:sp = FRAME:WALLS_STACK (MOV SS holds
        mov     ss,ax                   ;   interrupts off until after the MOV SP)
        mov     sp,WALLS_STACK
        mov     ax,fs                   ; ds = AUX (the scalers' texel loads)
        mov     ds,ax
; register map of the column loop:
;   es:di = &v->slice[i]    ss = gs = FRAME    ds = fs = AUX    cx = height
;   dx = textures - 4096    ss:bp = screen + i    ds:si = texture column
;   bx = rows * 4
@@col:  mov     bx,[es:di+Slice.distance] ; bx = &height[s.distance]
        add     bx,bx
        add     bx,cx
        mov     bx,[es:bx]              ; bx = rows = height[s.distance]
        shl     bx,DWORD_SHIFT          ; bx = rows * 4 (index into scalers)
        mov     ah,[es:di+Slice.style]  ; ah = s.style
        test    ah,ah                   ; !s.style: nothing hit, drawn as void
        jz      short @@void
        shl     ah,2*TEX_BITS-BYTE_BITS ; ax = style * 4096 (al: any, cleared below)
        movzx   si,[byte es:di+Slice.texcol] ; si = s.texcol * 64
        shl     si,TEX_BITS
        mov     al,0                    ; si = textures + (style-1) * 4096 + texcol * 64
        add     si,ax
        add     si,dx
        cmp     bx,VIEW_H*DWORD_BYTES   ; rows > VIEW_H: clipped
        ja      short @@clip
        call    far [es:bx+asm_scalers] ; asm_scalers[rows](): the slice
@@next: inc     bp                      ; ++i
        add     di,Slice_size
        cmp     di,[es:slices_end]      ; i < VIEW_W
        jne     @@col
        lss     sp,[es:walls_sp]        ; the C++ stack (one instruction: SS and SP)
        RET
@@clip: shr     bx,1                    ; ax = asm_clipped[rows - VIEW_H - 1]
        mov     ax,[es:bx+asm_clipped-(VIEW_H+1)*2]
        add     bx,bx                   ; bx = rows * 4 again
        test    ax,ax                   ; 0: not compiled, `clipped` draws it
        jz      short @@own
        mov     [es:clipped_far],ax     ; clipped_far = asm_clipped_seg:ax
        call    far [es:clipped_far]    ; the clipped scaler: the slice
        jmp     short @@next
; `clipped` and void_slice (shared with the lit loops) take bp = rows * 4
; and di = screen + i, and store through GS
@@own:  mov     ax,clipped              ; clipped: the slice, fs:si = texture column
        jmp     short @@old
@@void: mov     ax,void_slice           ; void_slice: nothing hit
@@old:  push    bp                      ; keep screen + i and &v->slice[i]
        push    di
        mov     di,bp                   ; di = screen + i
        mov     bp,bx                   ; bp = rows * 4
        call    ax                      ; the slice
        pop     di
        pop     bp
        jmp     short @@next
ENDP    asm_draw_walls

; A slice taller than the view (rows = bp / 4 > VIEW_H) whose height has
; no compiled scaler, as draw_column + draw_slice draw it: step = (TEX <<
; 16) / rows (= scale[rows], which src/dos/scale.cpp checks), top = (VIEW_H -
; rows) >> 1 < 0, texel offset -top * step, VIEW_H rows.  fs:si = texture
; column, gs:di = screen + i.  Changes eax only.
;
; The 16.16 offset is kept rotated, EBX = fraction:integer, so BX is the
; texel index with no shift.  The fraction half runs one step ahead: its
; carry out of bit 31 (CF) is the integer carry of the *next* pixel, which
; ADC adds in together with the integer step: one load, one store and one
; ADC a pixel.
PROC    clipped NEAR
        push    ebx
        push    edx
        movzx   ebx,bp                  ; ebx = rows
        shr     bx,DWORD_SHIFT
        mov     eax,TEX*FIX16_ONE       ; edx = step = (TEX << 16) / rows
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
        rol     ebx,FIX16_BITS          ; ebx = frac:int (bx = offset >> 16)
        rol     edx,FIX16_BITS          ; edx = step frac:int
        mov     eax,edx                 ; eax = step fraction << 16
        xor     ax,ax
        add     ebx,eax                 ; fraction one step ahead, CF = its carry
; register map of the run:
;   ebx = (frac of offset + step) : (offset >> 16)   bx = texel index
;   edx = step frac : step int    CF = carry into the next index
;   fs:si = texcol                gs:di = screen + i    al = texel
%assign row 0
%rep VIEW_H
        mov     al,[fs:si+bx]           ; al = texcol[offset >> 16]
        mov     [gs:di+row*VIEW_W],al   ; screen[row * VIEW_W + i] = al
        adc     ebx,edx                 ; offset += step (carry from the fraction)
%assign row row+1
%endrep
        pop     edx
        pop     ebx
        RET
ENDP    clipped

IFNDEF RC_NO_EFFECTS
; extern "C" void asm_walls_lit_both(const View *v, const i16 *height,
;     const u8 AUX *textures, u8 FRAME *screen)    (shading or fog + sidelight)
; extern "C" void asm_walls_lit_dist(...)         (shading or fog)
; extern "C" void asm_walls_lit_side(...)         (sidelight)
; walls_textured_lit (src/render/draw.cpp) for the plan's shift and
; side_mask, one loop each so that no column tests them: each slice through
; its colormap row min(distance >> LIGHT_SHIFT, LIGHT_LEVELS) + side, or side alone, of the
; colormap LIGHT_MAP.  That is a multiple of 256, so the row is all in BH:
; with LIGHT_SHIFT = 7, d * 2 has d >> 7 in its high byte.  The lit compiled
; scalers (asm_lit_scalers, src/dos/scale.cpp) look the row up once per
; texel load, i.e. only where the texel changes: `mov al,[fs:si+t]` `xlatb`
; (`ss xlatb` with the colormap in DGROUP) then the stores `mov [di+d],al`,
; with DS = FRAME and bx = the row.  So the loop runs with DS = FRAME and
; reaches its own data through SS (= DGROUP): BP is the slice pointer.  A
; style's texture comes from style_base, filled per frame: one add a column.
%macro LIT_WALLS 2                      ; %1 = 1: shading or fog, %2 = 1: sidelight
        mov     bp,[v]                  ; bp = &v->slice[0]
        movzx   edx,[word height]       ; edx = height (the table)
        mov     di,[screen]             ; di = screen + i, i = 0
        mov     ax,[textures]           ; style_base[s] = textures + (s-1) * TEXTURE_BYTES
        call    fill_style_base
        lea     ax,[bp+View_size]       ; slices_end = &v->slice[VIEW_W]
        mov     [slices_end],ax
        mov     ax,gs                   ; ds = FRAME (the lit scalers' stores, xlatb)
        mov     ds,ax
; register map of the column loop:
;   ss:bp = &v->slice[i]    ds = gs = FRAME    di = screen + i
;   fs:si = texture column    ebx = style, then ds:bx = the colormap row
;   eax = distance, then rows    edx = height (the table)
%%col:  movzx   ebx,[byte bp+Slice.style] ; ebx = s.style
        test    bx,bx                   ; !s.style: nothing hit, drawn as void
        jz      %%void
        movzx   si,[byte bp+Slice.texcol] ; si = textures + (style-1) * 4096 + texcol * 64
        shl     si,TEX_BITS
        add     si,[ss:ebx*2+style_base] ;   + style_base[style]
        movzx   eax,[word bp+Slice.distance] ; eax = s.distance
IF %1
        mov     bx,ax                   ; bx = min(d, LIGHT_LEVELS << 7): from 2048
        cmp     bx,LIGHT_LEVELS*LIGHT_STEP     ;   units on the darkest level (out of
        jae     short %%far             ;   line: the usual way falls through)
%%row:  lea     bx,[ebx*2+LIGHT_MAP]    ; bh = cmap / 256 + min(d >> 7, LIGHT_LEVELS)
        mov     bl,0                    ; bx = cmap + row * 256
ELSE
        mov     bx,LIGHT_MAP            ; bx = cmap: row 0
ENDIF
IF %2
        add     bh,[bp+Slice.side]      ;   + s.side * 256 (side_mask = 1)
ENDIF
        movzx   eax,[word ss:edx+eax*2] ; eax = rows = height[s.distance]
        cmp     ax,VIEW_H               ; rows > VIEW_H: clipped
        ja      short %%clip
        call    far [ss:eax*4+asm_lit_scalers] ; asm_lit_scalers[rows](): the slice, lit
%%next: inc     di                      ; ++i
        add     bp,Slice_size
        cmp     bp,[ss:slices_end]      ; i < VIEW_W
        jne     %%col
        RET
%%clip: call    lit_clip_slice          ; the slice, lit, clipped to the view
        jmp     short %%next
%%void: call    lit_void_slice          ; nothing hit: the slice is void
        jmp     short %%next
IF %1
%%far:  mov     bx,LIGHT_LEVELS*LIGHT_STEP     ; d >= 2048: level LIGHT_LEVELS
        jmp     short %%row
ENDIF
%endmacro

; style_base[s] = ax + (s-1) * TEXTURE_BYTES for s = 1..STYLES.  Changes ax.
PROC    fill_style_base NEAR
%assign k 1
%rep STYLES
        mov     [style_base+k*2],ax     ; style_base[k] = ax
        add     ax,TEXTURE_BYTES        ; ax += TEXTURE_BYTES
%assign k k+1
%endrep
        RET
ENDP    fill_style_base

; void_slice for the lit loops: ss:bp = the slice, edx = height (the table).
; Clobbers eax, si.
PROC    lit_void_slice NEAR
        push    bp                      ; void_slice with bp = rows * 4
        movzx   eax,[word bp+Slice.distance] ; bp = height[s.distance] * 4
        mov     bp,[ss:edx+eax*2]       ;   (ss: ds may be FRAME)
        shl     bp,DWORD_SHIFT
        call    void_slice              ; the rows, colour 0
        pop     bp
        RET
ENDP    lit_void_slice

PROC    asm_walls_lit_both v:word, height:word, textures:word, screen:word
        USES    ebp, ebx, esi, edi, ds
        LIT_WALLS 1, 1                  ; row min(d >> LIGHT_SHIFT, LIGHT_LEVELS) + side
ENDP    asm_walls_lit_both

PROC    asm_walls_lit_dist v:word, height:word, textures:word, screen:word
        USES    ebp, ebx, esi, edi, ds
        LIT_WALLS 1, 0                  ; row min(d >> LIGHT_SHIFT, LIGHT_LEVELS)
ENDP    asm_walls_lit_dist

PROC    asm_walls_lit_side v:word, height:word, textures:word, screen:word
        USES    ebp, ebx, esi, edi, ds
        LIT_WALLS 0, 1                  ; row side
ENDP    asm_walls_lit_side

; A lit slice taller than the view (rows = eax > VIEW_H): its lit compiled
; scaler asm_lit_clipped[rows - VIEW_H - 1] in segment asm_lit_clipped_seg,
; or if that is 0 (no room at this height scale) the column translated
; through the row into LIGHT_BUFFER and drawn from there by `clipped`.
; ds = FRAME, bx = row, fs:si = texture column, di = screen + i.
; Changes eax only.
PROC    lit_clip_slice NEAR
        push    bp
        mov     bp,ax                   ; bp = rows * 2
        add     bp,bp
        mov     ax,[bp+asm_lit_clipped-(VIEW_H+1)*2] ; ax = asm_lit_clipped[rows - VIEW_H - 1] (ss)
        test    ax,ax                   ; 0: not compiled
        jz      short @@own
        mov     [ss:lit_clipped_far],ax ; lit_clipped_far = asm_lit_clipped_seg:ax
        call    far [ss:lit_clipped_far] ; the lit clipped scaler: the slice
        pop     bp
        RET
@@own:  push    bp                      ; for (t = 0; t < TEX; ++t)  (bp = t)
        xor     bp,bp
@@tex:  mov     al,[fs:bp+si]           ;   buffer[t] = row[texcol[t]]
IF LIGHT_IN_DGROUP
        ss xlatb
ELSE
        xlatb
ENDIF
        mov     [ds:bp+LIGHT_BUFFER],al
        inc     bp
        cmp     bp,TEX
        jb      short @@tex
        pop     bp                      ; bp = rows * 2
        add     bp,bp                   ; bp = rows * 4
        push    fs                      ; fs:si = FRAME:LIGHT_BUFFER
        mov     ax,ds
        mov     fs,ax
        mov     si,LIGHT_BUFFER
        call    clipped                 ; the slice from the buffer
        pop     fs
        pop     bp
        RET
ENDP    lit_clip_slice

ENDIF

;---------------------------------------------------------------------------
; void_slice: a column whose ray hit nothing (draw_column's void): rows =
; bp / 4 = height[d] clipped to VIEW_H and centred, all colour 0.
; gs:di = screen + column.  Clobbers ax, bp, si.
PROC    void_slice NEAR
        shr     bp,DWORD_SHIFT          ; bp = rows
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
@@row:  mov     [byte gs:si],0          ;   screen[r * VIEW_W + i] = 0
        add     si,VIEW_W
        dec     bp
        jnz     short @@row
@@done: RET
ENDP    void_slice

IFNDEF RC_NO_EFFECTS
; extern "C" void asm_walls_flat(const View *v, const i16 *height,
;     const u8 *flat, u8 FRAME *screen)
; extern "C" void asm_walls_flat_lit(const View *v, const i16 *height,
;     const u8 *flat, u8 FRAME *screen, const u8 FRAME *cmap, u32 shift,
;     u32 side_mask)
; walls_flat and walls_flat_lit (src/render/draw.cpp): every column one
; colour, flat[style] (then row[flat[style]] for the lit one), stored by
; jumping into `stores` so that exactly the slice's rows are written: one
; instruction a pixel and no texel loads.  One macro makes both bodies: the
; lit translation is assembled in, never tested for.
%macro FLAT_WALLS 1                     ; %1 = 1: lit
        mov     bx,[v]                  ; bx = &v->slice[0]
        mov     ax,[height]             ; height_table = height
        mov     [height_table],ax
        mov     ax,[flat]               ; flat_colours = flat
        mov     [flat_colours],ax
        mov     di,[screen]             ; di = screen + i, i = 0
IF %1
        mov     ax,[cmap]               ; colormap = cmap
        mov     [colormap],ax
        mov     cl,[shift]              ; cl = shift
        mov     ch,[side_mask]          ; ch = side_mask
ENDIF
        lea     ax,[bx+View_size]       ; slices_end = &v->slice[VIEW_W]
        mov     [slices_end],ax
; register map of the column loop:
;   ds:bx = &v->slice[i]    gs:di = screen + i    al = the colour
;   bp = rows, then the entry into `stores`    gs:si = screen + top * VIEW_W + i
;   cl = shift    ch = side_mask (lit)
%%col:  mov     si,[bx+Slice.distance]  ; bp = rows = height[s.distance]
        add     si,si
        add     si,[height_table]
        mov     bp,[si]
        mov     ax,VIEW_H               ; top = (VIEW_H - rows) >> 1
        sub     ax,bp
        sar     ax,1
        jns     short %%top             ; top < 0: rows = VIEW_H, top = 0
        xor     ax,ax
        mov     bp,VIEW_H
%%top:  imul    si,ax,VIEW_W            ; si = screen + top * VIEW_W + i
        add     si,di
        movzx   dx,[byte bx+Slice.style] ; al = flat[s.style]
        add     dx,[flat_colours]
        xchg    dx,si
        mov     al,[si]
        xchg    dx,si
IF %1
        mov     dx,[bx+Slice.distance]  ; dx = level = s.distance >> shift
        shr     dx,cl
        cmp     dx,LIGHT_LEVELS         ; if (level > LIGHT_LEVELS) level = LIGHT_LEVELS
        jbe     short %%level
        mov     dx,LIGHT_LEVELS
%%level:                                ; dl = level
        mov     ah,[bx+Slice.side]      ;      + (s.side & side_mask): the row
        and     ah,ch
        add     dl,ah
        mov     dh,dl                   ; dx = cmap + row * 256 + colour
        mov     dl,al
        add     dx,[colormap]
        xchg    dx,si                   ; al = row[flat[s.style]]
        mov     al,[LIGHT_SEG:si]
        xchg    dx,si
ENDIF
        imul    bp,bp,-MOV_GS_SI16_AL_BYTES                ; bp = stores_end - rows * 5
        add     bp,stores_end
        call    bp                      ; rows r-1 .. 0: screen[top + r][i] = al
        inc     di                      ; ++i
        add     bx,Slice_size
        cmp     bx,[slices_end]         ; i < VIEW_W
        jne     %%col
        RET
%endmacro

PROC    asm_walls_flat v:word, height:word, flat:word, screen:word
        USES    ebp, ebx, esi, edi
        FLAT_WALLS 0                    ; walls_flat
ENDP    asm_walls_flat

PROC    asm_walls_flat_lit v:word, height:word, flat:word, screen:word, cmap:word, shift:dword, side_mask:dword
        USES    ebp, ebx, esi, edi
        FLAT_WALLS 1                    ; walls_flat_lit
ENDP    asm_walls_flat_lit

ENDIF

; extern "C" void asm_fill_floor_ceiling(u8 FRAME *screen, const View *v,
;     const i16 *height, i16 *rows, u8 ceiling, u8 floor)
; fill_floor_ceiling (src/render/draw.cpp): rows[i] = height[s.distance]
; for every column, and where that is below both the old rows[i] and
; VIEW_H, the rows only the last slice covered get ceiling and floor again
; (refill).  Walking forward no slice shrinks, so the loop is most of the
; cost: the clip to the view waits for a column that shrank.
PROC    asm_fill_floor_ceiling screen:word, v:word, height:word, rows:word, ceiling:byte, floor:byte
        USES    ebp, ebx, esi, edi
        mov     al,[ceiling]            ; fill_colours = ceiling, floor
        mov     ah,[floor]
        mov     [fill_colours],ax
        mov     ax,[screen]             ; fill_end = screen + VIEW_W
        add     ax,VIEW_W
        mov     [fill_end],ax
        mov     si,[v]                  ; si = &v->slice[0]
        mov     di,[height]             ; di = height
        mov     bp,[rows]               ; bp = &rows[0]
        mov     cx,VIEW_W               ; cx = VIEW_W - i
; register map of the column loop:
;   ds:si = &v->slice[i]    ds:di = height    ss:bp = &rows[i] (ss = ds)
;   cx = VIEW_W - i    bx = s.distance * 2    ax = r, then was = the last slice's height
@@col:  mov     bx,[si+Slice.distance]  ; r = height[s.distance]
        add     bx,bx
        mov     ax,[bx+di]
        xchg    ax,[bp]                 ; was = rows[i], rows[i] = r
        cmp     ax,[bp]                 ; was > r: the slice shrank
        ja      short @@shrank
@@next: add     si,Slice_size           ; ++i
        add     bp,WORD_BYTES
        dec     cx
        jnz     @@col
        RET
@@shrank:
        call    refill                  ; ceiling and floor where only the last slice was
        jmp     short @@next
ENDP    asm_fill_floor_ceiling

; Column i = VIEW_W - cx, whose slice shrank from ax = was to r = ss:[bp]
; rows: if r < VIEW_H, ceiling over rows [was_top, top), floor over [top +
; r, was_top + was), was clipped to VIEW_H, top = (VIEW_H - r) >> 1
; (draw.cpp).  Keeps cx, si, di, bp.
PROC    refill NEAR
        cmp     [word bp],VIEW_H        ; r >= VIEW_H: the slice covers the view
        jae     short @@covered
        cmp     ax,VIEW_H               ; if (was > VIEW_H) was = VIEW_H
        jbe     short @@was
        mov     al,VIEW_H
@@was:  push    cx
        push    si
        push    di
        push    bp
        mov     di,[fill_end]           ; di = screen + i
        sub     di,cx
        mov     ah,[bp]                 ; ah = r
        mov     dl,VIEW_H               ; dl = was_top = (VIEW_H - was) >> 1
        sub     dl,al
        shr     dl,1
        mov     dh,VIEW_H               ; dh = top = (VIEW_H - r) >> 1
        sub     dh,ah
        shr     dh,1
        add     al,dl                   ; cl = was_top + was: the last slice's end
        mov     cl,al
        add     ah,dh                   ; ch = top + r: this slice's end
        mov     ch,ah
        mov     al,[byte fill_colours]  ; rows [was_top, top): ceiling
        call    fill_run
        mov     dx,cx                   ; rows [top + r, was_top + was): floor
        xchg    dl,dh
        mov     al,[byte fill_colours+1]
        call    fill_run
        pop     bp
        pop     di
        pop     si
        pop     cx
@@covered:
        RET
ENDP    refill

; Rows [dl, dh) of column di (screen + i) in GS get al, through `stores`.
; Clobbers bx, si, bp.
PROC    fill_run NEAR
        movzx   bx,dl                   ; bp = stores_end - (dh - dl) * 5
        movzx   bp,dh
        sub     bp,bx
        imul    bp,bp,-MOV_GS_SI16_AL_BYTES
        add     bp,stores_end
        imul    si,bx,VIEW_W            ; si = screen + dl * VIEW_W + i
        add     si,di
        jmp     bp                      ; rows dh - dl - 1 .. 0; `stores` returns to our caller
ENDP    fill_run

; VIEW_H stores, row VIEW_H-1 first: entered rows*5 bytes before its end,
; it writes rows rows-1 .. 0 of the slice at gs:si; then returns.
stores:
%assign row VIEW_H-1
%rep VIEW_H
        db      OP_GS, OP_MOV_RM8_R8, MODRM_SI16_AL ; mov [gs:si+row*VIEW_W],al (disp16 always: 5 bytes)
        dw      row*VIEW_W
%assign row row-1
%endrep
stores_end:
        RET                             ; back to the caller

        END
