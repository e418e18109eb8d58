; tasm.inc -- the prelude that lets NASM's TASM mode (`nasm -t`) read the
; asm/*.asm files as TASM IDEAL source, as Raycastr's XRAY.ASM (DDJ 1995,
; Listing Five) and id's WL_DR_A.ASM are written.  Every file starts with
;
;       INCLUDE "tasm.inc"              ; then IDEAL, P386, the segments
;
; `nasm -t` itself already gives: operand sizes inside the brackets
; ([dword fs:bp+TrigTables.csc_abs]), `@@` labels local to the last plain
; label, and the TASM words INCLUDE, IF/IFDEF/IFNDEF/ELSE/ELIF/ENDIF.
; This file adds, as macros:
;
;   IDEAL  P386                         the mode lines (P386: 16-bit segments, 386 code)
;   P387                                387 instructions (asm/float.asm)
;   CODESEG [name]  DATASEG  UDATASEG   the simplified segments (.text or .name,
;                                       .data, .bss); CODESEG STARTUP: the entry
;   PUBLIC a, b ...  EXTRN a:PROC ...   symbols shared with C++ and the linker
;   PROC name [NEAR|FAR] [arg:type, ...] a routine; C++ calls it unless NEAR
;                                       (FAR: through a near entry, below)
;   USES reg, reg ...                   pushes them; RET pops them again
;   BPFRAME                             mov bp,sp: the arguments through BP
;   RET                                 the routine's return (see below)
;   ENDP name                           its end
;   STRUC name ... ENDS name            a structure; fields are name.field,
;                                       its size name_size (TASM: SIZE name)
;   END                                 the end of the file
;
; The C++ side (clang++ -m16, cdecl) calls with `calll`: a 4-byte return
; address, then every argument in a 32-bit slot, whatever its C type; the
; routine returns with a 32-bit RET (o32 ret), result in EAX, and keeps
; EBX ESI EDI EBP DS ES FS GS, DF clear.  So a PROC that is not NEAR reads
; its arguments at [esp + USES bytes + 4 + 4 * index] and its RET is the
; USES pops and `o32 ret`; a NEAR PROC (called from asm with a 16-bit
; CALL) returns with a plain RET.  The arguments are named on the PROC
; line, as TASM allows, because NASM's TASM mode turns a separate ARG line
; into its own %arg, which addresses through an EBP frame (push ebp / mov
; ebp,esp) that these routines do not build: they use BP as a register and
; read their arguments off ESP right after the USES pushes (or through BP
; after BPFRAME), as they always have.
;
; A FAR PROC lives in a code segment of its own (CODESEG name, placed by
; src/dos/raycastr.ld after .text): C++ calls a near entry in .text with
; `calll`, and the entry calls the routine with a 16-bit CALL FAR, so the
; arguments are 8 bytes above the routine's far return address (the far
; return, then C++'s); its RET is the USES pops and RETF.
;
; The departures from TASM, each NASM's spelling of a TASM construct:
;   %macro/%endmacro  for MACRO/ENDM,  %rep/%endrep  for REPT/ENDM,
;   %assign  for `=`,  %%label  for LOCAL labels in a macro,  %1..%9  for
;   macro parameter names,  name_size  for SIZE name;  the segments are ELF
;   sections and the files end with END, which names the (non-executable)
;   stack note GNU ld wants.  Nothing else of NASM's own syntax is used in
;   asm/*.asm; tests/asm_style.sh checks that the NASM-only forms (section,
;   res*, global, BITS, o32, numeric stack offsets, `dword [`, <<) stay here.

%ifndef TASM_INC
%define TASM_INC

; IDEAL (and JUMPS, P486, ...) are nasm -t's own empty words: it reads
; Ideal-mode operands anyway.  P386 is one of them too; here it selects
; the 16-bit segments and the 386 instruction set.
%undef P386
%imacro P386 0
        BITS    16                      ; real-mode segments
        CPU     386                     ; 386 instructions and registers
%endmacro
; P387: TASM's word for the 387's instructions.  NASM has no coprocessor
; level of its own: `CPU 386` (P386) admits every x87 instruction already,
; so here P387 only marks a file as 387 code; P386 comes first.
%imacro P387 0
%endmacro

%imacro CODESEG 0-1
%ifidni %1,STARTUP
        section .startup progbits alloc exec nowrite align=16
%elifempty %1
        section .text
%else
        section .%1 progbits alloc exec nowrite
%endif
%endmacro
%idefine DATASEG  section .data
%idefine UDATASEG section .bss

%undef END                              ; nasm -t's own END is empty
%imacro END 0
        section .note.GNU-stack noalloc noexec nowrite progbits
%endmacro

; PUBLIC a, b, ...
%imacro PUBLIC 1-*
%rep %0
        global  %1
%rotate 1
%endrep
%endmacro

; EXTRN a:PROC, b:WORD, ...  (the type documents; ld needs only the name)
%imacro EXTRN 1-*
%rep %0
        __TASM_NAME %1
        extern  __tasm_name
%rotate 1
%endrep
%endmacro

; __TASM_NAME text: __tasm_name = the text's first word, up to a blank or
; a colon; __tasm_rest = what follows the blank (a string, "" if none).
%macro __TASM_NAME 1+
%defstr __tasm_s %1
%strlen __tasm_n __tasm_s
%assign __tasm_i 1
%define __tasm_rest ""
%rep __tasm_n
%substr __tasm_c __tasm_s __tasm_i
%if __tasm_c = ' '
%substr __tasm_rest __tasm_s __tasm_i+1,-1
%exitrep
%elif __tasm_c = ':'
%exitrep
%endif
%assign __tasm_i __tasm_i+1
%endrep
%substr __tasm_w __tasm_s 1,__tasm_i-1
%deftok __tasm_name __tasm_w
%endmacro

; PROC name [NEAR] [arg:type, arg:type, ...]
%imacro PROC 1-*
%ifctx proc
%error "PROC inside PROC"
%endif
%push proc
        __TASM_NAME %1
%xdefine %$name __tasm_name
%assign %$near 0
%assign %$far 0
%assign %$ret 4                         ; bytes of return addresses below the arguments
%xdefine %$args
%xdefine %$pops
%assign __tasm_uses 0                   ; bytes USES pushed (the argument bias)
%define __tasm_base esp                 ; the arguments' base register
%assign %$argi 0
%substr __tasm_f __tasm_rest 1,4        ; FAR, then the first argument (if any)
%if __tasm_f = 'FAR '
%assign %$far 1
%assign %$ret 8
%substr __tasm_rest __tasm_rest 5,-1
%endif
%deftok __tasm_first __tasm_rest
%ifidni __tasm_first,NEAR
%assign %$near 1
%elifnempty __tasm_first
        __TASM_ARG __tasm_first
%endif
%rep %0-1
%rotate 1
        __TASM_ARG %1
%endrep
%$name:
%endmacro

; one argument: its name is [__tasm_base + USES bytes + 4 + 4 * index]
; (FAR: 8 + 4 * index).
; It is defined through __TASM_ARGREF(name, offset), which ENDP turns into
; the bare name, so that ENDP can %undef it (NASM expands a name it is
; asked to %undef through %[...]; a macro does not expand inside itself).
%define __TASM_ARGREF(n,off) (__tasm_base+__tasm_uses+off)
%macro __TASM_ARG 1
        __TASM_NAME %1
%ifempty %$args
%xdefine %$args __tasm_w
%else
%xdefine %$args %$args, __tasm_w
%endif
%assign __tasm_off %$ret+4*%$argi
%define %[__tasm_name] __TASM_ARGREF(%[__tasm_name],%[__tasm_off])
%assign %$argi %$argi+1
%endmacro

; USES reg, reg, ...: push them in order; RET pops them in reverse
%imacro USES 1-*
%rep %0
        push    %1
%ifempty %$pops
%xdefine %$pops %1
%else
%xdefine %$pops %1, %$pops
%endif
%ifidni %1,ds
%assign __tasm_uses __tasm_uses+2
%elifidni %1,es
%assign __tasm_uses __tasm_uses+2
%elifidni %1,fs
%assign __tasm_uses __tasm_uses+2
%elifidni %1,gs
%assign __tasm_uses __tasm_uses+2
%elifidni %1,cs
%assign __tasm_uses __tasm_uses+2
%else
%assign __tasm_uses __tasm_uses+4    ; a 32-bit register
%endif
%rotate 1
%endrep
%endmacro

; BPFRAME: bp = sp after the USES pushes; the arguments are then read
; through BP, whose 16-bit addresses are shorter than ESP's
%imacro BPFRAME 0
        mov     bp,sp
%define __tasm_base bp
%endmacro

%macro __TASM_POPS 0-*
%rep %0
        pop     %1
%rotate 1
%endrep
%endmacro

; RET: in a PROC C++ calls, the USES pops and the 32-bit return; in a FAR
; PROC the pops and the far return; elsewhere (NEAR PROCs, plain labels) the 16-bit near return
%imacro RET 0
%ifctx proc
%if %$near
        ret
%elif %$far
        __TASM_POPS %$pops
        retf
%else
        __TASM_POPS %$pops
        o32 ret
%endif
%else
        ret
%endif
%endmacro

%macro __TASM_UNDEF 0-*                 ; the argument names, as strings
%define __TASM_ARGREF(n,off) n
%rep %0
%deftok __tasm_t %1
%undef %[__tasm_t]
%rotate 1
%endrep
%define __TASM_ARGREF(n,off) (__tasm_base+__tasm_uses+off)
%endmacro

; ENDP name: forgets the argument names
%imacro ENDP 0-1
%ifnctx proc
%error "ENDP without PROC"
%endif
        __TASM_UNDEF %$args
%pop proc
%endmacro

; STRUC is NASM's own (struc, case-insensitive); ENDS closes it
%imacro ENDS 0-1
        endstruc
%endmacro

%endif
