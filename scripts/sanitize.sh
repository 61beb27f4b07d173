#!/usr/bin/env bash
# Builds the tests under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs them.
# -O1 with assertions on (no NDEBUG): an -O0 build makes the 10,000-primitive test take more
# than five minutes under ASan.
set -euo pipefail
cd "$(dirname "$0")/.."
LABANSIM_BUILD_DIR=build-asan scripts/setup.sh --test
LABANSIM_BUILD_DIR=build-asan scripts/build.sh -DLABANSIM_SANITIZE=ON -DLABANSIM_BUILD_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
