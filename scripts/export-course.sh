#!/usr/bin/env bash
# The course's shadertoy.com exports: `toyrun export shaders/NAME.glsl -o shaders/export/NAME.json`
# for every NAME of shaders/export/scenes.txt (the one list of course scenes).
# Usage: scripts/export-course.sh [--check] [TOYRUN (build/bin/toyrun)]
#   --check: write nothing into shaders/; export into a temporary folder and fail (exit 1) when a
#   committed export differs from it or is missing, when shaders/export/ holds an export of no
#   listed scene, or when a shaders/*.glsl is neither listed nor read by a listed scene as a
#   buffer pass (#iChannelN "file://NAME.glsl"): a new course scene must be listed. The export
#   CTest (tests/export) runs this.
set -euo pipefail
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
cd "$(dirname "$0")/.."
toyrun=$(realpath "${1:-build/bin/toyrun}")
[ -x "$toyrun" ] || { echo "export-course.sh: no toyrun at $toyrun (build first)" >&2; exit 2; }
mapfile -t scenes < <(grep -v '^#' shaders/export/scenes.txt | grep -v '^$')

out=shaders/export
if [ $check = 1 ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
status=0
for s in "${scenes[@]}"; do
  if [ $check = 1 ]; then
    if ! "$toyrun" export "shaders/$s.glsl" -o "$out/$s.json" 2>"$out/$s.err"; then
      cat "$out/$s.err" >&2
      echo "FAIL $s: toyrun export failed" >&2; status=1; continue
    fi
    if [ ! -f "shaders/export/$s.json" ]; then
      echo "FAIL $s: shaders/export/$s.json is missing (run scripts/export-course.sh)" >&2
      status=1
    elif ! cmp -s "$out/$s.json" "shaders/export/$s.json"; then
      diff -u "shaders/export/$s.json" "$out/$s.json" | head -40 >&2 || true
      echo "FAIL $s: shaders/export/$s.json differs from what toyrun export writes now" \
           "(run scripts/export-course.sh)" >&2
      status=1
    fi
  else
    "$toyrun" export "shaders/$s.glsl" -o "$out/$s.json"
    echo "wrote $out/$s.json"
  fi
done
if [ $check = 1 ]; then
  for j in shaders/export/*.json; do
    name=$(basename "$j" .json)
    if ! printf '%s\n' "${scenes[@]}" | grep -qx "$name"; then
      echo "FAIL $j: no scene $name in shaders/export/scenes.txt (remove it or list it)" >&2
      status=1
    fi
  done
  listed_files=()
  for s in "${scenes[@]}"; do listed_files+=("shaders/$s.glsl"); done
  for g in shaders/*.glsl; do
    name=$(basename "$g" .glsl)
    printf '%s\n' "${scenes[@]}" | grep -qx "$name" && continue
    grep -qF "\"file://$name.glsl\"" "${listed_files[@]}" 2>/dev/null && continue
    echo "FAIL $g: neither a scene of shaders/export/scenes.txt nor a buffer pass one reads" \
         "(a new course scene: list it, then run scripts/export-course.sh)" >&2
    status=1
  done
  [ $status = 0 ] && echo "${#scenes[@]} exports up to date"
fi
exit $status
