#!/usr/bin/env bash
# Installs the Debian packages labansim needs, and only those that are missing.
# `apt-get update` runs only when something is missing, so a second run is quick.
# Usage: scripts/setup.sh            (build dependencies, and matplotlib for tools/study_plots.py)
#        scripts/setup.sh --test     (also what the test suite needs: node, npm, and three.js
#                                     for the BVH read-back test, into <build dir>/node; chromium
#                                     and the viewer tests' packages, into <build dir>/node-viewer)
# Both install the viewer page's three.js (viewer/package.json) into viewer/node_modules, which
# `labansim serve` serves.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

packages=(
  cmake g++ ninja-build pkg-config
  libboost-dev libboost-fiber-dev libboost-context-dev
  libglm-dev libspdlog-dev libfmt-dev libxxhash-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev
  librsvg2-dev
  nodejs npm
  python3-matplotlib
)
if [[ "${1:-}" == "--test" ]]; then
  # parallel: the study test runs `study --emit-jobs` through GNU parallel (docs/study.md).
  packages+=(chromium parallel)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    # A tool may be present without its Debian package (node from elsewhere).
    case "$p" in
      nodejs) command -v node >/dev/null 2>&1 && continue ;;
      npm) command -v npm >/dev/null 2>&1 && continue ;;
    esac
    missing+=("$p")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The read-back tests' npm modules, three.js and DevTools' trace engine (tests/exporters/package.json, versions pinned by its lock
# file) goes into the build tree, <build dir>/node/node_modules, where the test looks for it.
# npm ci runs only when it is missing or the lock file changed.
if [[ "${1:-}" == "--test" ]]; then
  cd "$(dirname "$0")/.."
  node_dir="${LABANSIM_BUILD_DIR:-build}/node"
  if [[ ! -f "$node_dir/node_modules/three/package.json" ]] ||
    ! cmp -s tests/exporters/package-lock.json "$node_dir/package-lock.json"; then
    echo "setup: installing three.js into $node_dir" >&2
    mkdir -p "$node_dir"
    cp tests/exporters/package.json tests/exporters/package-lock.json "$node_dir/"
    npm ci --prefix "$node_dir" --no-audit --no-fund --loglevel=error
  fi
fi

# npm_ci DIR SOURCE: the packages of SOURCE/package.json (pinned by its lock file) into
# DIR/node_modules, only when missing or the lock file changed.
npm_ci() {
  if [[ ! -d "$1/node_modules" ]] || ! cmp -s "$2/package-lock.json" "$1/node_modules/.labansim-lock"; then
    echo "setup: installing the npm packages of $2 into $1" >&2
    mkdir -p "$1"
    [[ "$1" -ef "$2" ]] || cp "$2/package.json" "$2/package-lock.json" "$1/"
    npm ci --prefix "$1" --no-audit --no-fund --loglevel=error
    cp "$2/package-lock.json" "$1/node_modules/.labansim-lock"
  fi
}
cd "$root"
npm_ci viewer viewer
if [[ "${1:-}" == "--test" ]]; then
  npm_ci "${LABANSIM_BUILD_DIR:-build}/node-viewer" tests/viewer
fi
