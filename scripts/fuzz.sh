#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ (or $LABANSIM_FUZZ_BUILD_DIR) and
# runs each for a share of SECONDS (default 60 in all), seeded (-seed=1), on the seeds under
# the repository (examples/, fuzz/corpus/); what a run finds goes into a temporary folder, and a
# crash's input into build-fuzz/. Without clang it says so and exits 0 (scripts/test.sh calls
# it; docs/language.md "Fuzzing").
# The record reader's seed is the record of examples/led/head_tilt.lbn (43 KB) made by build/labansim (or
# $LABANSIM_BINARY) when it is built, else libFuzzer starts from nothing.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   TARGET: score gesture led record (default all four)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(score gesture led record)
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz.sh: clang++ not found: the fuzz targets are not built (scripts/setup.sh --test installs it)"
  exit 0
fi
build_dir="${LABANSIM_FUZZ_BUILD_DIR:-build-fuzz}"
generator=()
if command -v ninja >/dev/null 2>&1 && [[ ! -f "$build_dir/Makefile" ]]; then generator=(-G Ninja); fi
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
CC=clang CXX=clang++ cmake -S . -B "$build_dir" "${generator[@]}" "${launcher[@]}" \
  -DLABANSIM_FUZZ=ON -DLABANSIM_BUILD_TESTS=OFF -DLABANSIM_BUILD_BENCH=OFF -DLABANSIM_WERROR=ON \
  "-DLABANSIM_SKIP_PARTS=actors;monitor;progression;network;exporters;app" >/dev/null
names=()
for t in "${targets[@]}"; do names+=("${t}_fuzzer"); done
cmake --build "$build_dir" -j "$(nproc)" --target "${names[@]}"
per_target=$(( seconds / ${#targets[@]} ))
(( per_target > 0 )) || per_target=1
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for t in "${targets[@]}"; do
  case "$t" in
    score) seeds=(examples fuzz/corpus/score) ;;
    gesture) seeds=(fuzz/corpus/gesture) ;;
    led) seeds=(examples/led) ;;
    record)
      seeds=()
      mkdir -p "$work/record-seed"
      if [[ -x ${LABANSIM_BINARY:-build/labansim} ]] &&
        "${LABANSIM_BINARY:-build/labansim}" run examples/led/head_tilt.lbn --out "$work/record-out" \
          --record "$work/record-seed/head_tilt.lsr" --progress never >/dev/null 2>&1; then
        seeds=("$work/record-seed")
      fi ;;
    *) echo "fuzz.sh: unknown target $t" >&2; exit 2 ;;
  esac
  mkdir -p "$work/$t"
  # Seeds are copied so that the corpus folder libFuzzer writes to is the temporary one.
  [[ ${#seeds[@]} -eq 0 ]] ||
    find "${seeds[@]}" -maxdepth 1 -type f ! -name '*.md' -exec cp {} "$work/$t/" \;
  max_len=8192
  [[ $t == record ]] && max_len=65536  # the seed whole
  dict=()
  [[ -f fuzz/$t.dict ]] && dict=("-dict=fuzz/$t.dict")
  echo "fuzz.sh: ${t}_fuzzer for ${per_target} s"
  "$build_dir/${t}_fuzzer" "$work/$t" "${dict[@]}" -seed=1 -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=2048 -max_total_time="$per_target" -print_final_stats=1 \
    "-artifact_prefix=$build_dir/${t}-" 2>"$work/$t.log" || {
      tail -n 60 "$work/$t.log" >&2
      echo "fuzz.sh: ${t}_fuzzer failed (its input is in $build_dir/)" >&2
      exit 1
    }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$work/$t.log" | sed "s/^/  ${t}: /"
done
