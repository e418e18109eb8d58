; cast.asm -- the 386 version of gen_view (src/cast.cpp): all 240 columns
; of cast_ray (both rays, the reach-limited second one, ties to XZ, texcol
; reversal) and corrected_distance, bit-exact to the C++.  The wall maps and
; the View are in DGROUP (DS), the trig tables in FS (AUX).
;
; Where it differs from the C++ in *how* (never in what):
;  * the columns are cast in runs of one quadrant (0 < a < 90, 90 < a <
;    180, ...): a 60-degree view holds at most two runs and one axis angle
;    between them.  Each quadrant has its own copy of the column code
;    (macro QUAD), so east/west, south/north, the sign of both steps, the
;    map step and the texcol reversal are constants, not tests; the axis
;    angle (0, 90, 180, 270) casts its one ray with step 0 (CARD).
;  * the second ray, walked only as far as it could still win, wins
;    whenever it hits: steep, |dy| <= (lx - 1) / csc gives ly < lx;
;    shallow, |dx| <= ly / sec gives lx <= ly (ties to XZ).  So no length
;    compare; lx == 0 (steep) skips the second ray (it could only tie, and
;    ties go to XZ).
;  * the walk's cross-axis bounds test is hoisted out of the loop: before
;    walking, the number of boundaries whose cross coordinate is still
;    inside the map is computed with one DIV (IDIV for a negative step), and
;    the walk count is the smaller of that and the reach count (the C++
;    tests every step; cross moves monotonically, so the first step outside
;    ends both the same way).  The C++'s cap of 65 boundaries is not needed:
;    the stepping axis meets EDGE on the map border within 65 boundaries,
;    and the count stays below 65536 (|step| >= 18303 off the axes);
;  * the walk is 6 instructions a boundary: the step is done before the
;    test (the start is biased one step back), SHLD takes the high word,
;    OR tests the face and LOOPZ both counts and leaves on a face;
;  * the distance is clamped with one unsigned compare of d - MIN_DISTANCE.
; No self-modifying code.
BITS 16
CPU 386

global asm_gen_view

ANGLES    equ 1440                      ; engine units, 1/4 degree
ANGLE_90  equ 360
%ifdef RC_VIEW_W                        ; config.h: a benchmark build's view
VIEW_W    equ RC_VIEW_W
%else
VIEW_W    equ 240                       ; columns
%endif
HALF_FOV  equ VIEW_W/2                  ; 30 degrees at 240 columns
CELL      equ 64
TEX       equ 64
MAP_CELLS equ 64
EDGE      equ 0FFh
CROSS_LIMIT equ 4096 << 16              ; (u32)cross must stay below
MAX_LINES equ MAP_CELLS+1               ; boundaries a line crosses
MIN_DISTANCE equ 10
MAX_DISTANCE equ 2048
; offsetof(TrigTables, ...), 1440 i32 per table
XSTEP_Y   equ 2*ANGLES*4
YSTEP_X   equ 3*ANGLES*4
SEC_ABS   equ 4*ANGLES*4
CSC_ABS   equ 5*ANGLES*4
VIEW_COS  equ 6*ANGLES*4
YWALL     equ MAP_CELLS*(MAP_CELLS+1)   ; offsetof(WallMaps, ywall)
COL_SIZE  equ 8                         ; sizeof(Column) {u8 style, u8 texcol, u16 distance, i16 angle, u8 side, u8 pad}
FARTHEST  equ VIEW_W*COL_SIZE           ; offsetof(View, farthest)

section .bss                            ; dwords first: aligned
px16:   resd 1                          ; x << 16
py16:   resd 1                          ; y << 16
kx:     resd 1                          ; 64 * w + x: |along - x| = +-(64 * &xwall[k] - kx)
ky:     resd 1                          ; w->ywall + y: |along - y| = +-(&ywall[k * 64] - ky)
ang32:  resd 1                          ; a, the column's angle (upper half 0: angle, side 0, pad 0)
c1:     resd 1                          ; the first ray's cross
l1:     resd 1                          ; the first ray's length
; per-direction ray blocks, made once a view: {i32 first = |along - pov|;
; u16 &map[k] - dk (the walk steps first); u16 unused}
xe:     resd 2                          ; XZ facing east
xw:     resd 2                          ; XZ facing west
ys:     resd 2                          ; YZ facing south
yn:     resd 2                          ; YZ facing north
tptr:   resw 1                          ; const TrigTables AUX *t
cptr:   resw 1                          ; &v->col[i]
ccos:   resw 1                          ; &t->view_cos[i]
left:   resw 1                          ; columns not yet in a run
cnt:    resw 1                          ; columns left in this run
far_:   resw 1                          ; farthest so far
f1:     resb 1                          ; the first ray's face

section .text

; esi = cross at the ray's first boundary: (pov << 16) + (i32)((i64)first
; * step >> 6).  %1 = block (first), %2 = step table, %3 = pov << 16.
%macro CROSS0 3
        mov     eax,[%1]                ; eax = first = |along - pov|
        imul    dword [fs:bp+%2]        ; edx:eax = first * step
        shrd    eax,edx,6               ; eax = (i32)(that >> 6)
        add     eax,[%3]                ; cross = (pov << 16) + eax
        mov     esi,eax                 ; esi = cross
%endmacro

; Boundaries with cross inside the map: m = (LIMIT - 1 - cross) / step + 1
; (step > 0) or cross / -step + 1 (step < 0); none (jump to %4) when the
; first is outside.  %1 = step sign (1: +), %2 = step table, %3 = 0: ecx =
; m (first ray, reach NO_REACH); 1: ecx = min(ecx, m) (ecx = boundaries
; within reach).  Clobbers eax, edx.
%macro COUNT 4
%if %1
        mov     eax,CROSS_LIMIT-1       ; if ((u32)cross >= LIMIT): none
        sub     eax,esi                 ; eax = LIMIT - 1 - cross
        jb      %4                      ;   (cross > LIMIT - 1)
        cdq                             ; edx = 0 (eax >= 0)
        div     dword [fs:bp+%2]        ; eax = m - 1 = (LIMIT - 1 - cross) / step
%else
        cmp     esi,CROSS_LIMIT         ; if ((u32)cross >= LIMIT): none
        jae     %4                      ;   (cross >= LIMIT or < 0)
        mov     eax,esi                 ; eax = cross (>= 0)
        cdq                             ; edx = 0
        idiv    dword [fs:bp+%2]        ; eax = -(m - 1) = cross / step (truncated, step < 0)
        neg     eax                     ; eax = m - 1
%endif
%if %3
        cmp     ecx,eax                 ; n = min(n, m): n <= m - 1 keeps n
        jbe     short %%keep
%endif
        lea     ecx,[eax+1]             ; n = m
%%keep:
%endmacro

; The walk over cx boundaries from block %1 (its biased map pointer), step
; table %2, %3 = X or Y (which map layout), %4 = dk (map step), %5 = none.
; Leaves al = face (1..16), esi = its cross, di = &map[...] of its boundary.
%macro WALK 5
        sub     esi,[fs:bp+%2]          ; biased one step back (the loop steps first)
        mov     di,[%1+4]               ; di = &map[k] - dk
        xor     al,al                   ; f = 0
%ifidn %3,X
; register map of the walk (walk<MAP_CELLS, 1>):
;   esi = cross (16.16 y)    step = fs:[bp+XSTEP_Y]    ds:di = &xwall[k]
;   dk = %4 (immediate)    cx = boundaries left    bx = line offset (cross >> 22) * 64    al = face
%%walk: add     esi,[fs:bp+%2]          ; cross += step
        add     di,%4                   ; k += dk
        shld    ebx,esi,16              ; bx = cross >> 16 (ebx's high half: don't care)
        and     bl,0C0h                 ; bx = (cross >> 22) * MAP_CELLS
        or      al,[bx+di]              ; f = xwall[line + k]
        loopz   %%walk                  ; f == 0 and boundaries left: next
%else
; register map of the walk (walk<1, MAP_CELLS>):
;   esi = cross (16.16 x)    step = fs:[bp+YSTEP_X]    ds:di = &ywall[k * 64]
;   dk * 64 = %4 (immediate)    cx = boundaries left    bx = column cross >> 22    al = face
%%walk: add     esi,[fs:bp+%2]          ; cross += step
        add     di,%4                   ; k += dk
        shld    ebx,esi,10              ; bx low 10 bits = cross >> 22 (< 64 inside)
        and     bx,MAP_CELLS-1          ; bx = cross >> 22
        or      al,[bx+di]              ; f = ywall[k * 64 + column]
        loopz   %%walk                  ; f == 0 and boundaries left: next
%endif
        test    al,al                   ; f == 0: nothing within reach
        jz      %5                      ;   return 0
        cmp     al,EDGE                 ; f == EDGE: nothing
        je      %5                      ;   return 0
%endmacro

; ecx = lx = (u32)|along - x| * (u32)sec, from di = &xwall[k]; %1 = east.
%macro XLEN 1
        movzx   ecx,di                  ; ecx = &xwall[k]
%if %1
        shl     ecx,6                   ; ecx = along - x = 64 * &xwall[k] - (64 * w + x)
        sub     ecx,[kx]
%else
        imul    ecx,ecx,-CELL           ; ecx = x - along = (64 * w + x) - 64 * &xwall[k]
        add     ecx,[kx]
%endif
        imul    ecx,[fs:bp+SEC_ABS]     ; lx = |along - x| * sec
%endmacro

; ecx = ly = (u32)|along - y| * (u32)csc, from di = &ywall[k * 64]; %1 = south.
%macro YLEN 1
        movzx   ecx,di                  ; ecx = &ywall[along]
%if %1
        sub     ecx,[ky]                ; ecx = along - y = &ywall[along] - (w->ywall + y)
%else
        neg     ecx                     ; ecx = y - along = (w->ywall + y) - &ywall[along]
        add     ecx,[ky]
%endif
        imul    ecx,[fs:bp+CSC_ABS]     ; ly = |along - y| * csc
%endmacro

; The column's end: v->col[i] = {style al, texcol, d, a, side %2, 0} with
; texcol from esi = cross (%1: reversed), d = corrected_distance(ecx =
; length, i), then %3 (stores d, farthest, next column).
%macro EMIT 3
        mov     bx,[cptr]               ; bx = &v->col[i]
        mov     edx,esi                 ; dh = (cross >> 16) & 255
        shr     edx,8                   ;   (edx = cross >> 8)
        and     dh,TEX-1                ; col = (cross >> 16) & 63
%if %1
        xor     dh,TEX-1                ; col = 63 - col
%endif
        mov     dl,al                   ; style, texcol
        mov     [bx],dx                 ; v->col[i].style, .texcol
%if %2
        mov     edx,10000h              ; angle = a, side = 1 (Y wall), pad = 0
        add     edx,[ang32]
%else
        mov     edx,[ang32]             ; angle = a, side = 0 (X wall), pad = 0
%endif
        mov     [bx+4],edx
; corrected_distance: d = ((i64)length * view_cos[i] + 2^45) >> 46, clamped
        mov     si,[ccos]               ; edx:eax = length * t->view_cos[i]
        mov     eax,ecx
        imul    dword [fs:si]
        add     edx,(1 << 13) - (MIN_DISTANCE << 14)  ; + 2^45 (the low half gets 0), - MIN_DISTANCE << 46
        sar     edx,14                  ; edx = d - MIN_DISTANCE = >> 46
        cmp     edx,MAX_DISTANCE-1-MIN_DISTANCE  ; d outside MIN_DISTANCE..MAX_DISTANCE-1: clamp
        ja      short %%clamp
%%d:    add     dx,MIN_DISTANCE         ; d
        jmp     %3
%%clamp:
        sar     edx,31                  ; d < MIN_DISTANCE: 0 - 1, else 0
        not     edx                     ; d < MIN_DISTANCE: 0, else -1
        and     edx,MAX_DISTANCE-1-MIN_DISTANCE  ; MIN_DISTANCE or MAX_DISTANCE - 1 (less MIN_DISTANCE)
        jmp     short %%d
%endmacro

; One quadrant's columns: %1 = q (a in (90q, 90q + 90)), %2 = east,
; %3 = south.  The X step (64 sin/|cos|) has the sign of south, the Y step
; (64 cos/|sin|) that of east; both are non-zero here, and so are sec and csc.
%macro QUAD 3
%if %2
  %define XB xe
%else
  %define XB xw
%endif
%if %3
  %define YB ys
%else
  %define YB yn
%endif
q%1_loop:
        mov     eax,[fs:bp+CSC_ABS]     ; if (csc && csc < sec): steep (csc != 0 here)
        cmp     eax,[fs:bp+SEC_ABS]
        jge     q%1_shallow
; steep: XZ first, then YZ as far as it could still win
        CROSS0  XB,XSTEP_Y,py16         ; hx = ray_xz(..., NO_REACH)
        COUNT   %3,XSTEP_Y,0,q%1_xnone
        WALK    XB,XSTEP_Y,X,(%2*2-1),q%1_xnone
        XLEN    %2                      ; ecx = lx
        mov     [f1],al                 ; keep hx: face, cross, lx
        mov     [c1],esi
        mov     [l1],ecx
        mov     eax,ecx                 ; reach = (lx - 1) / csc; lx == 0: hx wins
        sub     eax,1
        jc      q%1_xwin
        cdq                             ; edx = 0 (lx < 2^31)
        div     dword [fs:bp+CSC_ABS]
        sub     eax,[YB]                ; reach < first: no boundary, hx wins
        jl      q%1_xwin
        shr     eax,6                   ; ecx = (reach - first) / 64 + 1
        lea     ecx,[eax+1]
        CROSS0  YB,YSTEP_X,px16         ; hy = ray_yz(..., reach)
        COUNT   %2,YSTEP_X,1,q%1_xwin
        WALK    YB,YSTEP_X,Y,(%3*128-64),q%1_xwin
        YLEN    %3                      ; ly < lx: hy wins
q%1_ywin_:
        EMIT    %3,1,q%1_store
q%1_xwin:
        mov     al,[f1]                 ; hx wins: its face, cross, lx
        mov     esi,[c1]
        mov     ecx,[l1]
q%1_xwin_:
        EMIT    (1-%2),0,q%1_store
q%1_xnone:                              ; no hx: hy = ray_yz(..., NO_REACH)
        CROSS0  YB,YSTEP_X,px16
        COUNT   %2,YSTEP_X,0,q%1_void
        WALK    YB,YSTEP_X,Y,(%3*128-64),q%1_void
        YLEN    %3
        jmp     q%1_ywin_
; shallow: YZ first, then XZ as far as it could still win
q%1_shallow:
        CROSS0  YB,YSTEP_X,px16         ; hy = ray_yz(..., NO_REACH)
        COUNT   %2,YSTEP_X,0,q%1_ynone
        WALK    YB,YSTEP_X,Y,(%3*128-64),q%1_ynone
        YLEN    %3                      ; ecx = ly
        mov     [f1],al                 ; keep hy: face, cross, ly
        mov     [c1],esi
        mov     [l1],ecx
        mov     eax,ecx                 ; reach = ly / sec (sec != 0 here)
        cdq                             ; edx = 0 (ly < 2^31)
        div     dword [fs:bp+SEC_ABS]
        sub     eax,[XB]                ; reach < first: no boundary, hy wins
        jl      q%1_ywin
        shr     eax,6                   ; ecx = (reach - first) / 64 + 1
        lea     ecx,[eax+1]
        CROSS0  XB,XSTEP_Y,py16         ; hx = ray_xz(..., reach)
        COUNT   %3,XSTEP_Y,1,q%1_ywin
        WALK    XB,XSTEP_Y,X,(%2*2-1),q%1_ywin
        XLEN    %2                      ; lx <= ly: hx wins
        jmp     q%1_xwin_
q%1_ywin:
        mov     al,[f1]                 ; hy wins: its face, cross, ly
        mov     esi,[c1]
        mov     ecx,[l1]
        jmp     q%1_ywin_
q%1_ynone:                              ; no hy: hx = ray_xz(..., NO_REACH)
        CROSS0  XB,XSTEP_Y,py16
        COUNT   %3,XSTEP_Y,0,q%1_void
        WALK    XB,XSTEP_Y,X,(%2*2-1),q%1_void
        XLEN    %2
        jmp     q%1_xwin_
; nothing hit: style 0, texcol 0, d = MAX_DISTANCE - 1, side 0
q%1_void:
        mov     bx,[cptr]               ; bx = &v->col[i]
        mov     word [bx],0             ; style 0, texcol 0
        mov     edx,[ang32]             ; angle = a, side 0, pad 0
        mov     [bx+4],edx
        mov     dx,MAX_DISTANCE-1       ; d = MAX_DISTANCE - 1
; v->col[i].distance = d (dx); farthest = max(farthest, d); next column
q%1_store:
        mov     [bx+2],dx               ; distance
        cmp     dx,[far_]               ; if (d > farthest) farthest = d
        jbe     short %%next
        mov     [far_],dx
%%next: add     word [cptr],COL_SIZE    ; ++i
        add     word [ccos],4
        add     bp,4                    ; ++a (a < ANGLES inside a run)
        inc     word [ang32]
        dec     word [cnt]              ; the run's next column
        jnz     q%1_loop
        jmp     run
%endmacro

; The axis angle 90q: one ray, step 0 (the tables' 0 there), NO_REACH: the
; cross stays at the POV (inside), the walk meets a face or EDGE within 65
; boundaries.  %1 = q, %2 = X (q even) or Y, %3 = block, %4 = dk, %5 = the
; quadrant's X (Y) win label.
%macro CARD 5
q%1_card:
%ifidn %2,X
        mov     esi,[py16]              ; cross = y << 16 (step 0)
        mov     cx,MAX_LINES            ; n = 65
        WALK    %3,XSTEP_Y,X,%4,q%1_void
        XLEN    (1-%1/2)                ; east at 0, west at 180
%else
        mov     esi,[px16]              ; cross = x << 16 (step 0)
        mov     cx,MAX_LINES            ; n = 65
        WALK    %3,YSTEP_X,Y,%4,q%1_void
        YLEN    (1-%1/2)                ; south at 90, north at 270
%endif
        jmp     %5
%endmacro

; extern "C" void asm_gen_view(const WallMaps *w, const TrigTables AUX *t,
;                              i32 x, i32 y, i32 angle, View *v)
; The POV is inside the map, 0 <= x, y < 4096 (as the C++, which indexes
; the maps with it).
asm_gen_view:
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     ax,[esp+16+8]           ; tptr = t
        mov     [tptr],ax
        add     ax,VIEW_COS             ; ccos = &t->view_cos[0]
        mov     [ccos],ax
        mov     eax,[esp+16+12]         ; px16 = x << 16
        shl     eax,16
        mov     [px16],eax
        mov     eax,[esp+16+16]         ; py16 = y << 16
        shl     eax,16
        mov     [py16],eax
        movzx   ebx,word [esp+16+4]     ; ebx = w
        mov     eax,ebx                 ; kx = 64 * w + x
        shl     eax,6
        add     eax,[esp+16+12]
        mov     [kx],eax
        lea     eax,[ebx+YWALL]         ; ky = w->ywall + y
        add     eax,[esp+16+16]
        mov     [ky],eax
        movzx   eax,byte [esp+16+12]    ; eax = x & 63 (0 <= x < 4096 here: 16 bits)
        and     al,CELL-1
        mov     [xw],eax                ; west: first = x - (x & ~63), along = x & ~63
        mov     cx,[esp+16+12]          ;   di = &xwall[x >> 6] + 1
        shr     cx,6
        add     cx,bx
        inc     cx
        mov     [xw+4],cx
        neg     eax                     ; east: first = 64 - (x & 63), along + 64
        add     eax,CELL
        mov     [xe],eax
        dec     cx                      ;   di = &xwall[(x >> 6) + 1] - 1
        mov     [xe+4],cx
        movzx   eax,byte [esp+16+16]    ; eax = y & 63
        and     al,CELL-1
        mov     [yn],eax                ; north: first = y & 63, along = y & ~63
        mov     cx,[esp+16+16]          ;   di = &ywall[along] + 64
        and     cx,-CELL
        add     cx,bx
        add     cx,YWALL+MAP_CELLS
        mov     [yn+4],cx
        neg     eax                     ; south: first = 64 - (y & 63), along + 64
        add     eax,CELL
        mov     [ys],eax
        sub     cx,MAP_CELLS            ;   di = &ywall[along + 64] - 64
        mov     [ys+4],cx
        mov     ax,[esp+16+24]          ; cptr = &v->col[0]
        mov     [cptr],ax
        mov     word [far_],0           ; farthest = 0
        mov     word [left],VIEW_W      ; all columns to cast
        movzx   eax,word [esp+16+20]    ; a = angle - HALF_FOV
        sub     ax,HALF_FOV
        jns     short @@a0              ; if (a < 0) a += ANGLES
        add     ax,ANGLES
@@a0:   mov     [ang32],eax
        shl     ax,2                    ; bp = t + a * 4: the column's table index
        add     ax,[tptr]
        mov     bp,ax
; the runs: the columns up to the next axis angle (or the axis angle alone)
run:    mov     cx,[left]               ; all columns cast: done
        jcxz    done
        mov     ax,[ang32]              ; a == ANGLES (after the last quadrant): a = 0
        cmp     ax,ANGLES
        jne     short @@r1
        xor     ax,ax
        mov     [ang32],ax
        mov     bp,[tptr]               ; bp = t + 0 * 4
@@r1:   xor     dx,dx                   ; ax = q = a / 90 degrees, dx = a % 90 degrees
        mov     bx,ANGLE_90
        div     bx
        mov     bx,ax                   ; bx = q
        test    dx,dx                   ; a % 90 == 0: the axis angle alone
        jnz     short @@quad
        mov     word [cnt],1            ; one column
        dec     word [left]
        cmp     bl,1                    ; jump to q's axis ray
        jb      q0_card
        je      q1_card
        cmp     bl,2
        je      q2_card
        jmp     q3_card
@@quad: sub     dx,ANGLE_90             ; n = min(left, 90 degrees - a % 90)
        neg     dx
        cmp     dx,cx
        jbe     short @@n
        mov     dx,cx
@@n:    mov     [cnt],dx                ; cnt = n, left -= n
        sub     [left],dx
        cmp     bl,1                    ; jump to q's column loop
        jb      q0_loop
        je      q1_loop
        cmp     bl,2
        je      q2_loop
        jmp     q3_loop

done:   movzx   edx,word [far_]         ; v->farthest = farthest
        mov     bx,[cptr]               ; bx = &v->col[VIEW_W]
        mov     [bx],edx
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret

        QUAD    0,1,1                   ; east, south
        QUAD    1,0,1                   ; west, south
        QUAD    2,0,0                   ; west, north
        QUAD    3,1,0                   ; east, north
        CARD    0,X,xe,1,q0_xwin_       ; 0: east
        CARD    1,Y,ys,64,q1_ywin_      ; 90: south
        CARD    2,X,xw,-1,q2_xwin_      ; 180: west
        CARD    3,Y,yn,-64,q3_ywin_     ; 270: north

section .note.GNU-stack noalloc noexec nowrite progbits
