; refuse.asm -- REFUSE.COM for tests/emu/replace.js: a DOS call that fails
; where a real disk could make it fail (a sector that cannot be written, a
; driver's error), which DOSBox-X's DOS never does on its own.
;   REFUSE f n m  stays resident: the n-th to m-th call (digits 1-9) of
;                 int 21h function f (hex: 41 delete, 56 rename, 3E close)
;                 fails with CF = 1, AX = 5 (access denied) without reaching
;                 DOS.  Only calls about drive A: count: a delete or rename
;                 of a path whose first letter is A, or a close of a handle
;                 that a create-new (5Bh) of such a path returned.
;   REFUSE        with REFUSE resident: prints "REFUSE calls=nn refused=rr"
; nasm -t -f bin: TASM IDEAL operands, @@ labels; a .COM file.
        ORG     100h                    ; a .COM program starts at PSP:100h
        jmp     install

old21   dd      0                       ; DOS's int 21h
func    db      0                       ; the function refused
first   db      0                       ; calls first..last fail
last    db      0
calls   db      0                       ; calls about A: seen
refused db      0                       ; calls failed
handle  dw      0FFFFh                  ; the last create-new on A:'s handle

; int 21h: count the calls of func about A:, fail first..last of them
int21:  cmp     ax,0FB25h               ; the query?
        je      short @@query
        cmp     ah,5Bh                  ; a create-new: note its handle
        je      short @@create
        cmp     ah,[cs:func]            ; not the function refused? to DOS
        jne     short @@dos
        cmp     ah,3Eh                  ; a close: of the handle noted?
        je      short @@close
        push    bx                      ; a delete or rename: of A:?
        mov     bx,dx
        mov     bl,[bx]                 ; bl = the path's first letter
        or      bl,20h                  ; lower case
        cmp     bl,'a'
        pop     bx
        jne     short @@dos
        jmp     short @@count
@@close:
        cmp     bx,[cs:handle]          ; the handle of the create-new?
        jne     short @@dos
@@count:
        inc     [byte cs:calls]         ; ++calls
        push    ax
        mov     al,[cs:calls]           ; al = this call's number
        cmp     al,[cs:first]           ; before first or after last? DOS
        jb      short @@pass
        cmp     al,[cs:last]
        ja      short @@pass
        pop     ax
        inc     [byte cs:refused]       ; ++refused
        mov     ax,5                    ; ax = 5: access denied
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    2                       ; iret without the old flags
@@pass: pop     ax
@@dos:  jmp     far [cs:old21]          ; everything else: DOS (16:16)
@@query:
        mov     bl,[cs:calls]           ; bl = calls, bh = refused
        mov     bh,[cs:refused]
        mov     ax,2525h                ; ax = 2525h: resident
        iret
@@create:
        push    bx                      ; of a path on A:?
        mov     bx,dx
        mov     bl,[bx]                 ; bl = the path's first letter
        or      bl,20h
        cmp     bl,'a'
        pop     bx
        jne     short @@dos
        pushf                           ; call DOS as an interrupt
        call    far [cs:old21]
        jc      short @@cfail           ; created: handle = ax
        mov     [cs:handle],ax
        sti                             ; IF = 1, CF = 0 in the caller's flags
        clc
        retf    2
@@cfail:
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    2

; ---- not resident: install, or print the resident copy's counts ----------
install:
        mov     ax,0FB25h               ; resident already?
        int     21h
        cmp     ax,2525h
        je      short @@report
        mov     si,82h                  ; "f n m" after "REFUSE "
        call    hexdig                  ; func = two hex digits
        shl     al,4
        mov     ah,al
        call    hexdig
        or      al,ah
        mov     [func],al
        inc     si                      ; the space
        lodsb                           ; first = digit
        sub     al,'0'
        mov     [first],al
        inc     si
        lodsb                           ; last = digit
        sub     al,'0'
        mov     [last],al
        mov     ax,3521h                ; old21 = int 21h vector
        int     21h
        mov     [word old21],bx
        mov     [word old21+2],es
        mov     dx,int21                ; int 21h = int21
        mov     ax,2521h
        int     21h
        mov     dx,installed
        mov     ah,9
        int     21h                     ; print "REFUSE installed"
        mov     dx,install+15           ; keep PSP..install, in paragraphs
        shr     dx,4
        mov     ax,3100h                ; int 21h/31h: stay resident
        int     21h
@@report:
        push    bx
        mov     dx,callsmsg
        mov     ah,9
        int     21h                     ; "REFUSE calls="
        pop     bx
        push    bx
        mov     al,bl
        call    hex2                    ; nn
        mov     dx,refusedmsg
        mov     ah,9
        int     21h                     ; " refused="
        pop     bx
        mov     al,bh
        call    hex2                    ; rr
        mov     dx,crlf
        mov     ah,9
        int     21h
        mov     ax,4C00h
        int     21h

; hexdig: al = the hex digit at [si] (0-9, A-F), si + 1
hexdig: lodsb
        sub     al,'0'
        cmp     al,9
        jbe     short @@done
        and     al,0DFh                 ; 'A'-'0' ... upper case
        sub     al,7
@@done: ret

; hex2: print al as two hex digits
hex2:   push    ax
        shr     al,4
        call    put_hex_digit           ; high nibble
        pop     ax
        jmp     put_hex_digit           ; low nibble (its RET is ours)
        INCLUDE "hexdigit.inc"

installed:  db  'REFUSE installed',13,10,'$'
callsmsg:   db  'REFUSE calls=$'
refusedmsg: db  ' refused=$'
crlf:       db  13,10,'$'
