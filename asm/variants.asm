; variants.asm -- the 386 versions of the precision variants' GenViews
; (src/variants/variants.cpp: gen_view_dda, gen_view_fine), bit-exact to
; the C++.  The wall maps, the View and the camera tables are in DGROUP
; (DS); the trig tables (dda) or the fine tables (fine) in FS (AUX).
;
; Where they differ from the C++ in *how* (never in what):
;  * dda: the walk is one of four copies (macro DDA_QUAD), one per sign of
;    the ray's direction, so the map steps and the faces' offsets are
;    immediates; xwall and ywall share one cell pointer (xwall[row * 64 +
;    k], ywall[k * 64 + column]: both are map_y * 64 + map_x, plus 1 east or
;    64 south).  The C++'s test side >= FAR_LIMIT before a boundary is not
;    made: the larger direction component is at least 46000 (|dir| = 1, the
;    plane at right angles), so that axis's 65 boundaries lie within 65 *
;    2^38 / 46000 < 2^29 = FAR_LIMIT and its map border (EDGE) ends the walk
;    first; the other axis is looked at only while its side is smaller.
;  * dda: the texture column is (pov + the high dword of perp * r) & 63,
;    the bits 16..21 of the C++'s cross without forming it.
;  * fine: the major and minor walks test the map bounds at every boundary
;    (as the C++) and need no count: the stepping axis meets EDGE on the map
;    border within 65 boundaries.  The minor walk keeps its remainder less
;    the tangent (rest - t, unsigned): the add's carry is rest + r >= t.
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; VIEW_W CELL ..., Slice View TrigTables WallMaps FineTables CameraTables

        PUBLIC  asm_view_dda

FAR_LIMIT   EQU 20000000h               ; 8192 units in 16.16: beyond any ray inside the map
CROSS_LIMIT EQU WORLD*10000h            ; (u32)cross must stay below: 16.16 world units

        UDATASEG                        ; dwords first: aligned
dir_x           dd ?                    ; dda: fix16_16 cos(angle)
dir_y           dd ?                    ; dda: fix16_16 sin(angle)
ray_dx          dd ?                    ; dda: rdx, the column's direction
ray_dy          dd ?                    ; dda: rdy
units_e         dd ?                    ; dda: 64 - (x & 63), to the first x boundary east
units_w         dd ?                    ; dda: x & 63, west
units_s         dd ?                    ; dda: 64 - (y & 63), south
units_n         dd ?                    ; dda: y & 63, north
delta_x         dd ?                    ; dda: 64 / |rdx| (16.16, capped)
side_x          dd ?                    ; dda: to the first x boundary
cell0           dw ?                    ; dda: w + (y >> 6) * 64 + (x >> 6)
cam_ptr         dw ?                    ; &c->camera[i]
quarter_ptr     dw ?                    ; &c->quarter[i]
slice_ptr       dw ?                    ; &v->slice[i]
columns_left    dw ?                    ; columns still to cast
farthest        dw ?                    ; farthest so far
view_angle      dw ?                    ; the POV's angle
pov_x_lo        db ?                    ; x & 255: the texture column's base
pov_y_lo        db ?                    ; y & 255

        CODESEG

; ---- dda ---------------------------------------------------------------

; ecx = per_cell(m), edi = first_boundary(units, m) for m = esi = |r|
; (16.16) and units = edi (0..64), as variants.cpp.  Clobbers eax, edx.
PROC    dda_axis NEAR
        mov     ecx,FAR_LIMIT           ; m <= 2^9: delta = FAR_LIMIT
        cmp     esi,200h
        jbe     short @@side
        mov     edx,40h                 ; delta = 2^38 / m (< 2^29)
        xor     eax,eax
        div     esi
        mov     ecx,eax
@@side: cmp     edi,esi                 ; units >= m: side = FAR_LIMIT
        jae     short @@far
        mov     edx,edi                 ; q = (units << 32) / m (< 2^32: units < m)
        xor     eax,eax
        div     esi
        cmp     eax,FAR_LIMIT           ; q > FAR_LIMIT: FAR_LIMIT
        jbe     short @@q
@@far:  mov     eax,FAR_LIMIT
@@q:    mov     edi,eax                 ; side = q
        RET
ENDP    dda_axis

; One direction's walk and hit: %1 = east (rdx > 0), %2 = south (rdy > 0).
; In: esi = side_x, edi = side_y, ecx = delta_x, edx = delta_y.
%macro DDA_QUAD 2
dda_quad%1%2:
        mov     bx,[cell0]              ; bx = &xwall[map_y * 64 + map_x]
        xor     al,al                   ; f = 0
        cmp     esi,edi                 ; side_x < side_y: an x boundary first
        jge     short %%y
; register map of the walk:
;   esi = side_x    edi = side_y    ecx = delta_x    edx = delta_y (16.16 units)
;   ds:bx = w + map_y * 64 + map_x    al = face (0 until one is met)
%%x:    or      al,[bx+%1]              ; f = xwall[map_y * 64 + map_x + east]
        jnz     short %%xhit
        add     bx,(%1*2-1)             ; map_x += east ? 1 : -1
        add     esi,ecx                 ; side_x += delta_x
        cmp     esi,edi                 ; side_x < side_y: the next x boundary
        jl      %%x
%%y:    or      al,[bx+WallMaps.ywall+%2*MAP_CELLS] ; f = ywall[(map_y + south) * 64 + map_x]
        jnz     short %%yhit
        add     bx,(%2*128-64)          ; map_y += south ? 1 : -1
        add     edi,edx                 ; side_y += delta_y
        cmp     esi,edi                 ; side_x >= side_y: the next y boundary
        jge     %%y
        jmp     %%x
%%xhit: cmp     al,EDGE                 ; the map border: nothing
        je      dda_void
        mov     bl,al                   ; bl = style, bh = side 0 (X wall)
        xor     bh,bh
        mov     eax,[ray_dy]            ; edx = (perp * rdy) >> 32
        imul    esi
        add     dl,[pov_y_lo]           ; col = (cross >> 16) & 63, cross = (y << 16) + (perp * rdy >> 16)
        and     dl,TEX-1
IF %1 = 0
        xor     dl,TEX-1                ; west: col = 63 - col
ENDIF
        jmp     dda_emit                ; perp = side_x (esi)
%%yhit: cmp     al,EDGE                 ; the map border: nothing
        je      dda_void
        mov     bl,al                   ; bl = style, bh = side 1 (Y wall)
        mov     bh,1
        mov     esi,edi                 ; perp = side_y
        mov     eax,[ray_dx]            ; edx = (perp * rdx) >> 32
        imul    esi
        add     dl,[pov_x_lo]           ; col = (cross >> 16) & 63, cross = (x << 16) + (perp * rdx >> 16)
        and     dl,TEX-1
IF %2
        xor     dl,TEX-1                ; south: col = 63 - col
ENDIF
        jmp     dda_emit
%endmacro

; extern "C" void asm_view_dda(const WallMaps *w, const TrigTables AUX *t,
;                              const CameraTables *c, i32 x, i32 y,
;                              i32 angle, View *v)
; The POV is inside the map, 0 <= x, y < 4096.
PROC    asm_view_dda w:word, t:word, c:word, x:dword, y:dword, angle:dword, v:word
        USES    ebp, ebx, esi, edi
        mov     bx,[word angle]         ; bx = &t->...[angle] - TrigTables field
        mov     [view_angle],bx
        shl     bx,2
        add     bx,[t]
        mov     eax,[fs:bx+TrigTables.cosine] ; dir_x = (cos + 2^13) >> 14
        add     eax,2000h
        sar     eax,14
        mov     [dir_x],eax
        mov     eax,[fs:bx+TrigTables.sine] ; dir_y = (sin + 2^13) >> 14
        add     eax,2000h
        sar     eax,14
        mov     [dir_y],eax
        mov     eax,[x]                 ; units_w = x & 63, units_e = 64 - that
        mov     [pov_x_lo],al
        and     eax,CELL-1
        mov     [units_w],eax
        neg     eax
        add     eax,CELL
        mov     [units_e],eax
        mov     eax,[y]                 ; units_n = y & 63, units_s = 64 - that
        mov     [pov_y_lo],al
        and     eax,CELL-1
        mov     [units_n],eax
        neg     eax
        add     eax,CELL
        mov     [units_s],eax
        mov     ax,[word y]             ; cell0 = w + (y >> 6) * 64 + (x >> 6)
        and     ax,-CELL
        mov     cx,[word x]
        shr     cx,6
        add     ax,cx
        add     ax,[w]
        mov     [cell0],ax
        mov     ax,[c]                  ; cam_ptr = &c->camera[0]
        mov     [cam_ptr],ax
        add     ax,CameraTables.quarter ; quarter_ptr = &c->quarter[0]
        mov     [quarter_ptr],ax
        mov     ax,[v]                  ; slice_ptr = &v->slice[0]
        mov     [slice_ptr],ax
        mov     [word farthest],0       ; farthest = 0
        mov     [word columns_left],VIEW_W
; each column: its direction, the four distances, then its quadrant's walk
dda_column:
        mov     si,[cam_ptr]            ; ecx = cam16 = c->camera[i]
        mov     ecx,[si+CameraTables.camera]
        mov     eax,[dir_y]             ; eax = (dir_y * cam16 + 0x8000) >> 16
        imul    ecx
        add     eax,8000h
        adc     edx,0
        shrd    eax,edx,16
        mov     ebx,[dir_x]             ; rdx = dir_x - that
        sub     ebx,eax
        mov     [ray_dx],ebx
        mov     eax,[dir_x]             ; rdy = dir_y + (dir_x * cam16 + 0x8000) >> 16
        imul    ecx
        add     eax,8000h
        adc     edx,0
        shrd    eax,edx,16
        add     eax,[dir_y]
        mov     [ray_dy],eax
        mov     eax,ebx                 ; esi = |rdx|
        cdq
        xor     eax,edx
        sub     eax,edx
        mov     esi,eax
        mov     edi,[units_w]           ; units = east ? units_e : units_w
        test    ebx,ebx
        jle     short @@w
        mov     edi,[units_e]
@@w:    call    dda_axis                ; delta_x, side_x
        mov     [delta_x],ecx
        mov     [side_x],edi
        mov     eax,[ray_dy]            ; esi = |rdy|
        cdq
        xor     eax,edx
        sub     eax,edx
        mov     esi,eax
        mov     edi,[units_n]           ; units = south ? units_s : units_n
        cmp     [dword ray_dy],0
        jle     short @@n
        mov     edi,[units_s]
@@n:    call    dda_axis                ; edx = delta_y, edi = side_y
        mov     edx,ecx
        mov     ecx,[delta_x]           ; ecx = delta_x, esi = side_x
        mov     esi,[side_x]
        cmp     [dword ray_dx],0        ; jump to the direction's walk
        jle     short @@west
        cmp     [dword ray_dy],0
        jg      dda_quad11
        jmp     dda_quad10
@@west: cmp     [dword ray_dy],0
        jg      dda_quad01
        jmp     dda_quad00

        DDA_QUAD 1,1                    ; east, south
        DDA_QUAD 1,0                    ; east, north
        DDA_QUAD 0,1                    ; west, south
        DDA_QUAD 0,0                    ; west, north

; nothing hit: style 0, texcol 0, side 0, d = MAX_DISTANCE - 1
dda_void:
        xor     bx,bx                   ; style 0, side 0
        xor     dl,dl                   ; texcol 0
        mov     si,MAX_DISTANCE-1       ; d = MAX_DISTANCE - 1
        jmp     short dda_store
; the column's end (finish_column): bl = style, dl = texcol, bh = side,
; esi = perp (16.16)
dda_emit:
        add     esi,8000h               ; d = (perp + 0x8000) >> 16
        shr     esi,16
        cmp     si,MIN_DISTANCE         ; d < MIN_DISTANCE: MIN_DISTANCE
        jae     short @@min
        mov     si,MIN_DISTANCE
@@min:  cmp     si,MAX_DISTANCE-1       ; d >= MAX_DISTANCE: MAX_DISTANCE - 1
        jbe     short dda_store
        mov     si,MAX_DISTANCE-1
dda_store:
        mov     di,[slice_ptr]          ; di = &v->slice[i]
        mov     [di+Slice.style],bl     ; style, texcol, distance
        mov     [di+Slice.texcol],dl
        mov     [di+Slice.distance],si
        mov     [di+Slice.side],bh      ; side, pad 0
        mov     [byte di+Slice.pad],0
        mov     bx,[quarter_ptr]        ; qa = angle + c->quarter[i], wrapped to 0..ANGLES-1
        mov     ax,[bx]
        add     ax,[view_angle]
        jns     short @@pos
        add     ax,ANGLES
@@pos:  cmp     ax,ANGLES
        jl      short @@qa
        sub     ax,ANGLES
@@qa:   mov     [di+Slice.angle],ax
        cmp     si,[farthest]           ; if (d > farthest) farthest = d
        jbe     short @@next
        mov     [farthest],si
@@next: add     [word slice_ptr],Slice_size ; ++i
        add     [word cam_ptr],4
        add     [word quarter_ptr],2
        dec     [word columns_left]
        jnz     dda_column
        movzx   edx,[word farthest]     ; v->farthest = farthest
        mov     bx,[slice_ptr]          ; bx = &v->slice[VIEW_W] = &v->farthest
        mov     [bx],edx
        RET
ENDP    asm_view_dda

        END
