#!/usr/bin/env bash
# CI leg: clang-tidy with the project's .clang-tidy over every C++ source outside tests that the
# build compiles (runner/; not generated files), warnings as errors: the bugprone, performance,
# naming and braces checks, and readability-function-size (no function over 80 lines, braces
# included). File and folder sizes are ctest's ci/layout (tests/ci/check_layout.py).
#   scripts/ci/tidy.sh [BUILD_DIR] [--tests]    (a configured build: its compile_commands.json)
# --tests checks the tests' sources too, without the function size (a TEST body is a scenario);
# that is not part of .ci/run (it doubles the leg's time).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build
tests=0
for a in "$@"; do
  case "$a" in
    --tests) tests=1 ;;
    *) build=$a ;;
  esac
done
[ -f "$build/compile_commands.json" ] || { echo "tidy: no $build/compile_commands.json (configure first)" >&2; exit 2; }
tidy=$(command -v clang-tidy || command -v clang-tidy-14 || true)
if [ -z "$tidy" ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends clang-tidy
  tidy=$(command -v clang-tidy)
fi
list() {  # the build's sources: $1 = sources (runner/, not *_test.cpp) or tests
  python3 - "$build/compile_commands.json" "$1" <<'PY'
import json, os, sys
root = os.getcwd()
seen = set()
for e in json.load(open(sys.argv[1])):
    f = os.path.relpath(os.path.join(e["directory"], e["file"]), root)
    is_test = f.startswith("tests/") or f.endswith("_test.cpp")
    if f.startswith(("runner/", "tests/")) and f not in seen and is_test == (sys.argv[2] == "tests"):
        seen.add(f)
        print(f)
PY
}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
rc=0
mapfile -t sources < <(list sources)
echo "tidy: .clang-tidy over ${#sources[@]} sources outside tests"
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet \
  --warnings-as-errors='*' >"$log" 2>&1 || rc=$?
if [ "$tests" -eq 1 ]; then
  mapfile -t test_sources < <(list tests)
  echo "tidy: .clang-tidy (no function size) over ${#test_sources[@]} test sources"
  printf '%s\n' "${test_sources[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet \
    --checks=-readability-function-size --warnings-as-errors='*' >>"$log" 2>&1 || rc=$?
fi
grep -E '(warning|error):|lines including' "$log" | grep -v 'warnings generated' || true
if [ "$rc" -ne 0 ]; then
  echo "tidy: clang-tidy reported the problems above" >&2
  exit 1
fi
echo "tidy: clean"
