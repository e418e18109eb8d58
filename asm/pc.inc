; pc.inc -- the numbers of the machine that only the asm uses, each named
; once: the 386's own sizes and encodings, DOS and BIOS services, interrupt
; vectors, I/O ports and their commands.  The ones the C++ uses too come
; from layout.inc (src/dos/pc.h, src/dos/fault.h, game/keys.h); this is the
; only asm file whose EQUs may hold a bare number (docs/asm.md, asm_style).
; INCLUDE it after tasm.inc.

%ifndef PC_INC
%define PC_INC

; ---- the 386 ------------------------------------------------------------
BYTE_BITS       EQU 8                   ; bits a byte
WORD_BITS       EQU 16                  ; bits a word: a dword's upper half starts here
DWORD_BITS      EQU 32                  ; bits a dword
WORD_BYTES      EQU 2                   ; bytes a word: [x+WORD_BYTES] is a far pointer's segment
DWORD_BYTES     EQU 4                   ; bytes a dword (a far pointer, a vector)
PUSHAD_REGS     EQU 8                   ; the registers PUSHAD pushes
DWORD_SHIFT     EQU 2                   ; log2 DWORD_BYTES: bytes >> it = dwords
WORD_MASK       EQU 0FFFFh              ; a word of ones
FLAGS_286       EQU 0F000h              ; FLAGS bits 12..15: an 8086/186 keeps them set
FLAGS_IOPL_NT   EQU 7000h               ; FLAGS IOPL and NT: a real-mode 286 keeps them clear
OP_GS           EQU 65h                 ; the GS: prefix
OP_MOV_RM8_R8   EQU 88h                 ; mov r/m8,r8
MODRM_SI16_AL   EQU 84h                 ; ModR/M: [si+disp16], al
MOV_GS_SI16_AL_BYTES EQU 5              ; mov [gs:si+disp16],al: prefix, opcode, ModR/M, disp16
INT32_MAX       EQU 7FFFFFFFh           ; the largest i32
FPU_RC_DOWN_HI  EQU 4                   ; the 387 control word's RC = 01b (down), in its high byte

; ---- DOS: int 21h (AH), the PSP ------------------------------------------
DOS_INT         EQU 21h                 ; the DOS services' interrupt
DOS_PUTCHAR     EQU 02h                 ; print dl
DOS_PRINT       EQU 09h                 ; print the '$'-terminated string at ds:dx
DOS_KEEP        EQU 31h                 ; stay resident: al = errorlevel, dx = paragraphs
DOS_RESIZE      EQU 4Ah                 ; resize the block at es to bx paragraphs
DOS_EXIT        EQU 4Ch                 ; exit with errorlevel al
DOS_LIST_OF_LISTS EQU 52h               ; es:bx = DOS's list of lists
DOS_ERR_DENIED  EQU 5                   ; error: access denied
CRIT_FAIL       EQU 3                   ; int 24h's answer (AL): fail the call
CRIT_WRITE      EQU 01h                 ; int 24h's AH: a write
CRIT_DIRECTORY  EQU 04h                 ;   in the directory area
CRIT_ALLOW_FRI  EQU 38h                 ;   Fail, Retry and Ignore allowed
AH_UNIT         EQU 100h                ; ax = ah * AH_UNIT + al
PSP_ORG         EQU 100h                ; a .COM program starts at PSP:100h
PARA_BYTES      EQU 16                  ; bytes a paragraph
PARA_SHIFT      EQU 4                   ; log2 PARA_BYTES
LOL_FIRST_MCB   EQU -2                  ; the list of lists' word before es:bx: the first MCB
STRUC Mcb                               ; a DOS memory control block
.type           db ?                    ; 'M', or 'Z' for the last
.owner          dw ?                    ; its PSP, 0: free
.size           dw ?                    ; paragraphs after the MCB
ENDS Mcb

; ---- text ---------------------------------------------------------------
CR              EQU 13                  ; carriage return
LF              EQU 10                  ; line feed
CASE_BIT        EQU 20h                 ; a letter's bit: set lower case, clear upper case
BYTE_MASK       EQU 0FFh                ; a byte of ones
NIBBLE_BITS     EQU 4                   ; bits a hex digit
NIBBLE_MASK     EQU 0Fh                 ; a byte's low hex digit

; ---- the emulator tests' resident programs (tests/emu/crit.asm, refuse.asm)
; int 21h AX = TSR_QUERY * AH_UNIT + id asks the resident copy, which
; answers AX = id * AH_UNIT + id (DOS has no function FBh)
TSR_QUERY       EQU 0FBh
CRIT_ID         EQU 24h                 ; CRIT.COM's id
REFUSE_ID       EQU 25h                 ; REFUSE.COM's id

; ---- interrupt vectors --------------------------------------------------
VEC_TIMER       EQU 08h                 ; IRQ 0: the PIT's channel 0
VEC_KEYBOARD    EQU 09h                 ; IRQ 1: the keyboard
VEC_VIDEO       EQU 10h                 ; the BIOS video services
VEC_LIST_END    EQU 0FFh                ; the end of a list of vectors
KEYBOARD_DATA   EQU 60h                 ; port: the keyboard controller's data
KEYBOARD_STATUS EQU 64h                 ; port: its status, bit 0: a byte waits
VEC_DOS         EQU DOS_INT             ; the DOS services' vector

; ---- the 8259 PICs ------------------------------------------------------
PIC_MASTER      EQU 20h                 ; the master's command port
PIC_SLAVE       EQU 0A0h                ; the slave's command port
PIC_EOI         EQU 20h                 ; command: non-specific end of interrupt
PIC_EOI_IRQ     EQU 60h                 ; command: specific EOI of IRQ n: PIC_EOI_IRQ + n
PIC_READ_ISR    EQU 0Bh                 ; OCW3: read the in-service register
PIC_READ_IRR    EQU 0Ah                 ; OCW3: read the request register

; ---- the 8253 PIT -------------------------------------------------------
PIT_COUNTER0    EQU 40h                 ; port: counter 0
PIT_COMMAND     EQU 43h                 ; port: the mode command
PIT_MODE2       EQU 34h                 ; counter 0, low+high byte, mode 2 (rate generator)
PIT_MODE3       EQU 36h                 ; counter 0, low+high byte, mode 3 (square wave)

%endif
