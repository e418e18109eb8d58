; blittest.asm -- BLITTEST's block copies: the same 64000 bytes moved with
; rep movsb, rep movsw or rep movsd (the seed's BlitTest utility measured
; what the wider moves buy into system and into video memory).
        INCLUDE "tasm.inc"
        INCLUDE "pc.inc"                ; WORD_BYTES DWORD_SHIFT
        IDEAL
        P386

        PUBLIC  asm_block_copy

        CODESEG
; extern "C" void asm_block_copy(u16 dst_seg, u16 src_seg, u16 bytes, u32 width)
; copies src_seg:0 -> dst_seg:0, `width` = 1, 2 or 4 bytes a move
PROC    asm_block_copy dst_seg:word, src_seg:word, bytes:word, width:dword
        USES    esi, edi, ds, es
        mov     es,[dst_seg]            ; es = dst_seg
        mov     cx,[bytes]              ; cx = bytes
        mov     ax,[width]              ; ax = width
        mov     ds,[src_seg]            ; ds = src_seg (last: args are in ss)
        xor     si,si                   ; si = di = 0
        xor     di,di
        cld
        cmp     ax,WORD_BYTES           ; width: 1, WORD_BYTES or DWORD_BYTES
        je      short @@words
        ja      short @@dwords
        rep     movsb                   ; bytes x 1
        jmp     short @@done
@@words:
        shr     cx,1                    ; bytes / 2 moves
        rep     movsw
        jmp     short @@done
@@dwords:
        shr     cx,DWORD_SHIFT          ; bytes / 4 moves
        rep     movsd
@@done: RET
ENDP    asm_block_copy

        END
