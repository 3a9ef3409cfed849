#!/usr/bin/env bash
# Encode cost per frame of a video (-o .mp4 / .webm) against PNG files, in the same run: one
# shader, one size, the same frames rendered to a PNG sequence, an MP4 and a WebM, each R times
# alternately; prints the median encode_ms / frame of --stats --json (the draw is the same work
# in all three and is printed for scale).
# Usage: scripts/measure/video-encode-cost.sh [BUILD_DIR] [SHADER] [SIZE] [FRAMES] [REPEATS]
set -euo pipefail
build=${1:-build}
shader=${2:-shaders/orbit.glsl}  # animated: a static shader's PNG frames are copies
size=${3:-640x360}
frames=${4:-0:59}
repeats=${5:-3}
toyrun="$build/bin/toyrun"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A enc draw
for ((r = 0; r < repeats; r++)); do
  for kind in png mp4 webm; do
    case $kind in
      png) out="$tmp/f%04d.png" ;;
      *) out="$tmp/out.$kind" ;;
    esac
    json=$("$toyrun" render "$shader" --size "$size" --frames "$frames" -o "$out" --stats --json 2>/dev/null)
    line=$(python3 -c 'import json,sys; s=json.load(sys.stdin)["stats"]; n=s["frames_written"]; print(s["encode_ms"]/n, s["draw_ms"]/max(1,s["frames_drawn"]), n)' <<<"$json")
    enc[$kind]+="${line%% *} "
    rest=${line#* }
    draw[$kind]+="${rest%% *} "
    n=${rest#* }
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "shader $shader, $size, $n frames, median of $repeats runs each (ms per frame)"
for kind in png mp4 webm; do
  printf '%-5s encode %8.3f   draw %8.3f\n' "$kind" "$(median <<<"${enc[$kind]}")" \
    "$(median <<<"${draw[$kind]}")"
done
