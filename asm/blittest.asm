; blittest.asm -- BLITTEST's block copies: the same 64000 bytes moved with
; rep movsb, rep movsw or rep movsd (the seed's BlitTest utility measured
; what the wider moves buy into system and into video memory).
BITS 16
CPU 386

global asm_block_copy

section .text
; extern "C" void asm_block_copy(u16 dst_seg, u16 src_seg, u16 bytes, u32 width)
; copies src_seg:0 -> dst_seg:0, `width` = 1, 2 or 4 bytes a move
asm_block_copy:
        push    esi
        push    edi
        push    ds
        push    es
        mov     es,[esp+16]             ; es = dst_seg
        mov     cx,[esp+24]             ; cx = bytes
        mov     ax,[esp+28]             ; ax = width
        mov     ds,[esp+20]             ; ds = src_seg (last: args are in ss)
        xor     si,si                   ; si = di = 0
        xor     di,di
        cld
        cmp     ax,2
        je      short @@words
        ja      short @@dwords
        rep     movsb                   ; bytes x 1
        jmp     short @@done
@@words:
        shr     cx,1                    ; bytes / 2 moves
        rep     movsw
        jmp     short @@done
@@dwords:
        shr     cx,2                    ; bytes / 4 moves
        rep     movsd
@@done: pop     es
        pop     ds
        pop     edi
        pop     esi
        o32 ret

section .note.GNU-stack noalloc noexec nowrite progbits
