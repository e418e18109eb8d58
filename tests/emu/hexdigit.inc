; hexdigit.inc -- the probes' one hex digit (tsr.inc, vectors.asm):
; put_hex_digit prints al's low nibble as '0'..'9', 'A'..'F' through DOS
; (int 21h, ah = 2).  Clobbers ax, dl.  Needs pc.inc.
put_hex_digit:
        and     al,NIBBLE_MASK          ; the low nibble
        add     al,'0'                  ; '0'..'9'
        cmp     al,'9'
        jbe     short put_hex_out
        add     al,'A'-'9'-1            ; 'A'..'F'
put_hex_out:
        mov     dl,al
        mov     ah,DOS_PUTCHAR
        int     DOS_INT                 ; putchar(digit)
        ret
