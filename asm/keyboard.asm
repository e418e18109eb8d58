; keyboard.asm -- int 9 key-state handler and the Ctrl-Break/Ctrl-C hooks.
;
; kb_state[i] = 1 while key i is held; kb_hit[i] = 1 once it was pressed,
; until plat::key_hit() reads it (a tap shorter than a frame is not lost).
; i = scancode & 7Fh, or'ed with 80h when the code followed an E0 prefix
; (grey arrows, right Ctrl ...).  An E1 starts the Pause sequence (E1 1D 45
; E1 9D C5): its bytes are swallowed while they match it, and the first one
; that does not (a buffer that dropped the rest) is a key like any other.
; The E1 marks Pause pressed in kb_hit[KEY_PAUSE] (keys.h).  The
; BIOS handler is never chained, so its type-ahead buffer never fills and
; never beeps.  Ctrl+Break and Ctrl+C set kb_break; so do int 1Bh (BIOS)
; and int 23h (DOS), which simply return.
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; KEY_CTRL KEY_E0 KEY_PAUSE KEY_C KEY_BREAK
        INCLUDE "pc.inc"                ; DOS_INT KEYBOARD_DATA PIC_* ...

        EXTRN   dgroup_seg:WORD                 ; start.asm: DGROUP, for ISRs
        PUBLIC  kb_state, kb_hit, kb_break, kb_isr
        PUBLIC  asm_input_install, asm_input_restore, asm_break_isr

        CODESEG
;---------------------------------------------------------------------------
; int 9: one byte from the keyboard controller per interrupt
PROC    kb_isr NEAR
        push    ax                      ; an ISR keeps every register
        push    bx
        push    ds
        mov     ds,[word cs:dgroup_seg] ; ds = DGROUP
        in      al,KEYBOARD_DATA        ; al = scancode byte
        movzx   bx,[byte kb_skip]       ; bx = place in the Pause sequence
        test    bx,bx                   ; inside one (0: no)?
        jnz     short @@pause
@@key:  cmp     al,KEY_PREFIX_E0        ; if (al == 0xE0) prefix = 0x80
        je      short @@e0
        cmp     al,KEY_PREFIX_E1        ; if (al == 0xE1) a Pause begins
        je      short @@e1
        movzx   bx,al                   ; bx = code & 0x7F
        and     bl,KEY_RELEASE-1
        or      bl,[byte kb_prefix]     ;    | prefix
        mov     [byte kb_prefix],0      ; prefix = 0
        shr     al,BYTE_BITS-1          ; al = released
        xor     al,1                    ; al = pressed
        mov     [byte kb_state+bx],al   ; kb_state[bx] = pressed
        jz      short @@eoi             ; releases need no more checks
        mov     [byte kb_hit+bx],al     ; kb_hit[bx] = 1 until read
        cmp     bl,KEY_BREAK            ; Ctrl+Break or Ctrl+C?
        je      short @@ctrl
        cmp     bl,KEY_C                ; if (bl != 'C') done
        jne     short @@eoi
@@ctrl: mov     al,[byte kb_state+KEY_CTRL] ; al = left Ctrl | right Ctrl
        or      al,[byte kb_state+KEY_E0+KEY_CTRL]
        or      [byte kb_break],al      ; kb_break |= ctrl held
        jmp     short @@eoi
@@e0:   mov     [byte kb_prefix],KEY_E0 ; next code is an E0 key
        jmp     short @@eoi
@@e1:   mov     [byte kb_skip],1        ; skip = 1: pause_seq[1] comes next
        mov     [byte kb_hit+KEY_PAUSE],1 ; kb_hit[KEY_PAUSE] = 1 until read
        jmp     short @@eoi
@@pause:
        mov     [byte kb_skip],0        ; skip = 0 unless al goes on with it
        cmp     al,[byte cs:pause_seq+bx] ; if (al != pause_seq[skip])
        jne     short @@key             ;   it is a key: handle it so
        inc     bx                      ; ++skip
        cmp     bx,PAUSE_LEN            ; if (skip == 6) the sequence is whole
        je      short @@eoi
        mov     [byte kb_skip],bl       ; kb_skip = skip: drop this byte
@@eoi:  mov     al,PIC_EOI              ; non-specific EOI to the master PIC
        out     PIC_MASTER,al
        pop     ds                      ; registers back
        pop     bx
        pop     ax
        iret                            ; return from the interrupt
ENDP    kb_isr

pause_seq db    KEY_PREFIX_E1, KEY_CTRL, KEY_NUM, KEY_PREFIX_E1, KEY_RELEASE+KEY_CTRL, KEY_RELEASE+KEY_NUM ; what the Pause key sends
PAUSE_LEN EQU   $-pause_seq             ; its length

; int 1Bh (BIOS Ctrl-Break) and int 23h (DOS Ctrl-C): note it, carry on;
; plat::begin hooks both from the start, asm_input_install again with int 9
PROC    asm_break_isr NEAR
        push    ds                      ; keep ds
        mov     ds,[word cs:dgroup_seg] ; ds = DGROUP
        mov     [byte kb_break],1       ; kb_break = 1
        pop     ds                      ; ds back
        iret                            ; return from the interrupt
ENDP    asm_break_isr

;---------------------------------------------------------------------------
; Vector bookkeeping: old_vec[k] = previous handler of vec_num[k]
; void hook(al = vector, dx = handler, si = slot)
PROC    hook NEAR
        push    es                      ; keep es
        mov     ah,DOS_GET_VECTOR       ; es:bx = old vector
        int     DOS_INT
        mov     [word cs:si],bx         ; slot = old vector
        mov     [word cs:si+WORD_BYTES],es
        push    ds                      ; keep ds
        push    cs                      ; ds:dx = new handler
        pop     ds
        mov     ah,DOS_SET_VECTOR       ; int 21h/25h: set the vector
        int     DOS_INT
        pop     ds                      ; ds, es back
        pop     es
        RET
ENDP    hook

; void unhook(al = vector, si = slot): only if hooked, then slot = 0
PROC    unhook NEAR
        cmp     [dword cs:si],0         ; never hooked (or already restored)?
        je      short @@done
        push    ds                      ; keep ds
        lds     dx,[cs:si]              ; ds:dx = old vector
        mov     ah,DOS_SET_VECTOR       ; int 21h/25h: set the vector
        int     DOS_INT
        pop     ds                      ; ds back
        mov     [dword cs:si],0         ; slot = 0: restore only once
@@done: RET
ENDP    unhook

; extern "C" void asm_input_install(void)
PROC    asm_input_install
        USES    ebx, esi
        mov     al,VEC_CTRL_C           ; Ctrl-C first: DOS must not kill us
        mov     dx,asm_break_isr
        mov     si,old23
        call    hook                    ; hook(23h, asm_break_isr, &old23)
        mov     al,VEC_CTRL_BREAK
        mov     dx,asm_break_isr
        mov     si,old1B
        call    hook                    ; hook(1Bh, asm_break_isr, &old1B)
        mov     al,VEC_KEYBOARD
        mov     dx,kb_isr
        mov     si,old09
        call    hook                    ; hook(09h, kb_isr, &old09)
        RET
ENDP    asm_input_install

; extern "C" void asm_input_restore(void)  -- idempotent
PROC    asm_input_restore
        USES    esi
        mov     al,VEC_KEYBOARD
        mov     si,old09
        call    unhook                  ; unhook(09h, &old09)
        mov     al,VEC_CTRL_BREAK
        mov     si,old1B
        call    unhook                  ; unhook(1Bh, &old1B)
        mov     al,VEC_CTRL_C
        mov     si,old23
        call    unhook                  ; unhook(23h, &old23)
        RET
ENDP    asm_input_restore

old09   dd      0                       ; previous int 9 handler
old1B   dd      0                       ; previous int 1Bh handler
old23   dd      0                       ; previous int 23h handler

        UDATASEG
kb_state  db    KEY_CODES dup (?)       ; held keys, see keys.h
kb_hit    db    KEY_CODES dup (?)       ; pressed since last asked
kb_break  db    ?                       ; Ctrl-Break / Ctrl-C seen
kb_prefix db    ?                       ; 80h after an E0 byte
kb_skip   db    ?                       ; Pause bytes matched so far (0: none)

        END
