; vectors.asm -- VEC.COM for tests/emu/vectors.js: prints the int 08h, 09h,
; 1Bh and 23h vectors as "VEC seg:off seg:off seg:off seg:off" and the CPU
; fault vectors (00h, 01h, 03h, 05h, 06h, 07h, 0Ch, 0Dh) and 24h as "FVEC"
; and nine seg:off, so the
; test can compare them before and after RAYCASTR; then the machine state a
; program must give back as "STATE ffff kkkk bbbb 00mm llll": the BIOS shift
; flags 40:17-18h, 40:96h, the bytes waiting in the BIOS key buffer
; (tail - head), the video mode and the DOS memory other programs hold
; (paragraphs).
; nasm -t -f bin: TASM IDEAL operands, @@ labels; a .COM file, so no
; segments; the prelude only for its macros.  The numbers: layout.inc (the
; EXE's object directory) and asm/pc.inc.
        INCLUDE "tasm.inc"              ; the prelude's macros (no code)
        INCLUDE "layout.inc"            ; VEC_* BIOS_* DOS_GET_VECTOR VIDEO_GET_MODE
        INCLUDE "pc.inc"                ; DOS_INT DOS_PRINT VEC_TIMER Mcb ...
        ORG     PSP_ORG                 ; a .COM program starts at PSP:100h
        mov     dx,head
        mov     si,list
        call    vecs                    ; "VEC" and int 8, 9, 1Bh, 23h
        mov     dx,fhead
        mov     si,flist
        call    vecs                    ; "FVEC" and the fault vectors, 24h
        mov     dx,state
        mov     ah,DOS_PRINT
        int     DOS_INT                 ; print "STATE"
        push    ds
        mov     ax,BIOS_DATA
        mov     ds,ax
        mov     ax,[BIOS_KB_FLAGS]      ; 40:17h and 40:18h
        xchg    al,ah                   ; printed as 17h then 18h
        mov     bl,[BIOS_KB_FLAGS3]
        xor     bh,bh
        mov     cx,[BIOS_KB_TAIL]
        sub     cx,[BIOS_KB_HEAD]       ; bytes waiting
        pop     ds
        push    cx
        push    bx
        call    word4
        pop     ax
        call    word4
        pop     ax
        call    word4
        mov     ah,VIDEO_GET_MODE
        int     VEC_VIDEO               ; al = video mode
        xor     ah,ah
        call    word4
        call    held                    ; ax = memory other programs hold
        call    word4
        mov     dx,crlf
        mov     ah,DOS_PRINT
        int     DOS_INT
        mov     ax,DOS_EXIT*AH_UNIT
        int     DOS_INT

; vecs: print the $-string at dx, then " seg:off" for each vector in the
; list at si (ended by 0FFh), then CR LF
vecs:   mov     ah,DOS_PRINT
        int     DOS_INT                 ; print the head
@@next: lodsb                           ; al = vector number
        cmp     al,VEC_LIST_END
        je      short @@done
        push    si
        mov     ah,DOS_GET_VECTOR       ; es:bx = vector al
        int     DOS_INT
        mov     ax,es
        call    word4                   ; " ssss"
        mov     dl,':'
        mov     ah,DOS_PUTCHAR
        int     DOS_INT
        mov     ax,bx
        call    hex4                    ; "oooo"
        pop     si
        jmp     short @@next
@@done: mov     dx,crlf
        mov     ah,DOS_PRINT
        int     DOS_INT
        ret

; held: ax = the paragraphs (MCBs included) of every DOS memory block that
; is neither free nor VEC.COM's own (its PSP block and environment, whose
; size follows the batch's variables), walking the MCB chain to its 'Z'
held:   push    es
        mov     ah,DOS_LIST_OF_LISTS    ; es:bx = DOS's list of lists
        int     DOS_INT
        mov     es,[es:bx+LOL_FIRST_MCB] ; es = the first MCB
        xor     dx,dx                   ; dx = 0
@@mcb:  mov     ax,[es:Mcb.owner]       ; ax = the block's owner (PSP)
        test    ax,ax                   ; free?
        jz      short @@skip
        mov     cx,cs                   ; VEC.COM's own (CS = its PSP)?
        cmp     ax,cx
        je      short @@skip
        add     dx,[es:Mcb.size]        ; dx += size + 1 (the MCB)
        inc     dx
@@skip: cmp     [byte es:Mcb.type],'Z'  ; the last MCB?
        je      short @@end
        mov     ax,es                   ; es = the next MCB
        add     ax,[es:Mcb.size]
        inc     ax
        mov     es,ax
        jmp     short @@mcb
@@end:  mov     ax,dx                   ; ax = dx
        pop     es
        ret

; word4: print " " then ax as four hex digits; hex4: without the space
word4:  push    ax
        mov     dl,' '
        mov     ah,DOS_PUTCHAR
        int     DOS_INT                 ; putchar(' ')
        pop     ax
hex4:   mov     cx,WORD_BITS/NIBBLE_BITS ; for (4 digits, high first)
@@digit:
        rol     ax,NIBBLE_BITS          ;   al low nibble = the next digit
        push    ax
        call    put_hex_digit           ;   putchar(digit)
        pop     ax
        loop    @@digit
        ret
        INCLUDE "hexdigit.inc"

head:   db      'VEC$'
state:  db      'STATE$'
crlf:   db      CR,LF,'$'
fhead:  db      'FVEC$'
list:   db      VEC_TIMER,VEC_KEYBOARD,VEC_CTRL_BREAK,VEC_CTRL_C,VEC_LIST_END
flist:  db      VEC_DIVIDE,VEC_STEP,VEC_BREAKPOINT,VEC_BOUND,VEC_OPCODE,VEC_NO_FPU
        db      VEC_STACK,VEC_SEGMENT,VEC_CRITICAL,VEC_LIST_END
