#!/usr/bin/env bash
# Per-frame cost of each option set: `toyrun bench` per shader and config, twice, with a fixed
# number of timed frames (R1, then R2), interleaved over ROUNDS rounds so that load drifts hit
# every config alike. Wall-clock frame times (median, p10, min) come from bench; the CPU time of
# a frame is (user(R2) - user(R1)) / (R2 - R1), which cancels start-up and compile and is far
# less sensitive to other processes than wall time (llvmpipe draws on 2 threads, so on an idle
# 2-core machine a frame's wall time is about half its CPU time).
# The reference image is the default config's render at the same size (rendered first if
# missing), so max_abs == 0 means the config's frame has the same pixels as the default.
# Appends CSV rows to OUT:
#   shader,config,size,round,rc,first_frame_ms,median_ms,p10_ms,min_ms,repeats,max_abs,rmse,wall_s,user_s,load1,cpu_ms_per_frame
# Usage: scripts/measure/frame-cost.sh OUT.csv SIZE "CONFIG..." SHADER[:DEF,DEF]...
# Env: ROUNDS (2), R1 (3), R2 (23). CACHE=1: Mesa's disk cache on, one directory per config
# (out/cache/CONFIG: the cache key includes GALLIVM_PERF but not LLVM's command-line options),
# so that a heavy shader is compiled once per config and the timed runs hit the cache; the
# first_frame_ms column then shows a cache hit, not the compile.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/compile-configs.sh"
TOYRUN="${TOYRUN:-/work/base-bin/toyrun}"
CAP="${CAP:-600}"
ROUNDS="${ROUNDS:-2}"
R1="${R1:-3}"; R2="${R2:-23}"
out="$1"; size="$2"; wanted="$3"; shift 3
mkdir -p "$(dirname "$out")" out/compile-png
[ -s "$out" ] || echo "shader,config,size,round,rc,first_frame_ms,median_ms,p10_ms,min_ms,repeats,max_abs,rmse,wall_s,user_s,load1,cpu_ms_per_frame" > "$out"
CACHE="${CACHE:-0}"
if [ "$CACHE" = 1 ]; then export MESA_SHADER_CACHE_DISABLE=false; else export MESA_SHADER_CACHE_DISABLE=true; fi
for c in "${CONFIGS_ALL[@]}"; do mkdir -p "out/cache/$(config_name "$c")"; done
for round in $(seq 1 "$ROUNDS"); do
  for spec in "$@"; do
    shader="${spec%%:*}"; defs=""; [ "$spec" != "$shader" ] && defs="${spec#*:}"
    base="$(basename "$shader" .glsl)"
    ref="out/compile-png/${base}${defs:+_$(echo "$defs" | tr -c 'A-Za-z0-9' _)}_${size}_default.png"
    set -f; dargs=(); for d in ${defs//,/ }; do dargs+=(-D "$d"); done; set +f
    if [ ! -f "$ref" ]; then
      MESA_SHADER_CACHE_DIR="$PWD/out/cache/default" timeout "$CAP" "$TOYRUN" render "$shader" "${dargs[@]}" -o "$ref" --size "$size" --timeout 0 || continue
    fi
    for c in "${CONFIGS_ALL[@]}"; do
      name="$(config_name "$c")"
      case " $wanted " in *" $name "*) ;; *) continue ;; esac
      set -f; args=("${dargs[@]}"); for w in $(config_args "$c"); do [ "$w" = "-D" ] || args+=(-D "$w"); done; set +f
      load1="$(cut -d' ' -f1 /proc/loadavg)"
      u1=""
      for reps in "$R1" "$R2"; do
        json="$(env MESA_SHADER_CACHE_DIR="$PWD/out/cache/$name" $(config_env "$c") /usr/bin/time -o /tmp/frame-cost.$$ -f '%e %U' timeout "$CAP" "$TOYRUN" bench "$shader" \
                "${args[@]}" --size "$size" --reference-image "$ref" --timeout 0 --warmup 1 --budget 0 \
                --min-repeats "$reps" --max-repeats "$reps" --json 2>/dev/null)"
        rc=$?
        t="$(tail -1 /tmp/frame-cost.$$ 2>/dev/null)"
        [ -z "$u1" ] && { u1="$(echo $t | cut -d' ' -f2)"; continue; }
      done
      u2="$(echo $t | cut -d' ' -f2)"
      row="$(echo "$json" | python3 -c '
import json, sys
try:
    p = json.load(sys.stdin)["points"][0]
    f = p["frame_ms"]
    print("%.1f,%.2f,%.2f,%.2f,%d,%.6f,%.6f" % (p["first_frame_ms"], f["median"], f["p10"], f["min"], f["repeats"], p["error"]["max_abs"], p["error"]["rmse"]))
except Exception as e:
    print(",,,,,,")')"
      cpu="$(python3 -c "print('%.2f' % ((float('$u2') - float('$u1')) * 1000.0 / ($R2 - $R1)))" 2>/dev/null)"
      echo "$base${defs:+[$defs]},$name,$size,$round,$rc,$row,$(echo $t | tr ' ' ','),$load1,$cpu" | tee -a "$out"
    done
  done
done
rm -f /tmp/frame-cost.$$
