#!/usr/bin/env bash
# asm_style.sh [FILE.asm ...] -- the TASM-style check of docs/asm.md: fails
# on any NASM-only form outside asm/tasm.inc, the prelude that maps TASM's
# words onto them, and on any bare number the rule of docs/asm.md ("Numbers
# in the asm") does not allow: every other value is a name from layout.inc
# or asm/pc.inc.  Comments and quoted strings are not looked at.
#   asm_style.sh                checks asm/*.asm, asm/*.inc but tasm.inc, and
#                               tests/emu/*.asm and *.inc
#   asm_style.sh --selftest     plants each banned form and bare number in a
#                               scratch file and fails unless every one of them
#                               is caught, and the allowed forms pass
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)

# name | extended regex (case-insensitive), on the code part of each line
RULES=(
  "section directive (CODESEG/DATASEG/UDATASEG)|(^|[^[:alnum:]_.])section([^[:alnum:]_]|$)"
  "res* reservation (db/dw/dd N dup (?))|(^|[^[:alnum:]_.])res[bwdqt]([^[:alnum:]_]|$)"
  "global (PUBLIC)|(^|[^[:alnum:]_.])global([^[:alnum:]_]|$)"
  "extern (EXTRN)|(^|[^[:alnum:]_.])extern([^[:alnum:]_]|$)"
  "BITS/CPU (P386)|^[[:space:]]*(bits|cpu)([^[:alnum:]_]|$)"
  "o16/o32 prefix (RET in a PROC)|(^|[^[:alnum:]_.])o(16|32)([^[:alnum:]_]|$)"
  "numeric stack offset (an argument name)|\\[([^]]*[^[:alnum:]_])?e?(sp|bp)[[:space:]]*[-+][[:space:]]*[0-9]"
  "size outside the brackets ([dword x])|(^|[^[:alnum:]_])(byte|word|dword|qword|tword)[[:space:]]*\\["
  "<< in an expression (* 2^n)|<<"
  "%include (INCLUDE)|%include"
)

# The code part of each line: drop the ';' comment, blank out quoted text.
code_of() {
  awk '{
    out = ""; q = ""
    for (i = 1; i <= length($0); i++) {
      c = substr($0, i, 1)
      if (q != "") { if (c == q) q = ""; out = out " "; continue }
      if (c == "\x27" || c == "\"") { q = c; out = out " "; continue }
      if (c == ";") break
      out = out c
    }
    print out
  }' "$1"
}

# The bare numbers of a file's code part that the rule does not allow, as
# LINE: NUMBER.  Allowed: 0 and 1; 2, 4, 8 as an index register's scale in a
# memory operand; 2 as a factor or divisor (x*2, 2*x, x/2); a decimal below
# 4 among the arguments of a macro call (a copy's number: QUAD 2,...), and
# the parameter count of a %macro line; any number in an EQU of the one
# include that names the machine's numbers (asm/pc.inc).  %1 .. %9 are a
# macro's parameters, not numbers.  $1 = the file, $2 = the macros defined.
bare_numbers() {
  awk -v pcinc="$(basename "$1")" -v macros="$2" '
    BEGIN { n = split(macros, m, " "); for (i = 1; i <= n; i++) macro[toupper(m[i])] = 1 }
    function allowed(tok, before, after, line,    v, head, opens) {
      if (tok == "0" || tok == "1") return 1
      if (tok ~ /^[248]$/ && before ~ /(^|[^[:alnum:]_])e?([abcd]x|si|di|bp|sp)[[:space:]]*\*[[:space:]]*$/) {
        opens = before; gsub(/[^][]/, "", opens)
        if (gsub(/\[/, "", opens) > gsub(/\]/, "", opens)) return 1
      }
      if (tok == "2" && (before ~ /[*\/][[:space:]]*$/ || after ~ /^[[:space:]]*\*/)) return 1
      head = line; sub(/^[[:space:]]*([[:alnum:]_.@]+:)?[[:space:]]*/, "", head); split(head, w, /[[:space:],]+/)
      if (tok ~ /^[0-9]+$/ && tolower(w[1]) ~ /^%i?macro$/) return 1
      if (tok ~ /^[0-3]$/ && toupper(w[1]) in macro) return 1
      if (pcinc == "pc.inc" && toupper(w[2]) == "EQU") return 1
      return 0
    }
    {
      line = $0; n = length(line); i = 1
      while (i <= n) {
        c = substr(line, i, 1)
        if (c ~ /[[:alpha:]_.@$?%#]/) {            # a name, %1, @@label: skipped whole
          while (i <= n && substr(line, i, 1) ~ /[[:alnum:]_.@$?%#]/) i++
        } else if (c ~ /[0-9]/) {                 # a number: 17, 0FFh, 0x1F, 101b
          j = i
          while (j <= n && substr(line, j, 1) ~ /[[:alnum:]_]/) j++
          tok = substr(line, i, j - i)
          if (!allowed(tok, substr(line, 1, i - 1), substr(line, j), line)) print NR ": " tok
          i = j
        } else i++
      }
    }'
}

check() {
  local bad=0 f rule name re hits macros
  macros=$(cat "$@" "$ROOT"/asm/*.inc 2>/dev/null | grep -ioE '^[[:space:]]*%i?macro[[:space:]]+[[:alnum:]_]+' | awk '{print $2}' | tr '\n' ' ')
  for f in "$@"; do
    local code
    code=$(code_of "$f")
    hits=$(bare_numbers <<<"$code" "$f" "$macros")
    if [ -n "$hits" ]; then
      while IFS= read -r h; do
        echo "$f:${h%%:*}: bare number ${h#*: } (a name from layout.inc or asm/pc.inc, docs/asm.md): $(sed -n "${h%%:*}p" "$f" | sed 's/^[[:space:]]*//')"
      done <<<"$hits"
      bad=1
    fi
    for rule in "${RULES[@]}"; do
      name=${rule%%|*}
      re=${rule#*|}
      hits=$(grep -inE -- "$re" <<<"$code" || true)
      if [ -n "$hits" ]; then
        while IFS= read -r h; do
          echo "$f:${h%%:*}: $name: $(sed -n "${h%%:*}p" "$f" | sed 's/^[[:space:]]*//')"
        done <<<"$hits"
        bad=1
      fi
    done
  done
  return $bad
}

if [ "${1:-}" = "--selftest" ]; then
  SELFTEST=asm_style
  . "$ROOT/tests/selftest.sh"           # caught, passes, selftest_end; $tmp
  samples=(
    "        section .text"
    "x:      resd 1"
    "        global  asm_blit"
    "        extern  dgroup_seg"
    "BITS 16"
    "        o32 ret"
    "        mov     ax,[esp+16+8]"
    "        mov     si,[bp+20+4]"
    "        imul    dword [fs:bp+XSTEP]"
    "        mov     eax,TEX << 16"
    "%include \"tasm.inc\""
    "        add     edx,2000h"
    "        shl     eax,16"
    "        mov     eax,0x8000"
    "        mov     al,101b"
    "        add     ebp,FIX16_ONE+4"
    "        mov     ax,[bx+6]"
    "        mov     cx,[word ebx*2+12]"
    "        mov     dx,[ebx*2+LIGHT_MAP-3]"
    "        imul    bp,bp,-5"
    "        retf    2"
    "        int     21h"
    "        db      13, 10"
    "X       EQU     64"
    "        QUAD    4,ray_east"
  )
  for s in "${samples[@]}"; do
    printf '        INCLUDE "tasm.inc"\n%%macro QUAD 2\n%%endmacro\n%s                ; planted\n' "$s" > "$tmp/planted.asm"
    caught "$s" check "$tmp/planted.asm"
  done
  # and the clean forms pass
  printf '%s\n' '        INCLUDE "tasm.inc"' '        CODESEG' \
    '        imul    [dword fs:bp+TrigTables.xstep_y] ; section, resd, << in a comment' \
    "msg     db      'o32 ret, section, 13, 10', 0" '        mov     ax,[bp+asm_scalers]' \
    '        mov     [word bx+Slice.side],1  ; 0, 1: allowed, 2000h in a comment' \
    '        lea     eax,[ebx*2-1]' '        mov     ecx,[ebx+edi*4+CameraTables.camera]' \
    '        lea     bx,[ebx+edi*8+View.slice]' '        mov     bx,ANGLE_90/2' '        mov     ax,2*TEX_BITS' \
    '%macro QUAD 5' '        WALK_XZ %4,(%2*2-1),quad%1_no_xz,%3' '%endmacro' \
    '        QUAD    2,0,3,ray_west,ray_north' '        fdivrp  st1,st0' \
    '@@a0:   shl     ax,TRIG_SHIFT' '        sar     edx,DWORD_BITS-1' '        xor     eax,-1' > "$tmp/clean.asm"
  passes "clean file" check "$tmp/clean.asm"
  # a number in an EQU: only in the machine's include, asm/pc.inc
  printf '%s\n' 'DOS_INT         EQU 21h' > "$tmp/pc.inc"
  passes "an EQU of pc.inc" check "$tmp/pc.inc"
  selftest_end ${#samples[@]} "planted forms"
fi

if [ $# -eq 0 ]; then
  set -- "$ROOT"/asm/*.asm $(ls "$ROOT"/asm/*.inc | grep -v '/tasm\.inc$') "$ROOT"/tests/emu/*.asm "$ROOT"/tests/emu/*.inc
fi
if check "$@"; then
  echo "asm_style: $# files in TASM style"
else
  echo "asm_style: NASM-only forms outside asm/tasm.inc, or bare numbers (docs/asm.md)"
  exit 1
fi
