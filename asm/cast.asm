; cast.asm -- the 386 versions of ray_xz and ray_yz (src/cast.cpp),
; bit-exact to the C++.  The wall maps are in DGROUP (DS), the trig tables
; in FS (AUX).  The AxisHit goes out through a pointer (src/dos/asm_routines.cpp
; wraps these to the C++ signature).
BITS 16
CPU 386

global asm_ray_xz, asm_ray_yz

ANGLE_90  equ 360                       ; engine units, 1/4 degree
ANGLE_180 equ 720
ANGLE_270 equ 1080
CELL      equ 64
MAP_CELLS equ 64
WORLD     equ 4096
EDGE      equ 0FFh
XSTEP_Y   equ 2*1440*4                  ; offsetof(TrigTables, xstep_y)
YSTEP_X   equ 3*1440*4                  ; offsetof(TrigTables, ystep_x)
YWALL     equ MAP_CELLS*(MAP_CELLS+1)   ; offsetof(WallMaps, ywall)

; Arguments after the four saved registers:
ARG_W         equ 16+4                      ; const WallMaps *w
ARG_T         equ 16+8                      ; const TrigTables AUX *t
ARG_X         equ 16+12                     ; i32 x
ARG_Y         equ 16+16                     ; i32 y
ARG_ANGLE     equ 16+20                     ; i32 angle
ARG_REACH     equ 16+24                     ; i32 reach
ARG_OUT       equ 16+28                     ; AxisHit *out {u8 face; i32 along; i32 cross}
MAX_LINES     equ MAP_CELLS+1               ; boundaries a line crosses

section .text

; On entry: edi = along (first boundary), ecx = the POV on the stepping
; axis, ax = angle, bp = dk * boundary stride.  Leaves esi = cross at the
; first boundary (%2 = its POV coordinate), edx = step (%1 = table) and
; cx = n, the boundaries within reach (boundaries_within in cast.cpp).
%macro FIRST_STEP 2
        mov     bx,[esp+ARG_T]              ; ebx = step = t->table[angle]
        shl     ax,2
        add     bx,ax
        mov     ebx,[fs:bx+%1]
        mov     eax,edi                 ; eax = |along - pov|
        sub     eax,ecx
        jns     short %%abs
        neg     eax
%%abs:  mov     ecx,[esp+ARG_REACH]     ; n = reach < first ? 0
        sub     ecx,eax                 ;   : (reach - first) / 64 + 1
        jge     short %%some
        xor     ecx,ecx
        jmp     short %%mul
%%some: shr     ecx,6
        inc     ecx
        cmp     ecx,MAX_LINES           ; at most 65
        jbe     short %%mul
        mov     cx,MAX_LINES
%%mul:  imul    ebx                     ; edx:eax = |along - pov| * step
        shrd    eax,edx,6               ; eax = (i32)(that >> 6)
        mov     esi,[esp+%2]            ; cross = (pov' << 16) + eax
        shl     esi,16
        add     esi,eax
        mov     edx,ebx                 ; edx = step
%endmacro

; *out = {al, k << 6, esi}; cx = k * boundary stride, %1 = the shift
; that makes it k << 6.  Then returns.
%macro STORE 1
        mov     bx,[esp+ARG_OUT]            ; out->face = f
        mov     [bx],al
        movzx   ecx,cx
%if %1
        shl     ecx,%1                  ; along = k << 6
%endif
        mov     [bx+4],ecx              ; out->along
        mov     [bx+8],esi              ; out->cross
        pop     edi
        pop     esi
        pop     ebx
        pop     ebp
        o32 ret
%endmacro

; extern "C" void asm_ray_xz(const WallMaps *w, const TrigTables AUX *t,
;                            i32 x, i32 y, i32 angle, i32 reach, AxisHit *out)
asm_ray_xz:
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     ax,[esp+ARG_ANGLE]          ; if (angle == 90 || angle == 270)
        cmp     ax,ANGLE_90             ;   return {0, 0, 0}
        je      @@none
        cmp     ax,ANGLE_270
        je      @@none
        mov     ecx,[esp+ARG_X]             ; ecx = x
        mov     edi,ecx                 ; along = x & ~(CELL - 1)
        and     edi,-CELL
        mov     bp,1                    ; dk = east ? 1 : -1
        cmp     ax,ANGLE_90             ; east = angle < 90 || angle > 270
        jb      short @@east
        cmp     ax,ANGLE_270
        ja      short @@east
        neg     bp
        jmp     short @@dir
@@east: add     edi,CELL                ;   along += CELL
@@dir:  FIRST_STEP XSTEP_Y,ARG_Y
        sar     edi,6                   ; di = &w->xwall[k], k = along >> 6
        add     di,[esp+ARG_W]
        jcxz    @@none                  ; no boundary within reach
        jmp     short @@test
; register map of the walk (walk<MAP_CELLS, 1>):
;   esi = cross (16.16 y)    edx = step    ds:di = &xwall[k]    bp = dk
;   cx = boundaries left    bx = line offset (cross >> 22) * 64    al = face
@@next: dec     cx                      ; --n == 0: nothing within reach
        jz      short @@none
        add     di,bp                   ; k += dk
        add     esi,edx                 ; cross += step
@@test: mov     ebx,esi                 ; bx = cross >> 16
        shr     ebx,16
        cmp     bx,WORLD                ; (u32)cross >= WORLD << 16: left
        jae     short @@none
        and     bx,(MAP_CELLS-1)*MAP_CELLS ; bx = (cross >> 22) * MAP_CELLS
        mov     al,[bx+di]              ; f = xwall[line + k]
        test    al,al                   ; f == 0: keep walking
        jz      short @@next
        cmp     al,EDGE                 ; f == EDGE: nothing
        jne     short @@hit
@@none: xor     al,al                   ; {0, 0, 0}: f = 0, k = 0, cross = 0
        xor     esi,esi
        mov     di,[esp+ARG_W]
@@hit:  mov     cx,di                   ; cx = k = di - w->xwall
        sub     cx,[esp+ARG_W]
        STORE   6

; extern "C" void asm_ray_yz(const WallMaps *w, const TrigTables AUX *t,
;                            i32 x, i32 y, i32 angle, i32 reach, AxisHit *out)
asm_ray_yz:
        push    ebp
        push    ebx
        push    esi
        push    edi
        mov     ax,[esp+ARG_ANGLE]          ; if (angle == 0 || angle == 180)
        test    ax,ax                   ;   return {0, 0, 0}
        je      @@none
        cmp     ax,ANGLE_180
        je      @@none
        mov     ecx,[esp+ARG_Y]             ; ecx = y
        mov     edi,ecx                 ; along = y & ~(CELL - 1)
        and     edi,-CELL
        mov     bp,-MAP_CELLS           ; dk * MAP_CELLS = south ? 64 : -64
        cmp     ax,ANGLE_180            ; south = 0 < angle < 180
        jae     short @@dir
        neg     bp
        add     edi,CELL                ;   along += CELL
@@dir:  FIRST_STEP YSTEP_X,ARG_X
        add     di,[esp+ARG_W]              ; di = &w->ywall[k * 64] = along
        add     di,YWALL
        jcxz    @@none                  ; no boundary within reach
        jmp     short @@test
; register map of the walk (walk<1, MAP_CELLS>):
;   esi = cross (16.16 x)    edx = step    ds:di = &ywall[k * 64]
;   bp = dk * 64    cx = boundaries left    bx = column cross >> 22    al = face
@@next: dec     cx                      ; --n == 0: nothing within reach
        jz      short @@none
        add     di,bp                   ; k += dk
        add     esi,edx                 ; cross += step
@@test: mov     ebx,esi                 ; bx = cross >> 22
        shr     ebx,22
        cmp     bx,MAP_CELLS            ; (u32)cross >= WORLD << 16: left
        jae     short @@none
        mov     al,[bx+di]              ; f = ywall[k * 64 + column]
        test    al,al                   ; f == 0: keep walking
        jz      short @@next
        cmp     al,EDGE                 ; f == EDGE: nothing
        jne     short @@hit
@@none: xor     al,al                   ; {0, 0, 0}: f = 0, k = 0, cross = 0
        xor     esi,esi
        mov     di,[esp+ARG_W]
        add     di,YWALL
@@hit:  mov     cx,di                   ; cx = k * 64 = di - w->ywall = along
        sub     cx,[esp+ARG_W]
        sub     cx,YWALL
        STORE   0

section .note.GNU-stack noalloc noexec nowrite progbits
