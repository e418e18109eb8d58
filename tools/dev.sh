#!/usr/bin/env bash
# dev.sh run|test|web -- one command each for a fresh Debian 12 machine:
# install what is missing, build into build/, then play the program, run all
# tests, or serve the web page (build/web/) on 127.0.0.1 until Ctrl-C.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
HARNESS=$ROOT/tools/harness

DEBS=(cmake clang clang-format nasm binutils dosbox dosbox-debug tmux googletest libgtest-dev libpng-dev xvfb xdotool zip chromium gnuplot-nox)

# apt only when something is missing, so a ready machine needs no network.
install_missing() {
  local missing=() p
  for p in "${DEBS[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  command -v node >/dev/null || missing+=(nodejs)
  command -v npm >/dev/null || missing+=(npm)
  [ ${#missing[@]} -eq 0 ] && return
  local sudo=; [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "dev.sh: installing ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# npm ci only when node_modules does not match the committed lock file.
install_harness() {
  if ! cmp -s "$HARNESS/package-lock.json" "$HARNESS/node_modules/.installed-lock.json" 2>/dev/null; then
    (cd "$HARNESS" && npm ci --no-audit --no-fund)
    cp "$HARNESS/package-lock.json" "$HARNESS/node_modules/.installed-lock.json"
  fi
}

build() {
  cmake -S "$ROOT" -B "$BUILD"
  cmake --build "$BUILD" -j2
}

# Only what running needs: RAYCASTR.EXE and data/, quietly, in one line
# (the tests' targets are left for `test`; README.md gives measured times).
build_run() {
  local LOG=$BUILD/dev-run.log
  mkdir -p "$BUILD"
  echo "dev.sh: building RAYCASTR.EXE and data/ into build/ (log: build/dev-run.log)"
  cmake -S "$ROOT" -B "$BUILD" >"$LOG" 2>&1 || { cat "$LOG"; exit 1; }
  cmake --build "$BUILD" -j2 --target RAYCASTR.EXE_exe stage_data >>"$LOG" 2>&1 || { cat "$LOG"; exit 1; }
  echo "dev.sh: starting RAYCASTR.EXE (its report's Start-up line: the time to its first frame)"
}

# A window when there is a display; otherwise a headless DOSBox-X run that
# saves a frame as build/last-frame.png, presses ESC and prints the report.
run() {
  if [ -n "${DISPLAY:-}" ]; then
    # SDL opens an audio device even with nosound: the dummy driver keeps
    # ALSA's "cannot find card" lines out of the console.
    cd "$BUILD" && SDL_AUDIODRIVER=dummy exec dosbox -conf "$ROOT/dosbox.conf"
  fi
  exec node "$HARNESS/bin/raycastr-run.js" --exe "$BUILD/RAYCASTR.EXE" --data "$BUILD/data" \
    --keys "[{\"waitDrawn\":true},{\"waitFaces\":2},{\"shot\":\"$BUILD/last-frame.png\"},{\"tap\":\"ESC\"}]"
}

# The page needs only RAYCASTR.EXE and the web target; PORT picks the port.
web() {
  cmake -S "$ROOT" -B "$BUILD"
  cmake --build "$BUILD" -j2 --target web
  exec node "$ROOT/tools/web/serve.js" "$BUILD/web" --port "${PORT:-8000}"
}

run_tests() {
  cd "$BUILD" && exec ctest --output-on-failure -j2
}

USAGE="usage: tools/dev.sh run|test|web
  run   install what is missing, build RAYCASTR.EXE and data/, play it
  test  the same install, build everything, run every test (ctest -j2)
  web   the same install, build build/web/, serve it on 127.0.0.1:8000 (PORT=n: another)"

[ $# -eq 1 ] || { echo "tools/dev.sh: one command wanted" >&2; echo "$USAGE" >&2; exit 1; }
case "$1" in
  run) install_missing; install_harness; build_run; run ;;
  test) install_missing; install_harness; build; run_tests ;;
  web) install_missing; install_harness; web ;;
  -h|--help) echo "$USAGE" ;;
  *) echo "tools/dev.sh: no command $1" >&2; echo "$USAGE" >&2; exit 1 ;;
esac
