#!/usr/bin/env bash
# Measures what docs/performance.md reports for the render core: one-shot process time of
# `toyrun render` (best and median of N runs, /usr/bin/time), its --stats breakdown, and the
# render_bench benchmarks. Run on an otherwise idle machine: build/bin must be a Release build.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/bin
runs=${RUNS:-11}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== one-shot: toyrun render shaders/soft_shadow.glsl -o x.png --size 800x450 ($runs runs)"
for i in $(seq "$runs"); do
  /usr/bin/time -f "%e %M" "$bin/toyrun" render shaders/soft_shadow.glsl -o "$out/x.png" \
    --size 800x450 2>>"$out/times"
done
sort -n "$out/times" | awk '{t[NR]=$1; m[NR]=$2} END {printf "wall: best %.2f s, median %.2f s; max RSS %d KB\n", t[1], t[int((NR+1)/2)], m[int((NR+1)/2)]}'
echo "== --stats of one run"
"$bin/toyrun" render shaders/soft_shadow.glsl -o "$out/x.png" --size 800x450 --stats
echo "== glslViewer-like bare process: toyrun --version"
/usr/bin/time -f "%e s %M KB" "$bin/toyrun" --version
if [ -x "$bin/render_bench" ]; then
  echo "== render_bench"
  MESA_SHADER_CACHE_DISABLE=true "$bin/render_bench" ${BENCH_FILTER:+--benchmark_filter=$BENCH_FILTER}
fi
