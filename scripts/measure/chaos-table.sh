#!/usr/bin/env bash
# The chaos check's figures for docs/stability.md: `toyrun stress --no-knobs --json` on each
# shader and backend, one line per shader and backend with the class and, per perturbation e,
# the share of pixels that move by more than 1/255 in 8 bits (and in float), plus max |diff|.
# Usage: scripts/measure/chaos-table.sh SIZE BACKEND... -- SHADER...   (TOYRUN: the binary, build/bin/toyrun)
set -u
TOYRUN="${TOYRUN:-build/bin/toyrun}"
size="$1"; shift
backends=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do backends+=("$1"); shift; done
shift
for shader in "$@"; do
  for backend in "${backends[@]}"; do
    json="$("$TOYRUN" stress "$shader" --size "$size" --backend "$backend" --no-knobs --json)"
    echo "$json" | python3 -c '
import json, sys
shader, backend = sys.argv[1], sys.argv[2]
j = json.load(sys.stdin)
for c in j["checks"]:
    if c["name"] != "chaos":
        continue
    rows = " ".join("e=%g:%.2f%%/%.2f%%/%.2g" % (r["figures"]["perturb"], 100 * r["figures"]["moved"],
                    100 * r["figures"]["moved_float"], r["figures"]["max_abs"]) for r in c["rows"])
    print("%s %s %s %s %s" % (shader, backend, c.get("class", "-"), c["verdict"], rows))
' "$shader" "$backend"
  done
done
