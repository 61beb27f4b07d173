#!/usr/bin/env bash
# Like-for-like with LINTEL (docs/performance.md, "Ahead of the peer"): `labansim run` with its
# default outputs on a walk of LINTEL's length (12 steps of the §2.4 walk: 301 frames at
# 25 fps), as a whole process, RUNS times; prints the median wall time and frames per second,
# and the ratio to the peer's. The peer's figure is LINTEL's whole process on its walk as
# measured for issue #22 (1,700 frames/s), unless PEER is given: a command timed the same way
# (e.g. PEER='/path/to/lintel walk.lbn' with its FRAMES), whose frames per second are then
# measured here.
#   bench/run/lintel_compare.sh [BUILD_DIR] [RUNS]
#   PEER='…' PEER_FRAMES=300 bench/run/lintel_compare.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-11}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
bench/run/make_walk.sh 12 >"$dir/walk12.score"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# Wall seconds of one run of "$@" (its outputs thrown away).
wall() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>"$dir/log"
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.6f\n", b - a}'
}
for ((k = 0; k < runs; k++)); do
  rm -rf "$dir/out"
  wall "$build/labansim" run "$dir/walk12.score" --out "$dir/out" --progress never
done | median >"$dir/ours"
frames=$(sed -n 's/.* \([0-9]*\) frames,.*/\1/p' "$dir/log")
ours=$(cat "$dir/ours")
div() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.6f\n", a / b}'; }
ours_fps=$(div "$frames" "$ours")
printf 'labansim run, 12-step walk: %d frames, median %.4f s of %d runs: %.0f frames/s\n' \
  "$frames" "$ours" "$runs" "$ours_fps"
if [[ -n ${PEER:-} ]]; then
  for ((k = 0; k < runs; k++)); do wall bash -c "$PEER"; done | median >"$dir/peer"
  peer_fps=$(div "${PEER_FRAMES:?PEER_FRAMES: the frame count of the peer run}" "$(cat "$dir/peer")")
  printf 'peer (%s): median %.4f s: %.0f frames/s\n' "$PEER" "$(cat "$dir/peer")" "$peer_fps"
else
  peer_fps=1700
  printf 'peer: LINTEL whole process on its walk, 1700 frames/s (issue #22)\n'
fi
printf 'ratio labansim / peer: %.2f (goal >= 2)\n' "$(div "$ours_fps" "$peer_fps")"
