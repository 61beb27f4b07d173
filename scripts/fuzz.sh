#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ (or $LABANSIM_FUZZ_BUILD_DIR) and
# runs each for a share of SECONDS (default 60 in all), seeded (-seed=1), on the seeds under
# the repository (examples/, fuzz/corpus/); what a run finds goes into a temporary folder, and a
# crash's input into build-fuzz/. Without clang it says so and exits 0 (scripts/test.sh calls
# it; docs/language.md "Fuzzing").
#   scripts/fuzz.sh [SECONDS] [TARGET...]   TARGET: score gesture led (default all three)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(score gesture led)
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
    *) echo "fuzz.sh: unknown target $t" >&2; exit 2 ;;
  esac
  mkdir -p "$work/$t"
  # Seeds are copied so that the corpus folder libFuzzer writes to is the temporary one.
  find "${seeds[@]}" -maxdepth 1 -type f ! -name '*.md' -exec cp {} "$work/$t/" \;
  echo "fuzz.sh: ${t}_fuzzer for ${per_target} s"
  "$build_dir/${t}_fuzzer" "$work/$t" "-dict=fuzz/$t.dict" -seed=1 -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -max_total_time="$per_target" -print_final_stats=1 \
    "-artifact_prefix=$build_dir/${t}-" 2>"$work/$t.log" || {
      tail -n 60 "$work/$t.log" >&2
      echo "fuzz.sh: ${t}_fuzzer failed (its input is in $build_dir/)" >&2
      exit 1
    }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$work/$t.log" | sed "s/^/  ${t}: /"
done
