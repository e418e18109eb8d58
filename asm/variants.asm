; variants.asm -- the 386 versions of the precision variants' GenViews
; (src/variants/variants.cpp: gen_view_dda, gen_view_fine; float.cpp:
; gen_view_float, 387 code), bit-exact to the C++.  The wall maps, the View and the camera tables are in DGROUP
; (DS); the trig tables (dda) or the fine tables (fine) in FS (AUX).
;
; Where they differ from the C++ in *how* (never in what):
;  * dda: xwall and ywall share one cell pointer (xwall[row * 64 + k],
;    ywall[k * 64 + column]: both are map_y * 64 + map_x, plus 1 east or
;    64 south), and each quadrant has its own walk (DDA_QUAD): the steps
;    and the faces' offsets are constants.  The C++'s test side >= FAR_LIMIT before a boundary is not
;    made: the larger direction component is at least 46000 (|dir| = 1, the
;    plane at right angles), so that axis's 65 boundaries lie within 65 *
;    2^38 / 46000 < 2^29 = FAR_LIMIT and its map border (EDGE) ends the walk
;    first; the other axis is looked at only while its side is smaller.
;  * dda: the texture column comes from (pov + the high dword of perp * r)
;    & 255, the bits 16..23 of the C++'s cross without forming it, less the
;    face's start & 255 (DDA_COLUMN).
;  * fine: the major and minor walks test the map bounds at every boundary
;    (as the C++) and need no count: the stepping axis meets EDGE on the map
;    border within 65 boundaries.  The minor walk keeps its remainder less
;    the tangent (rest - t, unsigned): the add's carry is rest + r >= t.
;  * float: the caller (src/dos/routines.cpp) has set the 387 to 53-bit
;    precision, round to nearest (plat::fpu_double), so every fadd, fmul and
;    fdiv here rounds as the C++'s double does; the same operations in the
;    same order give the same bits, whatever stays in the 80-bit stack.
;    Doubles become integers by FIST with rounding down (the control word's
;    RC 01b for that one instruction), the C++ truncating: they are the same
;    for the values >= 0 converted, and a cross in [-1, 0) gives -1, which the
;    unsigned range check (u32)n < WORLD then turns away as the C++'s c >= 0
;    does.  The walks need no count: the map border (k = 0, 64) is EDGE.
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        P387
        INCLUDE "layout.inc"            ; VIEW_W CELL ..., Slice View TrigTables WallMaps FineTables CameraTables

        PUBLIC  asm_view_dda
        PUBLIC  asm_view_fine
        PUBLIC  asm_view_float
        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)

FAR_LIMIT   EQU 20000000h               ; 8192 units in 16.16: beyond any ray inside the map
CROSS_LIMIT EQU WORLD*10000h            ; (u32)cross must stay below: 16.16 world units

        DATASEG
half            dq 0.5                  ; float: the 0.5 of o = (2i - 239) * 0.5 and of rounding

        UDATASEG                        ; qwords, then dwords: aligned
fl_c            dq ?                    ; float: c = cos(angle) (double)
fl_s            dq ?                    ; float: s = sin(angle)
fl_focal        dq ?                    ; float: focal = 120 / tan 30
fl_fc           dq ?                    ; float: focal * c
fl_fs           dq ?                    ; float: focal * s
fl_dx           dq ?                    ; float: the column's dx = fc - o * s
fl_dy           dq ?                    ; float: dy = fs + o * c
fl_t0           dq ?                    ; float: the XZ hit's t
fl_t1           dq ?                    ; float: the YZ hit's t
fl_x            dd ?                    ; float: x
fl_y            dd ?                    ; float: y
fl_o2           dd ?                    ; float: 2i - (VIEW_W - 1)
fl_num          dd ?                    ; float, the walk's: k * 64 - p
fl_n            dd ?                    ; float: a FIST's integer
fl_n0           dd ?                    ; float: the XZ hit's (int) cross
dir_x           dd ?                    ; dda: fix16_16 cos(angle)
dir_y           dd ?                    ; dda: fix16_16 sin(angle)
ray_dx          dd ?                    ; dda: rdx, the column's direction
ray_dy          dd ?                    ; dda: rdy
units_e         dd ?                    ; dda: 64 - (x & 63), to the first x boundary east
units_w         dd ?                    ; dda: x & 63, west
units_s         dd ?                    ; dda: 64 - (y & 63), south
units_n         dd ?                    ; dda: y & 63, north
side_x          dd ?                    ; dda: to the first x boundary
pov_x16         dd ?                    ; fine: x << 16
pov_y16         dd ?                    ; fine: y << 16
angle4          dd ?                    ; fine: 4 * angle
fine_a          dd ?                    ; fine: the column's ray, 0..FINE_ANGLES-1
t_val           dd ?                    ; fine: t, the major tangent (12.20, >= 1)
kx4             dd ?                    ; fine: 4 * kx (tan_q, sec_q index)
ky4             dd ?                    ; fine: 4 * ky
cur_base        dd ?                    ; fine, the walk's: the POV's cross coordinate << 16
cur_bias        dd ?                    ;   -1 toward negative cross, else 0
cur_dir         dd ?                    ;   +1 or -1: the cross's direction
minor_q         dd ?                    ;   the minor walk's +-(2^42 / t)
minor_rest      dd ?                    ;   its first remainder less t
hx_cross        dd ?                    ; fine: the XZ hit's cross
hy_cross        dd ?                    ; fine: the YZ hit's cross
lx              dd ?                    ; fine: the XZ hit's length (16.16)
fine_units      dd 4 dup (?)            ; fine: to the first boundary west, east, north, south
fine_map        dw 4 dup (?)            ; fine: &xwall[k] west, east; &ywall[k * 64] north, south
cur_dk          dw ?                    ; fine, the walk's map step: +-1 (XZ), +-64 (YZ)
hx_map          dw ?                    ; fine: &xwall[k] of the XZ hit
hy_map          dw ?                    ; fine: &ywall[k * 64] of the YZ hit
wall_base       dw ?                    ; fine: w
offset_ptr      dw ?                    ; fine: &f->offset[i]
cos_ptr         dw ?                    ; fine: &f->view_cos[i]
cell0           dw ?                    ; dda: w + (y >> 6) * 64 + (x >> 6)
dda_w           dw ?                    ; dda: w (a hit's cell is its pointer less w)
dda_c           dw ?                    ; dda: c
dda_v           dw ?                    ; dda: v
cam_ptr         dw ?                    ; &c->camera[i]
quarter_ptr     dw ?                    ; &c->quarter[i]
slice_ptr       dw ?                    ; &v->slice[i]
columns_left    dw ?                    ; columns still to cast
view_angle      dw ?                    ; the POV's angle
pov_x_lo        db ?                    ; dda: x & 255: the texture column's base
pov_y_lo        db ?                    ; dda: y & 255
east            db ?                    ; fine: the column faces east (1) or not (0)
south           db ?                    ; fine: south (1) or not
hx_face         db ?                    ; fine, float: the XZ hit's face (0: none)
fl_pos0         db ?                    ; float: dx > 0
fl_pos1         db ?                    ; float: dy > 0
cw_near         dw ?                    ; float: the 387 control word as the caller set it
cw_down         dw ?                    ; float: the same, rounding down (FIST = floor)
far_entry       dw 2 dup (?)            ; the near entries' CALL FAR target: offset, segment

; The near entries C++ calls (in .text): each calls its routine in the
; variants segment (CODESEG variants, src/dos/raycastr.ld: the paragraphs
; right after .text, __variants_paras from CS) far, the arguments in place.
        CODESEG
%macro NEAR_ENTRY 2                     ; %1: the C++ name, %2: the FAR PROC
PROC    %1
        mov     [word far_entry],%2     ; far_entry = CS + __variants_paras : %2
        mov     ax,cs
        add     ax,__variants_paras
        mov     [word far_entry+2],ax
        call    far [far_entry]         ; %2(the same arguments)
        RET
ENDP    %1
%endmacro
        NEAR_ENTRY asm_view_dda, view_dda
        NEAR_ENTRY asm_view_fine, view_fine
        NEAR_ENTRY asm_view_float, view_float

        CODESEG variants

; ---- both ----------------------------------------------------------------

; si = d = esi (a distance >= 0) clamped to MIN_DISTANCE..MAX_DISTANCE-1.
PROC    clamp_distance NEAR
        cmp     esi,MIN_DISTANCE        ; d < MIN_DISTANCE: MIN_DISTANCE
        jae     short @@min
        mov     si,MIN_DISTANCE
@@min:  cmp     esi,MAX_DISTANCE-1      ; d >= MAX_DISTANCE: MAX_DISTANCE - 1
        jbe     short @@d
        mov     si,MAX_DISTANCE-1
@@d:    RET
ENDP    clamp_distance

; store_slice with angle qa = view_angle + quarter[i] (quarter_ptr),
; wrapped to 0..ANGLES-1 as the C++ wraps it; quarter_ptr to the next column.
PROC    store_quartered NEAR
        mov     di,[quarter_ptr]        ; qa = angle + quarter[i]
        mov     ax,[di]
        add     ax,[view_angle]
        jns     short @@pos             ; qa < 0: qa += ANGLES
        add     ax,ANGLES
@@pos:  cmp     ax,ANGLES               ; qa >= ANGLES: qa -= ANGLES
        jl      short @@qa
        sub     ax,ANGLES
@@qa:   add     [word quarter_ptr],2    ; the next column's quarter
        jmp     store_slice             ; v->slice[i] (its RET is ours)
ENDP    store_quartered

; v->slice[i] = {style bl, texcol dl, d si, angle ax, side bh, 0}; ++i.
PROC    store_slice NEAR
        mov     di,[slice_ptr]          ; di = &v->slice[i]
        mov     [di+Slice.style],bl     ; style, texcol, distance, angle
        mov     [di+Slice.texcol],dl
        mov     [di+Slice.distance],si
        mov     [di+Slice.angle],ax
        mov     [di+Slice.side],bh      ; side, pad 0
        mov     [byte di+Slice.pad],0
        add     [word slice_ptr],Slice_size ; ++i
        RET
ENDP    store_slice

; ---- dda ---------------------------------------------------------------

; ecx = per_cell(m), ebx = first_boundary(units, m) for m = esi = |r|
; (16.16) and units = ebx (0..64), as variants.cpp; %1 names its labels
; (it is written out in the column, no call).  m > 2^9 (the usual case)
; needs no test: units < m, and units * 2^32 / m < 2^29 = FAR_LIMIT.
; Clobbers eax, edx.
%macro DDA_AXIS 1
        cmp     esi,200h                ; m <= 2^9: delta = FAR_LIMIT
        jbe     short dda_far%1
        mov     edx,40h                 ; delta = 2^38 / m (< 2^29)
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
        sar     dl,7                    ; u < 0: -1, u > 63: 0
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
        shl     al,6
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
        add     esi,8000h               ; d = (perp + 0x8000) >> 16, clamped
        shr     esi,16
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
        jns     short @@pos             ; qa < 0: qa += ANGLES
        add     ax,ANGLES
@@pos:  cmp     ax,ANGLES               ; qa >= ANGLES: qa -= ANGLES
        jl      short @@qa
        sub     ax,ANGLES
@@qa:   movzx   ebx,[word dda_v]        ; bx = &v->slice[i]
        lea     bx,[ebx+edi*8+View.slice]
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

; ---- fine --------------------------------------------------------------

; The walk's constants for an XZ (%1 = 0) or YZ (%1 = 1) walk: cur_base,
; cur_bias, cur_dir, cur_dk; eax = units to the first boundary, di = its
; map pointer.
%macro FINE_SET 1
PROC    fine_set%1 NEAR
IF %1 = 0
        movzx   ebx,[byte south]        ; the cross (y) runs forward when south
        mov     eax,[pov_y16]           ; base = y << 16
ELSE
        movzx   ebx,[byte east]         ; the cross (x) runs forward when east
        mov     eax,[pov_x16]           ; base = x << 16
ENDIF
        mov     [cur_base],eax
        lea     eax,[ebx-1]             ; bias = forward ? 0 : -1
        mov     [cur_bias],eax
        lea     eax,[ebx*2-1]           ; dir = forward ? 1 : -1
        mov     [cur_dir],eax
IF %1 = 0
        movzx   ebx,[byte east]         ; the boundaries run east or west
        lea     eax,[ebx*2-1]           ; dk = east ? 1 : -1
ELSE
        movzx   ebx,[byte south]        ; the boundaries run south or north
        mov     eax,ebx                 ; dk = south ? 64 : -64
        shl     eax,7
        sub     eax,MAP_CELLS
        add     bl,2                    ; north, south: entries 2, 3
ENDIF
        mov     [cur_dk],ax
        mov     eax,[fine_units+ebx*4]  ; eax = units, di = &map[k] of the first boundary
        mov     di,[fine_map+ebx*2]
        RET
ENDP    fine_set%1
%endmacro
        FINE_SET 0
        FINE_SET 1

; A walk's end: al = the face met (EDGE: nothing); esi = the cross its
; texture column is taken from (face_column): cross - bias, or the walked
; cross where that is exactly on the line.  Returns from the walk.
fine_hit:
        cmp     al,EDGE                 ; EDGE: nothing
        je      short fine_none
        sub     esi,[cur_bias]          ; the hit's own cross = cross - bias, unless that
        test    esi,CELL_FRACTION       ;   is exactly on the line: toward negative cross
        jnz     short @@own             ;   the far end of the face below it, whose last
        add     esi,[cur_bias]          ;   column the walked cross gives
@@own:  RET
fine_none:
        xor     al,al                   ; f = 0
        RET

; The walk's line offset bx from the cross esi (inside the map): XZ (%1 =
; 0) (cross >> 22) * 64, YZ (cross >> 22).
%macro FINE_LINE 1
IF %1 = 0
        shld    ebx,esi,16              ; bx = cross >> 16
        and     bl,0C0h                 ; bx = (cross >> 22) * MAP_CELLS
ELSE
        shld    ebx,esi,10              ; bx low 10 bits = cross >> 22
        and     bx,MAP_CELLS-1          ; bx = cross >> 22
ENDIF
%endmacro

; One boundary of a fine walk (major_walk, minor_walk): leaves for
; fine_none once the cross is outside the map, for fine_hit on a face
; (al), else k += dk.  %1 = the walk's axis (FINE_LINE).
%macro FINE_PROBE 1
        cmp     esi,CROSS_LIMIT         ; if ((u32)cross >= LIMIT): nothing
        jae     fine_none
        FINE_LINE %1
        mov     al,[bx+di]              ; f = map[line + k]
        test    al,al
        jnz     fine_hit
        add     di,[cur_dk]             ; k += dk
%endmacro

; The major walk (major_walk) of an XZ (%1 = 0) or YZ (%1 = 1) ray:
; returns al = face (0: none), esi = its cross, di = its boundary.
%macro FINE_MAJOR 1
PROC    fine_major%1 NEAR
        call    fine_set%1              ; the walk's constants, eax = units, di
        mul     [dword t_val]           ; edx:eax = units * t
        shrd    eax,edx,4               ; partial = (units * t) >> 4
        shr     edx,4                   ;   (>= 2^32 or > FAR_LIMIT: FAR_LIMIT)
        jnz     short @@cap
        cmp     eax,FAR_LIMIT
        jbe     short @@part
@@cap:  mov     eax,FAR_LIMIT
@@part: mov     edx,[t_val]             ; step = min(t << 2, FAR_LIMIT)
        cmp     edx,FAR_LIMIT/4
        jb      short @@step
        mov     edx,FAR_LIMIT/4
@@step: shl     edx,2
        cmp     [dword cur_dir],0       ; backward: -partial, -step
        jg      short @@fwd
        neg     eax
        neg     edx
@@fwd:  add     eax,[cur_base]          ; cross = base +- partial + bias
        add     eax,[cur_bias]
        mov     esi,eax
; register map of the walk:
;   esi = cross (16.16)    edx = +-step    ds:di = &map[k]    bx = line offset    al = face
@@walk: FINE_PROBE %1                    ; nothing, a face, or k += dk
        add     esi,edx                 ; cross +-= step
        jmp     @@walk
ENDP    fine_major%1
%endmacro

; The minor walk (minor_walk), as FINE_MAJOR.
%macro FINE_MINOR 1
PROC    fine_minor%1 NEAR
        call    fine_set%1              ; the walk's constants, eax = units, di
        mov     edx,eax                 ; edx:eax = units << 36
        shl     edx,4
        xor     eax,eax
        div     [dword t_val]           ; first = (units << 36) / t (< 2^23: t >= 2^20)
        sub     edx,[t_val]             ; rest - t
        mov     [minor_rest],edx
        mov     esi,eax                 ; esi = first.q
        mov     edx,400h                ; per = 2^42 / t
        xor     eax,eax
        div     [dword t_val]
        mov     ecx,edx                 ; ecx = per.r
        cmp     [dword cur_dir],0       ; backward: -first.q, -per.q
        jg      short @@fwd
        neg     eax
        neg     esi
@@fwd:  mov     [minor_q],eax           ; minor_q = +-per.q
        add     esi,[cur_base]          ; cross = base +- first.q + bias
        add     esi,[cur_bias]
        mov     edx,[minor_rest]        ; edx = rest - t
; register map of the walk:
;   esi = cross (16.16)    edx = rest - t (the carry of + r: rest + r >= t)
;   ecx = per.r    ds:di = &map[k]    bx = line offset    al = face
@@walk: FINE_PROBE %1                    ; nothing, a face, or k += dk
        add     edx,ecx                 ; rest += per.r; carry: rest >= t
        jnc     short @@nc
        sub     edx,[t_val]             ;   rest -= t (kept less t)
        add     esi,[cur_dir]           ;   cross +-= 1
@@nc:   add     esi,[minor_q]           ; cross +-= per.q
        jmp     @@walk
ENDP    fine_minor%1
%endmacro

        FINE_MAJOR 0
        FINE_MAJOR 1
        FINE_MINOR 0
        FINE_MINOR 1

; eax = fine_length = min((|along - pov| * sec + 8) >> 4, 0x7FFFFFFF) for
; eax = along - pov (signed), ebx = &sec_q[k] (FS).
PROC    fine_length NEAR
        cdq                             ; eax = |along - pov|
        xor     eax,edx
        sub     eax,edx
        mul     [dword fs:bx]           ; edx:eax = that * sec
        add     eax,8                   ; + 8
        adc     edx,0
        shrd    eax,edx,4               ; >> 4
        shr     edx,4                   ; >= 2^31: 0x7FFFFFFF
        jnz     short @@cap
        test    eax,eax
        jns     short @@l
@@cap:  mov     eax,7FFFFFFFh
@@l:    RET
ENDP    fine_length

; extern "C" void asm_view_fine(const WallMaps *w, const FineTables AUX *f,
;                               i32 x, i32 y, i32 angle, View *v)
; The POV is inside the map, 0 <= x, y < 4096.
PROC    view_fine FAR w:word, f:word, x:dword, y:dword, angle:dword, v:word
        USES    ebp, ebx, esi, edi
        mov     bp,[f]                  ; fs:bp = f
        mov     ax,bp                   ; offset_ptr = &f->offset[0]
        add     ax,FineTables.offset
        mov     [offset_ptr],ax
        add     ax,FineTables.view_cos-FineTables.offset ; cos_ptr = &f->view_cos[0]
        mov     [cos_ptr],ax
        mov     eax,[angle]             ; angle4 = 4 * angle
        shl     eax,2
        mov     [angle4],eax
        mov     bx,[w]                  ; wall_base = w
        mov     [wall_base],bx
        mov     eax,[x]                 ; pov_x16 = x << 16
        mov     ecx,eax
        shl     eax,16
        mov     [pov_x16],eax
        mov     eax,ecx                 ; west: units = x & 63, &xwall[x >> 6]
        and     eax,CELL-1
        mov     [fine_units],eax
        neg     eax                     ; east: units = 64 - (x & 63), &xwall[(x >> 6) + 1]
        add     eax,CELL
        mov     [fine_units+4],eax
        shr     cx,6
        add     cx,bx
        mov     [fine_map],cx
        inc     cx
        mov     [fine_map+2],cx
        mov     eax,[y]                 ; pov_y16 = y << 16
        mov     ecx,eax
        shl     eax,16
        mov     [pov_y16],eax
        mov     eax,ecx                 ; north: units = y & 63, &ywall[y & ~63]
        and     eax,CELL-1
        mov     [fine_units+8],eax
        neg     eax                     ; south: units = 64 - (y & 63), &ywall[(y & ~63) + 64]
        add     eax,CELL
        mov     [fine_units+12],eax
        and     cx,-CELL
        add     cx,bx
        add     cx,WallMaps.ywall
        mov     [fine_map+4],cx
        add     cx,MAP_CELLS
        mov     [fine_map+6],cx
        mov     ax,[v]                  ; slice_ptr = &v->slice[0]
        mov     [slice_ptr],ax
        mov     [word columns_left],VIEW_W
; each column: its ray, the major then the minor walk, the nearer hit
fine_column:
        mov     si,[offset_ptr]         ; a = 4 * angle + f->offset[i], wrapped to 0..FINE_ANGLES-1
        movsx   eax,[word fs:si]
        add     eax,[angle4]
        jns     short @@a0
        add     eax,FINE_ANGLES
@@a0:   cmp     eax,FINE_ANGLES
        jl      short @@a1
        sub     eax,FINE_ANGLES
@@a1:   mov     [fine_a],eax
        cdq                             ; eax = quadrant, edx = k
        mov     ecx,FINE_Q
        div     ecx
        cmp     al,1                    ; south = quadrant <= 1
        setbe   [south]
        setbe   cl                      ; east = quadrant 0 or 3 = odd quadrant xor south
        xor     cl,al
        and     cl,1
        mov     [east],cl
        test    al,1                    ; kx = quadrant odd ? FINE_Q - 1 - k : k
        jz      short @@kx
        neg     edx
        add     edx,FINE_Q-1
@@kx:   lea     eax,[edx*4]             ; kx4 = 4 kx, ky4 = 4 (FINE_Q - 1 - kx)
        mov     [kx4],eax
        neg     eax
        add     eax,(FINE_Q-1)*4
        mov     [ky4],eax
        cmp     edx,FINE_Q/2            ; kx >= FINE_Q / 2: XZ is the major walk
        jb      short @@yz
        mov     si,[word kx4]           ; t = tan_q[kx]
        mov     eax,[fs:bp+si+FineTables.tan_q]
        mov     [t_val],eax
        call    fine_major0             ; hx = major XZ
        mov     [hx_face],al
        mov     [hx_cross],esi
        mov     [hx_map],di
        call    fine_minor1             ; hy = minor YZ
        jmp     short @@both
@@yz:   mov     si,[word ky4]           ; t = tan_q[ky]
        mov     eax,[fs:bp+si+FineTables.tan_q]
        mov     [t_val],eax
        call    fine_major1             ; hy = major YZ
        mov     [hy_cross],esi          ; keep hy: face, cross, boundary
        mov     [hy_map],di
        push    ax
        call    fine_minor0             ; hx = minor XZ
        mov     [hx_face],al
        mov     [hx_cross],esi
        mov     [hx_map],di
        pop     ax
        mov     esi,[hy_cross]
        mov     di,[hy_map]
@@both: mov     [hy_cross],esi          ; hy: cl = face, hy_cross, hy_map
        mov     [hy_map],di
        mov     cl,al
; the lengths lx, ly (0xFFFFFFFF: no hit); the nearer wins, ties to XZ
        mov     [dword lx],-1           ; lx = no hit
        cmp     [byte hx_face],0
        je      short @@nolx
        movzx   eax,[word hx_map]            ; along - x = 64 * (&xwall[k] - w) - x
        sub     ax,[wall_base]
        shl     eax,6
        sub     eax,[x]
        mov     si,[word kx4]           ; lx = fine_length(.., sec_q[kx])
        lea     bx,[bp+si+FineTables.sec_q]
        call    fine_length
        mov     [lx],eax
@@nolx: mov     edi,-1                  ; edi = ly = no hit
        test    cl,cl
        jz      short @@noly
        movzx   eax,[word hy_map]            ; along - y = &ywall[k * 64] - (w + ywall) - y
        sub     ax,[wall_base]
        sub     ax,WallMaps.ywall
        sub     eax,[y]
        mov     si,[word ky4]           ; ly = fine_length(.., sec_q[ky])
        lea     bx,[bp+si+FineTables.sec_q]
        call    fine_length
        mov     edi,eax
@@noly: mov     bl,[hx_face]            ; hx and lx <= ly: XZ wins
        test    bl,bl
        jz      short @@hy
        mov     eax,[lx]
        cmp     eax,edi
        ja      short @@hy
        mov     dl,[byte hx_cross+2]    ; col = (cross >> 16) & 63, east ? col : 63 - col
        and     dl,TEX-1
        cmp     [byte east],0
        jne     short @@xcol
        xor     dl,TEX-1
@@xcol: xor     bh,bh                   ; side 0
        jmp     short @@perp
@@hy:   mov     bl,cl                   ; hy: YZ wins
        test    bl,bl
        jz      short @@void
        mov     eax,edi                 ; len = ly
        mov     dl,[byte hy_cross+2]    ; col = (cross >> 16) & 63, south ? 63 - col : col
        and     dl,TEX-1
        cmp     [byte south],0
        je      short @@ycol
        xor     dl,TEX-1
@@ycol: mov     bh,1                    ; side 1
@@perp: mov     ch,dl                   ; ch = col (the multiply takes edx)
        mov     si,[cos_ptr]            ; d = ((u64)len * view_cos[i] + 2^45) >> 46, clamped
        mul     [dword fs:si]
        add     edx,2000h
        shr     edx,14
        mov     esi,edx
        mov     dl,ch                   ; dl = col
        call    clamp_distance
        jmp     short @@angle
@@void: xor     bx,bx                   ; nothing: style 0, side 0, texcol 0, d = MAX_DISTANCE - 1
        xor     dl,dl
        mov     si,MAX_DISTANCE-1
@@angle:
        mov     eax,[fine_a]            ; angle = ((a + 2) >> 2) % ANGLES
        add     eax,2
        shr     eax,2
        cmp     ax,ANGLES
        jb      short @@store
        xor     ax,ax
@@store:
        call    store_slice
        add     [word offset_ptr],2     ; ++i
        add     [word cos_ptr],4
        dec     [word columns_left]
        jnz     fine_column
        RET
ENDP    view_fine

; ---- float -------------------------------------------------------------

; The walk (axis in float.cpp) of an XZ (%1 = 0: p = x, q = y, dp = dx, dq
; = dy, xwall) or YZ (%1 = 1: p = y, q = x, dp = dy, dq = dx, ywall) ray:
; returns al = face (0: none), edx = (int) the hit's cross, fl_t%1 = its t;
; fl_pos%1 = dp > 0.  The 387 stack is as it was.
%macro FLOAT_WALK 1
PROC    float_walk%1 NEAR
IF %1 = 0
        fld     [qword fl_dx]           ; st0 = dp = dx
ELSE
        fld     [qword fl_dy]           ; st0 = dp = dy
ENDIF
        ftst                            ; dp against 0
        fnstsw  ax
        sahf                            ; ZF: dp == 0, CF: dp < 0
        seta    [fl_pos%1]              ; fl_pos = dp > 0
        je      @@flat                  ; dp == 0: nothing
        fld1                            ; st0 = 1, st1 = dp
        fdivrp  st1,st0                 ; st0 = inv = 1.0 / dp
IF %1 = 0
        fld     [qword fl_dy]           ; st0 = dq, st1 = inv
ELSE
        fld     [qword fl_dx]
ENDIF
        ftst                            ; dq against 0
        fnstsw  ax
        sahf
        setb    dl                      ; dl = dq < 0
IF %1 = 0
        fild    [dword fl_y]            ; st0 = q, st1 = dq, st2 = inv
        mov     ecx,[fl_x]              ; ecx = p
ELSE
        fild    [dword fl_x]
        mov     ecx,[fl_y]
ENDIF
        mov     di,cx                   ; di = k = p >> 6 (dp < 0)
        shr     di,6
        and     ecx,CELL-1              ; num = k * 64 - p = -(p & 63)
        neg     ecx
        mov     ebp,-CELL               ; num's step: -64
IF %1 = 0
        mov     si,-1                   ; k's step in xwall[line * 64 + k]: -1
ELSE
        mov     si,-MAP_CELLS           ;   in ywall[k * 64 + line]: -64
ENDIF
        cmp     [byte fl_pos%1],0       ; dp > 0: k = (p >> 6) + 1, num = 64 - (p & 63), steps +
        je      short @@back
        inc     di
        add     ecx,CELL
        neg     ebp
        neg     si
@@back:
IF %1 = 0
        add     di,[wall_base]          ; ds:di = &xwall[k]
ELSE
        shl     di,6                    ; ds:di = &ywall[k * 64]
        add     di,[wall_base]
        add     di,WallMaps.ywall
ENDIF
; register map of the walk:
;   387: st0 = q    st1 = dq    st2 = inv        ecx = num = k * 64 - p    ebp = its step +-64
;   ds:di = &map[k * boundary stride]    si = its step    dl = dq < 0    bx = line * line stride
@@walk: mov     [fl_num],ecx            ; t = num * inv
        fild    [dword fl_num]
        fmul    st0,st3
        fld     st0                     ; c = q + t * dq: st0 = c, st1 = t
        fmul    st0,st3
        fadd    st0,st2
        fldcw   [cw_down]               ; n = floor(c) (= (int) c for c >= 0)
        fist    [dword fl_n]
        fldcw   [cw_near]
        mov     eax,[fl_n]              ; !(c >= 0 && c < WORLD): nothing
        cmp     eax,WORLD
        jae     short @@out
        mov     bx,ax                   ; bx = line * line stride, line = n >> 6
IF %1 = 0
        and     bx,-CELL                ;   XZ: (n >> 6) * MAP_CELLS (MAP_CELLS = CELL)
ELSE
        shr     bx,6                    ;   YZ: n >> 6
ENDIF
        test    al,CELL-1               ; dq < 0 && c == line * 64: the cell below
        jnz     short @@look
        test    dl,dl
        jz      short @@look
        ficom   [dword fl_n]            ; c == n: on the line
        fnstsw  ax
        sahf
        jne     short @@look
IF %1 = 0
        sub     bx,MAP_CELLS            ; --line; line < 0: nothing
ELSE
        sub     bx,1
ENDIF
        jb      short @@out
        dec     [dword fl_n]            ; --cross: the far end of the face below, its last unit
@@look: fstp    st0                     ; st0 = t, st1 = q
        mov     al,[bx+di]              ; f = map[line * line stride + k * boundary stride]
        test    al,al
        jnz     short @@hit
        fstp    st0                     ; st0 = q
        add     di,si                   ; ++k or --k
        add     ecx,ebp                 ; num +-= 64
        jmp     @@walk
@@hit:  fstp    [qword fl_t%1]          ; the hit's t; st0 = q
        fcompp                          ; pop q, dq, inv
        fstp    st0
        mov     edx,[fl_n]              ; edx = (int) cross
        cmp     al,EDGE                 ; EDGE: nothing
        jne     short @@ret
        xor     al,al
@@ret:  RET
@@out:  fcompp                          ; pop c, t, q, dq, inv
        fcompp
@@flat: fstp    st0                     ; pop dp (or inv)
        xor     al,al                   ; nothing
        RET
ENDP    float_walk%1
%endmacro
        FLOAT_WALK 0
        FLOAT_WALK 1

; extern "C" void asm_view_float(const WallMaps *w, i32 x, i32 y, i32 angle,
;     View *v, const i16 *quarter, u64 cos_bits, u64 sin_bits, u64 focal_bits)
; quarter: camera_tables()->quarter; the u64s: float_frame's doubles.  The
; 387 is at 53-bit precision, rounding to nearest (the caller).
PROC    view_float FAR w:word, x:dword, y:dword, angle:dword, v:word, quarter:word, cos_lo:dword, cos_hi:dword, sin_lo:dword, sin_hi:dword, focal_lo:dword, focal_hi:dword
        USES    ebp, ebx, esi, edi
        fnstcw  [cw_near]               ; cw_down = the caller's control word, RC = 01b (down)
        mov     ax,[cw_near]
        or      ah,4
        mov     [cw_down],ax
        fld     [qword cos_lo]          ; fl_c = c, fl_s = s, fl_focal = focal
        fstp    [qword fl_c]
        fld     [qword sin_lo]
        fstp    [qword fl_s]
        fld     [qword focal_lo]
        fst     [qword fl_focal]
        fld     st0                     ; fl_fc = focal * c
        fmul    [qword fl_c]
        fstp    [qword fl_fc]
        fmul    [qword fl_s]            ; fl_fs = focal * s
        fstp    [qword fl_fs]
        mov     eax,[x]                 ; fl_x = x, fl_y = y
        mov     [fl_x],eax
        mov     eax,[y]
        mov     [fl_y],eax
        mov     ax,[word angle]         ; the POV's angle
        mov     [view_angle],ax
        mov     ax,[w]                  ; wall_base = w
        mov     [wall_base],ax
        mov     ax,[quarter]            ; quarter_ptr = &quarter[0]
        mov     [quarter_ptr],ax
        mov     ax,[v]                  ; slice_ptr = &v->slice[0]
        mov     [slice_ptr],ax
        mov     [dword fl_o2],1-VIEW_W  ; 2i - (VIEW_W - 1), i = 0
; each column: D = (fc - o * s, fs + o * c), the two walks, the nearer hit
float_column:
        fild    [dword fl_o2]           ; o = (2i - (VIEW_W - 1)) * 0.5
        fmul    [qword half]
        fld     st0                     ; dx = fc - o * s
        fmul    [qword fl_s]
        fsubr   [qword fl_fc]
        fstp    [qword fl_dx]
        fmul    [qword fl_c]            ; dy = fs + o * c
        fadd    [qword fl_fs]
        fstp    [qword fl_dy]
        call    float_walk0             ; hx: XZ
        mov     [hx_face],al
        mov     [fl_n0],edx
        call    float_walk1             ; hy: YZ; bl = hy.face, bh = hx.face
        mov     bl,al
        mov     bh,[hx_face]
        test    bh,bh                   ; on_x = hx.face && (!hy.face || hx.t <= hy.t)
        jz      short @@hy
        test    bl,bl
        jz      short @@hx
        fld     [qword fl_t0]           ; hx.t against hy.t
        fcomp   [qword fl_t1]
        fnstsw  ax
        sahf
        ja      short @@hy              ; hx.t > hy.t: YZ
@@hx:   mov     bl,bh                   ; style = hx.face, side 0
        xor     bh,bh
        mov     dl,[byte fl_n0]         ; col = cross & 63, !(dx > 0): 63 - col
        and     dl,TEX-1
        cmp     [byte fl_pos0],0
        jne     short @@xcol
        xor     dl,TEX-1
@@xcol: fld     [qword fl_t0]           ; st0 = t
        jmp     short @@perp
@@hy:   test    bl,bl                   ; no hit at all
        jz      short @@void
        mov     bh,1                    ; style = hy.face, side 1
        and     dl,TEX-1                ; col = cross & 63, dy > 0: 63 - col
        cmp     [byte fl_pos1],0
        je      short @@ycol
        xor     dl,TEX-1
@@ycol: fld     [qword fl_t1]           ; st0 = t
@@perp: fmul    [qword fl_focal]        ; d = (int)(t * focal + 0.5) (>= 0), clamped
        fadd    [qword half]
        fldcw   [cw_down]
        fistp   [dword fl_n]
        fldcw   [cw_near]
        mov     esi,[fl_n]
        call    clamp_distance
        jmp     short @@angle
@@void: xor     bx,bx                   ; nothing: style 0, side 0, texcol 0, d = MAX_DISTANCE - 1
        xor     dl,dl
        mov     si,MAX_DISTANCE-1
@@angle:
        call    store_quartered         ; v->slice[i], angle + quarter[i]
        add     [dword fl_o2],2         ; ++i
        cmp     [dword fl_o2],VIEW_W+1  ; i < VIEW_W: 2i - (VIEW_W - 1) < VIEW_W + 1
        jl      float_column
        RET
ENDP    view_float

        END
