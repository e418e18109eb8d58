# selftest.sh -- the --selftest half of the tree's checks (asm_style.sh,
# layers.sh, docs_paths.sh), sourced with SELFTEST set to the check's name:
# each planted fault must make the check fail, each clean input pass.
# Gives $tmp, a scratch folder removed on exit.
missed=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# caught LABEL CHECK...: CHECK, run on one planted fault, must fail
caught() {
  local label=$1
  shift
  if "$@" >/dev/null; then
    echo "$SELFTEST: not caught: $label"
    missed=1
  fi
}

# passes LABEL CHECK...: CHECK, run on clean input, must pass
passes() {
  local label=$1
  shift
  "$@" || { echo "$SELFTEST: $label refused"; missed=1; }
}

# selftest_end N WHAT: the summary, and the exit status
selftest_end() {
  [ $missed = 0 ] && echo "$SELFTEST: all $1 $2 caught"
  exit $missed
}
