#!/usr/bin/env bash
# Many shaders in one process against one process per shader (docs/performance.md, "Batch").
# Generates N small shaders (scripts/measure/gen-batch-shaders.py: SDF scenes, noise, loops; fixed seed)
# and renders them at 320x180, in the same run: (a) one `toyrun render` per shader, (b) one
# `toyrun render --batch` with --jobs 1 and (c) with --jobs 2. Each mode starts with an empty
# Mesa shader cache of its own (every shader is new to the driver), then the same again with
# that cache warm. The batches' PNGs are compared with the single renders' (cmp: same bytes).
#
# usage: scripts/measure/batch-bench.sh [TOYRUN] [N]    (defaults: build/bin/toyrun, 300)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
toyrun=$(realpath "${1:-build/bin/toyrun}")
n=${2:-300}
size=320x180
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$here/gen-batch-shaders.py" "$work/shaders" "$n"
ls "$work"/shaders/*.glsl > "$work/list.txt"

now() { date +%s.%N; }
elapsed() { python3 -c "print('%.2f' % ($2 - $1))"; }

singles() {  # $1: output folder
  mkdir -p "$1"
  while read -r f; do
    "$toyrun" render "$f" -o "$1/$(basename "${f%.glsl}").png" --size $size 2> /dev/null ||
      echo "single render failed: $f" >&2
  done < "$work/list.txt"
}
batch() {  # $1: output folder, $2: workers
  "$toyrun" render --batch "$work/list.txt" -o "$1/%s.png" --size $size --jobs "$2" \
    2> "$1.log" || { tail -3 "$1.log" >&2; true; }
}

echo "$n shaders at $size, $(nproc) cores, toyrun $("$toyrun" --version)"
for cache in cold warm; do
  for mode in single batch1 batch2; do
    export MESA_SHADER_CACHE_DIR="$work/cache-$mode"
    [ $cache = cold ] && rm -rf "$MESA_SHADER_CACHE_DIR"
    out="$work/out-$mode-$cache"
    mkdir -p "$out"
    t0=$(now)
    case $mode in
      single) singles "$out" ;;
      batch1) batch "$out" 1 ;;
      batch2) batch "$out" 2 ;;
    esac
    t1=$(now)
    printf '%-6s %-6s %8s s\n' "$cache" "$mode" "$(elapsed "$t0" "$t1")"
    [ $mode != single ] && tail -1 "$out.log"
  done
  for mode in batch1 batch2; do
    if diff -rq "$work/out-single-$cache" "$work/out-$mode-$cache" > /dev/null; then
      echo "$cache $mode: every PNG identical to the single render's"
    else
      echo "$cache $mode: PNGs differ from the single renders:" >&2
      diff -rq "$work/out-single-$cache" "$work/out-$mode-$cache" | head -5 >&2
    fi
  done
done
