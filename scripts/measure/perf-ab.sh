#!/usr/bin/env bash
# Same-run comparison of two toyrun binaries (docs/performance.md): the course scenes' median
# frame time (`toyrun bench`, 800x450, 30 timed frames) and the one-shot process time of
# `toyrun render soft_shadow`, the two binaries interleaved run by run so that a change in the
# machine's load hits both alike.
#   scripts/measure/perf-ab.sh OLD_TOYRUN NEW_TOYRUN [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
old=$1 new=$2 rounds=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median_frame() {  # binary scene -> median ms of bench's timed frames
  "$1" bench "shaders/$2.glsl" --size 800x450 --reference-supersample 2 --warmup 3 --budget 0 \
    --min-repeats 30 --max-repeats 30 --json 2>/dev/null |
    python3 -c 'import json,sys; print("%.2f" % json.load(sys.stdin)["points"][0]["frame_ms"]["median"])'
}
echo "scene        round  old_ms  new_ms  new/old"
for scene in raymarch hard_shadow soft_shadow envmap; do
  for r in $(seq "$rounds"); do
    a=$(median_frame "$old" "$scene")
    b=$(median_frame "$new" "$scene")
    printf "%-12s %5d  %6s  %6s  %.3f\n" "$scene" "$r" "$a" "$b" "$(echo "$b / $a" | bc -l)"
  done
done
echo "one-shot render shaders/soft_shadow.glsl --size 800x450 (wall s, interleaved)"
for r in $(seq $((rounds * 3))); do
  for bin in "$old" "$new"; do
    /usr/bin/time -f "%e" -a -o "$out/$([ "$bin" = "$old" ] && echo old || echo new)" \
      "$bin" render shaders/soft_shadow.glsl -o "$out/x.png" --size 800x450
  done
done
for k in old new; do
  sort -n "$out/$k" | awk -v k=$k '{t[NR]=$1} END {printf "%s: best %.3f s, median %.3f s (%d runs)\n", k, t[1], t[int((NR+1)/2)], NR}'
done
