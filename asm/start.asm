; start.asm -- RAYCASTR.EXE entry: CPU check, segments, BSS, memory, C++.
;
; Loaded by DOS with CS:IP and SS:SP from the MZ header (SS = DGROUP, the
; linker script puts .data/.bss/stack there) and DS = ES = PSP.  C++
; (clang -m16) calls with `calll` and the routines return with a 32-bit RET
; (tasm.inc: PROC); they keep EBX ESI EDI EBP DS ES FS GS; DF clear.
        INCLUDE "tasm.inc"
        INCLUDE "layout.inc"            ; FAULT_CODE_LEN VEC_* DOS_GET_VECTOR ...
        INCLUDE "pc.inc"                ; DOS_INT FLAGS_286 PIC_* ...
        IDEAL
        P386

        EXTRN   cxx_start:PROC                  ; int cxx_start(void): ctors + main
        EXTRN   __bss_start:BYTE, __bss_end:BYTE ; raycastr.ld: the .bss bounds
        EXTRN   __stack_top:BYTE, __prog_paras:ABS ; the stack's top, PSP..stack paragraphs
        EXTRN   cpu_fault:PROC                  ; platform.cpp: [[noreturn]] (vector, cs, ip)
        EXTRN   fault_action:PROC               ; fault.cpp: bool (vector, in_service, code), variants segment
        EXTRN   __variants_paras:ABS            ; the variants segment's paragraph from CS (raycastr.ld)
        PUBLIC  _start, asm_exit, asm_crit_isr, asm_fault_install, asm_fault_restore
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
        and     ax,WORD_MASK-FLAGS_286  ; try to clear bits 12..15
        push    ax                      ; FLAGS = ax
        popf
        pushf                           ; ax = FLAGS as kept
        pop     ax
        and     ax,FLAGS_286            ; 8086/186 keep them all set
        cmp     ax,FLAGS_286            ; if (ax == 0xF000) not a 386
        je      short @@not386
        or      ax,FLAGS_IOPL_NT        ; try to set IOPL/NT
        push    ax                      ; FLAGS = ax
        popf
        pushf                           ; ax = FLAGS as kept
        pop     ax
        test    ax,FLAGS_IOPL_NT        ; a real-mode 286 keeps them clear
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
        mov     ah,DOS_RESIZE           ; int 21h/4Ah: resize the block
        int     DOS_INT                 ; resize; always shrinks, cannot fail
        push    ds                      ; es = DGROUP again
        pop     es
        xor     eax,eax                 ; the 32-bit registers start clean
        xor     ebx,ebx
        xor     ecx,ecx
        xor     edx,edx
        xor     esi,esi
        xor     edi,edi
        call    dword cxx_start         ; eax = cxx_start()
        mov     ah,DOS_EXIT             ; exit(al)
        int     DOS_INT

@@not386:
        mov     dx,msg386               ; ds:dx = "$"-terminated message
        mov     ah,DOS_PRINT            ; int 21h/09h: print string
        int     DOS_INT                 ; print it (text mode untouched)
        mov     ax,DOS_EXIT*AH_UNIT+EXIT_NO_386 ; errorlevel 255
        int     DOS_INT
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
        mov     al,CRIT_FAIL            ; return FAIL to DOS
        iret
ENDP    asm_crit_isr

; ---- CPU faults: int 0, 1, 3, 5, 6, 7, 0Ch, 0Dh (asm_fault_install) -------
; In real mode these vectors are shared: int 5 is also the BIOS Print
; Screen (int 9 calls it), int 0Ch and 0Dh are also IRQ 4 and 5.  Each
; entry pushes its vector and goes to dispatch, which gathers what tells
; them apart (the master PIC's in-service register, the 16 bytes at the
; CS:IP the CPU pushed) and asks fault_action (src/dos/fault.cpp, a pure
; function the host unit tests run) on a stack of its own: chain to the
; handler found, or leave through cpu_fault.  A fault pushes the IP of the
; faulting instruction itself, so an iret would run it again, for ever.
; Never run on a good day, so all of it lives in the variants segment
; (CODESEG variants, with fault_action): the vectors point there, and
; calls among them are near; only the jump to cpu_fault goes far.
        CODESEG variants
STRUC FaultFrame                        ; the stack as dispatch sees it
.es             dw ?                    ; the interrupted code's es, ds
.ds             dw ?
.regs           dd PUSHAD_REGS dup (?)  ; its pushad
.vector         dw ?                    ; the entry's vector number
.ip             dw ?                    ; what the CPU pushed: ip, cs, flags
.cs             dw ?
.flags          dw ?
ENDS FaultFrame
STRUC FaultArgs                         ; fault_action's arguments as pushed
.vector         dd ?
.in_service     dd ?
.code           dd ?
ENDS FaultArgs

PROC    asm_divide_isr NEAR             ; int 0: divide error
        push    VEC_DIVIDE              ; vector 0
        jmp     short dispatch
ENDP    asm_divide_isr
PROC    asm_step_isr NEAR               ; int 1: single step (TF)
        push    VEC_STEP                ; vector 1
        jmp     short dispatch
ENDP    asm_step_isr
PROC    asm_break3_isr NEAR             ; int 3: INT3 breakpoint
        push    VEC_BREAKPOINT          ; vector 3
        jmp     short dispatch
ENDP    asm_break3_isr
PROC    asm_bound_isr NEAR              ; int 5: BOUND, or Print Screen
        push    VEC_BOUND               ; vector 5
        jmp     short dispatch
ENDP    asm_bound_isr
PROC    asm_opcode_isr NEAR             ; int 6: invalid opcode
        push    VEC_OPCODE              ; vector 6
        jmp     short dispatch
ENDP    asm_opcode_isr
PROC    asm_nofpu_isr NEAR              ; int 7: coprocessor not available
        push    VEC_NO_FPU              ; vector 7
        jmp     short dispatch
ENDP    asm_nofpu_isr
PROC    asm_stack_isr NEAR              ; int 0Ch: stack fault, or IRQ 4
        push    VEC_STACK               ; vector 0Ch
        jmp     short dispatch
ENDP    asm_stack_isr
PROC    asm_gp_isr NEAR                 ; int 0Dh: segment overrun, or IRQ 5
        push    VEC_SEGMENT             ; vector 0Dh
        jmp     short dispatch
ENDP    asm_gp_isr

; dispatch: [sp] = vector, then the CPU's ip, cs, flags (IF = 0)
PROC    dispatch NEAR
        pushad                          ; keep every register
        push    ds
        push    es
        mov     bp,sp                   ; ss:bp = the FaultFrame
        mov     [cs:dispatch_esp],esp   ; the interrupted stack, kept
        mov     [cs:dispatch_ss],ss
        cld                             ; DF = 0 (the flags come back on iret)
        mov     es,[word cs:fault_dgroup] ; es:di = fault_code
        mov     di,fault_code
        lds     si,[bp+FaultFrame.ip]        ; ds:si = the pushed cs:ip
        mov     cx,FAULT_CODE_LEN       ; memcpy(fault_code, cs:ip, 16)
        rep     movsb
        mov     ds,[word cs:fault_dgroup] ; ds = DGROUP
        mov     al,PIC_READ_ISR         ; OCW3: read the in-service register
        out     PIC_MASTER,al
        in      al,PIC_MASTER           ; al = master ISR
        movzx   ebx,al                  ; ebx = in_service
        mov     al,PIC_READ_IRR         ; OCW3: back to the request register
        out     PIC_MASTER,al
        movzx   eax,[word bp+FaultFrame.vector] ; eax = vector
        mov     dx,ds                   ; ss:esp = dispatch_stack's top
        mov     ss,dx
        mov     esp,dispatch_top
        mov     es,dx                   ; es = ds = ss (compiler assumption)
        push    eax                     ; keep the vector
        mov     edx,fault_code          ; fault_action(vector, in_service, code)
        push    edx
        push    ebx
        push    eax
        call    dword fault_action      ; al = 1: a fault, 0: not ours (near: this segment)
        add     esp,FaultArgs_size      ; drop the arguments
        pop     ecx                     ; ecx = vector
        mov     ss,[cs:dispatch_ss]     ; back on the interrupted stack
        mov     esp,[cs:dispatch_esp]
        mov     bp,sp                   ; ss:bp = the FaultFrame
        test    al,al                   ; a fault (a C++ bool: al only)?
        jnz     short @@fault
        mov     bx,cx                   ; chain_to = fault_old[vector]
        shl     bx,DWORD_SHIFT          ;   (4 bytes a vector)
        mov     eax,[fault_old+bx]      ;   (ds = DGROUP still)
        mov     [cs:chain_to],eax
        pop     es                      ; the registers as they were
        pop     ds
        popad
        add     sp,WORD_BYTES           ; drop the vector: the CPU's frame
        jmp     far [cs:chain_to]       ; the old handler, as if called
@@fault:
        movzx   ebx,[word bp+FaultFrame.ip] ; ebx = ip
        movzx   edx,[word bp+FaultFrame.cs] ; edx = cs
        jmp     fault                   ; fault(ecx = vector, edx = cs, ebx = ip)
ENDP    dispatch

; fault(ecx = vector, edx = cs, ebx = ip): never returns.  Every IRQ still
; in service (a fault inside the int 8 or int 9 handler, or in what they
; call) was interrupted for good: each gets its specific EOI, master and
; slave, before interrupts come back, or the PIC would hold the keyboard
; and the timer off for the next program; a scan code the keyboard
; controller still holds is read, or it would raise no IRQ 1 again.  Then a fresh DGROUP stack and
; cpu_fault, which gives every vector, text mode and the keyboard back,
; says where and exits.
PROC    fault NEAR
        mov     ax,[word cs:fault_dgroup] ; ss:esp = top of the DGROUP stack
        mov     ss,ax                   ;   (IF = 0 since the int)
        mov     esp,__stack_top
        mov     ds,ax                   ; ds = es = ss (compiler assumption)
        mov     es,ax
        push    ebx                     ; cpu_fault(vector, cs, ip)'s
        push    edx                     ;   arguments, pushed now
        push    ecx
        in      al,KEYBOARD_STATUS      ; a byte the keyboard controller
        test    al,1                    ;   holds (int 9 faulted before its
        jz      short @@eoi             ;   in al,60h) would keep IRQ 1 off
        in      al,KEYBOARD_DATA        ;   for good: read it, dropped
@@eoi:  mov     dx,PIC_SLAVE            ; the slave's IRQs first (IRQ 2,
        call    end_in_service          ;   their cascade, is the master's)
        mov     dx,PIC_MASTER           ; then the master's
        call    end_in_service
        cld                             ; DF = 0 for C++
        xor     ebp,ebp                 ; ebp = 0
        push    dword 0                 ; the near return cpu_fault never takes
        mov     ax,cs                   ; ax = .text = this segment - __variants_paras
        sub     ax,__variants_paras
        push    ax                      ; far target .text:cpu_fault
        push    word cpu_fault
        sti                             ; the timer and keyboard run again
        retf                            ; cpu_fault(vector, cs, ip): never returns
ENDP    fault

; end_in_service(dx = a PIC's command port, 20h or A0h): a specific EOI
; (60h + n) for each IRQ n its in-service register holds, then OCW3 0Ah
; (read the request register) as the BIOS leaves it
PROC    end_in_service NEAR
        mov     al,PIC_READ_ISR         ; OCW3: read the in-service register
        out     dx,al
        in      al,dx                   ; cl = in-service bits
        mov     cl,al
        mov     ah,PIC_EOI_IRQ          ; ah = specific EOI for IRQ 0 (of 8)
@@bit:  test    cl,cl                   ; while (bits)
        jz      short @@done
        test    cl,1                    ;   if (bit 0) EOI that IRQ
        jz      short @@next
        mov     al,ah
        out     dx,al
@@next: shr     cl,1                    ;   bits >>= 1, the next IRQ
        inc     ah
        jmp     short @@bit
@@done: mov     al,PIC_READ_IRR         ; OCW3: read the request register
        out     dx,al
        RET
ENDP    end_in_service

fault_dgroup    dw 0                    ; DGROUP paragraph (asm_fault_install)
chain_to        dd 0                    ; the old handler being chained to
dispatch_esp    dd 0                    ; the interrupted ss:esp in dispatch
dispatch_ss     dw 0

        CODESEG

; extern "C" void asm_fault_install(void): every vector of fault_list to its
; entry in the variants segment, the old handler into fault_old (plat::begin)
PROC    asm_fault_install
        USES    ebx, esi, edi, es
        mov     cx,cs                   ; cx = the variants segment
        add     cx,__variants_paras
        mov     es,cx                   ; fault_dgroup = DGROUP, for the entries
        mov     [word es:fault_dgroup],ds
        mov     si,fault_list           ; si = {vector, entry} pairs
@@next: mov     al,[si]                 ; al = vector (FFh: the end)
        cmp     al,VEC_LIST_END
        je      short @@done
        mov     ah,DOS_GET_VECTOR       ; es:bx = its handler now
        int     DOS_INT
        movzx   di,al                   ; fault_old[vector] = es:bx
        shl     di,DWORD_SHIFT
        mov     [word fault_old+di],bx
        mov     [word fault_old+di+WORD_BYTES],es
        mov     dx,[si+FaultEntry.entry] ; ds:dx = the entry
        push    ds
        mov     ds,cx
        mov     ah,DOS_SET_VECTOR       ; int 21h/25h: set the vector
        int     DOS_INT
        pop     ds
        add     si,FaultEntry_size      ; the next pair
        jmp     short @@next
@@done: RET
ENDP    asm_fault_install

; extern "C" void asm_fault_restore(void): the old handlers back (idempotent)
PROC    asm_fault_restore
        USES    esi, edi
        mov     si,fault_list           ; si = {vector, entry} pairs
@@next: mov     al,[si]                 ; al = vector (FFh: the end)
        cmp     al,VEC_LIST_END
        je      short @@done
        movzx   di,al                   ; di = 4 * vector
        shl     di,DWORD_SHIFT
        cmp     [dword fault_old+di],0  ; never hooked, or given back?
        je      short @@skip
        push    ds
        lds     dx,[fault_old+di]       ; ds:dx = the old handler
        mov     ah,DOS_SET_VECTOR       ; int 21h/25h: set the vector
        int     DOS_INT
        pop     ds
        mov     [dword fault_old+di],0  ; given back once
@@skip: add     si,FaultEntry_size      ; the next pair
        jmp     short @@next
@@done: RET
ENDP    asm_fault_restore

; [[noreturn]] void asm_exit(int code)  -- after plat::die closed services
PROC    asm_exit code:dword
        mov     eax,[code]              ; al = code
        mov     ah,DOS_EXIT             ; int 21h/4Ch: exit(al)
        int     DOS_INT                 ; exit(al)
ENDP    asm_exit

dgroup_seg dw   0                       ; DGROUP paragraph, for ISRs

        DATASEG
psp_seg dw      0                       ; the program's PSP
asm_crit_code db CRIT_NONE              ; the last int 24h's error code (FFh: none)
msg386  db      'RAYCASTR needs a 386 or better.', CR, LF, '$'

; (in DGROUP: the code segment is full; the entries' offsets are in the
; variants segment)
STRUC FaultEntry                        ; one pair of fault_list
.vector         db ?
.entry          dw ?
ENDS FaultEntry
fault_list      db VEC_DIVIDE           ; {vector, entry}, FFh at the end
                dw asm_divide_isr
                db VEC_STEP
                dw asm_step_isr
                db VEC_BREAKPOINT
                dw asm_break3_isr
                db VEC_BOUND
                dw asm_bound_isr
                db VEC_OPCODE
                dw asm_opcode_isr
                db VEC_NO_FPU
                dw asm_nofpu_isr
                db VEC_STACK
                dw asm_stack_isr
                db VEC_SEGMENT
                dw asm_gp_isr
                db VEC_LIST_END
fault_old       dd VEC_SEGMENT+1 dup (0) ; the old handler of vectors 0..0Dh

        UDATASEG
fault_code      db FAULT_CODE_LEN dup (?) ; the bytes at the interrupted cs:ip
dispatch_stack  db FAULT_STACK_BYTES dup (?) ; fault_action's stack
dispatch_top:                           ; its top

        END
