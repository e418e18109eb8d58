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
; nasm -t -f bin: TASM IDEAL operands, @@ labels; a .COM file.  The
; numbers: layout.inc (the EXE's object directory) and asm/pc.inc.
        INCLUDE "tasm.inc"              ; the prelude's macros (no code)
        INCLUDE "layout.inc"            ; DOS_GET_VECTOR VEC_CRITICAL DOS_CREATE ...
        INCLUDE "pc.inc"                ; DOS_INT DOS_PRINT PSP_ORG ...
        ORG     PSP_ORG                 ; a .COM program starts at PSP:100h
DIGIT   EQU     PSP_TAIL+1              ; the code's digit in the tail " c"
        jmp     install

old21   dd      0                       ; DOS's int 21h
calls   db      0                       ; int 24h calls made
answer  db      CRIT_NONE               ; the last one's AL (FFh: none)
code    dw      0                       ; DI for int 24h
device  dw      WORD_MASK,WORD_MASK,0   ; a block device header: next, attribute 0
        dw      0,0                     ;   strategy, interrupt
        db      1,0,0,0,0,0,0,0         ;   one unit

; int 21h: a create on A: fails through int 24h; AX = FB24h asks the counts
int21:  cmp     ax,TSR_QUERY*AH_UNIT+CRIT_ID ; the query?
        je      short @@query
        cmp     ah,DOS_CREATE           ; create or create-new?
        je      short @@create
        cmp     ah,DOS_CREATE_NEW
        je      short @@create
@@dos:  jmp     far [cs:old21]          ; everything else: DOS (16:16)
@@query:
        mov     bl,[cs:calls]           ; bl = calls, bh = answer
        mov     bh,[cs:answer]
        mov     ax,CRIT_ID*AH_UNIT+CRIT_ID ; ax = 2424h: resident
        iret
@@create:
        push    bx
        mov     bx,dx                   ; ds:bx = the path
        mov     bl,[bx]                 ; bl = its first letter
        or      bl,CASE_BIT             ; lower case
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
        mov     ax,(CRIT_WRITE+CRIT_DIRECTORY+CRIT_ALLOW_FRI)*AH_UNIT ; ah = write, directory, F/R/I; al = A:
        int     VEC_CRITICAL            ; ask the program's handler
        mov     [cs:answer],al          ; answer = al
        cmp     al,CRIT_FAIL            ; Fail?
        mov     ax,DOS_ERR_CRITICAL     ; ax = 83: fail on int 24h
        je      short @@failed
        mov     ax,DOS_ERR_DENIED       ; else 5: access denied
@@failed:
        pop     di
        pop     si
        pop     bp
        sti                             ; IF = 1, CF = 1 in the caller's flags
        stc
        retf    WORD_BYTES              ; iret without the old flags

; ---- not resident: install, or print the resident copy's counts ----------
install:
        mov     ax,TSR_QUERY*AH_UNIT+CRIT_ID ; resident already?
        int     DOS_INT
        cmp     ax,CRIT_ID*AH_UNIT+CRIT_ID
        je      short @@report
        mov     al,[PSP_TAIL_LEN]       ; a digit after "CRIT "? (the tail " c"
        cmp     al,DIGIT+1-PSP_TAIL     ;   reaches DIGIT)
        jb      short @@hook
        mov     al,[DIGIT]              ; al = the digit
        sub     al,'0'
        mov     [byte code],al          ; code = digit
@@hook: jmp     tsr_install             ; hook int 21h, stay resident
@@report:
        mov     dx,answermsg            ; print the counts, exit
        jmp     tsr_report
        INCLUDE "tsr.inc"               ; tsr_install, tsr_report, hex2

installed: db   'CRIT installed',CR,LF,'$'
callsmsg:  db   'CRIT calls=$'
answermsg: db   ' answer=$'
