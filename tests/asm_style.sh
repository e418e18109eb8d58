#!/usr/bin/env bash
# asm_style.sh [FILE.asm ...] -- the TASM-style check of docs/asm.md: fails
# on any NASM-only form outside asm/tasm.inc, the prelude that maps TASM's
# words onto them.  Comments and quoted strings are not looked at.
#   asm_style.sh                checks asm/*.asm, asm/*.inc but tasm.inc, and
#                               tests/emu/*.asm and *.inc
#   asm_style.sh --selftest     plants each banned form in a scratch file and
#                               fails unless every one of them is caught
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

check() {
  local bad=0 f rule name re hits
  for f in "$@"; do
    local code
    code=$(code_of "$f")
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
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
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
  )
  missed=0
  for s in "${samples[@]}"; do
    printf '        INCLUDE "tasm.inc"\n%s                ; planted\n' "$s" > "$tmp/planted.asm"
    if check "$tmp/planted.asm" >/dev/null; then
      echo "asm_style: not caught: $s"
      missed=1
    fi
  done
  # and the clean forms pass
  printf '%s\n' '        INCLUDE "tasm.inc"' '        CODESEG' \
    '        imul    [dword fs:bp+TrigTables.xstep_y] ; section, resd, << in a comment' \
    "msg     db      'o32 ret, section', 0" '        mov     ax,[bp+asm_scalers]' > "$tmp/clean.asm"
  check "$tmp/clean.asm" || { echo "asm_style: clean file refused"; missed=1; }
  [ $missed = 0 ] && echo "asm_style: all ${#samples[@]} planted forms caught"
  exit $missed
fi

if [ $# -eq 0 ]; then
  set -- "$ROOT"/asm/*.asm $(ls "$ROOT"/asm/*.inc | grep -v '/tasm\.inc$') "$ROOT"/tests/emu/*.asm "$ROOT"/tests/emu/*.inc
fi
if check "$@"; then
  echo "asm_style: $# files in TASM style"
else
  echo "asm_style: NASM-only forms outside asm/tasm.inc (docs/asm.md)"
  exit 1
fi
