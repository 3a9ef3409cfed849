#!/usr/bin/env bash
# CI leg: clang-tidy with the project's .clang-tidy over every C++ source the build compiles
# (runner/, tests/; not the generated files), warnings as errors. readability-function-size is
# part of it: no function over the LineThreshold of .clang-tidy. The project's limit is 80 lines;
# the threshold there is a ratchet, lowered as the longest functions are split (the functions
# over 80 lines are listed, not failed, until it reaches 80).
#   scripts/ci/tidy.sh [BUILD_DIR]      (a configured build: its compile_commands.json)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
[ -f "$build/compile_commands.json" ] || { echo "tidy: no $build/compile_commands.json (configure first)" >&2; exit 2; }
tidy=$(command -v clang-tidy || command -v clang-tidy-14 || true)
if [ -z "$tidy" ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends clang-tidy
  tidy=$(command -v clang-tidy)
fi
mapfile -t files < <(python3 - "$build/compile_commands.json" <<'PY'
import json, os, sys
root = os.getcwd()
seen = set()
for e in json.load(open(sys.argv[1])):
    f = os.path.relpath(os.path.join(e["directory"], e["file"]), root)
    if f.startswith(("runner/", "tests/")) and f not in seen:
        seen.add(f)
        print(f)
PY
)
echo "tidy: ${#files[@]} sources"
log=$(mktemp)
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet \
  --warnings-as-errors='*' >"$log" 2>&1 || rc=$?
grep -E '(warning|error):' "$log" | grep -v 'warnings generated' || true
if [ "${rc:-0}" -ne 0 ]; then
  echo "tidy: clang-tidy reported the problems above" >&2
  exit 1
fi
# Function size, outside tests: the project's limit is 80 lines. Until the longest functions
# are split, a function over 80 lines is listed and one over RATCHET lines fails the leg; lower
# RATCHET as they are split, down to 80.
ratchet=140
printf '%s\n' "${files[@]}" | grep -v '_test\.cpp$' | xargs -P "$(nproc)" -n 8 "$tidy" -p "$build" --quiet \
  --config='{Checks: "-*,readability-function-size", CheckOptions: [{key: readability-function-size.LineThreshold, value: 80}]}' \
  >"$log" 2>&1 || true
python3 - "$log" "$ratchet" <<'PY'
import re, sys
log, ratchet = sys.argv[1], int(sys.argv[2])
over = {}
name = None
for line in open(log):
    m = re.match(r"(\S+?):(\d+):\d+: warning: function '([^']*)' exceeds", line)
    if m:
        name = f"{m.group(1)}:{m.group(2)} {m.group(3)}"
        continue
    m = re.search(r"note: (\d+) lines including", line)
    if m and name:
        over[name] = int(m.group(1))
        name = None
print(f"tidy: clean; {len(over)} functions outside tests are over 80 lines (limit for now {ratchet}):")
for n, lines in sorted(over.items(), key=lambda kv: -kv[1]):
    print(f"  {lines:4d} {n}")
bad = [n for n, lines in over.items() if lines > ratchet]
if bad:
    print(f"tidy: {len(bad)} functions are over {ratchet} lines: split them", file=sys.stderr)
    sys.exit(1)
PY
rm -f "$log"
