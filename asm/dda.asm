; dda.asm -- the 386 version of the dda variant's GenView
; (src/variants/dda.cpp: gen_view_dda), bit-exact to the C++.  The wall
; maps, the View and the camera tables are in DGROUP (DS); the trig tables
; in FS (AUX).
;
; Where it differs from the C++ in *how* (never in what):
;  * xwall and ywall share one cell pointer (xwall[row * 64 + k],
;    ywall[k * 64 + column]: both are map_y * 64 + map_x, plus 1 east or
;    64 south), and each quadrant has its own walk (DDA_QUAD): the steps
;    and the faces' offsets are constants.  The C++'s test side >= FAR_LIMIT before a boundary is not
;    made: the larger direction component is at least 46000 (|dir| = 1, the
;    plane at right angles), so that axis's 65 boundaries lie within 65 *
;    2^38 / 46000 < 2^29 = FAR_LIMIT and its map border (EDGE) ends the walk
;    first; the other axis is looked at only while its side is smaller.
;  * the texture column comes from (pov + the high dword of perp * r)
;    & 255, the bits 16..23 of the C++'s cross without forming it, less the
;    face's start & 255 (DDA_COLUMN).
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; VIEW_W CELL ..., Slice View TrigTables WallMaps CameraTables
        INCLUDE "variants.inc"          ; NEAR_ENTRY, WRAP, CLAMP_DISTANCE, STORE_SLICE

        PUBLIC  asm_view_dda
        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)

        UDATASEG                        ; dwords, then words: aligned
dir_x           dd ?                    ; fix16_16 cos(angle)
dir_y           dd ?                    ; fix16_16 sin(angle)
ray_dx          dd ?                    ; rdx, the column's direction
ray_dy          dd ?                    ; rdy
units_e         dd ?                    ; 64 - (x & 63), to the first x boundary east
units_w         dd ?                    ; x & 63, west
units_s         dd ?                    ; 64 - (y & 63), south
units_n         dd ?                    ; y & 63, north
side_x          dd ?                    ; to the first x boundary
cell0           dw ?                    ; w + (y >> 6) * 64 + (x >> 6)
dda_w           dw ?                    ; w (a hit's cell is its pointer less w)
dda_c           dw ?                    ; c
dda_v           dw ?                    ; v
view_angle      dw ?                    ; the POV's angle
far_entry       dd ?                    ; the near entry's CALL FAR target: offset, segment
pov_x_lo        db ?                    ; x & 255: the texture column's base
pov_y_lo        db ?                    ; y & 255
east            db ?                    ; the column faces east (1) or not (0)
south           db ?                    ; south (1) or not

; The near entry C++ calls (in .text), the routine in the variants segment.
        CODESEG
        NEAR_ENTRY asm_view_dda, view_dda

        CODESEG variants

; ecx = per_cell(m), ebx = first_boundary(units, m) for m = esi = |r|
; (16.16) and units = ebx (0..64), as dda.cpp; %1 names its labels
; (it is written out in the column, no call).  m > 2^9 (the usual case)
; needs no test: units < m, and units * 2^32 / m < 2^29 = FAR_LIMIT.
; Clobbers eax, edx.
%macro DDA_AXIS 1
        cmp     esi,CELL*FIX16_ONE*FIX16_ONE/FAR_LIMIT ; m <= 2^9 = 2^38 / FAR_LIMIT: delta = FAR_LIMIT
        jbe     short dda_far%1
        mov     edx,CELL                ; delta = 2^38 / m (< 2^29): edx:eax = CELL << 32
        xor     eax,eax
        div     esi
        mov     ecx,eax
        mov     edx,ebx                 ; side = (units << 32) / m
        xor     eax,eax
        div     esi
        mov     ebx,eax
        jmp     short dda_axis%1
dda_far%1:
        mov     ecx,FAR_LIMIT           ; delta = FAR_LIMIT
        cmp     ebx,esi                 ; units >= m: side = FAR_LIMIT
        jae     short dda_cap%1
        mov     edx,ebx                 ; q = (units << 32) / m (< 2^32: units < m)
        xor     eax,eax
        div     esi
        cmp     eax,ecx                 ; q > FAR_LIMIT: FAR_LIMIT
        jbe     short dda_q%1
dda_cap%1:
        mov     eax,ecx
dda_q%1:
        mov     ebx,eax                 ; side = q
dda_axis%1:
%endmacro

; One x boundary of quadrant %1 (east %2): the face, the step; flags of
; cmp side_x, side_y for the next.
%macro DDA_XSTEP 2
        or      al,[bx+WallMaps.xwall+%2] ; f = xwall[map_y * 64 + map_x + east]
        jnz     short dda_xhit%1
IF %2
        inc     bx                      ; map_x += 1 (east)
ELSE
        dec     bx                      ; map_x -= 1 (west)
ENDIF
        add     ecx,ebp                 ; side_x += delta_x
        cmp     ecx,edx                 ; side_x < side_y: an x boundary next
%endmacro

; One y boundary of quadrant %1 (south %2), as DDA_XSTEP.
%macro DDA_YSTEP 2
        or      al,[bx+WallMaps.ywall+%2*MAP_CELLS] ; f = ywall[(map_y + south) * 64 + map_x]
        jnz     short dda_yhit%1
IF %2
        add     bx,MAP_CELLS            ; map_y += 1 (south)
ELSE
        sub     bx,MAP_CELLS            ; map_y -= 1 (north)
ENDIF
        add     edx,esi                 ; side_y += delta_y
        cmp     ecx,edx                 ; side_x >= side_y: a y boundary next
%endmacro

; dl = dda_column's col from dl = (cross >> 16) & 255 and al = (its face's
; start) & 255: u = their difference, held to 0..63 (the C++'s u is within
; a unit of 0..64, so modulo 256 as a signed byte it is the same).
%macro DDA_COLUMN 0
        sub     dl,al                   ; u = (cross >> 16) - cell * 64
        cmp     dl,TEX-1                ; 0..63: col = u
        jbe     short %%col
        sar     dl,BYTE_BITS-1          ; u < 0: -1, u > 63: 0
        not     dl                      ; u < 0: 0, u > 63: -1
        and     dl,TEX-1                ; col = 0 or 63
%%col:
%endmacro

; One quadrant's walk and hits (%1: its name, %2: east 1 or west 0, %3:
; south 1 or north 0): the steps and the faces' offsets are constants,
; and each axis's loop is unrolled twice (half the taken jumps).
; Enters with ecx = side_x, edx = side_y, ebp = delta_x, esi = delta_y,
; bx = cell0, al = 0; leaves for dda_emit (cl = style, ch = side, dl =
; texcol, esi = perp) or dda_void.
%macro DDA_QUAD 3
; register map of the walk:
;   ecx = side_x    edx = side_y    ebp = delta_x    esi = delta_y (16.16 units)
;   ds:bx = w + map_y * 64 + map_x    al = face (0 until one)    edi = i
        cmp     ecx,edx                 ; side_x >= side_y: a y boundary first
        jge     short dda_y%1
dda_x%1:
        DDA_XSTEP %1,%2                 ; an x boundary
        jge     short dda_y%1           ; then a y boundary, or
        DDA_XSTEP %1,%2                 ;   another x boundary
        jl      short dda_x%1
dda_y%1:
        DDA_YSTEP %1,%3                 ; a y boundary
        jl      short dda_x%1           ; then an x boundary, or
        DDA_YSTEP %1,%3                 ;   another y boundary
        jge     short dda_y%1
        jmp     short dda_x%1
; the hits: al = face (EDGE: nothing)
dda_xhit%1:
        cmp     al,EDGE                 ; the map border: nothing
        je      dda_void
        mov     esi,ecx                 ; perp = side_x
        mov     cl,al                   ; cl = style, ch = side 0 (X wall)
        xor     ch,ch
        mov     eax,[ray_dy]            ; edx = (perp * rdy) >> 32
        imul    esi
        add     dl,[pov_y_lo]           ; dl = (cross >> 16) & 255, cross = (y << 16) + (perp * rdy >> 16)
        mov     ax,bx                   ; al = (map_y * 64) & 255: the face's start
        sub     ax,[dda_w]
        and     al,-CELL
        DDA_COLUMN                      ; col = dda_column(cross, map_y)
IF %2 = 0
        xor     dl,TEX-1                ; west: col = 63 - col
ENDIF
        jmp     dda_emit
dda_yhit%1:
        cmp     al,EDGE                 ; the map border: nothing
        je      dda_void
        mov     esi,edx                 ; perp = side_y
        mov     cl,al                   ; cl = style, ch = side 1 (Y wall)
        mov     ch,1
        mov     eax,[ray_dx]            ; edx = (perp * rdx) >> 32
        imul    esi
        add     dl,[pov_x_lo]           ; dl = (cross >> 16) & 255, cross = (x << 16) + (perp * rdx >> 16)
        mov     ax,bx                   ; al = (map_x * 64) & 255: the face's start
        sub     ax,[dda_w]
        shl     al,CELL_BITS
        DDA_COLUMN                      ; col = dda_column(cross, map_x)
IF %3
        xor     dl,TEX-1                ; south: col = 63 - col
ENDIF
        jmp     dda_emit
%endmacro

; extern "C" void asm_view_dda(const WallMaps *w, const TrigTables AUX *t,
;                              const CameraTables *c, i32 x, i32 y,
;                              i32 angle, View *v)
; The POV is inside the map, 0 <= x, y < 4096.
PROC    view_dda FAR w:word, t:word, c:word, x:dword, y:dword, angle:dword, v:word
        USES    ebp, ebx, esi, edi
        mov     bx,[word angle]         ; bx = &t->...[angle] - TrigTables field
        mov     [view_angle],bx
        shl     bx,TRIG_SHIFT
        add     bx,[t]
        mov     eax,[fs:bx+TrigTables.cosine] ; dir_x = (cos + 2^13) >> 14
        add     eax,FIX30_TO_16_HALF
        sar     eax,FIX30_TO_16
        mov     [dir_x],eax
        mov     eax,[fs:bx+TrigTables.sine] ; dir_y = (sin + 2^13) >> 14
        add     eax,FIX30_TO_16_HALF
        sar     eax,FIX30_TO_16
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
        shr     cx,CELL_BITS
        add     ax,cx
        mov     dx,[w]                  ; dda_w = w
        mov     [dda_w],dx
        add     ax,dx
        mov     [cell0],ax
        mov     ax,[c]                  ; dda_c = c, dda_v = v (bp is delta_x in the loop)
        mov     [dda_c],ax
        mov     ax,[v]
        mov     [dda_v],ax
        xor     edi,edi                 ; i = 0
; each column: its direction, the four distances, then its quadrant's walk;
; edi = i throughout
dda_column:
        movzx   ebx,[word dda_c]        ; ecx = cam16 = c->camera[i]
        mov     ecx,[ebx+edi*4+CameraTables.camera]
        mov     eax,[dir_y]             ; eax = (dir_y * cam16 + 0x8000) >> 16
        imul    ecx
        add     eax,FIX16_HALF
        adc     edx,0
        shrd    eax,edx,FIX16_BITS
        mov     ebx,[dir_x]             ; rdx = dir_x - that
        sub     ebx,eax
        mov     [ray_dx],ebx
        mov     eax,[dir_x]             ; rdy = dir_y + (dir_x * cam16 + 0x8000) >> 16
        imul    ecx
        add     eax,FIX16_HALF
        adc     edx,0
        shrd    eax,edx,FIX16_BITS
        add     eax,[dir_y]
        mov     [ray_dy],eax
        mov     eax,ebx                 ; esi = |rdx|
        cdq
        xor     eax,edx
        sub     eax,edx
        mov     esi,eax
        test    ebx,ebx                 ; units = east ? units_e : units_w
        mov     ebx,[units_w]
        jle     short @@w
        mov     ebx,[units_e]
@@w:    DDA_AXIS 0                      ; ebp = delta_x, side_x
        mov     ebp,ecx
        mov     [side_x],ebx
        mov     eax,[ray_dy]            ; esi = |rdy|
        cdq
        mov     ebx,[units_n]           ; units = south ? units_s : units_n
        test    eax,eax
        jle     short @@n
        mov     ebx,[units_s]
@@n:    xor     eax,edx
        sub     eax,edx
        mov     esi,eax
        DDA_AXIS 1                      ; esi = delta_y, edx = side_y
        mov     esi,ecx
        mov     edx,ebx
        mov     ecx,[side_x]            ; ecx = side_x
        mov     bx,[cell0]              ; bx = &xwall[map_y * 64 + map_x]
        xor     al,al                   ; f = 0
        cmp     [dword ray_dx],0        ; the quadrant's walk: east or west,
        jle     dda_west
        cmp     [dword ray_dy],0        ;   south or north
        jle     dda_en
        DDA_QUAD es,1,1
dda_en: DDA_QUAD en,1,0
dda_west:
        cmp     [dword ray_dy],0        ; west: south or north
        jle     dda_wn
        DDA_QUAD ws,0,1
dda_wn: DDA_QUAD wn,0,0

; nothing hit: style 0, texcol 0, side 0, d = MAX_DISTANCE - 1
dda_void:
        xor     cx,cx                   ; style 0, side 0
        xor     dl,dl                   ; texcol 0
        mov     si,MAX_DISTANCE-1       ; d = MAX_DISTANCE - 1
        jmp     short dda_store
; the column's end (finish_column): cl = style, dl = texcol, ch = side,
; esi = perp (16.16)
dda_emit:
        add     esi,FIX16_HALF          ; d = (perp + 0x8000) >> 16, clamped
        shr     esi,FIX16_BITS
        cmp     esi,MIN_DISTANCE        ; d < MIN_DISTANCE: MIN_DISTANCE
        jae     short @@min
        mov     si,MIN_DISTANCE
@@min:  cmp     esi,MAX_DISTANCE-1      ; d >= MAX_DISTANCE: MAX_DISTANCE - 1
        jbe     short dda_store
        mov     si,MAX_DISTANCE-1
dda_store:
        movzx   ebx,[word dda_c]        ; qa = angle + c->quarter[i]
        mov     ax,[ebx+edi*2+CameraTables.quarter]
        add     ax,[view_angle]
        WRAP    ax,ANGLES               ; qa to 0..ANGLES-1
        movzx   ebx,[word dda_v]        ; bx = &v->slice[i]
        lea     bx,[ebx+edi*Slice_size+View.slice]
        mov     [bx+Slice.style],cl     ; style, texcol, distance, angle
        mov     [bx+Slice.texcol],dl
        mov     [bx+Slice.distance],si
        mov     [bx+Slice.angle],ax
        mov     [bx+Slice.side],ch      ; side, pad 0
        mov     [byte bx+Slice.pad],0
        inc     di                      ; ++i
        cmp     di,VIEW_W
        jb      dda_column
        RET
ENDP    view_dda

        END
