; variants.inc -- what the precision variants' asm (asm/dda.asm, asm/fine.asm,
; asm/float.asm) has in common: the near entry C++ calls, the wrap of an
; angle, the clamp of a distance and the store of a Slice.  Each file expands the ones it uses
; with its own scratch (far_entry, slice_ptr), so no variable is shared
; between two variants.
        INCLUDE "pc.inc"                ; WORD_BYTES ...
        INCLUDE "far.inc"               ; NEAR_ENTRY

; WRAP reg, turn: an angle just added to (the flags are the ADD's), in
; -turn .. 2 turn - 1, wrapped to 0 .. turn - 1 as the C++ wraps it.
%macro WRAP 2
        jns     short %%pos             ; a < 0: a += turn
        add     %1,%2
%%pos:  cmp     %1,%2                   ; a >= turn: a -= turn
        jl      short %%done
        sub     %1,%2
%%done:
%endmacro

; CLAMP_DISTANCE: the PROC below, for the variants whose column ends in a
; distance to clamp (fine, float).
%macro CLAMP_DISTANCE 0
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
%endmacro

; STORE_SLICE: the PROC below; the file has slice_ptr dw ? (&v->slice[i]).
%macro STORE_SLICE 0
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
%endmacro
