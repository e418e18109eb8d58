#!/usr/bin/env bash
# layers.sh [--selftest | SRC_DIR] -- the include graph of src/ against the
# layers of docs/design.md.  Lowest first:
#   src/ (platform.h, types.h, seg.h: the seam)  base  render  variants
#   engine  game  dos | host
# A file may include a header of its own folder or of a lower layer; it
# fails on an include of a higher layer or of the other folder of its own
# layer (dos and host), on a folder that is in no layer, on a quoted include
# that names no file under src/ (except the generated headers below), and
# on any cycle of includes between files.
#   layers.sh              checks src/ of this tree
#   layers.sh --selftest   plants each fault in a scratch copy of src/ and
#                          fails unless every one is caught
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)

# folder rank; the seam's folder is src/ itself ("")
LAYERS=":0 base:1 render:2 variants:3 engine:4 game:5 dos:6 host:6"
# written into the build tree, not under src/: layout_check.h by tools/layout
GENERATED="layout_check.h"

# Every C++ file under src/, relative to it.
files() { (cd "$1" && find . -type f \( -name '*.h' -o -name '*.cpp' \) | sed 's|^\./||' | sort); }

# One line per quoted include: "FILE INCLUDED", both relative to src/.
edges() {
  local src=$1
  files "$src" | (cd "$src" && xargs awk '
    /^[ \t]*#[ \t]*include[ \t]*"/ { split($0, q, "\""); print FILENAME, q[2] }')
}

check() {
  local src=$1
  { files "$src" | sed 's/^/file /'; edges "$src"; } | awk -v layers="$LAYERS" -v generated="$GENERATED" '
    function folder(p) { return p ~ /\// ? substr(p, 1, index(p, "/") - 1) : "" }
    BEGIN {
      n = split(layers, l, " ")
      for (i = 1; i <= n; i++) { split(l[i], kv, ":"); rank[kv[1]] = kv[2] }
      n = split(generated, g, " ")
      for (i = 1; i <= n; i++) gen[g[i]] = 1
      bad = 0
    }
    $1 == "file" { exists[$2] = 1; next }
    {
      from = $1; to = $2; a = folder(from); b = folder(to)
      if (!(a in rank)) { if (!(a in told)) print "layers: src/" a "/ is in no layer (docs/design.md)"; told[a] = 1; bad = 1; next }
      if (to in gen) next
      if (!(to in exists)) { print "layers: src/" from " includes \"" to "\", no file under src/"; bad = 1; next }
      if (!(b in rank)) { print "layers: src/" from " includes src/" to ", in no layer"; bad = 1; next }
      if (a != b && rank[b] >= rank[a]) {
        print "layers: src/" from " (" (a == "" ? "src/" : a) ") includes src/" to " (" (b == "" ? "src/" : b) "): " \
          (rank[b] > rank[a] ? "upward" : "sideways")
        bad = 1
      }
      out[from] = out[from] " " to
      node[from] = 1; node[to] = 1
    }
    # depth-first search; state 1 on the path, 2 done
    function visit(v,    k, m, w, ws, i, cyc) {
      state[v] = 1; path[++depth] = v
      m = split(out[v], ws, " ")
      for (k = 1; k <= m; k++) {
        w = ws[k]
        if (state[w] == 1) {
          cyc = w
          for (i = depth; i >= 1 && path[i] != w; i--) cyc = path[i] " -> " cyc
          print "layers: include cycle: " w " -> " cyc
          bad = 1
        } else if (!state[w]) visit(w)
      }
      depth--; state[v] = 2
    }
    END {
      for (v in node) if (!state[v]) visit(v)
      exit bad
    }'
}

if [ "${1:-}" = "--selftest" ]; then
  SELFTEST=layers
  . "$ROOT/tests/selftest.sh"           # caught, passes, selftest_end; $tmp
  # name | file to change | line appended to it
  plants=(
    "upward include|render/cast.h|#include \"game/game.h\""
    "upward include into the seam's types|types.h|#include \"base/text.h\""
    "sideways include (dos -> host)|dos/scale.h|#include \"host/nothing.h\""
    "cycle inside a folder|render/map.h|#include \"render/cast.h\""
    "include of no file|base/text.h|#include \"base/missing.h\""
    "folder in no layer|extra/new.h|#include \"types.h\""
  )
  : >"$tmp/nothing.h"
  for p in "${plants[@]}"; do
    IFS='|' read -r name file line <<<"$p"
    rm -rf "$tmp/src" && cp -r "$ROOT/src" "$tmp/src"
    mkdir -p "$tmp/src/host" "$(dirname "$tmp/src/$file")"
    cp "$tmp/nothing.h" "$tmp/src/host/nothing.h"
    echo "$line" >>"$tmp/src/$file"
    caught "$name ($file: $line)" check "$tmp/src"
  done
  rm -rf "$tmp/src" && cp -r "$ROOT/src" "$tmp/src"
  passes "the clean copy of src/" check "$tmp/src" >/dev/null
  selftest_end ${#plants[@]} "planted faults"
fi

SRC=${1:-$ROOT/src}
if check "$SRC"; then
  echo "layers: $(edges "$SRC" | wc -l) includes in $SRC, none upward, sideways or in a cycle"
else
  echo "layers: the include graph breaks the layers of docs/design.md"
  exit 1
fi
