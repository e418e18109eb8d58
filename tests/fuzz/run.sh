#!/bin/sh
# run.sh FUZZER RUNS WORK_DIR CORPUS_DIR... -- replays every corpus file
# (seeds, regressions, data/), then fuzzes for RUNS executions (FUZZ_RUNS in
# the environment overrides it: FUZZ_RUNS=1000000 ctest -L fuzz), for at most
# 300 s.  Fails on any crash, leak, timeout or UBSan report, and if fewer
# than RUNS executions ran.
# Each run works in WORK_DIR/<pid> (ctest may run twice at once); a failing
# run keeps it: the crashing input is there as crash-* / leak-* / timeout-*.
set -u
fuzzer=$1 runs=${FUZZ_RUNS:-$2} work=$3/$$
shift 3
mkdir -p "$work"
for d in "$@"; do [ -d "$d" ] && set -- "$@" "$d"; shift; done   # a regression dir may be absent
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1
log=$work/fuzz.log
mkdir "$work/corpus"
start=$(date +%s)
"$fuzzer" -runs="$runs" -max_total_time=300 -timeout=5 -rss_limit_mb=1024 -seed=1 \
    -error_exitcode=77 -timeout_exitcode=78 -artifact_prefix="$work/" "$work/corpus" "$@" >"$log" 2>&1
rc=$?
grep -E '^#[0-9]+.*INITED|^Done' "$log"
echo "seconds: $(($(date +%s) - start))"
done=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$log" | tail -n 1)
echo "executions: ${done:-none} (exit $rc)"
if [ "$rc" -ne 0 ]; then
    grep -m 20 -E 'ERROR|runtime error|SUMMARY|artifact' "$log"
    echo "log and inputs kept in $work"
    exit 1
fi
[ "${done:-0}" -ge "$runs" ] || { echo "fewer than $runs executions"; exit 1; }
rm -rf "$work"
