; tsr.inc -- what the resident probes (crit.asm, refuse.asm) share: the
; int 21h hook that leaves them resident, and the report their second run
; prints.  The including file has old21 (dd), int21 (its int 21h handler),
; install (the end of what stays resident) and the '$' strings installed
; and callsmsg; INCLUDE it after install's code.  Needs pc.inc, layout.inc.

; tsr_install: old21 = the int 21h vector, int 21h = int21, print
; installed, then stay resident with PSP..install.  Does not return.
tsr_install:
        mov     ax,DOS_GET_VECTOR*AH_UNIT+VEC_DOS ; old21 = int 21h vector
        int     DOS_INT
        mov     [word old21],bx
        mov     [word old21+WORD_BYTES],es
        mov     dx,int21                ; int 21h = int21
        mov     ax,DOS_SET_VECTOR*AH_UNIT+VEC_DOS
        int     DOS_INT
        mov     dx,installed
        mov     ah,DOS_PRINT
        int     DOS_INT                 ; print "... installed"
        mov     dx,install+PARA_BYTES-1 ; keep PSP..install, in paragraphs
        shr     dx,PARA_SHIFT
        mov     ax,DOS_KEEP*AH_UNIT     ; int 21h/31h: stay resident
        int     DOS_INT

; tsr_report(bl, bh, dx = the '$' label of bh): print callsmsg, bl, that
; label, bh (two hex digits each) and CR LF, then exit with errorlevel 0.
tsr_report:
        push    dx
        push    bx
        mov     dx,callsmsg
        mov     ah,DOS_PRINT
        int     DOS_INT                 ; "... calls="
        pop     bx
        mov     al,bl
        call    hex2                    ; nn
        pop     dx
        mov     ah,DOS_PRINT
        int     DOS_INT                 ; " answer=", " refused="
        mov     al,bh
        call    hex2                    ; the second count
        mov     dx,crlf
        mov     ah,DOS_PRINT
        int     DOS_INT
        mov     ax,DOS_EXIT*AH_UNIT
        int     DOS_INT

; hex2: print al as two hex digits
hex2:   push    ax
        shr     al,NIBBLE_BITS
        call    put_hex_digit           ; high nibble
        pop     ax
        jmp     put_hex_digit           ; low nibble (its RET is ours)
        INCLUDE "hexdigit.inc"

crlf:   db      CR,LF,'$'
