; vectors.asm -- VEC.COM for tests/emu/vectors.js: prints the int 08h, 09h,
; 1Bh and 23h vectors as "VEC seg:off seg:off seg:off seg:off", so the
; test can compare them before and after RAYCASTR.  nasm -t -f bin.
        org     100h
        mov     dx,head
        mov     ah,9
        int     21h                     ; print "VEC"
        mov     si,list
@@next: lodsb                           ; al = vector number
        test    al,al
        jz      short @@done
        push    si
        mov     ah,35h                  ; es:bx = vector al
        int     21h
        mov     ax,es
        call    word4                   ; " ssss"
        mov     dl,':'
        mov     ah,2
        int     21h
        mov     ax,bx
        call    word4.bare              ; "oooo"
        pop     si
        jmp     short @@next
@@done: mov     dx,crlf
        mov     ah,9
        int     21h
        mov     ax,4C00h
        int     21h

; print " " then ax as four hex digits (word4.bare: without the space)
word4:  push    ax
        mov     dl,' '
        mov     ah,2
        int     21h
        pop     ax
.bare:  mov     cx,4
.digit: rol     ax,4
        push    ax
        and     al,0Fh
        add     al,'0'
        cmp     al,'9'
        jbe     short .out
        add     al,7
.out:   mov     dl,al
        mov     ah,2
        int     21h
        pop     ax
        loop    .digit
        ret

head:   db      'VEC$'
crlf:   db      13,10,'$'
list:   db      08h,09h,1Bh,23h,0
