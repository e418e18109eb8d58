#!/usr/bin/env bash
# format.sh -- fails when a C++ file under src/, tools/ or tests/ differs from
# what clang-format makes of it with the project's .clang-format.
set -euo pipefail
USAGE="usage: tools/checks/format.sh
Lists each C++ file under src/, tools/ and tests/ that clang-format (\$CLANG_FORMAT,
else clang-format-14 or clang-format) would change; exit 1 if any."
case "${1-}" in
  -h|--help) echo "$USAGE"; exit 0 ;;
  "") ;;
  *) echo "format.sh: no option $1" >&2; echo "$USAGE" >&2; exit 1 ;;
esac
cd "$(dirname "$0")/../.."
CF=${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format)}
bad=0
while IFS= read -r f; do
  if ! "$CF" --style=file "$f" | cmp -s - "$f"; then
    echo "format: $f differs from clang-format (run: $CF -i $f)"
    bad=1
  fi
done < <(git ls-files 'src/*.cpp' 'src/*.h' 'tools/*.cpp' 'tools/*.h' 'tests/*.cpp' 'tests/*.h')
[ "$bad" -eq 0 ] && echo "format: every C++ file as clang-format lays it out"
exit "$bad"
