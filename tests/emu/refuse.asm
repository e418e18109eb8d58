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
; nasm -t -f bin: TASM IDEAL operands, @@ labels; a .COM file.  The
; numbers: layout.inc (the EXE's object directory) and asm/pc.inc.
        INCLUDE "tasm.inc"              ; the prelude's macros (no code)
        INCLUDE "layout.inc"            ; DOS_GET_VECTOR VEC_CRITICAL DOS_CREATE ...
        INCLUDE "pc.inc"                ; DOS_INT DOS_PRINT PSP_ORG ...
        ORG     PSP_ORG                 ; a .COM program starts at PSP:100h
        jmp     install

old21   dd      0                       ; DOS's int 21h
func    db      0                       ; the function refused
first   db      0                       ; calls first..last fail
last    db      0
calls   db      0                       ; calls about A: seen
refused db      0                       ; calls failed
handle  dw      WORD_MASK               ; the last create-new on A:'s handle

; int 21h: count the calls of func about A:, fail first..last of them
int21:  cmp     ax,TSR_QUERY*AH_UNIT+REFUSE_ID ; the query?
        je      short @@query
        cmp     ah,DOS_CREATE_NEW       ; a create-new: note its handle
        je      short @@create
        cmp     ah,[cs:func]            ; not the function refused? to DOS
        jne     short @@dos
        cmp     ah,DOS_CLOSE            ; a close: of the handle noted?
        je      short @@close
        push    bx                      ; a delete or rename: of A:?
        mov     bx,dx
        mov     bl,[bx]                 ; bl = the path's first letter
        or      bl,CASE_BIT             ; lower case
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
        mov     ax,DOS_ERR_DENIED       ; ax = 5: access denied
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    WORD_BYTES              ; iret without the old flags
@@pass: pop     ax
@@dos:  jmp     far [cs:old21]          ; everything else: DOS (16:16)
@@query:
        mov     bl,[cs:calls]           ; bl = calls, bh = refused
        mov     bh,[cs:refused]
        mov     ax,REFUSE_ID*AH_UNIT+REFUSE_ID ; ax = 2525h: resident
        iret
@@create:
        push    bx                      ; of a path on A:?
        mov     bx,dx
        mov     bl,[bx]                 ; bl = the path's first letter
        or      bl,CASE_BIT
        cmp     bl,'a'
        pop     bx
        jne     short @@dos
        pushf                           ; call DOS as an interrupt
        call    far [cs:old21]
        jc      short @@cfail           ; created: handle = ax
        mov     [cs:handle],ax
        sti                             ; IF = 1, CF = 0 in the caller's flags
        clc
        retf    WORD_BYTES              ; iret without the old flags
@@cfail:
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    WORD_BYTES              ; iret without the old flags

; ---- not resident: install, or print the resident copy's counts ----------
install:
        mov     ax,TSR_QUERY*AH_UNIT+REFUSE_ID ; resident already?
        int     DOS_INT
        cmp     ax,REFUSE_ID*AH_UNIT+REFUSE_ID
        je      short @@report
        mov     si,PSP_TAIL+1           ; "f n m" after "REFUSE "
        call    hexdig                  ; func = two hex digits
        shl     al,NIBBLE_BITS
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
        jmp     tsr_install             ; hook int 21h, stay resident
@@report:
        mov     dx,refusedmsg           ; print the counts, exit
        jmp     tsr_report

; hexdig: al = the hex digit at [si] (0-9, A-F), si + 1
hexdig: lodsb
        sub     al,'0'
        cmp     al,'9'-'0'
        jbe     short @@done
        and     al,BYTE_MASK-CASE_BIT   ; 'A'-'0' ... upper case
        sub     al,'A'-'9'-1
@@done: ret

        INCLUDE "tsr.inc"               ; tsr_install, tsr_report, hex2

installed:  db  'REFUSE installed',CR,LF,'$'
callsmsg:   db  'REFUSE calls=$'
refusedmsg: db  ' refused=$'
