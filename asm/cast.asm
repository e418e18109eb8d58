; cast.asm -- the 386 version of gen_view (src/cast.cpp): all 240 columns
; of cast_ray (both rays, the reach-limited second one, ties to XZ, texcol
; reversal) and corrected_distance, bit-exact to the C++.  The wall maps and
; the View are in DGROUP (DS), the trig tables in FS (AUX).
;
; Where it differs from the C++ in *how* (never in what):
;  * the walk's cross-axis bounds test is hoisted out of the loop: before
;    walking, the number of boundaries whose cross coordinate is still
;    inside the map is computed with one DIV, and the walk count is the
;    smaller of that and the reach count (the C++ tests every step; cross
;    moves monotonically, so the first step outside ends both the same way);
;  * the walk is 6 instructions a boundary: the step is done before the
;    test (the start is biased one step back), SHLD takes the high word,
;    OR tests the face and LOOPZ both counts and leaves on a face.
BITS 16
CPU 386

global asm_gen_view

ANGLES    equ 1440                      ; engine units, 1/4 degree
ANGLE_90  equ 360
ANGLE_180 equ 720
ANGLE_270 equ 1080
HALF_FOV  equ 120                       ; 30 degrees
VIEW_W    equ 240                       ; columns
CELL      equ 64
TEX       equ 64
MAP_CELLS equ 64
EDGE      equ 0FFh
CROSS_LIMIT equ 4096 << 16              ; (u32)cross must stay below
MAX_LINES equ MAP_CELLS+1               ; boundaries a line crosses
NO_REACH  equ 7FFFFFFFh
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
px:     resd 1                          ; x
py:     resd 1                          ; y
reach:  resd 1                          ; the ray's reach (NO_REACH: all)
sec:    resd 1                          ; t->sec_abs[a]
csc:    resd 1                          ; t->csc_abs[a]
hxc:    resd 1                          ; hx.cross
hyc:    resd 1                          ; hy.cross
lx:     resd 1                          ; XZ length (0xFFFFFFFF: none)
ly:     resd 1                          ; YZ length (0xFFFFFFFF: none)
far_:   resd 1                          ; farthest so far
px16:   resd 1                          ; x << 16
py16:   resd 1                          ; y << 16
; per-direction ray blocks, made once a view: {i32 first = |along - pov|;
; u16 &map[k] - dk (the walk steps first); i16 dk * boundary stride}
xe:     resd 2                          ; XZ facing east
xw:     resd 2                          ; XZ facing west
ys:     resd 2                          ; YZ facing south
yn:     resd 2                          ; YZ facing north
wptr:   resw 1                          ; const WallMaps *w
tptr:   resw 1                          ; const TrigTables AUX *t
tidx:   resw 1                          ; t + a * 4: this column's table index
cptr:   resw 1                          ; &v->col[i]
ccos:   resw 1                          ; &t->view_cos[i]
ang:    resw 1                          ; a, the column's angle
hxf:    resb 1                          ; hx.face
hyf:    resb 1                          ; hy.face

section .text

; Hoisted bounds test and walk count.  On entry: esi = cross at the first
; boundary, ebx = step, ecx = n (boundaries within reach, >= 1).  Leaves
; ecx = min(n, boundaries with cross inside the map, MAX_LINES), 0 if the
; first is outside; clobbers eax, edx.  Jumps to %1 when ecx would be 0.
%macro INSIDE 1
        cmp     esi,CROSS_LIMIT         ; (u32)cross >= WORLD << 16: left at once
        jae     %1
        test    ebx,ebx                 ; step == 0: never leaves
        jz      short %%cap
        jl      short %%back
        mov     eax,CROSS_LIMIT-1       ; m = (LIMIT - 1 - cross) / step + 1
        sub     eax,esi
        xor     edx,edx
        div     ebx
        jmp     short %%min
%%back: neg     ebx                     ; m = cross / -step + 1
        mov     eax,esi
        xor     edx,edx
        div     ebx
        neg     ebx                     ; (step back as it was)
%%min:  inc     eax                     ; eax = m
        cmp     ecx,eax                 ; n = min(n, m)
        jbe     short %%cap
        mov     ecx,eax
%%cap:  cmp     ecx,MAX_LINES           ; n = min(n, 65): fits cx
        jbe     short %%ok
        mov     cx,MAX_LINES
%%ok:
%endmacro

; boundaries_within(first = eax, reach): ecx = reach < first ? (jump to %1)
; : (reach - first) / 64 + 1.  Keeps eax.
%macro WITHIN 1
        mov     ecx,[reach]             ; ecx = reach - first
        sub     ecx,eax
        jl      %1                      ; reach < first: none
        shr     ecx,6                   ; ecx = (reach - first) / 64 + 1
        inc     ecx
%endmacro

; ray_xz at (px, py), angle ang, reach [reach].  Out: al = face (0: none),
; esi = cross, ecx = lx = |along - x| * sec (when al != 0).
; Clobbers eax ebx ecx edx esi edi bp.
xz_ray:
        mov     ax,[ang]                ; if (angle == 90 || angle == 270)
        mov     si,xe                   ;   return {0, 0, 0}
        cmp     ax,ANGLE_90             ; east = angle < 90 || angle > 270
        jb      short @@go
        je      @@none
        mov     si,xw                   ; si = the direction's block
        cmp     ax,ANGLE_270
        jb      short @@go
        je      @@none
        mov     si,xe
@@go:   mov     eax,[si]                ; eax = first = |along - x|
        WITHIN  @@none                  ; ecx = boundaries within reach
        mov     bx,[tidx]               ; ebx = step = t->xstep_y[angle]
        mov     ebx,[fs:bx+XSTEP_Y]
        imul    ebx                     ; edx:eax = first * step
        shrd    eax,edx,6               ; eax = (i32)(that >> 6)
        add     eax,[py16]              ; cross = (y << 16) + eax
        mov     di,[si+4]               ; di = &w->xwall[k] - dk, k = along >> 6
        mov     bp,[si+6]               ; bp = dk = east ? 1 : -1
        mov     esi,eax                 ; esi = cross
        INSIDE  @@none                  ; ecx = boundaries to look at
        sub     esi,ebx                 ; biased one step back (the loop steps first)
        mov     edx,ebx                 ; edx = step
        xor     al,al                   ; f = 0
; register map of the walk (walk<MAP_CELLS, 1>):
;   esi = cross (16.16 y)    edx = step    ds:di = &xwall[k]    bp = dk
;   cx = boundaries left    bx = line offset (cross >> 22) * 64    al = face
@@walk: add     esi,edx                 ; cross += step
        add     di,bp                   ; k += dk
        shld    ebx,esi,16              ; bx = cross >> 16 (ebx's high half: don't care)
        and     bl,0C0h                 ; bx = (cross >> 22) * MAP_CELLS
        or      al,[bx+di]              ; f = xwall[line + k]
        loopz   @@walk                  ; f == 0 and boundaries left: next
        test    al,al                   ; f == 0: nothing within reach
        jz      short @@none
        cmp     al,EDGE                 ; f == EDGE: nothing
        je      short @@none
        sub     di,[wptr]               ; ecx = along = k << 6
        movzx   ecx,di
        shl     ecx,6
        sub     ecx,[px]                ; ecx = |along - x|
        jns     short @@len
        neg     ecx
@@len:  imul    ecx,[sec]               ; lx = (u32)|along - x| * (u32)sec
        ret
@@none: xor     al,al                   ; {0, 0, 0}
        ret

; ray_yz at (px, py), angle ang, reach [reach].  Out: al = face (0: none),
; esi = cross, ecx = ly = |along - y| * csc (when al != 0).
; Clobbers eax ebx ecx edx esi edi bp.
yz_ray:
        mov     ax,[ang]                ; if (angle == 0 || angle == 180)
        test    ax,ax                   ;   return {0, 0, 0}
        je      @@none
        mov     si,ys                   ; south = 0 < angle < 180
        cmp     ax,ANGLE_180            ; si = the direction's block
        jb      short @@go
        je      @@none
        mov     si,yn
@@go:   mov     eax,[si]                ; eax = first = |along - y|
        WITHIN  @@none                  ; ecx = boundaries within reach
        mov     bx,[tidx]               ; ebx = step = t->ystep_x[angle]
        mov     ebx,[fs:bx+YSTEP_X]
        imul    ebx                     ; edx:eax = first * step
        shrd    eax,edx,6               ; eax = (i32)(that >> 6)
        add     eax,[px16]              ; cross = (x << 16) + eax
        mov     di,[si+4]               ; di = &w->ywall[k * 64] - dk * 64 (k * 64 = along)
        mov     bp,[si+6]               ; bp = dk * 64 = south ? 64 : -64
        mov     esi,eax                 ; esi = cross
        INSIDE  @@none                  ; ecx = boundaries to look at
        sub     esi,ebx                 ; biased one step back (the loop steps first)
        mov     edx,ebx                 ; edx = step
        xor     al,al                   ; f = 0
; register map of the walk (walk<1, MAP_CELLS>):
;   esi = cross (16.16 x)    edx = step    ds:di = &ywall[k * 64]
;   bp = dk * 64    cx = boundaries left    bx = column cross >> 22    al = face
@@walk: add     esi,edx                 ; cross += step
        add     di,bp                   ; k += dk
        shld    ebx,esi,10              ; bx low 10 bits = cross >> 22 (< 64 inside)
        and     bx,MAP_CELLS-1          ; bx = cross >> 22
        or      al,[bx+di]              ; f = ywall[k * 64 + column]
        loopz   @@walk                  ; f == 0 and boundaries left: next
        test    al,al                   ; f == 0: nothing within reach
        jz      short @@none
        cmp     al,EDGE                 ; f == EDGE: nothing
        je      short @@none
        sub     di,[wptr]               ; ecx = along = k * 64 = di - w->ywall
        sub     di,YWALL
        movzx   ecx,di
        sub     ecx,[py]                ; ecx = |along - y|
        jns     short @@len
        neg     ecx
@@len:  imul    ecx,[csc]               ; ly = (u32)|along - y| * (u32)csc
        ret
@@none: xor     al,al                   ; {0, 0, 0}
        ret

; extern "C" void asm_gen_view(const WallMaps *w, const TrigTables AUX *t,
;                              i32 x, i32 y, i32 angle, View *v)
; The POV is inside the map, 0 <= x, y < 4096 (as the C++, which indexes
; the maps with it).
asm_gen_view:
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     ax,[esp+16+4]           ; wptr = w
        mov     [wptr],ax
        mov     ax,[esp+16+8]           ; tptr = t
        mov     [tptr],ax
        add     ax,VIEW_COS             ; ccos = &t->view_cos[0]
        mov     [ccos],ax
        mov     eax,[esp+16+12]         ; px = x
        mov     [px],eax
        mov     eax,[esp+16+16]         ; py = y
        mov     [py],eax
        mov     ax,[esp+16+20]          ; a = angle - HALF_FOV
        sub     ax,HALF_FOV
        jns     short @@a0              ; if (a < 0) a += ANGLES
        add     ax,ANGLES
@@a0:   mov     [ang],ax
        mov     eax,[px]                ; px16 = x << 16
        shl     eax,16
        mov     [px16],eax
        mov     eax,[py]                ; py16 = y << 16
        shl     eax,16
        mov     [py16],eax
        mov     bx,[wptr]               ; bx = w
        movzx   eax,byte [px]           ; eax = x & 63 (0 <= x < 4096 here: 16 bits)
        and     al,CELL-1
        mov     [xw],eax                ; west: first = x - (x & ~63), along = x & ~63
        mov     cx,[px]                 ;   di = &xwall[x >> 6] + 1
        shr     cx,6
        add     cx,bx
        inc     cx
        mov     [xw+4],cx
        mov     word [xw+6],-1          ;   dk = -1
        neg     eax                     ; east: first = 64 - (x & 63), along + 64
        add     eax,CELL
        mov     [xe],eax
        dec     cx                      ;   di = &xwall[(x >> 6) + 1] - 1
        mov     [xe+4],cx
        mov     word [xe+6],1           ;   dk = 1
        movzx   eax,byte [py]           ; eax = y & 63
        and     al,CELL-1
        mov     [yn],eax                ; north: first = y & 63, along = y & ~63
        mov     cx,[py]                 ;   di = &ywall[along] + 64
        and     cx,-CELL
        add     cx,bx
        add     cx,YWALL+MAP_CELLS
        mov     [yn+4],cx
        mov     word [yn+6],-MAP_CELLS  ;   dk * 64 = -64
        neg     eax                     ; south: first = 64 - (y & 63), along + 64
        add     eax,CELL
        mov     [ys],eax
        sub     cx,MAP_CELLS            ;   di = &ywall[along + 64] - 64
        mov     [ys+4],cx
        mov     word [ys+6],MAP_CELLS   ;   dk * 64 = 64
        mov     ax,[esp+16+24]          ; cptr = &v->col[0]
        mov     [cptr],ax
        mov     dword [far_],0          ; farthest = 0
; the column loop: i runs with cptr (&v->col[i]) and ccos (&view_cos[i])
@@col:  mov     bx,[ang]                ; tidx = t + a * 4
        shl     bx,2
        add     bx,[tptr]
        mov     [tidx],bx
        mov     eax,[fs:bx+SEC_ABS]     ; sec = t->sec_abs[a]
        mov     [sec],eax
        mov     edx,[fs:bx+CSC_ABS]     ; csc = t->csc_abs[a]
        mov     [csc],edx
        or      ecx,-1                  ; lx = ly = 0xFFFFFFFF
        mov     [lx],ecx
        mov     [ly],ecx
        mov     dword [reach],NO_REACH  ; the first ray: unlimited
        test    edx,edx                 ; if (csc && csc < sec): steep
        jz      short @@shallow
        cmp     edx,eax
        jge     short @@shallow
; steep: XZ first, then YZ as far as it could still win
        call    xz_ray                  ; hx = ray_xz(..., NO_REACH)
        mov     [hxf],al
        mov     [hxc],esi
        test    al,al                   ; !hx.face: reach stays NO_REACH
        jz      short @@y2
        mov     [lx],ecx                ; lx = ray_length(...)
        xor     eax,eax                 ; reach = lx ? (lx - 1) / csc : 0
        jecxz   @@r2
        lea     eax,[ecx-1]
        xor     edx,edx
        div     dword [csc]
@@r2:   mov     [reach],eax
@@y2:   call    yz_ray                  ; hy = ray_yz(..., reach)
        mov     [hyf],al
        mov     [hyc],esi
        test    al,al                   ; if (hy.face) ly = ray_length(...)
        jz      short @@pick
        mov     [ly],ecx
        jmp     short @@pick
; shallow: YZ first, then XZ as far as it could still win
@@shallow:
        call    yz_ray                  ; hy = ray_yz(..., NO_REACH)
        mov     [hyf],al
        mov     [hyc],esi
        test    al,al                   ; !hy.face: reach stays NO_REACH
        jz      short @@x2
        mov     [ly],ecx                ; ly = ray_length(...)
        mov     ebx,[sec]               ; reach = sec ? ly / sec : NO_REACH
        test    ebx,ebx
        jz      short @@x2
        mov     eax,ecx
        xor     edx,edx
        div     ebx
        mov     [reach],eax
@@x2:   call    xz_ray                  ; hx = ray_xz(..., reach)
        mov     [hxf],al
        mov     [hxc],esi
        test    al,al                   ; if (hx.face) lx = ray_length(...)
        jz      short @@pick
        mov     [lx],ecx
; the nearer wins, ties to XZ: dl = style, dh = texcol, eax = length
@@pick: mov     dl,[hxf]                ; if (hx.face && lx <= ly)
        test    dl,dl
        jz      short @@tryy
        mov     eax,[lx]
        cmp     eax,[ly]
        ja      short @@tryy
        xor     si,si                   ; si = side = 0 (X wall)
        mov     dh,[hxc+2]              ; col = (hx.cross >> 16) & 63
        and     dh,TEX-1
        mov     cx,[ang]                ; east (a < 90 || a > 270): col
        cmp     cx,ANGLE_90
        jb      short @@dist
        cmp     cx,ANGLE_270
        ja      short @@dist
        xor     dh,TEX-1                ; else 63 - col
        jmp     short @@dist
@@tryy: mov     dl,[hyf]                ; else if (hy.face)
        test    dl,dl
        jz      short @@void
        mov     si,1                    ; si = side = 1 (Y wall)
        mov     eax,[ly]
        mov     dh,[hyc+2]              ; col = (hy.cross >> 16) & 63
        and     dh,TEX-1
        mov     cx,[ang]                ; south (0 < a < 180): 63 - col
        test    cx,cx
        jz      short @@dist
        cmp     cx,ANGLE_180
        jae     short @@dist
        xor     dh,TEX-1
; corrected_distance: d = ((i64)length * view_cos[i] + 2^45) >> 46, clamped
@@dist: mov     bx,[ccos]               ; edx:eax = length * t->view_cos[i]
        mov     cx,dx                   ; (cx = style, texcol)
        imul    dword [fs:bx]
        add     edx,1 << 13             ; + 2^45 (the low half gets 0)
        sar     edx,14                  ; d = >> 46
        cmp     edx,MIN_DISTANCE        ; d < MIN_DISTANCE: MIN_DISTANCE
        jge     short @@lo
        mov     dx,MIN_DISTANCE
@@lo:   cmp     edx,MAX_DISTANCE        ; d >= MAX_DISTANCE: MAX_DISTANCE - 1
        jl      short @@store
        mov     dx,MAX_DISTANCE-1
        jmp     short @@store
@@void: xor     cx,cx                   ; nothing: style 0, texcol 0,
        mov     dx,MAX_DISTANCE-1       ;   d = MAX_DISTANCE - 1
        xor     si,si                   ;   side 0
; v->col[i] = {style, texcol, d, a, side, 0}; farthest = max(farthest, d)
@@store:
        mov     bx,[cptr]
        mov     [bx],cx                 ; style, texcol
        mov     [bx+2],dx               ; distance
        mov     [bx+6],si               ; side, pad = 0
        mov     ax,[ang]
        mov     [bx+4],ax               ; angle
        movzx   edx,dx                  ; if (d > farthest) farthest = d
        cmp     edx,[far_]
        jle     short @@next
        mov     [far_],edx
@@next: add     bx,COL_SIZE             ; ++i
        mov     [cptr],bx
        add     word [ccos],4
        inc     ax                      ; if (++a == ANGLES) a = 0
        cmp     ax,ANGLES
        jne     short @@a1
        xor     ax,ax
@@a1:   mov     [ang],ax
        mov     ax,[esp+16+24]          ; i < VIEW_W: bx != &v->col[VIEW_W]
        add     ax,FARTHEST
        cmp     bx,ax
        jne     @@col
        mov     edx,[far_]              ; v->farthest = farthest
        mov     [bx],edx
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret

section .note.GNU-stack noalloc noexec nowrite progbits
