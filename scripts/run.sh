#!/usr/bin/env bash
# The main job on the built-in default: install what is missing, build, run build/labansim.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
# The paper's §2.4 walk (Figure 2.10): frames, BVH and report into out/ (add --trace FILE for
# the Chrome trace of its messages).
build/labansim run examples/walk.score --out out "$@"
