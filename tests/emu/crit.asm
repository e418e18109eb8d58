; crit.asm -- CRIT.COM for tests/emu/critical.js: what a real DOS kernel does
; on a write-protected or absent floppy, which DOSBox-X's built-in DOS never
; does (it returns error 19 at once, int 24h is not called).
;   CRIT c   stays resident: a create (int 21h/3Ch, 5Bh) of a path on A:
;            calls int 24h as DOS would (AH = 3Dh: a write to the directory
;            area, Fail/Retry/Ignore allowed; AL = 0, drive A:; DI = c, the
;            critical error code, 0 write-protected, 2 not ready; BP:SI a
;            block device header), counts the call and keeps the handler's
;            answer (AL); Fail (3) gives CF = 1, AX = 83 (fail on int 24h),
;            anything else CF = 1, AX = 5.
;   CRIT     with CRIT resident: prints "CRIT calls=nn answer=aa" (hex)
; nasm -t -f bin: TASM IDEAL operands, @@ labels; a .COM file.
        ORG     100h                    ; a .COM program starts at PSP:100h
        jmp     install

old21   dd      0                       ; DOS's int 21h
calls   db      0                       ; int 24h calls made
answer  db      0FFh                    ; the last one's AL (FFh: none)
code    dw      0                       ; DI for int 24h
device  dw      0FFFFh,0FFFFh,0         ; a block device header: next, attribute 0
        dw      0,0                     ;   strategy, interrupt
        db      1,0,0,0,0,0,0,0         ;   one unit

; int 21h: a create on A: fails through int 24h; AX = FB24h asks the counts
int21:  cmp     ax,0FB24h               ; the query?
        je      short @@query
        cmp     ah,3Ch                  ; create or create-new?
        je      short @@create
        cmp     ah,5Bh
        je      short @@create
@@dos:  jmp     far [cs:old21]          ; everything else: DOS (16:16)
@@query:
        mov     bl,[cs:calls]           ; bl = calls, bh = answer
        mov     bh,[cs:answer]
        mov     ax,2424h                ; ax = 2424h: resident
        iret
@@create:
        push    bx
        mov     bx,dx                   ; ds:bx = the path
        mov     bl,[bx]                 ; bl = its first letter
        or      bl,20h                  ; lower case
        cmp     bl,'a'                  ; not A:? to DOS
        pop     bx
        jne     short @@dos
        push    bp
        push    si
        push    di
        inc     [byte cs:calls]         ; ++calls
        mov     bp,cs                   ; bp:si = the device header
        mov     si,device
        mov     di,[cs:code]            ; di = the critical error code
        mov     ax,3D00h                ; ah = write, directory, F/R/I; al = A:
        int     24h                     ; ask the program's handler
        mov     [cs:answer],al          ; answer = al
        cmp     al,3                    ; Fail?
        mov     ax,83                   ; ax = 83: fail on int 24h
        je      short @@failed
        mov     ax,5                    ; else 5: access denied
@@failed:
        pop     di
        pop     si
        pop     bp
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    2                       ; iret without the old flags

; ---- not resident: install, or print the resident copy's counts ----------
install:
        mov     ax,0FB24h               ; resident already?
        int     21h
        cmp     ax,2424h
        je      short @@report
        mov     al,[80h]                ; a digit after "CRIT "?
        cmp     al,2
        jb      short @@hook
        mov     al,[82h]                ; al = the digit
        sub     al,'0'
        mov     [byte code],al          ; code = digit
@@hook: mov     ax,3521h                ; old21 = int 21h vector
        int     21h
        mov     [word old21],bx
        mov     [word old21+2],es
        mov     dx,int21                ; int 21h = int21
        mov     ax,2521h
        int     21h
        mov     dx,installed
        mov     ah,9
        int     21h                     ; print "CRIT installed"
        mov     dx,install+15           ; keep PSP..install, in paragraphs
        shr     dx,4
        mov     ax,3100h                ; int 21h/31h: stay resident
        int     21h
@@report:
        push    bx
        mov     dx,callsmsg
        mov     ah,9
        int     21h                     ; "CRIT calls="
        pop     bx
        push    bx
        mov     al,bl
        call    hex2                    ; nn
        mov     dx,answermsg
        mov     ah,9
        int     21h                     ; " answer="
        pop     bx
        mov     al,bh
        call    hex2                    ; aa
        mov     dx,crlf
        mov     ah,9
        int     21h
        mov     ax,4C00h
        int     21h

; hex2: print al as two hex digits
hex2:   push    ax
        shr     al,4
        call    put_hex_digit           ; high nibble
        pop     ax
        jmp     put_hex_digit           ; low nibble (its RET is ours)
        INCLUDE "hexdigit.inc"

installed: db   'CRIT installed',13,10,'$'
callsmsg:  db   'CRIT calls=$'
answermsg: db   ' answer=$'
crlf:      db   13,10,'$'
