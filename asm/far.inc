; far.inc -- the near entry of a routine in the variants segment (CODESEG
; variants: src/dos/raycastr.ld places it in the paragraphs right after
; .text, __variants_paras from CS), for asm/cast.asm, asm/overhead.asm and
; the precision variants (asm/variants.inc).  INCLUDE it after pc.inc.

%ifndef FAR_INC
%define FAR_INC

; NEAR_ENTRY %1, %2: the PROC %1 C++ calls (in .text) calls the FAR PROC
; (or far thunk) %2 with the arguments in place.  The file has
; far_entry dd ?, the CALL FAR target: offset, segment.
%macro NEAR_ENTRY 2
PROC    %1
        mov     [word far_entry],%2     ; far_entry = CS + __variants_paras : %2
        mov     ax,cs
        add     ax,__variants_paras
        mov     [word far_entry+WORD_BYTES],ax
        call    far [far_entry]         ; %2(the same arguments)
        RET
ENDP    %1
%endmacro

%endif
