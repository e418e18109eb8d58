; present.asm -- the 386 version of blit (src/render/present.cpp), bit-exact
; to the C++: source rows in GS (FRAME), destination in FS (AUX, video memory).
        INCLUDE "tasm.inc"
        IDEAL
        P386
        INCLUDE "layout.inc"            ; SCREEN_W VIEW_W VIEW_H PRESENT_STRIP(S), Slice, PresentPlan
        INCLUDE "pc.inc"                ; WORD_BYTES DWORD_BYTES DWORD_SHIFT

        PUBLIC  asm_blit
        PUBLIC  asm_present_plan
        PUBLIC  asm_present_view

; asm_present_view's locals, below bp: mtop, the end of plan->h, m.
MTOP        EQU WORD_BYTES              ; [bp-MTOP] = mtop = (VIEW_H - m) >> 1
STRIPS_END  EQU 2*WORD_BYTES            ; [bp-STRIPS_END] = &plan->h[PRESENT_STRIPS]
BAND        EQU STRIPS_END+WORD_BYTES   ; [bp-BAND] = m = plan->m, the band's rows

        CODESEG
; extern "C" void asm_blit(const u8 FRAME *src, u32 src_stride, u8 AUX *dst,
;                          i32 width, i32 rows)
; One REP MOVSD per row, then a MOVSW and a MOVSB for widths that are not a
; multiple of 4 (the face is 50 wide).  DS:SI = GS:src, ES:DI = FS:dst.
PROC    asm_blit src:word, src_stride:dword, dst:word, width:dword, rows:dword
        USES    ebp, ebx, esi, edi, ds, es
        BPFRAME                         ; bp = sp: the arguments through bp
        mov     si,[src]                ; si = src
        mov     dx,[src_stride]         ; dx = src_stride - width
        mov     di,[dst]                ; di = dst
        mov     bx,[width]              ; bx = width
        sub     dx,bx
        mov     ax,SCREEN_W             ; ax = SCREEN_W - width
        sub     ax,bx
        mov     cx,[rows]               ; bp = rows
        mov     bp,cx
        test    bp,bp                   ; for (r = 0; r < rows; ...)
        jle     short @@done
        mov     cx,fs                   ; es = AUX
        mov     es,cx
        mov     cx,gs                   ; ds = FRAME (the stack is SS)
        mov     ds,cx
        cld
; register map of the row loop:
;   ds:si = src row    es:di = dst row    bx = width
;   dx = src_stride - width    ax = SCREEN_W - width    bp = rows left
@@row:  mov     cx,bx                   ; cx = width / 4 dwords
        shr     cx,DWORD_SHIFT
        rep movsd                       ; dst[x] = src[x], 4 at a time
        test    bl,WORD_BYTES           ; width & 2: one word more
        jz      short @@odd
        movsw                           ; dst[x] = src[x], 2 bytes
@@odd:  test    bl,1                    ; width & 1: one byte more
        jz      short @@next
        movsb                           ; dst[x] = src[x]
@@next: add     si,dx                   ; src += src_stride
        add     di,ax                   ; dst += SCREEN_W
        dec     bp                      ; ++r
        jnz     short @@row
@@done: RET
ENDP    asm_blit

; ax = min(ax, distance of the slice %1 slices after ds:si)
%macro NEARER 1
        cmp     ax,[si+%1*Slice_size+Slice.distance] ; if (v->slice[i].distance < d)
        jbe     short %%keep
        mov     ax,[si+%1*Slice_size+Slice.distance] ;   d = it
%%keep:
%endmacro

; One row of a strip: dst[x] = src[x] for its PRESENT_STRIP bytes, then
; si, di to the next row by ax = VIEW_W - PRESENT_STRIP and dx = SCREEN_W -
; PRESENT_STRIP (two bytes each, not four with the immediates: on the SX
; every byte is bus time).
%macro STRIP_ROW 0
%rep PRESENT_STRIP/DWORD_BYTES
        movsd                           ; dst[x] = src[x], 4 at a time
%endrep
        add     si,ax                   ; next row
        add     di,dx
%endmacro

; Every strip's rows above (%1 = 1) or below (%1 = 0) the band, a strip
; of PRESENT_STRIP columns at a time: rows [top, mtop) or [mtop + m, top +
; h) of strip g, h = plan->h[g] > m, top = (VIEW_H - h) >> 1.  The plan
; is in DGROUP (= SS), the frame holds mtop at bp - MTOP,
; &plan->h[PRESENT_STRIPS] at bp - STRIPS_END and m at bp - BAND.
; Clobbers dx.
; register map of the strips:
;   ss:bx = &plan->h[g]    ax = h, then the strip's column, then VIEW_W - PRESENT_STRIP
;   cx = top, then rows, then pairs    dx = SCREEN_W - PRESENT_STRIP
;   ds:si = src row    es:di = dst row
%macro STRIPS 1
        mov     bx,[plan]               ; bx = &plan->h[0] (g = 0)
%%next: mov     al,[ss:bx]              ; h <= m: nothing above or below
        cmp     al,[bp-BAND]
        jbe     short %%skip
        xor     ah,ah                   ; ax = h
        mov     cx,VIEW_H               ; cx = top = (VIEW_H - h) >> 1
        sub     cx,ax
        shr     cx,1
IF %1
        imul    si,cx,VIEW_W            ; si, di: row top
        imul    di,cx,SCREEN_W
        neg     cx                      ; cx = above = mtop - top
        add     cx,[bp-MTOP]
ELSE
        add     cx,ax                   ; cx = below = top + h - (mtop + m)
        mov     ax,[bp-MTOP]            ; ax = mtop + m: the first row below
        add     ax,[bp-BAND]
        sub     cx,ax
        imul    si,ax,VIEW_W            ; si, di: row mtop + m
        imul    di,ax,SCREEN_W
ENDIF
        add     si,[src]
        add     di,[dst]
        mov     ax,bx                   ; + g * PRESENT_STRIP: the strip's column
        sub     ax,[plan]
        imul    ax,ax,PRESENT_STRIP
        add     si,ax
        add     di,ax
        test    cx,cx                   ; no rows: next strip
        jz      short %%skip
        mov     ax,VIEW_W-PRESENT_STRIP ; the rows' strides less the strip
        mov     dx,SCREEN_W-PRESENT_STRIP
        shr     cx,1                    ; cx = pairs of rows, CF = one row first
        jnc     short %%pair
        STRIP_ROW                       ; the odd row
        jcxz    %%skip                  ; no pair left: next strip
%%pair: STRIP_ROW                       ; two rows a turn: the loop's DEC/JNZ
        STRIP_ROW                       ;   (11 clocks on the SX) once per two
        dec     cx                      ; one pair fewer
        jnz     %%pair
%%skip: inc     bx                      ; ++g
        cmp     bx,[bp-STRIPS_END]      ; g < PRESENT_STRIPS
        jb      %%next
%endmacro

; extern "C" void asm_present_plan(const View *v, const i16 *height,
;     u8 *rows, i32 known, PresentPlan *plan)
; present_plan (src/render/present.cpp): per strip the tallest slice of
; this frame and the last into plan->h, the smallest of them into plan->m,
; the largest into plan->tallest, their sum into plan->sum.
PROC    asm_present_plan v:word, height:word, rows:word, known:dword, plan:word
        USES    ebp, ebx, esi, edi
        BPFRAME                         ; bp = sp: the arguments through bp
        mov     si,[v]                  ; si = &v->slice[0]
        mov     dx,VIEW_H               ; dl = m = VIEW_H, dh = tallest = 0
        xor     di,di                   ; di = g = 0
        mov     bx,[plan]               ; plan->sum = 0
        mov     [word bx+PresentPlan.sum],di
; register map of the strip loop:
;   ds:si = &v->slice[g * PRESENT_STRIP]    di = g    ax = d, then h
;   bx = &height[d], then rows, then plan    cl = rows[g]    dl = m    dh = tallest
@@strip:
        mov     ax,[si+Slice.distance]  ; d = nearest slice of the strip
%assign k 1
%rep PRESENT_STRIP-1
        NEARER  k
%assign k k+1
%endrep
        add     si,PRESENT_STRIP*Slice_size
        mov     bx,ax                   ; r = height[d]
        add     bx,bx
        add     bx,[height]
        mov     ax,[bx]
        cmp     ax,VIEW_H               ; if (r > VIEW_H) r = VIEW_H
        jle     short @@clip
        mov     ax,VIEW_H
@@clip: mov     bx,[rows]               ; h = max(rows[g], r), rows[g] = r
        mov     cl,[bx+di]
        mov     [bx+di],al
        cmp     cl,al
        jbe     short @@max
        mov     al,cl
@@max:  mov     bx,[plan]               ; plan->h[g] = h
        mov     [bx+di+PresentPlan.h],al
        add     [bx+PresentPlan.sum],ax ; plan->sum += h (ah = 0: h <= VIEW_H)
        cmp     al,dl                   ; m = min(m, h)
        jae     short @@min
        mov     dl,al
@@min:  cmp     al,dh                   ; tallest = max(tallest, h)
        jbe     short @@most
        mov     dh,al
@@most: inc     di                      ; ++g
        cmp     di,PRESENT_STRIPS
        jb      @@strip
        cmp     [dword known],0         ; !known: m = VIEW_H (all rows whole)
        jne     short @@store
        mov     dl,VIEW_H
@@store:
        mov     [bx+PresentPlan.m],dl   ; plan->m = m
        mov     [bx+PresentPlan.tallest],dh ; plan->tallest = tallest
        RET
ENDP    asm_present_plan

; extern "C" void asm_present_view(const u8 FRAME *src, u8 AUX *dst,
;     const PresentPlan *plan)
; present_view (src/render/present.cpp): top to bottom, each strip's rows
; above the band all strips need, that band as whole rows, each strip's
; rows below.  The plan is read through SS (DGROUP) while DS:SI = GS:src
; and ES:DI = FS:dst move.
PROC    asm_present_view src:word, dst:word, plan:word
        USES    ebp, ebx, esi, edi, ds, es
        BPFRAME                         ; bp = sp: the arguments through bp
        sub     sp,BAND                 ; the three locals
        mov     bx,[plan]               ; dx = m = plan->m (kept)
        movzx   dx,[byte bx+PresentPlan.m]
        mov     [bp-BAND],dx
        add     bx,PresentPlan.h+PRESENT_STRIPS ; the strips' end
        mov     [bp-STRIPS_END],bx
        mov     bx,VIEW_H               ; bx = mtop = (VIEW_H - m) >> 1
        sub     bx,dx
        shr     bx,1
        mov     [bp-MTOP],bx            ; kept: mtop
        mov     ax,fs                   ; es = AUX, ds = FRAME
        mov     es,ax
        mov     ax,gs
        mov     ds,ax
        cld
; Top to bottom, so that the writes keep to one side of the beam: every
; strip's rows above the band, the band, every strip's rows below it.
        cmp     dx,VIEW_H               ; m == VIEW_H: every row goes whole
        jae     short @@whole
        STRIPS  1                       ; the rows above the band
        mov     dx,[bp-BAND]            ; dx = m again
@@whole:
        mov     bx,[bp-MTOP]               ; si, di: row mtop
        imul    si,bx,VIEW_W
        add     si,[src]
        imul    di,bx,SCREEN_W
        add     di,[dst]
        mov     ax,dx                   ; ax = rows: m
        test    ax,ax
        jz      short @@below
; register map of the band:
;   ds:si = src row    es:di = dst row    ax = rows left
@@row:  mov     cx,VIEW_W/DWORD_BYTES   ; one whole row
        rep movsd                       ; dst[x] = src[x], 4 at a time
        add     di,SCREEN_W-VIEW_W      ; dst += SCREEN_W (src is at the next row)
        dec     ax                      ; one row fewer
        jnz     @@row
@@below:
        cmp     dx,VIEW_H               ; m == VIEW_H: done
        jae     short @@done
        STRIPS  0                       ; the rows below the band
@@done: mov     sp,bp
        RET
ENDP    asm_present_view

        END
