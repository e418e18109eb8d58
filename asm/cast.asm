; cast.asm -- the 386 version of gen_view (src/render/cast.cpp): all VIEW_W
; columns of cast_ray (both rays, the reach-limited second one, ties to XZ,
; texcol reversal) and corrected_distance, bit-exact to the C++.  The wall
; maps and the View are in DGROUP (DS), the trig tables in FS (AUX).
;
; Where it differs from the C++ in *how* (never in what):
;  * the columns are cast in runs of one octant (0 < a < 45, 45 < a <
;    90, ...), a multiple of 45 degrees alone: a 60-degree view holds at
;    most three runs and two such angles.  Each quadrant has its own copy of the column code
;    (macro QUAD), so east/west, south/north, the sign of both steps, the
;    map step and the texcol reversal are constants, not tests; the axis
;    angle (0, 90, 180, 270) casts its one ray with step 0 (AXIS_XZ/YZ).
;    The steep test csc < sec is the same on a whole open octant (the
;    tables' 1/|sin| and 1/|cos|, rounded, keep their order there), so
;    next_run makes it once a run, from the tables at the run's first
;    angle (45 degrees on its own), into EDI's sign: one register test a
;    column, not two FS dwords.
;  * the second ray, walked only as far as it could still win, wins
;    whenever it hits: steep, |dy| <= (lx - 1) / csc gives ly < lx;
;    shallow, |dx| <= ly / sec gives lx <= ly (ties to XZ).  So no length
;    compare; lx == 0 (steep) skips the second ray (it could only tie, and
;    ties go to XZ).
;  * the cross-axis bounds test: the first ray (NO_REACH, a few
;    boundaries to its face) tests the top byte of its cross at every
;    boundary (u32 cross >= CROSS_LIMIT exactly when that byte is
;    CROSS_LIMIT_TOP or more) and walks at most MAX_LINES: the stepping axis
;    meets EDGE on the map border within them.  The second ray, whose walk
;    is the long one, has the test hoisted out of the loop: the number of
;    boundaries whose cross is still inside the map is computed with one
;    DIV (IDIV for a negative step; none when its reach cannot get to the
;    edge), and the walk count is the smaller of that and the reach count
;    (cross moves monotonically, so the first step outside ends both the
;    same way as the C++'s test at every step; the count stays below 65536:
;    |step| >= 18303 off the axes);
;  * the step is read from the table once a ray (into EBX: the inside
;    count divides by it, the walk copies it);
;  * the walk is 6 instructions a boundary (8 for a first ray), the step
;    in EDX: it is done before the test (the start is biased one step
;    back), SHLD takes the high word,
;    OR tests the face and LOOPZ both counts and leaves on a face; the XZ
;    walk starts with the one-byte INC/DEC DI (LOOPZ's 11+m: one component);
;  * the first ray's hit waits on the stack (its length and its style and
;    texcol word, two pushes) while the second ray is walked, instead of
;    face, cross and length in DGROUP; a second ray that wins drops it;
;  * no counter in memory a column: the run's count is EBP's upper half
;    (one ADD steps it and bp); t->view_cos[i] is read at bp +
;    view_cos_off, &v->slice[i] is 2 * bp + slice_off (both move only
;    when a wraps to 0), and the slice's angle a is (bp - t) / 4;
;  * the distance is clamped with one unsigned compare of d - MIN_DISTANCE.
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; VIEW_W ANGLES CELL ..., Slice View TrigTables WallMaps
        INCLUDE "pc.inc"                ; DWORD_BITS WORD_BYTES ...
        INCLUDE "far.inc"               ; NEAR_ENTRY

        PUBLIC  asm_gen_view
        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)

MAX_LINES   EQU MAP_CELLS+1             ; boundaries a line crosses

; Where a direction's ray starts, made once a view (ray_east ... ray_north)
STRUC RayStart
.first          dd ?                    ; i32 |along - pov| to the first boundary
.map            dw ?                    ; u16 &map[k] - dk (the walk steps first)
.unused         dw ?
ENDS RayStart

        UDATASEG                        ; dwords first: aligned
pov_x16         dd ?                    ; x << 16
pov_y16         dd ?                    ; y << 16
x_origin        dd ?                    ; 64 * w + x: |along - x| = +-(64 * &xwall[k] - x_origin)
y_origin        dd ?                    ; w->ywall + y: |along - y| = +-(&ywall[k * 64] - y_origin)
ray_east        db RayStart_size dup (?) ; XZ facing east
ray_west        db RayStart_size dup (?) ; XZ facing west
ray_south       db RayStart_size dup (?) ; YZ facing south
ray_north       db RayStart_size dup (?) ; YZ facing north
trig_base       dw ?                    ; const TrigTables AUX *t
slice_off       dw ?                    ; &v->slice[i] - 2 * bp (the same until a wraps)
view_cos_off    dw ?                    ; &t->view_cos[i] - bp (the same until a wraps)
columns_left    dw ?                    ; columns not yet in a run
far_entry       dd ?                    ; the near entry's CALL FAR target: offset, segment

; The near entry C++ calls (in .text): GenView runs in the variants segment
; (src/dos/raycastr.ld), as the variants' do, so that .text keeps room for
; the C++; one far call a frame.
        CODESEG
; extern "C" void asm_gen_view(const WallMaps *w, const TrigTables AUX *t,
;                              i32 x, i32 y, i32 angle, View *v)
        NEAR_ENTRY asm_gen_view, view_seed

        CODESEG variants

; esi = cross at the ray's first boundary: (pov << 16) + (i32)((i64)first
; * step >> 6) + bias, and ebx = step (for INSIDE_COUNT and the walk).
; %1 = RayStart, %2 = step table, %3 = pov << 16, %4 = step sign (1: +).
; bias = -1 for a negative step: a cross exactly on a line then names the
; cell the ray enters (cast.cpp); the walk's end gives the unit back
; (WALK_XZ/WALK_YZ %4) but where the hit is on the line (face_column).
%macro FIRST_CROSS 4
        mov     ebx,[fs:bp+%2]          ; ebx = step
        mov     eax,ebx                 ; edx:eax = step * first (first = |along - pov|
        imul    [dword %1+RayStart.first] ;   <= 64: the 386's multiply ends early on it)
        shrd    eax,edx,CELL_BITS       ; eax = (i32)(that >> 6)
        add     eax,[%3]                ; cross = (pov << 16) + eax
IF %4
        mov     esi,eax                 ; esi = cross
ELSE
        lea     esi,[eax-1]             ; esi = cross + bias (-1)
ENDIF
%endmacro

; The second ray (ecx = n boundaries within reach) moves its cross by
; |step| <= 64 units (and a rounding) a boundary, so if %1 = the room left
; toward the map's edge is n * 64 units or more, all n are inside and
; min(n, m) = n without the division (DIV 32 is 38 clocks on a 386): jump
; to %2.  Clobbers edx.
%macro SURELY_INSIDE 2
        mov     edx,%1                  ; edx = room / 2^22, in 64-unit boundaries
        shr     edx,CROSS_CELL_SHIFT
        cmp     edx,ecx                 ; room >= n * 64 units: n stays
        jae     short %2
%endmacro

; The second ray's boundaries with cross inside the map: m = (LIMIT - 1 -
; cross) / step + 1 (step > 0) or cross / -step + 1 (step < 0); none (jump
; to %2) when the first is outside.  %1 = step sign (1: +), ebx = step,
; ecx = n boundaries within reach, made min(n, m).  Clobbers eax, edx.
%macro INSIDE_COUNT 2
IF %1
        mov     eax,CROSS_LIMIT-1       ; if ((u32)cross >= LIMIT): none
        sub     eax,esi                 ; eax = LIMIT - 1 - cross
        jb      %2                      ;   (cross > LIMIT - 1)
        SURELY_INSIDE eax,%%keep        ; all n boundaries inside: no division
        cdq                             ; edx = 0 (eax >= 0)
        div     ebx                     ; eax = m - 1 = (LIMIT - 1 - cross) / step
ELSE
        cmp     esi,CROSS_LIMIT         ; if ((u32)cross >= LIMIT): none
        jae     %2                      ;   (cross >= LIMIT or < 0)
        SURELY_INSIDE esi,%%keep        ; all n boundaries inside: no division
        mov     eax,esi                 ; eax = cross (>= 0)
        cdq                             ; edx = 0
        idiv    ebx                     ; eax = -(m - 1) = cross / step (truncated, step < 0)
        neg     eax                     ; eax = m - 1
ENDIF
        cmp     ecx,eax                 ; n = min(n, m): n <= m - 1 keeps n
        jbe     short %%keep
        lea     ecx,[eax+1]             ; n = m
%%keep:
%endmacro

; The XZ walk (walk<MAP_CELLS, 1>) over cx boundaries from RayStart %1, step ebx,
; %2 = dk (the map step, +-1), %3 = where to go on nothing, %4 = the cross
; step's sign (1: +; 0: the bias of FIRST_CROSS is taken back on a hit off
; the line), %5 = 1: a first ray (NO_REACH, cx = MAX_LINES: the stepping
; axis meets EDGE within them), which tests its cross at every boundary,
; one byte, instead of a division for the count inside (INSIDE_COUNT: a
; first ray meets a face within a few boundaries).  Leaves al = face
; (1..16), esi = the cross its texture column is taken from (face_column),
; di = &xwall[...] of its boundary.
%macro WALK_XZ 5
        mov     edx,ebx                 ; edx = step (ebx: the walk takes it for the line)
        sub     esi,edx                 ; biased one step back (the loop steps first)
        mov     di,[%1+RayStart.map]    ; di = &xwall[k] - dk
        xor     al,al                   ; f = 0
; register map of the walk:
;   esi = cross (16.16 y)    edx = step (TrigTables.xstep_y)    ds:di = &xwall[k]
;   dk = %2 (immediate)    cx = boundaries left    bx = line offset (cross >> 22) * 64    al = face
%%walk:
IF %2 = 1
        inc     di                      ; k += dk (+1; one byte: on the SX every byte is bus time,
ELSE                                    ;   and LOOPZ's 11+m counts its one component)
        dec     di                      ; k += dk (-1)
ENDIF
        add     esi,edx                 ; cross += step
        shld    ebx,esi,FIX16_BITS      ; bx = cross >> 16 (ebx's high half: don't care)
IF %5
        cmp     bh,CROSS_LIMIT_TOP      ; if ((u32)cross >= LIMIT): left the map, return 0
        jae     short %%end             ;   (f is 0 there)
ENDIF
        and     bl,-CELL                ; bx = (cross >> 22) * MAP_CELLS
        or      al,[bx+di]              ; f = xwall[line + k]
        loopz   %%walk                  ; f == 0 and boundaries left: next
%%end:  test    al,al                   ; f == 0: nothing within reach
        jz      %3                      ;   return 0
        cmp     al,EDGE                 ; f == EDGE: nothing
        je      %3                      ;   return 0
IF %4 = 0
        inc     esi                     ; cross -= bias: the hit's own cross, unless that is
        test    esi,CELL_FRACTION       ;   exactly on the line: the far end of the face
        jnz     short %%own             ;   below it, whose last column (face_column) the
        dec     esi                     ;   walked cross gives
%%own:
ENDIF
%endmacro

; The YZ walk (walk<1, MAP_CELLS>), as WALK_XZ; %2 = dk * 64 (+-64).
; Leaves di = &ywall[k * 64] of the face's boundary.
%macro WALK_YZ 5
        mov     edx,ebx                 ; edx = step (ebx: the walk takes it for the line)
        sub     esi,edx                 ; biased one step back (the loop steps first)
        mov     di,[%1+RayStart.map]    ; di = &ywall[k * 64] - dk * 64
        xor     al,al                   ; f = 0
; register map of the walk:
;   esi = cross (16.16 x)    edx = step (TrigTables.ystep_x)    ds:di = &ywall[k * 64]
;   dk * 64 = %2 (immediate)    cx = boundaries left    bx = column cross >> 22    al = face
%%walk: add     esi,edx                 ; cross += step
        add     di,%2                   ; k += dk
IF %5
        shld    ebx,esi,FIX16_BITS      ; bx = cross >> 16
        cmp     bh,CROSS_LIMIT_TOP      ; if ((u32)cross >= LIMIT): left the map, return 0
        jae     short %%end             ;   (f is 0 there)
        shr     bx,CELL_BITS            ; bx = cross >> 22 (< 64 inside)
ELSE
        shld    ebx,esi,DWORD_BITS-CROSS_CELL_SHIFT ; bx low 10 bits = cross >> 22 (< 64 inside)
        and     bx,MAP_CELLS-1          ; bx = cross >> 22
ENDIF
        or      al,[bx+di]              ; f = ywall[k * 64 + column]
        loopz   %%walk                  ; f == 0 and boundaries left: next
%%end:  test    al,al                   ; f == 0: nothing within reach
        jz      %3                      ;   return 0
        cmp     al,EDGE                 ; f == EDGE: nothing
        je      %3                      ;   return 0
IF %4 = 0
        inc     esi                     ; cross -= bias: the hit's own cross, unless that is
        test    esi,CELL_FRACTION       ;   exactly on the line: the far end of the face
        jnz     short %%own             ;   below it, whose last column (face_column) the
        dec     esi                     ;   walked cross gives
%%own:
ENDIF
%endmacro

; ecx = lx = (u32)|along - x| * (u32)sec, from di = &xwall[k]; %1 = east.
%macro X_LENGTH 1
        movzx   ecx,di                  ; ecx = &xwall[k]
IF %1
        shl     ecx,CELL_BITS           ; ecx = along - x = 64 * &xwall[k] - (64 * w + x)
        sub     ecx,[x_origin]
ELSE
        imul    ecx,ecx,-CELL           ; ecx = x - along = (64 * w + x) - 64 * &xwall[k]
        add     ecx,[x_origin]
ENDIF
        mov     edx,[fs:bp+TrigTables.sec_abs] ; lx = sec * |along - x| (|along - x| <= 4096:
        imul    edx,ecx                 ;   the multiplier that ends the 386's multiply early)
        mov     ecx,edx
%endmacro

; ecx = ly = (u32)|along - y| * (u32)csc, from di = &ywall[k * 64]; %1 = south.
%macro Y_LENGTH 1
        movzx   ecx,di                  ; ecx = &ywall[along]
IF %1
        sub     ecx,[y_origin]          ; ecx = along - y = &ywall[along] - (w->ywall + y)
ELSE
        neg     ecx                     ; ecx = y - along = (w->ywall + y) - &ywall[along]
        add     ecx,[y_origin]
ENDIF
        mov     edx,[fs:bp+TrigTables.csc_abs] ; ly = csc * |along - y| (<= 4096: ends early)
        imul    edx,ecx
        mov     ecx,edx
%endmacro

; bx = &v->slice[i] (2 * bp + slice_off); its angle = a = (bp - t) / 4,
; side = %1, pad = 0.  Clobbers eax.
%macro SLICE_AT 1
        mov     bx,bp                   ; bx = &v->slice[i]
        add     bx,bx
        add     bx,[slice_off]
IF %1
        mov     ax,bp                   ; a = (bp - t) / 4
        sub     ax,[trig_base]
        shr     ax,TRIG_SHIFT
        mov     [bx+Slice.angle],ax     ; v->slice[i].angle = a
        mov     [word bx+Slice.side],1  ; .side = 1 (Y wall), .pad = 0
ELSE
        movzx   eax,bp                  ; a = (bp - t) / 4 (upper half 0: side 0, pad 0)
        sub     ax,[trig_base]
        shr     ax,TRIG_SHIFT
        mov     [bx+Slice.angle],eax    ; v->slice[i].angle = a, .side = 0, .pad = 0
ENDIF
%endmacro

; dx = the slice's style (al) and texcol, from esi = cross (%1: reversed)
%macro TEXWORD 1
        shld    edx,esi,DWORD_BITS-FIX16_BITS+BYTE_BITS ; dh = (cross >> 16) & 255 (dx = cross >> 8)
        and     dh,TEX-1                ; col = (cross >> 16) & 63
IF %1
        xor     dh,TEX-1                ; col = 63 - col
ENDIF
        mov     dl,al                   ; style, texcol
%endmacro

; The column's end: v->slice[i] = {style, texcol (dx), d, a, side %2, 0}
; with d = corrected_distance(ecx = length, i) in dx; %1 = q (its clamp),
; %3 = 1: then jump to quad%1_store (0: it follows).
%macro EMIT_SLICE 3
        SLICE_AT %2
        mov     [bx+Slice.style],dx     ; v->slice[i].style, .texcol
; corrected_distance: d = ((i64)length * view_cos[i] + 2^45) >> 46, clamped
        mov     si,[view_cos_off]       ; edx:eax = t->view_cos[i] * length (the length
        mov     eax,[fs:bp+si]          ;   the multiplier: below 2^29 inside the map, where
        imul    ecx                     ;   view_cos is near 2^30: the 386 ends sooner)
        add     edx,DISTANCE_HALF_HI-MIN_DISTANCE*DISTANCE_ONE_HI ; + 2^45 (the low half gets 0), - MIN_DISTANCE * 2^46
        sar     edx,DISTANCE_SHIFT-DWORD_BITS ; edx = d - MIN_DISTANCE = >> 46
        cmp     edx,MAX_DISTANCE-1-MIN_DISTANCE ; d outside MIN_DISTANCE..MAX_DISTANCE-1: clamp
        ja      quad%1_clamp
        add     dx,MIN_DISTANCE         ; d
IF %3
        jmp     quad%1_store
ENDIF
%endmacro

; One quadrant's columns: %1 = q (a in (90q, 90q + 90)), %2 = east,
; %3 = south, %4 = its XZ RayStart, %5 = its YZ RayStart.  The X step
; (64 sin/|cos|) has the sign of south, the Y step (64 cos/|sin|) that of
; east; both are non-zero here, and so are sec and csc.
;   quad%1_column    the next column: steep or shallow
;   quad%1_xz_hit    the XZ hit (al, esi, ecx) is the slice's
;   quad%1_xz_wins   the same with its style and texcol made (dx, ecx)
;   quad%1_yz_hit    the YZ hit is;  quad%1_yz_wins: made
;   quad%1_kept_xz   the first ray's XZ hit is: pop it (dx, ecx), then xz_wins
;   quad%1_kept_yz   the first ray's YZ hit is
;   quad%1_no_xz     the first ray (XZ) found nothing: YZ alone
;   quad%1_no_yz     the first ray (YZ) found nothing: XZ alone
;   quad%1_void      nothing at all;  quad%1_store: d, next column
;   quad%1_clamp     d outside MIN_DISTANCE..MAX_DISTANCE-1
; register map of the column loop:
;   fs:bp = t + a * 4 (the column's entry in every table)    esi = cross (16.16)
;   ebp's upper half = -(columns left in the run)
;   ecx = boundaries to walk, then the ray's length    ds:di = &map[...] of the boundary
;   al = face    bx = line offset in the walk, then &v->slice[i]    edx:eax = scratch
;   edi < 0: the run is shallow    [sp] = the first ray's style, texcol (word),
;   then its length (dword), while the second ray is walked
%macro QUAD 5
quad%1_column:
        test    edi,edi                 ; if (!(csc && csc < sec)): shallow (edi's sign:
        js      quad%1_shallow          ;   next_run tested the run's first angle)
; steep: XZ first, then YZ as far as it could still win
        FIRST_CROSS %4,TrigTables.xstep_y,pov_y16,%3 ; hx = ray_xz(..., NO_REACH)
        mov     cx,MAX_LINES            ; n = 65 (NO_REACH), each cross tested
        WALK_XZ %4,(%2*2-1),quad%1_no_xz,%3,1
        X_LENGTH %2                     ; ecx = lx
        TEXWORD (1-%2)                  ; dx = hx's style, texcol
        push    ecx                     ; keep hx on the stack: lx, style, texcol
        push    dx
        mov     eax,ecx                 ; reach = (lx - 1) / csc; lx == 0: hx wins
        sub     eax,1
        jc      quad%1_kept_xz
        cdq                             ; edx = 0 (lx < 2^31)
        div     [dword fs:bp+TrigTables.csc_abs]
        sub     eax,[%5+RayStart.first] ; reach < first: no boundary, hx wins
        jl      quad%1_kept_xz
        shr     eax,CELL_BITS           ; ecx = (reach - first) / 64 + 1
        lea     ecx,[eax+1]
        FIRST_CROSS %5,TrigTables.ystep_x,pov_x16,%2 ; hy = ray_yz(..., reach)
        INSIDE_COUNT %2,quad%1_kept_xz
        WALK_YZ %5,((%3*2-1)*MAP_CELLS),quad%1_kept_xz,%2,0
        Y_LENGTH %3                     ; ly < lx: hy wins
        add     sp,DWORD_BYTES+WORD_BYTES ; drop hx
quad%1_yz_hit:
        TEXWORD %3                      ; dx = hy's style, texcol
quad%1_yz_wins:
        EMIT_SLICE %1,1,1
quad%1_kept_xz:
        pop     dx                      ; hx wins: its style, texcol, lx
        pop     ecx
quad%1_xz_wins:
        EMIT_SLICE %1,0,0
; v->slice[i].distance = d (dx); next column
quad%1_store:
        mov     [bx+Slice.distance],dx  ; distance
        add     ebp,FIX16_ONE+TRIG_ENTRY ; ++i, ++a: bp += 4 (a < ANGLES inside a run), and the
        jnc     quad%1_column           ;   run's count in the upper half: next column
        jmp     next_run
quad%1_clamp:                           ; d outside MIN_DISTANCE..MAX_DISTANCE-1
        sar     edx,DWORD_BITS-1        ; d < MIN_DISTANCE: 0 - 1, else 0
        not     edx                     ; d < MIN_DISTANCE: 0, else -1
        and     edx,MAX_DISTANCE-1-MIN_DISTANCE ; MIN_DISTANCE or MAX_DISTANCE - 1 (less MIN_DISTANCE)
        add     dx,MIN_DISTANCE
        jmp     quad%1_store
quad%1_no_xz:                           ; no hx: hy = ray_yz(..., NO_REACH)
        FIRST_CROSS %5,TrigTables.ystep_x,pov_x16,%2
        mov     cx,MAX_LINES            ; n = 65 (NO_REACH), each cross tested
        WALK_YZ %5,((%3*2-1)*MAP_CELLS),quad%1_void,%2,1
        Y_LENGTH %3                     ; ecx = ly
        jmp     quad%1_yz_hit
; shallow: YZ first, then XZ as far as it could still win
quad%1_shallow:
        FIRST_CROSS %5,TrigTables.ystep_x,pov_x16,%2 ; hy = ray_yz(..., NO_REACH)
        mov     cx,MAX_LINES            ; n = 65 (NO_REACH), each cross tested
        WALK_YZ %5,((%3*2-1)*MAP_CELLS),quad%1_no_yz,%2,1
        Y_LENGTH %3                     ; ecx = ly
        TEXWORD %3                      ; dx = hy's style, texcol
        push    ecx                     ; keep hy on the stack: ly, style, texcol
        push    dx
        mov     eax,ecx                 ; reach = ly / sec (sec != 0 here)
        cdq                             ; edx = 0 (ly < 2^31)
        div     [dword fs:bp+TrigTables.sec_abs]
        sub     eax,[%4+RayStart.first] ; reach < first: no boundary, hy wins
        jl      quad%1_kept_yz
        shr     eax,CELL_BITS           ; ecx = (reach - first) / 64 + 1
        lea     ecx,[eax+1]
        FIRST_CROSS %4,TrigTables.xstep_y,pov_y16,%3 ; hx = ray_xz(..., reach)
        INSIDE_COUNT %3,quad%1_kept_yz
        WALK_XZ %4,(%2*2-1),quad%1_kept_yz,%3,0
        X_LENGTH %2                     ; lx <= ly: hx wins
        add     sp,DWORD_BYTES+WORD_BYTES ; drop hy
quad%1_xz_hit:
        TEXWORD (1-%2)                  ; dx = hx's style, texcol
        jmp     quad%1_xz_wins
quad%1_kept_yz:
        pop     dx                      ; hy wins: its style, texcol, ly
        pop     ecx
        jmp     quad%1_yz_wins
quad%1_no_yz:                           ; no hy: hx = ray_xz(..., NO_REACH)
        FIRST_CROSS %4,TrigTables.xstep_y,pov_y16,%3
        mov     cx,MAX_LINES            ; n = 65 (NO_REACH), each cross tested
        WALK_XZ %4,(%2*2-1),quad%1_void,%3,1
        X_LENGTH %2                     ; ecx = lx
        jmp     quad%1_xz_hit
; nothing hit: style 0, texcol 0, d = MAX_DISTANCE - 1, side 0
quad%1_void:
        SLICE_AT 0                      ; angle = a, side 0, pad 0
        mov     [word bx+Slice.style],0 ; style 0, texcol 0
        mov     dx,MAX_DISTANCE-1       ; d = MAX_DISTANCE - 1
        jmp     quad%1_store
%endmacro

; The axis angle 90q: one ray, step 0 (the tables' 0 there), NO_REACH: the
; cross stays at the POV (inside), the walk meets a face or EDGE within 65
; boundaries.  %1 = q, %2 = RayStart, %3 = dk, %4 = the quadrant's win
; label.  XZ at 0 (east) and 180 (west), YZ at 90 (south) and 270 (north).
%macro AXIS_XZ 4
quad%1_axis:
        mov     esi,[pov_y16]           ; cross = y << 16 (step 0)
        mov     ebx,[fs:bp+TrigTables.xstep_y] ; ebx = step (0)
        mov     cx,MAX_LINES            ; n = 65
        WALK_XZ %2,%3,quad%1_void,1,0
        X_LENGTH (1-%1/2)               ; east at 0, west at 180
        jmp     %4
%endmacro
%macro AXIS_YZ 4
quad%1_axis:
        mov     esi,[pov_x16]           ; cross = x << 16 (step 0)
        mov     ebx,[fs:bp+TrigTables.ystep_x] ; ebx = step (0)
        mov     cx,MAX_LINES            ; n = 65
        WALK_YZ %2,%3,quad%1_void,1,0
        Y_LENGTH (1-%1/2)               ; south at 90, north at 270
        jmp     %4
%endmacro

; view_seed: asm_gen_view's body, called far.
; The POV is inside the map, 0 <= x, y < 4096 (as the C++, which indexes
; the maps with it).
PROC    view_seed FAR w:word, t:word, x:dword, y:dword, angle:dword, v:word
        USES    ebp, ebx, esi, edi
        mov     ax,[t]                  ; trig_base = t
        mov     [trig_base],ax
        add     ax,TrigTables.view_cos  ; view_cos_off = &t->view_cos[0] (less bp, below)
        mov     [view_cos_off],ax
        mov     eax,[x]                 ; pov_x16 = x << 16
        shl     eax,FIX16_BITS
        mov     [pov_x16],eax
        mov     eax,[y]                 ; pov_y16 = y << 16
        shl     eax,FIX16_BITS
        mov     [pov_y16],eax
        movzx   ebx,[word w]            ; ebx = w
        mov     eax,ebx                 ; x_origin = 64 * w + x
        shl     eax,CELL_BITS
        add     eax,[x]
        mov     [x_origin],eax
        lea     eax,[ebx+WallMaps.ywall] ; y_origin = w->ywall + y
        add     eax,[y]
        mov     [y_origin],eax
        movzx   eax,[byte x]            ; eax = x & 63 (0 <= x < 4096 here: 16 bits)
        and     al,CELL-1
        mov     [ray_west+RayStart.first],eax ; west: first = x - (x & ~63), along = x & ~63
        mov     cx,[x]                  ;   di = &xwall[x >> 6] + 1
        shr     cx,CELL_BITS
        add     cx,bx
        inc     cx
        mov     [ray_west+RayStart.map],cx
        neg     eax                     ; east: first = 64 - (x & 63), along + 64
        add     eax,CELL
        mov     [ray_east+RayStart.first],eax
        dec     cx                      ;   di = &xwall[(x >> 6) + 1] - 1
        mov     [ray_east+RayStart.map],cx
        movzx   eax,[byte y]            ; eax = y & 63
        and     al,CELL-1
        mov     [ray_north+RayStart.first],eax ; north: first = y & 63, along = y & ~63
        mov     cx,[y]                  ;   di = &ywall[along] + 64
        and     cx,-CELL
        add     cx,bx
        add     cx,WallMaps.ywall+MAP_CELLS
        mov     [ray_north+RayStart.map],cx
        neg     eax                     ; south: first = 64 - (y & 63), along + 64
        add     eax,CELL
        mov     [ray_south+RayStart.first],eax
        sub     cx,MAP_CELLS            ;   di = &ywall[along + 64] - 64
        mov     [ray_south+RayStart.map],cx
        mov     [word columns_left],VIEW_W ; all columns to cast
        movzx   eax,[word angle]        ; a = angle - HALF_FOV
        sub     ax,HALF_FOV
        jns     short @@a0              ; if (a < 0) a += ANGLES
        add     ax,ANGLES
@@a0:   shl     ax,TRIG_SHIFT           ; bp = t + a * 4: the column's table index
        add     ax,[trig_base]
        mov     bp,ax
        sub     [view_cos_off],bp       ; view_cos_off = &t->view_cos[0] - bp
        add     ax,ax                   ; slice_off = &v->slice[0] - 2 * bp
        neg     ax
        add     ax,[v]
        mov     [slice_off],ax
        jmp     short next_run
; all columns cast
view_done:
        RET
; the runs: the columns up to the next multiple of 45 degrees (or that
; angle alone: an axis angle, or 45 degrees into a quadrant)
next_run:
        mov     cx,[columns_left]       ; all columns cast: done
        jcxz    view_done
        mov     ax,bp                   ; a = (bp - t) / 4
        sub     ax,[trig_base]
        shr     ax,TRIG_SHIFT
        cmp     ax,ANGLES               ; a == ANGLES (after the last quadrant): a = 0
        jne     short @@octant
        xor     ax,ax
        mov     bp,[trig_base]          ; bp = t + 0 * 4: less by ANGLES * 4, so
        add     [word view_cos_off],ANGLES*TRIG_ENTRY ;   view_cos_off gains that
        add     [word slice_off],ANGLES*Slice_size ;   and slice_off twice that
@@octant:
        xor     dx,dx                   ; ax = o = a / 45 degrees, dx = a % 45 degrees
        mov     bx,ANGLE_90/2
        div     bx
        neg     dx                      ; n = 45 degrees - a % 45 degrees
        add     dx,bx
        cmp     dx,bx                   ; a % 45 degrees != 0: inside octant o
        jb      short @@open
        mov     dx,1                    ; on a multiple of 45 degrees: one column
        shr     ax,1                    ; ax = q = o / 2; o odd: 45 degrees into q
        jc      short @@run
        dec     [word columns_left]     ; o even: the axis angle 90q alone
        mov     edx,-FIX16_ONE          ; ebp's upper half = -1: one column
        mov     dx,bp
        mov     ebp,edx
        xchg    ax,bx                   ; bx = q: jump to q's axis ray
        cmp     bl,1
        jb      quad0_axis
        je      quad1_axis
        cmp     bl,ANGLE_180/ANGLE_90
        je      quad2_axis
        jmp     quad3_axis
@@open: cmp     dx,cx                   ; n = min(left, n)
        jbe     short @@half
        mov     dx,cx
@@half: shr     ax,1                    ; ax = q = o / 2
@@run:  sub     [columns_left],dx       ; columns_left -= n
        neg     dx                      ; ebp's upper half = -n: the run's count (bp
        shl     edx,WORD_BITS           ;   is below 65536 - 4 inside the tables: no
        mov     dx,bp                   ;   carry from the lower half)
        mov     ebp,edx
; csc < sec is the same on the whole open octant (csc and sec are 1/|sin|
; and 1/|cos| rounded, and |sin| - |cos| keeps its sign there): the run's
; first angle decides it for all its columns, 45 degrees on its own
        mov     edi,[fs:bp+TrigTables.csc_abs] ; edi < 0: shallow, !(csc < sec) (csc != 0
        sub     edi,[fs:bp+TrigTables.sec_abs] ;   off the axes; both below 2^31)
        not     edi                     ;   (di: the walks' own)
        xchg    ax,bx                   ; bx = q: jump to q's column loop
        cmp     bl,1
        jb      quad0_column
        je      quad1_column
        cmp     bl,ANGLE_180/ANGLE_90
        je      quad2_column
        jmp     quad3_column

        QUAD    0,1,1,ray_east,ray_south ; east, south
        QUAD    1,0,1,ray_west,ray_south ; west, south
        QUAD    2,0,0,ray_west,ray_north ; west, north
        QUAD    3,1,0,ray_east,ray_north ; east, north
        AXIS_XZ 0,ray_east,1,quad0_xz_hit ; 0: east
        AXIS_YZ 1,ray_south,MAP_CELLS,quad1_yz_hit ; 90: south
        AXIS_XZ 2,ray_west,-1,quad2_xz_hit ; 180: west
        AXIS_YZ 3,ray_north,-MAP_CELLS,quad3_yz_hit ; 270: north
ENDP    view_seed

        END
