#!/usr/bin/env bash
# The whole test suite: install what is missing (with the test tools), build, run ctest, then
# build the libFuzzer targets with clang (where it is installed) and run them for
# $LABANSIM_FUZZ_SECONDS in all (default 60, seeded; scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --test
scripts/build.sh
build_dir="${LABANSIM_BUILD_DIR:-build}"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
scripts/fuzz.sh "${LABANSIM_FUZZ_SECONDS:-60}"
