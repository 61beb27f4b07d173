#!/usr/bin/env bash
# Writes a score of STEPS steps of the paper's §2.4 walk (examples/walk.score: the wrists swing
# opposite the legs, a step a time unit) for each of FIGURES figures, to stdout. The scores of
# the whole-run benchmarks and of the scaling table (docs/performance.md).
#   bench/run/make_walk.sh STEPS [FIGURES]
set -euo pipefail
steps=${1:?usage: make_walk.sh STEPS [FIGURES]}
figures=${2:-1}
placement() {  # $1 right-left from, $2 to
  cat <<P
      placement origin $3
        right-left body from $1 to $2
        low-high space from place low place to place high place
        backward-forward perpendicular surface from $1 to $2 displacement 1/2 point 0
P
}
wrist() {  # $1 side (left|right), $2 first direction's forward-backward word
  local side=$1 d=$2
  echo "  stream $side wrist {"
  for ((k = 0; k < steps; k++)); do
    echo "    direction 1 place low $d proximal $side shoulder position"
    if ((k == 0)); then
      placement "right shoulder" "left shoulder" "$side shoulder"
    fi
    if [[ $d == forward ]]; then d=place; else d=forward; fi
  done
  echo "  }"
}
echo "# $steps steps of the §2.4 walk for each of $figures figures (bench/run/make_walk.sh)."
echo "seconds per time unit 1"
echo "convention cube"
for ((f = 0; f < figures; f++)); do
  echo
  echo "figure walker$f {"
  echo "  root center hip"
  wrist left forward
  wrist right place
  echo "  progression {"
  for ((k = 0; k < steps; k++)); do
    if ((k % 2 == 0)); then side=left; else side=right; fi
    echo "    agent $side ankle start $k {"
    echo "      direction 1 place middle forward proximal $side hip movement"
    placement "right hip" "left hip" "whole body"
    echo "    }"
  done
  echo "  }"
  echo "}"
done
