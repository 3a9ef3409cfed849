#!/usr/bin/env bash
# FLIP (and the other metrics) of the "nobody would notice" renders of the course scenes
# against their goldens, for docs/golden-tolerances.md: the course manifest with two measured
# checks added (flip <= 1, flip_p99 <= 1: never decisive), run on llvmpipe OSMesa and on
# softpipe (EGL and OSMesa), t0, both sizes. The mutations' FLIP values come from the mutation
# test itself (`ctest --test-dir build -R GoldenMutations -V`).
# Usage: scripts/measure/flip-table.sh   (TOYRUN: the binary, default build/bin/toyrun; run from the root)
set -eu
TOYRUN="${TOYRUN:-build/bin/toyrun}"
root="$(pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 - "$root" "$tmp/flip.golden.json" <<'PY'
import json, sys
root, out = sys.argv[1], sys.argv[2]
m = json.load(open(root + "/tests/golden/course.golden.json"))
m["golden_dir"] = root + "/golden"
for c in m["cases"]:
    c["shader"] = root + "/shaders/" + c["name"] + ".glsl"
m["defaults"]["times"] = [0]
m["defaults"]["checks"] += [{"metric": "flip", "max": 1}, {"metric": "flip_p99", "max": 1}]
json.dump(m, open(out, "w"), indent=2)
PY
run() {  # LABEL ENV... -- ARGS...
  local label="$1"; shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  env "${envs[@]}" "$TOYRUN" test "$tmp/flip.golden.json" -q --timeout 600 --json "$tmp/r.json" \
    --artifacts "$tmp/artifacts" "$@" > /dev/null || true
  python3 - "$label" "$tmp/r.json" <<'PY'
import json, sys
label, path = sys.argv[1], sys.argv[2]
for c in json.load(open(path))["cases"]:
    m = c.get("metrics", {})
    v = {k["metric"]: k["value"] for k in c.get("checks", [])}
    print("%-22s %-32s %-6s rmse %-9s ssim %-8s flip %-9s flip_p99 %s" % (
        label, c["name"], c["result"], m.get("rmse"), m.get("ssim"), v.get("flip"), v.get("flip_p99")))
PY
}
run osmesa-llvmpipe X=1 -- --filter "*/osmesa"
run softpipe-egl GALLIUM_DRIVER=softpipe -- --filter "*/egl" --require-renderer softpipe
run softpipe-osmesa GALLIUM_DRIVER=softpipe -- --filter "*/osmesa" --require-renderer softpipe
