#!/usr/bin/env bash
# Installs the Debian 12 / Ubuntu packages toyrun needs to build, test and run.
# Idempotent: packages already present are left alone. Needs root (or sudo).
# clang, its runtime libraries (libclang-rt: ASan, UBSan, libFuzzer; only recommended by clang)
# and llvm-14 (llvm-symbolizer) are for scripts/sanitize.sh and scripts/fuzz-smoke.sh.
# python3-yaml: tests/ci parses the CI examples of docs/ci.md.
# chromium, Node.js and npm (then `npm ci` in tests/review: playwright-core) are for the review
# page's browser test (tests/review, label browser).
set -euo pipefail
pkgs=(
  cmake g++ make pkg-config git
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  glslang-dev glslang-tools
  libopenimageio-dev
  libavcodec-dev libavformat-dev libswscale-dev
  libglfw3-dev
  libspng-dev
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool
  python3 python3-yaml
  clang libclang-rt-14-dev llvm-14
  chromium
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
else
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "install-deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# Node.js and npm: Debian's, unless a node with npm is there already (NodeSource's nodejs, on
# many CI images, provides npm and conflicts with Debian's npm package).
if ! command -v npm >/dev/null 2>&1; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "install-deps: installing nodejs npm"
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends nodejs npm
fi
# The review page test's node package (playwright-core, pinned by its package-lock.json; it
# drives the system's chromium and downloads no browser).
review=$(cd "$(dirname "${BASH_SOURCE[0]}")/../tests/review" && pwd)
if [ ! -d "$review/node_modules/playwright-core" ]; then
  echo "install-deps: npm ci in tests/review"
  (cd "$review" && npm ci --no-audit --no-fund)
fi
