#!/usr/bin/env bash
# Hashes every result of arap_deform on the Botsch08 models: each energy (SR-ARAP in both update
# orders), each acceleration, a fixed number of rounds (no stopping rule), the output written with
# round-trip precision. A refactoring that must not change the numerics is checked by comparing the
# table before and after, on one machine (the local step picks an AVX2 copy at run time, whose FMA
# changes the last bits, so tables of different processors differ):
#
#   scripts/result_hashes.sh build/examples/arap_deform > before.txt   # on the old code
#   scripts/result_hashes.sh build/examples/arap_deform | diff before.txt -
#
# scripts/result_hashes.expected is the table of 434b863, before the library was split by concern,
# but for the tet-* rows of the open bar and plane, which deform through their alpha wrap since
# 06c3226 (a failed run before), on an AMD EPYC processor with AVX2 and FMA: on such a processor,
#   scripts/result_hashes.sh build/examples/arap_deform | diff scripts/result_hashes.expected -
# prints nothing as long as the numerics are unchanged.
#
# A row whose run fails records the exit code instead of a hash.
set -euo pipefail
tool="${1:?usage: result_hashes.sh PATH/TO/arap_deform [ITERATIONS]}"
iterations="${2:-40}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="$root/data/botsch08"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '# model energy update acceleration sha256 (%s rounds)\n' "$iterations"
for model in cactus cylinder bar plane; do
  for energy in spokes spokes-and-rims sr-arap:jacobi sr-arap:gauss-seidel tet-spokes tet-spokes-and-rims \
                tet-elements tet-sr-arap:jacobi tet-sr-arap:gauss-seidel; do
    name="${energy%%:*}"
    update="-"
    args=()
    if [[ "$energy" == *:* ]]; then
      update="${energy#*:}"
      args=(--sr-update "$update")
    fi
    for acceleration in none anderson lbfgs newton; do
      out="$work/out.off"
      rm -f "$out"
      if "$tool" "$data/$model.off" --sel "$data/$model.sel" --def "$data/$model.def" --energy "$name" \
           "${args[@]}" --accelerate "$acceleration" --iterations "$iterations" --tolerance 0 --out "$out" \
           --quiet >/dev/null 2>&1; then
        hash="$(sha256sum "$out" | cut -d' ' -f1)"
      else
        hash="exit-$?"
      fi
      printf '%s %s %s %s %s\n' "$model" "$name" "$update" "$acceleration" "$hash"
    done
  done
done
