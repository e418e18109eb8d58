#!/usr/bin/env bash
# host_cli.sh HOST DATA -- raycastr-host's errorlevels and messages for write
# failures (/dev/full, a file-size limit under an existing file: the old
# file stays, no temporary left), directories, device names and bad values.
set -u
HOST=$1 DATA=$2
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
cp "$DATA"/*.SCN "$DATA"/*.PCX "$W"/ && cd "$W" || exit 1
fails=0
expect() {   # expect LEVEL REGEX args...
    local level=$1 re=$2; shift 2
    local out; out=$("$HOST" "$@" 2>&1); local rc=$?
    if [ "$rc" = "$level" ] && [[ "$out" =~ $re ]]; then echo "ok   $* -> $rc $out"
    else echo "FAIL $* -> $rc '$out' (want $level /$re/)"; fails=$((fails + 1)); fi
}
expect 4 ': disk full$' FIG1.SCN /LOG:/dev/full /FRAMES:3
expect 4 ': disk full$' FIG1.SCN /RECORD:/dev/full /FRAMES:3
expect 4 ': path not found$' FIG1.SCN /SHOT:nodir/x.pcx
expect 4 ': is a directory$' FIG1.SCN /SHOT:.
mkdir -p DIR.SCN TEX.PCX
expect 2 'DIR.SCN: is a directory$' DIR.SCN /FRAMES:1
sed 's/^texture 2 .*/texture 2 TEX.PCX/' FIG1.SCN > T.SCN
expect 2 'TEX.PCX: is a directory$' T.SCN /FRAMES:1
expect 1 'is a device, not a file$' FIG1.SCN /PLAY:CON
expect 1 'bad value in' FIG1.SCN /POV:96,96,5368710
expect 1 'bad value in' FIG1.SCN /FRAMES:5.5
expect 1 'exclude each other$' FIG1.SCN /SHOT:a.pcx /PLAY:x
# Frames with the face (copy_row's dwords at x = 266), /RESERVE's blocks held
# to the end and through an error exit (host_cli_sanitized: UBSan, LSan).
expect 0 'Frames: 20' DEMO.SCN /FRAMES:20
expect 0 'Frames: 3' DEMO.SCN /RESERVE:300 /FRAMES:3
expect 2 'NOSUCH.SCN: file not found$' NOSUCH.SCN /RESERVE:300 /FRAMES:1
# A write that fails (file-size limit: 4 KB) leaves the old file as it was.
printf 'old contents\n' > EXIST.PCX
out=$(trap '' XFSZ; ulimit -f 4; "$HOST" FIG1.SCN /SHOT:EXIST.PCX 2>&1); rc=$?
if [ $rc = 4 ] && [ "$(cat EXIST.PCX)" = "old contents" ] && ! ls RCTMP* >/dev/null 2>&1; then
    echo "ok   failed /SHOT over EXIST.PCX: $rc $out, old file kept, no temporary"
else echo "FAIL failed /SHOT over EXIST.PCX: $rc '$out', $(wc -c < EXIST.PCX) bytes, $(ls RCTMP* 2>/dev/null)"; fails=$((fails + 1)); fi
expect 0 '^$' FIG1.SCN /SHOT:EXIST.PCX
[ "$(head -c1 EXIST.PCX | od -An -tu1 | tr -d ' ')" = 10 ] || { echo "FAIL good /SHOT did not replace EXIST.PCX"; fails=$((fails + 1)); }
# A stdout that cannot be written is an error too.
"$HOST" /? > /dev/full; rc=$?
[ $rc = 4 ] && echo "ok   /? > /dev/full -> 4" || { echo "FAIL /? > /dev/full -> $rc"; fails=$((fails + 1)); }
exit $((fails > 0))
