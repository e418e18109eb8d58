; fine.asm -- the 386 version of the fine variant's GenView
; (src/variants/fine.cpp: gen_view_fine), bit-exact to the C++.  The wall
; maps and the View are in DGROUP (DS); the fine tables in FS (AUX).
;
; Where it differs from the C++ in *how* (never in what): the major and
; minor walks test the map bounds at every boundary (as the C++) and need
; no count: the stepping axis meets EDGE on the map border within 65
; boundaries.  The minor walk keeps its remainder less the tangent (rest -
; t, unsigned): the add's carry is rest + r >= t.
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; VIEW_W CELL ..., Slice View WallMaps FineTables
        INCLUDE "variants.inc"          ; NEAR_ENTRY, WRAP, CLAMP_DISTANCE, STORE_SLICE

        PUBLIC  asm_view_fine
        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)

        UDATASEG                        ; dwords, then words: aligned
pov_x16         dd ?                    ; x << 16
pov_y16         dd ?                    ; y << 16
angle4          dd ?                    ; 4 * angle
fine_a          dd ?                    ; the column's ray, 0..FINE_ANGLES-1
t_val           dd ?                    ; t, the major tangent (12.20, >= 1)
kx4             dd ?                    ; 4 * kx (tan_q, sec_q index)
ky4             dd ?                    ; 4 * ky
cur_base        dd ?                    ; the walk's: the POV's cross coordinate << 16
cur_bias        dd ?                    ;   -1 toward negative cross, else 0
cur_dir         dd ?                    ;   +1 or -1: the cross's direction
minor_q         dd ?                    ;   the minor walk's +-(2^42 / t)
minor_rest      dd ?                    ;   its first remainder less t
hx_cross        dd ?                    ; the XZ hit's cross
hy_cross        dd ?                    ; the YZ hit's cross
lx              dd ?                    ; the XZ hit's length (16.16)
fine_units:                             ; to the first boundary west, east, north, south
units_w         dd ?
units_e         dd ?
units_n         dd ?
units_s         dd ?
fine_map:                               ; &xwall[k] west, east; &ywall[k * 64] north, south
map_w           dw ?
map_e           dw ?
map_n           dw ?
map_s           dw ?
cur_dk          dw ?                    ; the walk's map step: +-1 (XZ), +-64 (YZ)
hx_map          dw ?                    ; &xwall[k] of the XZ hit
hy_map          dw ?                    ; &ywall[k * 64] of the YZ hit
wall_base       dw ?                    ; w
offset_ptr      dw ?                    ; &f->offset[i]
cos_ptr         dw ?                    ; &f->view_cos[i]
slice_ptr       dw ?                    ; &v->slice[i]
columns_left    dw ?                    ; columns still to cast
far_entry       dd ?                    ; the near entry's CALL FAR target: offset, segment
east            db ?                    ; the column faces east (1) or not (0)
south           db ?                    ; south (1) or not
hx_face         db ?                    ; the XZ hit's face (0: none)

; The near entry C++ calls (in .text), the routine in the variants segment.
        CODESEG
        NEAR_ENTRY asm_view_fine, view_fine

        CODESEG variants
        CLAMP_DISTANCE
        STORE_SLICE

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
        shl     eax,MAP_BITS+1
        sub     eax,MAP_CELLS
        add     bl,(units_n-fine_units)/DWORD_BYTES ; north, south: entries 2, 3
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
        shld    ebx,esi,FIX16_BITS      ; bx = cross >> 16
        and     bl,-CELL                ; bx = (cross >> 22) * MAP_CELLS
ELSE
        shld    ebx,esi,DWORD_BITS-CROSS_CELL_SHIFT ; bx low 10 bits = cross >> 22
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
        shrd    eax,edx,FIX20_TO_16     ; partial = (units * t) >> 4
        shr     edx,FIX20_TO_16         ;   (>= 2^32 or > FAR_LIMIT: FAR_LIMIT)
        jnz     short @@cap
        cmp     eax,FAR_LIMIT
        jbe     short @@part
@@cap:  mov     eax,FAR_LIMIT
@@part: mov     edx,[t_val]             ; step = min(t << 2, FAR_LIMIT)
        cmp     edx,FAR_LIMIT>>(CELL_BITS-FIX20_TO_16)
        jb      short @@step
        mov     edx,FAR_LIMIT>>(CELL_BITS-FIX20_TO_16)
@@step: shl     edx,CELL_BITS-FIX20_TO_16 ; (64 t in 16.16)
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
        shl     edx,FIX20_TO_16
        xor     eax,eax
        div     [dword t_val]           ; first = (units << 36) / t (< 2^23: t >= 2^20)
        sub     edx,[t_val]             ; rest - t
        mov     [minor_rest],edx
        mov     esi,eax                 ; esi = first.q
        mov     edx,(CELL*FIX16_ONE)>>(DWORD_BITS-FIX20_BITS) ; per = 2^42 / t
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
        add     eax,FIX20_TO_16_HALF    ; + 8
        adc     edx,0
        shrd    eax,edx,FIX20_TO_16     ; >> 4
        shr     edx,FIX20_TO_16         ; >= 2^31: 0x7FFFFFFF
        jnz     short @@cap
        test    eax,eax
        jns     short @@l
@@cap:  mov     eax,INT32_MAX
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
        shl     eax,FINE_BITS
        mov     [angle4],eax
        mov     bx,[w]                  ; wall_base = w
        mov     [wall_base],bx
        mov     eax,[x]                 ; pov_x16 = x << 16
        mov     ecx,eax
        shl     eax,FIX16_BITS
        mov     [pov_x16],eax
        mov     eax,ecx                 ; west: units = x & 63, &xwall[x >> 6]
        and     eax,CELL-1
        mov     [units_w],eax
        neg     eax                     ; east: units = 64 - (x & 63), &xwall[(x >> 6) + 1]
        add     eax,CELL
        mov     [units_e],eax
        shr     cx,CELL_BITS
        add     cx,bx
        mov     [map_w],cx
        inc     cx
        mov     [map_e],cx
        mov     eax,[y]                 ; pov_y16 = y << 16
        mov     ecx,eax
        shl     eax,FIX16_BITS
        mov     [pov_y16],eax
        mov     eax,ecx                 ; north: units = y & 63, &ywall[y & ~63]
        and     eax,CELL-1
        mov     [units_n],eax
        neg     eax                     ; south: units = 64 - (y & 63), &ywall[(y & ~63) + 64]
        add     eax,CELL
        mov     [units_s],eax
        and     cx,-CELL
        add     cx,bx
        add     cx,WallMaps.ywall
        mov     [map_n],cx
        add     cx,MAP_CELLS
        mov     [map_s],cx
        mov     ax,[v]                  ; slice_ptr = &v->slice[0]
        mov     [slice_ptr],ax
        mov     [word columns_left],VIEW_W
; each column: its ray, the major then the minor walk, the nearer hit
fine_column:
        mov     si,[offset_ptr]         ; a = 4 * angle + f->offset[i], wrapped to 0..FINE_ANGLES-1
        movsx   eax,[word fs:si]
        add     eax,[angle4]
        WRAP    eax,FINE_ANGLES         ; a to 0..FINE_ANGLES-1
        mov     [fine_a],eax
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
        add     eax,(FINE_Q-1)*DWORD_BYTES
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
        shl     eax,CELL_BITS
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
        mov     dl,[byte hx_cross+FIX16_BITS/BYTE_BITS]    ; col = (cross >> 16) & 63, east ? col : 63 - col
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
        mov     dl,[byte hy_cross+FIX16_BITS/BYTE_BITS]    ; col = (cross >> 16) & 63, south ? 63 - col : col
        and     dl,TEX-1
        cmp     [byte south],0
        je      short @@ycol
        xor     dl,TEX-1
@@ycol: mov     bh,1                    ; side 1
@@perp: mov     ch,dl                   ; ch = col (the multiply takes edx)
        mov     si,[cos_ptr]            ; d = ((u64)len * view_cos[i] + 2^45) >> 46, clamped
        mul     [dword fs:si]
        add     edx,DISTANCE_HALF_HI
        shr     edx,DISTANCE_SHIFT-DWORD_BITS
        mov     esi,edx
        mov     dl,ch                   ; dl = col
        call    clamp_distance
        jmp     short @@angle
@@void: xor     bx,bx                   ; nothing: style 0, side 0, texcol 0, d = MAX_DISTANCE - 1
        xor     dl,dl
        mov     si,MAX_DISTANCE-1
@@angle:
        mov     eax,[fine_a]            ; angle = ((a + 2) >> 2) % ANGLES
        add     eax,FINE_ANGLES/ANGLES/2
        shr     eax,FINE_BITS
        cmp     ax,ANGLES
        jb      short @@store
        xor     ax,ax
@@store:
        call    store_slice
        add     [word offset_ptr],WORD_BYTES ; ++i
        add     [word cos_ptr],DWORD_BYTES
        dec     [word columns_left]
        jnz     fine_column
        RET
ENDP    view_fine

        END
