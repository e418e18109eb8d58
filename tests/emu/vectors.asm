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
; segments and no prelude.
        ORG     100h                    ; a .COM program starts at PSP:100h
        mov     dx,head
        mov     si,list
        call    vecs                    ; "VEC" and int 8, 9, 1Bh, 23h
        mov     dx,fhead
        mov     si,flist
        call    vecs                    ; "FVEC" and the fault vectors, 24h
        mov     dx,state
        mov     ah,9
        int     21h                     ; print "STATE"
        push    ds
        mov     ax,40h
        mov     ds,ax
        mov     ax,[17h]                ; 40:17h and 40:18h
        xchg    al,ah                   ; printed as 17h then 18h
        mov     bl,[96h]
        xor     bh,bh
        mov     cx,[1Ch]
        sub     cx,[1Ah]                ; bytes waiting
        pop     ds
        push    cx
        push    bx
        call    word4
        pop     ax
        call    word4
        pop     ax
        call    word4
        mov     ah,0Fh
        int     10h                     ; al = video mode
        xor     ah,ah
        call    word4
        call    held                    ; ax = memory other programs hold
        call    word4
        mov     dx,crlf
        mov     ah,9
        int     21h
        mov     ax,4C00h
        int     21h

; vecs: print the $-string at dx, then " seg:off" for each vector in the
; list at si (ended by 0FFh), then CR LF
vecs:   mov     ah,9
        int     21h                     ; print the head
@@next: lodsb                           ; al = vector number
        cmp     al,0FFh
        je      short @@done
        push    si
        mov     ah,35h                  ; es:bx = vector al
        int     21h
        mov     ax,es
        call    word4                   ; " ssss"
        mov     dl,':'
        mov     ah,2
        int     21h
        mov     ax,bx
        call    hex4                    ; "oooo"
        pop     si
        jmp     short @@next
@@done: mov     dx,crlf
        mov     ah,9
        int     21h
        ret

; held: ax = the paragraphs (MCBs included) of every DOS memory block that
; is neither free nor VEC.COM's own (its PSP block and environment, whose
; size follows the batch's variables), walking the MCB chain to its 'Z'
held:   push    es
        mov     ah,52h                  ; es:bx = DOS's list of lists
        int     21h
        mov     es,[es:bx-2]            ; es = the first MCB
        xor     dx,dx                   ; dx = 0
@@mcb:  mov     ax,[es:1]               ; ax = the block's owner (PSP)
        test    ax,ax                   ; free?
        jz      short @@skip
        mov     cx,cs                   ; VEC.COM's own (CS = its PSP)?
        cmp     ax,cx
        je      short @@skip
        add     dx,[es:3]               ; dx += size + 1 (the MCB)
        inc     dx
@@skip: cmp     [byte es:0],'Z'         ; the last MCB?
        je      short @@end
        mov     ax,es                   ; es = the next MCB
        add     ax,[es:3]
        inc     ax
        mov     es,ax
        jmp     short @@mcb
@@end:  mov     ax,dx                   ; ax = dx
        pop     es
        ret

; word4: print " " then ax as four hex digits; hex4: without the space
word4:  push    ax
        mov     dl,' '
        mov     ah,2
        int     21h                     ; putchar(' ')
        pop     ax
hex4:   mov     cx,4                    ; for (4 digits, high first)
@@digit:
        rol     ax,4                    ;   al low nibble = the next digit
        push    ax
        call    put_hex_digit           ;   putchar(digit)
        pop     ax
        loop    @@digit
        ret
        INCLUDE "hexdigit.inc"

head:   db      'VEC$'
state:  db      'STATE$'
crlf:   db      13,10,'$'
fhead:  db      'FVEC$'
list:   db      08h,09h,1Bh,23h,0FFh
flist:  db      00h,01h,03h,05h,06h,07h,0Ch,0Dh,24h,0FFh
