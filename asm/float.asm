; float.asm -- the 387 version of the float variant's GenView
; (src/variants/float.cpp: gen_view_float), bit-exact to the C++.  The wall
; maps, the View and the camera tables' quarter column are in DGROUP (DS).
;
; Where it differs from the C++ in *how* (never in what): the caller
; (src/dos/routines.cpp) has set the 387 to 53-bit precision, round to
; nearest (plat::fpu_double), so every fadd, fmul and fdiv here rounds as
; the C++'s double does; the same operations in the same order give the
; same bits, whatever stays in the 80-bit stack.  Doubles become integers
; by FIST with rounding down (the control word's RC 01b for that one
; instruction), the C++ truncating: they are the same for the values >= 0
; converted, and a cross in [-1, 0) gives -1, which the unsigned range check
; (u32)n < WORLD then turns away as the C++'s c >= 0 does.  The walks need
; no count: the map border (k = 0, 64) is EDGE.
; No self-modifying code.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        P387
        INCLUDE "layout.inc"            ; VIEW_W CELL ..., Slice View WallMaps
        INCLUDE "variants.inc"          ; NEAR_ENTRY, WRAP, CLAMP_DISTANCE, STORE_SLICE

        PUBLIC  asm_view_float
        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)

        DATASEG
half            dq 0.5                  ; the 0.5 of o = (2i - 239) * 0.5 and of rounding

        UDATASEG                        ; qwords, then dwords: aligned
fl_c            dq ?                    ; c = cos(angle) (double)
fl_s            dq ?                    ; s = sin(angle)
fl_focal        dq ?                    ; focal = 120 / tan 30
fl_fc           dq ?                    ; focal * c
fl_fs           dq ?                    ; focal * s
fl_dx           dq ?                    ; the column's dx = fc - o * s
fl_dy           dq ?                    ; dy = fs + o * c
fl_t0           dq ?                    ; the XZ hit's t
fl_t1           dq ?                    ; the YZ hit's t
fl_x            dd ?                    ; x
fl_y            dd ?                    ; y
fl_o2           dd ?                    ; 2i - (VIEW_W - 1)
fl_num          dd ?                    ; k * 64 - p
fl_n            dd ?                    ; a FIST's integer
fl_n0           dd ?                    ; the XZ hit's (int) cross
wall_base       dw ?                    ; w
quarter_ptr     dw ?                    ; &c->quarter[i]
slice_ptr       dw ?                    ; &v->slice[i]
view_angle      dw ?                    ; the POV's angle
cw_near         dw ?                    ; the 387 control word as the caller set it
cw_down         dw ?                    ; the same, rounding down (FIST = floor)
far_entry       dd ?                    ; the near entry's CALL FAR target: offset, segment
hx_face         db ?                    ; the XZ hit's face (0: none)
fl_pos0         db ?                    ; dx > 0
fl_pos1         db ?                    ; dy > 0

; The near entry C++ calls (in .text), the routine in the variants segment.
        CODESEG
        NEAR_ENTRY asm_view_float, view_float

        CODESEG variants
        CLAMP_DISTANCE
        STORE_SLICE

; store_slice with angle qa = view_angle + quarter[i] (quarter_ptr),
; wrapped to 0..ANGLES-1 as the C++ wraps it; quarter_ptr to the next column.
PROC    store_quartered NEAR
        mov     di,[quarter_ptr]        ; qa = angle + quarter[i]
        mov     ax,[di]
        add     ax,[view_angle]
        WRAP    ax,ANGLES               ; qa to 0..ANGLES-1
        add     [word quarter_ptr],WORD_BYTES ; the next column's quarter
        jmp     store_slice             ; v->slice[i] (its RET is ours)
ENDP    store_quartered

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
        shr     di,CELL_BITS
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
        shl     di,MAP_BITS             ; ds:di = &ywall[k * 64]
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
        shr     bx,CELL_BITS            ;   YZ: n >> 6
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
        or      ah,FPU_RC_DOWN_HI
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
        add     [dword fl_o2],2*1       ; ++i: 2i - (VIEW_W - 1) grows by 2
        cmp     [dword fl_o2],VIEW_W+1  ; i < VIEW_W: 2i - (VIEW_W - 1) < VIEW_W + 1
        jl      float_column
        RET
ENDP    view_float

        END
