#!/usr/bin/env bash
# docs_paths.sh -- fails on a path of the tree named in the docs or the
# sources that the tree does not have.
#   docs_paths.sh               checks docs/*.md, README.md, HACKING.md,
#                               dist/README.TXT and every text file git holds
#                               under src/, asm/, tools/, tests/
#   docs_paths.sh --selftest    plants stale paths in a copy of a doc and
#                               fails unless every one is caught
#
# A path is a token that starts with one of the tree's top folders (src/
# asm/ tools/ tests/ docs/ data/ cmake/ dist/), not glued to a word before it,
# and goes on with letters, digits and _ . - / (so `asm/*.asm` or
# `tests/golden/<name>.pcx` is checked up to the folder, `asm/`, and
# `tests/golden/`, and so is an ellipsis: `tools/....js`).  A sentence's full stop is not part of it.  It names a
# file when its last part has an extension (`src/render/cast.cpp`) and a
# folder when it ends in `/` (`src/dos/`); other tokens (`asm/C` in the
# ratio asm/C++) are not paths.  It must exist relative to the top.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
TOPS='src|asm|tools|tests|docs|data|cmake|dist'

# Allowed though absent: what the build or a tool writes (build/ is not a
# top folder, so its outputs never match), and a folder made on first use.
# Another program's source, written `DOSBox-X's src/dos/dos.cpp` (or
# DOSBox's, 86Box's), is not ours and not looked at (tokens below).
ABSENT=(
  asm/layout.inc         # tools/layout, into each EXE's object directory
  docs/walk-ms.svg       # tools/cyclemodel/report.js --plot's default output
  tests/fuzz/regress/    # the fuzzers' kept crashes; tests/fuzz/run.sh allows none
)

# file:line:path for every path token of the text files given (a binary
# file is skipped), the files named relative to $1.
tokens() {
  local top=$1
  shift
  grep -Il '' "$@" 2>/dev/null | tr '\n' '\0' | xargs -0 -r awk -v top="$top/" '
  {
    line = $0
    gsub(/(DOSBox-X|DOSBox|86Box)\047s +[^ \t]+/, "", line)
    while (match(line, /(^|[^A-Za-z0-9_.\/:-])(src|asm|tools|tests|docs|data|cmake|dist)\/[A-Za-z0-9_.\/-]*/)) {
      tok = substr(line, RSTART, RLENGTH)
      if (tok !~ /^[a-z]/) tok = substr(tok, 2)
      if (index(tok, "...")) tok = substr(tok, 1, index(tok, "...") - 1)
      f = FILENAME; if (index(f, top) == 1) f = substr(f, length(top) + 1)
      print f ":" FNR ":" tok
      line = substr(line, RSTART + RLENGTH)
    }
  }'
}

# Prints each stale path; returns 1 if there was one.  $1: the top to check
# against, then the files.
check() {
  local top=$1 bad=0 loc p g
  while IFS= read -r line; do
    loc=${line%:*}
    p=${line##*:}
    while [ "${p%.}" != "$p" ]; do p=${p%.}; done
    case $p in
      */) ;;                             # a folder
      *) [[ ${p##*/} =~ \.[[:alnum:]]+$ ]] || continue ;; # a file
    esac
    for g in "${ABSENT[@]}"; do [ "$p" = "$g" ] && continue 2; done
    if [ ! -e "$top/$p" ]; then
      echo "$loc: $p does not exist"
      bad=1
    fi
  done < <(tokens "$@")
  return $bad
}

files_of() {
  local top=$1
  ls "$top"/docs/*.md "$top"/README.md "$top"/HACKING.md "$top"/dist/README.TXT 2>/dev/null
  git -C "$top" ls-files src asm tools tests | sed "s|^|$top/|"
}

if [ "${1:-}" = "--selftest" ]; then
  SELFTEST=docs_paths
  . "$ROOT/tests/selftest.sh"           # caught, passes, selftest_end; $tmp
  copy=$tmp/tree
  mkdir -p "$copy/docs" "$copy/src/render" "$copy/asm"
  touch "$copy/src/render/cast.cpp" "$copy/asm/cast.asm"
  # (each written with '' inside its first folder so that this file names none)
  planted=(
    'The caster is `sr''c/cast.cpp`.'
    'See sr''c/render/gone.h, which is stale.'
    '(doc''s/nowhere.md)'
    'the stage folder tool''s/stages2/ holds them'
    'as''m/cast.asm and as''m/fine.asm'
  )
  for s in "${planted[@]}"; do
    printf 'Clean: `src/render/cast.cpp`, asm/*.asm, src/render/, asm/C++ 3.0, tools/....js.\n%s\n' "$s" > "$copy/docs/a.md"
    caught "$s" check "$copy" "$copy/docs/a.md"
  done
  printf '%s\n' 'Clean: `src/render/cast.cpp`, asm/*.asm, src/render/, asm/C++ 3.0.' \
    "DOSBox-X's src/cpu/core_normal.cpp, asm/layout.inc, build/dos/x.o." > "$copy/docs/a.md"
  passes "clean file" check "$copy" "$copy/docs/a.md"
  selftest_end ${#planted[@]} "planted stale paths"
fi

mapfile -t files < <(files_of "$ROOT")
if check "$ROOT" "${files[@]}"; then
  echo "docs_paths: every path named in ${#files[@]} files exists"
else
  echo "docs_paths: paths above do not exist in the tree (rename them where they moved)"
  exit 1
fi
