#!/usr/bin/env bash
# The GPU-path check of docs/performance.md ("The GPU path"), for a machine with a GPU and an
# EGL device platform (NVIDIA's libEGL_nvidia or Mesa on a DRM render node): the renderer string,
# the course scenes' frame time through toyrun against a bare draw loop on the same GPU
# (render_bench), the golden suite, and the batch benchmark. Results go to ${OUT:-gpu-check}/.
#   scripts/measure/gpu-check.sh [BUILD_DIR]
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
out=${OUT:-gpu-check}
mkdir -p "$out"
bin=$build/bin/toyrun
"$bin" info shaders/soft_shadow.glsl --json >"$out/info.json" 2>"$out/info.err"
grep -o '"renderer": *"[^"]*"' "$out/info.json" | head -1
for scene in raymarch hard_shadow soft_shadow envmap; do
  "$bin" bench "shaders/$scene.glsl" --size 800x450 --reference-supersample 2 --warmup 3 \
    --budget 2 --json >"$out/bench_$scene.json" 2>>"$out/bench.err"
done
[ -x "$build/bin/render_bench" ] && "$build/bin/render_bench" --benchmark_format=json \
  >"$out/render_bench.json" 2>>"$out/render_bench.err"
"$bin" test tests/golden --json "$out/golden.json" --junit "$out/golden.xml" -q \
  >"$out/golden.out" 2>&1
echo "golden exit $?"
scripts/measure/batch-bench.sh "$bin" 100 >"$out/batch.txt" 2>&1
echo "gpu-check: results in $out/"
