#!/usr/bin/env bash
# Installs the Debian 12 / Ubuntu packages toyrun needs to build, test and run.
# Idempotent: packages already present are left alone. Needs root (or sudo).
# clang, its runtime libraries (libclang-rt: ASan, UBSan, libFuzzer; only recommended by clang)
# and llvm-14 (llvm-symbolizer) are for scripts/ci/sanitize.sh and scripts/ci/fuzz-smoke.sh.
# python3-yaml: tests/ci parses the CI examples of docs/ci.md. pybind11-dev, python3-dev,
# python3-numpy, python3-pytest, python3-setuptools, python3-venv: the Python module (runner/python),
# its tests (tests/python) and `pip install --no-build-isolation .` in a venv. ccache: every build reuses
# the compiles of the one before (CMakeLists.txt uses it when present).
# chromium, Node.js and npm (then `npm ci` in scripts/webgl: playwright-core and pngjs) are for
# the browser tests (label browser): the review page's (tests/review) and the live cross-check
# with the WebGL2 reference (webgl/browser_live). Debian 12's own nodejs (18.20) is enough: the
# package accepts Node.js 18.19 and later (scripts/ci/node-oldest.sh checks it).
set -euo pipefail
pkgs=(
  cmake g++ make pkg-config git ccache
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
  pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-venv python3-pip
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
# toyrun's one browser package (playwright-core and pngjs, pinned by its package-lock.json; it
# drives the system's chromium and downloads no browser), for the review page test and the
# WebGL2 reference. Installed again when the lock file is newer than what is installed.
browser=$(cd "$(dirname "${BASH_SOURCE[0]}")/webgl" && pwd)
if [ ! -d "$browser/node_modules/playwright-core" ] ||
   [ "$browser/package-lock.json" -nt "$browser/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in scripts/webgl"
  (cd "$browser" && npm ci --no-audit --no-fund)
fi
