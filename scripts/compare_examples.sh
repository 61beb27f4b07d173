#!/usr/bin/env bash
# Runs every example score (examples/*.score and the LED scores examples/led/*.lbn) with a labansim binary and compares its frames, BVH and reports
# byte for byte with a reference run (traces are not compared: they change whenever messages
# do). Used to show that a change gives the same outputs (docs/performance.md).
#   scripts/compare_examples.sh --make BINARY REFDIR   # write the reference outputs
#   scripts/compare_examples.sh BINARY REFDIR          # compare; exit 1 on any difference
set -uo pipefail
cd "$(dirname "$0")/.."
make=0
if [[ ${1:-} == --make ]]; then make=1; shift; fi
if [[ $# -ne 2 ]]; then
  echo "usage: scripts/compare_examples.sh [--make] BINARY REFDIR" >&2
  exit 2
fi
bin=$1 ref=$2 bad=0
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for s in examples/*.score examples/led/*.lbn; do
  n=$(basename "$s"); n=${n%.*}
  [[ $s == examples/led/* ]] && n=led_$n
  if [[ $make == 1 ]]; then
    "$bin" run "$s" --out "$ref/$n" --progress never >/dev/null 2>&1 || { echo "FAIL $n"; bad=1; }
    continue
  fi
  [[ -d $ref/$n ]] || { echo "NEW  $n (no reference)"; continue; }
  "$bin" run "$s" --out "$out/$n" --progress never >/dev/null 2>&1 || { echo "FAIL $n"; bad=1; continue; }
  for f in "$ref/$n"/*; do
    b=$(basename "$f")
    [[ $b == *.trace.json ]] && continue
    cmp -s "$f" "$out/$n/$b" || { echo "DIFF $n/$b"; bad=1; }
  done
done
[[ $make == 0 && $bad == 0 ]] && echo "all examples identical"
exit $bad
