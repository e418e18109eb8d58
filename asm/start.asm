; start.asm -- RAYCASTR.EXE entry: CPU check, segments, BSS, memory, C++.
;
; Loaded by DOS with CS:IP and SS:SP from the MZ header (SS = DGROUP, the
; linker script puts .data/.bss/stack there) and DS = ES = PSP.  C++
; (clang -m16) calls with `calll` and the routines return with a 32-bit RET
; (tasm.inc: PROC); they keep EBX ESI EDI EBP DS ES FS GS; DF clear.
        INCLUDE "tasm.inc"
        IDEAL
        P386

        EXTRN   cxx_start:PROC                  ; int cxx_start(void): ctors + main
        EXTRN   __bss_start:BYTE, __bss_end:BYTE ; raycastr.ld: the .bss bounds
        EXTRN   __stack_top:BYTE, __prog_paras:ABS ; the stack's top, PSP..stack paragraphs
        EXTRN   cpu_fault:PROC                  ; platform.cpp: [[noreturn]] (vector, cs, ip)
        PUBLIC  _start, asm_exit, asm_crit_isr, asm_divide_isr, asm_opcode_isr
        PUBLIC  dgroup_seg, psp_seg, asm_crit_code

        CODESEG STARTUP
PROC    _start NEAR
        mov     bx,es                   ; bx = PSP segment
        mov     ax,ss                   ; ax = DGROUP
        mov     ds,ax                   ; ds = DGROUP (messages below)
        mov     [word cs:dgroup_seg],ax ; ISRs find DGROUP through cs

        ; ---- refuse an 8086/186/286: FLAGS bits 12-15 tell them apart ----
        pushf                           ; ax = FLAGS
        pop     ax
        and     ax,0FFFh                ; try to clear bits 12..15
        push    ax                      ; FLAGS = ax
        popf
        pushf                           ; ax = FLAGS as kept
        pop     ax
        and     ax,0F000h               ; 8086/186 keep them all set
        cmp     ax,0F000h               ; if (ax == 0xF000) not a 386
        je      short @@not386
        or      ax,7000h                ; try to set IOPL/NT
        push    ax                      ; FLAGS = ax
        popf
        pushf                           ; ax = FLAGS as kept
        pop     ax
        test    ax,7000h                ; a real-mode 286 keeps them clear
        jz      short @@not386

        ; ---- 386: 32-bit registers clean, ESP upper half zero -----------
        cli                             ; no interrupt on a half-set stack
        mov     esp,__stack_top         ; esp = top of DGROUP stack
        sti
        cld                             ; DF = 0 for all C++ string ops
        xor     ebp,ebp                 ; ebp = 0
        push    ds                      ; es = ds = ss (compiler assumption)
        pop     es
        mov     [psp_seg],bx            ; psp_seg = PSP (.data, not .bss)

        ; ---- zero .bss ---------------------------------------------------
        mov     di,__bss_start          ; di = first bss byte
        mov     cx,__bss_end            ; cx = bss size (multiple of 16)
        sub     cx,di
        shr     cx,1                    ; in words
        xor     ax,ax                   ; ax = 0
        rep     stosw                   ; memset(bss, 0, size)

        ; ---- give DOS back everything past the stack (int 21h/4Ah) -------
        mov     es,[psp_seg]            ; es = block to resize (PSP)
        mov     bx,__prog_paras         ; bx = paragraphs PSP..stack top
        mov     ah,4Ah                  ; int 21h/4Ah: resize the block
        int     21h                     ; resize; always shrinks, cannot fail
        push    ds                      ; es = DGROUP again
        pop     es
        xor     eax,eax                 ; the 32-bit registers start clean
        xor     ebx,ebx
        xor     ecx,ecx
        xor     edx,edx
        xor     esi,esi
        xor     edi,edi
        call    dword cxx_start         ; eax = cxx_start()
        mov     ah,4Ch                  ; exit(al)
        int     21h

@@not386:
        mov     dx,msg386               ; ds:dx = "$"-terminated message
        mov     ah,9                    ; int 21h/09h: print string
        int     21h                     ; print it (text mode untouched)
        mov     ax,4CFFh                ; errorlevel 255
        int     21h
ENDP    _start

; int 24h (plat::begin hooks it): DOS asks Abort, Retry, Ignore or Fail for
; a disk that is write protected, missing or failing.  Fail (al = 3): the
; int 21h call returns error 83, so the program reports it and leaves
; through its one exit path with text mode and every vector back; the
; reason DOS gave (DI's low byte: 0 write-protected, 2 not ready ...) is
; kept in asm_crit_code for the message.
PROC    asm_crit_isr NEAR
        push    ds                      ; keep ds
        mov     ds,[word cs:dgroup_seg] ; ds = DGROUP
        mov     ax,di                   ; asm_crit_code = di & 0xFF
        mov     [asm_crit_code],al
        pop     ds                      ; ds back
        mov     al,3                    ; return FAIL to DOS
        iret
ENDP    asm_crit_isr

; int 0 (divide error) and int 6 (invalid opcode), hooked by plat::begin.
; The CPU pushed FLAGS, CS and the IP of the faulting instruction itself, so
; an iret would run it again, for ever.  These never return: the frame is
; dropped, a fresh DGROUP stack taken and cpu_fault called, which gives
; every vector, text mode and the keyboard back, says where and exits.
PROC    asm_divide_isr NEAR
        mov     al,0                    ; vector = 0
        jmp     short fault             ; fault(vector)
ENDP    asm_divide_isr

PROC    asm_opcode_isr NEAR
        mov     al,6                    ; vector = 6
        jmp     short fault             ; fault(vector)
ENDP    asm_opcode_isr

; fault(al = vector): [sp] = the faulting IP, [sp+2] = its CS
PROC    fault NEAR
        pop     bx                      ; bx = ip
        pop     cx                      ; cx = cs
        movzx   eax,al                  ; eax = vector
        movzx   ebx,bx                  ; ebx = ip
        movzx   ecx,cx                  ; ecx = cs
        mov     dx,[word cs:dgroup_seg] ; dx = DGROUP
        mov     ss,dx                   ; ss:esp = top of the DGROUP stack
        mov     esp,__stack_top         ;   (IF = 0 since the int)
        mov     ds,dx                   ; ds = es = ss (compiler assumption)
        mov     es,dx
        cld                             ; DF = 0 for C++
        xor     ebp,ebp                 ; ebp = 0
        sti                             ; the timer and keyboard run again
        push    ebx                     ; cpu_fault(vector, cs, ip)
        push    ecx
        push    eax
        call    dword cpu_fault         ; never returns
ENDP    fault

; [[noreturn]] void asm_exit(int code)  -- after plat::die closed services
PROC    asm_exit code:dword
        mov     eax,[code]              ; al = code
        mov     ah,4Ch                  ; int 21h/4Ch: exit(al)
        int     21h                     ; exit(al)
ENDP    asm_exit

dgroup_seg dw   0                       ; DGROUP paragraph, for ISRs

        DATASEG
psp_seg dw      0                       ; the program's PSP
asm_crit_code db 0FFh                   ; the last int 24h's error code (FFh: none)
msg386  db      'RAYCASTR needs a 386 or better.', 13, 10, '$'

        END
