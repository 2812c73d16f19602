#!/usr/bin/env bash
# A compiler launcher (CMAKE_CXX_COMPILER_LAUNCHER) that appends "<wall seconds> <cpu seconds>
# <object>" to $ARAP_TU_TIMES for each compilation, for scripts/suite_times.sh. The CPU time (user
# and system, of the compiler) does not depend much on what else the machine runs; the wall time does.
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
  # `times` prints the shell's own times, then its children's: "XmY.YYYs XmY.YYYs". Run in this
  # shell (a pipe or $(...) would run it in a subshell, which has no children).
  times_file="$(mktemp)"
  times > "$times_file"
  cpu="$(tail -1 "$times_file" | awk '{ n = 0; for(i = 1; i <= 2; ++i) { split($i, p, "m"); n += p[1] * 60 + p[2] } print n }')"
  rm -f "$times_file"
  awk -v s="$start" -v e="$end" -v c="$cpu" -v o="$object" 'BEGIN { printf "%.1f %.1f %s\n", e - s, c, o }' >> "$ARAP_TU_TIMES"
fi
exit $status
