#!/usr/bin/env bash
# A compiler launcher (CMAKE_CXX_COMPILER_LAUNCHER) that appends "<seconds> <object>" to
# $ARAP_TU_TIMES for each compilation, for scripts/suite_times.sh.
set -uo pipefail
start=$EPOCHREALTIME
"$@"
status=$?
end=$EPOCHREALTIME
object=""
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && object="$a"
  prev="$a"
done
if [ -n "${ARAP_TU_TIMES:-}" ]; then
  awk -v s="$start" -v e="$end" -v o="$object" 'BEGIN { printf "%.1f %s\n", e - s, o }' >> "$ARAP_TU_TIMES"
fi
exit $status
