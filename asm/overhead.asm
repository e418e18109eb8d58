; overhead.asm -- the near entry of the overhead map (src/render/overhead.cpp).
;
; RAYCASTR.EXE's .text has no room for overhead_map: clang compiles it into
; the variants segment (CODESEG variants, src/dos/raycastr.ld: the
; paragraphs right after .text, __variants_paras from CS), where it calls
; only its own helpers.  C++ calls asm_overhead_map here with `calll`; it
; calls overhead_thunk far, and the thunk gives overhead_map C++'s own
; frame: it keeps both return addresses, calls it with the arguments right
; above a 32-bit near return, and puts them back for the far return.  Not
; reentrant (one map is drawn at a time).
        INCLUDE "tasm.inc"
        INCLUDE "pc.inc"                ; WORD_BYTES
        INCLUDE "far.inc"               ; NEAR_ENTRY
        IDEAL
        P386

        EXTRN   __variants_paras:ABS    ; the variants segment's paragraph from CS (raycastr.ld)
        EXTRN   overhead_map:PROC       ; overhead.cpp, in the variants segment
        PUBLIC  asm_overhead_map

        UDATASEG
far_entry       dd ?                    ; the entry's CALL FAR target: offset, segment
far_return      dd ?                    ; the thunk's far return (the entry's CS:IP)
cpp_return      dd ?                    ; C++'s 32-bit near return

        CODESEG
; extern "C" void asm_overhead_map(screen, cells, v, t, x, y, palette, flat)
        NEAR_ENTRY asm_overhead_map, overhead_thunk

        CODESEG variants
; [esp] the far return, [esp+4] C++'s return, then the arguments
PROC    overhead_thunk NEAR
        pop     [dword far_return]      ; far_return = the far return
        pop     [dword cpp_return]      ; cpp_return = C++'s: the arguments at [esp]
        call    dword overhead_map      ; overhead_map(the arguments), near in this segment
        push    [dword cpp_return]      ; both returns back, as the far call left them
        push    [dword far_return]
        retf                            ; back to asm_overhead_map
ENDP    overhead_thunk

        END
